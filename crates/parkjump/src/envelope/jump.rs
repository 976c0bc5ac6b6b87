//! What an envelope is run on: how riders reach the lip (an approach they
//! slide down, or takeoff speeds given directly), the landing in the lip
//! frame, where a landing is acceptable and how wide the landing is.

use crate::design::jump::JumpDesign;
use crate::error::{positive, Error, Result};
use crate::numerics::root::brent;
use crate::surfaces::{Profile, StandardTakeoff, SurfacePoint, Tabletop};
use crate::sweep::Axis;
use std::sync::Arc;

/// Start-point solve tolerance, m along the approach; also the slack within
/// which a requested approach length equals the modelled approach's whole
/// length (arc-length quadrature rounding, not a longer approach).
const START_TOL_M: f64 = 1e-9;

/// A profile restricted to (or extended beyond its start to) `x0..x1`.
/// Beyond the base's own start it continues along the base's tangent there
/// (the [`Profile`] convention): the approach is assumed to go on straight
/// above its built top.
#[derive(Debug, Clone)]
pub struct Window {
    base: Arc<dyn Profile>,
    x0: f64,
    x1: f64,
}

impl Profile for Window {
    fn x_start_m(&self) -> f64 {
        self.x0
    }
    fn x_end_m(&self) -> f64 {
        self.x1
    }
    fn eval(&self, x_m: f64) -> SurfacePoint {
        self.base.eval(x_m)
    }
    fn height_m(&self, x_m: f64) -> f64 {
        self.base.height_m(x_m)
    }
    fn eval_continued(&self, piece_x_m: f64, x_m: f64) -> SurfacePoint {
        self.base.eval_continued(piece_x_m, x_m)
    }
    fn straight_between(&self, x0_m: f64, x1_m: f64) -> Option<crate::surfaces::Line> {
        self.base.straight_between(x0_m, x1_m)
    }
    fn breakpoints_m(&self) -> Vec<f64> {
        let mut b: Vec<f64> = Vec::new();
        let s = self.base.x_start_m();
        if s > self.x0 && s < self.x1 {
            b.push(s);
        }
        b.extend(self.base.breakpoints_m().into_iter().filter(|&x| x > self.x0 && x < self.x1));
        b
    }
}

/// The run-up: the approach, transition and takeoff riders slide down, in
/// the ground frame.
#[derive(Debug, Clone)]
pub struct Approach {
    /// From the highest start considered to the lip.
    pub profile: Window,
    /// Where the transition starts (the approach ends), m.
    pub transition_start_x_m: f64,
    /// Where the straight takeoff starts (the transition ends), m.
    pub straight_start_x_m: f64,
    /// The lip (x, y), m.
    pub lip_m: (f64, f64),
    /// The jump's own approach length, m (its built start).
    pub own_length_m: f64,
}

/// A part of the run-up, where a rider who does not reach the lip on the
/// snow stops or leaves it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RunUpPart {
    /// Above the transition.
    Approach,
    /// In the transition.
    Transition,
    /// On the straight takeoff.
    StraightTakeoff,
}

impl std::fmt::Display for RunUpPart {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Approach => "on the approach",
            Self::Transition => "in the transition",
            Self::StraightTakeoff => "on the straight takeoff",
        })
    }
}

impl Window {
    /// `base` from `x0_m` to `x1_m` (continued along its tangent before its start).
    pub fn new(base: Arc<dyn Profile>, x0_m: f64, x1_m: f64) -> Self {
        Self { base, x0: x0_m, x1: x1_m }
    }
}

impl Approach {
    /// The part of the run-up `x_m` lies on (a joint belongs to the part after it).
    pub fn part_at(&self, x_m: f64) -> RunUpPart {
        if x_m < self.transition_start_x_m {
            RunUpPart::Approach
        } else if x_m < self.straight_start_x_m {
            RunUpPart::Transition
        } else {
            RunUpPart::StraightTakeoff
        }
    }
    /// Length of the straight takeoff (along the surface), m.
    pub fn straight_length_m(&self) -> f64 {
        self.profile.arc_length_m(self.straight_start_x_m, self.lip_m.0)
    }
    /// x of the start `length_m` along the surface above the transition, m.
    ///
    /// # Errors
    /// `length_m` not > 0, or longer than the profile reaches.
    pub fn start_x_m(&self, length_m: f64) -> Result<f64> {
        positive("approach_length_m", length_m)?;
        let ts = self.transition_start_x_m;
        let f = |x: f64| self.profile.arc_length_m(x, ts) - length_m;
        let a = self.profile.x_start_m();
        let fa = f(a);
        if fa < -START_TOL_M {
            return Err(Error::OutOfRange {
                field: "approach_length_m",
                value: length_m,
                limit: format!("must be at most {:.2} m (the approach modelled)", length_m + fa),
            });
        }
        if fa.abs() <= START_TOL_M {
            return Ok(a);
        }
        brent(f, a, ts, fa, f(ts), START_TOL_M)
    }
    /// Height of the start `length_m` up the approach above the lip, m.
    ///
    /// # Errors
    /// As [`Self::start_x_m`].
    pub fn start_height_above_lip_m(&self, length_m: f64) -> Result<f64> {
        Ok(self.profile.height_m(self.start_x_m(length_m)?) - self.lip_m.1)
    }
}

/// How riders reach the lip.
#[derive(Debug, Clone)]
pub enum RunUp {
    /// No-pop takeoff speeds at the lip, m/s, given directly (a surveyed
    /// landing without its approach).
    Speeds(Axis),
    /// Slid down from rest (each start point, friction, drag, air and wind).
    Approach(Approach),
}

/// How wide the landing is at a landing x from the lip.
#[derive(Debug, Clone)]
pub enum LandingWidth {
    /// The same width everywhere, m.
    Constant(f64),
    /// The designed jump's widths ([`JumpDesign::width_m`]).
    Design(Arc<JumpDesign>),
}

impl LandingWidth {
    /// Full width at `x_from_lip_m`, m.
    pub fn at(&self, x_from_lip_m: f64) -> f64 {
        match self {
            Self::Constant(w) => *w,
            Self::Design(d) => d.width_m(d.lip_m.0 + x_from_lip_m),
        }
    }
}

/// The jump an envelope is run on.
#[derive(Debug, Clone)]
pub struct EnvelopeJump {
    /// θ_T at the lip, rad.
    pub takeoff_angle_rad: f64,
    /// How riders reach the lip.
    pub run_up: RunUp,
    /// The landing, lip frame (origin at the lip).
    pub landing: Arc<dyn Profile>,
    /// Landings whose foot point lies in this x range from the lip are on the
    /// landing area (a tabletop: from the knuckle; a design: up to the bucket), m.
    pub landing_zone_m: (f64, f64),
    /// The landing's width.
    pub width: LandingWidth,
}

impl EnvelopeJump {
    /// The paper's tabletop behind the standard approach: riders start at
    /// `geometry.approach_length_m` (or, with an approach-length axis, up to
    /// `longest_approach_m`); the landing area is from the knuckle to the end.
    ///
    /// # Errors
    /// Invalid geometry or tabletop; a landing width not > 0.
    pub fn tabletop(
        geometry: &StandardTakeoff,
        tabletop: &Tabletop,
        landing_width_m: f64,
        longest_approach_m: Option<f64>,
    ) -> Result<Self> {
        positive("landing_width_m", landing_width_m)?;
        let longest = longest_approach_m.unwrap_or(0.0).max(geometry.approach_length_m);
        let built = StandardTakeoff { approach_length_m: longest, ..*geometry };
        let profile: Arc<dyn Profile> = Arc::new(built.profile()?);
        let (ts, ss) = built.transition_x_range_m();
        let lip = built.lip_m();
        let landing = Arc::new(tabletop.profile()?);
        Ok(Self {
            takeoff_angle_rad: geometry.takeoff_angle_rad,
            run_up: RunUp::Approach(Approach {
                profile: Window { x0: profile.x_start_m(), x1: lip.0, base: profile },
                transition_start_x_m: ts,
                straight_start_x_m: ss,
                lip_m: lip,
                own_length_m: geometry.approach_length_m,
            }),
            landing_zone_m: (tabletop.deck_m, tabletop.deck_m + tabletop.landing_length_x_m),
            landing,
            width: LandingWidth::Constant(landing_width_m),
        })
    }

    /// A designed jump: riders slide down its own approach (from its start,
    /// or from any start up to `longest_approach_m`: above the built top the
    /// slope is taken to continue at the top's pitch); the landing area runs
    /// from the lip to the start of the bucket, with the design's widths.
    pub fn design(design: &JumpDesign, longest_approach_m: Option<f64>) -> Result<Self> {
        let own = design.approach_length_m;
        let surface: Arc<dyn Profile> = Arc::new(design.surface.clone());
        let extra = (longest_approach_m.unwrap_or(own) - own).max(0.0);
        // The first piece of the approach is straight from the start: extend along it.
        let pitch = -surface.angle_rad(surface.x_start_m());
        let x0 = surface.x_start_m() - extra * pitch.cos();
        let lip = design.lip_m;
        let straight_start = lip.0 - design.takeoff_length_m * design.takeoff_angle_rad.cos();
        Ok(Self {
            takeoff_angle_rad: design.takeoff_angle_rad,
            run_up: RunUp::Approach(Approach {
                profile: Window { base: surface, x0, x1: lip.0 },
                transition_start_x_m: design.transition_start_x_m,
                straight_start_x_m: straight_start,
                lip_m: lip,
                own_length_m: own,
            }),
            landing: Arc::new(design.landing_from_lip.clone()),
            landing_zone_m: (0.0, design.bucket_start_x_from_lip_m),
            width: LandingWidth::Design(Arc::new(design.clone())),
        })
    }

    /// A landing alone (a surveyed profile, lip at the origin), with the
    /// takeoff speeds riders reach the lip at; landings anywhere on it count.
    ///
    /// # Errors
    /// Invalid speeds or width.
    pub fn landing_only(
        takeoff_angle_rad: f64,
        landing: Arc<dyn Profile>,
        speeds_m_s: Axis,
        landing_width_m: f64,
    ) -> Result<Self> {
        positive("landing_width_m", landing_width_m)?;
        speeds_m_s.validate("speed_m_s")?;
        positive("speed_m_s", speeds_m_s.lo.min(speeds_m_s.hi))?;
        Ok(Self {
            takeoff_angle_rad,
            run_up: RunUp::Speeds(speeds_m_s),
            landing_zone_m: (landing.x_start_m(), landing.x_end_m()),
            landing,
            width: LandingWidth::Constant(landing_width_m),
        })
    }
}
