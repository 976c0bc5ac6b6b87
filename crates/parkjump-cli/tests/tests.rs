//! End-to-end tests of the `parkjump` binary: every command, JSON contract
//! keys, and bad input (clear message, exit code 2, no panic).

use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

fn parkjump(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_parkjump")).args(args).env_remove("RUST_BACKTRACE").output().expect("run parkjump")
}

fn json(args: &[&str]) -> Value {
    let o = parkjump(args);
    assert!(o.status.success(), "{args:?} failed: {}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("valid JSON")
}

/// Asserts a clean failure: exit code 2, a message containing `needle`, no panic.
fn fails(args: &[&str], needle: &str) {
    let o = parkjump(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(err.contains(needle), "{args:?}: expected '{needle}' in: {err}");
    assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
}

fn f(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("key {key} missing or not a number in {v}"))
}

fn temp_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("parkjump-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn approach_straight_slope_matches_closed_form() {
    let v = json(&["approach", "--slope-deg", "15", "--length-m", "100", "--json"]);
    // Closed form v² = (a/η)(1 − e^{−2ηs}) with the Sec. III.B defaults.
    let c = parkjump::Conditions::default();
    let exact = c.straight_slope_speed_sq(15f64.to_radians(), 0.0, 100.0).sqrt();
    assert!((f(&v, "end_speed_m_s") / exact - 1.0).abs() < 1e-6);
    assert!((f(&v, "terminal_speed_m_s") - 25.42).abs() < 0.01);
    assert!((f(&v, "distance_to_80pct_terminal_m") - 152.85).abs() < 0.05);
    assert_eq!(f(&v, "air_density_kg_m3"), 0.9);
    let samples = v["samples"].as_array().unwrap();
    assert!(samples.len() >= 11);
    assert!(samples[0]["speed_m_s"].as_f64().unwrap() == 0.0);
    // Altitude and temperature give Eq. 3's density.
    let v = json(&[
        "approach",
        "--slope-deg",
        "15",
        "--length-m",
        "50",
        "--altitude-m",
        "3000",
        "--temperature-c",
        "-10",
        "--json",
    ]);
    assert!((f(&v, "air_density_kg_m3") - 0.9105).abs() < 1e-3);
}

#[test]
fn approach_table_is_readable() {
    let o = parkjump(&["approach", "--slope-deg", "15", "--length-m", "100"]);
    assert!(o.status.success());
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(s.contains("speed at the end") && s.contains("m/s") && s.contains("terminal speed"));
}

#[test]
fn takeoff_table_ii_and_speeds() {
    for (t, r, h) in [("10", "15", 3.205), ("25", "15", 6.295), ("10", "20", 3.690), ("25", "20", 7.506)] {
        let v = json(&[
            "takeoff",
            "--approach-deg",
            "15",
            "--takeoff-deg",
            t,
            "--radius-m",
            r,
            "--takeoff-length-m",
            "4",
            "--json",
        ]);
        assert!((f(&v, "lip_height_m") - h).abs() < 5e-4);
    }
    let v = json(&[
        "takeoff",
        "--approach-deg",
        "15",
        "--takeoff-deg",
        "20",
        "--radius-m",
        "15",
        "--takeoff-length-m",
        "4",
        "--approach-length-m",
        "100",
        "--json",
    ]);
    let speed = f(&v, "takeoff_speed_m_s");
    // Sec. V.A: a 100 m approach at low friction gives about 15.0 m/s.
    assert!((speed - 15.0).abs() < 0.5, "{speed}");
    let radial = f(&v, "peak_radial_accel_g");
    assert!(f(&v, "peak_normal_accel_g") > radial);
    assert!((f(&v, "straight_takeoff_required_m") - 0.3 * speed).abs() < 1e-9);
    assert_eq!(v["straight_takeoff_ok"], Value::Bool(false));
}

#[test]
fn fly_keys_and_drag_free_closed_form() {
    let v = json(&["fly", "--speed-m-s", "15", "--takeoff-deg", "20", "--json"]);
    for k in ["landing_x_m", "landing_y_m", "impact_speed_m_s", "efh_m", "flight_time_s", "air_height_m"] {
        f(&v, k);
    }
    // Without drag the EFH is Eq. 16 at the landing distance.
    let v = json(&[
        "fly",
        "--speed-m-s",
        "12",
        "--takeoff-deg",
        "20",
        "--lip-height-m",
        "1.5",
        "--deck-m",
        "9.1",
        "--landing-deg",
        "30",
        "--no-drag",
        "--json",
    ]);
    let x = f(&v, "landing_x_m");
    let e16 = parkjump::impact::tabletop_efh_eq16_m(x, 1.5, 9.1, 30f64.to_radians(), 20f64.to_radians());
    assert!((f(&v, "efh_m") - e16).abs() < 1e-9);
    // Zero height and deck: a straight landing slope from the lip.
    let v = json(&[
        "fly",
        "--speed-m-s",
        "10",
        "--takeoff-deg",
        "10",
        "--lip-height-m",
        "0",
        "--deck-m",
        "0",
        "--landing-deg",
        "25",
        "--json",
    ]);
    assert!(f(&v, "landing_x_m") > 0.0);
    // Pop lengthens the jump; a sideways component offsets it.
    let base = json(&["fly", "--speed-m-s", "12", "--takeoff-deg", "20", "--json"]);
    let pop =
        json(&["fly", "--speed-m-s", "12", "--takeoff-deg", "20", "--pop-m-s", "1.2", "--lateral-m-s", "1", "--json"]);
    assert!(f(&pop, "landing_x_m") > f(&base, "landing_x_m"));
    assert!(f(&pop, "lateral_offset_m") > 0.5);
}

#[test]
fn fly_onto_a_measured_landing() {
    // A surveyed 30° landing 1 m below the lip, every 0.5 m, with a header.
    let mut text = String::from("x,y\n");
    for i in 0..=120 {
        let x = i as f64 * 0.5;
        let _ = std::fmt::Write::write_fmt(&mut text, format_args!("{x},{}\n", -1.0 - x * 30f64.to_radians().tan()));
    }
    let p = temp_file("landing.csv", &text);
    let v = json(&[
        "fly",
        "--speed-m-s",
        "12",
        "--takeoff-deg",
        "15",
        "--no-drag",
        "--landing-profile",
        p.to_str().unwrap(),
        "--json",
    ]);
    let t = json(&[
        "fly",
        "--speed-m-s",
        "12",
        "--takeoff-deg",
        "15",
        "--no-drag",
        "--lip-height-m",
        "1",
        "--deck-m",
        "0",
        "--landing-deg",
        "30",
        "--json",
    ]);
    assert!((f(&v, "landing_x_m") - f(&t, "landing_x_m")).abs() < 1e-3);
    assert!((f(&v, "efh_m") - f(&t, "efh_m")).abs() < 1e-3);
}

#[test]
fn reproduce_writes_report_and_figures() {
    let dir = std::env::temp_dir().join(format!("parkjump-repro-{}", std::process::id()));
    let o = parkjump(&["reproduce", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report = std::fs::read_to_string(dir.join("REPORT.md")).unwrap();
    for item in ["Table II", "Eq. 3", "Eq. 6", "Fig. 2"] {
        assert!(report.contains(item), "{item} missing from the report");
    }
    for f in ["table2_lip_height", "eq3_air_density", "eq6_terminal_speed", "fig2_approach_speed"] {
        assert!(dir.join(format!("{f}.csv")).exists() && dir.join(format!("{f}.svg")).exists(), "{f}");
    }
    // Every Table II row agrees.
    assert_eq!(report.lines().filter(|l| l.starts_with("| Table II") && l.contains("| yes |")).count(), 4);
}

#[test]
fn bad_input_is_a_clear_error() {
    fails(&["approach", "--slope-deg", "15", "--length-m", "100", "--mass-kg", "0"], "mass_kg");
    fails(&["approach", "--slope-deg", "15", "--length-m", "100", "--mass-kg", "-5"], "mass_kg");
    fails(&["approach", "--slope-deg", "15", "--length-m", "100", "--friction", "-0.1"], "friction");
    fails(&["approach", "--slope-deg", "15", "--length-m", "100", "--air-density", "0"], "air_density");
    fails(&["approach", "--slope-deg", "15", "--length-m", "100", "--cda-m2", "NaN"], "cda_m2");
    fails(&["approach", "--slope-deg", "15", "--length-m", "100", "--mass-kg", "inf"], "mass_kg");
    fails(&["approach", "--slope-deg", "1", "--length-m", "100", "--friction", "0.1"], "does not start");
    fails(&["approach", "--slope-deg", "15", "--length-m", "-3"], "--length-m");
    fails(&["approach", "--slope-deg", "15"], "--length-m");
    fails(&["approach", "--slope-deg", "15", "--length-m", "10", "--altitude-m", "3000"], "temperature");
    fails(&["takeoff", "--approach-deg", "15", "--takeoff-deg", "20", "--radius-m", "0"], "radius_m");
    fails(&["takeoff", "--approach-deg", "15", "--takeoff-deg", "95", "--radius-m", "10"], "takeoff_deg");
    fails(&["fly", "--speed-m-s", "-1", "--takeoff-deg", "20"], "speed_m_s");
    fails(&["fly", "--speed-m-s", "40", "--takeoff-deg", "20", "--landing-length-m", "5"], "flies past the end");
    fails(&["fly", "--speed-m-s", "15", "--takeoff-deg", "20", "--max-flight-time-s", "0.2"], "0.2 s");
    fails(
        &["fly", "--speed-m-s", "15", "--takeoff-deg", "20", "--landing-profile", "/nonexistent/land.csv"],
        "land.csv",
    );
    let p = temp_file("backwards.csv", "x,y\n0,-1\n1,-1.5\n0.5,-2\n2,-3\n");
    fails(&["fly", "--speed-m-s", "10", "--takeoff-deg", "20", "--landing-profile", p.to_str().unwrap()], "row 4");
    let p = temp_file("text.csv", "x,y\n0,-1\n1,abc\n");
    fails(&["fly", "--speed-m-s", "10", "--takeoff-deg", "20", "--landing-profile", p.to_str().unwrap()], "row 3");
    fails(&["nonsense"], "unrecognized");
}

#[test]
fn help_succeeds() {
    let o = parkjump(&["--help"]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains("approach"));
}
