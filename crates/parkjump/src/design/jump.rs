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
//!    the takeoff. A takeoff length of 0.3 s × design speed (the USTPC
//!    guideline) and a clothoid–circle–clothoid transition sized at the
//!    design speed are found by bounded fixed-point iteration.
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
//!    [`MIN_TAKEOFF_ANGLE_RAD`]; failing that, [`Error::Infeasible`] says by
//!    how much to relax which constraint.
//!
//! # Snow
//! The cross-section is the area between the jump surface and the ground
//! from the start of the transition to where the bucket rejoins the ground
//! (m² per metre of width). Widths, for the volume (prismatic: vertical
//! sides, the side slopes of the pile are not counted):
//! * transition and takeoff: the takeoff width w_T;
//! * from the lip to the design landing point x_L: growing linearly from w_T
//!   to 3 w_T (Sec. II.B: the sideways miss is the jump distance times the
//!   ratio of sideways to downhill takeoff velocity, so it grows linearly
//!   with x; the guideline asks for 3 w_T at the design landing point);
//! * beyond x_L to the end of the bucket: 3 w_T + 2 (x − x_L) tan 10° (the
//!   guideline's 10° outward taper on each side).

use crate::conditions::Conditions;
use crate::design::efh_surface::{constant_efh_surface, efh_drag_free_m, EfhSurface, EfhSurfaceSpec, EfhTarget};
use crate::error::{finite, positive, within, Error, Result};
use crate::motion::flight::{fly, FlightOptions, Launch};
use crate::motion::slide::{slide, SlideOptions};
use crate::numerics::ode::OdeOptions;
use crate::numerics::quadrature::simpson;
use crate::numerics::root::brent;
use crate::surfaces::{Piecewise, PiecewiseBuilder, Profile, SurfacePoint};
use serde::Serialize;
use std::sync::Arc;

/// Lowest takeoff angle the space-box search goes down to, rad (3°): below it
/// the constant-EFH funnel hugs the lip and the "jump" is a roller.
pub const MIN_TAKEOFF_ANGLE_RAD: f64 = 3.0 * std::f64::consts::PI / 180.0;
/// Step by which the takeoff angle is lowered to fit a space box, rad (1°).
pub const TAKEOFF_ANGLE_STEP_RAD: f64 = std::f64::consts::PI / 180.0;
/// Farthest a landing search looks from the lip, m (no park jump is longer).
pub const MAX_LANDING_X_M: f64 = 300.0;
/// Scan step for line/path–ground intersections before Brent refines, m.
const SCAN_STEP_M: f64 = 0.5;
/// Root tolerance in x, m.
const X_TOL_M: f64 = 1e-10;
/// Fixed-point iterations for the takeoff length and transition sizing (each
/// converges geometrically; 30 is far more than the 4–6 needed).
const MAX_FIXED_POINT_ITERATIONS: usize = 30;
/// Convergence of the takeoff length fixed point, m.
const TAKEOFF_LENGTH_TOL_M: f64 = 1e-4;
/// Deepest the designed surface may dip below the ground before the design is
/// refused as needing a cut, m (1 cm: grooming tolerance, not excavation).
const MAX_CUT_M: f64 = 0.01;
/// USTPC: the takeoff should be at least this long in time at the design speed, s.
pub const TAKEOFF_TIME_S: f64 = 0.3;
/// Run-out drawn past the bucket in the landing profile, m (for flights of
/// popped riders that overshoot).
const RUN_OUT_M: f64 = 60.0;
/// Guideline: landing width over takeoff width at the design landing point (Sec. II.B).
pub const LANDING_WIDTH_FACTOR: f64 = 3.0;
/// Guideline: outward taper of each side beyond the design landing point, rad (10°).
pub const LANDING_TAPER_RAD: f64 = 10.0 * std::f64::consts::PI / 180.0;

/// The ground the jump is built on.
#[derive(Debug, Clone)]
pub enum Parent {
    /// A straight parent slope of pitch `pitch_rad` (rad, positive descending)
    /// through (0, 0): y = −x tan(pitch).
    Slope {
        /// θ_P, rad, positive downhill.
        pitch_rad: f64,
    },
    /// A measured (or any) terrain profile y(x) in the ground frame, with the
    /// start of the approach at x = 0 (the approach follows it). The bucket is
    /// joined to the terrain's tangent line where the landing line meets it,
    /// then follows the terrain: exact on a straight stretch, a small step
    /// where the terrain curves within the bucket.
    Terrain(Arc<dyn Profile>),
}

impl Parent {
    fn y(&self, x: f64) -> f64 {
        match self {
            Self::Slope { pitch_rad } => -x * pitch_rad.tan(),
            Self::Terrain(p) => p.height_m(x),
        }
    }
    fn slope(&self, x: f64) -> f64 {
        match self {
            Self::Slope { pitch_rad } => -pitch_rad.tan(),
            Self::Terrain(p) => p.slope(x),
        }
    }
}

/// The transition from the approach to the takeoff ramp.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum TransitionSpec {
    /// A circular arc of `radius_m` (m), the paper's standard geometry.
    Circular {
        /// R, m.
        radius_m: f64,
    },
    /// Clothoid (curvature 0 → 1/R, turning a quarter of the total turn),
    /// circle of radius R (half the turn), clothoid (1/R → 0, a quarter),
    /// with R the smallest radius for which the design rider's total normal
    /// acceleration (g cosα + κv²)/g stays under `max_normal_accel_g`.
    ClothoidCircleClothoid {
        /// Limit on N/(mg) in the transition (> 1).
        max_normal_accel_g: f64,
    },
}

/// A rectangle the landing must fit in (Sec. V), lip frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpaceBox {
    /// x_S: the bucket must rejoin the ground by this x from the lip, m.
    pub max_x_m: f64,
    /// Deepest snow allowed anywhere, m (`None`: no limit).
    pub max_snow_depth_m: Option<f64>,
}

/// Which member of the constant-EFH family to build.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum LandingRule {
    /// The lowest member that meets the design path at a slope no steeper
    /// than the buildable limit, with room for the bucket after it: EFH = h
    /// for every drag-free landing up to the design speed.
    EfhToDesignPath,
    /// Fig. 11: the member whose buildable-limit tangent line carries the
    /// design path's landing (the line from the member's 30° point meets the
    /// path where the bucket starts). Cheaper; EFH rises above h along the
    /// straight part (the paper's Fig. 11b).
    BuildableLineToDesignPath,
}

/// Everything needed to design a jump. SI units, radians, pitches positive.
#[derive(Debug, Clone)]
pub struct JumpSpec {
    /// The ground.
    pub parent: Parent,
    /// L_A, along the parent from the start (at rest) to the transition, m.
    pub approach_length_m: f64,
    /// Give the start by its height above the lip instead, m: the approach
    /// length is then solved for (bounded Brent) and `approach_length_m` ignored.
    pub start_height_above_lip_m: Option<f64>,
    /// The transition.
    pub transition: TransitionSpec,
    /// θ_T, rad, positive rising, in (0, 60°].
    pub takeoff_angle_rad: f64,
    /// L_TO along the ramp, m; `None`: 0.3 s × design speed (USTPC).
    pub takeoff_length_m: Option<f64>,
    /// Design EFH h, m (USTPC criterion 1.5 m; the paper designs for 1.0 m).
    pub efh_m: f64,
    /// (low, high) kinetic friction μ; the design speed uses the low end.
    pub friction_range: (f64, f64),
    /// (low, high) C_dA, m²; the design speed uses the low end (tucked).
    pub cda_range_m2: (f64, f64),
    /// Mass, air density, lift, wind, g (its friction and C_dA are ignored).
    pub rider: Conditions,
    /// Steepest groomable pitch, rad (30° without a winch, Sec. V).
    pub buildable_pitch_rad: f64,
    /// Limit on N/(mg) in the bucket (> 1). Default 3: the 2 g radial limit
    /// the paper uses for transitions (Fig. 6a) plus gravity; no one lands in
    /// the bucket, so a total of 3 g is the same comfort as the approach.
    pub landing_transition_max_normal_g: f64,
    /// Takeoff width w_T, m.
    pub takeoff_width_m: f64,
    /// Optional space restriction.
    pub space_box: Option<SpaceBox>,
    /// (lowest, highest) pop speed, m/s (McNeil: −2.6 to +1.2).
    pub pop_range_m_s: (f64, f64),
    /// Build-sheet station spacing, m.
    pub station_spacing_m: f64,
    /// Which family member to build.
    pub landing_rule: LandingRule,
    /// Pop included in the maximum-design-speed path, m/s (Eq. 12). 0 (default)
    /// is the paper's rule; the top of the pop range (e.g. 1.2) extends the
    /// constant-EFH landing so that a rider who pops at the design speed still
    /// lands on it.
    pub design_pop_m_s: f64,
    /// Use this design speed (m/s) instead of the slide's lip speed, e.g. the
    /// paper's round 15.0 m/s (Fig. 11); `None` (default): computed.
    pub design_speed_override_m_s: Option<f64>,
}

impl Default for JumpSpec {
    /// The Sec. V example: 15° parent, 100 m approach, R = 15 m circular
    /// transition, θ_T = 25°, h = 1 m, 4 m takeoff width.
    fn default() -> Self {
        Self {
            parent: Parent::Slope { pitch_rad: 15f64.to_radians() },
            approach_length_m: 100.0,
            start_height_above_lip_m: None,
            transition: TransitionSpec::Circular { radius_m: 15.0 },
            takeoff_angle_rad: 25f64.to_radians(),
            takeoff_length_m: None,
            efh_m: 1.0,
            friction_range: (0.04, 0.12),
            cda_range_m2: (0.279, 0.836),
            rider: Conditions::default(),
            buildable_pitch_rad: 30f64.to_radians(),
            landing_transition_max_normal_g: 3.0,
            takeoff_width_m: 4.0,
            space_box: None,
            pop_range_m_s: (-2.6, 1.2),
            station_spacing_m: 1.0,
            landing_rule: LandingRule::EfhToDesignPath,
            design_pop_m_s: 0.0,
            design_speed_override_m_s: None,
        }
    }
}

fn range(field: &'static str, r: (f64, f64), lo: f64, hi: f64, unit: &str) -> Result<()> {
    within(field, r.0, lo, hi, unit)?;
    within(field, r.1, lo, hi, unit)?;
    if r.1 < r.0 {
        return Err(Error::OutOfRange {
            field,
            value: r.1,
            limit: format!("the high end must not be below the low end {}", r.0),
        });
    }
    Ok(())
}

impl JumpSpec {
    /// Checks every input without solving anything.
    ///
    /// # Errors
    /// [`Error::NotFinite`]/[`Error::OutOfRange`] naming the field and value;
    /// [`Error::Infeasible`] if the takeoff does not rise relative to the approach.
    pub fn validate(&self) -> Result<()> {
        if let Parent::Slope { pitch_rad } = self.parent {
            within("parent pitch_deg", pitch_rad.to_degrees(), 0.5, 45.0, "°")?;
        }
        positive("approach_length_m", self.approach_length_m)?;
        if let Some(h) = self.start_height_above_lip_m {
            within("start_height_above_lip_m", h, 0.1, 500.0, " m")?;
        }
        match self.transition {
            TransitionSpec::Circular { radius_m } => within("transition radius_m", radius_m, 1.0, 200.0, " m")?,
            TransitionSpec::ClothoidCircleClothoid { max_normal_accel_g } => {
                within("transition max_normal_accel_g", max_normal_accel_g, 1.2, 10.0, " g")?
            }
        };
        let t = finite("takeoff_angle_rad", self.takeoff_angle_rad)?;
        let approach = match &self.parent {
            Parent::Slope { pitch_rad } => *pitch_rad,
            Parent::Terrain(_) => 0.0,
        };
        if t <= -approach {
            return Err(Error::Infeasible(format!(
                "the takeoff angle {:.2}° does not rise relative to the approach pitch {:.2}°: the takeoff must rise",
                t.to_degrees(),
                approach.to_degrees()
            )));
        }
        within("takeoff_deg", t.to_degrees(), 1.0, 60.0, "°")?;
        if let Some(l) = self.takeoff_length_m {
            within("takeoff_length_m", l, 0.0, 50.0, " m")?;
        }
        within("efh_m", self.efh_m, 0.01, 5.0, " m")?;
        range("friction_range", self.friction_range, 0.0, 1.0, "")?;
        range("cda_range_m2", self.cda_range_m2, 0.0, 5.0, " m²")?;
        self.rider.validate()?;
        within("buildable_pitch_deg", self.buildable_pitch_rad.to_degrees(), 5.0, 60.0, "°")?;
        within("landing_transition_max_normal_g", self.landing_transition_max_normal_g, 1.2, 10.0, " g")?;
        within("takeoff_width_m", self.takeoff_width_m, 0.1, 50.0, " m")?;
        if let Some(b) = self.space_box {
            positive("space_box max_x_m", b.max_x_m)?;
            if let Some(d) = b.max_snow_depth_m {
                positive("space_box max_snow_depth_m", d)?;
            }
        }
        range("pop_range_m_s", self.pop_range_m_s, -5.0, 5.0, " m/s")?;
        within("design_pop_m_s", self.design_pop_m_s, -3.0, 3.0, " m/s")?;
        within("station_spacing_m", self.station_spacing_m, 0.05, 50.0, " m")?;
        if let Some(v) = self.design_speed_override_m_s {
            within("design_speed_override_m_s", v, 1.0, 60.0, " m/s")?;
        }
        Ok(())
    }

    fn design_conditions(&self) -> Conditions {
        Conditions { friction: self.friction_range.0, cda_m2: self.cda_range_m2.0, ..self.rider }
    }
}

/// A straight line y = y0 + slope (x − x0) on [x0, x1].
#[derive(Debug, Clone, Copy)]
struct Line {
    x0: f64,
    x1: f64,
    y0: f64,
    slope: f64,
}

impl Profile for Line {
    fn x_start_m(&self) -> f64 {
        self.x0
    }
    fn x_end_m(&self) -> f64 {
        self.x1
    }
    fn eval(&self, x: f64) -> SurfacePoint {
        SurfacePoint { y_m: self.y0 + self.slope * (x - self.x0), slope: self.slope, curvature_per_m: 0.0 }
    }
}

#[derive(Debug, Clone)]
struct Part {
    x0: f64,
    x1: f64,
    dx: f64,
    dy: f64,
    profile: Arc<dyn Profile>,
}

/// Profiles laid end to end in x, each shifted by (dx, dy): the whole jump
/// surface. Beyond its ends it continues as its first/last piece does.
#[derive(Debug, Clone)]
pub struct JoinedProfile {
    parts: Vec<Part>,
}

impl JoinedProfile {
    fn new() -> Self {
        Self { parts: Vec::new() }
    }
    fn push(&mut self, x0: f64, x1: f64, dx: f64, dy: f64, profile: Arc<dyn Profile>) {
        if x1 > x0 {
            self.parts.push(Part { x0, x1, dx, dy, profile });
        }
    }
    /// The same surface moved by (dx, dy), m.
    pub fn shifted(&self, dx: f64, dy: f64) -> Self {
        let parts = self
            .parts
            .iter()
            .map(|p| Part { x0: p.x0 + dx, x1: p.x1 + dx, dx: p.dx + dx, dy: p.dy + dy, profile: p.profile.clone() })
            .collect();
        Self { parts }
    }
    fn part(&self, x: f64) -> &Part {
        let i = self.parts.partition_point(|p| p.x1 < x).min(self.parts.len() - 1);
        &self.parts[i]
    }
}

impl Profile for JoinedProfile {
    fn x_start_m(&self) -> f64 {
        self.parts[0].x0
    }
    fn x_end_m(&self) -> f64 {
        self.parts[self.parts.len() - 1].x1
    }
    fn eval(&self, x: f64) -> SurfacePoint {
        let p = self.part(x);
        let mut s = p.profile.eval(x - p.dx);
        s.y_m += p.dy;
        s
    }
    fn breakpoints_m(&self) -> Vec<f64> {
        let mut out = Vec::new();
        for (i, p) in self.parts.iter().enumerate() {
            if i > 0 {
                out.push(p.x0);
            }
            out.extend(p.profile.breakpoints_m().into_iter().map(|b| b + p.dx).filter(|&b| b > p.x0 && b < p.x1));
        }
        out
    }
}

/// Which boundary condition fixed the chosen member.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum SurfaceChoice {
    /// The member reaches the buildable pitch exactly on the design path.
    BuildableLimit,
    /// The design path meets the ground (or the room the bucket needs) before
    /// the member reaches the buildable pitch: the member that meets the path
    /// where the bucket can just start.
    ParentSlope,
    /// [`LandingRule::BuildableLineToDesignPath`]: the member's buildable
    /// tangent line carries the design landing.
    BuildableLine,
}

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

/// One build-sheet station, ground frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BuildRow {
    /// x from the start of the approach, m.
    pub x_m: f64,
    /// Parent ground height, m.
    pub ground_y_m: f64,
    /// Finished snow surface height, m.
    pub surface_y_m: f64,
    /// surface − ground, m (negative would be a cut).
    pub snow_depth_m: f64,
    /// Width of the snow there (see the module docs), m.
    pub width_m: f64,
    /// Which part of the jump the station is on (the part that starts there, at a landmark).
    pub part: JumpPart,
}

/// The parts of a jump along the build sheet, in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum JumpPart {
    /// The curved transition from the approach.
    Transition,
    /// The straight takeoff ramp (starts where the transition ends).
    Takeoff,
    /// The lip: the top of the takeoff, then the short drop to the landing.
    Lip,
    /// The constant-EFH landing surface.
    ConstantEfhLanding,
    /// The straight landing at (at most) the buildable pitch after it.
    StraightLanding,
    /// The landing transition back to the ground.
    Bucket,
    /// Where the bucket rejoins the ground.
    RunOut,
}

impl std::fmt::Display for JumpPart {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Transition => "transition",
            Self::Takeoff => "takeoff",
            Self::Lip => "lip",
            Self::ConstantEfhLanding => "constant-EFH landing",
            Self::StraightLanding => "straight landing",
            Self::Bucket => "bucket",
            Self::RunOut => "run-out",
        })
    }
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
    /// Takeoff width, m.
    pub takeoff_width_m: f64,
}

/// Geometry of approach + transition + takeoff, ground frame.
struct Takeoff {
    profile: JoinedProfile,
    transition_start_x: f64,
    lip: (f64, f64),
    radius: f64,
    length: f64,
}

fn build_takeoff(spec: &JumpSpec, theta: f64, radius: f64, length: f64) -> Result<Takeoff> {
    let (x0, y0, a0, approach): (f64, f64, f64, Option<Arc<dyn Profile>>) = match &spec.parent {
        Parent::Slope { pitch_rad } => {
            let l = spec.approach_length_m;
            (l * pitch_rad.cos(), -l * pitch_rad.sin(), -pitch_rad, None)
        }
        Parent::Terrain(p) => {
            let f = |x: f64| p.arc_length_m(0.0, x) - spec.approach_length_m;
            let hi = spec.approach_length_m;
            let x = brent(f, 0.0, hi, f(0.0), f(hi), X_TOL_M)?;
            (x, p.height_m(x), p.angle_rad(x), Some(p.clone()))
        }
    };
    let mut b = match approach {
        None => PiecewiseBuilder::new(0.0, 0.0, a0).line(spec.approach_length_m),
        Some(_) => PiecewiseBuilder::new(x0, y0, a0),
    };
    match spec.transition {
        TransitionSpec::Circular { .. } => b = b.arc_to_angle(radius, theta),
        TransitionSpec::ClothoidCircleClothoid { .. } => {
            let turn = theta - a0;
            let lc = radius * turn / 2.0;
            b = b.clothoid(lc, 1.0 / radius).arc_to_angle(radius, a0 + 0.75 * turn).clothoid(lc, 0.0);
        }
    }
    if length > 0.0 {
        b = b.line(length);
    }
    let lip = b.point_m();
    let pw: Piecewise = b.build()?;
    let mut profile = JoinedProfile::new();
    if let Some(t) = approach {
        profile.push(0.0, x0, 0.0, 0.0, t);
    }
    let start = if profile.parts.is_empty() { 0.0 } else { x0 };
    profile.push(start, lip.0, 0.0, 0.0, Arc::new(pw));
    Ok(Takeoff { profile, transition_start_x: x0, lip, radius, length })
}

/// Slides the design rider to the lip: (lip speed, peak N/mg in the transition).
fn lip_speed(spec: &JumpSpec, t: &Takeoff) -> Result<(f64, f64)> {
    let c = spec.design_conditions();
    let s = slide(&t.profile, 0.0, 0.0, &c, &SlideOptions::default())?;
    let peak = s
        .peak_between(&t.profile, t.transition_start_x, t.lip.0, |p| p.normal_accel_g)
        .map_or(0.0, |p| p.normal_accel_g);
    Ok((s.end_speed_m_s(), peak))
}

/// Design speed and the takeoff geometry, with the fixed points of the
/// takeoff length (0.3 s × v) and the clothoid transition radius.
fn size_takeoff(spec: &JumpSpec, theta: f64) -> Result<(Takeoff, f64, f64)> {
    let mut radius = match spec.transition {
        TransitionSpec::Circular { radius_m } => radius_m,
        TransitionSpec::ClothoidCircleClothoid { max_normal_accel_g } => {
            // First guess: frictionless speed down the approach's drop.
            let c = spec.design_conditions();
            let pitch = match spec.parent {
                Parent::Slope { pitch_rad } => pitch_rad,
                Parent::Terrain(ref p) => -p.angle_rad(0.0),
            };
            let v2 = c.straight_slope_speed_sq(pitch, 0.0, spec.approach_length_m).max(1.0);
            v2 / (c.gravity_m_s2 * (max_normal_accel_g - 1.0))
        }
    };
    let mut length = spec.takeoff_length_m.unwrap_or(4.0);
    for _ in 0..MAX_FIXED_POINT_ITERATIONS {
        let t = build_takeoff(spec, theta, radius, length)?;
        let (v, peak) = lip_speed(spec, &t)?;
        let mut done = true;
        if spec.takeoff_length_m.is_none() {
            let l = TAKEOFF_TIME_S * v;
            done &= (l - length).abs() < TAKEOFF_LENGTH_TOL_M;
            length = l;
        }
        if let TransitionSpec::ClothoidCircleClothoid { max_normal_accel_g: n } = spec.transition {
            if peak > n * (1.0 + 1e-4) || peak < n * (1.0 - 2e-2) {
                // N/mg ≈ cosα + v²/(gR): scale R by the excess of the radial part.
                radius *= ((peak - 1.0).max(0.05) / (n - 1.0)).clamp(0.5, 2.0);
                done = false;
            }
        }
        if done {
            return Ok((t, spec.design_speed_override_m_s.unwrap_or(v), peak));
        }
    }
    Err(Error::NoSolution {
        what: "takeoff sizing",
        reason: format!(
            "the takeoff length / transition radius did not settle in {MAX_FIXED_POINT_ITERATIONS} iterations \
             (last L_TO = {length:.3} m, R = {radius:.3} m)"
        ),
    })
}

/// The jump in the lip frame while the member is searched for.
struct LipFrame<'a> {
    parent: &'a Parent,
    lip: (f64, f64),
    v: f64,
    tan_t: f64,
    cos2_t: f64,
    /// The design path's launch (with the design pop, Eq. 12): speed, tan and cos² of its angle.
    path_v: f64,
    path_tan: f64,
    path_cos2: f64,
    h: f64,
    g: f64,
    n_max: f64,
}

/// The straight continuation and the bucket from a point on the landing.
#[derive(Debug, Clone, Copy)]
struct Tail {
    /// Where the straight line meets the ground, m.
    corner_x: f64,
    radius: f64,
    speed: f64,
    start_x: f64,
    ground_pitch: f64,
}

impl LipFrame<'_> {
    fn ground(&self, x: f64) -> f64 {
        self.parent.y(self.lip.0 + x) - self.lip.1
    }
    fn ground_slope(&self, x: f64) -> f64 {
        self.parent.slope(self.lip.0 + x)
    }
    fn path(&self, x: f64) -> f64 {
        x * self.path_tan - self.g * x * x / (2.0 * self.path_v * self.path_v * self.path_cos2)
    }
    /// Where the design path drops below the ramp line y = x tan θ_T, m (0
    /// without pop; later with a positive pop, which launches above the ramp line).
    fn path_above_ramp_until_x(&self) -> f64 {
        let rise = self.path_tan - self.tan_t;
        if rise <= 0.0 {
            0.0
        } else {
            2.0 * self.path_v * self.path_v * self.path_cos2 * rise / self.g
        }
    }
    /// Energy height E = v²/2g of the drag-free jump through (x, y), m.
    fn energy(&self, x: f64, y: f64) -> f64 {
        x * x / (4.0 * self.cos2_t * (x * self.tan_t - y)) - y
    }
    /// Eq. 20 tangent angle of the member through (x, y), rad (NaN if none).
    fn member_angle(&self, x: f64, y: f64) -> f64 {
        let e = self.energy(x, y);
        (2.0 * y / x - self.tan_t).atan() + (self.h / e).sqrt().asin()
    }
    /// First x > x0 where `f` (positive at x0) turns ≤ 0, refined.
    fn first_crossing(&self, x0: f64, f: impl Fn(f64) -> f64) -> Result<f64> {
        let (mut a, mut fa) = (x0, f(x0));
        while a < MAX_LANDING_X_M {
            let b = a + SCAN_STEP_M;
            let fb = f(b);
            if fb <= 0.0 {
                return brent(&f, a, b, fa, fb, X_TOL_M);
            }
            (a, fa) = (b, fb);
        }
        Err(Error::Infeasible(format!("no crossing of the parent ground within {MAX_LANDING_X_M} m of the lip")))
    }
    /// Where the design path meets the ground, m from the lip.
    fn path_ground_x(&self) -> Result<f64> {
        self.first_crossing(1e-6, |x| self.path(x) - self.ground(x))
    }
    /// Drag-free speed of the design rider along a surface of pitch `pitch`
    /// just after landing at path point x, m/s: v_J cos(θ_J − θ_L).
    fn speed_after_landing(&self, x: f64, pitch: f64) -> f64 {
        let y = self.path(x);
        let vj = (self.path_v * self.path_v - 2.0 * self.g * y).sqrt();
        let theta_j = (2.0 * y / x - self.path_tan).atan();
        vj * (theta_j + pitch).cos().max(0.0)
    }
    /// The straight line from (x0, y0) at `pitch` to the ground and the
    /// bucket fillet, sized at `speed0` (m/s) there.
    fn tail(&self, x0: f64, y0: f64, pitch: f64, speed0: f64) -> Result<Tail> {
        let line = |x: f64| y0 - pitch.tan() * (x - x0);
        let corner_x =
            if line(x0) <= self.ground(x0) { x0 } else { self.first_crossing(x0, |x| line(x) - self.ground(x))? };
        let ground_pitch = -self.ground_slope(corner_x).atan();
        let turn = pitch - ground_pitch;
        if turn <= 0.0 {
            return Err(Error::Infeasible(format!(
                "the landing at x = {x0:.2} m from the lip descends at {:.2}°, no steeper than the parent \
                 ({:.2}°): it would need a convex roll-over, not a bucket; use a steeper h or takeoff angle",
                pitch.to_degrees(),
                ground_pitch.to_degrees()
            )));
        }
        let drop = (y0 - line(corner_x)).max(0.0);
        let speed = (speed0 * speed0 + 2.0 * self.g * drop).sqrt();
        let radius = speed * speed / (self.g * (self.n_max - ground_pitch.cos()));
        let d = radius * (turn / 2.0).tan();
        Ok(Tail { corner_x, radius, speed, start_x: corner_x - d * pitch.cos(), ground_pitch })
    }
    /// Tail after the member through the path point at x (tangent continuation).
    fn tail_from_path(&self, x: f64) -> Result<Tail> {
        let y = self.path(x);
        let pitch = -self.member_angle(x, y);
        self.tail(x, y, pitch, self.speed_after_landing(x, pitch))
    }
}

/// The chosen member and its landing.
struct Choice {
    choice: SurfaceChoice,
    jump_length: f64,
    member_end: (f64, f64),
    continuation_from: (f64, f64),
    pitch: f64,
    tail: Tail,
}

fn choose_member(f: &LipFrame, rule: LandingRule, buildable: f64) -> Result<Choice> {
    let xg = f.path_ground_x()?;
    // Members exist only through points below the ramp line: a popped design
    // path starts above it and crosses it at x* (Eq. 13 against y = x tan θ_T).
    let lo = 1e-3 + f.path_above_ramp_until_x();
    // Room for the bucket after the path point at x: > 0 when it fits.
    let room = |x: f64| f.tail_from_path(x).map_or(-1.0, |t| t.start_x - x);
    // The landing x closest to `hi` (at most `hi`) after which the bucket fits.
    // Walk back toward the lip in SCAN_STEP_M steps (near the lip the member
    // through a path point may not exist, so `room` is not continuous there),
    // then refine the last step with Brent.
    let fit = |hi: f64| -> Result<f64> {
        let b = room(hi);
        if b >= 0.0 {
            return Ok(hi);
        }
        let n = ((hi - lo) / SCAN_STEP_M).ceil().max(1.0) as usize;
        let mut prev = (hi, b);
        for i in 1..=n {
            let x = (hi - i as f64 * SCAN_STEP_M).max(lo);
            let r = room(x);
            if r >= 0.0 {
                let root = brent(room, x, prev.0, r, prev.1, X_TOL_M)?;
                return Ok(if room(root) >= 0.0 { root } else { x });
            }
            prev = (x, r);
        }
        Err(Error::Infeasible(format!(
            "the bucket does not fit after any landing between the lip and x = {hi:.2} m: the design EFH h = {} m \
             puts the landing too close to the ground below the lip at {:.2} m/s; lower h, lower the takeoff angle \
             or raise landing_transition_max_normal_g ({} g)",
            f.h, f.v, f.n_max
        )))
    };
    let on_path = |x: f64| f.member_angle(x, f.path(x)) + buildable;
    let x30 = if on_path(xg) < 0.0 { Some(brent(on_path, lo, xg, on_path(lo), on_path(xg), X_TOL_M)?) } else { None };
    if rule == LandingRule::BuildableLineToDesignPath {
        // The landing x_F on the buildable line with the bucket just fitting.
        let room_line = |xf: f64| {
            let y = f.path(xf);
            f.tail(xf, y, buildable, f.speed_after_landing(xf, buildable)).map_or(-1.0, |t| t.start_x - xf)
        };
        let (a, b) = (room_line(lo), room_line(xg));
        if a > 0.0 && b < 0.0 {
            let xf = brent(room_line, lo, xg, a, b, X_TOL_M)?;
            let yf = f.path(xf);
            let t = buildable.tan();
            // Point q on that line where the member through it is at the buildable pitch.
            let g = |q: f64| f.member_angle(q, yf + t * (xf - q)) + buildable;
            let (ga, gb) = (g(lo), g(xf));
            if ga > 0.0 && gb < 0.0 {
                let q = brent(g, lo, xf, ga, gb, X_TOL_M)?;
                let yq = yf + t * (xf - q);
                let tail = f.tail(xf, yf, buildable, f.speed_after_landing(xf, buildable))?;
                return Ok(Choice {
                    choice: SurfaceChoice::BuildableLine,
                    jump_length: xf,
                    member_end: (q, yq),
                    continuation_from: (q, yq),
                    pitch: buildable,
                    tail,
                });
            }
        }
        // Otherwise the path already meets members below the limit: rule A.
    }
    let (x, choice) = match x30 {
        Some(x30) if room(x30) >= 0.0 => (x30, SurfaceChoice::BuildableLimit),
        Some(x30) => (fit(x30)?, SurfaceChoice::ParentSlope),
        None => (fit(xg)?, SurfaceChoice::ParentSlope),
    };
    let y = f.path(x);
    let tail = f.tail_from_path(x)?;
    Ok(Choice {
        choice,
        jump_length: x,
        member_end: (x, y),
        continuation_from: (x, y),
        pitch: -f.member_angle(x, y),
        tail,
    })
}

impl JumpDesign {
    /// Where each part of the jump starts, ground-frame x, m, in order.
    pub fn landmarks_x_m(&self) -> Vec<(JumpPart, f64)> {
        let lx = self.lip_m.0;
        vec![
            (JumpPart::Transition, self.transition_start_x_m),
            (JumpPart::Takeoff, lx - self.takeoff_length_m * self.takeoff_angle_rad.cos()),
            (JumpPart::Lip, lx),
            (JumpPart::ConstantEfhLanding, lx + self.efh_edge_x_from_lip_m),
            (JumpPart::StraightLanding, lx + self.efh_end_x_from_lip_m),
            (JumpPart::Bucket, lx + self.bucket_start_x_from_lip_m),
            (JumpPart::RunOut, lx + self.bucket_end_x_from_lip_m),
        ]
    }
    /// Parent ground height at ground-frame x, m.
    pub fn ground_y_m(&self, x_m: f64) -> f64 {
        self.parent.y(x_m)
    }
    /// Snow depth (surface − ground) at ground-frame x, m.
    pub fn snow_depth_m(&self, x_m: f64) -> f64 {
        self.surface.height_m(x_m) - self.parent.y(x_m)
    }
    /// Where the snow ends (bucket rejoins the ground), ground frame, m.
    pub fn snow_end_x_m(&self) -> f64 {
        self.lip_m.0 + self.bucket_end_x_from_lip_m
    }
    /// Width of the snow at ground-frame x, m (see the module docs).
    pub fn width_m(&self, x_m: f64) -> f64 {
        let w = self.takeoff_width_m;
        let xl = self.lip_m.0 + self.jump_length_m;
        if x_m <= self.lip_m.0 {
            w
        } else if x_m <= xl {
            w + (LANDING_WIDTH_FACTOR - 1.0) * w * (x_m - self.lip_m.0) / self.jump_length_m
        } else {
            LANDING_WIDTH_FACTOR * w + 2.0 * (x_m - xl) * LANDING_TAPER_RAD.tan()
        }
    }
    /// Knots for piecewise integration: the surface's joints inside the snow.
    fn knots(&self) -> Vec<f64> {
        let (a, b) = (self.transition_start_x_m, self.snow_end_x_m());
        let mut k = vec![a];
        k.extend(self.surface.breakpoints_m().into_iter().filter(|&x| x > a && x < b));
        k.push(self.lip_m.0 + self.jump_length_m);
        k.push(b);
        k.sort_by(f64::total_cmp);
        k.dedup();
        k
    }
    /// Snow cross-section by the shoelace formula on the outline sampled every
    /// `spacing_m` (a second method for checking [`Self::snow_area_m2`]), m².
    pub fn snow_area_polygon_m2(&self, spacing_m: f64) -> f64 {
        let mut xs = Vec::new();
        for w in self.knots().windows(2) {
            let n = (((w[1] - w[0]) / spacing_m).ceil() as usize).clamp(1, 1_000_000);
            xs.extend((0..n).map(|i| w[0] + (w[1] - w[0]) * i as f64 / n as f64));
        }
        xs.push(self.snow_end_x_m());
        let mut pts: Vec<(f64, f64)> = xs.iter().map(|&x| (x, self.surface.height_m(x))).collect();
        pts.extend(xs.iter().rev().map(|&x| (x, self.parent.y(x))));
        let mut a = 0.0;
        for i in 0..pts.len() {
            let (p, q) = (pts[i], pts[(i + 1) % pts.len()]);
            a += p.0 * q.1 - q.0 * p.1;
        }
        -0.5 * a
    }
}

/// Designs a jump (see the module docs for the procedure).
///
/// # Errors
/// [`JumpSpec::validate`]'s errors; [`Error::RiderStops`] if the design rider
/// cannot reach the lip; [`Error::Infeasible`] when h is too large for the lip
/// height, the bucket cannot fit, or the space box cannot be met at any takeoff
/// angle down to [`MIN_TAKEOFF_ANGLE_RAD`] (naming the shortfall).
pub fn design_jump(spec: &JumpSpec) -> Result<JumpDesign> {
    spec.validate()?;
    if let Some(hs) = spec.start_height_above_lip_m {
        let l = approach_length_for_start_height_m(spec, hs)?;
        return design_jump(&JumpSpec { approach_length_m: l, start_height_above_lip_m: None, ..spec.clone() });
    }
    let mut theta = spec.takeoff_angle_rad;
    let mut steps = 0;
    let mut last_short: Option<String> = None;
    loop {
        let d = match (design_at(spec, theta, steps), &last_short) {
            (Ok(d), _) => d,
            (Err(e), Some(short)) => {
                return Err(Error::Infeasible(format!(
                    "{short}; lowering the takeoff angle to {:.1}° does not help ({e}): enlarge the space box or \
                     shorten the approach (now {} m)",
                    theta.to_degrees(),
                    spec.approach_length_m
                )))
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
            let mut what = Vec::new();
            if over_x > 0.0 {
                what.push(format!(
                    "the landing needs x up to {:.2} m from the lip, {over_x:.2} m more than the space box's \
                     max_x_m = {} m",
                    d.bucket_end_x_from_lip_m, b.max_x_m
                ));
            }
            if over_depth > 0.0 {
                what.push(format!(
                    "the snow is {:.2} m deep, {over_depth:.2} m more than max_snow_depth_m",
                    d.max_snow_depth_m
                ));
            }
            return Err(Error::Infeasible(format!(
                "even at a takeoff angle of {:.1}° {}: enlarge the space box by that much, or shorten the \
                 approach (now {} m) to lower the design speed ({:.2} m/s)",
                theta.to_degrees(),
                what.join(" and "),
                spec.approach_length_m,
                d.design_speed_m_s
            )));
        }
        last_short = Some(format!(
            "at a takeoff angle of {:.1}° the landing needs x up to {:.2} m from the lip against the space box's \
             max_x_m = {} m (snow depth {:.2} m)",
            theta.to_degrees(),
            d.bucket_end_x_from_lip_m,
            b.max_x_m,
            d.max_snow_depth_m
        ));
        theta = next;
        steps += 1;
    }
}

/// Longest approach the start-height search considers, m.
pub const MAX_APPROACH_M: f64 = 3000.0;

/// The approach length whose start stands `start_height_m` above the lip
/// (at the spec's takeoff angle, with its takeoff length and transition
/// sizing): Brent on the lip's drop below the start, bracketed from the
/// straight-slope geometry. A start too low for the design rider to reach the
/// lip reads as "too short" (the rider stops), which keeps the bracket's sign.
///
/// # Errors
/// No approach up to [`MAX_APPROACH_M`] puts the start that high.
pub fn approach_length_for_start_height_m(spec: &JumpSpec, start_height_m: f64) -> Result<f64> {
    let theta = spec.takeoff_angle_rad;
    let f = |l: f64| -> f64 {
        let s = JumpSpec { approach_length_m: l, start_height_above_lip_m: None, ..spec.clone() };
        match size_takeoff(&s, theta) {
            Ok((t, _, _)) => -t.lip.1 - start_height_m,
            Err(_) => -start_height_m,
        }
    };
    // First guess from a straight slope and a 4 m ramp: drop = L sinθA − R(cosθA − cosθT) − L_TO sinθT.
    let (pitch, r) = match (&spec.parent, spec.transition) {
        (Parent::Slope { pitch_rad }, TransitionSpec::Circular { radius_m }) => (*pitch_rad, radius_m),
        (Parent::Slope { pitch_rad }, _) => (*pitch_rad, 15.0),
        (Parent::Terrain(p), _) => (-p.angle_rad(0.0), 15.0),
    };
    let rise = r * (pitch.cos() - theta.cos()) + spec.takeoff_length_m.unwrap_or(4.0) * theta.sin();
    let guess = ((start_height_m + rise) / pitch.sin().max(0.01)).clamp(1.0, MAX_APPROACH_M);
    let (mut lo, mut hi) = ((0.5 * guess).max(0.5), (2.0 * guess).min(MAX_APPROACH_M));
    let (mut flo, mut fhi) = (f(lo), f(hi));
    for _ in 0..20 {
        if flo <= 0.0 && fhi >= 0.0 {
            break;
        }
        if flo > 0.0 {
            lo = (0.5 * lo).max(0.5);
            flo = f(lo);
        }
        if fhi < 0.0 {
            hi = (2.0 * hi).min(MAX_APPROACH_M);
            fhi = f(hi);
        }
    }
    if !(flo <= 0.0 && fhi >= 0.0) {
        return Err(Error::Infeasible(format!(
            "no approach length between {lo:.1} m and {hi:.1} m puts the start {start_height_m} m above the lip"
        )));
    }
    brent(f, lo, hi, flo, fhi, 1e-4)
}

fn design_at(spec: &JumpSpec, theta: f64, steps: usize) -> Result<JumpDesign> {
    let g = spec.rider.gravity_m_s2;
    let (takeoff, v, peak) = size_takeoff(spec, theta)?;
    let lip = takeoff.lip;
    let lip_height = lip.1 - spec.parent.y(lip.0);
    if spec.efh_m >= lip_height {
        return Err(Error::Infeasible(format!(
            "EFH h = {} m is too large for the slope: the lip stands only {lip_height:.2} m above the ground, and the \
             constant-EFH surface starts near h below the lip; lower h below {lip_height:.2} m",
            spec.efh_m
        )));
    }
    let f = LipFrame {
        parent: &spec.parent,
        lip,
        v,
        tan_t: theta.tan(),
        cos2_t: theta.cos().powi(2),
        path_v: v.hypot(spec.design_pop_m_s),
        path_tan: (theta + (spec.design_pop_m_s / v).atan()).tan(),
        path_cos2: (theta + (spec.design_pop_m_s / v).atan()).cos().powi(2),
        h: spec.efh_m,
        g,
        n_max: spec.landing_transition_max_normal_g,
    };
    let c = choose_member(&f, spec.landing_rule, spec.buildable_pitch_rad)?;
    let member = constant_efh_surface(
        &EfhSurfaceSpec {
            takeoff_angle_rad: theta,
            efh: EfhTarget::Constant(spec.efh_m),
            end_x_m: c.member_end.0,
            end_y_m: c.member_end.1,
            forward_to_x_m: None,
            gravity_m_s2: g,
        },
        &OdeOptions::default(),
    )?;
    // Landing in the lip frame.
    let t = c.tail;
    let mut landing = JoinedProfile::new();
    let (ex, ey) = (member.edge_x_m(), member.edge_y_m());
    landing.push(0.0, ex, 0.0, 0.0, Arc::new(Line { x0: 0.0, x1: ex, y0: 0.0, slope: ey / ex }));
    landing.push(ex, c.member_end.0, 0.0, 0.0, Arc::new(member.clone()));
    let (qx, qy) = c.continuation_from;
    let slope = -c.pitch.tan();
    let mut t = t;
    let (start_x, start_y, end_angle) = match &spec.parent {
        Parent::Slope { .. } => (t.start_x, qy + slope * (t.start_x - qx), -t.ground_pitch),
        Parent::Terrain(p) => {
            // Join the bucket tangentially to the terrain itself (not to its tangent
            // line at the corner): the end point P_e on the terrain is where the
            // circle of radius R tangent to the terrain at P_e is also tangent to
            // the straight landing line (bounded Brent around the straight-slope answer).
            let a1 = -c.pitch;
            let n1 = (-a1.sin(), a1.cos());
            let ground = |x: f64| (x, p.height_m(x + lip.0) - lip.1, p.angle_rad(x + lip.0));
            let centre = |x: f64| {
                let (xe, ye, ae) = ground(x);
                (xe - t.radius * ae.sin(), ye + t.radius * ae.cos())
            };
            let f = |x: f64| {
                let (cx, cy) = centre(x);
                (cx - qx) * n1.0 + (cy - qy) * n1.1 - t.radius
            };
            let bx0 = t.start_x + t.radius * (a1 + t.ground_pitch).abs().sin();
            let (lo, hi) = ((bx0 - 10.0).max(qx), bx0 + 10.0);
            let xe = brent(f, lo, hi, f(lo), f(hi), X_TOL_M).map_err(|_| {
                Error::Infeasible(format!(
                    "the landing transition cannot be joined tangentially to the terrain near x = {:.2} m from the lip \
                     (the terrain curves too much there for a {:.1} m bucket radius)",
                    bx0, t.radius
                ))
            })?;
            let (cx, cy) = centre(xe);
            let (sx, sy) = (cx - t.radius * n1.0, cy - t.radius * n1.1);
            t.start_x = sx;
            (sx, sy, ground(xe).2)
        }
    };
    landing.push(qx, start_x, 0.0, 0.0, Arc::new(Line { x0: qx, x1: start_x, y0: qy, slope }));
    let arc = PiecewiseBuilder::new(start_x, start_y, -c.pitch).arc_to_angle(t.radius, end_angle).build()?;
    let (bx, _) = arc.end_point_m();
    landing.push(start_x, bx, 0.0, 0.0, Arc::new(arc));
    let run_out: Arc<dyn Profile> = match &spec.parent {
        Parent::Slope { pitch_rad } => Arc::new(Line {
            x0: bx + lip.0,
            x1: bx + lip.0 + RUN_OUT_M,
            y0: spec.parent.y(bx + lip.0),
            slope: -pitch_rad.tan(),
        }),
        Parent::Terrain(p) => p.clone(),
    };
    landing.push(bx, bx + RUN_OUT_M, -lip.0, -lip.1, run_out);
    let mut surface = takeoff.profile.clone();
    surface.parts.extend(landing.shifted(lip.0, lip.1).parts);

    let flight =
        fly(&Launch::from_lip(v, theta), &Conditions::drag_free_with_g(g), &landing, &FlightOptions::default())?;
    let (air, _) = flight.air_height_m(&landing);
    let mut efh_along = Vec::new();
    for i in 0..=5 {
        let speed = v * (0.5 + 0.1 * i as f64);
        for pop in [spec.pop_range_m_s.0, 0.0, spec.pop_range_m_s.1] {
            let l = Launch::from_lip(speed, theta).with_pop(pop);
            if let Ok(fl) = fly(&l, &Conditions::drag_free_with_g(g), &landing, &FlightOptions::default()) {
                efh_along.push(EfhSample {
                    speed_m_s: speed,
                    pop_m_s: pop,
                    landing_x_m: fl.landing.x_m,
                    efh_m: fl.landing.efh_m(),
                });
            }
        }
    }

    let mut d = JumpDesign {
        takeoff_angle_rad: theta,
        takeoff_angle_steps_lowered: steps,
        efh_m: spec.efh_m,
        gravity_m_s2: g,
        design_speed_m_s: v,
        approach_length_m: spec.approach_length_m,
        start_height_above_lip_m: -lip.1,
        takeoff_length_m: takeoff.length,
        transition_radius_m: takeoff.radius,
        transition_peak_normal_g: peak,
        transition_start_x_m: takeoff.transition_start_x,
        lip_m: lip,
        lip_height_m: lip_height,
        surface_choice: c.choice,
        jump_length_m: c.jump_length,
        efh_edge_x_from_lip_m: ex,
        efh_end_x_from_lip_m: c.member_end.0,
        continuation_pitch_rad: c.pitch,
        bucket_start_x_from_lip_m: t.start_x,
        bucket_end_x_from_lip_m: bx,
        bucket_radius_m: t.radius,
        bucket_corner_x_from_lip_m: t.corner_x,
        bucket_speed_m_s: t.speed,
        flight_time_s: flight.flight_time_s(),
        air_height_m: air,
        snow_area_m2: 0.0,
        snow_volume_m3: 0.0,
        landing_width_m: LANDING_WIDTH_FACTOR * spec.takeoff_width_m,
        max_snow_depth_m: 0.0,
        efh_along_landing: efh_along,
        build_sheet: Vec::new(),
        surface,
        landing_from_lip: landing,
        efh_surface: member,
        parent: spec.parent.clone(),
        takeoff_width_m: spec.takeoff_width_m,
    };
    let knots = d.knots();
    let (mut area, mut volume) = (0.0, 0.0);
    for w in knots.windows(2) {
        area += simpson(|x| d.snow_depth_m(x), w[0], w[1]);
        volume += simpson(|x| d.snow_depth_m(x) * d.width_m(x), w[0], w[1]);
    }
    let (a, b) = (d.transition_start_x_m, d.snow_end_x_m());
    let n = ((b - a) / spec.station_spacing_m).floor() as usize;
    let mut rows: Vec<f64> = (0..=n).map(|i| a + spec.station_spacing_m * i as f64).collect();
    // The landmarks a groomer stakes out, as stations of their own.
    let marks = d.landmarks_x_m();
    rows.extend(marks.iter().map(|m| m.1).filter(|&x| x > a && x < b));
    rows.push(b);
    rows.sort_by(f64::total_cmp);
    rows.dedup_by(|x, y| (*x - *y).abs() < 1e-6);
    d.build_sheet = rows
        .into_iter()
        .map(|x| {
            let (gy, sy) = (d.parent.y(x), d.surface.height_m(x));
            let part = marks.iter().rev().find(|m| x >= m.1 - 1e-6).map_or(JumpPart::Transition, |m| m.0);
            BuildRow { x_m: x, ground_y_m: gy, surface_y_m: sy, snow_depth_m: sy - gy, width_m: d.width_m(x), part }
        })
        .collect();
    let depths: Vec<(f64, f64)> = knots
        .windows(2)
        .flat_map(|w| (0..=200).map(move |i| w[0] + (w[1] - w[0]) * i as f64 / 200.0))
        .map(|x| (x, d.snow_depth_m(x)))
        .collect();
    d.max_snow_depth_m = depths.iter().map(|p| p.1).fold(0.0, f64::max);
    // A snow jump is built on the ground: a surface below it would be a cut.
    if let Some(&(x, depth)) = depths.iter().min_by(|a, b| a.1.total_cmp(&b.1)).filter(|p| p.1 < -MAX_CUT_M) {
        return Err(Error::Infeasible(format!(
            "EFH h = {} m is too large for the slope at a {:.1}° takeoff: the landing would lie {:.2} m below the \
             ground at x = {:.2} m from the lip (the lip stands {lip_height:.2} m above the ground); lower h, or \
             raise the takeoff angle or the lip",
            spec.efh_m,
            theta.to_degrees(),
            -depth,
            x - d.lip_m.0
        )));
    }
    d.snow_area_m2 = area;
    d.snow_volume_m3 = volume;
    Ok(d)
}

trait DragFreeWithG {
    fn drag_free_with_g(g: f64) -> Conditions;
}
impl DragFreeWithG for Conditions {
    fn drag_free_with_g(g: f64) -> Conditions {
        Conditions { gravity_m_s2: g, ..Conditions::drag_free() }
    }
}

/// Drag-free EFH (Eq. 14) of a landing at lip-frame x on the designed
/// landing, m (`None` where no drag-free jump from the lip lands there).
pub fn efh_at_m(design: &JumpDesign, x_from_lip_m: f64) -> Option<f64> {
    let p = design.landing_from_lip.eval(x_from_lip_m);
    efh_drag_free_m(x_from_lip_m, p.y_m, p.slope, design.takeoff_angle_rad)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::efh_surface::efh_drag_free_m;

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
            let e = efh_drag_free_m(x, p.y_m, p.slope, d.takeoff_angle_rad).unwrap();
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
        assert!((d.lip_height_m - 6.295).abs() < 5e-4, "{}", d.lip_height_m);
    }

    #[test]
    fn bad_inputs_fail_fast_naming_the_value() {
        let cases: Vec<(JumpSpec, &str)> = vec![
            (JumpSpec { takeoff_angle_rad: deg(-20.0), ..JumpSpec::default() }, "-20.00°"),
            (JumpSpec { efh_m: 0.0, ..JumpSpec::default() }, "efh_m"),
            (JumpSpec { efh_m: f64::NAN, ..JumpSpec::default() }, "efh_m"),
            (JumpSpec { approach_length_m: -1.0, ..JumpSpec::default() }, "approach_length_m"),
            (JumpSpec { friction_range: (0.12, 0.04), ..JumpSpec::default() }, "friction_range"),
            (JumpSpec { station_spacing_m: 0.0, ..JumpSpec::default() }, "station_spacing_m"),
            (JumpSpec { landing_transition_max_normal_g: 1.0, ..JumpSpec::default() }, "landing_transition"),
        ];
        for (s, needle) in cases {
            let e = design_jump(&s).unwrap_err().to_string();
            assert!(e.contains(needle), "{e}");
        }
        // h small enough for the lip, but the landing would dip below the ground: a cut.
        let s = JumpSpec {
            parent: Parent::Slope { pitch_rad: deg(15.52) },
            approach_length_m: 94.2,
            takeoff_angle_rad: deg(3.2),
            efh_m: 2.646,
            ..JumpSpec::default()
        };
        let e = design_jump(&s).unwrap_err().to_string();
        assert!(e.contains("below the ground") && e.contains("h = 2.646"), "{e}");
        // h too large for the lip height.
        let s = JumpSpec { efh_m: 4.9, transition: TransitionSpec::Circular { radius_m: 3.0 }, ..JumpSpec::default() };
        let e = design_jump(&s).unwrap_err().to_string();
        assert!(e.contains("too large for the slope"), "{e}");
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
        // Paper: 0.639, 1.00, 1.44 (speed not stated; here the no-pop jump lands at x_F).
        assert!((e[0] - 0.639).abs() < 0.03 && (e[1] - 1.0).abs() < 1e-6 && (e[2] - 1.44).abs() < 0.03);
        // Space box: the default jump needs ≈ 61 m; allow 50 m from the lip.
        let js =
            JumpSpec { space_box: Some(SpaceBox { max_x_m: 50.0, max_snow_depth_m: None }), ..JumpSpec::default() };
        let d = design_jump(&js).unwrap();
        assert!(d.takeoff_angle_steps_lowered > 0 && d.bucket_end_x_from_lip_m <= 50.0);
        let js = JumpSpec { space_box: Some(SpaceBox { max_x_m: 5.0, max_snow_depth_m: None }), ..JumpSpec::default() };
        let e = design_jump(&js).unwrap_err().to_string();
        assert!(e.contains("max_x_m = 5"), "{e}");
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
            let e = efh_drag_free_m(x, p.y_m, p.slope, d.takeoff_angle_rad).unwrap();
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
        assert!(e.to_string().contains("start_height_above_lip_m"), "{e}");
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
}
