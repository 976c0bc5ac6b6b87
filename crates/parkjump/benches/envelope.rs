//! Envelope costs: a million drag flights with their shared slides, and one
//! design search. Figures go in BENCHMARKS.md.

use parkjump::envelope::{run_envelope, Criteria, EnvelopeJump, EnvelopeOptions, Space};
use parkjump::surfaces::{StandardTakeoff, Tabletop};
use parkjump::sweep::Axis;
use parkjump::Conditions;

fn main() {
    divan::main();
}

fn jump() -> EnvelopeJump {
    let geometry = StandardTakeoff {
        approach_pitch_rad: 15f64.to_radians(),
        approach_length_m: 100.0,
        radius_m: 15.0,
        takeoff_angle_rad: 20f64.to_radians(),
        takeoff_length_m: 4.0,
    };
    let table =
        Tabletop { lip_height_m: 1.5, deck_m: 9.1, landing_pitch_rad: 30f64.to_radians(), landing_length_x_m: 80.0 };
    EnvelopeJump::tabletop(&geometry, &table, 12.0, None).unwrap()
}

/// 10 frictions × 10 drag areas × 10 air densities = 1 000 slides, each
/// followed by `pops` × `sideways` drag flights of a rider 0.9 m tall.
fn space(pops: usize, sideways: usize) -> Space {
    let mut s = Space::single(Conditions::default(), 0.9);
    s.conditions.friction = Axis { lo: 0.04, hi: 0.12, count: 10 };
    s.conditions.cda_m2 = Axis { lo: 0.279, hi: 0.836, count: 10 };
    s.conditions.air_density_kg_m3 = Axis { lo: 0.85, hi: 1.2, count: 10 };
    s.pop_m_s = Axis { lo: -2.6, hi: 1.2, count: pops };
    s.lateral_speed_m_s = Axis { lo: 0.0, hi: 2.0, count: sideways };
    s
}

fn run(s: &Space) -> usize {
    run_envelope(&jump(), s, &Criteria::default(), &[], &EnvelopeOptions::default(), &|_| {}).unwrap().passed
}

/// 1 000 slides and 100 000 drag flights.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn envelope_100k_cases(b: divan::Bencher) {
    let s = space(10, 10);
    b.bench(|| run(&s));
}

/// 1 000 slides and 1 000 000 drag flights (the target: about a second on two cores).
#[divan::bench(sample_count = 3, sample_size = 1)]
fn envelope_1m_cases(b: divan::Bencher) {
    let s = space(25, 40);
    b.bench(|| run(&s));
}

/// 1 000 slides alone (one flight each): the cost of the shared slides.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn envelope_1k_slides(b: divan::Bencher) {
    let s = space(1, 1);
    b.bench(|| run(&s));
}
