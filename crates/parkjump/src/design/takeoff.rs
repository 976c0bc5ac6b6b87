//! Sec. V.A step 1: the approach, transition and takeoff, and the design
//! speed at the lip.
//!
//! The design rider (lowest friction and C_dA of the spec's ranges) slides
//! from rest at the top of the approach over the transition and the takeoff.
//! The takeoff length (the spec's straight time × design speed; USTPC 0.3 s) and a
//! clothoid–circle–clothoid transition sized at the design speed depend on
//! that speed: both are fixed points, found by bounded iteration.

use super::spec::{JumpSpec, Parent, TransitionSpec};
use super::X_TOL_M;
use crate::error::{Error, Result};
use crate::motion::flight::FlightOptions;
use crate::motion::slide::{
    continue_slide, ride, slide, slide_to_last_joint, Continued, Phase, Slide, SlideEnd, SlideOptions, SlidePrefix,
    SlideSample,
};
use crate::numerics::root::brent;
use crate::surfaces::{JoinedProfile, Piecewise, PiecewiseBuilder, Profile};
use serde::Serialize;
use std::sync::Arc;

/// USTPC: the takeoff should be at least this long in time at the design
/// speed, s: the default of [`JumpSpec::straight_takeoff_s`].
pub const TAKEOFF_TIME_S: f64 = 0.3;

/// The straight takeoff that takes `time_s` at `speed_m_s`: L_TO = t × v, m.
/// The one formula the design sizes its takeoff by and its checklist checks
/// it with ([`straight_takeoff_time_s`] is its inverse).
pub fn straight_takeoff_length_m(time_s: f64, speed_m_s: f64) -> f64 {
    time_s * speed_m_s
}

/// The time a straight takeoff of `length_m` takes at `speed_m_s`: L / v, s;
/// `None` at no speed.
pub fn straight_takeoff_time_s(length_m: f64, speed_m_s: f64) -> Option<f64> {
    (speed_m_s > 0.0).then(|| length_m / speed_m_s)
}
/// Fixed-point iterations for the clothoid transition radius (it converges
/// geometrically; 30 is far more than the 4–6 needed).
const MAX_FIXED_POINT_ITERATIONS: usize = 30;
/// Tolerance of the takeoff length L_TO = t × v, m (far below build
/// precision; tight enough that the lip moves by < 1e-8 m, so reported
/// positions do not depend on where in the tolerance the search stopped).
const TAKEOFF_LENGTH_TOL_M: f64 = 1e-8;
/// Ramp after the transition while the takeoff-length search slides the
/// part all its trials share, m: the longest ramp the spec's straight time
/// (or 0.3 s, if shorter) can ask for at the fastest speed a slide accepts,
/// so no trial ramp is longer (the same ramp as before the time was an input
/// for every time up to 0.3 s).
fn shared_prefix_ramp_m(spec: &JumpSpec) -> f64 {
    straight_takeoff_length_m(spec.straight_takeoff_s.max(TAKEOFF_TIME_S), crate::ranges::MAX_SPEED_M_S)
}
/// The paper's takeoff length (Sec. III.B), m: the start-height search's
/// first guess when the spec leaves the length to the 0.3 s rule.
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

/// Smallest first guess of a sized circular transition, m (the smallest
/// radius the spec accepts).
const MIN_GUESS_RADIUS_M: f64 = 1.0;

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
    /// Where the design rider left the snow before the lip (only with a given design speed).
    pub left_snow: Option<LeftSnow>,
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
            // Each clothoid (curvature 0 ↔ 1/R over lc = R·turn/2) turns
            // lc/(2R), a quarter of the turn; the arc turns the middle half.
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

/// Where the design rider leaves the snow before the lip (a crest of the
/// approach taken fast), flies and lands again on the approach.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LeftSnow {
    /// Where the rider leaves the snow, ground-frame x, m.
    pub x_m: f64,
    /// How far before the lip that is, horizontally, m.
    pub before_lip_m: f64,
    /// Speed there, m/s.
    pub speed_m_s: f64,
}

/// The design rider's run to the lip. The transition's peak is measured
/// only when asked for ([`LipRun::peak_g`]), and only the one asked for:
/// the takeoff-length search slides about ten times and needs only the lip
/// speed, and each peak search samples the slide 400 times.
struct LipRun {
    speed_m_s: f64,
    /// The slide phases (one, unless the rider left the snow before the lip).
    slides: Vec<Slide>,
    /// Where the rider first left the snow before the lip, if anywhere.
    left_snow: Option<LeftSnow>,
}

/// Which peak of the transition a [`LipRun`] is asked for.
#[derive(Debug, Clone, Copy)]
enum TransitionPeak {
    /// N/(mg): what the rider's legs feel (the clothoid transition's limit).
    Normal,
    /// v²κ/g: the radial part alone (the radial-limit transition's limit).
    Radial,
}

impl LipRun {
    /// The peak N/(mg) or v²κ/g over the transition and takeoff, from the
    /// slide phases that cross it.
    ///
    /// # Errors
    /// No slide phase crosses the transition (the rider flies over all of it).
    fn peak_g(&self, t: &Takeoff, which: TransitionPeak) -> Result<f64> {
        let (what, f): (&'static str, fn(&SlideSample) -> f64) = match which {
            TransitionPeak::Normal => ("the peak normal acceleration", |p| p.normal_accel_g),
            TransitionPeak::Radial => ("the peak radial acceleration", |p| p.radial_accel_g),
        };
        let mut best: Option<f64> = None;
        for s in &self.slides {
            if let Some(p) = s.peak_between(&t.profile, t.transition_start_x, t.lip.0, what, f)? {
                best = Some(best.map_or(f(&p), |b| b.max(f(&p))));
            }
        }
        best.ok_or(Error::NoSolution {
            what: "transition peak",
            reason: format!(
                "the design rider is in the air over the whole transition (x = {:.2} m to the lip at {:.2} m)",
                t.transition_start_x, t.lip.0
            ),
        })
    }
}

/// Slides the design rider to the lip. A rider who leaves the snow before
/// the lip makes the slide's end speed meaningless (it is the speed at the
/// crest): when the design speed comes from this run, that is an error
/// naming the place; when the spec gives the design speed, the rider is
/// flown and landed again on the approach ([`ride`]) so that the transition's
/// normal acceleration is still measured, and the place is reported.
fn lip_run(spec: &JumpSpec, t: &Takeoff) -> Result<LipRun> {
    let c = spec.design_conditions();
    let s = slide(&t.profile, 0.0, 0.0, &c, &SlideOptions::default())?;
    if s.end == SlideEnd::ReachedEnd {
        return Ok(LipRun { speed_m_s: s.end_speed_m_s(), slides: vec![s], left_snow: None });
    }
    let left = LeftSnow { x_m: s.last.x_m, before_lip_m: t.lip.0 - s.last.x_m, speed_m_s: s.last.speed_m_s };
    if spec.design_speed_override_m_s.is_none() {
        return Err(Error::LeavesSnowBeforeLip {
            x_m: left.x_m,
            before_lip_m: left.before_lip_m,
            speed_m_s: left.speed_m_s,
        });
    }
    let r = ride(&t.profile, 0.0, 0.0, &c, &SlideOptions::default(), &FlightOptions::default())?;
    let slides: Vec<Slide> =
        r.phases.into_iter().filter_map(|p| if let Phase::Slide(s) = p { Some(s) } else { None }).collect();
    let last = slides.last().map(|s| s.end_speed_m_s()).ok_or(Error::NoSolution {
        what: "lip speed",
        reason: "the design rider never slides on the approach".into(),
    })?;
    Ok(LipRun { speed_m_s: last, slides, left_snow: Some(left) })
}

/// First guess of the transition radius: the spec's circle, or the radius at
/// which the frictionless speed down the approach's drop meets the limit.
fn first_radius_m(spec: &JumpSpec) -> f64 {
    let approach_v2 = || {
        let c = spec.design_conditions();
        let pitch = match spec.parent {
            Parent::Slope { pitch_rad } => pitch_rad,
            Parent::Terrain(ref p) => -p.angle_rad(0.0),
        };
        let v2 = c.straight_slope_speed_sq(pitch, 0.0, spec.approach_length_m).max(MIN_GUESS_SPEED_SQ_M2_S2);
        (v2, c.gravity_m_s2)
    };
    match spec.transition {
        TransitionSpec::Circular { radius_m } => radius_m,
        TransitionSpec::ClothoidCircleClothoid { max_normal_accel_g } => {
            let (v2, g) = approach_v2();
            v2 / (g * (max_normal_accel_g - 1.0))
        }
        TransitionSpec::CircularRadialLimit { max_radial_g } => {
            let (v2, g) = approach_v2();
            // At least the smallest radius the spec accepts.
            (v2 / (g * max_radial_g)).max(MIN_GUESS_RADIUS_M)
        }
    }
}

/// The takeoff of ramp length `length` (m) with its transition settled: a
/// circle as given, or the clothoid–circle–clothoid radius whose peak
/// N/(mg) meets the limit (a fixed point from `radius` (m), which converges
/// geometrically because N/mg − cos α ∝ 1/R). Returns the takeoff and the
/// design rider's run to its lip.
fn settle_transition(spec: &JumpSpec, theta: f64, length: f64, radius: &mut f64) -> Result<(Takeoff, LipRun)> {
    for _ in 0..MAX_FIXED_POINT_ITERATIONS {
        let t = build_takeoff(spec, theta, *radius, length)?;
        let run = lip_run(spec, &t)?;
        // The sized quantity, its limit, and the radius scale that moves it onto the limit.
        let (value, limit, scale) = match spec.transition {
            TransitionSpec::Circular { .. } => return Ok((t, run)),
            // N/mg ≈ cosα + v²/(gR): scale R by the excess of the radial part.
            TransitionSpec::ClothoidCircleClothoid { max_normal_accel_g: n } => {
                let normal = run.peak_g(&t, TransitionPeak::Normal)?;
                (normal, n, (normal - 1.0).max(MIN_RADIAL_G) / (n - 1.0))
            }
            // v²/(gR) with v nearly independent of R: scale R by the excess.
            TransitionSpec::CircularRadialLimit { max_radial_g: n } => {
                let radial = run.peak_g(&t, TransitionPeak::Radial)?;
                (radial, n, radial / n)
            }
        };
        if value <= limit * (1.0 + RADIUS_OVER_LIMIT_TOL) && value >= limit * (1.0 - RADIUS_UNDER_LIMIT_TOL) {
            return Ok((t, run));
        }
        *radius *= scale.clamp(1.0 / MAX_RADIUS_SCALE, MAX_RADIUS_SCALE);
    }
    Err(Error::NoSolution {
        what: "transition sizing",
        reason: format!(
            "the transition radius did not settle in {MAX_FIXED_POINT_ITERATIONS} iterations (last R = {radius:.3} m)"
        ),
    })
}

/// Sec. V.A step 1: the design speed and the takeoff it is reached on.
///
/// With the takeoff length left to the straight-time rule (t =
/// [`JumpSpec::straight_takeoff_s`], USTPC 0.3 s) and the design speed given,
/// L_TO = t × that speed. With the design speed the lip speed,
/// L_TO = t × v(L_TO) is solved as a root of r(L) = t v(L) − L. The lip speed
/// v falls as the ramp (which climbs) grows, so r falls from r(0) = t v(0) > 0
/// and r(t v(0)) ≤ 0: [0, t v(0)] brackets the one root, and Brent refines
/// it. A ramp so long that the rider stops on it counts as v = 0 (r = −L),
/// which keeps the bracket's sign, so the search never starts from a guess
/// the rider cannot climb.
///
/// # Errors
/// The rider stops before the lip even with no ramp; the transition does
/// not settle; the errors of the slide.
pub(crate) fn size_takeoff(spec: &JumpSpec, theta: f64) -> Result<SizedTakeoff> {
    let mut radius = first_radius_m(spec);
    let time_s = spec.straight_takeoff_s;
    let length = match (spec.takeoff_length_m, spec.design_speed_override_m_s) {
        (Some(l), _) => l,
        // The checklist holds the takeoff to the design speed: size it at that speed.
        (None, Some(v)) => straight_takeoff_length_m(time_s, v),
        (None, None) => {
            // A circular transition is slid once, up to where the ramp starts
            // (the speed there is the lip speed with no ramp); a sized one is
            // settled on no ramp.
            let prefix = approach_prefix(spec, theta, radius);
            let v0 = match &prefix {
                Some(p) => p.end_speed_m_s(),
                None => settle_transition(spec, theta, 0.0, &mut radius)?.1.speed_m_s,
            };
            let hi = straight_takeoff_length_m(time_s, v0);
            let start_radius = radius;
            let r = |l: f64| -> f64 {
                match prefix.as_ref().map(|p| ramp_run(spec, theta, start_radius, l, p)) {
                    Some(Ok(Some((_, Some(run))))) => return straight_takeoff_length_m(time_s, run.speed_m_s) - l,
                    Some(Ok(Some((_, None)))) => return -l,
                    _ => {}
                }
                let mut radius = start_radius;
                match settle_transition(spec, theta, l, &mut radius) {
                    Ok((_, run)) => straight_takeoff_length_m(time_s, run.speed_m_s) - l,
                    Err(Error::RiderStops { .. }) => -l,
                    Err(_) => f64::NAN,
                }
            };
            let length = brent(r, 0.0, hi, hi, r(hi), TAKEOFF_LENGTH_TOL_M)?;
            if let Some(Ok(Some((takeoff, Some(run))))) =
                prefix.as_ref().map(|p| ramp_run(spec, theta, radius, length, p))
            {
                return sized(spec, takeoff, run);
            }
            length
        }
    };
    let (takeoff, run) = settle_transition(spec, theta, length, &mut radius)?;
    sized(spec, takeoff, run)
}

/// Step 1's result from the takeoff and the design rider's run to its lip.
fn sized(spec: &JumpSpec, takeoff: Takeoff, run: LipRun) -> Result<SizedTakeoff> {
    let design_speed_m_s = spec.design_speed_override_m_s.unwrap_or(run.speed_m_s);
    let peak_normal_g = run.peak_g(&takeoff, TransitionPeak::Normal)?;
    Ok(SizedTakeoff { takeoff, design_speed_m_s, peak_normal_g, left_snow: run.left_snow })
}

/// The design rider's slide over the approach and a circular transition (of
/// the spec, which does not depend on the ramp length), stopped where the
/// ramp starts: the part of every run to the lip that the takeoff-length
/// search shares. Slid with a ramp of [`shared_prefix_ramp_m`] after it (any
/// ramp makes the transition's end a joint to stop at; the slide never
/// evaluates the ramp: past a joint it sees the piece before it continued).
/// `None` for a sized transition (its radius changes with the ramp) or a
/// rider who does not slide all the way onto the ramp, or a takeoff or slide
/// that fails (the whole runs say what happens, and why).
fn approach_prefix(spec: &JumpSpec, theta: f64, radius: f64) -> Option<SlidePrefix> {
    if !matches!(spec.transition, TransitionSpec::Circular { .. }) {
        return None;
    }
    let t = build_takeoff(spec, theta, radius, shared_prefix_ramp_m(spec)).ok()?;
    slide_to_last_joint(&t.profile, 0.0, 0.0, &spec.design_conditions(), &SlideOptions::default()).ok()?
}

/// The run to the lip of the ramp of length `length` (m) continued from the
/// shared `prefix`: the takeoff and the run (`None` if the rider stops on the
/// ramp), the same to the bit as [`settle_transition`]'s for a circular
/// transition. `Ok(None)` when the prefix cannot be reused here (the rider
/// leaves the snow, or the takeoff ends before the ramp starts):
/// use [`settle_transition`].
fn ramp_run(
    spec: &JumpSpec,
    theta: f64,
    radius: f64,
    length: f64,
    prefix: &SlidePrefix,
) -> Result<Option<(Takeoff, Option<LipRun>)>> {
    let t = build_takeoff(spec, theta, radius, length)?;
    let c = spec.design_conditions();
    Ok(match continue_slide(&t.profile, prefix, &c, &SlideOptions::default())? {
        Some(Continued::Done(s)) if s.end == SlideEnd::ReachedEnd => {
            let run = LipRun { speed_m_s: s.end_speed_m_s(), slides: vec![s], left_snow: None };
            Some((t, Some(run)))
        }
        Some(Continued::Stopped) => Some((t, None)),
        _ => None,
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
        return Err(Error::NoSolutionInBracket {
            what: "approach length",
            field: "start_height_above_lip_m",
            low: lo,
            high: hi,
            unit: "m",
            goal: format!("puts the start {start_height_m} m above the lip"),
        });
    }
    brent(f, lo, hi, flo, fhi, APPROACH_LENGTH_TOL_M)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The takeoff-length search continues one shared slide over the
    /// approach and transition onto each ramp: the run to the lip must be
    /// the whole slide's, to the bit (the design's printed numbers depend on
    /// it), and the shortcut must be taken for the ramps the search tries.
    #[test]
    fn continued_ramp_runs_are_the_whole_slides_to_the_bit() {
        for spec in [
            JumpSpec::default(),
            JumpSpec { approach_length_m: 40.0, efh_m: 0.5, ..JumpSpec::default() },
            JumpSpec { parent: Parent::Slope { pitch_rad: 10f64.to_radians() }, ..JumpSpec::default() },
        ] {
            let theta = spec.takeoff_angle_rad;
            let mut radius = first_radius_m(&spec);
            let (_, run0) = settle_transition(&spec, theta, 0.0, &mut radius).unwrap();
            let hi = TAKEOFF_TIME_S * run0.speed_m_s;
            let prefix = approach_prefix(&spec, theta, radius).expect("a shared approach slide");
            // The shared slide's speed where the ramp starts is the lip speed with no
            // ramp (the search's bracket), to the slide's tolerance (rtol 1e-10).
            let v0 = prefix.end_speed_m_s();
            assert!((v0 / run0.speed_m_s - 1.0).abs() < 1e-9, "{v0} vs {}", run0.speed_m_s);
            for l in [1e-6, 0.01, 0.3, 1.0, 2.5, 0.9 * hi, hi] {
                // The prefix never looked past the transition (its last step's
                // stages past the joint saw the circle continued): every ramp
                // continues it.
                let (t, run) = ramp_run(&spec, theta, radius, l, &prefix).unwrap().expect("continued");
                let run = run.expect("the rider reaches the lip");
                let (whole_t, whole) = settle_transition(&spec, theta, l, &mut radius.clone()).unwrap();
                assert_eq!(t.lip, whole_t.lip, "lip at L = {l} m");
                assert_eq!(run.speed_m_s.to_bits(), whole.speed_m_s.to_bits(), "lip speed at L = {l} m");
                assert_eq!(run.slides, whole.slides, "the slide at L = {l} m");
            }
        }
    }
}
