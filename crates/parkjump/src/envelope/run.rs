//! Running an envelope: every case slid (once per friction × drag × air ×
//! wind × mass × start point), flown (per lift × rider height × pop ×
//! sideways speed) and held to every criterion, in parallel; results folded
//! into counts, worst cases, ranges and maps as they come, so memory does
//! not grow with the number of cases.

use super::jump::{Approach, EnvelopeJump, RunUp};
use super::schedule::{start_schedule, StartSchedule};
use super::space::{check_cases, Criteria, Parameter, Parameters, Space};
use crate::conditions::Conditions;
use crate::error::{Error, Result};
use crate::motion::flight::{land_in_valid_conditions, lip_to_landing_m, FlightOptions, LeaveChecks, Lip};
use crate::motion::slide::{slide, SlideEnd, SlideOptions};
use crate::surfaces::offset::{mass_centre_at_lip_m, OffsetProfile};
use crate::surfaces::Profile;
use crate::sweep::{Axis, ConditionAxes};
use serde::Serialize;

/// Slack on the straight-takeoff criterion, s: [`crate::design::jump`] sizes
/// the takeoff to 0.3 s × the design speed by a fixed point that settles to
/// 1e-4 m of length (≈1e-5 s); without slack the design rider could fail the
/// design's own rule by that rounding.
const STRAIGHT_TAKEOFF_TOL_S: f64 = 1e-4;

/// Relative slack on the transition criterion: [`crate::design::jump`] sizes
/// a radial-limit transition until its peak v²/R is within 0.01 % over the
/// limit at the design speed, so the design rider may sit that far above it.
/// Both slacks are documented in docs/modelling.md ("Numerical slack on the
/// limits"); a test holds the two together.
const TRANSITION_G_TOL_REL: f64 = 1e-4;

/// Numerical settings of an envelope run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvelopeOptions {
    /// Slides down the approach.
    pub slide: SlideOptions,
    /// Flights.
    pub flight: FlightOptions,
}

/// Flight tolerances of an envelope (relative and absolute, m and m/s):
/// looser than a single flight's 1e-8 because an envelope asks only whether
/// each case meets criteria stated to a centimetre (EFH 1.5 m, a landing
/// zone, a width): at 1e-6 the landing point moves by well under a millimetre
/// and the EFH by about 1e-4 m, with about half the integration steps.
pub const ENVELOPE_FLIGHT_TOL: f64 = 1e-6;

/// First integration step of an envelope flight, s: about the step the
/// error control settles on over the rest of the flight (0.4–0.6 s at
/// [`ENVELOPE_FLIGHT_TOL`]). The integrator's own guess (0.01 |y|/|y'|,
/// about 1 ms for a mass centre a metre from the lip at 15 m/s) would take
/// three steps to grow to it; the 0.1 s first step this replaced cost most
/// flights a step (over the benchmark's space 4.05 steps a flight then,
/// 3.24 now; of 0.4, 0.5, 0.6 and 1 s, 0.5 s takes the fewest
/// instructions). Were it too long, the step controller rejects and shortens
/// it, so the tolerance holds whatever the first step. The first moments of
/// the flight are looked at as closely as before, and for longer:
/// [`ENVELOPE_LEAVE_CHECKS`].
pub const ENVELOPE_FIRST_STEP_S: f64 = 0.5;

/// Until the rider is seen above the snow, an envelope flight looks for
/// them there every 0.025 s for the first second after takeoff, whatever
/// the integration steps (then the steps' own checks, at most
/// [`ENVELOPE_EVENT_SPACING_S`] apart, go on looking).
///
/// Why: a slow rider who drops off the lip or pops down may be above the
/// snow only briefly before touching it (on the deck, the lip's arc, the
/// first metre of a landing), and a landing counts only once the rider has
/// been seen above the snow. With a 0.1 s first step the checks were
/// 0.025 s apart for 0.1 s and then wherever the next steps' checks fell,
/// so whether such a rider landed depended on the step lengths. Of
/// `envelope design`'s 600 default cases, with these checks the same cases
/// land as with the 0.1 s first step; with them for only the first 0.1 s, 4
/// more found no landing. Over 6 000 random tabletops (riders 2–22 m/s,
/// pop −2.6 to 1.2 m/s), every landing is the 0.1 s first step's but for 19
/// slow riders (2–5.3 m/s) who pop down: 17 land now where that search never
/// saw them above the snow and flew them on under it, 2 the other way round.
pub const ENVELOPE_LEAVE_CHECKS: LeaveChecks = LeaveChecks { spacing_s: 0.025, count: 40 };

/// Over a landing that starts past the lip (a gap or step-up), the leave
/// checks are every 2 ms for the first second instead.
///
/// Why: a landing counts only once the rider has been seen above the snow,
/// and a step's face can be a few centimetres of flight from the lip (a
/// 1 m step 0.8 m past the lip is met by a 0.9 m rider's mass centre 0.2 m
/// out, 0.02 s after takeoff at 9 m/s). Seen first at 0.025 s, inside the
/// step, such a rider was never above the snow there, flew on inside it and
/// "landed" on its far side with every criterion met. A rider who leaves
/// the lip is above its arc within a millisecond or two (the arc falls away
/// from the path as (v t)²/2h); one who pushes into it is not, and rolls
/// over it as before. The checks stop once the rider is seen above the
/// snow, so most flights make one.
pub const GAP_LEAVE_CHECKS: LeaveChecks = LeaveChecks { spacing_s: 0.002, count: 500 };

/// Width to which an envelope flight's landing time is refined, s: 1e-6 s is
/// 3e-5 m of path at 30 m/s and moves the EFH by under 1e-5 m (the landing
/// velocity changes by g × 1e-6 s), both far inside
/// [`ENVELOPE_FLIGHT_TOL`]'s landing error (a single flight refines to
/// 1e-12 s).
pub const ENVELOPE_EVENT_TOL_S: f64 = 1e-6;

/// Longest integration step of an envelope flight, s. A single flight caps
/// its steps at 0.5 s so that its three landing checks inside each are at
/// most 0.125 s apart; at [`ENVELOPE_FLIGHT_TOL`] the error control would
/// often take longer ones (drag bends a park flight over 7–30 s). An
/// envelope flight lets them grow to 1 s and keeps the checks' spacing
/// ([`ENVELOPE_EVENT_SPACING_S`]): 3.5 steps per flight instead of 3.9 over
/// the benchmark's space, the same checks. Not longer: a step that
/// overshoots the landing by seconds is integrated for nothing.
pub const ENVELOPE_MAX_STEP_S: f64 = 1.0;

/// Longest time between two landing checks of an envelope flight, s: the
/// single flight's 0.5 s step / 4 (a rider at 15 m/s is checked every
/// 1.9 m of path, the first step every 0.025 s).
pub const ENVELOPE_EVENT_SPACING_S: f64 = 0.125;

impl Default for EnvelopeOptions {
    fn default() -> Self {
        let mut flight = FlightOptions::default();
        flight.ode.rtol = ENVELOPE_FLIGHT_TOL;
        flight.ode.atol = ENVELOPE_FLIGHT_TOL;
        flight.ode.first_step = ENVELOPE_FIRST_STEP_S;
        flight.ode.event_tol = ENVELOPE_EVENT_TOL_S;
        flight.ode.max_step = ENVELOPE_MAX_STEP_S;
        flight.ode.event_spacing = ENVELOPE_EVENT_SPACING_S;
        flight.leave_checks = ENVELOPE_LEAVE_CHECKS;
        Self { slide: SlideOptions::default(), flight }
    }
}

/// One criterion, named as in the JSON.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Criterion {
    /// The rider reaches the lip on the snow (does not stop on the approach).
    ReachesLip,
    /// Peak radial acceleration v²/R in the transition ≤ the limit, g.
    TransitionG,
    /// The straight takeoff is at least the limit × the rider's lip speed
    /// long (USTPC: 0.3 s × the takeoff speed): the value is length / lip speed, s.
    StraightTakeoff,
    /// The landing's foot point lies on the landing area (past a tabletop's
    /// knuckle, before a design's bucket), m from the lip.
    LandingZone,
    /// EFH ≤ the limit, m.
    Efh,
    /// Sideways landing offset ≤ half the landing's width there, m.
    LandingWidth,
}

impl Criterion {
    /// The JSON name.
    pub fn name(self) -> &'static str {
        match self {
            Self::ReachesLip => "reaches_lip",
            Self::TransitionG => "transition_g",
            Self::StraightTakeoff => "straight_takeoff",
            Self::LandingZone => "landing_zone",
            Self::Efh => "efh",
            Self::LandingWidth => "landing_width",
        }
    }
    /// Unit of the criterion's value.
    pub fn unit(self) -> &'static str {
        match self {
            Self::ReachesLip => "m/s",
            Self::TransitionG => "g",
            Self::StraightTakeoff => "s",
            Self::LandingZone | Self::Efh | Self::LandingWidth => "m",
        }
    }
}

const ALL_CRITERIA: [Criterion; 6] = [
    Criterion::ReachesLip,
    Criterion::TransitionG,
    Criterion::StraightTakeoff,
    Criterion::LandingZone,
    Criterion::Efh,
    Criterion::LandingWidth,
];

/// The worst case for one criterion.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Worst {
    /// The criterion's quantity in that case (`None`: it could not be
    /// measured, e.g. no landing), in the criterion's unit.
    pub value: Option<f64>,
    /// The limit it is held to there (for `landing_width` the half width at
    /// the landing x; for `landing_zone` the nearer end of the area).
    pub limit: Option<f64>,
    /// How far inside the limit (positive) or outside (negative), in the
    /// criterion's unit; `None` when the value could not be measured.
    pub margin: Option<f64>,
    /// The case.
    pub parameters: Parameters,
    /// Why the case has no value, if it has none.
    pub failure: Option<String>,
}

/// Why a case could not be measured for a criterion: the kind of the
/// error that left it without a value (its message, with the numbers, is
/// the worst case's `failure`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Unmeasured {
    /// The rider stops before the lip ([`Error::StopsBeforeLip`]).
    StopsBeforeLip,
    /// The rider leaves the snow before the lip ([`Error::LeavesSnowOnRunUp`]).
    LeavesSnowBeforeLip,
    /// The rider cannot start to slide from rest ([`Error::CannotStart`]).
    CannotStart,
    /// The flight leaves the end of the landing ([`Error::FlewPastEnd`]).
    FliesPastEnd,
    /// The rider comes down short of a landing that starts past a gap or
    /// step ([`Error::ShortOfGap`], [`Error::FallsIntoGap`], [`Error::RollsIntoGap`]).
    ShortOfLanding,
    /// The mass centre starts inside the landing's surface
    /// ([`Error::StrikesEdgeAtTakeoff`]).
    StrikesEdgeAtTakeoff,
    /// The rider never rises above the snow ([`Error::NeverAboveSnow`],
    /// [`Error::NeverLeavesSnow`]).
    NeverAboveSnow,
    /// No landing within the flight-time limit ([`Error::NoLanding`]).
    NoLanding,
    /// Anything else (a numerical failure, a start point off the approach).
    Other,
}

/// Number of [`Unmeasured`] kinds.
const UNMEASURED_KINDS: usize = 9;

impl Unmeasured {
    /// Every kind, in order (ties for the commonest go to the earlier).
    pub const ALL: [Unmeasured; UNMEASURED_KINDS] = [
        Self::StopsBeforeLip,
        Self::LeavesSnowBeforeLip,
        Self::CannotStart,
        Self::FliesPastEnd,
        Self::ShortOfLanding,
        Self::StrikesEdgeAtTakeoff,
        Self::NeverAboveSnow,
        Self::NoLanding,
        Self::Other,
    ];
    /// The kind of `e`.
    pub fn of(e: &Error) -> Self {
        match e {
            Error::StopsBeforeLip { .. } | Error::RiderStops { .. } => Self::StopsBeforeLip,
            Error::LeavesSnowOnRunUp { .. } | Error::LeavesSnowBeforeLip { .. } => Self::LeavesSnowBeforeLip,
            Error::CannotStart { .. } => Self::CannotStart,
            Error::FlewPastEnd { .. } => Self::FliesPastEnd,
            Error::ShortOfGap { .. } | Error::FallsIntoGap { .. } | Error::RollsIntoGap { .. } => Self::ShortOfLanding,
            Error::StrikesEdgeAtTakeoff { .. } => Self::StrikesEdgeAtTakeoff,
            Error::NeverAboveSnow { .. } | Error::NeverLeavesSnow { .. } => Self::NeverAboveSnow,
            Error::NoLanding { .. } => Self::NoLanding,
            _ => Self::Other,
        }
    }
    /// What `n` such cases do: "1 case stops before the lip", "12 cases stop before the lip".
    pub fn cases_phrase(self, n: usize) -> String {
        let (one, many) = match self {
            Self::StopsBeforeLip => ("stops before the lip", "stop before the lip"),
            Self::LeavesSnowBeforeLip => ("leaves the snow before the lip", "leave the snow before the lip"),
            Self::CannotStart => ("cannot start to slide", "cannot start to slide"),
            Self::FliesPastEnd => ("flies past the end of the landing", "fly past the end of the landing"),
            Self::ShortOfLanding => {
                ("comes down short of the landing (a gap or step)", "come down short of the landing (a gap or step)")
            }
            Self::StrikesEdgeAtTakeoff => {
                ("strikes the landing's edge at takeoff", "strike the landing's edge at takeoff")
            }
            Self::NeverAboveSnow => ("never rises above the snow", "never rise above the snow"),
            Self::NoLanding => {
                ("finds no landing within the flight-time limit", "find no landing within the flight-time limit")
            }
            Self::Other => ("could not be computed", "could not be computed"),
        };
        if n == 1 {
            format!("1 case {one}")
        } else {
            format!("{n} cases {many}")
        }
    }
    fn index(self) -> usize {
        Self::ALL.iter().position(|&k| k == self).unwrap_or(UNMEASURED_KINDS - 1)
    }
}

/// How many cases could not be measured for one reason.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct UnmeasuredCount {
    /// Why.
    pub reason: Unmeasured,
    /// Cases.
    pub cases: usize,
}

/// One criterion over the whole space.
///
/// A case is *measured* for a criterion when it has the criterion's value:
/// `reaches_lip` the lip speed, `transition_g` the transition's peak and
/// `straight_takeoff` the straight's time, from a slide that reaches the lip
/// on the snow (a rider who stops or leaves the snow before it has none,
/// even one who stops on the straight takeoff after riding the whole
/// transition: the envelope takes the peak only from a slide that reaches
/// the lip, so passes, `worst` and `worst_measured` count the same cases);
/// the landing criteria a landing on the landing surface. A case that is
/// not measured fails the criterion. `passed` + the measured cases outside
/// the limit + `unmeasured_cases` = the cases.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CriterionResult {
    /// Which.
    pub name: Criterion,
    /// Unit of `worst.value`.
    pub unit: &'static str,
    /// Cases that meet it.
    pub passed: usize,
    /// `passed` / cases.
    pub pass_fraction: f64,
    /// The case with the least margin (one that could not be measured, with
    /// no value, when there is any).
    pub worst: Option<Worst>,
    /// The measured case with the least margin (`None`: no case was measured).
    pub worst_measured: Option<Worst>,
    /// Cases that could not be measured for it.
    pub unmeasured_cases: usize,
    /// The commonest reason among them, with its count (ties: the earlier
    /// in [`Unmeasured::ALL`]); `None` when every case was measured.
    pub commonest_unmeasured: Option<UnmeasuredCount>,
}

/// Smallest and largest value of an outcome.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Range {
    /// Smallest.
    pub min: f64,
    /// Largest.
    pub max: f64,
}

/// The ranges of the outcomes over every case that has them.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct OutcomeRanges {
    /// No-pop takeoff speed, m/s.
    pub takeoff_speed_m_s: Option<Range>,
    /// Peak v²/R in the transition, g.
    pub transition_g: Option<Range>,
    /// Straight takeoff length over the lip speed, s.
    pub straight_takeoff_s: Option<Range>,
    /// Landing x: the landing's foot point from the lip, horizontally, m
    /// (the paper's jump distance x_L).
    pub landing_x_m: Option<Range>,
    /// The straight line from where the rider leaves the snow (the lip) to
    /// the landing's foot point on the snow, m
    /// ([`crate::motion::flight::lip_to_landing_m`]; the jump distance is
    /// the horizontal `landing_x_m`).
    pub lip_to_landing_m: Option<Range>,
    /// EFH, m.
    pub efh_m: Option<Range>,
    /// Sideways landing offset, m.
    pub lateral_offset_m: Option<Range>,
    /// Flight time, s.
    pub flight_time_s: Option<Range>,
    /// Where the rider leaves the snow: x from the lip, m, negative before
    /// it (0 for every rider who reaches the lip on the snow and takes off
    /// there; a jump given by its takeoff speeds takes off at the lip).
    /// Over every case whose slide reaches the lip or leaves the snow
    /// before it (not one who stops).
    pub leave_x_from_lip_m: Option<Range>,
}

/// EFH over two parameters (the others at their worst, and marginalised).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Map {
    /// The horizontal axis.
    pub x: Parameter,
    /// The vertical axis.
    pub y: Parameter,
    /// Its values.
    pub x_values: Vec<f64>,
    /// Its values.
    pub y_values: Vec<f64>,
    /// Largest EFH over every other parameter, m, `[iy][ix]` (`None`: no case landed).
    pub worst_efh_m: Vec<Vec<Option<f64>>>,
    /// Fraction of the cell's cases that meet every criterion, `[iy][ix]`.
    pub pass_fraction: Vec<Vec<f64>>,
    /// The EFH criterion, m (the contour to draw).
    pub criterion_m: f64,
}

/// The two axes of a map.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MapSpec {
    /// Horizontal axis.
    pub x: Parameter,
    /// Vertical axis.
    pub y: Parameter,
}

/// An envelope: how the jump does over the whole space.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Envelope {
    /// Cases run.
    pub cases: usize,
    /// Cases meeting every criterion.
    pub passed: usize,
    /// `passed` / `cases`.
    pub pass_fraction: f64,
    /// The criteria that apply to this jump, in order.
    pub criteria: Vec<CriterionResult>,
    /// The limits used.
    pub limits: Criteria,
    /// Outcome ranges.
    pub ranges: OutcomeRanges,
    /// Cases whose rider leaves the snow before the lip (a convex crest of
    /// the run-up taken fast: where the normal force vanishes); they fail
    /// every criterion (they do not take off from the lip).
    pub left_snow_before_lip_cases: usize,
    /// The maps asked for.
    pub maps: Vec<Map>,
    /// Start points per snow condition, when approach lengths were swept.
    pub start_schedule: Option<StartSchedule>,
}

impl Envelope {
    /// The criterion that binds, with its result: the one that fails the
    /// most cases (the least `passed`), and of those that fail equally many,
    /// the one with the least margin relative to its limit; `None` when there
    /// are no criteria.
    ///
    /// Why cases first: a worst case that cannot be measured (a rider who
    /// stops on the approach, one who never lands) has margin −∞, so by margin
    /// alone a criterion met by 98.9 % of the cases "bound" over one met by
    /// 23.4 %, and the user was sent to change the wrong thing.
    pub fn binding(&self) -> Option<&CriterionResult> {
        self.criteria
            .iter()
            .min_by(|a, b| a.passed.cmp(&b.passed).then(relative_margin(a).total_cmp(&relative_margin(b))))
    }
}

/// Margin as a fraction of the limit (−∞ for an unmeasurable worst case).
pub(crate) fn relative_margin(c: &CriterionResult) -> f64 {
    match &c.worst {
        Some(Worst { margin: Some(m), limit: Some(l), .. }) => m / l.abs().max(1.0),
        Some(Worst { margin: Some(m), .. }) => *m,
        Some(_) => f64::NEG_INFINITY,
        None => f64::INFINITY,
    }
}

/// What happened at the lip for one slide (or one given speed).
#[derive(Debug)]
pub(crate) struct Takeoff {
    /// No-pop lip speed, m/s.
    pub(crate) speed_m_s: Option<f64>,
    /// Peak v²/R in the transition, g.
    pub(crate) peak_g: Option<f64>,
    /// Straight takeoff length / lip speed, s.
    pub(crate) straight_s: Option<f64>,
    /// Why there is no lip speed.
    pub(crate) failure: Option<Error>,
    /// Where the rider leaves the snow, x from the lip, m (0 at the lip,
    /// negative before it; `None`: they stop on the snow, or no slide).
    pub(crate) leave_x_from_lip_m: Option<f64>,
}

impl Takeoff {
    /// No takeoff, because of `e` (with where the rider left the snow, if they did).
    fn failed(e: Error) -> Self {
        let leave_x_from_lip_m = match e {
            Error::LeavesSnowOnRunUp { before_lip_m, .. } => Some(-before_lip_m),
            _ => None,
        };
        Self { speed_m_s: None, peak_g: None, straight_s: None, failure: Some(e), leave_x_from_lip_m }
    }
}

/// One case's criterion: Some((value, limit, margin)) or unmeasurable.
type Check = Option<(f64, f64, f64)>;

struct WorstAcc {
    margin: f64,
    case: u64,
    value: Option<(f64, f64)>,
    parameters: Parameters,
    failure: Option<String>,
}

impl WorstAcc {
    /// As reported for criterion `name`.
    fn result(&self, name: Criterion) -> Worst {
        Worst {
            value: self.value.map(|v| v.0),
            limit: self.value.map(|v| v.1).filter(|_| name != Criterion::ReachesLip),
            margin: self.value.map(|_| self.margin),
            parameters: self.parameters,
            failure: self.failure.clone(),
        }
    }
}

#[derive(Clone)]
struct CellAcc {
    max_efh: f64,
    n: u32,
    passed: u32,
}

struct Acc {
    cases: usize,
    passed: usize,
    crit_passed: [usize; 6],
    worst: [Option<WorstAcc>; 6],
    /// The least-margin case among those with a value, per criterion.
    worst_measured: [Option<WorstAcc>; 6],
    /// Cases without a value, per criterion and [`Unmeasured`] kind.
    unmeasured: [[usize; UNMEASURED_KINDS]; 6],
    /// Cases whose rider left the snow before the lip.
    left_before_lip: usize,
    ranges: [Option<Range>; 9],
    maps: Vec<Vec<CellAcc>>,
    schedule: Vec<(u32, u32)>,
}

fn widen(r: &mut Option<Range>, v: f64) {
    *r = Some(r.map_or(Range { min: v, max: v }, |r| Range { min: r.min.min(v), max: r.max.max(v) }));
}

/// `slot` becomes `w` when `w` has the least margin (ties: the earlier case),
/// so the worst case does not depend on the order cases are folded in.
#[cfg_attr(not(feature = "parallel"), allow(dead_code))]
fn keep_worst(slot: &mut Option<WorstAcc>, w: Option<WorstAcc>) {
    if let Some(w) = w {
        if slot.as_ref().is_none_or(|s| (w.margin, w.case) < (s.margin, s.case)) {
            *slot = Some(w);
        }
    }
}

#[cfg_attr(not(feature = "parallel"), allow(dead_code))]
fn merge_range(a: &mut Option<Range>, b: Option<Range>) {
    if let Some(b) = b {
        widen(a, b.min);
        widen(a, b.max);
    }
}

impl Acc {
    fn new(map_sizes: &[usize], schedule_size: usize) -> Self {
        Self {
            cases: 0,
            passed: 0,
            crit_passed: [0; 6],
            worst: Default::default(),
            worst_measured: Default::default(),
            unmeasured: [[0; UNMEASURED_KINDS]; 6],
            left_before_lip: 0,
            ranges: [None; 9],
            maps: map_sizes.iter().map(|&n| vec![CellAcc { max_efh: f64::NEG_INFINITY, n: 0, passed: 0 }; n]).collect(),
            schedule: vec![(0, 0); schedule_size],
        }
    }
    /// `n` as a fraction of the cases (0 when there are none).
    fn fraction(&self, n: usize) -> f64 {
        if self.cases == 0 {
            0.0
        } else {
            n as f64 / self.cases as f64
        }
    }
    #[cfg_attr(not(feature = "parallel"), allow(dead_code))]
    fn merge(mut self, mut o: Acc) -> Acc {
        self.cases += o.cases;
        self.passed += o.passed;
        self.left_before_lip += o.left_before_lip;
        for i in 0..6 {
            self.crit_passed[i] += o.crit_passed[i];
            keep_worst(&mut self.worst[i], o.worst[i].take());
            keep_worst(&mut self.worst_measured[i], o.worst_measured[i].take());
            for (a, b) in self.unmeasured[i].iter_mut().zip(o.unmeasured[i]) {
                *a += b;
            }
        }
        for i in 0..9 {
            merge_range(&mut self.ranges[i], o.ranges[i]);
        }
        for (a, b) in self.maps.iter_mut().zip(o.maps) {
            for (x, y) in a.iter_mut().zip(b) {
                x.max_efh = x.max_efh.max(y.max_efh);
                x.n += y.n;
                x.passed += y.passed;
            }
        }
        for (x, y) in self.schedule.iter_mut().zip(o.schedule) {
            x.0 += y.0;
            x.1 += y.1;
        }
        self
    }
}

/// Everything fixed for one run.
struct Ctx<'a> {
    jump: &'a EnvelopeJump,
    space: &'a Space,
    criteria: &'a Criteria,
    opts: &'a EnvelopeOptions,
    /// Friction, C_dA, ρ, wind, mass (lift fixed: it does not act on the snow).
    slide_axes: ConditionAxes,
    /// Approach lengths (start points) or takeoff speeds.
    run_up: Axis,
    run_up_is_length: bool,
    starts_x_m: Vec<Result<f64>>,
    landings: Vec<RiderLanding<'a>>,
    /// The mass centre's lip over each of `landings` (one per rider height).
    lips: Vec<Lip>,
    applies: [bool; 6],
    /// The flights' settings over a landing that starts past the lip: the
    /// leave checks [`GAP_LEAVE_CHECKS`].
    gap_flight: FlightOptions,
    maps: &'a [MapSpec],
    nf: usize,
    /// The values of the axes each flight reads, computed once: a grid
    /// value is rounded to its short decimal ([`Axis::value`]), a logarithm
    /// and a rounding that 10⁶ flights would otherwise each repeat four times.
    values: FlightValues,
}

/// The axis values of [`Ctx::values`], in grid order.
struct FlightValues {
    lift_drag_ratio: Vec<f64>,
    rider_height_m: Vec<f64>,
    pop_m_s: Vec<f64>,
    lateral_speed_m_s: Vec<f64>,
    run_up: Vec<f64>,
}

impl FlightValues {
    fn of(space: &Space, run_up: Axis) -> Self {
        let v = |a: Axis| a.values().collect();
        Self {
            lift_drag_ratio: v(space.conditions.lift_drag_ratio),
            rider_height_m: v(space.rider_height_m),
            pop_m_s: v(space.pop_m_s),
            lateral_speed_m_s: v(space.lateral_speed_m_s),
            run_up: v(run_up),
        }
    }
}

/// Index of every parameter for a case (`ALL` order).
type Indices = [usize; 11];

fn idx(p: Parameter) -> usize {
    Parameter::ALL.iter().position(|&q| q == p).unwrap_or(0)
}

impl Ctx<'_> {
    fn takeoff(&self, c: &Conditions, r: usize) -> Takeoff {
        match &self.jump.run_up {
            RunUp::Speeds(_) => Takeoff {
                speed_m_s: Some(self.values.run_up[r]),
                peak_g: None,
                straight_s: None,
                failure: None,
                leave_x_from_lip_m: Some(0.0),
            },
            RunUp::Approach(a) => match &self.starts_x_m[r] {
                Ok(x0) => slide_to_lip(a, *x0, c, &self.opts.slide).unwrap_or_else(Takeoff::failed),
                Err(e) => Takeoff::failed(e.clone()),
            },
        }
    }

    /// Evaluates the flights of slide group `g` into `acc`.
    fn group(&self, g: usize, acc: &mut Acc) {
        let nk = self.slide_axes.count();
        let (k, r) = (g % nk, g / nk);
        let c0 = self.slide_axes.at(k);
        let mut ix: Indices = [0; 11];
        {
            let mut kk = k;
            let ca = &self.slide_axes;
            for (p, a) in [
                (Parameter::Friction, ca.friction),
                (Parameter::CdaM2, ca.cda_m2),
                (Parameter::AirDensityKgM3, ca.air_density_kg_m3),
                (Parameter::WindMS, ca.wind_x_m_s),
                (Parameter::LiftDragRatio, ca.lift_drag_ratio),
                (Parameter::MassKg, ca.mass_kg),
            ] {
                ix[idx(p)] = kk % a.count;
                kk /= a.count;
            }
        }
        ix[idx(if self.run_up_is_length { Parameter::ApproachLengthM } else { Parameter::TakeoffSpeedMS })] = r;
        let t = self.takeoff(&c0, r);
        let s = self.space;
        let (nh, np, nz) = (s.rider_height_m.count, s.pop_m_s.count, s.lateral_speed_m_s.count);
        for f in 0..self.nf {
            let (ip, iz, ih, il) = (f % np, (f / np) % nz, (f / (np * nz)) % nh, f / (np * nz * nh));
            ix[idx(Parameter::PopMS)] = ip;
            ix[idx(Parameter::LateralSpeedMS)] = iz;
            ix[idx(Parameter::RiderHeightM)] = ih;
            ix[idx(Parameter::LiftDragRatio)] = il;
            let v = &self.values;
            let c = Conditions { lift_drag_ratio: v.lift_drag_ratio[il], ..c0 };
            let h = v.rider_height_m[ih];
            let params = Parameters {
                friction: c.friction,
                cda_m2: c.cda_m2,
                air_density_kg_m3: c.air_density_kg_m3,
                wind_m_s: c.wind_x_m_s,
                lift_drag_ratio: c.lift_drag_ratio,
                mass_kg: c.mass_kg,
                rider_height_m: h,
                pop_m_s: v.pop_m_s[ip],
                lateral_speed_m_s: v.lateral_speed_m_s[iz],
                approach_length_m: match &self.jump.run_up {
                    RunUp::Approach(a) => Some(if self.run_up_is_length { v.run_up[r] } else { a.own_length_m }),
                    RunUp::Speeds(_) => None,
                },
                takeoff_speed_m_s: t.speed_m_s,
            };
            let case = (g * self.nf + f) as u64;
            self.case(&t, &c, &params, (&self.landings[ih], &self.lips[ih]), case, &ix, acc);
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn case(
        &self,
        t: &Takeoff,
        c: &Conditions,
        p: &Parameters,
        landing: (&OffsetProfile<&dyn Profile>, &Lip),
        case: u64,
        ix: &Indices,
        acc: &mut Acc,
    ) {
        let (checks, efh, flight_err) = match t.speed_m_s {
            Some(v) => {
                let [reach, g, straight] = self.takeoff_checks(t, v);
                match self.landing_checks(v, c, p, landing) {
                    Ok((landed, flight_time_s, jump_m)) => {
                        widen(&mut acc.ranges[6], flight_time_s);
                        widen(&mut acc.ranges[8], jump_m);
                        let efh = landed[1].map(|e| e.0);
                        ([reach, g, straight, landed[0], landed[1], landed[2]], efh, None)
                    }
                    Err(e) => ([reach, g, straight, None, None, None], None, Some(e)),
                }
            }
            None => ([None; 6], None, None),
        };
        for (r, ch) in acc.ranges.iter_mut().zip(&checks) {
            if let Some(ch) = ch {
                widen(r, ch.0);
            }
        }
        if let Some(x) = t.leave_x_from_lip_m {
            widen(&mut acc.ranges[7], x);
            acc.left_before_lip += usize::from(x < 0.0);
        }
        let failure = flight_err.as_ref().or(t.failure.as_ref());
        let all = self.record_criteria(&checks, failure, p, case, acc);
        self.record_cells(all, efh, ix, acc);
    }

    /// The criteria measured at the lip (reaches the lip, transition g,
    /// straight takeoff) for a rider leaving it at `v` m/s.
    fn takeoff_checks(&self, t: &Takeoff, v: f64) -> [Check; 3] {
        let lim = self.criteria;
        let g = t.peak_g.map(|g| {
            let limit = lim.transition_radial_max_g;
            (g, limit, limit * (1.0 + TRANSITION_G_TOL_REL) - g)
        });
        let straight = t
            .straight_s
            .map(|s| (s, lim.straight_takeoff_min_s, s - lim.straight_takeoff_min_s + STRAIGHT_TAKEOFF_TOL_S));
        [Some((v, 0.0, v)), g, straight]
    }

    /// Flies the case from the lip at `v` m/s and measures the landing
    /// criteria (landing zone, EFH, landing width), with the flight time, s,
    /// and the straight line from the lip to the landing, m. The case's conditions are valid: [`run_envelope`] checked the space
    /// ([`ConditionAxes::validate`] proves every combination valid), so no
    /// flight checks them again.
    fn landing_checks(
        &self,
        v: f64,
        c: &Conditions,
        p: &Parameters,
        (landing, lip): (&OffsetProfile<&dyn Profile>, &Lip),
    ) -> Result<([Check; 3], f64, f64)> {
        let opts = if landing.gap_edge_m().is_some() { &self.gap_flight } else { &self.opts.flight };
        let l = &land_in_valid_conditions(lip, (v, p.pop_m_s, p.lateral_speed_m_s), c, landing, opts)
            .map_err(|e| landing.gap_error(e.never_above_snow_if_below(), self.jump.takeoff_angle_rad))?;
        // Short of a gap's edge the rider strikes the step or falls into the
        // gap: no landing to hold to the criteria (its EFH would be that of
        // the face's normal, however far the rider fell).
        if let Some((x0, _)) = landing.short_of_gap(l.x_m, l.foot_x_m) {
            return Err(Error::ShortOfGap { x_m: l.x_m, y_m: l.y_m, landing_start_x_m: x0 });
        }
        let x = l.foot_x_m;
        let (lo, hi) = self.jump.landing_zone_m;
        let zone_limit = if x - lo < hi - x { lo } else { hi };
        let e = l.efh_m();
        let lim = self.criteria;
        let half = 0.5 * self.jump.width.at(x);
        let z = l.z_m.abs();
        let checks = [
            Some((x, zone_limit, (x - lo).min(hi - x))),
            Some((e, lim.efh_max_m, lim.efh_max_m - e)),
            Some((z, half, half - z)),
        ];
        // Every flight leaves the snow at the lip, the lip frame's origin.
        let jump_m = lip_to_landing_m((0.0, 0.0), (x, self.jump.landing.height_m(x)));
        Ok((checks, l.t_s, jump_m))
    }

    /// Counts the case against every criterion that applies and keeps it as
    /// the worst when it has the least margin; true when it meets them all.
    fn record_criteria(
        &self,
        checks: &[Check; 6],
        failure: Option<&Error>,
        p: &Parameters,
        case: u64,
        acc: &mut Acc,
    ) -> bool {
        let mut all = true;
        for (i, ch) in checks.iter().enumerate() {
            if !self.applies[i] {
                continue;
            }
            let margin = ch.map_or(f64::NEG_INFINITY, |c| c.2);
            let ok = margin >= 0.0;
            all &= ok;
            acc.crit_passed[i] += usize::from(ok);
            let worse = |w: &Option<WorstAcc>| w.as_ref().is_none_or(|w| (margin, case) < (w.margin, w.case));
            let this = || WorstAcc {
                margin,
                case,
                value: ch.map(|c| (c.0, c.1)),
                parameters: *p,
                failure: if ch.is_none() { failure.map(|e| e.to_string()) } else { None },
            };
            match ch {
                Some(_) if worse(&acc.worst_measured[i]) => acc.worst_measured[i] = Some(this()),
                Some(_) => {}
                None => acc.unmeasured[i][failure.map_or(Unmeasured::Other, Unmeasured::of).index()] += 1,
            }
            if worse(&acc.worst[i]) {
                acc.worst[i] = Some(this());
            }
        }
        acc.cases += 1;
        acc.passed += usize::from(all);
        all
    }

    /// Adds the case (passed every criterion: `all`; its EFH, m) to its cell
    /// of every map and of the start schedule.
    fn record_cells(&self, all: bool, efh: Option<f64>, ix: &Indices, acc: &mut Acc) {
        for (m, cells) in self.maps.iter().zip(acc.maps.iter_mut()) {
            let nx = self.axis_count(m.x);
            let cell = &mut cells[ix[idx(m.x)] + nx * ix[idx(m.y)]];
            cell.n += 1;
            cell.passed += u32::from(all);
            if let Some(e) = efh {
                cell.max_efh = cell.max_efh.max(e);
            }
        }
        if !acc.schedule.is_empty() {
            let nfr = self.slide_axes.friction.count;
            let cell = &mut acc.schedule[ix[idx(Parameter::Friction)] + nfr * ix[idx(Parameter::ApproachLengthM)]];
            cell.0 += 1;
            cell.1 += u32::from(all);
        }
    }

    fn axis(&self, p: Parameter) -> Axis {
        match p {
            Parameter::ApproachLengthM | Parameter::TakeoffSpeedMS => self.run_up,
            _ => self.space.axis(p).unwrap_or(Axis::fixed(0.0)),
        }
    }
    fn axis_count(&self, p: Parameter) -> usize {
        self.axis(p).count
    }
}

/// Slides from rest at `x0` down approach `a` to the lip: the lip speed,
/// the transition's peak and the straight takeoff's time. A rider who
/// stops, or leaves the snow, before the lip is an error saying where in
/// the reader's terms ([`Error::StopsBeforeLip`], [`Error::LeavesSnowOnRunUp`]).
pub(crate) fn slide_to_lip(a: &Approach, x0: f64, c: &Conditions, opts: &SlideOptions) -> Result<Takeoff> {
    let s = slide(&a.profile, x0, 0.0, c, opts).map_err(|e| match e {
        Error::RiderStops { x_m, distance_m, short_of_end_m, missing_speed_m_s, .. } => Error::StopsBeforeLip {
            from_start_m: distance_m,
            before_lip_m: short_of_end_m,
            part: a.part_at(x_m),
            missing_speed_m_s,
        },
        e => e,
    })?;
    if s.end == SlideEnd::LeftSnow {
        return Err(Error::LeavesSnowOnRunUp {
            before_lip_m: a.lip_m.0 - s.last.x_m,
            from_start_m: s.last.s_m,
            part: a.part_at(s.last.x_m),
            speed_m_s: s.last.speed_m_s,
        });
    }
    let peak = s
        .peak_between(&a.profile, a.transition_start_x_m, a.straight_start_x_m, "the peak radial acceleration", |p| {
            p.radial_accel_g
        })?
        .ok_or_else(|| Error::NoSolution {
            what: "approach slide",
            reason: format!(
                "the slide does not cross the transition (x = {:.2} m to {:.2} m)",
                a.transition_start_x_m, a.straight_start_x_m
            ),
        })?;
    let v = s.end_speed_m_s();
    Ok(Takeoff {
        speed_m_s: Some(v),
        peak_g: Some(peak.radial_accel_g),
        // The design's own formula (t = L / v): the envelope's straight-takeoff
        // criterion reads the time the design sizes its takeoff by.
        straight_s: crate::design::jump::straight_takeoff_time_s(a.straight_length_m(), v),
        failure: None,
        leave_x_from_lip_m: Some(0.0),
    })
}

/// Runs `jump` over every case of `space` (see the module docs), calling
/// `progress` with the number of cases finished after each slide's flights.
///
/// Criteria that apply: `reaches_lip`, `transition_g` and `straight_takeoff`
/// when riders slide down an approach; `landing_zone`, `efh` and
/// `landing_width` always. A case that cannot be measured for a criterion
/// (the rider stopped, flew past the end of the surface) fails it.
///
/// # Errors
/// An invalid space or criteria; too many cases; a map axis that is not a
/// parameter of this jump (or the same axis twice); an approach-length axis
/// for a jump without an approach.
pub fn run_envelope(
    jump: &EnvelopeJump,
    space: &Space,
    criteria: &Criteria,
    maps: &[MapSpec],
    opts: &EnvelopeOptions,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Envelope> {
    space.validate()?;
    criteria.validate()?;
    let ctx = Ctx::new(jump, space, criteria, maps, opts)?;
    let sizes: Vec<usize> = maps.iter().map(|m| ctx.axis_count(m.x) * ctx.axis_count(m.y)).collect();
    let schedule_size = if ctx.run_up_is_length { ctx.slide_axes.friction.count * ctx.run_up.count } else { 0 };
    let acc = fold_groups(
        ctx.groups(),
        || Acc::new(&sizes, schedule_size),
        |acc, g| {
            ctx.group(g, acc);
            progress(ctx.nf);
        },
    );
    ctx.envelope(&acc)
}

/// The conditions a rider slides in: the space's, with lift fixed (it does
/// not act on the snow) and, for a jump given by its takeoff speeds, friction
/// fixed too (friction acts only on the snow: such a jump has none).
fn slide_axes(jump: &EnvelopeJump, space: &Space) -> ConditionAxes {
    let mut axes = space.conditions.clone();
    axes.lift_drag_ratio = Axis::fixed(space.conditions.base.lift_drag_ratio);
    if let RunUp::Speeds(_) = jump.run_up {
        axes.friction = Axis::fixed(space.conditions.friction.lo);
    }
    axes
}

/// The run-up axis: the takeoff speeds of a jump given by them, or the
/// approach lengths (the jump's own when not swept), whether they were swept,
/// and each length's start point.
fn run_up_axis(jump: &EnvelopeJump, space: &Space) -> Result<(Axis, bool, Vec<Result<f64>>)> {
    match (&jump.run_up, space.approach_length_m) {
        (RunUp::Speeds(s), None) => Ok((*s, false, Vec::new())),
        (RunUp::Speeds(_), Some(_)) => Err(Error::ApproachLengthsWithoutApproach),
        (RunUp::Approach(a), lengths) => {
            let axis = lengths.unwrap_or(Axis::fixed(a.own_length_m));
            let starts = axis.values().map(|l| a.start_x_m(l)).collect::<Vec<_>>();
            if let Some(Err(e)) = starts.iter().find(|s| s.is_err()) {
                return Err(e.clone());
            }
            Ok((axis, lengths.is_some(), starts))
        }
    }
}

/// The mass-centre surface a rider of one height lands on.
type RiderLanding<'a> = OffsetProfile<&'a dyn Profile>;

/// The mass-centre surface of `jump`'s landing for each rider height of
/// `space`, and the lip over each.
fn landings_and_lips<'a>(jump: &'a EnvelopeJump, space: &Space) -> Result<(Vec<RiderLanding<'a>>, Vec<Lip>)> {
    let base: &dyn Profile = jump.landing.as_ref();
    let theta = jump.takeoff_angle_rad;
    let landings = (0..space.rider_height_m.count)
        .map(|i| OffsetProfile::behind_lip(base, space.rider_height_m.value(i), theta))
        .collect::<Result<Vec<_>>>()?;
    let lips = (landings.iter().enumerate())
        .map(|(i, surface)| {
            let (x0, y0) = mass_centre_at_lip_m(space.rider_height_m.value(i), theta);
            Lip::new(x0, y0, theta, surface).map_start_error(|e| surface.gap_error(e, theta))
        })
        .collect();
    Ok((landings, lips))
}

/// The rider heights of `space` who cannot take off from `jump`'s lip
/// without starting inside the landing's surface (a step-up's edge too
/// close to the lip for them: [`Error::StrikesEdgeAtTakeoff`]), each with
/// why, in the axis's order. Every case of such a rider fails the landing
/// criteria with that reason; a front end warns of it before the run.
///
/// # Errors
/// A rider height the landing cannot be offset by, as [`run_envelope`].
pub fn takeoff_failures(jump: &EnvelopeJump, space: &Space) -> Result<Vec<(f64, Error)>> {
    let (_, lips) = landings_and_lips(jump, space)?;
    Ok((lips.iter().enumerate())
        .filter_map(|(i, lip)| lip.start_error().map(|e| (space.rider_height_m.value(i), e.clone())))
        .collect())
}

impl<'a> Ctx<'a> {
    /// Everything fixed for a run of `jump` over `space`, checked: the
    /// run-up, the number of cases, the landings per rider height, the maps.
    fn new(
        jump: &'a EnvelopeJump,
        space: &'a Space,
        criteria: &'a Criteria,
        maps: &'a [MapSpec],
        opts: &'a EnvelopeOptions,
    ) -> Result<Self> {
        let slide_axes = slide_axes(jump, space);
        let (run_up, run_up_is_length, starts_x_m) = run_up_axis(jump, space)?;
        let applies = match jump.run_up {
            RunUp::Approach(_) => [true; 6],
            RunUp::Speeds(_) => [false, false, false, true, true, true],
        };
        let nf = space.flights_per_takeoff();
        check_cases(slide_axes.count().saturating_mul(run_up.count).saturating_mul(nf))?;
        let (landings, lips) = landings_and_lips(jump, space)?;
        let gap_flight = FlightOptions { leave_checks: GAP_LEAVE_CHECKS, ..opts.flight };
        let ctx = Self {
            values: FlightValues::of(space, run_up),
            gap_flight,
            jump,
            space,
            criteria,
            opts,
            slide_axes,
            run_up,
            run_up_is_length,
            starts_x_m,
            landings,
            lips,
            applies,
            maps,
            nf,
        };
        ctx.check_maps()?;
        Ok(ctx)
    }

    /// Every map's two axes are distinct parameters of this jump, each with
    /// more than one value (a map over a fixed axis is one column or row). A
    /// jump given by its takeoff speeds has no snow before the lip, so no
    /// friction axis to map (every case slides at one friction: its columns
    /// would be one case's, repeated).
    fn check_maps(&self) -> Result<()> {
        let speeds = matches!(self.jump.run_up, RunUp::Speeds(_));
        let ok = |p: Parameter| match p {
            Parameter::ApproachLengthM => self.run_up_is_length,
            Parameter::TakeoffSpeedMS => speeds,
            Parameter::Friction => !speeds,
            _ => true,
        };
        if let Some(m) = self.maps.iter().find(|m| m.x == m.y || !ok(m.x) || !ok(m.y)) {
            return Err(Error::MapNeedsTwoParameters { x: m.x.name(), y: m.y.name() });
        }
        let single = |p: Parameter| Some(self.axis(p)).filter(|a| a.count == 1).map(|a| a.lo);
        match self.maps.iter().enumerate().find(|(_, m)| single(m.x).is_some() || single(m.y).is_some()) {
            Some((map, m)) => Err(Error::MapAxisFixed {
                map,
                x: m.x.name(),
                y: m.y.name(),
                x_value: single(m.x),
                y_value: single(m.y),
            }),
            None => Ok(()),
        }
    }

    /// Slide groups: one slide (or given speed) each, flown `nf` ways.
    fn groups(&self) -> usize {
        self.slide_axes.count().saturating_mul(self.run_up.count)
    }

    /// The envelope from the folded results of every case.
    fn envelope(&self, acc: &Acc) -> Result<Envelope> {
        let schedule = match (&self.jump.run_up, self.run_up_is_length) {
            (RunUp::Approach(a), true) => {
                Some(start_schedule(self.slide_axes.friction, self.run_up, &acc.schedule, a)?)
            }
            _ => None,
        };
        let r = acc.ranges;
        Ok(Envelope {
            cases: acc.cases,
            passed: acc.passed,
            pass_fraction: acc.fraction(acc.passed),
            criteria: self.criterion_results(acc),
            limits: *self.criteria,
            ranges: OutcomeRanges {
                takeoff_speed_m_s: r[0],
                transition_g: r[1],
                straight_takeoff_s: r[2],
                landing_x_m: r[3],
                efh_m: r[4],
                lateral_offset_m: r[5],
                flight_time_s: r[6],
                leave_x_from_lip_m: r[7],
                lip_to_landing_m: r[8],
            },
            left_snow_before_lip_cases: acc.left_before_lip,
            maps: self.maps.iter().zip(&acc.maps).map(|(m, cells)| self.map(m, cells)).collect(),
            start_schedule: schedule,
        })
    }

    /// Every criterion that applies: cases passed and the worst case.
    fn criterion_results(&self, acc: &Acc) -> Vec<CriterionResult> {
        ALL_CRITERIA
            .iter()
            .enumerate()
            .filter(|(i, _)| self.applies[*i])
            .map(|(i, &name)| CriterionResult {
                name,
                unit: name.unit(),
                passed: acc.crit_passed[i],
                pass_fraction: acc.fraction(acc.crit_passed[i]),
                worst: acc.worst[i].as_ref().map(|w| w.result(name)),
                worst_measured: acc.worst_measured[i].as_ref().map(|w| w.result(name)),
                unmeasured_cases: acc.unmeasured[i].iter().sum(),
                commonest_unmeasured: (Unmeasured::ALL.iter().zip(acc.unmeasured[i]))
                    .filter(|(_, n)| *n > 0)
                    .min_by_key(|(_, n)| std::cmp::Reverse(*n))
                    .map(|(&reason, cases)| UnmeasuredCount { reason, cases }),
            })
            .collect()
    }

    /// Map `m` from its folded cells.
    fn map(&self, m: &MapSpec, cells: &[CellAcc]) -> Map {
        let (ax, ay) = (self.axis(m.x), self.axis(m.y));
        let values = |a: Axis| a.values().collect::<Vec<_>>();
        Map {
            x: m.x,
            y: m.y,
            x_values: values(ax),
            y_values: values(ay),
            worst_efh_m: cell_grid(cells, ax.count, ay.count, |c| Some(c.max_efh).filter(|e| e.is_finite())),
            pass_fraction: cell_grid(cells, ax.count, ay.count, |c| {
                if c.n == 0 {
                    0.0
                } else {
                    f64::from(c.passed) / f64::from(c.n)
                }
            }),
            criterion_m: self.criteria.efh_max_m,
        }
    }
}

/// `f` of every cell of an `nx` × `ny` map, `[iy][ix]`.
fn cell_grid<T>(cells: &[CellAcc], nx: usize, ny: usize, f: impl Fn(&CellAcc) -> T) -> Vec<Vec<T>> {
    (0..ny).map(|iy| (0..nx).map(|ix| f(&cells[ix + nx * iy])).collect()).collect()
}

/// Folds `step` over groups `0..n` into accumulators from `new`, merged:
/// on all cores with the `parallel` feature (rayon), in order without it.
/// The result does not depend on the split (sums, and worst cases ranked by
/// margin, then case index).
#[cfg(feature = "parallel")]
fn fold_groups(n: usize, new: impl Fn() -> Acc + Sync + Send, step: impl Fn(&mut Acc, usize) + Sync + Send) -> Acc {
    use rayon::prelude::*;
    (0..n)
        .into_par_iter()
        .fold(&new, |mut acc, g| {
            step(&mut acc, g);
            acc
        })
        .reduce(&new, Acc::merge)
}

/// As the parallel `fold_groups`, on this thread (the `parallel` feature is off).
#[cfg(not(feature = "parallel"))]
fn fold_groups(n: usize, new: impl Fn() -> Acc, step: impl Fn(&mut Acc, usize)) -> Acc {
    let mut acc = new();
    for g in 0..n {
        step(&mut acc, g);
    }
    acc
}

/// Number of cases `space` gives on `jump` (for a progress bar), or an error
/// as [`run_envelope`] would give for too many.
///
/// # Errors
/// Too many cases, or approach lengths for a jump without an approach.
pub fn case_count(jump: &EnvelopeJump, space: &Space) -> Result<usize> {
    let mut axes = space.conditions.clone();
    axes.lift_drag_ratio = Axis::fixed(0.0);
    let run_up = match (&jump.run_up, space.approach_length_m) {
        (RunUp::Speeds(s), None) => {
            axes.friction = Axis::fixed(0.0);
            s.count
        }
        (RunUp::Speeds(_), Some(_)) => return Err(Error::ApproachLengthsWithoutApproach),
        (RunUp::Approach(_), l) => l.map_or(1, |a| a.count),
    };
    let n = axes.count().saturating_mul(run_up).saturating_mul(space.flights_per_takeoff());
    check_cases(n)?;
    Ok(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_envelopes_slack_is_the_one_documented() {
        let doc = crate::test_support::modelling_doc();
        for phrase in [
            format!("time ≥ limit − {:e} s", STRAIGHT_TAKEOFF_TOL_S),
            "`STRAIGHT_TAKEOFF_TOL_S` in `envelope/run.rs`".to_string(),
            format!("peak ≤ limit × (1 + {:e})", TRANSITION_G_TOL_REL),
            "`TRANSITION_G_TOL_REL` in `envelope/run.rs`".to_string(),
        ] {
            assert!(doc.contains(&phrase), "docs/modelling.md does not say '{phrase}'");
        }
    }
}
