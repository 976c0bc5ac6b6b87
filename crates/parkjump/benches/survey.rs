//! A 10⁶-point survey: reading it (CSV text, `parkjump-io`), representing it
//! (smoothing spline with the GCV bandwidth, honour-the-points refits,
//! overshoot limiting: `MeasuredProfile::fit`) and analysing it (EFH with its
//! band: `survey_efh_profile`, 9 EFH profiles drag-free, stations every
//! 0.2 m). The landing: a 1.5 m deck easing into 30° over 100 m, one point
//! every 0.1 mm with ±1 cm noise (a terrestrial laser scan's density).

use parkjump::analysis::landing::{survey_efh_profile, LandingOptions};
use parkjump::surfaces::{MeasuredProfile, SmoothingOptions};
use parkjump::Conditions;
use parkjump_io::{parse_text, Layout, Units};

fn main() {
    divan::main();
}

const POINTS: usize = 1_000_000;

fn landing(x: f64) -> f64 {
    let t = 30f64.to_radians().tan();
    let u = (x - 6.0) / 3.0;
    -1.5 - t * 0.5 * (x + 3.0 * u.cosh().ln() - 3.0 * 2f64.cosh().ln())
}

fn csv() -> String {
    let mut s = String::with_capacity(POINTS * 24);
    s.push_str("x_m,y_m\n");
    let mut r: u64 = 0x9E37_79B9_7F4A_7C15;
    for i in 0..POINTS {
        r ^= r << 13;
        r ^= r >> 7;
        r ^= r << 17;
        let noise = 0.01 * ((r >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0);
        let x = 0.5 + 100.0 * i as f64 / POINTS as f64;
        s.push_str(&format!("{x:.5},{:.4}\n", landing(x) + noise));
    }
    s
}

fn points() -> Vec<(f64, f64)> {
    parse_text(&csv(), Layout::Xy, Units::Metres).expect("survey").values
}

#[divan::bench(sample_count = 3)]
fn read_1m_points(b: divan::Bencher) {
    let text = csv();
    b.bench(|| parse_text(divan::black_box(&text), Layout::Xy, Units::Metres).expect("survey").values.len());
}

#[divan::bench(sample_count = 3)]
fn represent_1m_points(b: divan::Bencher) {
    let pts = points();
    b.bench(|| {
        MeasuredProfile::fit(divan::black_box(&pts), &SmoothingOptions::default()).expect("fit").stations_m().len()
    });
}

#[divan::bench(sample_count = 3)]
fn analyse_1m_point_survey(b: divan::Bencher) {
    let survey = MeasuredProfile::fit(&points(), &SmoothingOptions::default()).expect("fit");
    b.bench(|| {
        survey_efh_profile(
            divan::black_box(&survey),
            20f64.to_radians(),
            0.0,
            &Conditions::drag_free(),
            0.6,
            100.4,
            &LandingOptions::default(),
        )
        .expect("profile")
        .stations
        .len()
    });
}

#[divan::bench(sample_count = 3)]
fn read_represent_analyse_1m_points(b: divan::Bencher) {
    let text = csv();
    b.bench(|| {
        let pts = parse_text(divan::black_box(&text), Layout::Xy, Units::Metres).expect("survey").values;
        let survey = MeasuredProfile::fit(&pts, &SmoothingOptions::default()).expect("fit");
        survey_efh_profile(
            &survey,
            20f64.to_radians(),
            0.0,
            &Conditions::drag_free(),
            0.6,
            100.4,
            &LandingOptions::default(),
        )
        .expect("profile")
        .stations
        .len()
    });
}
