//! Sec. V.A steps 2–4: the maximum-design-speed path (Eq. 13 from the lip,
//! with the design pop of Eq. 12), the member of the constant-EFH family
//! (Eq. 20) that the [`LandingRule`] picks on it, and the straight
//! continuation and bucket after the design landing point.
//!
//! Each candidate member is found by a bounded Brent solve on Eq. 20
//! evaluated *on the path* (closed form), so no ODE is integrated inside the
//! search; the chosen member is integrated once by the caller.

use super::spec::{JumpSpec, LandingRule, Parent};
use super::{MAX_LANDING_X_M, SCAN_STEP_M, X_TOL_M};
use crate::error::{Error, Result};
use crate::impact;
use crate::numerics::bracket::{bisect_to_non_negative, first_root, first_sign_change, steps_of};
use crate::numerics::root::brent;
use serde::Serialize;

/// Where the search for the design path's ground crossing starts, m from
/// the lip (the path starts on the lip, where path − ground > 0 just after).
const PATH_START_X_M: f64 = 1e-6;
/// Nearest landing x to the lip (beyond where a popped path crosses the ramp
/// line) at which members are searched, m: members through points closer
/// than 1 mm to the lip are numerically degenerate (Eq. 20's x → 0).
const MEMBER_SEARCH_START_X_M: f64 = 1e-3;

/// Which boundary condition fixed the chosen member.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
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

/// The jump in the lip frame while the member is searched for.
pub(crate) struct LipFrame<'a> {
    pub parent: &'a Parent,
    pub lip: (f64, f64),
    pub v: f64,
    /// θ_T, rad.
    pub theta: f64,
    pub tan_t: f64,
    /// The design path's launch (with the design pop, Eq. 12): speed, tan and cos² of its angle.
    pub path_v: f64,
    pub path_tan: f64,
    pub path_cos2: f64,
    pub h: f64,
    pub g: f64,
    pub n_max: f64,
}

/// The straight continuation and the bucket from a point on the landing.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tail {
    /// Where the straight line meets the ground, m.
    pub corner_x: f64,
    pub radius: f64,
    pub speed: f64,
    pub start_x: f64,
    pub ground_pitch: f64,
}

impl<'a> LipFrame<'a> {
    /// The lip frame of a takeoff at `theta` (rad) whose lip is at `lip`
    /// (ground frame, m), with the design path launched at `v` (m/s) plus the
    /// spec's design pop (Eq. 12: the launch rotated by atan(v_p / v)).
    pub(crate) fn new(spec: &'a JumpSpec, lip: (f64, f64), v: f64, theta: f64) -> Self {
        let path_angle = theta + (spec.design_pop_m_s / v).atan();
        Self {
            parent: &spec.parent,
            lip,
            v,
            theta,
            tan_t: theta.tan(),
            path_v: v.hypot(spec.design_pop_m_s),
            path_tan: path_angle.tan(),
            path_cos2: path_angle.cos().powi(2),
            h: spec.efh_m,
            g: spec.rider.gravity_m_s2,
            n_max: spec.landing_transition_max_normal_g,
        }
    }
}

impl LipFrame<'_> {
    pub(crate) fn ground(&self, x: f64) -> f64 {
        self.parent.y(self.lip.0 + x) - self.lip.1
    }
    fn ground_slope(&self, x: f64) -> f64 {
        self.parent.slope(self.lip.0 + x)
    }
    pub(crate) fn path(&self, x: f64) -> f64 {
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
    /// Energy height E(x, y) of the drag-free jump through (x, y), m (NaN if none).
    pub(crate) fn energy(&self, x: f64, y: f64) -> f64 {
        impact::energy_height_m(x, y, self.theta).unwrap_or(f64::NAN)
    }
    /// Eq. 20 tangent angle of the member through (x, y), rad (NaN if none).
    pub(crate) fn member_angle(&self, x: f64, y: f64) -> f64 {
        impact::eq20_tangent_angle_rad(x, y, self.h, self.theta).unwrap_or(f64::NAN)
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
        Err(Error::NoSolutionInBracket {
            what: "crossing of the parent ground",
            field: "efh_m",
            low: x0,
            high: MAX_LANDING_X_M,
            unit: "m from the lip",
            goal: "by the design path or the landing line: the ground falls away faster than they do".into(),
        })
    }
    /// Where the design path meets the ground, m from the lip.
    fn path_ground_x(&self) -> Result<f64> {
        self.first_crossing(PATH_START_X_M, |x| self.path(x) - self.ground(x))
    }
    /// Drag-free speed of the design rider along a surface of pitch `pitch`
    /// just after landing at path point x, m/s: v_J cos(θ_J − θ_L).
    fn speed_after_landing(&self, x: f64, pitch: f64) -> f64 {
        let y = self.path(x);
        let vj = (self.path_v * self.path_v - 2.0 * self.g * y).sqrt();
        let theta_j = impact::path_angle_through_rad(x, y, self.path_tan);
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
            return Err(Error::LandingNotSteeperThanGround {
                x_from_lip_m: x0,
                landing_pitch_rad: pitch,
                ground_pitch_rad: ground_pitch,
            });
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
pub(crate) struct Choice {
    pub choice: SurfaceChoice,
    pub jump_length: f64,
    pub member_end: (f64, f64),
    pub continuation_from: (f64, f64),
    pub pitch: f64,
    pub tail: Tail,
}

/// Room for the bucket after the member through the path point at x, m:
/// ≥ 0 when it fits; −1 where no member or no bucket exists there.
fn room(f: &LipFrame, x: f64) -> f64 {
    f.tail_from_path(x).ok().map(|t| t.start_x - x).filter(|r| r.is_finite()).unwrap_or(-1.0)
}

/// The first x on the design path, from `lo` toward the ground crossing
/// `xg`, through which a member exists: Eq. 20's arcsine needs h ≤ E, the
/// energy height of the drag-free jump through the point, which grows as the
/// path descends. Near the lip E < h for a slow design speed or a negative
/// design pop; the scan skips that stretch.
///
/// # Errors
/// E < h all the way to the ground: the design path is too slow for h.
fn first_member_x(f: &LipFrame, lo: f64, xg: f64) -> Result<f64> {
    let margin = |x: f64| f.energy(x, f.path(x)) - f.h;
    if margin(lo) >= 0.0 {
        return Ok(lo);
    }
    let b = first_sign_change(margin, lo, xg, steps_of(lo, xg, SCAN_STEP_M)).ok_or(Error::DesignPathTooSlowForEfh {
        efh_m: f.h,
        design_speed_m_s: f.v,
        ground_x_from_lip_m: xg,
    })?;
    Ok(bisect_to_non_negative(margin, b, X_TOL_M))
}

/// The landing x closest to `hi` (at most `hi`, at least `lo`) after which
/// the bucket fits: a scan back toward the lip, then bisection that keeps
/// the fitting side.
fn fit_bucket(f: &LipFrame, lo: f64, hi: f64) -> Result<f64> {
    let room = |x: f64| room(f, x);
    if room(hi) >= 0.0 {
        return Ok(hi);
    }
    match first_sign_change(room, hi, lo, steps_of(lo, hi, SCAN_STEP_M)) {
        Some(b) => Ok(bisect_to_non_negative(room, b, X_TOL_M)),
        None => Err(Error::BucketDoesNotFit {
            up_to_x_from_lip_m: hi,
            efh_m: f.h,
            design_speed_m_s: f.v,
            max_normal_g: f.n_max,
        }),
    }
}

/// [`LandingRule::BuildableLineToDesignPath`]: the landing x_F on the
/// buildable line where the bucket just fits, and the point q on that line
/// where the member through it is at the buildable pitch. `None` where the
/// path already meets members below the limit (rule A applies).
fn buildable_line_choice(f: &LipFrame, lo: f64, xg: f64, buildable: f64) -> Result<Option<Choice>> {
    let room_line = |xf: f64| {
        let y = f.path(xf);
        f.tail(xf, y, buildable, f.speed_after_landing(xf, buildable))
            .ok()
            .map(|t| t.start_x - xf)
            .filter(|r| r.is_finite())
            .unwrap_or(-1.0)
    };
    // The bucket starts exactly at x_F: the last place before the ground
    // crossing where the room turns from positive to negative (near the lip
    // the buildable line meets the ground at once, so the room is negative
    // there too: scanning from the lip's end would miss this bracket).
    let Some(xf) = first_root(room_line, xg, lo, SCAN_STEP_M, X_TOL_M)? else { return Ok(None) };
    let yf = f.path(xf);
    let t = buildable.tan();
    let g = |q: f64| f.member_angle(q, yf + t * (xf - q)) + buildable;
    let Some(q) = first_root(g, lo, xf, SCAN_STEP_M, X_TOL_M)? else { return Ok(None) };
    let yq = yf + t * (xf - q);
    let tail = f.tail(xf, yf, buildable, f.speed_after_landing(xf, buildable))?;
    Ok(Some(Choice {
        choice: SurfaceChoice::BuildableLine,
        jump_length: xf,
        member_end: (q, yq),
        continuation_from: (q, yq),
        pitch: buildable,
        tail,
    }))
}

/// Sec. V.A step 3: the member the rule picks on the design path, with its
/// continuation and bucket.
///
/// # Errors
/// No member on the path, no bucket that fits, no ground crossing.
pub(crate) fn choose_member(f: &LipFrame, rule: LandingRule, buildable: f64) -> Result<Choice> {
    let xg = f.path_ground_x()?;
    // Members exist only through points below the ramp line (a popped design
    // path starts above it and crosses it at x*, Eq. 13 against y = x tan θ_T)
    // and where E ≥ h.
    let lo = first_member_x(f, MEMBER_SEARCH_START_X_M + f.path_above_ramp_until_x(), xg)?;
    if rule == LandingRule::BuildableLineToDesignPath {
        if let Some(c) = buildable_line_choice(f, lo, xg, buildable)? {
            return Ok(c);
        }
    }
    // Where the member on the path turns steeper than the buildable pitch:
    // the lowest member no steeper than the limit meets the path farthest from
    // the lip, so the crossing nearest the ground is the one (scan back from it).
    let on_path = |x: f64| f.member_angle(x, f.path(x)) + buildable;
    let x30 = if on_path(xg) < 0.0 {
        let x30 = first_root(on_path, xg, lo, SCAN_STEP_M, X_TOL_M)?;
        Some(x30.ok_or(Error::MembersSteeperThanBuildable {
            from_x_m: lo,
            to_x_m: xg,
            buildable_pitch_rad: buildable,
        })?)
    } else {
        None
    };
    let (x, choice) = match x30 {
        Some(x30) if room(f, x30) >= 0.0 => (x30, SurfaceChoice::BuildableLimit),
        Some(x30) => (fit_bucket(f, lo, x30)?, SurfaceChoice::ParentSlope),
        None => (fit_bucket(f, lo, xg)?, SurfaceChoice::ParentSlope),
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
