//! The conventions and modelling assumptions, in one place.
//!
//! Every number parkjump prints rests on these. They follow the project's
//! `conventions.md`, which fixes what the paper leaves implicit.
//!
//! # Axes, units, angles
//! * x horizontal, positive downhill; y vertical, positive up; z sideways.
//!   SI units throughout the library (m, s, kg, m/s, m/s²); names carry the
//!   unit (`speed_m_s`, `lip_height_m`). Degrees and feet exist only at the
//!   edges (CLI, files).
//! * Flight and landing coordinates have their origin at the takeoff **lip**:
//!   a landing below the lip has y < 0 (Eqs. 13–16, 20).
//! * Inside the library an angle is a *tangent angle* in radians, atan(y'),
//!   negative on a descending surface. Users give *pitches*: positive numbers
//!   for a descending approach or landing (θ_A, θ_L) and for a ramp rising to
//!   the lip (θ_T). Conversions happen once, where a spec is built.
//! * Curvature κ = y''/(1+y'²)^{3/2} ([`crate::surfaces::SurfacePoint`]) is
//!   positive where the surface is concave up (a transition), where it *adds*
//!   to the normal force.
//!
//! # On the snow ([`crate::motion::slide`])
//! * Newton's law along the surface (Eq. 1) with kinetic friction μN on the
//!   normal force N/m = g cos α + κv² (Eq. 4) minus the wind's normal drag
//!   component; N is never negative in the friction term.
//! * Drag −η|v−w|(v−w) with η = C_dA ρ/(2m) (Eq. 2), on the air-relative
//!   velocity; lift is not applied on the snow.
//! * The rider leaves the snow where N would turn negative (an event, followed
//!   by a flight); a rider who stops is an error giving where and the start
//!   speed missing.
//! * Air density from altitude and temperature by Eq. 3 exactly as printed
//!   (0.910 kg/m³ at 3000 m, −10 °C, where the paper quotes 0.928); terminal
//!   speed by Eq. 6 as printed.
//!
//! # In the air ([`crate::motion::flight`])
//! * Eq. 9: gravity, drag on v − w, lift η|v−w|ρ_ld ẑ×(v−w) perpendicular to
//!   the air-relative velocity (toward +y for a rider moving in +x); the
//!   rider is a point mass (no rotation except Sec. IV's rigid-body bound).
//! * Pop (Eq. 12) adds v_p(−sin θ_T, cos θ_T) to the takeoff velocity; a
//!   sideways component gives the lateral offset.
//! * With C_dA = 0 the flight is the closed-form parabola (Eqs. 10–11); lift
//!   and wind then vanish too.
//! * The landing is the first downward crossing of the surface.
//!
//! # Impact ([`crate::impact`])
//! * EFH = v_J² sin²(θ_J − θ_L)/2g (Eq. 7) with the in-plane landing velocity
//!   and θ_L the surface angle *at the landing point*; the Eq. 8 bound
//!   [2 − (1−μ)²]·h is reported beside it.
//! * At a kink (a tabletop knuckle) the two one-sided values are separate
//!   numbers; the paper's "EFH at the knuckle" is the deck side.
//!
//! # Geometry ([`crate::surfaces`])
//! * The standard approach: a straight approach of length L_A *along the
//!   slope* from rest, a circular transition of radius R from −θ_A to +θ_T, a
//!   straight takeoff L_TO to the lip. The "height of the takeoff" (Table II)
//!   is the vertical distance from the lip to the parent line through the
//!   start of the transition.
//! * The tabletop (Eq. 15): a deck at −H for 0 ≤ x < D, a landing line of
//!   pitch θ_L after.
//! * Measured surveys are smoothed by a weighted local quadratic (see
//!   [`crate::surfaces::measured`]); duplicate x values are averaged.
//!
//! # Design ([`crate::design`])
//! * Eq. 20 is integrated backward from its boundary condition; it stops
//!   cleanly where h/E reaches 1 near (0, −h). With drag the surface is found
//!   by shooting for the takeoff speed through each point.
//! * The design speed is the lip speed for the lowest friction and drag in the
//!   given ranges; the landing must catch the design-speed path on the
//!   designed surface, with the bucket beyond it; nothing steeper than the
//!   buildable pitch (30°) is built; snow never goes below the ground.
//!
//! # Numerics
//! * Tolerances live in options structs with documented defaults
//!   ([`crate::numerics::ode::OdeOptions`], [`crate::motion::flight::FlightOptions`],
//!   [`crate::motion::slide::SlideOptions`], [`crate::analysis::landing::LandingOptions`]);
//!   every internal threshold is a named constant with its reason.
//! * Every integration, search and iteration is bounded; reaching a bound is
//!   an [`crate::Error`] that names it.

/// Serializing an angle held in radians under its contract key in degrees.
///
/// Library types hold angles in radians (`rotation_rad`); the JSON that the
/// command line and the web API print keeps the keys and degree values
/// scripts rely on (`rotation_deg`). Used as
/// `#[serde(rename = "rotation_deg", serialize_with = "crate::conventions::serialize_deg")]`.
///
/// # Errors
/// As the serializer's.
pub fn serialize_deg<S: serde::Serializer>(angle_rad: &f64, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_f64(angle_rad.to_degrees())
}

/// [`serialize_deg`] for an optional angle (`None` stays `null`).
///
/// # Errors
/// As the serializer's.
pub fn serialize_opt_deg<S: serde::Serializer>(angle_rad: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
    match angle_rad {
        Some(a) => s.serialize_some(&a.to_degrees()),
        None => s.serialize_none(),
    }
}
