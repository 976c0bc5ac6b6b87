//! Core costs: one drag flight to impact, one slide down a 100 m approach with
//! transition, one drag-free landing. Figures go in BENCHMARKS.md.

use parkjump::motion::flight::{fly, FlightOptions, Launch};
use parkjump::motion::slide::{slide, SlideOptions};
use parkjump::surfaces::{StandardTakeoff, Tabletop};
use parkjump::Conditions;

fn main() {
    divan::main();
}

fn tabletop() -> parkjump::surfaces::Piecewise {
    Tabletop { lip_height_m: 1.5, deck_m: 9.1, landing_pitch_rad: 30f64.to_radians(), landing_length_x_m: 60.0 }
        .profile()
        .unwrap()
}

#[divan::bench]
fn drag_flight_to_impact(b: divan::Bencher) {
    let s = tabletop();
    let c = Conditions::default();
    let o = FlightOptions::default();
    b.bench(|| fly(&Launch::from_lip(divan::black_box(15.0), 20f64.to_radians()), &c, &s, &o).unwrap().landing.x_m);
}

#[divan::bench]
fn drag_free_landing(b: divan::Bencher) {
    let s = tabletop();
    let c = Conditions::drag_free();
    let o = FlightOptions::default();
    b.bench(|| fly(&Launch::from_lip(divan::black_box(15.0), 20f64.to_radians()), &c, &s, &o).unwrap().landing.x_m);
}

#[divan::bench]
fn slide_100m_approach_with_transition(b: divan::Bencher) {
    let p = StandardTakeoff {
        approach_pitch_rad: 15f64.to_radians(),
        approach_length_m: 100.0,
        radius_m: 15.0,
        takeoff_angle_rad: 20f64.to_radians(),
        takeoff_length_m: 4.0,
    }
    .profile()
    .unwrap();
    let c = Conditions::default();
    let o = SlideOptions::default();
    b.bench(|| slide(&p, 0.0, divan::black_box(0.0), &c, &o).unwrap().end_speed_m_s());
}

#[divan::bench]
fn full_design_sec5_default(b: divan::Bencher) {
    let spec = parkjump::design::jump::JumpSpec::default();
    b.bench(|| parkjump::design::jump::design_jump(divan::black_box(&spec)).unwrap().jump_length_m);
}

#[divan::bench]
fn full_design_issue_example(b: divan::Bencher) {
    // parkjump design --slope-deg 15 --approach-length-m 40 --takeoff-deg 25 --efh-m 0.5
    let spec = parkjump::design::jump::JumpSpec {
        approach_length_m: 40.0,
        efh_m: 0.5,
        ..parkjump::design::jump::JumpSpec::default()
    };
    b.bench(|| parkjump::design::jump::design_jump(divan::black_box(&spec)).unwrap().jump_length_m);
}

#[divan::bench]
fn approach_study_sec3b(b: divan::Bencher) {
    use parkjump::analysis::approach::{approach_study, ApproachOptions, ApproachStudySpec};
    let spec = ApproachStudySpec::default();
    b.bench(|| approach_study(divan::black_box(&spec), &ApproachOptions::default()).unwrap().dilemma);
}

#[divan::bench(sample_count = 10)]
fn sweep_100k_drag_flights(b: divan::Bencher) {
    // 100 speeds × 10 pops × 10 drag areas × 10 air densities onto the tabletop, in parallel.
    use parkjump::sweep::{sweep_flights, Axis, ConditionAxes};
    let s =
        Tabletop { lip_height_m: 1.5, deck_m: 9.1, landing_pitch_rad: 30f64.to_radians(), landing_length_x_m: 80.0 }
            .profile()
            .unwrap();
    let mut axes = ConditionAxes::fixed(Conditions::default());
    axes.cda_m2 = Axis { lo: 0.279, hi: 0.836, count: 10 };
    axes.air_density_kg_m3 = Axis { lo: 0.85, hi: 1.2, count: 10 };
    let o = FlightOptions::default();
    b.bench(|| {
        sweep_flights(
            20f64.to_radians(),
            Axis { lo: 6.0, hi: 18.0, count: 100 },
            Axis { lo: -2.6, hi: 1.2, count: 10 },
            &axes,
            &s,
            1.5,
            &o,
        )
        .unwrap()
        .summary
        .landed
    });
}
