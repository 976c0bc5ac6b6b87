//! Sec. V.A step 1: the approach, transition and takeoff, and the design
//! speed at the lip.
//!
//! The design rider (lowest friction and C_dA of the spec's ranges) slides
//! from rest at the top of the approach over the transition and the takeoff.
//! The takeoff length (0.3 s × design speed, the USTPC guideline) and a
//! clothoid–circle–clothoid transition sized at the design speed depend on
//! that speed: both are fixed points, found by bounded iteration.

use super::spec::{JumpSpec, Parent, TransitionSpec};
use super::X_TOL_M;
use crate::error::{Error, Result};
use crate::motion::slide::{slide, SlideOptions};
use crate::numerics::root::brent;
use crate::surfaces::{JoinedProfile, Piecewise, PiecewiseBuilder, Profile};
use std::sync::Arc;

/// USTPC: the takeoff should be at least this long in time at the design speed, s.
pub const TAKEOFF_TIME_S: f64 = 0.3;
/// Fixed-point iterations for the takeoff length and transition sizing (each
/// converges geometrically; 30 is far more than the 4–6 needed).
const MAX_FIXED_POINT_ITERATIONS: usize = 30;
/// Convergence of the takeoff length fixed point, m.
const TAKEOFF_LENGTH_TOL_M: f64 = 1e-4;
/// The paper's takeoff length (Sec. III.B), m: the first guess of the
/// fixed point when the spec leaves the length to the 0.3 s rule.
pub const PAPER_TAKEOFF_LENGTH_M: f64 = 4.0;
/// The paper's transition radius (Table II), m: the first guess of the
/// start-height search when the transition is sized, not given.
pub const PAPER_TRANSITION_RADIUS_M: f64 = 15.0;
/// A sized transition is settled when its peak N/(mg) is within
/// (1 − this, 1 + this) of the limit: a limit must hold, so only 0.01 %
/// over is accepted …
const RADIUS_OVER_LIMIT_TOL: f64 = 1e-4;
/// … and 2 % under, so the transition is not needlessly long.
const RADIUS_UNDER_LIMIT_TOL: f64 = 2e-2;
/// Smallest radial part of N/(mg) the radius update divides by (keeps the
/// scale finite when the first guess is far too large).
const MIN_RADIAL_G: f64 = 0.05;
/// Largest factor by which one radius update may shrink or grow R (damps the
/// fixed point; N/mg − cos α ∝ 1/R so the factor is near 1 close to the answer).
const MAX_RADIUS_SCALE: f64 = 2.0;
/// Smallest v² of the first radius guess, m²/s² (a rider at rest would give R = 0).
const MIN_GUESS_SPEED_SQ_M2_S2: f64 = 1.0;

/// Longest approach the start-height search considers, m.
pub const MAX_APPROACH_M: f64 = 3000.0;
/// Shortest approach the start-height search considers, m.
const MIN_APPROACH_M: f64 = 0.5;
/// Doublings/halvings of the start-height bracket (2²⁰ covers any approach
/// from [`MIN_APPROACH_M`] to [`MAX_APPROACH_M`] from any first guess).
const MAX_BRACKET_DOUBLINGS: usize = 20;
/// Smallest sin(pitch) of the start-height first guess (a flat terrain start
/// would divide by 0).
const MIN_GUESS_SIN_PITCH: f64 = 0.01;
/// Tolerance of the approach length for a start height, m (0.1 mm: far below
/// survey precision).
const APPROACH_LENGTH_TOL_M: f64 = 1e-4;

/// Geometry of approach + transition + takeoff, ground frame.
pub(crate) struct Takeoff {
    /// From the start of the approach (x = 0) to the lip.
    pub profile: JoinedProfile,
    /// Where the transition starts, m.
    pub transition_start_x: f64,
    /// The lip (x, y), m.
    pub lip: (f64, f64),
    /// Transition (circle) radius, m.
    pub radius: f64,
    /// Takeoff ramp length, m.
    pub length: f64,
}

/// The takeoff at the design speed: step 1's result.
pub(crate) struct SizedTakeoff {
    pub takeoff: Takeoff,
    /// Design (maximum) lip speed, m/s.
    pub design_speed_m_s: f64,
    /// Peak N/(mg) of the design rider in the transition.
    pub peak_normal_g: f64,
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
        TransitionSpec::Circular { .. } | TransitionSpec::CircularRadialLimit { .. } => {
            b = b.arc_to_angle(radius, theta)
        }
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
    let start = if profile.is_empty() { 0.0 } else { x0 };
    profile.push(start, lip.0, 0.0, 0.0, Arc::new(pw));
    Ok(Takeoff { profile, transition_start_x: x0, lip, radius, length })
}

/// Slides the design rider to the lip: (lip speed, peak N/mg, peak v²κ/g in the transition).
fn lip_speed(spec: &JumpSpec, t: &Takeoff) -> Result<(f64, f64, f64)> {
    let c = spec.design_conditions();
    let s = slide(&t.profile, 0.0, 0.0, &c, &SlideOptions::default())?;
    let peak = s
        .peak_between(&t.profile, t.transition_start_x, t.lip.0, |p| p.normal_accel_g)
        .map_or(0.0, |p| p.normal_accel_g);
    let radial = s
        .peak_between(&t.profile, t.transition_start_x, t.lip.0, |p| p.radial_accel_g)
        .map_or(0.0, |p| p.radial_accel_g);
    Ok((s.end_speed_m_s(), peak, radial))
}

/// First guess of the transition radius: the spec's circle, or the radius at
/// which the frictionless speed down the approach's drop meets the limit.
fn first_radius_m(spec: &JumpSpec) -> f64 {
    match spec.transition {
        TransitionSpec::Circular { radius_m } => radius_m,
        TransitionSpec::ClothoidCircleClothoid { max_normal_accel_g } => {
            let c = spec.design_conditions();
            let pitch = match spec.parent {
                Parent::Slope { pitch_rad } => pitch_rad,
                Parent::Terrain(ref p) => -p.angle_rad(0.0),
            };
            let v2 = c.straight_slope_speed_sq(pitch, 0.0, spec.approach_length_m).max(MIN_GUESS_SPEED_SQ_M2_S2);
            v2 / (c.gravity_m_s2 * (max_normal_accel_g - 1.0))
        }
        TransitionSpec::CircularRadialLimit { max_radial_g } => {
            let c = spec.design_conditions();
            let pitch = match spec.parent {
                Parent::Slope { pitch_rad } => pitch_rad,
                Parent::Terrain(ref p) => -p.angle_rad(0.0),
            };
            let v2 = c.straight_slope_speed_sq(pitch, 0.0, spec.approach_length_m).max(MIN_GUESS_SPEED_SQ_M2_S2);
            // At least the smallest radius the spec accepts.
            (v2 / (c.gravity_m_s2 * max_radial_g)).max(1.0)
        }
    }
}

/// Design speed and the takeoff geometry, with the fixed points of the
/// takeoff length (0.3 s × v) and the clothoid transition radius.
pub(crate) fn size_takeoff(spec: &JumpSpec, theta: f64) -> Result<SizedTakeoff> {
    let mut radius = first_radius_m(spec);
    let mut length = spec.takeoff_length_m.unwrap_or(PAPER_TAKEOFF_LENGTH_M);
    for _ in 0..MAX_FIXED_POINT_ITERATIONS {
        let t = build_takeoff(spec, theta, radius, length)?;
        let (v, peak, radial) = lip_speed(spec, &t)?;
        let mut done = true;
        if spec.takeoff_length_m.is_none() {
            let l = TAKEOFF_TIME_S * v;
            done &= (l - length).abs() < TAKEOFF_LENGTH_TOL_M;
            length = l;
        }
        if let TransitionSpec::ClothoidCircleClothoid { max_normal_accel_g: n } = spec.transition {
            if peak > n * (1.0 + RADIUS_OVER_LIMIT_TOL) || peak < n * (1.0 - RADIUS_UNDER_LIMIT_TOL) {
                // N/mg ≈ cosα + v²/(gR): scale R by the excess of the radial part.
                radius *= ((peak - 1.0).max(MIN_RADIAL_G) / (n - 1.0)).clamp(1.0 / MAX_RADIUS_SCALE, MAX_RADIUS_SCALE);
                done = false;
            }
        }
        if let TransitionSpec::CircularRadialLimit { max_radial_g: n } = spec.transition {
            if radial > n * (1.0 + RADIUS_OVER_LIMIT_TOL) || radial < n * (1.0 - RADIUS_UNDER_LIMIT_TOL) {
                // v²/(gR) with v nearly independent of R: scale R by the excess.
                radius *= (radial / n).clamp(1.0 / MAX_RADIUS_SCALE, MAX_RADIUS_SCALE);
                done = false;
            }
        }
        if done {
            let design_speed_m_s = spec.design_speed_override_m_s.unwrap_or(v);
            return Ok(SizedTakeoff { takeoff: t, design_speed_m_s, peak_normal_g: peak });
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
            Ok(t) => -t.takeoff.lip.1 - start_height_m,
            Err(_) => -start_height_m,
        }
    };
    // First guess from a straight slope and the paper's ramp:
    // drop = L sinθA − R(cosθA − cosθT) − L_TO sinθT.
    let (pitch, r) = match (&spec.parent, spec.transition) {
        (Parent::Slope { pitch_rad }, TransitionSpec::Circular { radius_m }) => (*pitch_rad, radius_m),
        (Parent::Slope { pitch_rad }, _) => (*pitch_rad, PAPER_TRANSITION_RADIUS_M),
        (Parent::Terrain(p), _) => (-p.angle_rad(0.0), PAPER_TRANSITION_RADIUS_M),
    };
    let rise = r * (pitch.cos() - theta.cos()) + spec.takeoff_length_m.unwrap_or(PAPER_TAKEOFF_LENGTH_M) * theta.sin();
    let guess = ((start_height_m + rise) / pitch.sin().max(MIN_GUESS_SIN_PITCH)).clamp(1.0, MAX_APPROACH_M);
    let (mut lo, mut hi) = ((0.5 * guess).max(MIN_APPROACH_M), (2.0 * guess).min(MAX_APPROACH_M));
    let (mut flo, mut fhi) = (f(lo), f(hi));
    for _ in 0..MAX_BRACKET_DOUBLINGS {
        if flo <= 0.0 && fhi >= 0.0 {
            break;
        }
        if flo > 0.0 {
            lo = (0.5 * lo).max(MIN_APPROACH_M);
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
    brent(f, lo, hi, flo, fhi, APPROACH_LENGTH_TOL_M)
}
