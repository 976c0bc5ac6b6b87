//! EFH profile of a 45 m tabletop landing (H = 1.5 m, D = 9.1 m, θL = 30°,
//! θT = 20°), stations every 0.2 m from 0.2 m to 45 m, with the paper's
//! Sec. III.B drag and drag-free. 225 stations.

use parkjump::analysis::landing::{efh_profile, LandingOptions};
use parkjump::surfaces::{Piecewise, Tabletop};
use parkjump::Conditions;

fn main() {
    divan::main();
}

fn surface() -> Piecewise {
    Tabletop { lip_height_m: 1.5, deck_m: 9.1, landing_pitch_rad: 30f64.to_radians(), landing_length_x_m: 35.9 }
        .profile()
        .expect("valid tabletop")
}

fn run(c: &Conditions, p: &Piecewise) -> usize {
    run_with(c, p, &LandingOptions::default())
}

fn run_with(c: &Conditions, p: &Piecewise, o: &LandingOptions) -> usize {
    let prof = efh_profile(p, 20f64.to_radians(), 0.0, c, 0.2, 45.0, o).expect("profile");
    prof.flights
}

#[divan::bench]
fn tabletop_45m_drag(b: divan::Bencher) {
    let (p, c) = (surface(), Conditions::default());
    b.bench(|| run(divan::black_box(&c), &p));
}

#[divan::bench]
fn tabletop_45m_drag_free(b: divan::Bencher) {
    let (p, c) = (surface(), Conditions::drag_free());
    b.bench(|| run(divan::black_box(&c), &p));
}

/// With drag, every station a flight within `landing_tol_m` (no linearised
/// last step): the cost of `correction_window_m = 0`.
#[divan::bench]
fn tabletop_45m_drag_exact(b: divan::Bencher) {
    let (p, c) = (surface(), Conditions::default());
    let o = LandingOptions { correction_window_m: 0.0, ..LandingOptions::default() };
    b.bench(|| run_with(divan::black_box(&c), &p, &o));
}
