//! The whole parameter space of a jump, mapped and designed for (Sec. II.C,
//! V.A): "define a range for the physical parameters … a range for the
//! rider's mass and height, and a range for rider actions … This represents
//! the complete parameter space of interest", then compare every outcome
//! with the criteria and change the design until it passes.
//!
//! * [`space`]: the parameters ([`Space`], with the paper's ranges) and the
//!   criteria ([`Criteria`]).
//! * [`jump`]: what is run — a tabletop behind the standard approach, a
//!   designed jump, or a surveyed landing with given takeoff speeds.
//! * [`run`]: [`run_envelope`], every case in parallel, folded as it goes
//!   into pass fractions, worst cases, outcome ranges and EFH maps.
//! * [`schedule`]: start points per snow condition when approach lengths are
//!   swept (the Fig. 6 dilemma).
//! * [`search`]: [`design_for_envelope`], the cheapest constant-EFH design
//!   whose own envelope passes.
//!
//! Rider height enters through [`crate::surfaces::offset`] only.
//! No I/O here: progress is reported through a callback.

pub mod jump;
pub mod run;
pub mod schedule;
pub mod search;
pub mod space;

pub use jump::{Approach, EnvelopeJump, LandingWidth, RunUp, RunUpPart};
pub use run::{
    case_count, run_envelope, takeoff_failures, Criterion, CriterionResult, Envelope, EnvelopeOptions, Map, MapSpec,
    OutcomeRanges, Range, Unmeasured, UnmeasuredCount, Worst,
};
pub use schedule::{FrictionStarts, StartBand, StartSchedule};
pub use search::{
    candidate_count, design_for_envelope, design_for_envelope_with_progress, Binding, Candidate, DesignSearch, Relaxed,
    SearchEdge, SearchOptions, SearchOutcome,
};
pub use space::{Criteria, Parameter, Parameters, Space, DEFAULT_RIDER_HEIGHT_M};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::approach::{approach_study, ApproachOptions, ApproachStudySpec};
    use crate::conditions::Conditions;
    use crate::design::jump::{design_jump, JumpSpec};
    use crate::error::Error;
    use crate::impact;
    use crate::surfaces::{PiecewiseBuilder, StandardTakeoff, Tabletop};
    use crate::sweep::Axis;
    use std::sync::Arc;

    fn quiet(_: usize) {}

    fn paper_tabletop() -> (StandardTakeoff, Tabletop) {
        let s = ApproachStudySpec::default();
        (StandardTakeoff { approach_length_m: 100.0, ..s.geometry }, s.tabletop)
    }

    #[test]
    fn tabletop_envelope_reproduces_figs_5_6_and_the_start_schedule() {
        let (geo, table) = paper_tabletop();
        let mut space = Space::single(Conditions::default(), 0.0);
        space.conditions.friction = Axis { lo: 0.04, hi: 0.12, count: 2 };
        // 1 m grid of start points from 30 m to 120 m.
        space.approach_length_m = Some(Axis { lo: 30.0, hi: 120.0, count: 91 });
        let jump = EnvelopeJump::tabletop(&geo, &table, 12.0, Some(120.0)).unwrap();
        let env = run_envelope(&jump, &space, &Criteria::default(), &[], &EnvelopeOptions::default(), &quiet).unwrap();
        assert_eq!(env.cases, 182);
        let sched = env.start_schedule.as_ref().unwrap();
        // The approach study (Brent-refined) gives the knuckle lengths: 43.3 m / 98.4 m.
        let study = approach_study(
            &ApproachStudySpec {
                friction_count: 2,
                approach_lengths_m: (1..=8).map(|i| 20.0 * i as f64).collect(),
                ..ApproachStudySpec::default()
            },
            &ApproachOptions { length_tol_m: 0.05, ..ApproachOptions::default() },
        )
        .unwrap();
        for (i, paper) in [(0, 43.0), (1, 98.0)] {
            let knuckle = study.curves[i].approach_to_clear_knuckle.length_m().unwrap();
            let first = sched.per_friction[i].approach_length_low_m.unwrap();
            // The first passing grid length is the first one past the knuckle length.
            assert!(first >= knuckle && first - knuckle <= 1.0 + 0.05, "μ {i}: {first} vs {knuckle}");
            assert!((first - paper).abs() <= 1.5, "{first} vs the paper's ≈{paper} m");
        }
        // No single approach length passes both: two marked starts.
        assert!(!sched.single_start, "{sched:?}");
        assert_eq!(sched.bands.len(), 2);
        assert!(
            sched.per_friction[0].approach_length_high_m.unwrap()
                < sched.per_friction[1].approach_length_low_m.unwrap()
        );
        // The marked start for the slow snow lies in its own range and is higher up.
        let (b0, b1) = (&sched.bands[0], &sched.bands[1]);
        assert!(b0.friction_high < b1.friction_low);
        assert!(b1.marked_start_height_above_lip_m > b0.marked_start_height_above_lip_m);
        // The landing-zone criterion's worst case is the shortest, slowest start.
        let zone = env.criteria.iter().find(|c| c.name == Criterion::LandingZone).unwrap();
        let w = zone.worst.as_ref().unwrap();
        assert_eq!(w.parameters.approach_length_m, Some(30.0));
        assert_eq!(w.parameters.friction, 0.12);
    }

    #[test]
    fn a_rider_who_stops_is_told_where_in_the_run_up_not_in_the_longest_approach_frame() {
        // The auditor's case: μ 0.12, C_dA 0.557 m², ρ 0.9 kg/m³, a 30 m start
        // on the paper's approach (modelled up to 150 m): the rider stops on
        // the straight takeoff. From the start plus before the lip is the
        // whole run-up, L + R(θ_A + θ_T) + L_TO (arc lengths to 1e-6 m).
        let (geo, table) = paper_tabletop();
        let jump = EnvelopeJump::tabletop(&geo, &table, 12.0, Some(150.0)).unwrap();
        let RunUp::Approach(a) = &jump.run_up else { panic!("an approach") };
        let c = Conditions { friction: 0.12, cda_m2: 0.557, air_density_kg_m3: 0.9, ..Conditions::default() };
        let x0 = a.start_x_m(30.0).unwrap();
        let e = run::slide_to_lip(a, x0, &c, &EnvelopeOptions::default().slide).unwrap_err();
        let Error::StopsBeforeLip { from_start_m, before_lip_m, part, missing_speed_m_s } = e else { panic!("{e}") };
        let whole = 30.0 + geo.radius_m * (geo.approach_pitch_rad + geo.takeoff_angle_rad) + geo.takeoff_length_m;
        assert!((from_start_m + before_lip_m - whole).abs() < 1e-6, "{from_start_m} + {before_lip_m} vs {whole}");
        assert_eq!(part, jump::RunUpPart::StraightTakeoff);
        assert!(before_lip_m > 0.0 && before_lip_m < geo.takeoff_length_m && missing_speed_m_s > 0.0);
        let text = e.to_string();
        assert!(
            text.starts_with(&format!(
                "the rider stops {from_start_m:.2} m along the snow from their start, {before_lip_m:.2} m (along the \
                 surface) before the lip, on the straight takeoff"
            )),
            "{text}"
        );
        // Nothing in the frame of the 150 m approach modelled.
        assert!(!text.contains("x ="), "{text}");
    }

    /// The auditor's space: the paper's tabletop, three frictions, starts
    /// 30–150 m, one rider and air (Figs. 5–6).
    fn auditors_tabletop_envelope() -> (StandardTakeoff, Envelope) {
        let (geo, table) = paper_tabletop();
        let mut space = Space::single(
            Conditions { cda_m2: 0.557, air_density_kg_m3: 0.9, lift_drag_ratio: 0.0, ..Conditions::default() },
            0.0,
        );
        space.conditions.friction = Axis { lo: 0.04, hi: 0.12, count: 3 };
        space.approach_length_m = Some(Axis { lo: 30.0, hi: 150.0, count: 25 });
        let jump = EnvelopeJump::tabletop(&geo, &table, 12.0, Some(150.0)).unwrap();
        let env = run_envelope(&jump, &space, &Criteria::default(), &[], &EnvelopeOptions::default(), &quiet).unwrap();
        (geo, env)
    }

    #[test]
    fn worst_measured_cases_are_not_hidden_by_a_rider_who_stops() {
        let (geo, env) = auditors_tabletop_envelope();
        assert_eq!(env.cases, 75);
        let r = env.ranges;
        let get = |n: Criterion| env.criteria.iter().find(|c| c.name == n).unwrap();
        for c in &env.criteria {
            // One rider (μ 0.12, 30 m) stops on the straight takeoff: the worst
            // case of every criterion, with no value, as before ...
            let w = c.worst.as_ref().unwrap();
            assert!(w.value.is_none() && w.failure.as_deref().unwrap().starts_with("the rider stops"), "{c:?}");
            assert_eq!((w.parameters.friction, w.parameters.approach_length_m), (0.12, Some(30.0)));
            // ... counted apart, with its reason ...
            assert_eq!(c.unmeasured_cases, 1, "{c:?}");
            assert_eq!(c.commonest_unmeasured, Some(UnmeasuredCount { reason: Unmeasured::StopsBeforeLip, cases: 1 }));
            // ... and the worst of the 74 measured cases beside it.
            let m = c.worst_measured.as_ref().unwrap();
            assert!(m.value.is_some() && m.failure.is_none() && m.margin.is_some(), "{c:?}");
            assert!(c.passed + c.unmeasured_cases <= env.cases);
        }
        // The worst measured value is the range's end on the criterion's bad side.
        let value = |n: Criterion| get(n).worst_measured.as_ref().unwrap().value.unwrap();
        assert_eq!(value(Criterion::ReachesLip), r.takeoff_speed_m_s.unwrap().min);
        assert_eq!(value(Criterion::TransitionG), r.transition_g.unwrap().max);
        assert_eq!(value(Criterion::StraightTakeoff), r.straight_takeoff_s.unwrap().min);
        assert_eq!(value(Criterion::Efh), r.efh_m.unwrap().max);
        // The hardest transition is the fastest rider's: the slickest snow from the highest start.
        let tg = get(Criterion::TransitionG).worst_measured.clone().unwrap();
        assert_eq!((tg.parameters.friction, tg.parameters.approach_length_m), (0.04, Some(150.0)));
        // Its v²/R lies between the lip speed's (the rider slows up the
        // transition) and the frictionless, drag-free speed from the start
        // down to the transition's lowest point, 2gΔy/(gR) = 2Δy/R.
        let v_lip = tg.parameters.takeoff_speed_m_s.unwrap();
        let (ta, rr) = (geo.approach_pitch_rad, geo.radius_m);
        let drop = 150.0 * ta.sin() + rr * (1.0 - ta.cos());
        let g = Conditions::default().gravity_m_s2;
        assert!(v_lip * v_lip / (g * rr) < tg.value.unwrap() && tg.value.unwrap() < 2.0 * drop / rr, "{tg:?}");
        // Every measured case is inside the width (no sideways speed): the
        // cases that fail it are exactly the unmeasured one.
        let lw = get(Criterion::LandingWidth);
        assert_eq!(lw.passed + lw.unmeasured_cases, env.cases);
    }

    #[test]
    fn on_the_standard_takeoff_every_rider_who_reaches_the_lip_leaves_the_snow_there() {
        // Straight approach, concave circular transition, straight takeoff:
        // N/m = g cos α + v²κ ≥ g cos α > 0 everywhere (κ ≥ 0), so no rider
        // leaves the snow before the lip; every one who reaches it takes off
        // at x = 0 (exactly: the leave point of a slide that reaches the lip
        // is the lip). The rider who stops has no leave point.
        let (_, env) = auditors_tabletop_envelope();
        assert_eq!(env.left_snow_before_lip_cases, 0);
        assert_eq!(env.ranges.leave_x_from_lip_m, Some(Range { min: 0.0, max: 0.0 }));
    }

    #[test]
    fn riders_fast_over_a_convex_crest_leave_the_snow_where_the_closed_form_says() {
        // Frictionless, drag-free, from rest: a 10° slope for L m, a convex
        // arc (R = 10 m) steepening to 40°, then a 15 m transition up to 20°
        // and a 4 m takeoff. At the crest v0² = 2gL sin 10°; on the arc
        // v² = v0² + 2gR(cos 10° − cos α) and N = 0 where g cos α = v²/R:
        // cos α* = (v0²/(gR) + 2 cos 10°)/3, if α* is on the arc (≤ 40°:
        // L ≥ 9.46 m). There x = x_crest + R(sin α* − sin 10°).
        let (b, r, g) = (10f64.to_radians(), 10.0, 9.81);
        let (l_max, turn) = (24.0, 30f64.to_radians());
        let builder = PiecewiseBuilder::new(0.0, 0.0, -b).line(l_max);
        let crest_x = builder.point_m().0;
        let builder = builder.arc_to_angle(r, -(b + turn));
        let ts = builder.point_m().0;
        let builder = builder.arc_to_angle(15.0, 20f64.to_radians());
        let ss = builder.point_m().0;
        let builder = builder.line(4.0);
        let lip = builder.point_m();
        let profile: Arc<dyn crate::surfaces::Profile> = Arc::new(builder.build().unwrap());
        let (geo, table) = paper_tabletop();
        let mut jump = EnvelopeJump::tabletop(&geo, &table, 12.0, None).unwrap();
        jump.run_up = RunUp::Approach(Approach {
            profile: jump::Window::new(profile, 0.0, lip.0),
            transition_start_x_m: ts,
            straight_start_x_m: ss,
            lip_m: lip,
            own_length_m: l_max + r * turn,
        });
        // Starts L = 2, 4, …, 24 m above the crest (approach length L + R·30°).
        let mut space = Space::single(Conditions { friction: 0.0, ..Conditions::drag_free() }, 0.0);
        space.approach_length_m = Some(Axis { lo: 2.0 + r * turn, hi: l_max + r * turn, count: 12 });
        let env = run_envelope(&jump, &space, &Criteria::default(), &[], &EnvelopeOptions::default(), &quiet).unwrap();
        let leave_x = |l: f64| {
            let v0_sq = 2.0 * g * l * b.sin();
            let cos_a = (v0_sq / (g * r) + 2.0 * b.cos()) / 3.0;
            (cos_a >= (b + turn).cos()).then(|| crest_x + r * (cos_a.acos().sin() - b.sin()) - lip.0)
        };
        let expected: Vec<Option<f64>> = (1..=12).map(|i| leave_x(2.0 * i as f64)).collect();
        let leavers = expected.iter().flatten().count();
        assert_eq!(leavers, 8, "L = 10 … 24 m leave, 2 … 8 m stay on");
        assert_eq!(env.left_snow_before_lip_cases, leavers);
        // The earliest leave point is the fastest rider's (L = 24 m); the
        // riders who stay on the snow take off at the lip. The slide's
        // N = 0 event is found to ~1e-9 s; 1e-6 m is far above that.
        let range = env.ranges.leave_x_from_lip_m.unwrap();
        let earliest = expected[11].unwrap();
        assert!((range.min - earliest).abs() < 1e-6, "{} vs {earliest}", range.min);
        assert_eq!(range.max, 0.0);
        // They do not take off from the lip: every criterion fails them, saying where.
        let lip_c = env.criteria.iter().find(|c| c.name == Criterion::ReachesLip).unwrap();
        assert_eq!(lip_c.passed, 12 - leavers);
        assert_eq!(
            lip_c.commonest_unmeasured,
            Some(UnmeasuredCount { reason: Unmeasured::LeavesSnowBeforeLip, cases: leavers })
        );
        let text = lip_c.worst.as_ref().unwrap().failure.clone().unwrap();
        assert!(text.starts_with("the rider leaves the snow") && text.contains("on the approach"), "{text}");
    }

    #[test]
    fn lip_to_landing_is_the_chord_from_the_lip_to_the_landing_closed_form() {
        // Drag-free, a point rider (h = 0), no pop, from a 20° lip onto the
        // straight line y = −1 − x tan 30°: Eqs. 10–11, x = v cosθ t,
        // y = v sinθ t − g t²/2, meet the line at the root of
        // g t²/2 − (v sinθ + v cosθ tanθ_L) t − 1 = 0. The landing x is x_L
        // and lip_to_landing the chord from the lip (0, 0) to (x_L, y_L).
        let (tt, tl, g) = (20f64.to_radians(), 30f64.to_radians(), Conditions::drag_free().gravity_m_s2);
        let line = PiecewiseBuilder::new(0.0, -1.0, -tl).line(80.0).build().unwrap();
        let speeds = Axis { lo: 8.0, hi: 16.0, count: 5 };
        let jump = EnvelopeJump::landing_only(tt, Arc::new(line), speeds, 12.0).unwrap();
        let space = Space::single(Conditions::drag_free(), 0.0);
        let e = run_envelope(&jump, &space, &Criteria::default(), &[], &EnvelopeOptions::default(), &quiet).unwrap();
        let exact = |v: f64| {
            let (vx, vy) = (v * tt.cos(), v * tt.sin());
            let (a, b) = (0.5 * g, -(vy + vx * tl.tan()));
            let t = (-b + (b * b + 4.0 * a).sqrt()) / (2.0 * a);
            let x = vx * t;
            (x, x.hypot(-1.0 - x * tl.tan()))
        };
        let (x_lo, d_lo) = exact(8.0);
        let (x_hi, d_hi) = exact(16.0);
        let (x, d) = (e.ranges.landing_x_m.unwrap(), e.ranges.lip_to_landing_m.unwrap());
        // Landing points to well under a millimetre at the envelope's 1e-6 tolerances.
        for (got, want) in [(x.min, x_lo), (x.max, x_hi), (d.min, d_lo), (d.max, d_hi)] {
            assert!((got - want).abs() < 1e-6, "{got} vs {want}");
        }
        // Not the landing x under another name: the line falls away, so the chord is longer.
        assert!(d.max - x.max > 1.0, "{d:?} vs {x:?}");
        // Every rider leaves at the lip.
        assert_eq!(e.ranges.leave_x_from_lip_m, Some(Range { min: 0.0, max: 0.0 }));
    }

    #[test]
    fn constant_efh_design_passes_every_drag_free_no_pop_case() {
        // Designed for drag-free riders: every one of them lands at the design EFH.
        // A 25 m transition keeps the drag-free design rider (18.3 m/s) under 2 g.
        let spec = JumpSpec {
            cda_range_m2: (0.0, 0.0),
            transition: crate::design::jump::TransitionSpec::Circular { radius_m: 25.0 },
            ..JumpSpec::default()
        };
        let d = design_jump(&spec).unwrap();
        let mut space = Space::single(Conditions::drag_free(), 0.0);
        space.conditions.friction = Axis { lo: 0.04, hi: 0.12, count: 9 };
        let jump = EnvelopeJump::design(&d, None).unwrap();
        let env = run_envelope(&jump, &space, &Criteria::default(), &[], &EnvelopeOptions::default(), &quiet).unwrap();
        assert_eq!(env.cases, 9);
        assert_eq!(env.pass_fraction, 1.0, "{env:#?}");
        // Every case measured for every criterion: the worst measured case is the worst case.
        for c in &env.criteria {
            assert_eq!((c.unmeasured_cases, c.commonest_unmeasured), (0, None));
            assert_eq!(c.worst_measured, c.worst);
        }
        let efh = env.ranges.efh_m.unwrap();
        assert!((efh.max - spec.efh_m).abs() < 1e-3 && (efh.min - spec.efh_m).abs() < 1e-3, "{efh:?}");
        // The fastest rider is the design rider: the design speed and the design landing.
        let v = env.ranges.takeoff_speed_m_s.unwrap();
        assert!((v.max - d.design_speed_m_s).abs() < 1e-6);
        assert!((env.ranges.landing_x_m.unwrap().max - d.jump_length_m).abs() < 1e-3);
    }

    #[test]
    fn rider_height_moves_takeoff_and_landing_points_closed_form() {
        // Drag-free, a straight landing line y = −1 − x tanθ_L: the mass centre
        // leaves from h·n̂(θ_T) and lands on the line raised by h / cos θ_L.
        let (tl, tt, h, v, g) = (30f64.to_radians(), 20f64.to_radians(), 0.9, 12.0, 9.81);
        let line = PiecewiseBuilder::new(0.0, -1.0, -tl).line(80.0).build().unwrap();
        let jump = EnvelopeJump::landing_only(tt, Arc::new(line), Axis::fixed(v), 12.0).unwrap();
        let run = |h: f64| {
            let space = Space::single(Conditions::drag_free(), h);
            run_envelope(&jump, &space, &Criteria::default(), &[], &EnvelopeOptions::default(), &quiet).unwrap()
        };
        let (x0, y0) = (-h * tt.sin(), h * tt.cos());
        let (vx, vy) = (v * tt.cos(), v * tt.sin());
        // y0 + vy t − g t²/2 = −1 + h/cosθ_L − tanθ_L (x0 + vx t)
        let (a, b, c) = (0.5 * g, -(vy + tl.tan() * vx), -1.0 + h / tl.cos() - tl.tan() * x0 - y0);
        let t = (-b + (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
        let foot_x = x0 + vx * t - h * tl.sin();
        let efh = impact::efh_m(vx, vy - g * t, -tl, g);
        let e = run(h);
        let (x, eh) = (e.ranges.landing_x_m.unwrap(), e.ranges.efh_m.unwrap());
        assert!((x.min - foot_x).abs() < 1e-6, "{} vs {foot_x}", x.min);
        assert!((eh.min - efh).abs() < 1e-6, "{} vs {efh}", eh.min);
        // h = 0 is the point model: Eq. 14's EFH at the landing point.
        let e0 = run(0.0);
        let x0m = e0.ranges.landing_x_m.unwrap().min;
        let e14 = impact::efh_eq14_m(x0m, -1.0 - tl.tan() * x0m, -tl.tan(), tt).unwrap();
        assert!((e0.ranges.efh_m.unwrap().min - e14).abs() < 1e-6);
        // Rider height is not a rounding error: it moves the landing.
        assert!((x.min - x0m).abs() > 0.05, "{} vs {x0m}", x.min);
    }

    #[test]
    fn riders_short_of_a_gap_fail_and_the_rest_land_past_its_edge() {
        // An 8 m gap to a 30° landing 1 m below the lip, drag-free, no pop,
        // h = 0.9: a rider is short exactly when the flight alone meets the
        // mass-centre surface short of the edge ([`OffsetProfile::short_of_gap`]);
        // those fail every landing criterion, naming the gap, and every
        // landing counted lies on the landing.
        let (tt, h) = (20f64.to_radians(), 0.9);
        let snow = PiecewiseBuilder::new(8.0, -1.0, -30f64.to_radians()).line(30.0).build().unwrap();
        let speeds = Axis { lo: 4.0, hi: 14.0, count: 41 };
        let jump = EnvelopeJump::landing_only(tt, Arc::new(snow.clone()), speeds, 12.0).unwrap();
        let space = Space::single(Conditions::drag_free(), h);
        let e = run_envelope(&jump, &space, &Criteria::default(), &[], &EnvelopeOptions::default(), &quiet).unwrap();
        let surface = crate::surfaces::OffsetProfile::behind_lip(&snow, h, tt).unwrap();
        let (x0, y0) = crate::surfaces::mass_centre_at_lip_m(h, tt);
        let opts = EnvelopeOptions::default().flight;
        let short = (speeds.values())
            .filter(|&v| {
                let launch = crate::motion::flight::Launch {
                    x_m: x0,
                    y_m: y0,
                    ..crate::motion::flight::Launch::from_lip(v, tt)
                };
                let l = crate::motion::flight::land(&launch, &Conditions::drag_free(), &surface, &opts).unwrap();
                surface.short_of_gap(l.x_m, l.foot_x_m).is_some()
            })
            .count();
        assert!((5..=35).contains(&short), "{short} short of 41");
        let zone = e.criteria.iter().find(|c| c.name == Criterion::LandingZone).unwrap();
        assert_eq!(zone.passed, 41 - short);
        let worst = zone.worst.as_ref().unwrap();
        assert!(
            worst.value.is_none() && worst.failure.as_deref().unwrap().contains("short of the landing"),
            "{worst:?}"
        );
        assert!(e.ranges.landing_x_m.unwrap().min >= 8.0, "{:?}", e.ranges.landing_x_m);
    }

    #[test]
    fn gap_and_step_failures_say_what_the_rider_meets() {
        let tt = 20f64.to_radians();
        let g = Conditions::drag_free().gravity_m_s2;
        let zone_failure = |snow: &crate::surfaces::Piecewise, v: f64, h: f64, pop: f64, c: Conditions, limit_s| {
            let jump = EnvelopeJump::landing_only(tt, Arc::new(snow.clone()), Axis::fixed(v), 12.0).unwrap();
            let mut space = Space::single(c, h);
            space.pop_m_s = Axis::fixed(pop);
            let mut opts = EnvelopeOptions::default();
            opts.flight.max_flight_time_s = limit_s;
            let e = run_envelope(&jump, &space, &Criteria::default(), &[], &opts, &quiet).unwrap();
            let zone = e.criteria.into_iter().find(|c| c.name == Criterion::LandingZone).unwrap();
            assert_eq!(zone.passed, 0);
            zone.worst.unwrap().failure.unwrap()
        };
        // A slow rider over the 8 m gap (edge at x = 8 m, y = −1 m) is still in
        // the air, short of the edge and below it, at a 1 s limit: where the
        // parabola puts the mass centre then (h = 0.9 m).
        let gap = crate::test_support::gap_landing();
        let (x0, y0) = crate::surfaces::mass_centre_at_lip_m(0.9, tt);
        let (x1, y1) = (x0 + 2.0 * tt.cos(), y0 + 2.0 * tt.sin() - 0.5 * g);
        let fell = zone_failure(&gap, 2.0, 0.9, 0.0, Conditions::drag_free(), 1.0);
        assert_eq!(
            fell,
            format!(
                "the rider falls into the gap short of the landing, which starts at x = 8.00 m, y = -1.00 m: 1 s \
                 after takeoff the mass centre is at x = {x1:.2} m, y = {y1:.2} m and has touched nothing"
            )
        );
        // With drag, the same reason (at 30 s this rider would have reached the
        // gap's face 550 m down, short too).
        let fell = zone_failure(&gap, 1.0, 0.9, 0.0, Conditions::default(), 5.0);
        assert!(fell.starts_with("the rider falls into the gap short of the landing"), "{fell}");
        // A step-up whose edge (0.3 m past the lip, 0.2 m above it) is closer to
        // a 0.9 m rider's mass centre at the lip than 0.9 m: every case of that
        // rider strikes it at takeoff, and `takeoff_failures` names the height;
        // a 0.5 m rider clears it (0.54 m away).
        let step = PiecewiseBuilder::new(0.3, 0.2, 0.0).line(2.0).kink_to_angle(-30f64.to_radians()).line(25.0);
        let step = step.build().unwrap();
        let d = (0.3 - x0).hypot(0.2 - y0);
        assert!(d < 0.9);
        let struck = zone_failure(&step, 10.0, 0.9, 0.0, Conditions::default(), 30.0);
        assert!(struck.starts_with("a rider whose mass centre rides 0.90 m above the snow strikes the landing's edge at x = 0.30 m, y = 0.20 m"));
        assert!(struck.contains(&format!("{d:.3} m from the edge")), "{struck}");
        let mut space = Space::single(Conditions::default(), 0.5);
        space.rider_height_m = Axis { lo: 0.5, hi: 0.9, count: 2 };
        let jump = EnvelopeJump::landing_only(tt, Arc::new(step.clone()), Axis::fixed(10.0), 12.0).unwrap();
        let strikes = takeoff_failures(&jump, &space).unwrap();
        assert_eq!(strikes.len(), 1);
        assert!(matches!(strikes[0], (0.9, Error::StrikesEdgeAtTakeoff { distance_m, .. }) if distance_m == d));
        // A 0.5 m rider at 3 m/s pushing down 2.6 m/s never rises above the lip's
        // arc and meets the step there: told as such, not as a rider who rides
        // under the whole landing.
        let rolled = zone_failure(&step, 3.0, 0.5, -2.6, Conditions::default(), 30.0);
        assert!(rolled.starts_with("the rider never rises above the snow at the lip"), "{rolled}");
        assert!(rolled.contains("landing starts past a gap or step at x = 0.30 m, y = 0.20 m"), "{rolled}");
    }

    #[test]
    fn a_rider_who_meets_a_step_up_close_to_the_lip_comes_down_short() {
        // Step-ups 0.1–1 m past a 20° lip and 0.1–1 m above it (2 m level, then
        // 30° down), a 0.9 m rider, 4–16 m/s, no pop, drag-free: a case lands
        // exactly when the closed-form parabola starts outside the mass-centre
        // surface and, from the first time it is above it, first meets it at
        // or past the edge (sampled every 10 µs). A step's face a few
        // centimetres of flight from the lip was passed through before.
        use crate::surfaces::Profile as _;
        let (tt, h, g) = (20f64.to_radians(), 0.9, 9.81);
        let (xc, yc) = crate::surfaces::mass_centre_at_lip_m(h, tt);
        let (mut landed, mut short) = (0, 0);
        for (ex, ey) in [0.1, 0.3, 0.5, 0.8, 1.0].into_iter().flat_map(|x| [0.1, 0.3, 0.6, 1.0].map(|y| (x, y))) {
            let step = PiecewiseBuilder::new(ex, ey, 0.0).line(2.0).kink_to_angle(-30f64.to_radians()).line(30.0);
            let step = step.build().unwrap();
            let surface = crate::surfaces::OffsetProfile::behind_lip(&step, h, tt).unwrap();
            for v in (4..=16).map(f64::from) {
                let jump = EnvelopeJump::landing_only(tt, Arc::new(step.clone()), Axis::fixed(v), 12.0).unwrap();
                let space = Space::single(Conditions::drag_free(), h);
                let e = run_envelope(&jump, &space, &Criteria::default(), &[], &EnvelopeOptions::default(), &quiet);
                let zone = e.unwrap().criteria.into_iter().find(|c| c.name == Criterion::LandingZone).unwrap();
                let (vx, vy) = (v * tt.cos(), v * tt.sin());
                let mut above = false;
                let first_contact = (1..400_000).map(|i| i as f64 * 1e-5).find_map(|t| {
                    let (x, y) = (xc + vx * t, yc + vy * t - 0.5 * g * t * t);
                    let clear = y - surface.height_m(x);
                    above |= clear > 1e-7;
                    (above && clear < 0.0).then_some(x)
                });
                // A mass centre inside the surface at takeoff strikes the edge.
                let inside_at_lip = yc - surface.height_m(xc) < -1e-9;
                let oracle_short = inside_at_lip || first_contact.is_none_or(|x| x < ex);
                // Past the surface's end is no landing either (flies past it).
                let oracle_lands = !oracle_short && first_contact.is_some_and(|x| x <= surface.x_end_m());
                let env_lands = zone.worst.as_ref().is_some_and(|w| w.value.is_some());
                assert_eq!(env_lands, oracle_lands, "edge ({ex}, {ey}), {v} m/s: {zone:?}, contact {first_contact:?}");
                landed += usize::from(env_lands);
                short += usize::from(oracle_short);
            }
        }
        assert!(landed > 20 && short > 100, "{landed} landed, {short} short");
    }

    #[test]
    fn a_rider_who_never_rises_above_the_snow_is_told_so() {
        // A 30° line from the lip; a 0.9 m rider at 3 m/s pushing down 2.6 m/s
        // starts inside the lip's arc and never comes out above the surface:
        // the case fails saying so, not "flies past the end while still −x m
        // above it". A rider who does fly past the end is told that.
        let tt = 20f64.to_radians();
        let line = PiecewiseBuilder::new(0.0, 0.0, -30f64.to_radians()).line(30.0).build().unwrap();
        let failure = |v: f64, pop: f64| {
            let jump = EnvelopeJump::landing_only(tt, Arc::new(line.clone()), Axis::fixed(v), 12.0).unwrap();
            let mut space = Space::single(Conditions::default(), 0.9);
            space.pop_m_s = Axis::fixed(pop);
            let e = run_envelope(&jump, &space, &Criteria::default(), &[], &EnvelopeOptions::default(), &quiet);
            let zone = e.unwrap().criteria.into_iter().find(|c| c.name == Criterion::LandingZone).unwrap();
            zone.worst.unwrap().failure.unwrap_or_default()
        };
        let never = failure(3.0, -2.6);
        assert!(never.starts_with("the rider never rises above the landing surface"), "{never}");
        let past = failure(40.0, 0.0);
        assert!(past.starts_with("the rider flies past the end"), "{past}");
    }

    #[test]
    fn counts_maps_and_worst_cases_agree_with_the_cases() {
        let (geo, table) = paper_tabletop();
        let mut space = Space::paper();
        space.conditions.friction = Axis { lo: 0.04, hi: 0.12, count: 3 };
        space.conditions.cda_m2 = Axis { lo: 0.279, hi: 0.836, count: 2 };
        space.conditions.air_density_kg_m3 = Axis::fixed(0.9);
        space.conditions.lift_drag_ratio = Axis::fixed(0.0);
        space.pop_m_s = Axis { lo: -2.6, hi: 1.2, count: 3 };
        let jump = EnvelopeJump::tabletop(&geo, &table, 12.0, None).unwrap();
        let maps = [MapSpec { x: Parameter::PopMS, y: Parameter::Friction }];
        let done = std::sync::atomic::AtomicUsize::new(0);
        let progress = |n: usize| {
            done.fetch_add(n, std::sync::atomic::Ordering::Relaxed);
        };
        let env =
            run_envelope(&jump, &space, &Criteria::default(), &maps, &EnvelopeOptions::default(), &progress).unwrap();
        assert_eq!(env.cases, 3 * 2 * 3 * 2);
        assert_eq!(done.into_inner(), env.cases);
        assert_eq!(case_count(&jump, &space).unwrap(), env.cases);
        let m = &env.maps[0];
        assert_eq!((m.x_values.len(), m.y_values.len()), (3, 3));
        // The map's worst cell is the EFH criterion's worst case.
        let efh = env.criteria.iter().find(|c| c.name == Criterion::Efh).unwrap();
        let worst = efh.worst.as_ref().unwrap();
        let cell_max = m.worst_efh_m.iter().flatten().filter_map(|v| *v).fold(f64::NEG_INFINITY, f64::max);
        assert_eq!(Some(cell_max), worst.value);
        assert_eq!(env.ranges.efh_m.unwrap().max, cell_max);
        // Every criterion passes at least as often as all of them together.
        assert!(env.criteria.iter().all(|c| c.passed >= env.passed));
        // The pass fraction is the mean of the cells' (equal-sized cells).
        let mean: f64 = m.pass_fraction.iter().flatten().sum::<f64>() / 9.0;
        assert!((mean - env.pass_fraction).abs() < 1e-12);
        // Same run, same answer (deterministic worst cases whatever the threads).
        let again =
            run_envelope(&jump, &space, &Criteria::default(), &maps, &EnvelopeOptions::default(), &quiet).unwrap();
        assert_eq!(again, env);
        // What binds fails the most cases.
        let b = env.binding().unwrap();
        assert!(env.criteria.iter().all(|c| c.passed >= b.passed), "{:?}", b.name);
    }

    #[test]
    fn envelope_flight_tolerance_changes_nothing_a_criterion_can_see() {
        // Drag, lift, pop, a tall rider: the envelope's 1e-6 flights against 1e-8 ones.
        let (geo, table) = paper_tabletop();
        let mut space = Space::paper();
        space.conditions.friction = Axis { lo: 0.04, hi: 0.12, count: 2 };
        space.conditions.air_density_kg_m3 = Axis::fixed(0.9);
        space.pop_m_s = Axis { lo: -2.6, hi: 1.2, count: 3 };
        let jump = EnvelopeJump::tabletop(&geo, &table, 12.0, None).unwrap();
        let fine = EnvelopeOptions { flight: crate::motion::flight::FlightOptions::default(), ..Default::default() };
        let a = run_envelope(&jump, &space, &Criteria::default(), &[], &EnvelopeOptions::default(), &quiet).unwrap();
        let b = run_envelope(&jump, &space, &Criteria::default(), &[], &fine, &quiet).unwrap();
        let (ra, rb) = (a.ranges, b.ranges);
        for (x, y) in
            [(ra.landing_x_m, rb.landing_x_m), (ra.efh_m, rb.efh_m), (ra.lateral_offset_m, rb.lateral_offset_m)]
        {
            let (x, y) = (x.unwrap(), y.unwrap());
            assert!((x.min - y.min).abs() < 1e-3 && (x.max - y.max).abs() < 1e-3, "{x:?} vs {y:?}");
        }
        assert_eq!(a.passed, b.passed);
    }

    #[test]
    fn bad_spaces_are_errors_naming_the_parameter() {
        let (geo, table) = paper_tabletop();
        let jump = EnvelopeJump::tabletop(&geo, &table, 12.0, None).unwrap();
        let run = |s: &Space, maps: &[MapSpec]| {
            run_envelope(&jump, s, &Criteria::default(), maps, &EnvelopeOptions::default(), &quiet)
        };
        let mut s = Space::paper();
        s.rider_height_m = Axis { lo: 0.5, hi: 4.0, count: 2 };
        assert!(run(&s, &[]).unwrap_err().field() == Some("rider_height_m"));
        let mut s = Space::paper();
        s.approach_length_m = Some(Axis { lo: 50.0, hi: 150.0, count: 3 });
        // Longer than the approach modelled (the jump was built for 100 m).
        assert!(run(&s, &[]).unwrap_err().field() == Some("approach_length_m"));
        let s = Space::paper();
        let same = [MapSpec { x: Parameter::PopMS, y: Parameter::PopMS }];
        assert!(run(&s, &same).is_err());
        let not_swept = [MapSpec { x: Parameter::ApproachLengthM, y: Parameter::PopMS }];
        assert!(run(&s, &not_swept).is_err());
    }

    #[test]
    fn a_map_over_an_axis_of_one_value_is_refused() {
        let (geo, table) = paper_tabletop();
        let jump = EnvelopeJump::tabletop(&geo, &table, 12.0, None).unwrap();
        let run = |maps: &[MapSpec]| {
            run_envelope(&jump, &Space::paper(), &Criteria::default(), maps, &EnvelopeOptions::default(), &quiet)
        };
        // The paper's space holds the mass at 75 kg and the wind at 0.
        let swept = MapSpec { x: Parameter::PopMS, y: Parameter::Friction };
        let mass = MapSpec { x: Parameter::MassKg, y: Parameter::Friction };
        let e = run(&[swept, mass]).unwrap_err();
        assert_eq!(e, Error::MapAxisFixed { map: 1, x: "mass_kg", y: "friction", x_value: Some(75.0), y_value: None });
        assert!(e.to_string().contains("mass_kg (75) has one value"), "{e}");
        let both = MapSpec { x: Parameter::WindMS, y: Parameter::MassKg };
        let e = run(&[both]).unwrap_err();
        assert_eq!(
            e,
            Error::MapAxisFixed { map: 0, x: "wind_m_s", y: "mass_kg", x_value: Some(0.0), y_value: Some(75.0) }
        );
        assert!(e.to_string().contains("one cell"), "{e}");
        assert!(run(&[swept]).is_ok());
    }

    #[test]
    fn a_jump_given_by_its_takeoff_speeds_has_no_friction_or_approach_to_map() {
        let tt = 20f64.to_radians();
        let line = PiecewiseBuilder::new(0.0, -1.0, -30f64.to_radians()).line(80.0).build().unwrap();
        let jump = EnvelopeJump::landing_only(tt, Arc::new(line), Axis { lo: 8.0, hi: 16.0, count: 3 }, 12.0).unwrap();
        // The paper's space sweeps friction (5 values): still not this jump's to map.
        let s = Space::paper();
        assert!(s.conditions.friction.count > 1);
        let run = |m: MapSpec| run_envelope(&jump, &s, &Criteria::default(), &[m], &EnvelopeOptions::default(), &quiet);
        for (x, y) in [
            (Parameter::Friction, Parameter::PopMS),
            (Parameter::PopMS, Parameter::Friction),
            (Parameter::ApproachLengthM, Parameter::PopMS),
        ] {
            let e = run(MapSpec { x, y }).unwrap_err();
            assert_eq!(e, Error::MapNeedsTwoParameters { x: x.name(), y: y.name() });
        }
        assert!(run(MapSpec { x: Parameter::TakeoffSpeedMS, y: Parameter::PopMS }).is_ok());
    }
}
