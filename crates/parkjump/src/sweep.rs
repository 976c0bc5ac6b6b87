//! Mapping the whole space of rider, snow and air parameters (Sec. II.C):
//! every combination of the given values, each flown (and, for a whole jump,
//! slid down the approach first): in parallel with the library's default
//! `parallel` feature (rayon), in order on one thread without it. The cases,
//! their order and their results are the same either way.
//!
//! Two entry points:
//! * [`sweep_flights`]: takeoff speeds given directly, × pop, drag area, air
//!   density, wind, lift, mass: one flight per case.
//! * [`sweep_jump`]: a standard approach–transition–takeoff in front of the
//!   landing: for each friction × drag area × air density × wind × mass the
//!   lip speed comes from a slide (computed once per combination), then one
//!   flight per pop.
//!
//! A case that fails (the rider stops on the approach, flies past the end of
//! the landing, …) is a result with its reason, not an error of the sweep.
//!
//! Each has a streaming form ([`sweep_flights_each`], [`sweep_jump_each`])
//! that hands every case, in order, to a sink and keeps only the summary:
//! cases are computed in parallel in chunks of [`CHUNK_CASES`], so memory
//! stays bounded whatever the number of cases.

use crate::conditions::Conditions;
use crate::error::{finite, Error, Result};
use crate::motion::flight::{fly, FlightOptions, Launch};
use crate::motion::slide::{slide, SlideOptions};
use crate::surfaces::{Profile, StandardTakeoff};
use serde::Serialize;
use std::ops::ControlFlow;

/// Most cases one sweep may have (each costs a few µs; 10⁷ is about a minute).
pub const MAX_CASES: usize = 10_000_000;
/// Most values on one axis.
pub const MAX_AXIS_VALUES: usize = 100_000;
/// Cases computed in parallel before they are handed to the sink: large
/// enough to keep every core busy, small enough (about 10 MB) to bound memory.
pub const CHUNK_CASES: usize = 1 << 16;

/// Significant digits, at the scale of a grid's larger end, that an
/// interior grid value is rounded to (see [`Axis::value`]).
pub const GRID_DIGITS: i32 = 12;
/// The most an interior grid value may move when rounded to [`GRID_DIGITS`],
/// in roundoffs (`f64::EPSILON`) of the grid's larger end: a few ulps, the
/// noise of `lo + (hi − lo)·i/(n − 1)` (see [`Axis::value`]).
pub const GRID_SNAP_ULPS: f64 = 8.0;

/// Exact powers of ten, 10⁰ to 10²² (every one an exact `f64`).
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20,
    1e21, 1e22,
];

/// `v` rounded to [`GRID_DIGITS`] significant digits of `scale`, if that
/// moves it by at most [`GRID_SNAP_ULPS`] roundoffs of `scale`; else `v`.
/// `N / 10^k` with `N` a whole number below 2⁵³ and `10^k` exact is the
/// correctly rounded quotient, i.e. the `f64` the decimal's literal is.
fn short_decimal(v: f64, scale: f64) -> f64 {
    if !(scale.is_finite() && scale > 0.0) {
        return v;
    }
    // Decimal places kept; outside 10⁰…10²² the power is not exact: no snap.
    let k = GRID_DIGITS - 1 - scale.log10().floor() as i32;
    let Some(&p) = usize::try_from(k).ok().and_then(|k| POW10.get(k)) else { return v };
    let s = (v * p).round() / p;
    if (s - v).abs() <= GRID_SNAP_ULPS * f64::EPSILON * scale {
        s
    } else {
        v
    }
}

/// Values of one parameter: `count` evenly spaced from `lo` to `hi` (both
/// included; `count` = 1 gives `lo`), each interior value the nearest short
/// decimal when within roundoff of one (see [`Axis::value`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Axis {
    /// First value.
    pub lo: f64,
    /// Last value.
    pub hi: f64,
    /// Number of values (≥ 1).
    pub count: usize,
}

impl Axis {
    /// A single value.
    pub fn fixed(v: f64) -> Self {
        Self { lo: v, hi: v, count: 1 }
    }
    /// Every value, lowest index first.
    pub fn values(&self) -> impl Iterator<Item = f64> + '_ {
        (0..self.count).map(|i| self.value(i))
    }
    /// The i-th value: `lo` and `hi` exactly (as given) at the ends; between
    /// them `lo + (hi − lo)·i/(count − 1)`, moved to the nearest short
    /// decimal when it is within roundoff of one.
    ///
    /// A grid's ends are decimals the user typed, which binary floating point
    /// holds only to within half an ulp, so the formula's interior values
    /// carry a few ulps of noise: 0.04:0.12:5 computes its third value as
    /// 0.07999999999999999, and that is what a map, a CSV column or a JSON
    /// key would show, though the user asked for 0.08. So each interior value
    /// is rounded to [`GRID_DIGITS`] significant digits at the scale of the
    /// grid's larger end (`max(|lo|, |hi|)`, so that a value near zero snaps
    /// to zero, not to its own noise), and the rounded value is kept only if
    /// it moved by at most [`GRID_SNAP_ULPS`] roundoffs of that scale. A value
    /// the grid really holds with more digits (0:1:3's 1/3) is not within
    /// roundoff of any 12-digit decimal and stays as computed, so the change
    /// is never more than a few ulps (far below 1e-12 relative to the grid),
    /// which no physics here can see.
    pub fn value(&self, i: usize) -> f64 {
        if self.count <= 1 || i == 0 {
            self.lo
        } else if i + 1 >= self.count {
            self.hi
        } else {
            let v = self.lo + (self.hi - self.lo) * i as f64 / (self.count - 1) as f64;
            short_decimal(v, self.lo.abs().max(self.hi.abs()))
        }
    }
    /// Checks the ends are finite and the count is 1…[`MAX_AXIS_VALUES`].
    ///
    /// # Errors
    /// [`Error::NotFinite`] / [`Error::OutOfRange`] naming `field`.
    pub fn validate(&self, field: &'static str) -> Result<()> {
        finite(field, self.lo)?;
        finite(field, self.hi)?;
        if self.count == 0 || self.count > MAX_AXIS_VALUES {
            return Err(Error::OutOfRange {
                field,
                value: self.count as f64,
                limit: format!("the number of values must be between 1 and {MAX_AXIS_VALUES}"),
            });
        }
        Ok(())
    }
}

/// The rider, snow and air axes shared by both sweeps. Each value replaces
/// the corresponding field of `base`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConditionAxes {
    /// Conditions for everything not swept (g, vertical wind, …).
    pub base: Conditions,
    /// Kinetic friction μ (only [`sweep_jump`] uses it: flights do not touch snow).
    pub friction: Axis,
    /// Drag area C_dA, m².
    pub cda_m2: Axis,
    /// Air density ρ, kg/m³.
    pub air_density_kg_m3: Axis,
    /// Horizontal wind, m/s (positive downhill).
    pub wind_x_m_s: Axis,
    /// Lift-to-drag ratio.
    pub lift_drag_ratio: Axis,
    /// Rider mass, kg.
    pub mass_kg: Axis,
}

impl ConditionAxes {
    /// Every axis fixed at the value in `base`.
    pub fn fixed(base: Conditions) -> Self {
        Self {
            base,
            friction: Axis::fixed(base.friction),
            cda_m2: Axis::fixed(base.cda_m2),
            air_density_kg_m3: Axis::fixed(base.air_density_kg_m3),
            wind_x_m_s: Axis::fixed(base.wind_x_m_s),
            lift_drag_ratio: Axis::fixed(base.lift_drag_ratio),
            mass_kg: Axis::fixed(base.mass_kg),
        }
    }
    fn axes(&self) -> [(&'static str, &Axis); 6] {
        [
            ("friction", &self.friction),
            ("cda_m2", &self.cda_m2),
            ("air_density_kg_m3", &self.air_density_kg_m3),
            ("wind_x_m_s", &self.wind_x_m_s),
            ("lift_drag_ratio", &self.lift_drag_ratio),
            ("mass_kg", &self.mass_kg),
        ]
    }
    /// Number of combinations (saturating: an absurd product is caught by [`MAX_CASES`]).
    pub fn count(&self) -> usize {
        self.axes().iter().fold(1usize, |n, (_, a)| n.saturating_mul(a.count))
    }
    /// The conditions of combination `k` (mixed radix over the six axes, friction fastest).
    pub fn at(&self, mut k: usize) -> Conditions {
        let mut v = [0.0; 6];
        for (slot, (_, a)) in v.iter_mut().zip(self.axes()) {
            *slot = a.value(k % a.count);
            k /= a.count;
        }
        Conditions {
            friction: v[0],
            cda_m2: v[1],
            air_density_kg_m3: v[2],
            wind_x_m_s: v[3],
            lift_drag_ratio: v[4],
            mass_kg: v[5],
            ..self.base
        }
    }
    /// Checks every axis and the two corner conditions.
    ///
    /// # Errors
    /// The first invalid axis or corner value, by name.
    pub fn validate(&self) -> Result<()> {
        for (name, a) in self.axes() {
            a.validate(name)?;
        }
        // Every combination's conditions are valid iff the two corners (all low
        // ends, all high ends) are: each field is checked alone against an interval.
        let corner = |hi: bool| Conditions {
            friction: if hi { self.friction.hi } else { self.friction.lo },
            cda_m2: if hi { self.cda_m2.hi } else { self.cda_m2.lo },
            air_density_kg_m3: if hi { self.air_density_kg_m3.hi } else { self.air_density_kg_m3.lo },
            wind_x_m_s: if hi { self.wind_x_m_s.hi } else { self.wind_x_m_s.lo },
            lift_drag_ratio: if hi { self.lift_drag_ratio.hi } else { self.lift_drag_ratio.lo },
            mass_kg: if hi { self.mass_kg.hi } else { self.mass_kg.lo },
            ..self.base
        };
        corner(false).validate()?;
        corner(true).validate()
    }
}

/// One case of a sweep and what happened.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Case {
    /// The conditions flown.
    pub conditions: Conditions,
    /// No-pop takeoff speed at the lip, m/s (`None` if the rider never got there).
    pub takeoff_speed_m_s: Option<f64>,
    /// Pop, m/s.
    pub pop_m_s: f64,
    /// Landing x from the lip, m.
    pub landing_x_m: Option<f64>,
    /// Equivalent fall height, m.
    pub efh_m: Option<f64>,
    /// Impact speed, m/s.
    pub impact_speed_m_s: Option<f64>,
    /// Flight time, s.
    pub flight_time_s: Option<f64>,
    /// Why there is no landing, if there is none.
    pub failure: Option<String>,
}

impl Case {
    /// A case without a landing, and why.
    fn failed(conditions: Conditions, takeoff_speed_m_s: Option<f64>, pop_m_s: f64, why: String) -> Self {
        Self {
            conditions,
            takeoff_speed_m_s,
            pop_m_s,
            landing_x_m: None,
            efh_m: None,
            impact_speed_m_s: None,
            flight_time_s: None,
            failure: Some(why),
        }
    }
}

/// What the whole space looks like.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Cases run.
    pub cases: usize,
    /// Cases that landed.
    pub landed: usize,
    /// Cases with EFH above the criterion.
    pub over_criterion: usize,
    /// The criterion, m.
    pub criterion_m: f64,
    /// Largest EFH, m, and the index of its case.
    pub max_efh_m: Option<f64>,
    /// Index of the case with the largest EFH.
    pub max_efh_case: Option<usize>,
    /// Shortest and longest landing, m.
    pub landing_x_range_m: Option<(f64, f64)>,
    /// Slowest and fastest takeoff, m/s.
    pub takeoff_speed_range_m_s: Option<(f64, f64)>,
}

/// A sweep's cases and their summary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sweep {
    /// Every case, in axis order (speed or friction fastest-varying first).
    pub cases: Vec<Case>,
    /// The overview.
    pub summary: Summary,
}

/// What a streamed sweep keeps: the summary, the case with the largest EFH
/// and the first failure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepStats {
    /// The overview.
    pub summary: Summary,
    /// The case with the largest EFH (index `summary.max_efh_case`).
    pub max_efh: Option<Case>,
    /// The reason of the first case that did not land.
    pub first_failure: Option<String>,
}

/// Accumulates a summary case by case.
struct Tally(SweepStats);

impl Tally {
    fn new(criterion_m: f64) -> Self {
        Self(SweepStats {
            summary: Summary {
                cases: 0,
                landed: 0,
                over_criterion: 0,
                criterion_m,
                max_efh_m: None,
                max_efh_case: None,
                landing_x_range_m: None,
                takeoff_speed_range_m_s: None,
            },
            max_efh: None,
            first_failure: None,
        })
    }
    fn add(&mut self, c: &Case) {
        let widen = |r: Option<(f64, f64)>, v: f64| Some(r.map_or((v, v), |(a, b)| (a.min(v), b.max(v))));
        let i = self.0.summary.cases;
        let st = &mut self.0;
        let s = &mut st.summary;
        s.cases += 1;
        if let Some(v) = c.takeoff_speed_m_s {
            s.takeoff_speed_range_m_s = widen(s.takeoff_speed_range_m_s, v);
        }
        if let (Some(x), Some(e)) = (c.landing_x_m, c.efh_m) {
            s.landed += 1;
            s.over_criterion += usize::from(e > s.criterion_m);
            s.landing_x_range_m = widen(s.landing_x_range_m, x);
            if s.max_efh_m.is_none_or(|m| e > m) {
                s.max_efh_m = Some(e);
                s.max_efh_case = Some(i);
                st.max_efh = Some(c.clone());
            }
        } else if st.first_failure.is_none() {
            st.first_failure = c.failure.clone();
        }
    }
}

/// Collects every case of a streamed sweep (for callers that want them all in memory).
fn collected(run: impl FnOnce(&mut dyn FnMut(&Case) -> ControlFlow<()>) -> Result<SweepStats>) -> Result<Sweep> {
    let mut cases = Vec::new();
    let stats = run(&mut |c: &Case| {
        cases.push(c.clone());
        ControlFlow::Continue(())
    })?;
    Ok(Sweep { cases, summary: stats.summary })
}

fn fly_case(c: Conditions, v0: f64, theta: f64, pop: f64, surface: &impl Profile, o: &FlightOptions) -> Case {
    match fly(&Launch::from_lip(v0, theta).with_pop(pop), &c, surface, o) {
        Ok(f) => Case {
            conditions: c,
            takeoff_speed_m_s: Some(v0),
            pop_m_s: pop,
            landing_x_m: Some(f.landing.x_m),
            efh_m: Some(f.landing.efh_m()),
            impact_speed_m_s: Some(f.landing.speed_m_s()),
            flight_time_s: Some(f.flight_time_s()),
            failure: None,
        },
        Err(e) => Case::failed(c, Some(v0), pop, e.to_string()),
    }
}

fn check_count(n: usize) -> Result<()> {
    if n > MAX_CASES {
        return Err(Error::OutOfRange {
            field: "number of cases",
            value: n as f64,
            limit: format!("must be at most {MAX_CASES}; use fewer values per parameter"),
        });
    }
    Ok(())
}

/// Flies every combination of takeoff speed × pop × conditions from the lip
/// (origin) at `takeoff_angle_rad` onto `surface`, in parallel (see the module docs). Case order:
/// speed varies fastest, then pop, then the condition axes. Holds every case
/// in memory: see [`sweep_flights_each`] for large sweeps.
///
/// # Errors
/// An invalid axis or corner condition, or more than [`MAX_CASES`] cases.
pub fn sweep_flights(
    takeoff_angle_rad: f64,
    speeds_m_s: Axis,
    pops_m_s: Axis,
    axes: &ConditionAxes,
    surface: &impl Profile,
    criterion_m: f64,
    opts: &FlightOptions,
) -> Result<Sweep> {
    collected(|sink| {
        sweep_flights_each(takeoff_angle_rad, speeds_m_s, pops_m_s, axes, surface, criterion_m, opts, sink)
    })
}

/// As [`sweep_flights`], handing each case in order to `sink` (which may
/// stop the sweep with `ControlFlow::Break`) and keeping only the summary.
///
/// # Errors
/// As [`sweep_flights`].
#[allow(clippy::too_many_arguments)]
pub fn sweep_flights_each(
    takeoff_angle_rad: f64,
    speeds_m_s: Axis,
    pops_m_s: Axis,
    axes: &ConditionAxes,
    surface: &impl Profile,
    criterion_m: f64,
    opts: &FlightOptions,
    sink: &mut dyn FnMut(&Case) -> ControlFlow<()>,
) -> Result<SweepStats> {
    speeds_m_s.validate("speed_m_s")?;
    pops_m_s.validate("pop_m_s")?;
    axes.validate()?;
    finite("takeoff_angle_rad", takeoff_angle_rad)?;
    finite("criterion_m", criterion_m)?;
    let (ns, np) = (speeds_m_s.count, pops_m_s.count);
    let n = ns.saturating_mul(np).saturating_mul(axes.count());
    check_count(n)?;
    let mut tally = Tally::new(criterion_m);
    for start in (0..n).step_by(CHUNK_CASES) {
        let chunk = map_cases((start + CHUNK_CASES).min(n) - start, |j| {
            let i = start + j;
            let (is, ip, ic) = (i % ns, (i / ns) % np, i / (ns * np));
            std::iter::once(fly_case(
                axes.at(ic),
                speeds_m_s.value(is),
                takeoff_angle_rad,
                pops_m_s.value(ip),
                surface,
                opts,
            ))
        });
        for c in &chunk {
            tally.add(c);
            if sink(c).is_break() {
                return Ok(tally.0);
            }
        }
    }
    Ok(tally.0)
}

/// The whole jump: for every friction × drag area × air density × wind ×
/// mass combination, the rider slides from rest down `geometry` (its own
/// start at (0, 0), lip at its end) to the lip, then one flight per pop onto
/// `landing` (origin at the lip). Slides are computed once per combination.
/// Case order: pop varies fastest.
///
/// # Errors
/// An invalid geometry, axis or corner condition, or too many cases.
pub fn sweep_jump(
    geometry: &StandardTakeoff,
    pops_m_s: Axis,
    axes: &ConditionAxes,
    landing: &impl Profile,
    criterion_m: f64,
    slide_opts: &SlideOptions,
    opts: &FlightOptions,
) -> Result<Sweep> {
    collected(|sink| sweep_jump_each(geometry, pops_m_s, axes, landing, criterion_m, slide_opts, opts, sink))
}

/// As [`sweep_jump`], handing each case in order to `sink` and keeping only
/// the summary (see [`sweep_flights_each`]).
///
/// # Errors
/// As [`sweep_jump`].
#[allow(clippy::too_many_arguments)]
pub fn sweep_jump_each(
    geometry: &StandardTakeoff,
    pops_m_s: Axis,
    axes: &ConditionAxes,
    landing: &impl Profile,
    criterion_m: f64,
    slide_opts: &SlideOptions,
    opts: &FlightOptions,
    sink: &mut dyn FnMut(&Case) -> ControlFlow<()>,
) -> Result<SweepStats> {
    pops_m_s.validate("pop_m_s")?;
    axes.validate()?;
    finite("criterion_m", criterion_m)?;
    let approach = geometry.profile()?;
    let np = pops_m_s.count;
    let nk = axes.count();
    check_count(nk.saturating_mul(np))?;
    let theta = geometry.takeoff_angle_rad;
    let per_chunk = (CHUNK_CASES / np).max(1);
    let mut tally = Tally::new(criterion_m);
    for start in (0..nk).step_by(per_chunk) {
        let chunk = map_cases((start + per_chunk).min(nk) - start, |j| {
            let c = axes.at(start + j);
            let lip = slide(&approach, 0.0, 0.0, &c, slide_opts).map(|s| s.end_speed_m_s());
            (0..np).map(move |ip| {
                let pop = pops_m_s.value(ip);
                match &lip {
                    Ok(v) => fly_case(c, *v, theta, pop, landing, opts),
                    Err(e) => Case::failed(c, None, pop, e.to_string()),
                }
            })
        });
        for c in &chunk {
            tally.add(c);
            if sink(c).is_break() {
                return Ok(tally.0);
            }
        }
    }
    Ok(tally.0)
}

/// `work(0) ++ work(1) ++ … ++ work(n − 1)`, in that order: on all cores
/// with the `parallel` feature (rayon), on this thread without it.
#[cfg(feature = "parallel")]
fn map_cases<I: IntoIterator<Item = Case>>(n: usize, work: impl Fn(usize) -> I + Sync + Send) -> Vec<Case> {
    use rayon::prelude::*;
    (0..n).into_par_iter().flat_map_iter(work).collect()
}

/// `work(0) ++ work(1) ++ … ++ work(n − 1)`, in that order (the sequential
/// build: the `parallel` feature is off).
#[cfg(not(feature = "parallel"))]
fn map_cases<I: IntoIterator<Item = Case>>(n: usize, work: impl Fn(usize) -> I) -> Vec<Case> {
    (0..n).flat_map(work).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::impact::tabletop_efh_eq16_m;
    use crate::surfaces::Tabletop;

    /// The formula without the snap, to compare against.
    fn raw(a: Axis, i: usize) -> f64 {
        a.lo + (a.hi - a.lo) * i as f64 / (a.count - 1) as f64
    }

    #[test]
    fn grid_values_are_the_short_decimals_asked_for() {
        let values = |lo, hi, count| Axis { lo, hi, count }.values().collect::<Vec<_>>();
        // Bit for bit the literals (without the snap: 0.07999999999999999, 0.09999999999999999).
        assert_eq!(values(0.04, 0.12, 5), [0.04, 0.06, 0.08, 0.10, 0.12]);
        assert_eq!(values(-2.6, 1.2, 5), [-2.6, -1.65, -0.7, 0.25, 1.2]);
        assert_eq!(values(0.279, 0.836, 3), [0.279, 0.5575, 0.836]);
        // A value near zero snaps to zero, not to its own noise (1.4e-17 raw).
        assert_eq!(values(-0.1, 0.2, 4), [-0.1, 0.0, 0.1, 0.2]);
        // Values with more digits than 12 are left as computed.
        assert_eq!(values(0.0, 1.0, 3), [0.0, 0.5, 1.0]);
        assert_eq!(values(0.0, 1.0, 4)[1], 1.0 / 3.0);
        assert_eq!(values(0.04, 0.12, 7)[1], raw(Axis { lo: 0.04, hi: 0.12, count: 7 }, 1));
        // Descending grids too.
        assert_eq!(values(150.0, 30.0, 5), [150.0, 120.0, 90.0, 60.0, 30.0]);
    }

    #[test]
    fn grid_ends_are_exact_and_the_snap_is_below_roundoff() {
        let grids =
            [(0.04, 0.12, 5), (-2.6, 1.2, 5), (0.85, 1.2, 9), (0.279, 0.836, 100), (1e-9, 3e-9, 7), (30.0, 150.0, 25)];
        for (lo, hi, count) in grids {
            let a = Axis { lo, hi, count };
            let v: Vec<f64> = a.values().collect();
            assert_eq!((v[0], v[count - 1]), (lo, hi), "{a:?}");
            let scale = lo.abs().max(hi.abs());
            for (i, x) in v.iter().enumerate().take(count - 1).skip(1) {
                let change = (x - raw(a, i)).abs();
                assert!(change <= GRID_SNAP_ULPS * f64::EPSILON * scale && change < 1e-12 * scale, "{a:?}[{i}]: {x}");
            }
        }
    }

    fn table() -> crate::surfaces::Piecewise {
        Tabletop { lip_height_m: 1.5, deck_m: 9.1, landing_pitch_rad: 30f64.to_radians(), landing_length_x_m: 60.0 }
            .profile()
            .unwrap()
    }

    #[test]
    fn drag_free_sweep_matches_eq16_case_by_case() {
        let axes = ConditionAxes::fixed(Conditions::drag_free());
        let s = sweep_flights(
            20f64.to_radians(),
            Axis { lo: 6.0, hi: 16.0, count: 21 },
            Axis::fixed(0.0),
            &axes,
            &table(),
            1.5,
            &FlightOptions::default(),
        )
        .unwrap();
        assert_eq!(s.summary.cases, 21);
        assert_eq!(s.summary.landed, 21);
        for c in &s.cases {
            let x = c.landing_x_m.unwrap();
            let e16 = tabletop_efh_eq16_m(x, 1.5, 9.1, 30f64.to_radians(), 20f64.to_radians());
            assert!((c.efh_m.unwrap() - e16).abs() < 1e-9);
        }
        // Faster is farther: the order of the cases is the order of the speed axis.
        assert!(s.cases.windows(2).all(|w| w[1].landing_x_m > w[0].landing_x_m));
        let over = s.cases.iter().filter(|c| c.efh_m.unwrap() > 1.5).count();
        assert_eq!(s.summary.over_criterion, over);
    }

    #[test]
    fn mixed_radix_covers_every_combination_once() {
        let mut axes = ConditionAxes::fixed(Conditions::default());
        axes.cda_m2 = Axis { lo: 0.279, hi: 0.836, count: 3 };
        axes.air_density_kg_m3 = Axis { lo: 0.85, hi: 1.2, count: 2 };
        let s = sweep_flights(
            20f64.to_radians(),
            Axis { lo: 10.0, hi: 14.0, count: 2 },
            Axis { lo: -1.0, hi: 1.0, count: 2 },
            &axes,
            &table(),
            1.5,
            &FlightOptions::default(),
        )
        .unwrap();
        assert_eq!(s.cases.len(), 2 * 2 * 3 * 2);
        let mut keys: Vec<(u64, u64, u64, u64)> = s
            .cases
            .iter()
            .map(|c| {
                let t = c.takeoff_speed_m_s.unwrap();
                (
                    t.to_bits(),
                    c.pop_m_s.to_bits(),
                    c.conditions.cda_m2.to_bits(),
                    c.conditions.air_density_kg_m3.to_bits(),
                )
            })
            .collect();
        keys.sort();
        keys.dedup();
        assert_eq!(keys.len(), 24);
        // More drag, shorter jump (same speed and pop).
        let x = |cda: f64| {
            s.cases
                .iter()
                .find(|c| {
                    c.conditions.cda_m2 == cda
                        && c.pop_m_s == -1.0
                        && c.takeoff_speed_m_s == Some(14.0)
                        && c.conditions.air_density_kg_m3 == 0.85
                })
                .and_then(|c| c.landing_x_m)
                .unwrap()
        };
        assert!(x(0.836) < x(0.279));
    }

    #[test]
    fn jump_sweep_uses_the_slide_and_reports_failures() {
        // The Sec. III.B jump: at 100 m the low-friction rider takes off at ≈15.2 m/s.
        let geo = StandardTakeoff {
            approach_pitch_rad: 15f64.to_radians(),
            approach_length_m: 100.0,
            radius_m: 15.0,
            takeoff_angle_rad: 20f64.to_radians(),
            takeoff_length_m: 4.0,
        };
        let mut axes = ConditionAxes::fixed(Conditions::default());
        axes.friction = Axis { lo: 0.04, hi: 0.12, count: 3 };
        let s = sweep_jump(
            &geo,
            Axis::fixed(0.0),
            &axes,
            &table(),
            1.5,
            &SlideOptions::default(),
            &FlightOptions::default(),
        )
        .unwrap();
        let v: Vec<f64> = s.cases.iter().map(|c| c.takeoff_speed_m_s.unwrap()).collect();
        assert!((v[0] - 15.19).abs() < 0.05 && v[0] > v[1] && v[1] > v[2], "{v:?}");
        // A landing too short for the fast rider is a failed case, not an error.
        let short =
            Tabletop { lip_height_m: 1.5, deck_m: 9.1, landing_pitch_rad: 30f64.to_radians(), landing_length_x_m: 5.0 }
                .profile()
                .unwrap();
        let s =
            sweep_jump(&geo, Axis::fixed(0.0), &axes, &short, 1.5, &SlideOptions::default(), &FlightOptions::default())
                .unwrap();
        assert!(s.cases[0].failure.as_deref().unwrap_or("").contains("past the end"));
    }

    #[test]
    fn streaming_gives_the_same_cases_in_the_same_order_across_chunks() {
        // More cases than one chunk, so the chunk boundaries are crossed.
        let axes = ConditionAxes::fixed(Conditions::drag_free());
        let speeds = Axis { lo: 6.0, hi: 16.0, count: CHUNK_CASES / 100 + 7 };
        let pops = Axis { lo: -1.0, hi: 1.0, count: 101 };
        let all = sweep_flights(0.35, speeds, pops, &axes, &table(), 1.5, &FlightOptions::default()).unwrap();
        assert!(all.cases.len() > CHUNK_CASES);
        let mut i = 0;
        let stats = sweep_flights_each(0.35, speeds, pops, &axes, &table(), 1.5, &FlightOptions::default(), &mut |c| {
            assert_eq!(c, &all.cases[i]);
            i += 1;
            ControlFlow::Continue(())
        })
        .unwrap();
        assert_eq!(i, all.cases.len());
        assert_eq!(stats.summary, all.summary);
        assert_eq!(stats.max_efh.as_ref(), all.summary.max_efh_case.map(|k| &all.cases[k]));
        // A sink can stop the sweep.
        let mut seen = 0;
        let s = sweep_flights_each(0.35, speeds, pops, &axes, &table(), 1.5, &FlightOptions::default(), &mut |_| {
            seen += 1;
            if seen == 10 {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        })
        .unwrap();
        assert_eq!((seen, s.summary.cases), (10, 10));
        // A NaN criterion is refused, not counted as "0 cases above NaN".
        let e = sweep_flights(0.35, speeds, pops, &axes, &table(), f64::NAN, &FlightOptions::default());
        assert!(matches!(e, Err(Error::NotFinite { field: "criterion_m", .. })));
    }

    #[test]
    fn bad_axes_are_errors() {
        let axes = ConditionAxes::fixed(Conditions::default());
        let f = |speeds: Axis| {
            sweep_flights(0.3, speeds, Axis::fixed(0.0), &axes, &table(), 1.5, &FlightOptions::default())
        };
        assert!(f(Axis { lo: 1.0, hi: 2.0, count: 0 }).unwrap_err().field() == Some("speed_m_s"));
        assert!(f(Axis { lo: f64::NAN, hi: 2.0, count: 2 }).is_err());
        let mut bad = axes.clone();
        bad.mass_kg = Axis { lo: 75.0, hi: -1.0, count: 3 };
        let e = sweep_flights(0.3, Axis::fixed(10.0), Axis::fixed(0.0), &bad, &table(), 1.5, &FlightOptions::default());
        assert!(e.unwrap_err().field() == Some("mass_kg"));
        let big = Axis { lo: 1.0, hi: 2.0, count: 100_000 };
        let mut many = axes.clone();
        many.cda_m2 = big;
        let e = sweep_flights(0.3, big, Axis::fixed(0.0), &many, &table(), 1.5, &FlightOptions::default());
        assert!(matches!(e.unwrap_err(), Error::OutOfRange { field: "number of cases", .. }));
        // A product that overflows usize is caught, not a panic.
        let mut huge = many.clone();
        huge.air_density_kg_m3 = Axis { lo: 0.9, hi: 1.0, count: 100_000 };
        huge.mass_kg = Axis { lo: 70.0, hi: 80.0, count: 100_000 };
        huge.wind_x_m_s = Axis { lo: 0.0, hi: 1.0, count: 100_000 };
        huge.lift_drag_ratio = Axis { lo: 0.0, hi: 0.1, count: 100_000 };
        let e = sweep_flights(0.3, big, big, &huge, &table(), 1.5, &FlightOptions::default());
        assert!(matches!(e.unwrap_err(), Error::OutOfRange { field: "number of cases", .. }));
    }
}
