//! What a jump design starts from ([`JumpSpec`]) and its validation: the
//! ground, the transition, the targets and the ranges of snow, air and pop.
//! Checking a spec solves nothing (Sec. V.A's inputs, before step 1).

use crate::conditions::Conditions;
use crate::error::{finite, positive, within, Error, Result};
use crate::ranges::{
    ACCEL_G, BUILDABLE_DEG, POP_M_S, RADIUS_M, SLOPE_DEG, SPEED_M_S, TAKEOFF_DEG, TAKEOFF_LENGTH_M, WIDTH_M,
};
use crate::surfaces::Profile;
use serde::Serialize;
use std::sync::Arc;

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

/// The parent ground as a height function, a slope's tan θ_P computed once:
/// the snow accounting asks for the ground about 8 000 times a design, and
/// the tangent was a tenth of a design's time. The same heights, to the bit,
/// as [`Parent`]'s.
#[derive(Clone, Copy)]
pub(crate) enum Ground<'a> {
    /// y = −x tan θ_P.
    Slope {
        /// tan θ_P.
        tan_pitch: f64,
    },
    /// The terrain's heights.
    Terrain(&'a dyn Profile),
}

impl Ground<'_> {
    /// Ground height at ground-frame x, m.
    pub(crate) fn y(&self, x: f64) -> f64 {
        match self {
            Self::Slope { tan_pitch } => -x * tan_pitch,
            Self::Terrain(p) => p.height_m(x),
        }
    }
    /// Where the ground's slope or curvature may jump, m (a terrain's joints).
    pub(crate) fn breakpoints_m(&self) -> Vec<f64> {
        match self {
            Self::Slope { .. } => Vec::new(),
            Self::Terrain(p) => p.breakpoints_m(),
        }
    }
    /// Ground heights at the ascending `xs_m`, appended to `out`, m: [`Ground::y`]
    /// at each, to the bit (a terrain read along the run).
    pub(crate) fn heights_ascending_m(&self, xs_m: &[f64], out: &mut Vec<f64>) {
        match self {
            Self::Slope { .. } => out.extend(xs_m.iter().map(|&x| self.y(x))),
            Self::Terrain(p) => p.heights_ascending_m(xs_m, out),
        }
    }
}

impl Parent {
    /// Ground height at ground-frame x, m.
    pub(crate) fn y(&self, x: f64) -> f64 {
        self.ground().y(x)
    }
    /// The ground as a height function for many heights.
    pub(crate) fn ground(&self) -> Ground<'_> {
        match self {
            Self::Slope { pitch_rad } => Ground::Slope { tan_pitch: pitch_rad.tan() },
            Self::Terrain(p) => Ground::Terrain(p.as_ref()),
        }
    }
    /// Ground slope dy/dx at ground-frame x.
    pub(crate) fn slope(&self, x: f64) -> f64 {
        match self {
            Self::Slope { pitch_rad } => -pitch_rad.tan(),
            Self::Terrain(p) => p.slope(x),
        }
    }
}

/// The transition from the approach to the takeoff ramp.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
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
    /// A circular arc of the smallest radius for which the design rider's
    /// radial acceleration v²/R stays under `max_radial_g` (the USTPC 2 g
    /// limit, Sec. II.A): the radius follows the design speed.
    CircularRadialLimit {
        /// Limit on v²/(gR) in the transition, g (> 0).
        max_radial_g: f64,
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
#[serde(rename_all = "snake_case")]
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
    /// L_TO along the ramp, m; `None`: [`Self::straight_takeoff_s`] × the
    /// design speed ([`crate::design::jump::straight_takeoff_length_m`]).
    pub takeoff_length_m: Option<f64>,
    /// The time at the design speed the straight takeoff is sized to when
    /// `takeoff_length_m` is `None`, s (USTPC: 0.3 s, 1.5 reaction times;
    /// the checklist's `--straight-takeoff-s`).
    pub straight_takeoff_s: f64,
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
            straight_takeoff_s: super::takeoff::TAKEOFF_TIME_S,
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

// The design's own bounds where they differ from the input ranges of
// [`crate::ranges`] (which the CLI enforces, and which [`JumpSpec::validate`]
// uses for every other field).

/// Start height above the lip, m: from a small pile to any park's drop.
const START_HEIGHT_M: (f64, f64) = (0.1, 500.0);
/// Radial limit of a transition sized by it, g: a guard against typos,
/// wider below than the input range (0.5–10 g); 10 g injures.
const RADIAL_G: (f64, f64) = (0.2, 10.0);
/// Design EFH, m: a guard against typos, from 1 cm (below the input range's
/// 0.05 m) to its 5 m, a fall from two storeys.
const EFH_M: (f64, f64) = (0.01, 5.0);
/// C_dA range, m²: a guard against typos, up to 5 m², far beyond any rider
/// (Table I: 0.279 tucked to 0.836 standing).
const CDA_M2: (f64, f64) = (0.0, 5.0);
/// Largest |pop| of the pop range, m/s: a guard against typos, wider than
/// the design pop's input range (±3 m/s; McNeil's field range is −2.6 to
/// +1.2 m/s).
const POP_RANGE_M_S: f64 = 5.0;
/// Straight takeoff time, s: the CLI's `--straight-takeoff-s` range (0.3 s
/// is the USTPC's, 0.25 s the nordic; above 2 s no park takeoff passes).
pub const STRAIGHT_TAKEOFF_S: (f64, f64) = (0.01, 2.0);
/// Build-sheet station spacing, m: from 5 cm (finer than any staking) to
/// 50 m (one station per jump part).
const STATION_SPACING_M: (f64, f64) = (0.05, 50.0);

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
    /// [`Error::TakeoffBelowSlope`] if the takeoff does not rise relative to the approach.
    pub fn validate(&self) -> Result<()> {
        if let Parent::Slope { pitch_rad } = self.parent {
            SLOPE_DEG.check("parent pitch_deg", pitch_rad.to_degrees())?;
        }
        positive("approach_length_m", self.approach_length_m)?;
        if let Some(h) = self.start_height_above_lip_m {
            within("start_height_above_lip_m", h, START_HEIGHT_M.0, START_HEIGHT_M.1, " m")?;
        }
        match self.transition {
            TransitionSpec::Circular { radius_m } => RADIUS_M.check("transition radius_m", radius_m)?,
            TransitionSpec::ClothoidCircleClothoid { max_normal_accel_g } => {
                ACCEL_G.check("transition max_normal_accel_g", max_normal_accel_g)?
            }
            TransitionSpec::CircularRadialLimit { max_radial_g } => {
                within("transition max_radial_g", max_radial_g, RADIAL_G.0, RADIAL_G.1, " g")?
            }
        };
        // One name for the takeoff angle in every error: the value in degrees, as people give it.
        finite("takeoff_deg", self.takeoff_angle_rad.to_degrees())?;
        let t = self.takeoff_angle_rad;
        let approach = match &self.parent {
            Parent::Slope { pitch_rad } => *pitch_rad,
            Parent::Terrain(_) => 0.0,
        };
        if t <= -approach {
            return Err(Error::TakeoffBelowSlope { takeoff_angle_rad: t, approach_pitch_rad: approach });
        }
        TAKEOFF_DEG.check("takeoff_deg", t.to_degrees())?;
        if let Some(l) = self.takeoff_length_m {
            TAKEOFF_LENGTH_M.check("takeoff_length_m", l)?;
        }
        within("straight_takeoff_s", self.straight_takeoff_s, STRAIGHT_TAKEOFF_S.0, STRAIGHT_TAKEOFF_S.1, " s")?;
        within("efh_m", self.efh_m, EFH_M.0, EFH_M.1, " m")?;
        range("friction_range", self.friction_range, 0.0, 1.0, "")?;
        range("cda_range_m2", self.cda_range_m2, CDA_M2.0, CDA_M2.1, " m²")?;
        self.rider.validate()?;
        BUILDABLE_DEG.check("buildable_pitch_deg", self.buildable_pitch_rad.to_degrees())?;
        ACCEL_G.check("landing_transition_max_normal_g", self.landing_transition_max_normal_g)?;
        WIDTH_M.check("takeoff_width_m", self.takeoff_width_m)?;
        if let Some(b) = self.space_box {
            positive("space_box max_x_m", b.max_x_m)?;
            if let Some(d) = b.max_snow_depth_m {
                positive("space_box max_snow_depth_m", d)?;
            }
        }
        range("pop_range_m_s", self.pop_range_m_s, -POP_RANGE_M_S, POP_RANGE_M_S, " m/s")?;
        POP_M_S.check("design_pop_m_s", self.design_pop_m_s)?;
        within("station_spacing_m", self.station_spacing_m, STATION_SPACING_M.0, STATION_SPACING_M.1, " m")?;
        if let Some(v) = self.design_speed_override_m_s {
            SPEED_M_S.check("design_speed_override_m_s", v)?;
        }
        Ok(())
    }

    /// The fastest snow and air of the ranges (lowest μ, lowest C_dA): the
    /// design rider of Sec. V.A step 1.
    pub fn design_conditions(&self) -> Conditions {
        Conditions { friction: self.friction_range.0, cda_m2: self.cda_range_m2.0, ..self.rider }
    }
}
