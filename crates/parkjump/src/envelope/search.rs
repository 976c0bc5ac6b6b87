//! Design for the envelope (Sec. V.A: "compare with the criteria, change the
//! design and repeat"): search the design variables for the constant-EFH
//! jump with the least snow whose own envelope passes in every case.
//!
//! The search is a grid over takeoff angle × design EFH × design pop ×
//! transition radius × start (approach length), each candidate designed by
//! [`design_jump`] (which keeps the space box) and then verified by a full
//! [`run_envelope`] — never by the drag-free design rule alone. Grid, not a
//! local optimiser: pass/fail over a space of cases is a step function of
//! the design variables, which defeats gradient and bracketing methods, and
//! each candidate costs a design and an envelope run (the default grid, 180
//! designs, took about 20 s on two shared cores: BENCHMARKS.md).

use super::jump::EnvelopeJump;
use super::run::{relative_margin, run_envelope, Criterion, CriterionResult, Envelope, EnvelopeOptions};
use super::space::{Criteria, Space};
use crate::design::jump::{design_jump, JumpDesign, JumpSpec, TransitionSpec};
use crate::error::{positive, Error, Result};
use serde::Serialize;

/// Most candidate designs in one search.
pub const MAX_CANDIDATES: usize = 2000;
/// Most designs in the runner-up (Pareto) table.
pub const MAX_ALTERNATIVES: usize = 8;

/// The design variables to try and the constraints. Empty lists mean "the
/// spec's own value"; `design_pops_m_s` empty means {0, the space's top pop}.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchOptions {
    /// Takeoff angles θ_T, rad.
    pub takeoff_angles_rad: Vec<f64>,
    /// Design EFH h, m.
    pub efh_m: Vec<f64>,
    /// Pop included in the design path, m/s.
    pub design_pops_m_s: Vec<f64>,
    /// Circular transition radii, m: each candidate's transition is a circular
    /// arc of one of them, in place of the spec's (a fixed radius, or one sized
    /// to a radial limit). Empty: the spec's own transition. A clothoid
    /// transition is sized by its g limit: radii with it are an error.
    pub radii_m: Vec<f64>,
    /// Approach lengths (the start within the site), as fractions of the spec's.
    pub approach_fractions: Vec<f64>,
    /// Straight takeoff lengths L_TO, m. Empty: the spec's own, which by
    /// default is sized to its straight time at each candidate's design
    /// speed, the space's fastest rider's: the shortest takeoff that meets
    /// the straight-takeoff criterion in every case. A longer one costs snow
    /// (the ramp, and a lip that rises with it) and slows every rider; on
    /// the Sec. V slope 4.8 m → 14 m took 4 727 → 8 438 m³.
    pub takeoff_lengths_m: Vec<f64>,
    /// Most snow, m³ (`None`: no budget).
    pub snow_budget_m3: Option<f64>,
    /// The envelope's numerical settings.
    pub envelope: EnvelopeOptions,
}

impl Default for SearchOptions {
    /// θ_T 12.5°–32.5° every 5°, h 0.5, 0.75 and 1 m, transition radii of
    /// 15, 22.5 and 30 m (the USTPC 2 g at 17, 21 and 24 m/s), the full
    /// approach and three quarters of it: 180 designs when the space's top
    /// pop is above 0 (two design pops, 0 and that pop; 90 otherwise).
    /// `parkjump design --for-envelope` keeps these but, without
    /// `--radius-m` or `--search-radii-m`, no radii (each transition sized
    /// to its radial limit): 60 designs for its default space.
    fn default() -> Self {
        Self {
            takeoff_angles_rad: (0..5).map(|i| (12.5 + 5.0 * i as f64).to_radians()).collect(),
            efh_m: vec![0.5, 0.75, 1.0],
            design_pops_m_s: Vec::new(),
            radii_m: vec![15.0, 22.5, 30.0],
            approach_fractions: vec![1.0, 0.75],
            takeoff_lengths_m: Vec::new(),
            snow_budget_m3: None,
            envelope: EnvelopeOptions::default(),
        }
    }
}

/// One candidate design and how it did.
#[derive(Debug, Clone, Serialize)]
pub struct Candidate {
    /// θ_T built, rad (serialized as `takeoff_deg`, degrees).
    #[serde(rename = "takeoff_deg", serialize_with = "crate::conventions::serialize_deg")]
    pub takeoff_angle_rad: f64,
    /// Design EFH, m.
    pub efh_m: f64,
    /// Design pop, m/s.
    pub design_pop_m_s: f64,
    /// Transition radius, m.
    pub transition_radius_m: f64,
    /// Straight takeoff length, m.
    pub takeoff_length_m: f64,
    /// Approach length, m.
    pub approach_length_m: f64,
    /// Snow, m³.
    pub snow_volume_m3: f64,
    /// Jump length at the design speed, m.
    pub jump_length_m: f64,
    /// Largest EFH over the envelope, m.
    pub worst_efh_m: Option<f64>,
    /// Fraction of the envelope's cases that pass every criterion.
    pub pass_fraction: f64,
    /// Each criterion's worst-case margin (positive: inside the limit), in its unit.
    pub margins: Vec<(Criterion, Option<f64>)>,
    /// The spec it was designed from.
    #[serde(skip)]
    pub spec: JumpSpec,
    /// The design.
    #[serde(skip)]
    pub design: JumpDesign,
    /// Its envelope.
    #[serde(skip)]
    pub envelope: Envelope,
}

impl Candidate {
    fn passes(&self) -> bool {
        self.envelope.passed == self.envelope.cases
    }
    /// Smallest relative margin over the criteria (−∞ when a case has no value).
    fn score(&self) -> f64 {
        self.envelope.criteria.iter().map(relative_margin).fold(f64::INFINITY, f64::min)
    }
}

/// Why no design passes, and what would.
#[derive(Debug, Clone, Serialize)]
pub struct Binding {
    /// The criterion (`efh`, `landing_width`, …) or constraint (`snow_budget_m3`) that binds.
    pub name: String,
    /// By how much the best candidate misses it, in `unit` (`None`: some case
    /// could not be measured at all, e.g. the rider stops).
    pub shortfall: Option<f64>,
    /// Unit of `shortfall`.
    pub unit: &'static str,
    /// The cheapest design that passes with the constraints (snow budget,
    /// space box) relaxed, if one exists.
    pub nearest: Option<Box<Candidate>>,
    /// When a criterion with a limit of the user's binds (`efh`,
    /// `transition_g`, `straight_takeoff`): the candidate that passes every
    /// case with that limit relaxed the least, and the limit it needs.
    pub relaxed: Option<Relaxed>,
    /// The answer in words.
    pub message: String,
}

/// The design that would pass were the binding criterion's limit relaxed.
#[derive(Debug, Clone, Serialize)]
pub struct Relaxed {
    /// The limit it needs (its worst case's value), in the criterion's unit.
    pub limit: f64,
    /// The design.
    pub design: Box<Candidate>,
}

/// How the search ended.
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "outcome", rename_all = "snake_case")]
pub enum SearchOutcome {
    /// `chosen` passes every case within the constraints.
    Chosen,
    /// Nothing passes: what binds.
    NothingPasses(Binding),
}

/// Result of [`design_for_envelope`].
#[derive(Debug, Clone, Serialize)]
pub struct DesignSearch {
    /// How it ended.
    pub outcome: SearchOutcome,
    /// The design with the least snow that passes (`None` when nothing does).
    pub chosen: Option<Candidate>,
    /// Runners-up: passing designs not beaten on snow, jump length and worst
    /// EFH all at once (a Pareto table), cheapest first.
    pub alternatives: Vec<Candidate>,
    /// Designs tried.
    pub tried: usize,
    /// Designs that could be built (within the space box).
    pub built: usize,
    /// The design variables at which the chosen design sits on the edge of
    /// the searched range (empty when nothing passes): a cheaper design may
    /// lie beyond it, so the search box, not the criteria, limits the answer.
    pub at_search_edges: Vec<SearchEdge>,
}

/// A design variable of the chosen design at the lowest or highest value
/// searched, where more than one value was searched.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SearchEdge {
    /// The variable, with its unit: `takeoff_deg`, `efh_m`, `design_pop_m_s`,
    /// `transition_radius_m`, `takeoff_length_m` or `approach_length_m`.
    pub variable: &'static str,
    /// The variable's unit (`deg`, `m`, `m_s`).
    pub unit: &'static str,
    /// The chosen design's value, in `unit`.
    pub value: f64,
    /// True at the lowest value searched, false at the highest.
    pub lowest: bool,
    /// The lowest and highest values searched, in `unit`.
    pub searched: (f64, f64),
}

impl std::fmt::Display for SearchEdge {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (end, beyond) = if self.lowest { ("lowest", "lower") } else { ("highest", "higher") };
        write!(
            f,
            "the chosen design's {} ({}) is the {end} value searched ({} to {}): the search box limits the \
             answer, and a design with a {beyond} value may need less snow",
            self.variable,
            crate::ranges::readable(self.value),
            crate::ranges::readable(self.searched.0),
            crate::ranges::readable(self.searched.1),
        )
    }
}

/// Where `chosen` sits on an edge of the values searched in `specs`, per
/// design variable. Not an edge: a variable searched at one value only; the
/// full approach when no longer one was searched (the spec's approach is the
/// top of the site, not of a search box); the design pop when the options
/// left it to the space (0 and the space's top pop, the only meaningful
/// values).
fn search_edges(specs: &[JumpSpec], chosen: &JumpSpec, o: &SearchOptions, spec: &JumpSpec) -> Vec<SearchEdge> {
    /// A design variable: its name, its unit, and its value in a spec.
    type Variable = (&'static str, &'static str, fn(&JumpSpec) -> f64);
    let variables: [Variable; 6] = [
        ("takeoff_deg", "deg", |s| s.takeoff_angle_rad.to_degrees()),
        ("efh_m", "m", |s| s.efh_m),
        ("design_pop_m_s", "m_s", |s| s.design_pop_m_s),
        ("transition_radius_m", "m", |s| match s.transition {
            TransitionSpec::Circular { radius_m } => radius_m,
            _ => f64::NAN,
        }),
        ("takeoff_length_m", "m", |s| s.takeoff_length_m.unwrap_or(f64::NAN)),
        ("approach_length_m", "m", |s| s.approach_length_m),
    ];
    let mut out = Vec::new();
    for (variable, unit, value) in variables {
        if variable == "design_pop_m_s" && o.design_pops_m_s.is_empty() {
            continue;
        }
        let (lo, hi) =
            specs.iter().map(value).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
        let v = value(chosen);
        let site_top = variable == "approach_length_m" && hi <= spec.approach_length_m;
        let lowest = v == lo;
        if lo < hi && (lowest || (v == hi && !site_top)) {
            out.push(SearchEdge { variable, unit, value: v, lowest, searched: (lo, hi) });
        }
    }
    out
}

/// The values searched per design variable (a NaN radius: the spec's transition).
struct Grid {
    angles: Vec<f64>,
    efhs: Vec<f64>,
    pops: Vec<f64>,
    radii: Vec<f64>,
    /// NaN: the spec's own takeoff length.
    lengths: Vec<f64>,
    fractions: Vec<f64>,
}

impl Grid {
    fn len(&self) -> usize {
        self.angles.len()
            * self.efhs.len()
            * self.pops.len()
            * self.radii.len()
            * self.lengths.len()
            * self.fractions.len()
    }
}

fn grid(spec: &JumpSpec, space: &Space, o: &SearchOptions) -> Result<Grid> {
    let or = |v: &[f64], d: f64| if v.is_empty() { vec![d] } else { v.to_vec() };
    let pops = if o.design_pops_m_s.is_empty() {
        let top = space.pop_m_s.lo.max(space.pop_m_s.hi);
        if top > 0.0 {
            vec![0.0, top]
        } else {
            vec![0.0]
        }
    } else {
        o.design_pops_m_s.clone()
    };
    // NaN: the spec's own transition (no radii, or a fixed radius searched as itself).
    let radii = match (spec.transition, o.radii_m.is_empty()) {
        (TransitionSpec::ClothoidCircleClothoid { .. }, false) => return Err(Error::RadiiWithClothoidTransition),
        (_, false) => o.radii_m.clone(),
        (_, true) => vec![f64::NAN],
    };
    for &r in radii.iter().filter(|r| !r.is_nan()) {
        positive("transition radius", r)?;
    }
    let angles = or(&o.takeoff_angles_rad, spec.takeoff_angle_rad);
    let efhs = or(&o.efh_m, spec.efh_m);
    let fractions = or(&o.approach_fractions, 1.0);
    for &f in &fractions {
        positive("approach fraction", f)?;
    }
    let lengths = or(&o.takeoff_lengths_m, f64::NAN);
    for &l in lengths.iter().filter(|l| !l.is_nan()) {
        crate::ranges::TAKEOFF_LENGTH_M.check("takeoff length", l)?;
    }
    Ok(Grid { angles, efhs, pops, radii, lengths, fractions })
}

/// The number of candidate designs [`design_for_envelope`] tries for these
/// inputs: takeoff angles × EFHs × design pops × transitions × takeoff
/// lengths × starts.
///
/// # Errors
/// As [`design_for_envelope`]'s grid: radii with a clothoid transition, a
/// radius or approach fraction that is not > 0.
pub fn candidate_count(spec: &JumpSpec, space: &Space, o: &SearchOptions) -> Result<usize> {
    Ok(grid(spec, space, o)?.len())
}

fn candidates(spec: &JumpSpec, space: &Space, o: &SearchOptions) -> Result<Vec<JumpSpec>> {
    let g = grid(spec, space, o)?;
    let n = g.len();
    if n > MAX_CANDIDATES {
        return Err(Error::OutOfRange {
            field: "number of candidate designs",
            value: n as f64,
            limit: format!("must be at most {MAX_CANDIDATES}; try fewer values per design variable"),
        });
    }
    let c = &space.conditions;
    let span = |a: crate::sweep::Axis| (a.lo.min(a.hi), a.lo.max(a.hi));
    // The design speed is the space's fastest rider: thinnest air, heaviest
    // rider (least drag per mass), strongest tailwind.
    let fastest = crate::conditions::Conditions {
        air_density_kg_m3: span(c.air_density_kg_m3).0,
        mass_kg: span(c.mass_kg).1,
        wind_x_m_s: span(c.wind_x_m_s).1,
        ..spec.rider
    };
    let mut out = Vec::with_capacity(n);
    for &t in &g.angles {
        for &h in &g.efhs {
            for &p in &g.pops {
                for (&r, &l) in g.radii.iter().flat_map(|r| g.lengths.iter().map(move |l| (r, l))) {
                    for &f in &g.fractions {
                        out.push(JumpSpec {
                            takeoff_angle_rad: t,
                            efh_m: h,
                            design_pop_m_s: p,
                            transition: if r.is_nan() {
                                spec.transition
                            } else {
                                TransitionSpec::Circular { radius_m: r }
                            },
                            takeoff_length_m: if l.is_nan() { spec.takeoff_length_m } else { Some(l) },
                            approach_length_m: spec.approach_length_m * f,
                            start_height_above_lip_m: spec.start_height_above_lip_m.map(|s| s * f),
                            friction_range: span(c.friction),
                            cda_range_m2: span(c.cda_m2),
                            pop_range_m_s: span(space.pop_m_s),
                            rider: fastest,
                            ..spec.clone()
                        });
                    }
                }
            }
        }
    }
    Ok(out)
}

/// Designs and flies every spec, calling `progress(1)` as each is done
/// (built and flown, or found unbuildable).
fn evaluate(
    specs: &[JumpSpec],
    space: &Space,
    criteria: &Criteria,
    o: &SearchOptions,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<Candidate>> {
    let quiet = |_: usize| {};
    let results: Vec<Option<Result<Candidate>>> = map_specs(specs, |s| {
        struct Done<'a>(&'a (dyn Fn(usize) + Sync));
        impl Drop for Done<'_> {
            fn drop(&mut self) {
                (self.0)(1);
            }
        }
        let _done = Done(progress);
        // A design that cannot be built (bucket does not fit, space box) is not a candidate.
        let d = design_jump(s).ok()?;
        let run = || -> Result<Candidate> {
            let jump = EnvelopeJump::design(&d, None)?;
            let envelope = run_envelope(&jump, space, criteria, &[], &o.envelope, &quiet)?;
            Ok(Candidate {
                takeoff_angle_rad: d.takeoff_angle_rad,
                efh_m: d.efh_m,
                design_pop_m_s: s.design_pop_m_s,
                transition_radius_m: d.transition_radius_m,
                takeoff_length_m: d.takeoff_length_m,
                approach_length_m: d.approach_length_m,
                snow_volume_m3: d.snow_volume_m3,
                jump_length_m: d.jump_length_m,
                worst_efh_m: envelope.ranges.efh_m.map(|r| r.max),
                pass_fraction: envelope.pass_fraction,
                margins: envelope.criteria.iter().map(|c| (c.name, c.worst.as_ref().and_then(|w| w.margin))).collect(),
                design: d,
                spec: s.clone(),
                envelope,
            })
        };
        Some(run())
    });
    results.into_iter().flatten().collect()
}

/// `f` of every spec, in order: on all cores with the `parallel` feature.
#[cfg(feature = "parallel")]
fn map_specs<T: Send>(specs: &[JumpSpec], f: impl Fn(&JumpSpec) -> T + Sync + Send) -> Vec<T> {
    use rayon::prelude::*;
    specs.par_iter().map(f).collect()
}

/// `f` of every spec, in order, on this thread (the `parallel` feature is off).
#[cfg(not(feature = "parallel"))]
fn map_specs<T>(specs: &[JumpSpec], f: impl Fn(&JumpSpec) -> T) -> Vec<T> {
    specs.iter().map(f).collect()
}

fn pareto(passing: &[&Candidate]) -> Vec<Candidate> {
    let key = |c: &Candidate| (c.snow_volume_m3, -c.jump_length_m, c.worst_efh_m.unwrap_or(f64::INFINITY));
    let dominates = |a: (f64, f64, f64), b: (f64, f64, f64)| {
        a.0 <= b.0 && a.1 <= b.1 && a.2 <= b.2 && (a.0 < b.0 || a.1 < b.1 || a.2 < b.2)
    };
    let mut front: Vec<Candidate> =
        passing.iter().filter(|c| !passing.iter().any(|o| dominates(key(o), key(c)))).map(|c| (*c).clone()).collect();
    front.sort_by(|a, b| a.snow_volume_m3.total_cmp(&b.snow_volume_m3));
    front.truncate(MAX_ALTERNATIVES);
    front
}

fn cheapest<'a>(it: impl Iterator<Item = &'a Candidate>) -> Option<&'a Candidate> {
    it.min_by(|a, b| a.snow_volume_m3.total_cmp(&b.snow_volume_m3))
}

/// Searches the design variables of `options` around `spec` for the jump
/// with the least snow that meets every criterion in every case of `space`
/// (see the module docs). The spec's friction, C_dA and pop ranges, and its
/// rider's air density, mass and wind, are replaced by the space's extremes,
/// so that the design speed is the space's fastest rider.
///
/// # Errors
/// An invalid spec, space, criteria or options; too many candidates. That
/// nothing passes is not an error but [`SearchOutcome::NothingPasses`].
pub fn design_for_envelope(
    spec: &JumpSpec,
    space: &Space,
    criteria: &Criteria,
    options: &SearchOptions,
) -> Result<DesignSearch> {
    design_for_envelope_with_progress(spec, space, criteria, options, &|_| {})
}

/// [`design_for_envelope`], calling `progress(n)` as `n` more candidate
/// designs are done (each designed and, when it can be built, flown over its
/// whole envelope): [`candidate_count`] in all. When nothing passes within a
/// space box, the search without it that finds the nearest design is not
/// counted. `progress` may be called from several threads at once.
///
/// # Errors
/// As [`design_for_envelope`].
pub fn design_for_envelope_with_progress(
    spec: &JumpSpec,
    space: &Space,
    criteria: &Criteria,
    options: &SearchOptions,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<DesignSearch> {
    validate_search(spec, space, criteria, options)?;
    let specs = candidates(spec, space, options)?;
    let all = evaluate(&specs, space, criteria, options, progress)?;
    let budget = options.snow_budget_m3.unwrap_or(f64::INFINITY);
    let passing: Vec<&Candidate> = all.iter().filter(|c| c.passes() && c.snow_volume_m3 <= budget).collect();
    let (tried, built) = (specs.len(), all.len());
    if let Some(best) = cheapest(passing.iter().copied()) {
        return Ok(DesignSearch {
            outcome: SearchOutcome::Chosen,
            chosen: Some(best.clone()),
            alternatives: pareto(&passing),
            tried,
            built,
            at_search_edges: search_edges(&specs, &best.spec, options, spec),
        });
    }
    let binding = match cheapest(all.iter().filter(|c| c.passes())) {
        Some(p) => budget_binding(p, budget),
        None => {
            let nearest = nearest_without_space_box(spec, space, criteria, options)?;
            // The candidate closest to passing, and its weakest criterion.
            let best = all.iter().max_by(|a, b| a.score().total_cmp(&b.score()));
            match best.and_then(|b| b.envelope.binding().map(|c| (b, c))) {
                Some((b, c)) => criterion_binding(b, c, nearest, relaxed(&all, c.name)),
                None => unbuildable_binding(tried, closest_failure(&specs), nearest),
            }
        }
    };
    Ok(DesignSearch {
        outcome: SearchOutcome::NothingPasses(binding),
        chosen: None,
        alternatives: Vec::new(),
        tried,
        built,
        at_search_edges: Vec::new(),
    })
}

/// The inputs of [`design_for_envelope`] are valid together.
fn validate_search(spec: &JumpSpec, space: &Space, criteria: &Criteria, options: &SearchOptions) -> Result<()> {
    spec.validate()?;
    space.validate()?;
    criteria.validate()?;
    if let Some(b) = options.snow_budget_m3 {
        positive("snow_budget_m3", b)?;
    }
    if space.approach_length_m.is_some() {
        return Err(Error::ApproachLengthsInDesignSearch);
    }
    Ok(())
}

/// The cheapest passing design without the spec's space box (`None` when
/// it has none, or nothing passes without it either).
fn nearest_without_space_box(
    spec: &JumpSpec,
    space: &Space,
    criteria: &Criteria,
    options: &SearchOptions,
) -> Result<Option<Box<Candidate>>> {
    if spec.space_box.is_none() {
        return Ok(None);
    }
    let relaxed = JumpSpec { space_box: None, ..spec.clone() };
    let specs = candidates(&relaxed, space, options)?;
    let all = evaluate(&specs, space, criteria, options, &|_| {})?;
    Ok(cheapest(all.iter().filter(|c| c.passes())).cloned().map(Box::new))
}

/// Decimals that show `x` (> 0) to 3 significant digits, at least one:
/// a shortfall of 0.3 m³ must not print as 0.
fn decimals_for(x: f64) -> usize {
    if x.is_finite() && x > 0.0 {
        (2.0 - x.log10().floor()).clamp(1.0, 9.0) as usize
    } else {
        1
    }
}

/// The candidate of `all` that passes every case once `criterion`'s limit is
/// relaxed the least (ties: the least snow), for the criteria whose limit is
/// the user's to set (EFH, transition g, straight takeoff). It meets every
/// other criterion in every case and has a value for this one in each: with
/// the limit moved to its worst case's value, every case passes.
fn relaxed(all: &[Candidate], criterion: Criterion) -> Option<Relaxed> {
    if !matches!(criterion, Criterion::Efh | Criterion::TransitionG | Criterion::StraightTakeoff) {
        return None;
    }
    let need = |c: &Candidate| -> Option<(f64, f64)> {
        let mut limit = None;
        for r in &c.envelope.criteria {
            if r.name == criterion {
                let w = r.worst.as_ref()?;
                let (v, l) = (w.value?, w.limit?);
                limit = Some((v, ((v - l) / l).abs()));
            } else if r.passed < c.envelope.cases {
                return None;
            }
        }
        limit
    };
    all.iter()
        .filter_map(|c| need(c).map(|(v, rel)| (c, v, rel)))
        .min_by(|a, b| a.2.total_cmp(&b.2).then(a.0.snow_volume_m3.total_cmp(&b.0.snow_volume_m3)))
        .map(|(c, v, _)| Relaxed { limit: v, design: Box::new(c.clone()) })
}

/// Designs pass, but none within the snow budget (m³): `p` is the cheapest.
fn budget_binding(p: &Candidate, budget: f64) -> Binding {
    let over = p.snow_volume_m3 - budget;
    // The volumes to the shortfall's precision, so that need − budget reads as the shortfall.
    let d = decimals_for(over);
    Binding {
        name: "snow_budget_m3".into(),
        shortfall: Some(over),
        unit: "m³",
        message: format!(
            "the snow budget binds: the cheapest design that passes every case needs {:.d$} m³, {over:.d$} m³ \
             more than the budget of {budget:.d$} m³ (takeoff {:.1}°, EFH {} m)",
            p.snow_volume_m3,
            p.takeoff_angle_rad.to_degrees(),
            p.efh_m
        ),
        nearest: Some(Box::new(p.clone())),
        relaxed: None,
    }
}

/// No design passes: `b`, the closest, misses criterion `c`; `relaxed`, the
/// design that passes with `c`'s limit relaxed the least.
fn criterion_binding(
    b: &Candidate,
    c: &CriterionResult,
    nearest: Option<Box<Candidate>>,
    relaxed: Option<Relaxed>,
) -> Binding {
    let w = c.worst.as_ref();
    let shortfall = w.and_then(|w| w.margin).map(|m| -m);
    let how = match (w.and_then(|w| w.value), w.and_then(|w| w.limit), shortfall) {
        (Some(v), Some(l), Some(s)) => format!(
            "its worst case reaches {v:.3} {u} against a limit of {l:.3} {u}: {s:.3} {u} short",
            u = c.name.unit()
        ),
        _ => format!(
            "in its worst case it cannot be measured ({})",
            w.and_then(|w| w.failure.clone()).unwrap_or_else(|| "no landing".into())
        ),
    };
    let relax = match &nearest {
        Some(n) => format!(
            "; without the space box the cheapest passing design is takeoff {:.1}°, EFH {} m, {:.0} m³, \
             ending {:.1} m from the lip",
            n.takeoff_angle_rad.to_degrees(),
            n.efh_m,
            n.snow_volume_m3,
            n.design.bucket_end_x_from_lip_m
        ),
        None => String::new(),
    };
    let loosened = match &relaxed {
        Some(r) => format!(
            "; with the {} limit relaxed to {:.3} {}, takeoff {:.1}°, EFH {} m, design pop {} m/s, \
             R {:.1} m, approach {:.1} m ({:.0} m³) passes every case",
            c.name.name(),
            r.limit,
            c.name.unit(),
            r.design.takeoff_angle_rad.to_degrees(),
            r.design.efh_m,
            r.design.design_pop_m_s,
            r.design.transition_radius_m,
            r.design.approach_length_m,
            r.design.snow_volume_m3
        ),
        None => String::new(),
    };
    Binding {
        name: c.name.name().into(),
        shortfall,
        unit: c.name.unit(),
        message: format!(
            "no design passes every case: {} binds. The closest candidate (takeoff {:.1}°, EFH {} m, \
             design pop {} m/s, {:.0} m³) passes {:.1} % of the cases; {how}{relax}{loosened}",
            c.name.name(),
            b.takeoff_angle_rad.to_degrees(),
            b.efh_m,
            b.design_pop_m_s,
            b.snow_volume_m3,
            100.0 * b.pass_fraction
        ),
        nearest,
        relaxed,
    }
}

/// Why the candidate that came closest to fitting the space box could not
/// be built, in words (with by how much its x or snow depth is over), for a
/// search where none could; the first candidate's reason when none failed
/// on the space box.
fn closest_failure(specs: &[JumpSpec]) -> Option<String> {
    let over = |e: &Error| match e {
        Error::SpaceBoxNotMet { needed_x_m, max_x_m, snow_depth_m, max_snow_depth_m, .. } => {
            (needed_x_m - max_x_m).max(0.0) + max_snow_depth_m.map_or(0.0, |m| (snow_depth_m - m).max(0.0))
        }
        _ => f64::INFINITY,
    };
    let failures: Vec<(&JumpSpec, Error)> = specs.iter().filter_map(|s| design_jump(s).err().map(|e| (s, e))).collect();
    let (s, e) = failures.iter().min_by(|a, b| over(&a.1).total_cmp(&over(&b.1)))?;
    Some(format!(
        "the closest (takeoff {:.1}°, EFH {} m, approach {:.1} m): {e}",
        s.takeoff_angle_rad.to_degrees(),
        s.efh_m,
        s.approach_length_m
    ))
}

/// None of the `tried` candidates could be built on the site; `why`: the closest one's reason.
fn unbuildable_binding(tried: usize, why: Option<String>, nearest: Option<Box<Candidate>>) -> Binding {
    Binding {
        name: "space_box".into(),
        shortfall: None,
        unit: "m",
        message: format!(
            "none of the {tried} candidate designs can be built on this site (the bucket or the space box \
             does not fit){}{}",
            why.map_or(String::new(), |w| format!("; {w}")),
            nearest.as_ref().map_or(String::new(), |n| format!(
                "; without the space box the cheapest passing design takes {:.0} m³ and ends {:.1} m from the lip",
                n.snow_volume_m3, n.design.bucket_end_x_from_lip_m
            ))
        ),
        nearest,
        relaxed: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::conditions::Conditions;
    use crate::sweep::Axis;

    /// A small space (debug-mode tests): μ and C_dA at both ends, three pops.
    fn space() -> Space {
        let mut s = Space::single(Conditions::default(), 0.9);
        s.conditions.friction = Axis { lo: 0.04, hi: 0.12, count: 2 };
        s.conditions.cda_m2 = Axis { lo: 0.279, hi: 0.836, count: 2 };
        s.pop_m_s = Axis { lo: -1.0, hi: 1.0, count: 3 };
        s.lateral_speed_m_s = Axis { lo: 0.0, hi: 1.0, count: 2 };
        s
    }

    fn small_options() -> SearchOptions {
        SearchOptions {
            takeoff_angles_rad: vec![15f64.to_radians(), 25f64.to_radians()],
            efh_m: vec![0.75, 1.0],
            radii_m: vec![15.0, 25.0],
            approach_fractions: vec![1.0],
            ..SearchOptions::default()
        }
    }

    /// Takeoff lengths given are searched: every candidate is built with one
    /// of them, a takeoff too short for the space's fastest rider fails the
    /// straight-takeoff criterion, and of those that pass the shortest
    /// (least snow) is chosen. None given: each candidate's takeoff is sized
    /// to the criterion's time, and the length is no search edge.
    #[test]
    fn takeoff_lengths_are_searched_and_the_shortest_passing_is_chosen() {
        let (spec, sp) = (JumpSpec::default(), space());
        let base = SearchOptions { takeoff_angles_rad: vec![15f64.to_radians()], efh_m: vec![1.0], ..small_options() };
        let o = SearchOptions { takeoff_lengths_m: vec![3.0, 6.0, 9.0], ..base.clone() };
        let specs = candidates(&spec, &sp, &o).unwrap();
        assert_eq!((specs.len(), candidate_count(&spec, &sp, &o).unwrap()), (2 * 2 * 3, 12));
        for l in [3.0, 6.0, 9.0] {
            assert_eq!(specs.iter().filter(|s| s.takeoff_length_m == Some(l)).count(), 4, "{l} m");
        }
        let s = design_for_envelope(&spec, &sp, &Criteria::default(), &o).unwrap();
        let c = s.chosen.as_ref().unwrap_or_else(|| panic!("{:?}", s.outcome));
        // 3 m at a design speed of about 16 m/s is under 0.3 s: it cannot pass.
        assert_eq!(c.takeoff_length_m, 6.0);
        assert!(
            s.at_search_edges.iter().all(|e| e.variable != "takeoff_length_m" || e.lowest),
            "{:?}",
            s.at_search_edges
        );
        let sized = design_for_envelope(&spec, &sp, &Criteria::default(), &base).unwrap();
        let d = &sized.chosen.as_ref().unwrap().design;
        let t = d.takeoff_length_m / d.design_speed_m_s;
        assert!((t - crate::design::takeoff::TAKEOFF_TIME_S).abs() < 1e-6, "{t} s");
        assert!(sized.at_search_edges.iter().all(|e| e.variable != "takeoff_length_m"));
    }

    #[test]
    fn the_chosen_design_passes_its_own_envelope() {
        let spec = JumpSpec::default();
        let sp = space();
        let s = design_for_envelope(&spec, &sp, &Criteria::default(), &small_options()).unwrap();
        assert!(matches!(s.outcome, SearchOutcome::Chosen), "{:?}", s.outcome);
        let c = s.chosen.as_ref().unwrap();
        // Verified independently: a fresh envelope run of the chosen design.
        let jump = EnvelopeJump::design(&c.design, None).unwrap();
        let env = run_envelope(&jump, &sp, &Criteria::default(), &[], &EnvelopeOptions::default(), &|_| {}).unwrap();
        assert_eq!(env.pass_fraction, 1.0);
        assert_eq!(env, c.envelope);
        // Least snow among the passing alternatives, and those are not dominated.
        assert!(!s.alternatives.is_empty());
        assert!(s.alternatives.iter().all(|a| a.snow_volume_m3 >= c.snow_volume_m3 && a.pass_fraction == 1.0));
        assert_eq!(s.tried, 2 * 2 * 2 * 2);
        // Two values searched for the angle, the EFH and the radius: the choice is on an
        // edge of each; one approach, and the pops left to the space: no edge there.
        let mut edges: Vec<&str> = s.at_search_edges.iter().map(|e| e.variable).collect();
        edges.sort_unstable();
        assert_eq!(edges, ["efh_m", "takeoff_deg", "transition_radius_m"], "{:?}", s.at_search_edges);
    }

    #[test]
    fn edges_of_the_searched_grid_are_named_where_the_box_limits_the_choice() {
        let base = JumpSpec::default();
        let at = |deg: f64, h: f64, fraction: f64| JumpSpec {
            takeoff_angle_rad: deg.to_radians(),
            efh_m: h,
            approach_length_m: base.approach_length_m * fraction,
            ..base.clone()
        };
        let mut specs = Vec::new();
        for deg in [10.0, 20.0, 30.0] {
            for f in [0.5, 1.0] {
                specs.push(at(deg, 1.0, f));
            }
        }
        let o = SearchOptions::default();
        let edges = |chosen: &JumpSpec, specs: &[JumpSpec]| search_edges(specs, chosen, &o, &base);
        // Inside the angle range, on the site's full approach: nothing limits the choice.
        assert!(edges(&at(20.0, 1.0, 1.0), &specs).is_empty());
        // The lowest angle and the shorter start are edges, with the range searched.
        let e = edges(&at(10.0, 1.0, 0.5), &specs);
        assert_eq!(e.len(), 2, "{e:?}");
        assert_eq!((e[0].variable, e[0].lowest), ("takeoff_deg", true));
        assert!((e[0].value - 10.0).abs() < 1e-12 && (e[0].searched.1 - 30.0).abs() < 1e-12, "{e:?}");
        assert_eq!((e[1].variable, e[1].lowest, e[1].value), ("approach_length_m", true, 50.0));
        let text = e[0].to_string();
        assert!(text.contains("takeoff_deg") && text.contains("lowest") && text.contains("limits"), "{text}");
        // The highest angle is an edge; an approach longer than the spec's is a searched
        // edge too (the site's top is the spec's approach, not a longer one).
        specs.push(at(30.0, 1.0, 1.5));
        let e = edges(&at(30.0, 1.0, 1.5), &specs);
        assert_eq!(
            e.iter().map(|e| (e.variable, e.lowest)).collect::<Vec<_>>(),
            [("takeoff_deg", false), ("approach_length_m", false)]
        );
    }

    #[test]
    fn given_radii_replace_a_radial_limit_transition_and_none_keep_it() {
        let radial =
            JumpSpec { transition: TransitionSpec::CircularRadialLimit { max_radial_g: 2.0 }, ..JumpSpec::default() };
        let sp = space();
        // Radii given: every candidate is a fixed-radius circle at one of them, and the
        // count (2 angles × 2 EFHs × 2 pops, the space's top pop being > 0, × 3 radii) says so.
        let o = SearchOptions { radii_m: vec![25.0, 32.5, 40.0], ..small_options() };
        let specs = candidates(&radial, &sp, &o).unwrap();
        assert_eq!(specs.len(), 2 * 2 * 2 * 3);
        assert_eq!(candidate_count(&radial, &sp, &o).unwrap(), specs.len());
        for r in [25.0, 32.5, 40.0] {
            let n = specs.iter().filter(|s| s.transition == TransitionSpec::Circular { radius_m: r }).count();
            assert_eq!(n, 8, "radius {r}");
        }
        // No radii: the spec's own transition, sized to its radial limit, in every candidate.
        let o = SearchOptions { radii_m: Vec::new(), ..small_options() };
        let specs = candidates(&radial, &sp, &o).unwrap();
        assert_eq!((specs.len(), candidate_count(&radial, &sp, &o).unwrap()), (8, 8));
        assert!(specs.iter().all(|s| s.transition == radial.transition));
        // A clothoid transition is sized by its g limit: radii with it are refused, none keep it.
        let clothoid = JumpSpec {
            transition: TransitionSpec::ClothoidCircleClothoid { max_normal_accel_g: 3.0 },
            ..JumpSpec::default()
        };
        let with_radii = SearchOptions { radii_m: vec![20.0], ..small_options() };
        assert!(matches!(candidate_count(&clothoid, &sp, &with_radii), Err(Error::RadiiWithClothoidTransition)));
        assert!(candidates(&clothoid, &sp, &o).unwrap().iter().all(|s| s.transition == clothoid.transition));
        // A radius that is no radius is an error, not a candidate.
        let bad = SearchOptions { radii_m: vec![-5.0], ..small_options() };
        assert!(candidate_count(&radial, &sp, &bad).is_err());
    }

    #[test]
    fn a_search_over_given_radii_chooses_one_of_them() {
        let radial =
            JumpSpec { transition: TransitionSpec::CircularRadialLimit { max_radial_g: 2.0 }, ..JumpSpec::default() };
        let o = SearchOptions { radii_m: vec![25.0, 40.0], ..small_options() };
        let s = design_for_envelope(&radial, &space(), &Criteria::default(), &o).unwrap();
        let c = s.chosen.as_ref().unwrap_or_else(|| panic!("{:?}", s.outcome));
        assert!([25.0, 40.0].contains(&c.transition_radius_m), "{}", c.transition_radius_m);
        assert_eq!(s.tried, 2 * 2 * 2 * 2);
    }

    #[test]
    fn the_progress_counts_every_candidate_once() {
        use std::sync::atomic::{AtomicUsize, Ordering};
        let (spec, sp) = (JumpSpec::default(), space());
        // A space box that some candidates cannot meet: unbuildable ones count too.
        let boxed = JumpSpec {
            space_box: Some(crate::design::spec::SpaceBox { max_x_m: 30.0, max_snow_depth_m: None }),
            ..spec.clone()
        };
        for spec in [spec, boxed] {
            let done = AtomicUsize::new(0);
            let o = small_options();
            let s = design_for_envelope_with_progress(&spec, &sp, &Criteria::default(), &o, &|n| {
                done.fetch_add(n, Ordering::Relaxed);
            })
            .unwrap();
            assert_eq!(done.into_inner(), s.tried);
            assert_eq!(s.tried, candidate_count(&spec, &sp, &o).unwrap());
        }
    }

    #[test]
    fn a_budget_shortfall_below_a_cubic_metre_is_not_printed_as_zero() {
        let (spec, sp) = (JumpSpec::default(), space());
        let free = design_for_envelope(&spec, &sp, &Criteria::default(), &small_options()).unwrap();
        let cheapest = free.chosen.unwrap().snow_volume_m3;
        let o = SearchOptions { snow_budget_m3: Some(cheapest - 0.3), ..small_options() };
        let s = design_for_envelope(&spec, &sp, &Criteria::default(), &o).unwrap();
        let SearchOutcome::NothingPasses(b) = &s.outcome else { panic!("{:?}", s.outcome) };
        assert!(b.message.contains(", 0.300 m³ more than the budget of"), "{}", b.message);
        assert!(b.message.contains(&format!("needs {cheapest:.3} m³")), "{}", b.message);
        assert_eq!((decimals_for(0.3), decimals_for(0.004_56), decimals_for(12.0), decimals_for(900.0)), (3, 5, 1, 1));
    }

    #[test]
    fn a_search_where_nothing_fits_the_snow_depth_says_by_how_much() {
        let spec = JumpSpec {
            space_box: Some(crate::design::spec::SpaceBox { max_x_m: 200.0, max_snow_depth_m: Some(0.5) }),
            ..JumpSpec::default()
        };
        let o = SearchOptions {
            approach_fractions: vec![1.0],
            takeoff_angles_rad: vec![20f64.to_radians()],
            ..small_options()
        };
        let s = design_for_envelope(&spec, &space(), &Criteria::default(), &o).unwrap();
        let SearchOutcome::NothingPasses(b) = &s.outcome else { panic!("{:?}", s.outcome) };
        assert_eq!(b.name, "space_box", "{}", b.message);
        assert!(b.message.contains("the closest (takeoff 20.0°"), "{}", b.message);
        assert!(b.message.contains("m more than the space box's snow-depth limit of 0.5 m"), "{}", b.message);
    }

    #[test]
    fn an_impossible_case_names_what_binds() {
        let spec = JumpSpec::default();
        let sp = space();
        // A snow budget no jump meets: the budget binds, by the cheapest passing design's excess.
        let o = SearchOptions { snow_budget_m3: Some(1.0), ..small_options() };
        let s = design_for_envelope(&spec, &sp, &Criteria::default(), &o).unwrap();
        let SearchOutcome::NothingPasses(b) = &s.outcome else { panic!("{:?}", s.outcome) };
        assert_eq!(b.name, "snow_budget_m3");
        let n = b.nearest.as_ref().unwrap();
        assert!((b.shortfall.unwrap() - (n.snow_volume_m3 - 1.0)).abs() < 1e-9);
        assert!(s.chosen.is_none());
        // An EFH criterion below every design EFH: the EFH binds, by the worst EFH's excess.
        let strict = Criteria { efh_max_m: 0.3, ..Criteria::default() };
        let s = design_for_envelope(&spec, &sp, &strict, &small_options()).unwrap();
        let SearchOutcome::NothingPasses(b) = &s.outcome else { panic!("{:?}", s.outcome) };
        assert_eq!(b.name, "efh", "{}", b.message);
        assert!(b.shortfall.unwrap() > 0.3, "{b:?}");
        assert!(b.message.contains("efh binds"), "{}", b.message);
    }

    /// When the EFH criterion binds, the design that passes with it relaxed
    /// the least is named with the limit it needs; a search held to that
    /// limit passes and chooses it, and one held to a hair under it fails.
    #[test]
    fn a_binding_criterion_names_the_design_that_passes_with_it_relaxed() {
        let (spec, sp) = (JumpSpec::default(), space());
        let strict = Criteria { efh_max_m: 0.3, ..Criteria::default() };
        let s = design_for_envelope(&spec, &sp, &strict, &small_options()).unwrap();
        let SearchOutcome::NothingPasses(b) = &s.outcome else { panic!("{:?}", s.outcome) };
        let r = b.relaxed.as_ref().unwrap_or_else(|| panic!("{b:?}"));
        assert_eq!(r.design.worst_efh_m, Some(r.limit));
        assert!(b.message.contains(&format!("relaxed to {:.3} m", r.limit)), "{}", b.message);
        let at = Criteria { efh_max_m: r.limit, ..Criteria::default() };
        let s = design_for_envelope(&spec, &sp, &at, &small_options()).unwrap();
        let c = s.chosen.as_ref().unwrap_or_else(|| panic!("{:?}", s.outcome));
        assert_eq!(c.snow_volume_m3, r.design.snow_volume_m3);
        let under = Criteria { efh_max_m: r.limit - 1e-6, ..Criteria::default() };
        let s = design_for_envelope(&spec, &sp, &under, &small_options()).unwrap();
        assert!(s.chosen.is_none(), "{:?}", s.chosen.map(|c| c.worst_efh_m));
        // A budget binds: no criterion to relax.
        let o = SearchOptions { snow_budget_m3: Some(1.0), ..small_options() };
        let s = design_for_envelope(&spec, &sp, &Criteria::default(), &o).unwrap();
        let SearchOutcome::NothingPasses(b) = &s.outcome else { panic!("{:?}", s.outcome) };
        assert!(b.relaxed.is_none());
    }
}
