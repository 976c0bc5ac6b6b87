//! A whole constant-EFH jump on a parent slope (Sec. V.A): approach,
//! transition and takeoff; the constant-EFH landing chosen by the paper's
//! rule; the straight continuation at the buildable limit; the bucket back to
//! the parent slope; the snow it takes and a build sheet.
//!
//! # Frames
//! * **Ground frame**: x horizontal downhill, y up, the start of the approach
//!   at (0, 0) on the parent surface (for [`Parent::Slope`] the ground is the
//!   line y = −x tanθ_P).
//! * **Lip frame**: the same axes with the origin at the lip (Eqs. 13–20).
//!   The jump length, the space box and the landing profile use it.
//!
//! # The design procedure ([`design_jump`])
//! 1. **Design speed**: the lip speed for the fastest snow and air in the
//!    spec's ranges (lowest friction, lowest C_dA), sliding from rest at the
//!    top of the approach (which follows the parent) over the transition and
//!    the takeoff. A takeoff length of the spec's straight time (USTPC
//!    0.3 s) × design speed and a clothoid–circle–clothoid transition sized
//!    at the design speed are found by bounded fixed-point iteration.
//! 2. **Maximum-design-speed path**: the drag-free parabola of Eq. 13 from the
//!    lip at the design speed.
//! 3. **The surface** ([`LandingRule`]): the cheapest member of the
//!    constant-EFH family that still catches the design path at a buildable
//!    slope. Each candidate is found by a bounded Brent solve on Eq. 20
//!    evaluated *on the path* (closed form), so no ODE is integrated inside
//!    the search; the chosen member is then integrated once.
//! 4. **Beyond the design landing point** x_L the surface continues straight
//!    along its tangent there (at most the buildable pitch), then a circular
//!    bucket turns it onto the parent slope. The bucket radius keeps the
//!    total normal acceleration (g cosα + v²/R)/g under
//!    [`JumpSpec::landing_transition_max_normal_g`] at a *conservative*
//!    speed: the design rider's along-slope speed after landing at x_L
//!    (v_J cos(θ_J − θ_L)), plus a frictionless, drag-free drop to the corner
//!    where the straight line meets the ground (the bucket lies above that
//!    corner, so the real speed there is lower). The bucket must start at or
//!    beyond x_L, so that every landing up to the design speed is on the
//!    designed surface: when it would not fit, a higher member is chosen.
//! 5. **Space box**: if the bucket cannot end inside [`SpaceBox`], the takeoff
//!    angle is lowered one degree at a time (Sec. V: "it is always possible,
//!    by decreasing the takeoff angle, …"), at most down to
//!    [`MIN_TAKEOFF_ANGLE_RAD`]; failing that, [`Error::SpaceBoxNotMet`] says by
//!    how much to relax which constraint.
//!
//! # Snow
//! Area, volume, widths and the build sheet: [`crate::design::snow`].

use super::landing::{build_landing, Landing};
use super::member::{choose_member, Choice, LipFrame};
pub use super::snow::LANDING_WIDTH_FACTOR;
use super::snow::{Outline, Snow};
use super::takeoff::{size_takeoff, SizedTakeoff};
use crate::conditions::Conditions;
use crate::design::efh_surface::EfhSurface;
use crate::error::{Error, Result};
use crate::impact::efh_eq14_m;
use crate::motion::flight::{fly, FlightOptions, Launch};
use crate::surfaces::{JoinedProfile, Profile};
use serde::Serialize;

// The spec, the parts and the constants keep their `design::jump` paths.
pub use super::member::SurfaceChoice;
pub use super::snow::{BuildRow, JumpPart, LANDING_TAPER_RAD};
pub use super::spec::{JumpSpec, LandingRule, Parent, SpaceBox, TransitionSpec};
pub use super::takeoff::{
    approach_length_for_start_height_m, straight_takeoff_length_m, straight_takeoff_time_s, LeftSnow, MAX_APPROACH_M,
    TAKEOFF_TIME_S,
};
pub use super::MAX_LANDING_X_M;

/// Lowest takeoff angle the space-box search goes down to, rad (3°): below it
/// the constant-EFH funnel hugs the lip and the "jump" is a roller.
pub const MIN_TAKEOFF_ANGLE_RAD: f64 = 3.0 * std::f64::consts::PI / 180.0;
/// Step by which the takeoff angle is lowered to fit a space box, rad (1°).
pub const TAKEOFF_ANGLE_STEP_RAD: f64 = std::f64::consts::PI / 180.0;
/// The drag-free landings reported along the designed landing: speeds from
/// this fraction of the design speed …
const EFH_SAMPLE_LOWEST_SPEED_FRACTION: f64 = 0.5;
/// … in steps of this fraction …
const EFH_SAMPLE_SPEED_STEP_FRACTION: f64 = 0.1;
/// … up to the design speed (6 speeds: 50 %, 60 %, …, 100 %).
const EFH_SAMPLE_SPEEDS: usize = 6;

/// EFH of one drag-free landing on the designed surface.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EfhSample {
    /// No-pop takeoff speed, m/s.
    pub speed_m_s: f64,
    /// Pop, m/s.
    pub pop_m_s: f64,
    /// Landing x from the lip, m.
    pub landing_x_m: f64,
    /// Equivalent fall height, m.
    pub efh_m: f64,
}

/// A designed jump. Ground-frame x unless the name says `_from_lip`.
#[derive(Debug, Clone, Serialize)]
pub struct JumpDesign {
    /// Takeoff angle built, rad (lower than asked if the space box forced it).
    pub takeoff_angle_rad: f64,
    /// How many [`TAKEOFF_ANGLE_STEP_RAD`] steps the angle was lowered.
    pub takeoff_angle_steps_lowered: usize,
    /// h, m.
    pub efh_m: f64,
    /// g, m/s².
    pub gravity_m_s2: f64,
    /// Design (maximum) lip speed, m/s.
    pub design_speed_m_s: f64,
    /// Approach length built (given, or solved from the start height), m.
    pub approach_length_m: f64,
    /// Height of the start above the lip, m.
    pub start_height_above_lip_m: f64,
    /// Takeoff ramp length used, m.
    pub takeoff_length_m: f64,
    /// Transition (circle) radius used, m.
    pub transition_radius_m: f64,
    /// Peak N/(mg) of the design rider in the transition.
    pub transition_peak_normal_g: f64,
    /// Where the design rider leaves the snow before the lip, if anywhere
    /// (possible only with a given design speed: otherwise it is
    /// [`Error::LeavesSnowBeforeLip`]); a warning to show.
    pub left_snow_before_lip: Option<LeftSnow>,
    /// x where the transition starts, m.
    pub transition_start_x_m: f64,
    /// Lip (x, y), m.
    pub lip_m: (f64, f64),
    /// Lip above the ground directly below it, m.
    pub lip_height_m: f64,
    /// How the member was chosen.
    pub surface_choice: SurfaceChoice,
    /// x_L: where the design path (the design speed, with [`JumpSpec::design_pop_m_s`])
    /// meets the surface, from the lip, m.
    pub jump_length_m: f64,
    /// Where the constant-EFH part starts (its edge near the lip), from the lip, m.
    pub efh_edge_x_from_lip_m: f64,
    /// Where the constant-EFH part ends, from the lip, m.
    pub efh_end_x_from_lip_m: f64,
    /// Pitch of the straight continuation after the EFH part, rad.
    pub continuation_pitch_rad: f64,
    /// Where the bucket arc starts, from the lip, m.
    pub bucket_start_x_from_lip_m: f64,
    /// Where the bucket rejoins the ground, from the lip, m.
    pub bucket_end_x_from_lip_m: f64,
    /// Bucket radius, m.
    pub bucket_radius_m: f64,
    /// Where the straight continuation would meet the ground (the bucket's corner), from the lip, m.
    pub bucket_corner_x_from_lip_m: f64,
    /// Conservative speed for the bucket sizing, m/s.
    pub bucket_speed_m_s: f64,
    /// Flight time at the design speed, s.
    pub flight_time_s: f64,
    /// Air height at the design speed, m.
    pub air_height_m: f64,
    /// Cross-section of snow, m² per metre of width.
    pub snow_area_m2: f64,
    /// Snow volume with the widths of the module docs, m³.
    pub snow_volume_m3: f64,
    /// Width at the design landing point, m.
    pub landing_width_m: f64,
    /// Deepest snow, m.
    pub max_snow_depth_m: f64,
    /// Drag-free landings over speeds (50–100 % of design) and pops.
    pub efh_along_landing: Vec<EfhSample>,
    /// Stations every `station_spacing_m` from the transition start to the bucket end.
    pub build_sheet: Vec<BuildRow>,
    /// Ground-frame surface from the start of the approach to past the bucket.
    #[serde(skip)]
    pub surface: JoinedProfile,
    /// The landing (lip face, EFH part, straight, bucket, run-out), lip frame.
    #[serde(skip)]
    pub landing_from_lip: JoinedProfile,
    /// The constant-EFH member, lip frame.
    #[serde(skip)]
    pub efh_surface: EfhSurface,
    #[serde(skip)]
    parent: Parent,
    /// Where each part starts, ground frame (see [`Self::landmarks_x_m`]).
    #[serde(skip)]
    landmarks: Vec<(JumpPart, f64)>,
    /// Takeoff width, m.
    pub takeoff_width_m: f64,
}

impl JumpDesign {
    /// Where each part of the jump starts, ground-frame x, m, in order.
    pub fn landmarks_x_m(&self) -> Vec<(JumpPart, f64)> {
        self.landmarks.clone()
    }
    /// Parent ground height at ground-frame x, m.
    pub fn ground_y_m(&self, x_m: f64) -> f64 {
        self.parent.y(x_m)
    }
    /// Snow depth (surface − ground) at ground-frame x, m.
    pub fn snow_depth_m(&self, x_m: f64) -> f64 {
        self.outline().depth_m(x_m)
    }
    /// Where the snow ends (bucket rejoins the ground), ground frame, m.
    pub fn snow_end_x_m(&self) -> f64 {
        self.lip_m.0 + self.bucket_end_x_from_lip_m
    }
    /// Width of the snow at ground-frame x, m (see [`crate::design::snow`]).
    pub fn width_m(&self, x_m: f64) -> f64 {
        self.outline().width_m(x_m)
    }
    /// Snow cross-section by the shoelace formula on the outline sampled every
    /// `spacing_m` (a second method for checking [`Self::snow_area_m2`]), m².
    pub fn snow_area_polygon_m2(&self, spacing_m: f64) -> f64 {
        self.outline().area_polygon_m2(spacing_m)
    }
    fn outline(&self) -> Outline<'_> {
        Outline {
            surface: &self.surface,
            ground: self.parent.ground(),
            start_x_m: self.transition_start_x_m,
            lip_x_m: self.lip_m.0,
            jump_length_m: self.jump_length_m,
            end_x_m: self.snow_end_x_m(),
            takeoff_width_m: self.takeoff_width_m,
        }
    }
}

/// Designs a jump (see the module docs for the procedure).
///
/// # Errors
/// [`JumpSpec::validate`]'s errors; [`Error::RiderStops`] if the design rider
/// cannot reach the lip and [`Error::LeavesSnowBeforeLip`] if they fly off a
/// crest on the way; [`Error::EfhTooLargeForLip`], [`Error::LandingBelowGround`],
/// [`Error::DesignPathTooSlowForEfh`] when h does not suit the slope and speed;
/// [`Error::BucketDoesNotFit`] and its kin when the landing cannot be finished;
/// [`Error::SpaceBoxNotMet`] / [`Error::SpaceBoxLoweringFails`] when the space
/// box cannot be met at any takeoff angle down to [`MIN_TAKEOFF_ANGLE_RAD`]
/// (naming the shortfall).
pub fn design_jump(spec: &JumpSpec) -> Result<JumpDesign> {
    spec.validate()?;
    if let Some(hs) = spec.start_height_above_lip_m {
        let l = approach_length_for_start_height_m(spec, hs)?;
        return design_jump(&JumpSpec { approach_length_m: l, start_height_above_lip_m: None, ..spec.clone() });
    }
    // Sec. V: "it is always possible, by decreasing the takeoff angle, …" to fit a space box.
    let mut theta = spec.takeoff_angle_rad;
    let mut steps = 0;
    let mut last: Option<(f64, JumpDesign)> = None;
    loop {
        let d = match (design_at(spec, theta, steps), last) {
            (Ok(d), _) => d,
            (Err(e), Some((prev_theta, prev))) => {
                return Err(Error::SpaceBoxLoweringFails {
                    takeoff_angle_rad: prev_theta,
                    needed_x_m: prev.bucket_end_x_from_lip_m,
                    max_x_m: spec.space_box.map_or(f64::INFINITY, |b| b.max_x_m),
                    snow_depth_m: prev.max_snow_depth_m,
                    lowered_to_rad: theta,
                    cause: Box::new(e),
                    approach_length_m: spec.approach_length_m,
                })
            }
            (Err(e), None) => return Err(e),
        };
        let Some(b) = spec.space_box else { return Ok(d) };
        let over_x = d.bucket_end_x_from_lip_m - b.max_x_m;
        let over_depth = b.max_snow_depth_m.map_or(0.0, |m| d.max_snow_depth_m - m);
        if over_x <= 0.0 && over_depth <= 0.0 {
            return Ok(d);
        }
        let next = spec.takeoff_angle_rad - TAKEOFF_ANGLE_STEP_RAD * (steps + 1) as f64;
        if next < MIN_TAKEOFF_ANGLE_RAD {
            return Err(Error::SpaceBoxNotMet {
                takeoff_angle_rad: theta,
                needed_x_m: d.bucket_end_x_from_lip_m,
                max_x_m: b.max_x_m,
                snow_depth_m: d.max_snow_depth_m,
                max_snow_depth_m: b.max_snow_depth_m,
                approach_length_m: spec.approach_length_m,
                design_speed_m_s: d.design_speed_m_s,
            });
        }
        last = Some((theta, d));
        theta = next;
        steps += 1;
    }
}

/// Where each part of the jump starts, ground-frame x, m, in order.
fn landmarks(t: &SizedTakeoff, theta: f64, l: &Landing, efh_end_x_from_lip: f64) -> Vec<(JumpPart, f64)> {
    let lx = t.takeoff.lip.0;
    vec![
        (JumpPart::Transition, t.takeoff.transition_start_x),
        (JumpPart::Takeoff, lx - t.takeoff.length * theta.cos()),
        (JumpPart::Lip, lx),
        (JumpPart::ConstantEfhLanding, lx + l.member.edge_x_m()),
        (JumpPart::StraightLanding, lx + efh_end_x_from_lip),
        (JumpPart::Bucket, lx + l.tail.start_x),
        (JumpPart::RunOut, lx + l.bucket_end_x),
    ]
}

/// Drag-free landings on the designed landing at speeds from 50 % to 100 %
/// of the design speed, each without pop and at both ends of the pop range.
/// A speed and pop whose flight does not land on the profile is left out.
fn efh_along_landing(spec: &JumpSpec, v: f64, theta: f64, landing: &JoinedProfile) -> Vec<EfhSample> {
    let c = Conditions::drag_free_with_g(spec.rider.gravity_m_s2);
    let mut out = Vec::new();
    for i in 0..EFH_SAMPLE_SPEEDS {
        let speed = v * (EFH_SAMPLE_LOWEST_SPEED_FRACTION + EFH_SAMPLE_SPEED_STEP_FRACTION * i as f64);
        for pop in [spec.pop_range_m_s.0, 0.0, spec.pop_range_m_s.1] {
            let l = Launch::from_lip(speed, theta).with_pop(pop);
            if let Ok(fl) = fly(&l, &c, landing, &FlightOptions::default()) {
                out.push(EfhSample {
                    speed_m_s: speed,
                    pop_m_s: pop,
                    landing_x_m: fl.landing.x_m,
                    efh_m: fl.landing.efh_m(),
                });
            }
        }
    }
    out
}

/// The lip must stand higher above the ground than h: the constant-EFH
/// surface starts near h below the lip. Returns the lip height, m.
fn lip_height_m(spec: &JumpSpec, lip: (f64, f64)) -> Result<f64> {
    let lip_height = lip.1 - spec.parent.y(lip.0);
    if spec.efh_m >= lip_height {
        return Err(Error::EfhTooLargeForLip { efh_m: spec.efh_m, lip_height_m: lip_height });
    }
    Ok(lip_height)
}

/// The snow of the design whose ground-frame surface is `surface`.
fn snow(
    spec: &JumpSpec,
    theta: f64,
    t: &SizedTakeoff,
    c: &Choice,
    l: &Landing,
    surface: &JoinedProfile,
    marks: &[(JumpPart, f64)],
) -> Result<Snow> {
    let lip = t.takeoff.lip;
    let outline = Outline {
        surface,
        ground: spec.parent.ground(),
        start_x_m: t.takeoff.transition_start_x,
        lip_x_m: lip.0,
        jump_length_m: c.jump_length,
        end_x_m: lip.0 + l.bucket_end_x,
        takeoff_width_m: spec.takeoff_width_m,
    };
    let lip_height = lip.1 - spec.parent.y(lip.0);
    outline.account(spec.station_spacing_m, marks, |depth_m, x_from_lip_m| Error::LandingBelowGround {
        efh_m: spec.efh_m,
        takeoff_angle_rad: theta,
        depth_m,
        x_from_lip_m,
        lip_height_m: lip_height,
    })
}

/// One design at takeoff angle `theta` (rad), the Sec. V.A steps in order.
fn design_at(spec: &JumpSpec, theta: f64, steps: usize) -> Result<JumpDesign> {
    // 1. Design speed, with the takeoff it is reached on.
    let t = size_takeoff(spec, theta)?;
    let (v, lip) = (t.design_speed_m_s, t.takeoff.lip);
    let lip_height = lip_height_m(spec, lip)?;
    // 2.–3. The maximum-design-speed path and the member on it.
    let frame = LipFrame::new(spec, lip, v, theta);
    let c = choose_member(&frame, spec.landing_rule, spec.buildable_pitch_rad)?;
    // 4. The continuation and the bucket, built.
    let l = build_landing(spec, &frame, theta, &c)?;
    let mut surface = t.takeoff.profile.clone();
    surface.append(&l.profile.shifted(lip.0, lip.1));
    let g = spec.rider.gravity_m_s2;
    let flight =
        fly(&Launch::from_lip(v, theta), &Conditions::drag_free_with_g(g), &l.profile, &FlightOptions::default())?;
    let (air, _) = flight.air_height_m(&l.profile)?;
    let marks = landmarks(&t, theta, &l, c.member_end.0);
    let snow = snow(spec, theta, &t, &c, &l, &surface, &marks)?;
    Ok(JumpDesign {
        takeoff_angle_rad: theta,
        takeoff_angle_steps_lowered: steps,
        efh_m: spec.efh_m,
        gravity_m_s2: g,
        design_speed_m_s: v,
        approach_length_m: spec.approach_length_m,
        start_height_above_lip_m: -lip.1,
        takeoff_length_m: t.takeoff.length,
        transition_radius_m: t.takeoff.radius,
        transition_peak_normal_g: t.peak_normal_g,
        left_snow_before_lip: t.left_snow,
        transition_start_x_m: t.takeoff.transition_start_x,
        lip_m: lip,
        lip_height_m: lip_height,
        surface_choice: c.choice,
        jump_length_m: c.jump_length,
        efh_edge_x_from_lip_m: l.member.edge_x_m(),
        efh_end_x_from_lip_m: c.member_end.0,
        continuation_pitch_rad: c.pitch,
        bucket_start_x_from_lip_m: l.tail.start_x,
        bucket_end_x_from_lip_m: l.bucket_end_x,
        bucket_radius_m: l.tail.radius,
        bucket_corner_x_from_lip_m: l.tail.corner_x,
        bucket_speed_m_s: l.tail.speed,
        flight_time_s: flight.flight_time_s(),
        air_height_m: air,
        snow_area_m2: snow.area_m2,
        snow_volume_m3: snow.volume_m3,
        landing_width_m: LANDING_WIDTH_FACTOR * spec.takeoff_width_m,
        max_snow_depth_m: snow.max_depth_m,
        efh_along_landing: efh_along_landing(spec, v, theta, &l.profile),
        build_sheet: snow.build_sheet,
        surface,
        landing_from_lip: l.profile,
        efh_surface: l.member,
        parent: spec.parent.clone(),
        landmarks: marks,
        takeoff_width_m: spec.takeoff_width_m,
    })
}

/// Drag-free EFH (Eq. 14) of a landing at lip-frame x on the designed
/// landing, m (`None` where no drag-free jump from the lip lands there).
pub fn efh_at_m(design: &JumpDesign, x_from_lip_m: f64) -> Option<f64> {
    let p = design.landing_from_lip.eval(x_from_lip_m);
    efh_eq14_m(x_from_lip_m, p.y_m, p.slope, design.takeoff_angle_rad)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::ode::OdeOptions;
    use std::sync::Arc;

    fn deg(d: f64) -> f64 {
        d.to_radians()
    }

    /// The Fig. 2 / Sec. V.A conditions: μ = 0.04, C_dA = 0.557 m², ρ = 0.928 kg/m³,
    /// 4 m takeoff, R = 15 m.
    fn paper_spec(theta_deg: f64) -> JumpSpec {
        JumpSpec {
            takeoff_angle_rad: deg(theta_deg),
            takeoff_length_m: Some(4.0),
            cda_range_m2: (0.557, 0.836),
            rider: Conditions { air_density_kg_m3: 0.928, ..Conditions::default() },
            ..JumpSpec::default()
        }
    }

    #[test]
    fn default_design_round_trip_and_build_sheet() {
        let spec = JumpSpec::default();
        let d = design_jump(&spec).unwrap();
        // Round trip: Eq. 14 on the built landing gives h from the edge to x_L.
        let n = 200;
        for i in 1..=n {
            let x = d.efh_edge_x_from_lip_m + (d.jump_length_m - d.efh_edge_x_from_lip_m) * i as f64 / n as f64;
            let p = d.landing_from_lip.eval(x);
            let e = efh_eq14_m(x, p.y_m, p.slope, d.takeoff_angle_rad).unwrap();
            assert!((e - spec.efh_m).abs() < 1e-3, "x = {x}: EFH {e}");
        }
        // The design path lands at x_L.
        let c = Conditions::drag_free();
        let f = fly(
            &Launch::from_lip(d.design_speed_m_s, d.takeoff_angle_rad),
            &c,
            &d.landing_from_lip,
            &FlightOptions::default(),
        )
        .unwrap();
        assert!((f.landing.x_m - d.jump_length_m).abs() < 1e-6, "{} vs {}", f.landing.x_m, d.jump_length_m);
        // The reported flight time and air height are the design flight's: Eq. 17,
        // t_F = x_L / (v0 cos θ_T), and at least the apex height above the surface below it.
        let t17 = d.jump_length_m / (d.design_speed_m_s * d.takeoff_angle_rad.cos());
        assert!((d.flight_time_s - t17).abs() < 1e-9, "{} vs {t17}", d.flight_time_s);
        let (_, xa, ya) = f.apex();
        assert!(d.air_height_m >= ya - d.landing_from_lip.height_m(xa) - 1e-9);
        assert!((f.landing.efh_m() - spec.efh_m).abs() < 1e-6);
        // No landing at up to the design speed leaves the designed surface or exceeds h without pop.
        for s in d.efh_along_landing.iter().filter(|s| s.pop_m_s == 0.0) {
            assert!(s.landing_x_m <= d.jump_length_m + 1e-6 && s.efh_m <= spec.efh_m + 1e-6, "{s:?}");
        }
        // Build sheet: every 1 m from the transition start, depth = surface − ground ≥ 0.
        let rows = &d.build_sheet;
        assert!((rows[0].x_m - d.transition_start_x_m).abs() < 1e-12);
        for w in rows.windows(2) {
            let dx = w[1].x_m - w[0].x_m;
            assert!(dx <= 1.0 + 1e-9 && dx > 0.0);
        }
        assert!((rows[rows.len() - 1].x_m - d.snow_end_x_m()).abs() < 1e-9);
        for r in rows {
            assert!((r.snow_depth_m - (r.surface_y_m - r.ground_y_m)).abs() < 1e-12);
            assert!(r.snow_depth_m >= -1e-9, "{r:?}");
        }
        assert!(rows[rows.len() - 1].snow_depth_m.abs() < 1e-6, "the bucket ends on the ground");
        // Snow area by Simpson and by the shoelace polygon.
        let poly = d.snow_area_polygon_m2(0.01);
        assert!((poly - d.snow_area_m2).abs() < 1e-3 * d.snow_area_m2, "{poly} vs {}", d.snow_area_m2);
        // The bucket keeps N/mg ≤ 3 g at its conservative speed (closed form).
        let n_peak = d.bucket_speed_m_s.powi(2) / (9.81 * d.bucket_radius_m) + deg(15.0).cos();
        assert!((n_peak - spec.landing_transition_max_normal_g).abs() < 1e-9);
        // Width 3 × 4 m at the design landing point, 10° taper after.
        assert!((d.width_m(d.lip_m.0 + d.jump_length_m) - 12.0).abs() < 1e-9);
        assert!(d.snow_volume_m3 > 4.0 * d.snow_area_m2);
    }

    #[test]
    fn paper_design_speed_for_a_100_m_approach() {
        let d = design_jump(&paper_spec(25.0)).unwrap();
        // Fig. 2 gives 15.0 m/s after 100 m of straight 15° slope; the transition
        // and the 4 m ramp at 25° cost some speed.
        assert!((d.design_speed_m_s - 15.0).abs() < 1.0, "{}", d.design_speed_m_s);
        // Table II: R = 15 m, θT = 25° → 6.295 m above the parent line through the
        // transition start, which on a straight slope is the ground under the lip.
        let table_ii = crate::paper::paper_number(&crate::paper::Quantity::LipHeight {
            takeoff_angle_rad: deg(25.0),
            radius_m: 15.0,
        });
        assert!((d.lip_height_m - table_ii).abs() < 5e-4, "{}", d.lip_height_m);
    }

    #[test]
    fn bad_inputs_fail_fast_naming_the_value() {
        // Inputs out of range name their field (the CLI maps it to its flag).
        let cases: Vec<(JumpSpec, &str)> = vec![
            (JumpSpec { efh_m: 0.0, ..JumpSpec::default() }, "efh_m"),
            (JumpSpec { efh_m: f64::NAN, ..JumpSpec::default() }, "efh_m"),
            (JumpSpec { approach_length_m: -1.0, ..JumpSpec::default() }, "approach_length_m"),
            (JumpSpec { friction_range: (0.12, 0.04), ..JumpSpec::default() }, "friction_range"),
            (JumpSpec { station_spacing_m: 0.0, ..JumpSpec::default() }, "station_spacing_m"),
            (
                JumpSpec { landing_transition_max_normal_g: 1.0, ..JumpSpec::default() },
                "landing_transition_max_normal_g",
            ),
            (JumpSpec { takeoff_angle_rad: f64::NAN, ..JumpSpec::default() }, "takeoff_deg"),
            (JumpSpec { takeoff_angle_rad: deg(70.0), ..JumpSpec::default() }, "takeoff_deg"),
        ];
        for (s, field) in cases {
            let e = design_jump(&s).unwrap_err();
            assert!(matches!(e, Error::OutOfRange { .. } | Error::NotFinite { .. }), "{e}");
            assert_eq!(e.field(), Some(field), "{e}");
        }
        let e = design_jump(&JumpSpec { takeoff_angle_rad: deg(-20.0), ..JumpSpec::default() }).unwrap_err();
        match e {
            Error::TakeoffBelowSlope { takeoff_angle_rad, approach_pitch_rad } => {
                assert!(
                    (takeoff_angle_rad - deg(-20.0)).abs() < 1e-12 && (approach_pitch_rad - deg(15.0)).abs() < 1e-12
                );
            }
            e => panic!("{e}"),
        }
        // h small enough for the lip, but the landing would dip below the ground: a cut.
        let s = JumpSpec {
            parent: Parent::Slope { pitch_rad: deg(15.52) },
            approach_length_m: 94.2,
            takeoff_angle_rad: deg(3.2),
            efh_m: 2.646,
            ..JumpSpec::default()
        };
        match design_jump(&s).unwrap_err() {
            Error::LandingBelowGround { efh_m, depth_m, .. } => assert!(efh_m == 2.646 && depth_m > 0.01),
            e => panic!("{e}"),
        }
        // h too large for the lip height.
        let s = JumpSpec { efh_m: 4.9, transition: TransitionSpec::Circular { radius_m: 3.0 }, ..JumpSpec::default() };
        match design_jump(&s).unwrap_err() {
            Error::EfhTooLargeForLip { efh_m, lip_height_m } => assert!(efh_m == 4.9 && lip_height_m < 4.9),
            e => panic!("{e}"),
        }
        // Approach too short on a shallow slope: the rider stops, and says how much is missing.
        let s = JumpSpec {
            parent: Parent::Slope { pitch_rad: deg(5.0) },
            approach_length_m: 5.0,
            friction_range: (0.08, 0.12),
            ..JumpSpec::default()
        };
        let e = design_jump(&s).unwrap_err();
        assert!(matches!(e, Error::RiderStops { .. }), "{e}");
    }

    #[test]
    fn fig_9_pop_efh_and_space_box() {
        use crate::design::efh_surface::{constant_efh_surface, EfhSurfaceSpec, EfhTarget};
        let spec = EfhSurfaceSpec {
            takeoff_angle_rad: deg(25.0),
            efh: EfhTarget::Constant(1.0),
            end_x_m: 40.0,
            end_y_m: -10.0,
            forward_to_x_m: Some(80.0),
            gravity_m_s2: 9.81,
        };
        let s = constant_efh_surface(&spec, &OdeOptions::default()).unwrap();
        let v = s.takeoff_speed_m_s(40.0).unwrap();
        let e: Vec<f64> = [-1.2, 0.0, 1.2]
            .iter()
            .map(|&p| {
                let l = Launch::from_lip(v, deg(25.0)).with_pop(p);
                fly(&l, &Conditions::drag_free(), &s, &FlightOptions::default()).unwrap().landing.efh_m()
            })
            .collect();
        // The paper's 0.639, 1.00, 1.44 (speed not stated; here the no-pop jump lands at x_F).
        use crate::paper::{paper_number, Extreme, Quantity};
        let quoted = |pop_m_s: f64, extreme: Extreme| paper_number(&Quantity::PopEfh { pop_m_s, extreme });
        assert!((e[0] - quoted(-1.2, Extreme::Min)).abs() < 0.03, "{e:?}");
        assert!((e[1] - quoted(0.0, Extreme::Max)).abs() < 1e-6, "{e:?}");
        assert!((e[2] - quoted(1.2, Extreme::Max)).abs() < 0.03, "{e:?}");
        // Space box: the default jump needs ≈ 61 m; allow 50 m from the lip.
        let js =
            JumpSpec { space_box: Some(SpaceBox { max_x_m: 50.0, max_snow_depth_m: None }), ..JumpSpec::default() };
        let d = design_jump(&js).unwrap();
        assert!(d.takeoff_angle_steps_lowered > 0 && d.bucket_end_x_from_lip_m <= 50.0);
        let js = JumpSpec { space_box: Some(SpaceBox { max_x_m: 5.0, max_snow_depth_m: None }), ..JumpSpec::default() };
        match design_jump(&js).unwrap_err() {
            Error::SpaceBoxNotMet { takeoff_angle_rad, needed_x_m, max_x_m, .. } => {
                assert!((takeoff_angle_rad - MIN_TAKEOFF_ANGLE_RAD).abs() < 1e-9);
                assert!(max_x_m == 5.0 && needed_x_m > 5.0, "{needed_x_m}");
            }
            e => panic!("{e}"),
        }
    }

    #[test]
    fn analysing_the_design_returns_h_at_every_station() {
        // The round trip through the landing analysis (not just Eq. 14): drag-free
        // shooting onto the built landing gives h at every station up to x_L.
        use crate::analysis::landing::{efh_profile, LandingOptions};
        let d = design_jump(&JumpSpec::default()).unwrap();
        let p = efh_profile(
            &d.landing_from_lip,
            d.takeoff_angle_rad,
            0.0,
            &Conditions::drag_free(),
            d.efh_edge_x_from_lip_m + 0.2,
            d.jump_length_m,
            &LandingOptions { spacing_m: 0.2, ..Default::default() },
        )
        .unwrap();
        assert!(p.stations.len() > 100);
        for s in &p.stations {
            let e = s.efh_m.unwrap_or_else(|| panic!("station {} not landable: {:?}", s.x_m, s.reason));
            assert!((e - 1.0).abs() < 1e-3, "x = {}: EFH {e}", s.x_m);
        }
    }

    #[test]
    fn snow_integrals_agree_with_fine_simpson_panels() {
        // The snow cross-section and volume (Gauss–Legendre on ≤ 0.5 m panels
        // between the joints) against composite Simpson on 1 cm panels over the
        // same pieces: the pieces are smooth, so both converge on the same
        // integral (measured: 5e-10 relative apart; asked: 1e-8).
        for spec in [JumpSpec::default(), JumpSpec { approach_length_m: 40.0, efh_m: 0.5, ..JumpSpec::default() }] {
            let d = design_jump(&spec).unwrap();
            let (a, b) = (d.transition_start_x_m, d.snow_end_x_m());
            let mut knots = vec![a, d.lip_m.0 + d.jump_length_m, b];
            knots.extend(d.surface.breakpoints_m().into_iter().filter(|&x| x > a && x < b));
            knots.sort_by(f64::total_cmp);
            let simpson = |f: &dyn Fn(f64) -> f64| -> f64 {
                knots.windows(2).map(|w| crate::numerics::quadrature::simpson(f, w[0], w[1])).sum()
            };
            let area = simpson(&|x| d.snow_depth_m(x));
            let volume = simpson(&|x| d.snow_depth_m(x) * d.width_m(x));
            assert!((d.snow_area_m2 / area - 1.0).abs() < 1e-8, "{} vs {area}", d.snow_area_m2);
            assert!((d.snow_volume_m3 / volume - 1.0).abs() < 1e-8, "{} vs {volume}", d.snow_volume_m3);
        }
    }

    #[test]
    fn heights_read_along_a_run_are_the_heights_one_by_one_to_the_bit() {
        // The snow accounting reads the surface with `heights_ascending_m`. Every
        // kind of piece of a designed jump (approach line, arc, ramp, the lip's
        // drop, the constant-EFH steps, the straight landing, the bucket), its
        // joints and an ulp either side, repeated x, x beyond both ends and
        // 20 000 random x must give what `height_m` gives, bit for bit.
        let d = design_jump(&JumpSpec::default()).unwrap();
        let s = &d.surface;
        let (a, b) = (s.x_start_m(), s.x_end_m());
        let mut xs: Vec<f64> = s.breakpoints_m();
        let lip_x = d.lip_m.0;
        xs.extend(d.efh_surface.steps().iter().flat_map(|st| [st.x_lo() + lip_x, st.x_hi() + lip_x]));
        xs.extend([a, b, a - 3.0, b + 3.0, lip_x, lip_x]);
        xs.extend(xs.clone().iter().flat_map(|&x| [x.next_up(), x.next_down()]));
        let mut rng = crate::test_support::Rng::new(12);
        xs.extend((0..20_000).map(|_| a + (b - a) * (0.5 + 0.55 * rng.unit())));
        xs.sort_by(f64::total_cmp);
        let mut along = Vec::new();
        s.heights_ascending_m(&xs, &mut along);
        assert_eq!(along.len(), xs.len());
        for (&x, y) in xs.iter().zip(&along) {
            assert_eq!(y.to_bits(), s.height_m(x).to_bits(), "x = {x}");
        }
        // In pieces, as the snow accounting asks, and for the lip-frame landing alone.
        let mut in_pieces = Vec::new();
        xs.chunks(777).for_each(|c| s.heights_ascending_m(c, &mut in_pieces));
        assert_eq!(in_pieces, along);
        let l = &d.landing_from_lip;
        let lx: Vec<f64> = xs.iter().map(|x| x - lip_x).collect();
        let mut landing = Vec::new();
        l.heights_ascending_m(&lx, &mut landing);
        assert!(lx.iter().zip(&landing).all(|(&x, y)| y.to_bits() == l.height_m(x).to_bits()));
    }

    #[test]
    fn terrain_parent_equals_the_same_straight_slope() {
        // A measured terrain that is the 15° line must give the straight-slope design.
        use crate::surfaces::{MeasuredProfile, SmoothingOptions};
        let pts: Vec<(f64, f64)> = (0..=2000).map(|i| i as f64 * 0.1).map(|x| (x, -x * deg(15.0).tan())).collect();
        let terrain = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        let straight = design_jump(&JumpSpec::default()).unwrap();
        let measured =
            design_jump(&JumpSpec { parent: Parent::Terrain(Arc::new(terrain)), ..JumpSpec::default() }).unwrap();
        // Same speed to 1e-6 relative (the terrain's slope is exact for noise-free points).
        assert!((measured.design_speed_m_s / straight.design_speed_m_s - 1.0).abs() < 1e-6);
        assert!((measured.jump_length_m - straight.jump_length_m).abs() < 1e-3);
        assert!((measured.lip_height_m - straight.lip_height_m).abs() < 1e-3);
        assert!((measured.snow_area_m2 / straight.snow_area_m2 - 1.0).abs() < 1e-3);
    }

    #[test]
    fn terrain_with_a_bump_and_a_clothoid_transition() {
        // A terrain that flattens below the takeoff (natural undulation): less snow
        // than on the straight slope, and a clothoid–circle–clothoid transition whose
        // peak normal acceleration is the limit asked for.
        use crate::surfaces::{MeasuredProfile, SmoothingOptions};
        let y = |x: f64| -x * deg(15.0).tan() + 4.0 * (-((x - 150.0) / 20.0).powi(2)).exp();
        let pts: Vec<(f64, f64)> = (0..=3000).map(|i| i as f64 * 0.1).map(|x| (x, y(x))).collect();
        let terrain = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap();
        let spec = JumpSpec {
            parent: Parent::Terrain(Arc::new(terrain)),
            transition: TransitionSpec::ClothoidCircleClothoid { max_normal_accel_g: 2.5 },
            ..JumpSpec::default()
        };
        let d = design_jump(&spec).unwrap();
        assert!((d.transition_peak_normal_g - 2.5).abs() < 0.05, "{}", d.transition_peak_normal_g);
        // Every landing up to the design speed is on the designed surface, and the
        // bucket meets the terrain without a step or a kink.
        assert!(d.bucket_start_x_from_lip_m >= d.jump_length_m - 1e-6);
        let bx = d.lip_m.0 + d.bucket_end_x_from_lip_m;
        let (l, r) = (d.surface.eval(bx - 1e-7), d.surface.eval(bx + 1e-7));
        assert!((l.y_m - r.y_m).abs() < 1e-6 && (l.slope - r.slope).abs() < 1e-5, "{l:?} {r:?}");
        for r in &d.build_sheet {
            assert!(r.snow_depth_m > -1e-6, "{r:?}");
            assert!((r.ground_y_m - y(r.x_m)).abs() < 1e-3, "the build sheet's ground is the terrain");
        }
        // Round trip on the designed landing, drag-free, by Eq. 14.
        for i in 1..=100 {
            let x = d.efh_edge_x_from_lip_m + (d.jump_length_m - d.efh_edge_x_from_lip_m) * i as f64 / 100.0;
            let p = d.landing_from_lip.eval(x);
            let e = efh_eq14_m(x, p.y_m, p.slope, d.takeoff_angle_rad).unwrap();
            assert!((e - spec.efh_m).abs() < 1e-3, "x = {x}: EFH {e}");
        }
    }

    #[test]
    fn start_height_gives_the_matching_approach_length() {
        let by_length = design_jump(&JumpSpec::default()).unwrap();
        let hs = by_length.start_height_above_lip_m;
        let by_height = design_jump(&JumpSpec { start_height_above_lip_m: Some(hs), ..JumpSpec::default() }).unwrap();
        assert!((by_height.approach_length_m - 100.0).abs() < 1e-3, "{}", by_height.approach_length_m);
        assert!((by_height.start_height_above_lip_m - hs).abs() < 1e-4);
        assert!((by_height.design_speed_m_s - by_length.design_speed_m_s).abs() < 1e-4);
        // Closed form on the straight slope: L sinθA − R(cosθA − cosθT) − L_TO sinθT.
        let (a, t) = (deg(15.0), deg(25.0));
        let drop = 100.0 * a.sin() - 15.0 * (a.cos() - t.cos()) - by_length.takeoff_length_m * t.sin();
        assert!((hs - drop).abs() < 1e-6, "{hs} vs {drop}");
        let e = design_jump(&JumpSpec { start_height_above_lip_m: Some(-1.0), ..JumpSpec::default() }).unwrap_err();
        assert_eq!(e.field(), Some("start_height_above_lip_m"), "{e}");
    }

    #[test]
    fn design_pop_keeps_popped_riders_on_the_constant_efh_landing() {
        // Paper's rule: a rider popping +1.2 m/s at the design speed overshoots x_L onto
        // the straight continuation, where the EFH is not controlled.
        let plain = design_jump(&JumpSpec::default()).unwrap();
        let worst = |d: &JumpDesign| d.efh_along_landing.iter().map(|s| s.efh_m).fold(0.0, f64::max);
        assert!(worst(&plain) > 1.5, "{}", worst(&plain));
        // Designing for the popped path extends the landing, and every landing up to the
        // design speed with pop in the range stays under the 1.5 m criterion (Fig. 9: 1.44 m).
        let popped = design_jump(&JumpSpec { design_pop_m_s: 1.2, ..JumpSpec::default() }).unwrap();
        assert!(popped.jump_length_m > plain.jump_length_m + 1.0);
        assert!(worst(&popped) < 1.5, "{}", worst(&popped));
        // The popped design path (Eq. 12: a rotated launch) lands at x_L on the built surface.
        let l = Launch::from_lip(popped.design_speed_m_s, popped.takeoff_angle_rad).with_pop(1.2);
        let f = fly(&l, &Conditions::drag_free(), &popped.landing_from_lip, &FlightOptions::default()).unwrap();
        assert!((f.landing.x_m - popped.jump_length_m).abs() < 1e-6);
    }

    /// The design path (design speed and pop) lands at x_L on the built
    /// landing with EFH h (drag-free, as designed): the design's own check.
    fn assert_design_path_lands_at_x_l(d: &JumpDesign, pop_m_s: f64, h: f64) {
        let l = Launch::from_lip(d.design_speed_m_s, d.takeoff_angle_rad).with_pop(pop_m_s);
        let f = fly(&l, &Conditions::drag_free(), &d.landing_from_lip, &FlightOptions::default()).unwrap();
        assert!((f.landing.x_m - d.jump_length_m).abs() < 1e-6, "{} vs {}", f.landing.x_m, d.jump_length_m);
        // At x_L the member ends (rule A), so the EFH there is h (Eq. 20's boundary condition).
        if d.surface_choice != SurfaceChoice::BuildableLine && pop_m_s == 0.0 {
            assert!((f.landing.efh_m() - h).abs() < 1e-4, "EFH {} vs {h}", f.landing.efh_m());
        }
    }

    fn short_slope(efh_m: f64, takeoff_length_m: Option<f64>) -> JumpSpec {
        JumpSpec {
            parent: Parent::Slope { pitch_rad: deg(10.0) },
            approach_length_m: 20.0,
            takeoff_angle_rad: deg(20.0),
            efh_m,
            takeoff_length_m,
            ..JumpSpec::default()
        }
    }

    #[test]
    fn takeoff_length_is_the_self_consistent_one_even_where_4_m_stops_the_rider() {
        // Issue 8.6: a 4 m first guess stops the rider on this short slope, but
        // L_TO = 0.3 s × v(L_TO) has a root near 1.3 m.
        let d = design_jump(&short_slope(0.5, None)).unwrap();
        assert!((d.takeoff_length_m - 1.3).abs() < 0.05, "{}", d.takeoff_length_m);
        assert!((d.takeoff_length_m - TAKEOFF_TIME_S * d.design_speed_m_s).abs() < 1e-6);
        assert_design_path_lands_at_x_l(&d, 0.0, 0.5);
        // And the fixed point agrees with the default design's old iteration to
        // 1e-4 m (its convergence test), here on the default jump.
        let d = design_jump(&JumpSpec::default()).unwrap();
        assert!((d.takeoff_length_m - TAKEOFF_TIME_S * d.design_speed_m_s).abs() < 1e-6);
    }

    /// The checklist's straight-takeoff line of `d` designed from `spec`.
    fn straight_line(spec: &JumpSpec, d: &JumpDesign) -> crate::criteria::Criterion {
        let limits = crate::criteria::Limits { straight_takeoff_min_s: spec.straight_takeoff_s, ..Default::default() };
        let checks = crate::criteria::design_criteria_within(spec, d, &limits).unwrap();
        checks.into_iter().find(|c| c.name == crate::criteria::names::STRAIGHT_TAKEOFF).unwrap()
    }

    #[test]
    fn takeoff_is_sized_to_the_straight_time_asked_and_passes_its_own_check() {
        // `design --straight-takeoff-s 0.5` built 0.3 s and failed its own
        // checklist. Sized by L_TO = t × v(L_TO) (the rider's lip speed on
        // the ramp built), the closed form holds to the search's 1e-8 m, and
        // the design's own checklist passes at t, not at 1.1 t. A longer ramp
        // climbs higher, so the lip speed falls a little as t grows (v(L) is
        // decreasing: Sec. V.A step 1) while L still grows.
        let mut designs: Vec<JumpDesign> = Vec::new();
        for t in [0.3, 0.5, 0.8] {
            let spec = JumpSpec { straight_takeoff_s: t, ..JumpSpec::default() };
            let d = design_jump(&spec).unwrap();
            let v = d.design_speed_m_s;
            assert!((d.takeoff_length_m - t * v).abs() < 1e-6, "t = {t}: {} m at {v} m/s", d.takeoff_length_m);
            let line = straight_line(&spec, &d);
            assert_eq!(line.pass, Some(true), "t = {t}: {line:?}");
            assert!((line.value.unwrap() - t).abs() < 1e-6, "{line:?}");
            let stricter = crate::criteria::Limits { straight_takeoff_min_s: 1.1 * t, ..Default::default() };
            let checks = crate::criteria::design_criteria_within(&spec, &d, &stricter).unwrap();
            let line = checks.iter().find(|c| c.name == crate::criteria::names::STRAIGHT_TAKEOFF).unwrap();
            assert_eq!(line.pass, Some(false), "t = {t} is checked against 1.1 t: {line:?}");
            if let Some(p) = designs.last() {
                assert!(d.takeoff_length_m > p.takeoff_length_m && v < p.design_speed_m_s, "t = {t}");
            }
            designs.push(d);
        }
        // The default is the USTPC 0.3 s: the same design to the bit.
        let d = design_jump(&JumpSpec::default()).unwrap();
        assert_eq!(d.takeoff_length_m.to_bits(), designs[0].takeoff_length_m.to_bits());
    }

    #[test]
    fn a_given_design_speed_sizes_the_takeoff_at_that_speed() {
        // The checklist holds the takeoff to the design speed; with
        // --design-speed-m-s 18 the takeoff was sized at the slide's 15.9 m/s
        // lip speed (4.77 m) and failed its own check at 0.27 s.
        for (v, t) in [(18.0, 0.3), (12.0, 0.3), (18.0, 0.5)] {
            let spec = JumpSpec { design_speed_override_m_s: Some(v), straight_takeoff_s: t, ..JumpSpec::default() };
            let d = design_jump(&spec).unwrap();
            assert_eq!(d.takeoff_length_m, t * v, "{v} m/s, {t} s");
            let line = straight_line(&spec, &d);
            assert_eq!(line.pass, Some(true), "{v} m/s, {t} s: {line:?}");
        }
        // A length given is built as given, whatever the time.
        let spec = JumpSpec { takeoff_length_m: Some(4.0), straight_takeoff_s: 0.8, ..JumpSpec::default() };
        assert_eq!(design_jump(&spec).unwrap().takeoff_length_m, 4.0);
    }

    #[test]
    fn a_straight_time_out_of_range_is_refused_by_name() {
        for t in [0.0, 2.5, f64::NAN] {
            let e = JumpSpec { straight_takeoff_s: t, ..JumpSpec::default() }.validate().unwrap_err();
            assert!(e.to_string().contains("straight_takeoff_s"), "{t}: {e}");
        }
    }

    #[test]
    fn member_search_skips_the_stretch_where_no_member_exists() {
        // Issue 8.6: with h = 1 m near the lip of this slow jump, E < h (Eq. 20 has
        // no member there); the search used to start there and fail on NaN.
        for h in [0.5, 1.0, 1.5] {
            let d = design_jump(&short_slope(h, Some(1.2971))).unwrap_or_else(|e| panic!("h = {h}: {e}"));
            assert_design_path_lands_at_x_l(&d, 0.0, h);
        }
        // Low design speeds (1–4 m/s, inside the stated 1–60 m/s range).
        for v in [1.0, 2.0, 3.0, 4.0] {
            let d = design_jump(&JumpSpec { design_speed_override_m_s: Some(v), ..JumpSpec::default() })
                .unwrap_or_else(|e| panic!("{v} m/s: {e}"));
            assert_eq!(d.design_speed_m_s, v);
            assert_design_path_lands_at_x_l(&d, 0.0, 1.0);
        }
    }

    #[test]
    fn negative_design_pops_are_designed() {
        // Issue 8.6: every negative design pop used to fail. A rider who pops down at
        // the design speed lands at x_L on the built landing.
        for pop in [-0.5, -1.0, -2.6, -3.0] {
            let d = design_jump(&JumpSpec { design_pop_m_s: pop, ..JumpSpec::default() })
                .unwrap_or_else(|e| panic!("pop {pop}: {e}"));
            assert_design_path_lands_at_x_l(&d, pop, 1.0);
            // Up to x_L the landing is the member: EFH h by Eq. 14 for the no-pop jumps.
            let x = 0.5 * (d.efh_edge_x_from_lip_m + d.jump_length_m);
            let p = d.landing_from_lip.eval(x);
            let e = efh_eq14_m(x, p.y_m, p.slope, d.takeoff_angle_rad).unwrap();
            assert!((e - 1.0).abs() < 1e-3, "pop {pop}: EFH {e} at {x}");
        }
    }

    #[test]
    fn buildable_line_rule_is_built_not_silently_replaced() {
        // The Fig. 11 rule on the default jump: near the lip the buildable line meets
        // the ground at once (no room for a bucket), so the bracket [lip, ground]
        // did not change sign and the design silently fell back to the EFH rule.
        let a = design_jump(&JumpSpec::default()).unwrap();
        let b = design_jump(&JumpSpec { landing_rule: LandingRule::BuildableLineToDesignPath, ..JumpSpec::default() })
            .unwrap();
        assert_eq!(b.surface_choice, SurfaceChoice::BuildableLine);
        // The bucket starts exactly where the design path lands (the rule's definition).
        assert!((b.bucket_start_x_from_lip_m - b.jump_length_m).abs() < 1e-6);
        // Cheaper than the EFH rule (Fig. 11's point).
        assert!(b.snow_area_m2 < a.snow_area_m2, "{} vs {}", b.snow_area_m2, a.snow_area_m2);
        assert_design_path_lands_at_x_l(&b, 0.0, 1.0);
    }

    /// A terrain like the 15° slope with 0.5 m bumps of issue 8: the design rider
    /// leaves the snow at a crest 40 m down (above ~11 m/s, v²κ > g cos α).
    fn bumpy_terrain() -> Arc<dyn Profile> {
        use crate::surfaces::{MeasuredProfile, SmoothingOptions};
        let y = |x: f64| -x * deg(15.0).tan() - 0.5 * (2.0 * std::f64::consts::PI * x / 15.0).sin();
        let pts: Vec<(f64, f64)> = (0..=3000).map(|i| i as f64 * 0.1).map(|x| (x, y(x))).collect();
        Arc::new(MeasuredProfile::fit(&pts, &SmoothingOptions::default()).unwrap())
    }

    #[test]
    fn a_rider_who_leaves_the_snow_before_the_lip_is_never_a_silent_0_g() {
        let spec = JumpSpec { parent: Parent::Terrain(bumpy_terrain()), ..JumpSpec::default() };
        // The design speed depends on it: an error with the place.
        match design_jump(&spec).unwrap_err() {
            Error::LeavesSnowBeforeLip { x_m, before_lip_m, speed_m_s } => {
                assert!((x_m - 39.6).abs() < 1.0 && before_lip_m > 30.0 && speed_m_s > 10.0, "{x_m} {speed_m_s}");
            }
            e => panic!("{e}"),
        }
        // With the design speed given: designed, the place reported, and the
        // transition's peak measured (not 0 g).
        let d = design_jump(&JumpSpec { design_speed_override_m_s: Some(16.0), ..spec }).unwrap();
        let l = d.left_snow_before_lip.expect("the crest is reported");
        assert!((l.x_m - 39.6).abs() < 1.0);
        assert!(d.transition_peak_normal_g > 2.0, "{}", d.transition_peak_normal_g);
    }
}
