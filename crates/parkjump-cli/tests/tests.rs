//! End-to-end tests of the `parkjump` binary: every command, JSON contract
//! keys, and bad input (clear message, exit code 2, no panic).

use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

mod outputs;
mod serve;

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
    for field in ["landing_transition_max_normal_g", "design_speed_override_m_s", "max_x_m"] {
        assert!(!err.contains(field), "{args:?}: a library field name reached the user: {err}");
    }
}

fn f(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("key {key} missing or not a number in {v}"))
}

/// A CSV written by parkjump without its `#` header (which must be there).
fn csv_body(path: &std::path::Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.starts_with("# parkjump "), "no provenance header in {}", path.display());
    text.lines().filter(|l| !l.starts_with('#')).map(|l| format!("{l}\n")).collect()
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
    for item in [
        "Table II",
        "Eq. 3",
        "Eq. 6",
        "Fig. 2",
        "Fig. 3(a)",
        "Fig. 4(b)",
        "Fig. 5",
        "Fig. 6(a)",
        "Sec. IV",
        "Fig. 8",
        "Fig. 9",
    ] {
        assert!(report.contains(item), "{item} missing from the report");
    }
    for f in [
        "table2_lip_height",
        "eq3_air_density",
        "eq6_terminal_speed",
        "fig2_approach_speed",
        "fig3a_tabletop_efh",
        "fig4b_tabletop_efh",
        "sec4_inversion",
        "fig9_pop_efh",
    ] {
        assert!(dir.join(format!("{f}.csv")).exists() && dir.join(format!("{f}.svg")).exists(), "{f}");
    }
    // Every disagreement carries an explanation.
    for line in report.lines().filter(|l| l.contains("| no |")) {
        assert!(line.trim_end_matches('|').rsplit('|').next().unwrap().trim().len() > 20, "unexplained: {line}");
    }
    // Every Table II row agrees.
    assert_eq!(report.lines().filter(|l| l.starts_with("| Table II") && l.contains("| yes |")).count(), 4);
}

#[test]
fn bad_input_is_a_clear_error() {
    fails(
        &["approach", "--slope-deg", "15", "--length-m", "100", "--mass-kg", "0"],
        "'--mass-kg <KG>': the rider mass must be between 10 and 300 kg",
    );
    fails(&["approach", "--slope-deg", "15", "--length-m", "100", "--mass-kg", "-5"], "--mass-kg");
    fails(&["approach", "--slope-deg", "15", "--length-m", "100", "--friction", "-0.1"], "--friction");
    fails(&["approach", "--slope-deg", "15", "--length-m", "100", "--air-density", "0"], "--air-density");
    fails(
        &["approach", "--slope-deg", "15", "--length-m", "100", "--cda-m2", "NaN"],
        "'--cda-m2 <M2>': not a finite number",
    );
    fails(&["approach", "--slope-deg", "15", "--length-m", "100", "--mass-kg", "inf"], "--mass-kg");
    fails(&["approach", "--slope-deg", "1", "--length-m", "100", "--friction", "0.1"], "does not start");
    fails(&["approach", "--slope-deg", "15", "--length-m", "-3"], "--length-m");
    fails(&["approach", "--slope-deg", "15"], "--length-m");
    fails(&["approach", "--slope-deg", "15", "--length-m", "10", "--altitude-m", "3000"], "temperature");
    fails(&["takeoff", "--approach-deg", "15", "--takeoff-deg", "20", "--radius-m", "0"], "--radius-m");
    fails(&["takeoff", "--approach-deg", "15", "--takeoff-deg", "95", "--radius-m", "10"], "--takeoff-deg");
    fails(&["fly", "--speed-m-s", "-1", "--takeoff-deg", "20"], "--speed-m-s");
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

/// A surveyed tabletop in the published convention (lip at the origin): ramp
/// at 20°, a vertical face, a 6.1 m deck, a 30° landing, points every 0.1 m.
fn tabletop_survey(header: &str, scale: f64) -> String {
    let mut s = String::from(header);
    let mut push = |x: f64, y: f64| s.push_str(&format!("{},{}\n", x * scale, y * scale));
    for i in 0..=30 {
        let x = -3.0 + 0.1 * i as f64;
        push(x, x * 20f64.to_radians().tan());
    }
    for i in 0..=61 {
        push(0.1 * i as f64, -1.5);
    }
    for i in 1..=300 {
        let x = 6.1 + 0.1 * i as f64;
        push(x, -1.5 - (x - 6.1) * 30f64.to_radians().tan());
    }
    s
}

#[test]
fn analyze_a_surveyed_tabletop() {
    let p = temp_file("tt.csv", &tabletop_survey("x_m,y_m\n", 1.0));
    let v = json(&["analyze", p.to_str().unwrap(), "--takeoff-deg", "20", "--no-drag", "--spacing-m", "0.5", "--json"]);
    let st = v["stations"].as_array().unwrap();
    assert!(st.len() > 60);
    for s in st {
        for k in ["x_m", "y_m", "takeoff_speed_m_s", "impact_speed_m_s", "efh_m"] {
            assert!(s.get(k).is_some(), "{k} missing");
        }
    }
    // Far from the knuckle the smoothed survey gives Eq. 16 (the smoothing rounds
    // the knuckle over ±2.5 m; well past it the surface is the exact line).
    let s = st.iter().find(|s| s.x_m_is(20.0)).unwrap();
    let e16 = parkjump::impact::tabletop_efh_eq16_m(20.0, 1.5, 6.1, 30f64.to_radians(), 20f64.to_radians());
    assert!((s["efh_m"].as_f64().unwrap() - e16).abs() < 0.01, "{} vs {e16}", s["efh_m"]);
    assert!(!v["soft_zones"].as_array().unwrap().is_empty());
    // The surveyed 3 m of straight ramp: no inverting curvature, 3 m / cos 20° of straight takeoff.
    let inv = &v["inversion"];
    assert!((inv["straight_length_m"].as_f64().unwrap() - 3.0 / 20f64.to_radians().cos()).abs() < 0.1, "{inv}");
    assert!(inv["rotation_deg"].as_f64().unwrap() < 2.0);
    assert_eq!(inv["risk"], "ok");
    // The same survey in feet gives the same answer.
    let pf = temp_file("tt_ft.csv", &tabletop_survey("", 1.0 / 0.3048));
    let w = json(&[
        "analyze",
        pf.to_str().unwrap(),
        "--takeoff-deg",
        "20",
        "--no-drag",
        "--spacing-m",
        "0.5",
        "--units",
        "ft",
        "--json",
    ]);
    let sf = w["stations"].as_array().unwrap().iter().find(|s| s.x_m_is(20.0)).unwrap();
    assert!((sf["efh_m"].as_f64().unwrap() - s["efh_m"].as_f64().unwrap()).abs() < 1e-6);
    // A survey whose lip is not at the origin: --takeoff-x-m/--takeoff-y-m (metres, also for a
    // file in feet) move it there.
    let shifted: String = tabletop_survey("x,y\n", 1.0)
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i == 0 {
                return format!("{l}\n");
            }
            let mut it = l.split(',').map(|v| v.parse::<f64>().unwrap());
            let (x, y) = (it.next().unwrap(), it.next().unwrap());
            format!("{},{}\n", (x + 100.0) / 0.3048, (y + 50.0) / 0.3048)
        })
        .collect();
    let ps = temp_file("tt_shifted_ft.csv", &shifted);
    let w = json(&[
        "analyze",
        ps.to_str().unwrap(),
        "--takeoff-deg",
        "20",
        "--no-drag",
        "--spacing-m",
        "0.5",
        "--units",
        "ft",
        "--takeoff-x-m",
        "100",
        "--takeoff-y-m",
        "50",
        "--json",
    ]);
    let sw = w["stations"].as_array().unwrap().iter().find(|s| s.x_m_is(20.0)).unwrap();
    assert!((sw["efh_m"].as_f64().unwrap() - s["efh_m"].as_f64().unwrap()).abs() < 1e-6);
    // CSV and SVG outputs.
    let dir = std::env::temp_dir().join(format!("parkjump-tests-{}", std::process::id()));
    let (csv, svg) = (dir.join("an.csv"), dir.join("an.svg"));
    let o = parkjump(&[
        "analyze",
        p.to_str().unwrap(),
        "--takeoff-deg",
        "20",
        "--csv",
        csv.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(csv_body(&csv).starts_with("x_m,y_m,takeoff_speed_m_s"));
    let svg = std::fs::read_to_string(&svg).unwrap();
    assert!(svg.contains("criterion") && svg.contains("x from the lip (m)") && svg.contains("survey points"));
}

trait XIs {
    fn x_m_is(&self, x: f64) -> bool;
}
impl XIs for Value {
    fn x_m_is(&self, x: f64) -> bool {
        (self["x_m"].as_f64().unwrap_or(f64::NAN) - x).abs() < 1e-6
    }
}

#[test]
fn analyze_summarises_a_fine_survey_without_zero_lengths() {
    // A point every 0.4 mm over 3 m of a straight 31° landing.
    let mut text = String::from("x,y\n");
    for i in 0..=7500 {
        let x = f64::from(i) * 0.0004;
        text += &format!("{x:.4},{:.5}\n", -0.6 * x);
    }
    let path = temp_file("fine-survey.csv", &text);
    let o = parkjump(&["analyze", path.to_str().unwrap(), "--takeoff-deg", "20"]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let survey = out.lines().find(|l| l.trim_start().starts_with("survey ")).expect("a survey line");
    assert!(survey.contains("median spacing 0.000400 m, largest gap 0.000400 m"), "{survey}");
    assert!(!survey.contains(" 0.00 m"), "{survey}");
    // The gap's ends are 0.4 mm apart, so they print differently.
    let ends = survey.split("(x = ").nth(1).unwrap().trim_end_matches(" m)");
    let (a, b) = ends.split_once(" … ").unwrap();
    assert_ne!(a, b, "{survey}");
    let bandwidth = out.lines().find(|l| l.contains("bandwidth")).unwrap();
    assert!(!bandwidth.contains("bandwidth 0.00 m"), "{bandwidth}");
    // A survey at 10 cm keeps its two decimals.
    let coarse = parkjump(&["analyze", &example("survey-tabletop.csv"), "--takeoff-deg", "20"]);
    assert!(String::from_utf8_lossy(&coarse.stdout).contains("median spacing 0.10 m"));
}

#[test]
fn analyze_inclinometer_and_messy_files() {
    // Distance along the surface and angle: the first reading is the lip (20°),
    // then a 30° landing, with a BOM, CRLF line ends, a repeated row and a trailing blank line.
    let mut text = String::from("\u{feff}distance,angle\r\n0,20\r\n");
    for i in 1..=200 {
        text.push_str(&format!("{},{}\r\n", 1.0 + 0.2 * i as f64, -30.0));
        if i == 50 {
            text.push_str(&format!("{},{}\r\n", 1.0 + 0.2 * i as f64, -30.0));
        }
    }
    text.push_str("\r\n");
    let p = temp_file("incl.csv", &text);
    let v = json(&["analyze", p.to_str().unwrap(), "--format", "distance-angle", "--no-drag", "--json"]);
    assert!((v["takeoff_deg"].as_f64().unwrap() - 20.0).abs() < 1e-9, "takeoff angle from the first reading");
    assert!(!v["stations"].as_array().unwrap().is_empty());
    // Rows that cannot be read are named.
    let bad = temp_file("bad.csv", "x,y\n0,0\n1,-1\n2,oops\n");
    fails(&["analyze", bad.to_str().unwrap(), "--takeoff-deg", "20"], "row 4");
    let back = temp_file("back.csv", "x,y\n0,0\n1,-1\n2,-2\n1.5,-3\n3,-4\n");
    fails(&["analyze", back.to_str().unwrap(), "--takeoff-deg", "20"], "row 5");
    fails(&["analyze", "/no/such/file.csv", "--takeoff-deg", "20"], "file.csv");
    fails(&["analyze", p.to_str().unwrap()], "takeoff");
}

/// A bad inclinometer reading is named by its own row in every command that
/// reads distance-angle surveys: the lip's reading was checked as the second
/// row's (it is replaced by it for the landing's shape) and, when it is the
/// takeoff angle, as a --takeoff-deg nobody typed (found by a tester).
#[test]
fn a_bad_inclinometer_reading_is_named_by_its_row() {
    let survey = |bad_row: usize, bad: &str| {
        let rows = ["0,20", "3,-15", "6,-18", "9,-20", "12,-25"];
        let mut text = String::from("d,a\n");
        for (i, r) in rows.iter().enumerate() {
            let line = if i + 1 == bad_row { format!("{},{bad}", 3 * i) } else { (*r).to_string() };
            text.push_str(&line);
            text.push('\n');
        }
        temp_file(&format!("bad-reading-{bad_row}-{bad}.csv"), &text)
    };
    for row in [1, 2, 3] {
        let p = survey(row, "-95");
        let p = p.to_str().unwrap();
        let needle = format!("data row {row} (row {} of the file): angle = -95° is out of range", row + 1);
        let da = ["--format", "distance-angle"];
        for args in [
            vec!["analyze", p],
            vec!["envelope", "profile", p, "--speeds-m-s", "10", "--quiet"],
            vec!["fly", "--speed-m-s", "10", "--takeoff-deg", "20", "--landing-profile", p],
            vec![
                "inversion",
                "--profile",
                p,
                "--takeoff-speed-m-s",
                "10",
                "--landing-deg",
                "30",
                "--jump-distance-m",
                "10",
            ],
        ] {
            let args = [args, da.to_vec()].concat();
            fails(&args, &needle);
            fails(&args, "strictly between -89° and 89°");
            let o = parkjump(&args);
            assert!(!String::from_utf8_lossy(&o.stderr).contains("--takeoff-deg"), "{args:?}");
        }
    }
    // A lip reading within the survey's ±89° but too steep for a takeoff:
    // refused by `analyze` and `envelope profile` (which ran, every case
    // failing) as the file's, not as --takeoff-deg.
    let p = survey(1, "-85");
    let p = p.to_str().unwrap();
    for args in [
        vec!["analyze", p, "--format", "distance-angle"],
        vec!["envelope", "profile", p, "--speeds-m-s", "10", "--format", "distance-angle", "--quiet"],
    ] {
        fails(&args, "data row 1 (row 2 of the file), the lip: angle = -85° is out of range");
        fails(&args, "between -80° and 80°");
        assert!(!String::from_utf8_lossy(&parkjump(&args).stderr).contains("--takeoff-deg"), "{args:?}");
    }
    // With --takeoff-deg given, the lip's reading is only the ramp's: accepted.
    json(&["analyze", p, "--format", "distance-angle", "--takeoff-deg", "20", "--json"]);
}

#[test]
fn tabletop_contract_keys_and_paper_numbers() {
    let v = json(&[
        "tabletop",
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
    for k in ["knuckle_efh_deck_m", "knuckle_efh_landing_m", "soft_landing_end_x_m", "soft_landing_length_m"] {
        f(&v, k);
    }
    assert!(v["stations"].as_array().unwrap().len() > 100);
    // Fig. 4b, D = 9.1: the soft region ends at ≈ 19 m (Eq. 16: 19.43 m).
    assert!((f(&v, "soft_landing_end_x_m") - 19.43).abs() < 0.01);
    assert!(
        (f(&v, "knuckle_efh_deck_m") - parkjump::impact::tabletop_efh_eq16_deck_m(9.1, 1.5, 20f64.to_radians())).abs()
            < 1e-9
    );
    // With the approach flags: the Sec. III.B study.
    let v = json(&[
        "tabletop",
        "--takeoff-deg",
        "20",
        "--lip-height-m",
        "1.5",
        "--deck-m",
        "9.1",
        "--landing-deg",
        "30",
        "--landing-length-m",
        "60",
        "--approach-deg",
        "15",
        "--radius-m",
        "15",
        "--takeoff-length-m",
        "4",
        "--json",
    ]);
    let clear = f(&v, "approach_to_clear_knuckle_m"); // highest friction
    let radial = f(&v, "approach_radial_2g_m"); // lowest friction
    assert!((radial - 90.0).abs() < 3.0, "Fig. 6a: 2 g at about 90 m, got {radial}");
    assert!((clear - 95.0).abs() < 5.0, "Fig. 6b: about 95 m at μ = 0.12, got {clear}");
    assert_eq!(v["dilemma"], Value::Bool(true));
    assert!(v["acceptable_approach_m"].as_array().unwrap().is_empty());
    // Sweeps.
    let o = parkjump(&["tabletop", "--takeoff-deg", "20", "--sweep", "lip-height", "--values", "1,1.5,2", "--no-drag"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    fails(&["tabletop", "--takeoff-deg", "20", "--deck-m", "-1"], "--deck-m");
    fails(&["tabletop", "--takeoff-deg", "20", "--spacing-m", "0"], "--spacing-m");
}

#[test]
fn inversion_from_radius_and_from_a_survey() {
    // Sec. IV: R = 8.1 m, 7.2 m/s; with θT = θL = 31.5° and x_L = 7.59 m, φ ≈ 63°, Φ ≈ 126°.
    let v = json(&[
        "inversion",
        "--takeoff-speed-m-s",
        "7.2",
        "--radius-m",
        "8.1",
        "--takeoff-deg",
        "31.5",
        "--landing-deg",
        "31.5",
        "--jump-distance-m",
        "7.59",
        "--json",
    ]);
    assert!((f(&v, "rotation_deg") - 63.0).abs() < 0.5);
    assert!((f(&v, "total_backward_angle_deg") - 126.0).abs() < 0.5);
    assert_eq!(v["risk"], "danger");
    // A survey of a ramp curved with R = 8.1 m over its last 3 m, ending at 20° at the lip.
    let mut text = String::from("x,y\n");
    let (r, a1) = (8.1f64, 20f64.to_radians());
    for i in 0..=30 {
        let a = a1 - 0.1 * (30 - i) as f64 / r; // arc length 0.1 m per point
        let (x, y) = (r * (a.sin() - a1.sin()), -r * (a.cos() - a1.cos()));
        text.push_str(&format!("{x},{y}\n"));
    }
    let p = temp_file("ramp.csv", &text);
    let v = json(&[
        "inversion",
        "--takeoff-speed-m-s",
        "7.2",
        "--profile",
        p.to_str().unwrap(),
        "--landing-deg",
        "30",
        "--jump-distance-m",
        "7",
        "--smoothing-m",
        "1",
        "--json",
    ]);
    assert!((f(&v, "takeoff_radius_m") - 8.1).abs() < 0.2, "{}", v["takeoff_radius_m"]);
    fails(
        &[
            "inversion",
            "--takeoff-speed-m-s",
            "0",
            "--radius-m",
            "8",
            "--takeoff-deg",
            "20",
            "--landing-deg",
            "30",
            "--jump-distance-m",
            "7",
        ],
        "speed",
    );
    fails(
        &[
            "inversion",
            "--takeoff-speed-m-s",
            "7",
            "--radius-m",
            "-8",
            "--takeoff-deg",
            "20",
            "--landing-deg",
            "30",
            "--jump-distance-m",
            "7",
        ],
        "radius",
    );
}

#[test]
fn design_contract_keys_build_sheet_and_spec_file() {
    let args = [
        "design",
        "--slope-deg",
        "15",
        "--approach-length-m",
        "40",
        "--takeoff-deg",
        "25",
        "--efh-m",
        "0.5",
        "--radius-m",
        "15",
        "--json",
    ];
    let v = json(&args);
    for k in [
        "design_speed_m_s",
        "jump_length_m",
        "lip_height_m",
        "flight_time_s",
        "air_height_m",
        "snow_area_m2",
        "snow_volume_m3",
    ] {
        assert!(f(&v, k) > 0.0, "{k}");
    }
    let sheet = v["build_sheet"].as_array().unwrap();
    assert!(sheet.len() > 10);
    for r in sheet {
        let (g, s, d) = (
            r["ground_y_m"].as_f64().unwrap(),
            r["surface_y_m"].as_f64().unwrap(),
            r["snow_depth_m"].as_f64().unwrap(),
        );
        assert!((s - g - d).abs() < 1e-9 && d > -1e-9, "{r}");
        r["x_m"].as_f64().unwrap();
    }
    // Landmarks are stations of their own, named.
    for part in ["transition", "takeoff", "lip", "constant_efh_landing", "bucket", "run_out"] {
        assert!(sheet.iter().any(|r| r["part"] == part), "no {part} in the build sheet");
    }
    // Stations every metre (or closer, at landmarks).
    let x: Vec<f64> = sheet.iter().map(|r| r["x_m"].as_f64().unwrap()).collect();
    assert!(x.windows(2).all(|w| w[1] - w[0] <= 1.0 + 1e-9));
    // The lip is Table II's height above the parent slope (θA 15°, R 15 m, θT 25°) plus the
    // takeoff length's rise beyond 4 m: check against the library's standard geometry.
    let geo = parkjump::surfaces::StandardTakeoff {
        approach_pitch_rad: 15f64.to_radians(),
        approach_length_m: 40.0,
        radius_m: 15.0,
        takeoff_angle_rad: 25f64.to_radians(),
        takeoff_length_m: f(&v, "takeoff_length_m"),
    };
    assert!((f(&v, "lip_height_m") - geo.lip_height_m()).abs() < 1e-6);
    // The same from a TOML spec file.
    let spec = temp_file(
        "jump.toml",
        "slope_deg = 15\napproach_length_m = 40\ntakeoff_deg = 25\nefh_m = 0.5\nradius_m = 15\n",
    );
    let w = json(&["design", "--spec", spec.to_str().unwrap(), "--json"]);
    assert_eq!(f(&w, "jump_length_m"), f(&v, "jump_length_m"));
    // A flag overrides the file.
    let w = json(&["design", "--spec", spec.to_str().unwrap(), "--efh-m", "0.8", "--json"]);
    assert!((f(&w, "efh_m") - 0.8).abs() < 1e-12);
    // The start given by its height above the lip instead of the approach length.
    let h = json(&[
        "design",
        "--slope-deg",
        "15",
        "--start-height-m",
        &f(&v, "start_height_above_lip_m").to_string(),
        "--takeoff-deg",
        "25",
        "--efh-m",
        "0.5",
        "--radius-m",
        "15",
        "--json",
    ]);
    assert!((f(&h, "approach_length_m") - 40.0).abs() < 1e-3);
    let bad = temp_file("bad.toml", "slope_deg = 15\nslope = 3\n");
    fails(&["design", "--spec", bad.to_str().unwrap()], "slope");
    // Feet: stations every foot, and a build sheet in feet.
    let w = json(&[
        "design",
        "--slope-deg",
        "15",
        "--approach-length-m",
        "40",
        "--takeoff-deg",
        "25",
        "--efh-m",
        "0.5",
        "--units",
        "ft",
        "--json",
    ]);
    let ft = w["build_sheet_ft"].as_array().unwrap();
    assert!((ft[1]["x_ft"].as_f64().unwrap() - ft[0]["x_ft"].as_f64().unwrap() - 1.0).abs() < 1e-6);
    // Files.
    let dir = std::env::temp_dir().join(format!("parkjump-tests-{}", std::process::id()));
    let (csv, svg) = (dir.join("jump.csv"), dir.join("jump.svg"));
    let o = parkjump(&["design", "--csv", csv.to_str().unwrap(), "--svg", svg.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(csv_body(&csv).starts_with("x_m,ground_y_m,surface_y_m,snow_depth_m"));
    assert!(std::fs::read_to_string(&svg).unwrap().contains("parent ground"));
}

#[test]
fn design_round_trip_through_analyze() {
    // Design, export the landing as a survey, analyse it drag-free: EFH = h.
    let dir = std::env::temp_dir().join(format!("parkjump-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let v = json(&[
        "efh-surface",
        "--takeoff-deg",
        "25",
        "--efh-m",
        "1.0",
        "--end-x-m",
        "40",
        "--end-y-m",
        "-10",
        "--no-drag",
        "--spacing-m",
        "0.1",
        "--json",
    ]);
    let pts = v["points"].as_array().unwrap();
    let mut text = String::from("x,y\n");
    for p in pts {
        text.push_str(&format!("{},{}\n", p["x_m"].as_f64().unwrap(), p["y_m"].as_f64().unwrap()));
    }
    let file = temp_file("efh_surface.csv", &text);
    let a = json(&[
        "analyze",
        file.to_str().unwrap(),
        "--takeoff-deg",
        "25",
        "--no-drag",
        "--spacing-m",
        "1",
        "--smoothing-m",
        "0.5",
        "--json",
    ]);
    let st = a["stations"].as_array().unwrap();
    let mut checked = 0;
    for s in st.iter().filter(|s| {
        let x = s["x_m"].as_f64().unwrap();
        (5.0..=37.0).contains(&x)
    }) {
        // A survey every 0.1 m smoothed over ±0.5 m reproduces the slope to ~1e-4, so EFH to ~1e-3 m.
        let e = s["efh_m"].as_f64().unwrap();
        assert!((e - 1.0).abs() < 5e-3, "EFH {e} at x = {}", s["x_m"]);
        checked += 1;
    }
    assert!(checked > 25);
}

#[test]
fn efh_surface_and_compare() {
    let v = json(&[
        "efh-surface",
        "--takeoff-deg",
        "25",
        "--efh-m",
        "1.0",
        "--end-x-m",
        "40",
        "--end-y-m",
        "-10",
        "--no-drag",
        "--json",
    ]);
    let pts = v["points"].as_array().unwrap();
    assert!(pts.len() > 50);
    let last = pts.last().unwrap();
    assert!((last["x_m"].as_f64().unwrap() - 40.0).abs() < 1e-9 && (last["y_m"].as_f64().unwrap() + 10.0).abs() < 1e-9);
    fails(
        &["efh-surface", "--takeoff-deg", "25", "--efh-m", "-1", "--end-x-m", "40", "--end-y-m", "-10", "--no-drag"],
        "h",
    );
    fails(
        &["efh-surface", "--takeoff-deg", "25", "--efh-m", "1", "--end-x-m", "40", "--end-y-m", "30", "--no-drag"],
        "ramp",
    );
    let c = json(&[
        "compare",
        "--slope-deg",
        "15",
        "--approach-length-m",
        "100",
        "--takeoff-deg",
        "13",
        "--efh-m",
        "1",
        "--design-speed-m-s",
        "15",
        "--takeoff-length-m",
        "4",
        "--radius-m",
        "15",
        "--buildable-line",
        "--json",
    ]);
    // Fig. 11: the tabletop landing pitch that meets the design path at the ground is 27.6°.
    assert!((f(&c, "tabletop_landing_deg") - 27.6).abs() < 0.1);
    assert!(f(&c, "tabletop_snow_area_m2") > 0.0 && f(&c, "constant_snow_area_m2") > 0.0);
}

#[test]
fn compare_says_which_limits_it_sized_the_shared_takeoff_to() {
    // compare has no --radial-limit-g or --straight-takeoff-s: what it did not
    // get by a flag it sizes to the USTPC 2 g and 0.3 s, and says so.
    fails(&["compare", "--radial-limit-g", "1.5"], "--radial-limit-g");
    fails(&["compare", "--straight-takeoff-s", "0.45"], "--straight-takeoff-s");
    let c = json(&["compare", "--json"]);
    assert_eq!(c["sized_to"]["radial_limit_g"].as_f64(), Some(2.0), "{}", c["sized_to"]);
    assert_eq!(c["sized_to"]["straight_takeoff_s"].as_f64(), Some(0.3), "{}", c["sized_to"]);
    let v = f(&c, "design_speed_m_s");
    assert!((f(&c, "takeoff_length_m") - 0.3 * v).abs() < 1e-6, "{}", c["takeoff_length_m"]);
    // The transition and takeoff `design` sizes to the USTPC limits (its defaults), and
    // not those of other limits.
    let d = json(&["design", "--json"]);
    for k in ["design_speed_m_s", "transition_radius_m", "takeoff_length_m"] {
        assert!((f(&d, k) - f(&c, k)).abs() < 1e-9, "{k}: {} vs {}", d[k], c[k]);
    }
    let other = json(&["design", "--radial-limit-g", "1.5", "--straight-takeoff-s", "0.45", "--json"]);
    assert!(f(&other, "transition_radius_m") > f(&c, "transition_radius_m") + 1.0);
    assert!(f(&other, "takeoff_length_m") > f(&c, "takeoff_length_m") + 1.0);
    // Given by flags, nothing is sized to a limit.
    let given = json(&["compare", "--radius-m", "20", "--takeoff-length-m", "5", "--json"]);
    assert!(given["sized_to"]["radial_limit_g"].is_null() && given["sized_to"]["straight_takeoff_s"].is_null());
    assert_eq!((f(&given, "transition_radius_m"), f(&given, "takeoff_length_m")), (20.0, 5.0));
    // The table states the limits used, and the flag for another.
    let o = parkjump(&["compare"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success());
    assert!(text.contains("sized to 2 g peak radial acceleration at the design speed (USTPC"), "{text}");
    assert!(text.contains("sized to 0.3 s at the design speed (USTPC"), "{text}");
    assert!(text.contains("give --takeoff-length-m for another"), "{text}");
    let o = parkjump(&["compare", "--radius-m", "20"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("radius 20.00 m (--radius-m)") && !text.contains("2 g peak"), "{text}");
}

#[test]
fn design_bad_input_fails_fast_with_the_value() {
    fails(&["design", "--slope-deg", "15", "--approach-length-m", "40", "--takeoff-deg", "-20"], "takeoff");
    // A 5 m approach reaches a lip with a self-consistent short takeoff (issue 8.6),
    // only 0.89 m high; the rider stops where even no ramp is too much.
    fails(
        &["design", "--slope-deg", "15", "--approach-length-m", "5", "--takeoff-deg", "25"],
        "too large for the slope",
    );
    fails(&["design", "--slope-deg", "5", "--approach-length-m", "5", "--friction-range", "0.08,0.12"], "stops");
    fails(&["design", "--efh-m", "0"], "--efh-m");
    fails(&["design", "--efh-m", "4.9", "--approach-length-m", "40", "--takeoff-deg", "10"], "too large for the slope");
    fails(&["design", "--space-x-m", "3"], "x limit of 3 m");
    fails(&["design", "--space-x-m", "3"], "(the input to change: --space-x-m)");
    // The library's spec fields never reach the user: the flag does (issue 8).
    fails(&["design", "--slope-deg", "30", "--bucket-max-g", "1.3"], "(the input to change: --bucket-max-g)");
    fails(&["design", "--friction-range", "0.1"], "friction-range");
    fails(&["design", "--slope-deg", "NaN"], "--slope-deg");
}

/// "The inputs to change" names only flags of the subcommand that ran: not
/// `envelope tabletop`'s --approach-deg for `envelope design` (found by a tester).
#[test]
fn inputs_to_change_are_the_running_subcommands_flags() {
    let o = parkjump(&["envelope", "design", "--quiet", "--slope-deg", "0.5"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("(the inputs to change: --friction, --friction-range, --slope-deg)"), "{err}");
    assert!(!err.contains("--approach-deg"), "{err}");
    fails(&["design", "--slope-deg", "0.5"], "(the inputs to change: --friction, --friction-range, --slope-deg)");
}

#[test]
fn analyze_an_xlsx_survey_and_design_on_a_terrain_file() {
    // The surveyed tabletop as a spreadsheet (first sheet, header row).
    let dir = std::env::temp_dir().join(format!("parkjump-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("survey.xlsx");
    let mut book = rust_xlsxwriter::Workbook::new();
    let sheet = book.add_worksheet();
    sheet.write_string(0, 0, "x (m)").unwrap();
    sheet.write_string(0, 1, "y (m)").unwrap();
    for (i, line) in tabletop_survey("", 1.0).lines().enumerate() {
        let mut it = line.split(',').map(|v| v.parse::<f64>().unwrap());
        sheet.write_number(i as u32 + 1, 0, it.next().unwrap()).unwrap();
        sheet.write_number(i as u32 + 1, 1, it.next().unwrap()).unwrap();
    }
    book.save(&path).unwrap();
    let x =
        json(&["analyze", path.to_str().unwrap(), "--takeoff-deg", "20", "--no-drag", "--spacing-m", "0.5", "--json"]);
    let csv = temp_file("same.csv", &tabletop_survey("x,y\n", 1.0));
    let c =
        json(&["analyze", csv.to_str().unwrap(), "--takeoff-deg", "20", "--no-drag", "--spacing-m", "0.5", "--json"]);
    assert_eq!(x["stations"], c["stations"], "xlsx and csv of the same survey agree");
    // A design on a measured terrain (the 15° line, every metre) equals the design on the slope.
    let mut t = String::from("x,y\n");
    for i in 0..=300 {
        t.push_str(&format!("{i},{}\n", -(i as f64) * 15f64.to_radians().tan()));
    }
    let terrain = temp_file("terrain.csv", &t);
    let a = json(&["design", "--terrain", terrain.to_str().unwrap(), "--json"]);
    let b = json(&["design", "--slope-deg", "15", "--json"]);
    assert!((f(&a, "jump_length_m") - f(&b, "jump_length_m")).abs() < 1e-3);
    assert!((f(&a, "snow_area_m2") / f(&b, "snow_area_m2") - 1.0).abs() < 1e-3);
}

#[test]
fn sweep_flights_and_whole_jumps() {
    let v = json(&[
        "sweep",
        "--takeoff-deg",
        "20",
        "--speeds-m-s",
        "8:16:5",
        "--pops-m-s",
        "-1:1:3",
        "--cdas-m2",
        "0.279:0.836:2",
        "--json",
    ]);
    let s = &v["summary"];
    assert_eq!(s["cases"], 30);
    assert_eq!(v["cases"].as_array().unwrap().len(), 30);
    // Drag-free, one speed: the sweep's EFH is Eq. 16 at its landing.
    let v = json(&["sweep", "--takeoff-deg", "20", "--speeds-m-s", "12", "--no-drag", "--json"]);
    let c = &v["cases"][0];
    let e16 = parkjump::impact::tabletop_efh_eq16_m(
        c["landing_x_m"].as_f64().unwrap(),
        1.5,
        9.1,
        30f64.to_radians(),
        20f64.to_radians(),
    );
    assert!((c["efh_m"].as_f64().unwrap() - e16).abs() < 1e-9);
    // Whole jump: speeds from slides over the friction range; Sec. V.A: ≈15.2 m/s at μ 0.04.
    let v = json(&[
        "sweep",
        "--takeoff-deg",
        "20",
        "--approach-deg",
        "15",
        "--approach-length-m",
        "100",
        "--radius-m",
        "15",
        "--frictions",
        "0.04:0.12:3",
        "--landing-length-m",
        "80",
        "--json",
    ]);
    let speeds: Vec<f64> =
        v["cases"].as_array().unwrap().iter().map(|c| c["takeoff_speed_m_s"].as_f64().unwrap()).collect();
    assert!((speeds[0] - 15.19).abs() < 0.05 && speeds[2] < speeds[0], "{speeds:?}");
    fails(&["sweep", "--takeoff-deg", "20", "--speeds-m-s", "8:16"], "LO:HI:N");
    fails(&["sweep", "--takeoff-deg", "20", "--speeds-m-s", "8:16:0"], "--speeds-m-s");
    // One value between two different ends ran the first alone, without a word.
    fails(&["sweep", "--takeoff-deg", "20", "--speeds-m-s", "5:10:1"], "--speeds-m-s: '5:10:1' asks for 1 value");
    let one = json(&["sweep", "--takeoff-deg", "20", "--speeds-m-s", "5:5:1", "--json"]);
    assert_eq!(one["cases"].as_array().map(Vec::len), Some(1), "{one}");
    fails(&["sweep", "--takeoff-deg", "20", "--speeds-m-s", "10", "--masses-kg", "70:-1:3"], "--masses-kg");
}

// ---- The common envelope, warnings as data, safe files (issue 8) ----

/// A fresh empty directory for one test.
fn fresh_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("parkjump-tests-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

const SURVEY: &str =
    "x,y\n0,-1.5\n1,-1.55\n2,-1.6\n3,-1.65\n4,-1.7\n5,-1.75\n6,-1.8\n7,-2.3\n8,-2.9\n9,-3.5\n10,-4.1\n\
                      11,-4.7\n12,-5.3\n13,-5.9\n14,-6.5\n15,-7.1\n16,-7.7\n17,-8.3\n18,-8.9\n19,-9.5\n20,-10.1\n";

#[test]
fn every_json_has_version_inputs_and_warnings() {
    let d = fresh_dir("envelope");
    let survey = d.join("survey.csv");
    std::fs::write(&survey, SURVEY).unwrap();
    let s = survey.to_str().unwrap();
    let runs: Vec<Vec<&str>> = vec![
        vec!["approach", "--slope-deg", "15", "--length-m", "50"],
        vec!["takeoff", "--approach-deg", "15", "--takeoff-deg", "20", "--radius-m", "15"],
        vec!["fly", "--speed-m-s", "12", "--takeoff-deg", "20"],
        vec!["analyze", s, "--takeoff-deg", "20", "--no-drag"],
        vec!["tabletop", "--takeoff-deg", "20", "--no-drag"],
        vec!["tabletop", "--takeoff-deg", "20", "--no-drag", "--sweep", "deck", "--values", "5,9"],
        vec![
            "inversion",
            "--takeoff-speed-m-s",
            "12",
            "--takeoff-deg",
            "20",
            "--landing-deg",
            "30",
            "--jump-distance-m",
            "10",
        ],
        vec!["design", "--no-drag"],
        vec!["compare", "--no-drag", "--design-speed-m-s", "15"],
        vec!["efh-surface", "--takeoff-deg", "20", "--efh-m", "1", "--end-x-m", "20", "--end-y-m", "-8", "--no-drag"],
        vec!["sweep", "--takeoff-deg", "20", "--speeds-m-s", "10:14:3", "--no-drag"],
    ];
    for mut args in runs {
        if !args.contains(&"--no-drag") {
            args.push("--no-drag");
        }
        args.push("--json");
        let v = json(&args);
        assert_eq!(v["parkjump_version"], env!("CARGO_PKG_VERSION"), "{args:?}");
        assert_eq!(v["command"], args[0], "{args:?}");
        assert!(v["warnings"].is_array(), "{args:?}: no warnings list");
        let inputs = v["inputs"].as_object().unwrap_or_else(|| panic!("{args:?}: no inputs"));
        // Every effective rider value, defaults included, and the command's own flags.
        assert_eq!(inputs["conditions"]["mass_kg"], 75.0, "{args:?}");
        assert_eq!(inputs["no_drag"], true, "{args:?}");
        assert!(inputs.contains_key("json"), "{args:?}");
    }
    // The design records its effective spec under the flags' names.
    let v = json(&["design", "--no-drag", "--json"]);
    assert_eq!(v["inputs"]["effective"]["bucket_max_g"], 3.0);
    assert!((v["inputs"]["effective"]["takeoff_deg"].as_f64().unwrap() - 25.0).abs() < 1e-9);
    // Angles read back as given, not as their radian round trip (14.999999999999998).
    assert_eq!(v["inputs"]["slope_deg"], 15.0);
    assert_eq!(v["inputs"]["buildable_deg"], 30.0);
}

/// Issue 8.2: the warnings are one list. For every command, an input that
/// warns: the text output's `WARNING:` lines are exactly the JSON `warnings`
/// list, in order, and the list is not empty (so the case really warns).
#[test]
fn every_commands_text_warnings_are_its_json_warnings() {
    let d = fresh_dir("warnings-everywhere");
    let survey = d.join("survey.csv");
    std::fs::write(&survey, SURVEY).unwrap();
    let s = survey.to_str().unwrap();
    let report = d.join("report.html");
    let runs: Vec<Vec<&str>> = vec![
        vec!["approach", "--slope-deg", "15", "--length-m", "300"],
        vec![
            "takeoff",
            "--approach-deg",
            "15",
            "--takeoff-deg",
            "20",
            "--radius-m",
            "10",
            "--approach-length-m",
            "60",
            "--takeoff-length-m",
            "1",
        ],
        vec!["fly", "--speed-m-s", "20", "--takeoff-deg", "20"],
        vec!["analyze", s, "--takeoff-deg", "20"],
        vec!["tabletop", "--takeoff-deg", "20"],
        vec!["design", "--efh-m", "2"],
        vec!["efh-surface", "--takeoff-deg", "20", "--efh-m", "2", "--end-x-m", "20", "--end-y-m", "-8"],
        vec!["sweep", "--takeoff-deg", "20", "--speeds-m-s", "5:30:6"],
        vec!["envelope", "tabletop", "--takeoff-deg", "20", "--frictions", "0.04:0.12:3"],
        vec![
            "inversion",
            "--takeoff-speed-m-s",
            "12",
            "--takeoff-deg",
            "20",
            "--landing-deg",
            "30",
            "--jump-distance-m",
            "10",
            "--radius-m",
            "3",
        ],
        vec!["report", "design", "--efh-m", "2", "--out", report.to_str().unwrap()],
    ];
    for args in runs {
        let text = String::from_utf8(parkjump(&args).stdout).unwrap();
        let text_warnings: Vec<&str> = text.lines().filter_map(|l| l.strip_prefix("WARNING: ")).collect();
        let mut with_json = args.clone();
        with_json.push("--json");
        let v = json(&with_json);
        let json_warnings: Vec<&str> = v["warnings"]
            .as_array()
            .unwrap_or_else(|| panic!("{args:?}: no warnings"))
            .iter()
            .map(|w| w.as_str().unwrap())
            .collect();
        assert!(!json_warnings.is_empty(), "{args:?}: this input should warn");
        assert_eq!(text_warnings, json_warnings, "{args:?}");
        if args[0] == "takeoff" {
            assert!(json_warnings[0].contains("shorter than the USTPC"), "{json_warnings:?}");
        }
    }
}

#[test]
fn csv_outputs_carry_version_inputs_and_warnings() {
    let d = fresh_dir("csvheader");
    let survey = d.join("survey.csv");
    std::fs::write(&survey, SURVEY).unwrap();
    let out = d.join("stations.csv");
    let o = parkjump(&["analyze", survey.to_str().unwrap(), "--takeoff-deg", "20", "--csv", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap(), format!("# parkjump {} analyze", env!("CARGO_PKG_VERSION")));
    let inputs: Value = serde_json::from_str(lines.next().unwrap().strip_prefix("# inputs: ").unwrap()).unwrap();
    assert_eq!(inputs["takeoff_deg"], 20.0);
    assert_eq!(inputs["conditions"]["friction"], 0.04);
    // The CSV reads back through parkjump's own reader (comments skipped), and
    // no cell is NaN or inf.
    assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
    let body = csv_body(&out);
    assert!(
        body.starts_with("x_m,y_m,takeoff_speed_m_s,impact_speed_m_s,landing_angle_deg,efh_m,energy_bound_m,efh_low_m,efh_high_m,nearest_survey_point_m,reason\n")
    );
}

#[test]
fn an_output_never_overwrites_an_input() {
    let d = fresh_dir("samefile");
    let survey = d.join("survey.csv");
    std::fs::write(&survey, SURVEY).unwrap();
    let s = survey.to_str().unwrap();
    let other_spelling = d.join(".").join("survey.csv");
    let o = other_spelling.to_str().unwrap();
    for args in [
        vec!["analyze", s, "--takeoff-deg", "20", "--csv", s],
        vec!["analyze", s, "--takeoff-deg", "20", "--svg", o],
        vec!["design", "--terrain", s, "--csv", o],
    ] {
        let r = parkjump(&args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("survey.csv") && err.contains("input"), "{args:?}: {err}");
        assert_eq!(std::fs::read_to_string(&survey).unwrap(), SURVEY, "{args:?} changed the input");
    }
}

#[test]
fn a_failed_command_leaves_every_existing_file_untouched() {
    let d = fresh_dir("failed");
    let survey = d.join("survey.csv");
    std::fs::write(&survey, SURVEY).unwrap();
    let csv = d.join("old.csv");
    std::fs::write(&csv, "precious\n").unwrap();
    // The second output cannot be written: the first must not have been replaced.
    let bad_svg = d.join("no-such-dir").join("x.svg");
    let r = parkjump(&[
        "analyze",
        survey.to_str().unwrap(),
        "--takeoff-deg",
        "20",
        "--csv",
        csv.to_str().unwrap(),
        "--svg",
        bad_svg.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(String::from_utf8_lossy(&r.stderr).contains("x.svg"));
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), "precious\n");
    // A command that fails in its physics writes nothing either.
    let r = parkjump(&["design", "--slope-deg", "15", "--efh-m", "-1", "--csv", csv.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), "precious\n");
    // No temporary files are left behind.
    let mut names: Vec<String> =
        std::fs::read_dir(&d).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    assert_eq!(names, ["old.csv", "survey.csv"]);
}

#[test]
fn reproduce_refuses_a_non_empty_folder_without_force() {
    let d = fresh_dir("reproduce-full");
    std::fs::write(d.join("REPORT.md"), "mine\n").unwrap();
    fails(&["reproduce", "--out", d.to_str().unwrap()], "--force");
    assert_eq!(std::fs::read_to_string(d.join("REPORT.md")).unwrap(), "mine\n");
}

#[test]
fn special_and_missing_input_files_are_refused_without_blocking() {
    let d = fresh_dir("special");
    fails(&["analyze", d.to_str().unwrap(), "--takeoff-deg", "20"], "not a regular file (a directory)");
    #[cfg(unix)]
    fails(&["analyze", "/dev/zero", "--takeoff-deg", "20"], "not a regular file (a device)");
    #[cfg(unix)]
    {
        let fifo = d.join("pipe.csv");
        assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
        fails(&["analyze", fifo.to_str().unwrap(), "--takeoff-deg", "20"], "not a regular file (a FIFO)");
        fails(&["design", "--spec", fifo.to_str().unwrap()], "not a regular file (a FIFO)");
    }
}

#[test]
fn sweep_with_no_landing_is_an_error() {
    fails(
        &["sweep", "--takeoff-deg", "20", "--speeds-m-s", "30", "--deck-m", "1", "--landing-length-m", "2"],
        "none of the 1 cases lands",
    );
}

#[test]
fn a_reader_that_goes_away_ends_the_program_quietly() {
    // `parkjump sweep … --json | head -c 100`: the JSON (≈0.5 MB) is far more
    // than a pipe holds (64 KiB), so writing it must meet the closed pipe.
    use std::io::Read;
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_parkjump"))
        .args(["sweep", "--takeoff-deg", "20", "--speeds-m-s", "6:18:100", "--pops-m-s", "-2.6:1.2:10", "--json"])
        .env_remove("RUST_BACKTRACE")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run parkjump");
    let mut head = [0u8; 100];
    child.stdout.take().expect("stdout").read_exact(&mut head).expect("first 100 bytes");
    // The read end is dropped here, as `head` exits.
    let o = child.wait_with_output().expect("wait for parkjump");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "stderr: {err}");
    assert!(err.is_empty(), "expected no message, got: {err}");
}

/// Issue 11.6: the default design passes every check it warns about.
#[test]
fn default_design_passes_every_check() {
    let v = json(&["design", "--json"]);
    let criteria = v["criteria"].as_array().expect("criteria");
    assert!(criteria.len() >= 7, "{criteria:?}");
    for c in criteria {
        assert_eq!(c["pass"], Value::Bool(true), "{c}");
        for k in ["name", "value", "limit", "unit", "pass"] {
            assert!(c.get(k).is_some(), "criterion without {k}: {c}");
        }
    }
    assert_eq!(v["warnings"].as_array().map(Vec::len), Some(0), "{}", v["warnings"]);
    // Sized to 2 g radial and designed for the +1.2 m/s pop (with its snow cost stated).
    assert_eq!(f(&v, "design_pop_m_s"), 1.2);
    let note = v["notes"][0].as_str().unwrap();
    assert!(note.contains("snow") && note.contains('%'), "{note}");
    // A fixed radius is kept, and then the 2 g check can fail and warn.
    let v = json(&["design", "--radius-m", "10", "--json"]);
    assert_eq!(f(&v, "transition_radius_m"), 10.0);
    let w = v["warnings"].as_array().unwrap();
    assert!(w.iter().any(|w| w.as_str().unwrap().contains("radial")), "{w:?}");
}

#[test]
fn design_efh_above_the_criterion_is_a_warning_naming_it() {
    let o = parkjump(&["design", "--efh-m", "3"]);
    assert!(o.status.success());
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(s.contains("WARNING") && s.contains("design EFH 3 m is above the 1.5 m USTPC criterion"), "{s}");
}

#[test]
fn takeoff_and_approach_flag_the_ustpc_limits() {
    let v = json(&[
        "takeoff",
        "--approach-deg",
        "15",
        "--takeoff-deg",
        "20",
        "--radius-m",
        "15",
        "--approach-length-m",
        "100",
        "--json",
    ]);
    assert!(f(&v, "peak_radial_accel_g") > 2.0);
    let w = v["warnings"].as_array().unwrap();
    assert!(w.iter().any(|w| w.as_str().unwrap().contains("2.00 g")), "{w:?}");
    let v = json(&["approach", "--slope-deg", "15", "--length-m", "200", "--json"]);
    let w = v["warnings"].as_array().unwrap();
    assert!(w.iter().any(|w| w.as_str().unwrap().contains("80 % of terminal")), "{w:?}");
    let v = json(&["approach", "--slope-deg", "15", "--length-m", "100", "--json"]);
    assert_eq!(v["warnings"].as_array().map(Vec::len), Some(0));
}

#[test]
fn one_range_per_quantity_named_by_the_flag() {
    // The same quantity has the same range in every command, in --help and in the error.
    for (args, needle) in [
        (
            vec!["design", "--bucket-max-g", "0.5"],
            "'--bucket-max-g <G>': the normal acceleration limit must be between 1.2 and 10 g",
        ),
        (vec!["design", "--cda-range-m2", "0.2,9"], "'--cda-range-m2 <LO,HI>'"),
        (vec!["design", "--buildable-deg", "nan"], "'--buildable-deg <DEG>': not a finite number"),
        (
            vec![
                "efh-surface",
                "--takeoff-deg",
                "20",
                "--efh-m",
                "1",
                "--end-x-m",
                "20",
                "--end-y-m",
                "-5",
                "--buildable-deg",
                "nan",
            ],
            "--buildable-deg",
        ),
        (
            vec!["analyze", "x.csv", "--takeoff-deg", "20", "--max-takeoff-speed-m-s", "0.0009"],
            "'--max-takeoff-speed-m-s <M_S>'",
        ),
        (vec!["tabletop", "--takeoff-deg", "20", "--max-takeoff-speed-m-s", "0.0009"], "--max-takeoff-speed-m-s"),
        (vec!["sweep", "--takeoff-deg", "20", "--speeds-m-s", "10", "--criterion-m", "nan"], "'--criterion-m <M>'"),
        (
            vec![
                "efh-surface",
                "--takeoff-deg",
                "20",
                "--efh-m",
                "1",
                "--end-x-m",
                "20",
                "--end-y-m",
                "-5",
                "--spacing-m",
                "1e-308",
            ],
            "'--spacing-m <M>': the spacing must be between 0.01 and 100 m",
        ),
        (vec!["approach", "--slope-deg", "15", "--length-m", "100", "--sample-m", "1e-308"], "'--sample-m <M>'"),
        (
            vec!["fly", "--speed-m-s", "10", "--takeoff-deg", "20", "--pop-m-s", "9"],
            "the pop speed must be between -3 and 3 m/s",
        ),
        (vec!["design", "--design-pop-m-s", "9"], "the pop speed must be between -3 and 3 m/s"),
        (
            vec!["sweep", "--takeoff-deg", "20", "--speeds-m-s", "10", "--pops-m-s", "-9:1:3"],
            "--pops-m-s: -9 is out of range: the pop speed must be between -3 and 3 m/s",
        ),
        (
            vec!["tabletop", "--takeoff-deg", "20", "--sweep", "deck", "--values", "5,1e300"],
            "--values (for --sweep deck): 1e300 is out of range",
        ),
        (
            vec![
                "efh-surface",
                "--takeoff-deg",
                "20",
                "--efh-table",
                "0:0.5,20:99",
                "--end-x-m",
                "20",
                "--end-y-m",
                "-5",
            ],
            "--efh-table '20:99': h",
        ),
    ] {
        fails(&args, needle);
    }
    // A spacing inside its range that would still give too many rows is refused with the smallest that fits.
    fails(
        &["approach", "--slope-deg", "15", "--length-m", "2000", "--sample-m", "0.01"],
        "--sample-m = 0.01 is out of range: covering",
    );
    // --help states the range.
    let help = String::from_utf8(parkjump(&["design", "--help"]).stdout).unwrap();
    assert!(help.contains("[range: 1.2 to 10 g]"), "{help}");
    let help = String::from_utf8(parkjump(&["fly", "--help"]).stdout).unwrap();
    assert!(help.contains("[range: 10 to 300 kg]") && help.contains("[range: -3 to 3 m/s]"), "{help}");
}

#[test]
fn conflicting_inputs_are_errors_or_flags_win() {
    let d = fresh_dir("conflicts");
    let t = d.join("t.csv");
    std::fs::write(&t, "0,0\n50,-13\n100,-27\n150,-40\n200,-54\n").unwrap();
    fails(&["design", "--slope-deg", "15", "--terrain", t.to_str().unwrap()], "--terrain");
    fails(&["approach", "--slope-deg", "15", "--length-m", "50", "--no-drag", "--cda-m2", "0.3"], "--no-drag");
    fails(&["design", "--approach-length-m", "50", "--start-height-m", "10"], "--start-height-m");
    // A spec with both alternatives is an error naming the file and both keys.
    let both = d.join("both.toml");
    std::fs::write(&both, "approach_length_m = 50\nstart_height_m = 10\n").unwrap();
    fails(&["design", "--spec", both.to_str().unwrap()], "give approach_length_m or start_height_m, not both");
    // A spec value out of range names its key and file.
    let bad = d.join("bad.toml");
    std::fs::write(&bad, "bucket_max_g = 0.5\n").unwrap();
    fails(&["design", "--spec", bad.to_str().unwrap()], "bucket_max_g in ");
    // Flags win over the spec, and a flag replaces the spec's alternative.
    let spec = d.join("spec.toml");
    std::fs::write(&spec, "takeoff_deg = 20\nstart_height_m = 12\n").unwrap();
    let v = json(&[
        "design",
        "--spec",
        spec.to_str().unwrap(),
        "--takeoff-deg",
        "22",
        "--approach-length-m",
        "60",
        "--json",
    ]);
    assert!((v["inputs"]["effective"]["takeoff_deg"].as_f64().unwrap() - 22.0).abs() < 1e-9);
    assert_eq!(v["inputs"]["effective"]["approach_length_m"], 60.0);
    assert!(v["inputs"]["effective"]["start_height_m"].is_null());
}

/// The space flags for one rider: no drag ranges, no pop, no sideways speed, a point mass.
const ONE_RIDER: [&str; 14] = [
    "--cdas-m2",
    "0.557",
    "--air-densities-kg-m3",
    "0.9",
    "--lift-drag-ratios",
    "0",
    "--pops-m-s",
    "0",
    "--lateral-speeds-m-s",
    "0",
    "--rider-heights-m",
    "0",
    "--quiet",
    "--json",
];

/// No start passes for some or every friction: said plainly, with the
/// frictions and the range swept, in the text and as a warning (text and
/// JSON), instead of "0 marked starts" above an empty table.
#[test]
fn a_start_schedule_without_a_passing_start_says_for_which_snow() {
    let run = |frictions: &str, lengths: &str, json: bool| {
        let mut a = vec!["envelope", "tabletop", "--frictions", frictions, "--approach-lengths-m", lengths];
        a.extend(&ONE_RIDER[..12]);
        a.push(if json { "--json" } else { "--quiet" });
        let o = parkjump(&a);
        assert!(o.status.success(), "{a:?}: {}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8(o.stdout).unwrap()
    };
    // No start for any friction.
    let text = run("0.04:0.12:3", "30:40:3", false);
    assert!(!text.contains("0 marked starts") && !text.contains("friction from"), "{text}");
    assert!(text.contains("No start to mark: no approach length swept (30.0 to 40.0 m, 3 lengths)"), "{text}");
    let warning = "WARNING: no approach length swept (30.0 to 40.0 m, 3 lengths) passes every case for any \
                   friction swept (μ 0.040, 0.080, 0.120): widen --approach-lengths-m";
    assert!(text.contains(warning), "{text}");
    let v: Value = serde_json::from_str(&run("0.04:0.12:3", "30:40:3", true)).unwrap();
    assert_eq!(v["start_schedule"], serde_json::json!([]));
    assert_eq!(v["single_start"], false);
    assert_eq!(v["frictions_without_start"].as_array().map(Vec::len), Some(3));
    let warnings = v["warnings"].as_array().unwrap();
    assert!(warnings.iter().any(|w| w.as_str().unwrap().contains("any friction swept (μ 0.040, 0.080, 0.120)")));
    // No start for the slowest snow only: the bands for the others, and the one without named.
    let text = run("0.04:0.12:5", "30:80:11", false);
    assert!(text.contains("2 marked starts (none for μ 0.120: see the warning)"), "{text}");
    assert!(text.contains("for μ 0.120 (1 of the 5 frictions swept)"), "{text}");
}

#[test]
fn envelope_tabletop_start_schedule_is_the_fig6_dilemma() {
    let mut args = vec!["envelope", "tabletop", "--frictions", "0.04:0.12:2", "--approach-lengths-m", "30:120:19"];
    args.extend(ONE_RIDER);
    let v = json(&args);
    assert_eq!(v["cases"], 38);
    let names: Vec<&str> = v["criteria"].as_array().unwrap().iter().map(|c| c["name"].as_str().unwrap()).collect();
    for n in ["efh", "transition_g", "straight_takeoff", "landing_width"] {
        assert!(names.contains(&n), "{names:?}");
    }
    for c in v["criteria"].as_array().unwrap() {
        assert!(c["pass_fraction"].as_f64().is_some() && c["worst"]["parameters"]["friction"].as_f64().is_some());
    }
    // Knuckle cleared from 43.3 m at μ 0.04 and 98.4 m at μ 0.12 (the approach study): on a 5 m
    // grid the first passing starts are 45 m and 100 m, and no single start serves both.
    let s = v["start_schedule"].as_array().unwrap();
    assert_eq!(s.len(), 2, "{s:?}");
    assert_eq!(f(&s[0], "friction_low"), 0.04);
    assert_eq!(f(&s[0], "approach_length_low_m"), 45.0);
    assert_eq!(f(&s[1], "friction_high"), 0.12);
    assert_eq!(f(&s[1], "approach_length_low_m"), 100.0);
    assert!(f(&s[0], "approach_length_high_m") < f(&s[1], "approach_length_low_m"));
    assert_eq!(v["single_start"], false);
    assert!(v["warnings"].as_array().is_some() && v["parkjump_version"].is_string());
}

#[test]
fn envelope_names_as_binding_the_criterion_that_fails_most() {
    // The README's start-schedule command: a few riders stop on the shortest
    // approaches (reaches_lip's worst case cannot be measured: margin −∞),
    // while the EFH fails most cases. The warning named reaches_lip.
    let v = json(&[
        "envelope",
        "tabletop",
        "--frictions",
        "0.04:0.12:3",
        "--approach-lengths-m",
        "30:150:25",
        "--pops-m-s",
        "0",
        "--lateral-speeds-m-s",
        "0",
        "--rider-heights-m",
        "0",
        "--json",
        "--quiet",
    ]);
    let c = v["criteria"].as_array().unwrap();
    let least = c.iter().min_by(|a, b| f(a, "pass_fraction").total_cmp(&f(b, "pass_fraction"))).unwrap();
    let lip = c.iter().find(|c| c["name"] == "reaches_lip").unwrap();
    assert!(lip["worst"]["margin"].is_null() && f(lip, "pass_fraction") > f(least, "pass_fraction"), "{lip}");
    let name = least["name"].as_str().unwrap();
    let w: Vec<&str> = v["warnings"].as_array().unwrap().iter().filter_map(Value::as_str).collect();
    assert!(w.iter().any(|w| w.contains(&format!("; {name} binds"))), "{name}: {w:?}");
}

#[test]
fn envelope_of_a_survey_over_a_gap_warns_and_fails_the_riders_who_come_up_short() {
    // A 30° landing surveyed from 8 m past a 20° lip, 1 m below it: the gap is
    // a warning (in the JSON too), riders who come up short fail the landing
    // criteria naming the gap, and every landing counted is past the edge.
    let gap = temp_file("gap.csv", "x,y\n8,-1\n10,-2.1547\n14,-4.4641\n20,-7.9282\n30,-13.6017\n");
    let v = json(&[
        "envelope",
        "profile",
        gap.to_str().unwrap(),
        "--takeoff-deg",
        "20",
        "--speeds-m-s",
        "5:15:11",
        "--json",
        "--quiet",
    ]);
    let warnings: Vec<&str> = v["warnings"].as_array().unwrap().iter().filter_map(Value::as_str).collect();
    assert!(warnings.iter().any(|w| w.contains("starts 8.00 m past the lip")), "{warnings:?}");
    let zone = v["criteria"].as_array().unwrap().iter().find(|c| c["name"] == "landing_zone").unwrap();
    let fraction = f(zone, "pass_fraction");
    assert!(fraction > 0.1 && fraction < 0.9, "{zone}");
    assert!(zone["worst"]["failure"].as_str().unwrap().contains("short of the landing"), "{zone}");
    assert!(f(&v["ranges"]["landing_x_m"], "min") >= 8.0, "{}", v["ranges"]);
}

#[test]
fn envelope_of_a_step_up_too_close_to_the_lip_names_the_riders_who_strike_it() {
    // A step-up surveyed from 0.3 m past a 20° lip and 0.2 m above it: a 0.8 m
    // or taller rider's mass centre at the lip is inside the surface round its
    // edge. The warning names the heights (in the JSON too), and their cases
    // fail with the same reason; the 0.6 m rider's do not.
    let step = temp_file("step.csv", "x,y\n0.3,0.2\n2,0.2\n3,-0.3\n10,-4.3\n30,-15.85\n");
    let v = json(&[
        "envelope",
        "profile",
        step.to_str().unwrap(),
        "--takeoff-deg",
        "20",
        "--speeds-m-s",
        "8:14:4",
        "--rider-heights-m",
        "0.6:1.2:4",
        "--json",
        "--quiet",
    ]);
    let warnings: Vec<&str> = v["warnings"].as_array().unwrap().iter().filter_map(Value::as_str).collect();
    let w =
        warnings.iter().find(|w| w.contains("strikes the landing's edge")).unwrap_or_else(|| panic!("{warnings:?}"));
    assert!(w.starts_with("a rider whose mass centre rides 0.80 m above the snow strikes the landing's edge at x = 0.30 m, y = 0.20 m"), "{w}");
    assert!(w.contains("3 of the 4 rider heights in the space (0.80, 1.00, 1.20 m)"), "{w}");
    // The 0.6 m rider takes off (the edge is 0.61 m from the mass centre) but
    // lands on no case either: from the lip every path, even the steepest pop
    // (28.5° at 8 m/s), passes 0.54–0.56 m from the edge and comes down on its
    // 0.6 m arc short of it; a rider pushing down goes into the step before
    // ever being above the snow. (Such riders were flown under the step's
    // edge and "landed" past it, the only cases that passed.)
    let zone = v["criteria"].as_array().unwrap().iter().find(|c| c["name"] == "landing_zone").unwrap();
    assert_eq!(f(zone, "pass_fraction"), 0.0, "{zone}");
    let why = zone["worst"]["failure"].as_str().unwrap();
    assert!(why.contains("landing starts past a gap or step at x = 0.30 m, y = 0.20 m"), "{why}");
}

#[test]
fn envelope_of_a_survey_above_the_lip_is_refused_as_analyze_refuses_it() {
    // Absolute elevations with the lip's height left out: the landing "starts"
    // at the lip 5 m above it. Both commands refuse it (exit 2), with the same
    // 3 cm tolerance; to `envelope` a first point within 3 cm of the lip counts
    // as at it.
    for first in ["0,5", "0.03,1"] {
        let high = temp_file("high.csv", &format!("x,y\n{first}\n5,-2\n20,-10\n"));
        let file = high.to_str().unwrap();
        for cmd in [&["envelope", "profile", file, "--speeds-m-s", "8:14:4", "--quiet"][..], &["analyze", file]] {
            let mut args = cmd.to_vec();
            args.extend(["--takeoff-deg", "20"]);
            // (`analyze` takes a survey from 0.03 m as starting downhill of the lip.)
            if cmd[0] == "envelope" || first == "0,5" {
                fails(&args, "the landing surface at the lip (x = 0) is at y = ");
                fails(&args, "above the lip by more than 0.03 m; the rider would start inside the snow");
            }
        }
    }
}

#[test]
fn fly_over_a_surveyed_gap_lands_past_its_edge_or_says_it_comes_down_short() {
    // The 8 m gap to a 30° landing: no snow is drawn back across the gap. At
    // 12 m/s the rider lands past the edge; at 5 m/s pushing down they meet the
    // face under it, short, and are told so (in the JSON too).
    let gap = temp_file("gap.csv", "x,y\n8,-1\n10,-2.1547\n14,-4.4641\n20,-7.9282\n30,-13.6017\n");
    let file = gap.to_str().unwrap();
    let fly = |speed: &str, pop: &str| {
        json(&[
            "fly",
            "--landing-profile",
            file,
            "--takeoff-deg",
            "20",
            "--speed-m-s",
            speed,
            "--pop-m-s",
            pop,
            "--json",
        ])
    };
    let far = fly("12", "0");
    assert!(f(&far, "landing_x_m") > 8.0, "{far}");
    let warnings = |v: &Value| {
        v["warnings"].as_array().unwrap().iter().filter_map(Value::as_str).map(String::from).collect::<Vec<_>>()
    };
    assert!(warnings(&far).iter().any(|w| w.contains("starts 8.00 m past the lip")), "{far}");
    assert!(!warnings(&far).iter().any(|w| w.contains("short of the landing")), "{far}");
    let short = fly("5", "-2.6");
    assert!(f(&short, "landing_x_m") < 8.0 && f(&short, "landing_y_m") < -1.0, "{short}");
    assert!(warnings(&short).iter().any(|w| w.contains("comes down short of the landing")), "{short}");
}

/// A landing surveyed in site coordinates, its first point far above the
/// lip: refused, naming where it starts and --takeoff-x-m/--takeoff-y-m
/// (which fly now takes, as analyze does), not "no landing within 30 s" nor
/// an air height of -1999.89 m (found by a tester). A reachable step-up
/// still flies.
#[test]
fn fly_over_a_survey_a_little_above_the_lip_lowers_it_onto_the_lip_as_analyze_does() {
    // A 30° landing surveyed from the lip, in site coordinates (lip at
    // 1000, 2000) and rounded to the millimetre: the smoothed survey lies a
    // fraction of a millimetre above the lip there, and fly refused it ("the
    // flight starts 0.000 m below the landing surface"), even with the lip's
    // position given. Now it lands where the lip-frame survey does.
    let t = 30f64.to_radians().tan();
    let rows = |x0: f64, y0: f64| -> String {
        std::iter::once("x,y\n".to_string())
            .chain((0..80).map(|i| 0.5 * i as f64).map(|x| format!("{:.3},{:.3}\n", x0 + x, y0 - t * x)))
            .collect()
    };
    let site = temp_file("fly-site.csv", &rows(1000.0, 2000.0));
    let lip = temp_file("fly-lip.csv", &rows(0.0, 0.0));
    let fly = |file: &std::path::Path, extra: &[&str]| {
        let mut a =
            vec!["fly", "--speed-m-s", "12", "--takeoff-deg", "20", "--landing-profile", file.to_str().unwrap()];
        a.extend_from_slice(extra);
        a.push("--json");
        json(&a)
    };
    let here = fly(&lip, &[]);
    let there = fly(&site, &["--takeoff-x-m", "1000", "--takeoff-y-m", "2000"]);
    assert!((f(&here, "landing_x_m") - f(&there, "landing_x_m")).abs() < 1e-3, "{here} {there}");
    assert!(f(&here, "landing_x_m") > 20.0, "{here}");
    // 5 cm above the lip is more than a survey's error: refused as analyze refuses it.
    let high = temp_file("fly-high.csv", &rows(0.0, 0.05));
    let file = high.to_str().unwrap();
    fails(
        &["fly", "--speed-m-s", "12", "--takeoff-deg", "20", "--landing-profile", file],
        "above the lip by more than",
    );
}

#[test]
fn fly_refuses_a_landing_out_of_reach_above_the_takeoff_line() {
    fn as_refs(v: &[String]) -> Vec<&str> {
        v.iter().map(String::as_str).collect()
    }
    let landing = |x0: f64, y0: f64| {
        let mut text = String::from("x,y\n");
        for i in 0..80 {
            let d = 0.5 * f64::from(i);
            text.push_str(&format!("{},{}\n", x0 + d, y0 - d * 30f64.to_radians().tan()));
        }
        temp_file(&format!("site-{x0}-{y0}.csv"), &text)
    };
    let fly = |file: &std::path::Path, more: &[&str]| -> Vec<String> {
        let mut args = vec!["fly", "--speed-m-s", "12", "--takeoff-deg", "20", "--landing-profile"];
        args.push(file.to_str().unwrap());
        args.extend_from_slice(more);
        args.iter().map(|s| (*s).to_string()).collect()
    };
    // 1000 m past and 2000 m above: the rider falls for 30 s below it.
    let far = landing(1000.0, 2000.0);
    let args = fly(&far, &[]);
    fails(&as_refs(&args), "starts 1000 m past and 2000 m above the lip");
    fails(&as_refs(&args), "on or above the takeoff line");
    fails(&as_refs(&args), "--takeoff-x-m and --takeoff-y-m");
    let o = parkjump(&as_refs(&args));
    assert!(!String::from_utf8_lossy(&o.stderr).contains("flight-time limit"));
    // 0.5 m past and 2000 m up: the rider meets the face at once; no air height of -2000 m.
    let wall = landing(0.5, 2000.0);
    let args = fly(&wall, &["--json"]);
    fails(&as_refs(&args), "starts 0.5 m past and 2000 m above the lip");
    assert!(parkjump(&as_refs(&args)).stdout.is_empty());
    // The same site survey with the lip's position given: a step-up 8 m past and 1 m above the lip.
    let site = landing(1008.0, 2001.0);
    fails(&as_refs(&fly(&site, &[])), "on or above the takeoff line");
    let args = fly(&site, &["--takeoff-x-m", "1000", "--takeoff-y-m", "2000", "--json"]);
    let v = json(&as_refs(&args));
    assert!((f(&v, "landing_x_m") - 8.0).abs() < 0.5, "{v}");
    assert!(v["warnings"].to_string().contains("starts 8.00 m past the lip"), "{v}");
    // A landing 1000 m past and below the line: where it starts, not only the time limit.
    let below = landing(1000.0, -100.0);
    fails(&as_refs(&fly(&below, &[])), "starts 1000 m past and 100 m below the lip");
    // The lip's position is a survey's: refused without --landing-profile.
    fails(&["fly", "--speed-m-s", "12", "--takeoff-deg", "20", "--takeoff-x-m", "1000"], "--landing-profile");
}

/// The air height over a gap is measured above the lower of the lip and the
/// landing's edge, so it is never negative. A rider who comes down short of a
/// step-up 8 m out and 1 m up (the apex 0.60 m above the lip at 10 m/s, 20°)
/// read −0.42 m: the path's height above the edge, which they never reach.
/// Drag-free, the air height is the apex's height above the lip,
/// v² sin²θ / 2g at x = v² sin 2θ / 2g (Eq. 10); over a gap jump's edge 1 m
/// below the lip it is that plus 1 m, as before.
#[test]
fn fly_air_height_over_a_gap_is_never_below_the_rider() {
    let landing = |y0: f64| {
        let text: String = std::iter::once("x,y\n".to_string())
            .chain((0..60).map(|i| 0.5 * f64::from(i)).map(|d| format!("{},{}\n", 8.0 + d, y0 - 0.5 * d)))
            .collect();
        temp_file(&format!("gap-edge-{y0}.csv"), &text)
    };
    let (v0, theta, g) = (10.0f64, 20f64.to_radians(), 9.81);
    let apex_y = (v0 * theta.sin()).powi(2) / (2.0 * g);
    let apex_x = v0 * v0 * (2.0 * theta).sin() / (2.0 * g);
    for (y0, above) in [(1.0, apex_y), (-1.0, apex_y + 1.0)] {
        let file = landing(y0);
        let args = [
            "fly",
            "--speed-m-s",
            "10",
            "--takeoff-deg",
            "20",
            "--no-drag",
            "--landing-profile",
            file.to_str().unwrap(),
        ];
        let mut with_json = args.to_vec();
        with_json.push("--json");
        let v = json(&with_json);
        if y0 > 0.0 {
            assert!(f(&v, "landing_x_m") < 8.0, "the rider strikes the step's face: {v}");
        }
        // The sampled maximum (200 samples refined by golden section) to 1e-6 m.
        assert!((f(&v, "air_height_m") - above).abs() < 1e-6, "edge at {y0} m: {v}");
        assert!((f(&v, "air_height_x_m") - apex_x).abs() < 1e-3, "edge at {y0} m: {v}");
        let text = String::from_utf8_lossy(&parkjump(&args).stdout).to_string();
        assert!(text.contains(&format!("{above:.2} m")), "{text}");
    }
}

#[test]
fn a_survey_that_rises_above_the_lip_names_the_lips_position() {
    // Its first point 2 cm past the lip (not a gap) and rising at 45°, steeper
    // than the 20° takeoff: drawn back to the lip it lies above it.
    let survey = temp_file(
        "rises-at-the-lip.csv",
        "x,y\n0.02,0.02\n0.2,0.2\n0.5,0.45\n1,0.6\n2,0.5\n4,-0.5\n8,-2.5\n12,-4.5\n20,-8.5\n",
    );
    let dir = fresh_dir("rises-at-the-lip");
    let csv = dir.join("path.csv");
    let args = [
        "fly",
        "--speed-m-s",
        "10",
        "--takeoff-deg",
        "20",
        "--landing-profile",
        survey.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
    ];
    fails(&args, "rises-at-the-lip.csv: the surveyed landing, drawn back from its first point (x = 0.020 m");
    fails(&args, "so the rider would leave the lip inside the snow");
    fails(&args, "give the lip's position in them with --takeoff-x-m and --takeoff-y-m");
    let err = String::from_utf8_lossy(&parkjump(&args).stderr).to_string();
    assert!(!err.contains("--lip-height-m"), "{err}");
    assert!(!csv.exists(), "a refused flight wrote its path");
}

#[test]
fn envelope_maps_as_json_csv_and_svg() {
    let dir = std::env::temp_dir().join(format!("parkjump-envelope-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, svg) = (dir.join("map.csv"), dir.join("map.svg"));
    let (c, g) = (csv.to_str().unwrap(), svg.to_str().unwrap());
    let v = json(&["envelope", "tabletop", "--map", "pop_m_s,friction", "--csv", c, "--svg", g, "--json", "--quiet"]);
    let m = &v["maps"][0];
    assert_eq!((m["x"].as_str(), m["y"].as_str()), (Some("pop_m_s"), Some("friction")));
    // The default grids' values as typed, not 0.07999999999999999 or 0.24999999999999956.
    assert_eq!(m["y_values"], serde_json::json!([0.04, 0.06, 0.08, 0.1, 0.12]));
    assert_eq!(m["x_values"], serde_json::json!([-2.6, -1.65, -0.7, 0.25, 1.2]));
    let cells = m["worst_efh_m"].as_array().unwrap();
    assert_eq!((cells.len(), cells[0].as_array().unwrap().len()), (5, 5));
    // The largest cell is the EFH criterion's worst case.
    let max = cells.iter().flat_map(|r| r.as_array().unwrap()).filter_map(Value::as_f64).fold(0.0, f64::max);
    let efh = v["criteria"].as_array().unwrap().iter().find(|c| c["name"] == "efh").unwrap();
    assert_eq!(Some(max), efh["worst"]["value"].as_f64());
    assert_eq!(csv_body(&csv).lines().count(), 1 + 25);
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    std::fs::remove_dir_all(&dir).ok();
}

/// The search's progress bar (shared with `envelope`'s) never reaches a
/// stderr that is not a terminal, in text or JSON (the bar's own rule, and
/// that it appears only after a second, are unit tests of `progress`).
#[test]
fn design_for_envelope_writes_nothing_on_a_stderr_that_is_not_a_terminal() {
    let mut args = vec![
        "design",
        "--for-envelope",
        "--frictions",
        "0.04:0.12:2",
        "--search-takeoff-deg",
        "20:25:2",
        "--search-efh-m",
        "1",
        "--search-approach-fractions",
        "1",
    ];
    // One rider, without ONE_RIDER's --quiet and --json.
    args.extend(&ONE_RIDER[..12]);
    for json in [false, true] {
        let mut a = args.clone();
        if json {
            a.push("--json");
        }
        let o = parkjump(&a);
        assert!(o.status.success(), "{a:?}: {}", String::from_utf8_lossy(&o.stderr));
        assert!(o.stderr.is_empty(), "{a:?}: {}", String::from_utf8_lossy(&o.stderr));
        assert!(!o.stdout.is_empty());
    }
}

#[test]
fn a_map_over_an_axis_of_one_value_is_refused_and_writes_nothing() {
    let dir = fresh_dir("envelope-fixed-map");
    let (csv, svg) = (dir.join("map.csv"), dir.join("map.svg"));
    let (c, g) = (csv.to_str().unwrap(), svg.to_str().unwrap());
    // The default --masses-kg is one value (75 kg): one axis fixed, in either place.
    let mass = ["envelope", "design", "--map", "mass_kg,friction", "--csv", c, "--svg", g, "--quiet"];
    fails(&mass, "--map mass_kg,friction: the mass_kg axis (--masses-kg) has one value (75)");
    fails(&mass, "give --masses-kg as LO:HI:N");
    fails(&["envelope", "tabletop", "--map", "friction,mass_kg", "--quiet"], "one row");
    // Both fixed, named as typed (with its space), after a good map.
    let both =
        ["envelope", "tabletop", "--map", "pop_m_s,friction", "--map", "wind_m_s, mass_kg", "--csv", c, "--svg", g];
    fails(
        &both,
        "--map wind_m_s, mass_kg: the wind_m_s axis (--winds-m-s) and the mass_kg axis (--masses-kg) each have one \
         value (0 and 75)",
    );
    fails(&both, "give --winds-m-s and --masses-kg as LO:HI:N");
    // A run-up axis of one value: an approach length, a survey's speed.
    fails(
        &["envelope", "tabletop", "--map", "approach_length_m,friction", "--approach-lengths-m", "80", "--quiet"],
        "the approach_length_m axis (--approach-lengths-m) has one value (80)",
    );
    let survey = example("survey-tabletop.csv");
    fails(
        &[
            "envelope",
            "profile",
            &survey,
            "--takeoff-deg",
            "20",
            "--speeds-m-s",
            "10",
            "--map",
            "takeoff_speed_m_s,pop_m_s",
        ],
        "the takeoff_speed_m_s axis (--speeds-m-s) has one value (10)",
    );
    assert!(!csv.exists() && !svg.exists(), "a refused map wrote its files");
    // Swept, the same map is drawn.
    let swept = ["envelope", "design", "--map", "mass_kg,friction", "--masses-kg", "60:90:2", "--json", "--quiet"];
    assert_eq!(json(&swept)["maps"][0]["x_values"].as_array().unwrap().len(), 2);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn an_unreadable_input_file_is_named_by_its_argument_the_path_and_the_reason() {
    let dir = fresh_dir("missing-input");
    let missing = dir.join("missing.csv");
    let m = missing.to_str().unwrap();
    let csv = dir.join("out.csv");
    let reason = "No such file or directory";
    let cases: [(Vec<&str>, &str); 6] = [
        (vec!["envelope", "profile", m, "--takeoff-deg", "20", "--speeds-m-s", "10", "--quiet"], "FILE"),
        (vec!["analyze", m, "--takeoff-deg", "20", "--csv", csv.to_str().unwrap()], "FILE"),
        (vec!["fly", "--speed-m-s", "10", "--takeoff-deg", "20", "--landing-profile", m], "--landing-profile"),
        (vec!["design", "--terrain", m], "--terrain"),
        (vec!["design", "--spec", m], "--spec"),
        (vec!["approach", "--profile", m], "--profile"),
    ];
    for (args, arg) in &cases {
        fails(args, &format!("error: {arg}: cannot read '{m}': {reason}"));
    }
    assert!(!csv.exists(), "a failed read wrote its CSV");
    // A file that reads but does not parse: the argument, the path, the cell.
    let bad = temp_file("bad-cell.csv", "x,y\n0,0\n1,abc\n");
    let b = bad.to_str().unwrap();
    fails(
        &["fly", "--speed-m-s", "10", "--takeoff-deg", "20", "--landing-profile", b],
        &format!("--landing-profile '{b}': row 3, column 2: 'abc' is not a number"),
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_refused_number_is_echoed_as_typed_not_as_rust_prints_it() {
    let fly = ["fly", "--speed-m-s", "10", "--takeoff-deg", "20"];
    let efh = ["efh-surface", "--takeoff-deg", "20", "--end-x-m", "20", "--end-y-m", "-5"];
    for (args, typed, flag, limit) in [
        // Clap's parsers (one number in a range).
        (&[&fly[..], &["--mass-kg", "nan"]].concat(), "'nan'", "--mass-kg", "between 10 and 300 kg"),
        (&vec!["envelope", "tabletop", "--criterion-m", "nan"], "'nan'", "--criterion-m", "between 0.05 and 5 m"),
        (&[&fly[..], &["--wind-m-s", "1e999"]].concat(), "'1e999'", "--wind-m-s", "between -60 and 60 m/s"),
        // The range parser of LO:HI:N flags.
        (
            &vec!["envelope", "tabletop", "--frictions", "nan:0.1:3"],
            "--frictions: nan is",
            "--frictions",
            "between 0 and 1",
        ),
        (&vec!["envelope", "tabletop", "--frictions", "0.04:1e999:3"], "--frictions: 1e999 is", "", "between 0 and 1"),
        (&vec!["envelope", "tabletop", "--pops-m-s", "-inf"], "--pops-m-s: -inf is", "", "between -3 and 3 m/s"),
        (
            &vec!["envelope", "tabletop", "--frictions", "2e0"],
            "--frictions: 2e0 is out of range",
            "",
            "between 0 and 1",
        ),
        (&vec!["sweep", "--takeoff-deg", "20", "--speeds-m-s", "INF"], "--speeds-m-s: INF is", "", "m/s"),
        // Lists the command parses.
        (
            &[&efh[..], &["--efh-table", "0:NaN"]].concat(),
            "h: NaN is not",
            "--efh-table '0:NaN'",
            "between 0.05 and 5 m",
        ),
        (
            &vec!["tabletop", "--takeoff-deg", "20", "--sweep", "deck", "--values", "1,1e999"],
            "'1e999'",
            "--values",
            "deck 0 to 100 m",
        ),
        (&vec!["design", "--station-step", "nan"], "'nan'", "--station-step", "0.05 m to 50 m"),
    ] {
        let o = parkjump(args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        for needle in [typed, flag, limit] {
            assert!(err.contains(needle), "{args:?}: expected '{needle}' in: {err}");
        }
        // Rust's spelling of what was typed otherwise ('NaN' typed is 'NaN').
        let typed_nan = args.iter().any(|a| a.contains("NaN"));
        assert!(typed_nan || !err.contains("NaN"), "{args:?}: {err}");
        assert!(!err.contains("inf is") || args.iter().any(|a| a.contains("inf")), "{args:?}: {err}");
    }
}

#[test]
fn a_map_over_a_parameter_the_jump_does_not_have_is_refused_and_says_why() {
    let dir = fresh_dir("envelope-absent-map");
    let csv = dir.join("map.csv");
    let c = csv.to_str().unwrap();
    let survey = example("survey-tabletop.csv");
    let profile = |extra: &[&str]| {
        let mut args = vec!["envelope", "profile", &survey, "--takeoff-deg", "20", "--speeds-m-s", "8:12:3"];
        args.extend(["--csv", c, "--quiet"]);
        args.extend(extra.iter().copied());
        parkjump(&args)
    };
    // Friction acts only before the lip, which a survey does not have: the
    // default --frictions (five values) drew five identical columns.
    for (map, extra) in [
        ("friction,pop_m_s", &[][..]),
        ("pop_m_s, friction", &[][..]),
        // Pinned, the friction axis is one value: not the one-value refusal's
        // "give --frictions", which this form refuses.
        ("friction,pop_m_s", &["--friction", "0.1"][..]),
    ] {
        let o = profile(&[&["--map", map][..], extra].concat());
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{map}: {err}");
        assert!(
            err.contains(&format!("--map {map}: cannot map friction: a surveyed landing has no approach")),
            "{err}"
        );
        assert!(err.contains("friction acts only on the snow before the lip"), "{err}");
        assert!(!err.contains("give --frictions"), "{err}");
    }
    let o = profile(&["--map", "approach_length_m,pop_m_s"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--map approach_length_m,pop_m_s: cannot map approach_length_m: a surveyed landing has no approach to start on"), "{err}");
    assert!(!csv.exists(), "a refused map wrote its CSV");
    // The survey's own run-up axis is mapped.
    assert!(profile(&["--map", "takeoff_speed_m_s,pop_m_s"]).status.success());
    assert!(csv.exists());
    // A jump with an approach has no takeoff-speed axis, and no start axis unless swept.
    fails(
        &["envelope", "tabletop", "--map", "takeoff_speed_m_s,pop_m_s", "--quiet"],
        "--map takeoff_speed_m_s,pop_m_s: cannot map takeoff_speed_m_s: this jump's riders slide down its approach",
    );
    fails(
        &["envelope", "design", "--map", "pop_m_s,approach_length_m", "--quiet"],
        "--map pop_m_s,approach_length_m: cannot map approach_length_m: every rider starts at the jump's own start: \
         give --approach-lengths-m",
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn design_for_envelope_passes_its_own_envelope_or_names_what_binds() {
    let mut args = vec!["design", "--for-envelope", "--frictions", "0.04:0.12:2"];
    args.extend(ONE_RIDER);
    let v = json(&args);
    // The usual design keys, plus the envelope of the chosen design and the runners-up.
    for k in ["design_speed_m_s", "jump_length_m", "snow_volume_m3", "build_sheet", "takeoff_deg"] {
        assert!(!v[k].is_null(), "{k} missing");
    }
    assert_eq!(f(&v["envelope"], "pass_fraction"), 1.0);
    assert!(!v["alternatives"].as_array().unwrap().is_empty());
    // A choice on the edge of the searched grid says that the grid limits it, in
    // `search.at_search_edges` and as a warning each (the default grid's shorter
    // start, three quarters of the approach, is the cheapest here).
    let edges = v["search"]["at_search_edges"].as_array().unwrap();
    let warnings: Vec<&str> = v["warnings"].as_array().unwrap().iter().filter_map(Value::as_str).collect();
    assert!(edges.iter().any(|e| e["variable"] == "approach_length_m" && e["lowest"] == true), "{edges:?}");
    for e in edges {
        let name = e["variable"].as_str().unwrap();
        assert!(
            warnings.iter().any(|w| w.contains(name) && w.contains("the search box limits")),
            "no warning for {name}: {warnings:?}"
        );
    }
    // Re-run the chosen design's envelope through `envelope design`: it passes.
    let takeoff = format!("{}", f(&v, "takeoff_deg"));
    let efh = format!("{}", f(&v, "efh_m"));
    let radius = format!("{}", f(&v, "transition_radius_m"));
    let length = format!("{}", f(&v, "approach_length_m"));
    let pop = format!("{}", v["alternatives"][0]["design_pop_m_s"].as_f64().unwrap());
    let mut again = vec![
        "envelope",
        "design",
        "--takeoff-deg",
        &takeoff,
        "--efh-m",
        &efh,
        "--radius-m",
        &radius,
        "--approach-length-m",
        &length,
        "--design-pop-m-s",
        &pop,
        "--frictions",
        "0.04:0.12:2",
        "--friction-range",
        "0.04,0.12",
        "--cda-range-m2",
        "0.557,0.557",
    ];
    again.extend(ONE_RIDER);
    let e = json(&again);
    assert_eq!(f(&e, "pass_fraction"), 1.0, "{e}");
    // A snow budget no jump meets: exit 2, naming the budget and by how much.
    let mut tight = args.clone();
    tight.extend(["--snow-budget-m3", "10"]);
    fails(&tight, "the snow budget binds");
    fails(&["design", "--for-envelope", "--approach-lengths-m", "50:100:3"], "--approach-lengths-m");
    fails(&["design", "--for-envelope", "--snow-budget-m3", "-5"], "--snow-budget-m3");
    // A snow depth over its limit: by how much, against which limit, and that flag to change.
    fails(
        &["design", "--max-snow-depth-m", "1"],
        "m more than the space box's snow-depth limit of 1 m: enlarge the space box by that much",
    );
    fails(&["design", "--max-snow-depth-m", "1"], "(the input to change: --max-snow-depth-m)");
    // The warning names the flag that widens the grid, and the grid is the user's:
    // a one-value start (the top of the site) has no start edge, and the search
    // tries exactly the grid given (2 angles × 1 EFH × 1 radius × 1 start).
    assert!(warnings.iter().any(|w| w.contains("widen it with --search-approach-fractions")), "{warnings:?}");
    let mut narrow = args.clone();
    narrow.extend([
        "--search-takeoff-deg",
        "20:25:2",
        "--search-efh-m",
        "1",
        "--search-radii-m",
        "22.5",
        "--search-approach-fractions",
        "1",
    ]);
    let v = json(&narrow);
    assert_eq!(v["search"]["tried"], 2, "{}", v["search"]);
    // The one radius given is the one built, in place of the default radial-limit transition.
    assert_eq!(f(&v, "transition_radius_m"), 22.5);
    assert_eq!(v["search"]["radii_m"], serde_json::json!([22.5]));
    let t = f(&v, "takeoff_deg");
    assert!((t - 20.0).abs() < 1e-9 || (t - 25.0).abs() < 1e-9, "{t}");
    assert!((f(&v, "efh_m") - 1.0).abs() < 1e-12);
    let edges = v["search"]["at_search_edges"].as_array().unwrap();
    assert!(edges.iter().all(|e| e["variable"] == "takeoff_deg"), "{edges:?}");
    // Bad grids: exit 2 naming the flag; too many designs; only with --for-envelope.
    fails(&["design", "--for-envelope", "--search-takeoff-deg", "20:90:3"], "--search-takeoff-deg");
    fails(&["design", "--for-envelope", "--search-approach-fractions", "0:1:3"], "--search-approach-fractions");
    fails(&["design", "--for-envelope", "--search-takeoff-lengths-m", "4:80:3"], "--search-takeoff-lengths-m");
    fails(&["design", "--search-takeoff-lengths-m", "4:8:2"], "--for-envelope");
    fails(
        &["design", "--for-envelope", "--search-efh-m", "0.5:1:100", "--search-takeoff-deg", "10:30:100"],
        "at most 2000",
    );
    fails(&["design", "--search-efh-m", "1"], "--for-envelope");
    // The space's flags mean nothing to a single design: refused, not ignored.
    fails(&["design", "--frictions", "nan"], "--frictions");
    fails(&["design", "--pops-m-s", "-1:1:3"], "--pops-m-s describes the envelope's parameter space");
    fails(&["report", "design", "--json", "--masses-kg", "abc"], "--masses-kg");
    fails(&["report", "design", "--json", "--for-envelope"], "--for-envelope");
}

/// The chosen design comes with the commands that rebuild it (`rebuild`) and
/// its envelope over the space searched (`rebuild_envelope`): its design
/// rider is the space's fastest (here ρ 0.85, not the 0.9 default), so the
/// design's printed values alone rebuilt a slower design, which failed the
/// envelope it was chosen on.
#[test]
fn design_for_envelope_prints_the_commands_that_rebuild_and_verify_it() {
    let space = ["--frictions", "0.04:0.12:2", "--cdas-m2", "0.279:0.836:2", "--pops-m-s", "-1:1.2:2"];
    let mut args = vec!["design", "--for-envelope", "--json", "--lateral-speeds-m-s", "0", "--search-efh-m", "1"];
    args.extend(["--search-takeoff-deg", "12.5:17.5:2"]);
    args.extend(space);
    let v = json(&args);
    let words = |key: &str| -> Vec<String> {
        v[key]
            .as_array()
            .unwrap_or_else(|| panic!("{key} missing"))
            .iter()
            .map(|w| w.as_str().unwrap().to_string())
            .collect()
    };
    let (rebuild, verify) = (words("rebuild"), words("rebuild_envelope"));
    // Without --search-takeoff-lengths-m each takeoff is sized to the straight time.
    assert!(v["search"]["takeoff_lengths_m"].is_null());
    assert!((f(&v, "takeoff_length_m") / f(&v, "design_speed_m_s") - 0.3).abs() < 1e-6);
    assert!(rebuild.contains(&"--air-density-kg-m3=0.85".to_string()), "{rebuild:?}");
    assert!(rebuild.contains(&"--straight-takeoff-s=0.3".to_string()), "{rebuild:?}");
    // `design` on the rebuild is the chosen design, to the bit.
    let mut again: Vec<&str> = rebuild.iter().map(String::as_str).collect();
    again.push("--json");
    let d = json(&again);
    for k in ["design_speed_m_s", "snow_volume_m3", "jump_length_m", "transition_radius_m", "takeoff_length_m"] {
        assert_eq!(f(&d, k), f(&v, k), "{k}");
    }
    // Its envelope over the space searched: the same cases, all passing.
    let mut env = vec!["envelope"];
    env.extend(verify.iter().map(String::as_str));
    env.push("--json");
    let e = json(&env);
    assert_eq!(e["cases"], v["envelope"]["cases"]);
    assert_eq!(f(&e, "pass_fraction"), 1.0, "{e}");
    // Without its design rider the design is slower: the flags matter.
    again.retain(|w| !w.starts_with("--air-density-kg-m3"));
    assert!(f(&json(&again), "design_speed_m_s") < f(&v, "design_speed_m_s") - 0.01);
    // A longer straight takeoff asked for: the rebuild sizes to it too.
    let mut longer = args.clone();
    longer.extend(["--straight-takeoff-s", "0.45"]);
    let l = json(&longer);
    let mut again: Vec<String> =
        l["rebuild"].as_array().unwrap().iter().map(|w| w.as_str().unwrap().to_string()).collect();
    assert!(again.contains(&"--straight-takeoff-s=0.45".to_string()), "{again:?}");
    again.push("--json".into());
    let d = json(&again.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(f(&d, "takeoff_length_m"), f(&l, "takeoff_length_m"));
    // Held to an EFH no design meets, the search names the limit that would let
    // one pass, as the flag to give; with that flag it passes.
    let mut strict = args.clone();
    strict.extend(["--criterion-m", "0.3"]);
    let o = parkjump(&strict);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    let value =
        err.split("(--criterion-m ").nth(1).and_then(|t| t.split(')').next()).unwrap_or_else(|| panic!("{err}"));
    assert!(value.parse::<f64>().unwrap() > 0.3, "{err}");
    let mut relaxed = args.clone();
    relaxed.extend(["--criterion-m", value]);
    assert_eq!(f(&json(&relaxed)["envelope"], "pass_fraction"), 1.0);
}

/// `design --for-envelope --search-radii-m` searches those radii whatever the
/// default transition; without it, the transition sized to the radial limit.
#[test]
fn design_for_envelope_searches_the_radii_given() {
    let mut base = vec!["design", "--for-envelope", "--frictions", "0.04:0.12:2", "--search-efh-m", "1"];
    base.extend(["--search-takeoff-deg", "15:25:2", "--search-approach-fractions", "1"]);
    base.extend(ONE_RIDER);
    // No radii, no --radius-m: one transition per candidate, sized to the 2 g radial limit.
    let v = json(&base);
    assert_eq!(v["search"]["tried"], 2, "{}", v["search"]);
    assert!(v["search"]["radii_m"].is_null(), "{}", v["search"]);
    assert_eq!(v["search"]["transition"]["circular_radial_limit"]["max_radial_g"], 2.0);
    let sized = f(&v, "transition_radius_m");
    // The radii given: 2 angles × 2 radii, and the chosen radius is one of them.
    let mut radii = base.clone();
    radii.extend(["--search-radii-m", "25:40:2"]);
    let v = json(&radii);
    assert_eq!(v["search"]["tried"], 4, "{}", v["search"]);
    assert_eq!(v["search"]["radii_m"], serde_json::json!([25.0, 40.0]));
    let r = f(&v, "transition_radius_m");
    assert!(r == 25.0 || r == 40.0, "chose R = {r} m, not a searched radius (the sized one is {sized} m)");
    assert_eq!(v["inputs"]["search_radii_m"], "25:40:2");
    // A lower radial limit sizes the default transition to it: a larger radius that passes.
    let mut gentle = base.clone();
    gentle.extend(["--radial-limit-g", "1.5"]);
    let v = json(&gentle);
    assert!(f(&v, "transition_radius_m") > sized * 1.2, "{} vs {sized}", f(&v, "transition_radius_m"));
    let radial = v["criteria"].as_array().unwrap().iter().find(|c| c["name"] == "transition radial acceleration v²/R");
    assert_eq!(radial.unwrap()["limit"], 1.5, "the chosen design's checklist");
    assert_eq!(v["envelope"]["limits"]["radial_limit_g"], 1.5);
    assert_eq!(f(&v["envelope"], "pass_fraction"), 1.0);
    // A clothoid transition is sized by its g limit: with radii, refused naming both flags.
    fails(
        &["design", "--for-envelope", "--transition-max-g", "3", "--search-radii-m", "20:30:2"],
        "--search-radii-m searches circular transitions, and --transition-max-g",
    );
    // The count is the library's, the design pops (0 and the default top pop, 1.2) and
    // the radii included: 20 × 20 × 2 × 3 = 2400 designs.
    fails(
        &[
            "design",
            "--for-envelope",
            "--search-takeoff-deg",
            "10:30:20",
            "--search-efh-m",
            "0.5:1:20",
            "--search-approach-fractions",
            "1",
            "--search-radii-m",
            "20:30:3",
        ],
        "2400 designs, at most 2000",
    );
}

/// `design --for-envelope --build-sheet` writes the chosen design's build
/// sheet, as `design --build-sheet` writes a design's, and nothing on a failure.
#[test]
fn design_for_envelope_writes_the_chosen_designs_build_sheet() {
    let dir = fresh_dir("fe-build-sheet");
    let sheet = dir.join("fe_b.csv");
    let sheet_arg = sheet.to_str().unwrap();
    let mut args = vec!["design", "--for-envelope", "--frictions", "0.04:0.12:2", "--build-sheet", sheet_arg];
    args.extend(["--search-takeoff-deg", "12.5:17.5:2", "--search-approach-fractions", "1"]);
    args.extend(ONE_RIDER);
    let v = json(&args);
    let body = csv_body(&sheet);
    let header = body.lines().next().unwrap();
    assert!(header.starts_with("station_along_slope_m,x_m,ground_y_m,surface_y_m"), "{header}");
    let row = |landmark: &str| -> Vec<f64> {
        let line = body
            .lines()
            .find(|l| l.rsplit(',').next().unwrap().split('+').any(|m| m == landmark))
            .unwrap_or_else(|| panic!("no {landmark} row in {body}"));
        line.split(',').take(6).map(|c| c.parse().unwrap()).collect()
    };
    // The chosen design's lip and transition, to the centimetre (the lip is station 0).
    let lip = row("lip");
    assert_eq!(lip[0], 0.0);
    assert!((lip[1] - v["lip_m"][0].as_f64().unwrap()).abs() < 0.006, "{lip:?} vs {}", v["lip_m"]);
    assert!((lip[3] - v["lip_m"][1].as_f64().unwrap()).abs() < 0.006, "{lip:?} vs {}", v["lip_m"]);
    assert!((row("transition_start")[1] - f(&v, "transition_start_x_m")).abs() < 0.006);
    let landing = row("design_landing_point");
    assert!((landing[1] - lip[1] - f(&v, "jump_length_m")).abs() < 0.02, "{landing:?}");
    // Not the spec's own design (takeoff 25°): its lip is elsewhere.
    let plain = json(&["design", "--json"]);
    assert!((plain["lip_m"][0].as_f64().unwrap() - lip[1]).abs() > 0.5, "{}", plain["lip_m"]);
    // The warnings of the run are in its header, as for every CSV.
    let text = std::fs::read_to_string(&sheet).unwrap();
    let warnings = v["warnings"].as_array().unwrap();
    assert!(warnings.iter().all(|w| text.contains(w.as_str().unwrap())), "{warnings:?}");
    // A failed search (the budget binds) writes no file; a bad stake fails before the search.
    std::fs::remove_file(&sheet).unwrap();
    let mut tight = args.clone();
    tight.extend(["--snow-budget-m3", "10"]);
    fails(&tight, "the snow budget binds");
    assert!(!sheet.exists());
    let mut bad_stake = args.clone();
    bad_stake.extend(["--stake", "nowhere"]);
    fails(&bad_stake, "--stake");
    assert!(!sheet.exists());
    // Never over an input file.
    let spec = dir.join("jump.toml");
    std::fs::write(&spec, "slope_deg = 15\n").unwrap();
    let spec_arg = spec.to_str().unwrap();
    fails(&["design", "--for-envelope", "--spec", spec_arg, "--build-sheet", spec_arg], "jump.toml");
    assert_eq!(std::fs::read_to_string(&spec).unwrap(), "slope_deg = 15\n");
    std::fs::remove_dir_all(&dir).ok();
}

/// `design --straight-takeoff-s T` sizes the takeoff to T at the design speed
/// (L = T v, the checklist's own formula), so its checklist passes the line
/// and warns of nothing about it; it used to build 0.3 s whatever T, and
/// fail. `--for-envelope` sizes its candidates the same way (it found none
/// passing at 0.5 s: "straight_takeoff binds ... 0.300 s against 0.500 s").
#[test]
fn design_sizes_the_straight_takeoff_to_the_time_asked() {
    let mut lengths = Vec::new();
    for t in ["0.3", "0.5", "0.8"] {
        let v = json(&["design", "--straight-takeoff-s", t, "--json"]);
        let t: f64 = t.parse().unwrap();
        let (l, speed) = (f(&v, "takeoff_length_m"), f(&v, "design_speed_m_s"));
        // The search settles L to 1e-8 m: the closed form to 1e-6 m.
        assert!((l - t * speed).abs() < 1e-6, "{t} s: {l} m at {speed} m/s");
        let c = v["criteria"].as_array().unwrap().iter().find(|c| c["name"] == "straight takeoff at the design speed");
        let c = c.unwrap();
        assert_eq!((c["limit"].as_f64(), c["pass"].as_bool()), (Some(t), Some(true)), "{c}");
        let warnings: Vec<&str> = v["warnings"].as_array().unwrap().iter().filter_map(Value::as_str).collect();
        assert!(!warnings.iter().any(|w| w.contains("straight takeoff")), "{warnings:?}");
        assert_eq!(v["inputs"]["effective"]["straight_takeoff_s"], t, "{}", v["inputs"]["effective"]);
        lengths.push(l);
    }
    assert!(lengths[0] < lengths[1] && lengths[1] < lengths[2], "{lengths:?}");
    // With the design speed given, at that speed.
    let v = json(&["design", "--straight-takeoff-s", "0.5", "--design-speed-m-s", "18", "--json"]);
    assert!((f(&v, "takeoff_length_m") - 9.0).abs() < 1e-9, "{}", f(&v, "takeoff_length_m"));
    // The search's chosen design meets the time in every case of its envelope.
    let mut args = vec!["design", "--for-envelope", "--frictions", "0.04:0.12:2", "--search-efh-m", "1"];
    args.extend(["--search-takeoff-deg", "15:25:2", "--search-approach-fractions", "1", "--straight-takeoff-s", "0.5"]);
    args.extend(ONE_RIDER);
    let v = json(&args);
    assert_eq!(f(&v["envelope"], "pass_fraction"), 1.0, "{}", v["envelope"]);
    let (l, speed) = (f(&v, "takeoff_length_m"), f(&v, "design_speed_m_s"));
    assert!((l - 0.5 * speed).abs() < 1e-6, "{l} m at {speed} m/s");
}

/// `design` and `report design` hold the checklist to --criterion-m,
/// --radial-limit-g and --straight-takeoff-s, as `analyze` holds its own.
#[test]
fn design_checklist_uses_the_limits_given() {
    let line = |v: &Value, name: &str| -> Value {
        v["criteria"].as_array().unwrap().iter().find(|c| c["name"] == name).cloned().unwrap()
    };
    // The default: the USTPC 1.5 m, which this design's largest EFH, 1.44 m, meets.
    let v = json(&["report", "design", "--json"]);
    let efh = line(&v, "EFH along the landing");
    assert_eq!((efh["limit"].as_f64(), efh["pass"].as_bool()), (Some(1.5), Some(true)), "{efh}");
    let value = f(&efh, "value");
    assert!((value - 1.44).abs() < 0.01, "{efh}");
    // A 0.5 m criterion: the report's checklist checks 1.44 m against it, and it fails.
    let v = json(&["report", "design", "--criterion-m", "0.5", "--json"]);
    let efh = line(&v, "EFH along the landing");
    assert_eq!((efh["limit"].as_f64(), efh["pass"].as_bool()), (Some(0.5), Some(false)), "{efh}");
    assert!((f(&efh, "value") - value).abs() < 1e-9, "{efh}");
    let warnings: Vec<&str> = v["warnings"].as_array().unwrap().iter().filter_map(Value::as_str).collect();
    assert!(warnings.iter().any(|w| w.contains("EFH along the landing: 1.44 m > 0.50 m")), "{warnings:?}");
    // `design`: the three limits, each in its line; the default transition sized to 1.5 g.
    let args = ["design", "--criterion-m", "1", "--radial-limit-g", "1.5", "--straight-takeoff-s", "0.4", "--json"];
    let v = json(&args);
    let radial = line(&v, "transition radial acceleration v²/R");
    assert_eq!((radial["limit"].as_f64(), radial["pass"].as_bool()), (Some(1.5), Some(true)), "{radial}");
    assert!(f(&radial, "value") <= 1.5 * 1.001 && f(&radial, "value") > 1.4, "{radial}");
    // The default takeoff is sized to the 0.4 s asked, so it passes its line.
    let straight = line(&v, "straight takeoff at the design speed");
    assert_eq!((straight["limit"].as_f64(), straight["pass"].as_bool()), (Some(0.4), Some(true)), "{straight}");
    let efh = line(&v, "EFH along the landing");
    assert_eq!((efh["limit"].as_f64(), efh["pass"].as_bool()), (Some(1.0), Some(false)), "{efh}");
    let warnings: Vec<&str> = v["warnings"].as_array().unwrap().iter().filter_map(Value::as_str).collect();
    assert!(!warnings.iter().any(|w| w.contains("straight takeoff")), "{warnings:?}");
    // A takeoff length given is built as given and checked against the time asked.
    let mut given = args.to_vec();
    given.extend(["--takeoff-length-m", "4"]);
    let straight = line(&json(&given), "straight takeoff at the design speed");
    assert_eq!(straight["pass"].as_bool(), Some(false), "4 m at about 16 m/s is 0.25 s: {straight}");
    // The text output warns the same, under its table.
    let o = parkjump(&args[..args.len() - 1]);
    assert!(o.status.success());
    let warned = format!("WARNING: EFH along the landing: {:.2} m > 1.00 m", f(&efh, "value"));
    assert!(String::from_utf8_lossy(&o.stdout).contains(&warned), "{warned}");
    // The HTML report's checklist shows the limit given.
    let dir = fresh_dir("design-limits-report");
    let html = dir.join("r.html");
    let o = parkjump(&["report", "design", "--criterion-m", "0.5", "--out", html.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(page.contains("within 0.5 m"), "no 0.5 m column in the stations table");
    let at = page.find("EFH along the landing</td>").expect("the checklist's EFH line");
    let checklist_line = &page[at..at + 200];
    assert!(checklist_line.contains("1.44 m") && checklist_line.contains("≤ 0.500 m"), "{checklist_line}");
    assert!(checklist_line.contains("FAIL"), "{checklist_line}");
    std::fs::remove_dir_all(&dir).ok();
    // Out of range: refused, naming the flag.
    fails(&["design", "--criterion-m", "-1"], "--criterion-m");
    fails(&["report", "design", "--radial-limit-g", "0", "--json"], "--radial-limit-g");
}

/// Word flags are checked when parsed, even when no file is read.
#[test]
fn word_flags_are_checked_without_a_file() {
    fails(&["design", "--format", "abc"], "--format");
    fails(&["design", "--file-units", "yards"], "--file-units");
    fails(&["fly", "--speed-m-s", "12", "--takeoff-deg", "20", "--units", "furlong"], "--units");
    // The accepted spellings still work.
    let v = json(&["design", "--no-drag", "--units", "ft", "--format", "distance-angle", "--json"]);
    assert!(v["design_speed_m_s"].as_f64().unwrap() > 0.0);
}

#[test]
fn envelope_bad_input_names_the_flag() {
    fails(&["envelope", "tabletop", "--rider-heights-m", "0.5:4:2"], "--rider-heights-m");
    fails(&["envelope", "tabletop", "--pops-m-s", "a:1:3"], "--pops-m-s");
    fails(&["envelope", "tabletop", "--frictions", "0.04:0.12:0"], "--frictions");
    for n in ["1e9", "-1", "2.5"] {
        let range = format!("0.04:0.12:{n}");
        fails(&["envelope", "tabletop", "--frictions", &range], "must be a whole number from 1 to 100000");
    }
    fails(&["envelope", "tabletop", "--pops-m-s", "-2.6:1.2:1"], "--pops-m-s: '-2.6:1.2:1' asks for 1 value");
    // Equal ends with several values: N identical cases, refused (one parser for every range flag).
    fails(
        &["envelope", "tabletop", "--frictions", "0.04:0.04:3"],
        "--frictions: '0.04:0.04:3' asks for 3 values, but LO and HI are equal (0.04); give one value",
    );
    fails(&["sweep", "--takeoff-deg", "20", "--speeds-m-s", "10:10:2"], "--speeds-m-s: '10:10:2'");
    fails(&["design", "--for-envelope", "--search-efh-m", "1:1:4"], "--search-efh-m: '1:1:4' asks for 4 values");
    // A range given high end first is the same range (a start schedule read
    // 150 m "to" 100 m, with other marked starts).
    let schedule = |lengths: &str| {
        let v = json(&[
            "envelope",
            "tabletop",
            "--frictions",
            "0.12:0.04:3",
            "--approach-lengths-m",
            lengths,
            "--pops-m-s",
            "0",
            "--lateral-speeds-m-s",
            "0",
            "--rider-heights-m",
            "0",
            "--cdas-m2",
            "0.557",
            "--air-densities-kg-m3",
            "0.9",
            "--lift-drag-ratios",
            "0",
            "--json",
            "--quiet",
        ]);
        (v["start_schedule"].clone(), v["single_start"].clone(), v["space"].clone())
    };
    let (down, up) = (schedule("150:30:25"), schedule("30:150:25"));
    assert_eq!(down, up);
    for s in up.0.as_array().unwrap() {
        assert!(f(s, "approach_length_low_m") <= f(s, "approach_length_high_m"), "{s}");
    }
    fails(&["envelope", "tabletop", "--map", "pop,friction"], "--map");
    fails(&["envelope", "tabletop", "--approach-lengths-m", "0:100:3"], "--approach-lengths-m");
    fails(&["design", "--frictions", "0.04:0.1:2"], "--for-envelope");
    fails(
        &["envelope", "profile", "no-such-file.csv", "--takeoff-deg", "20", "--speeds-m-s", "8:14:3"],
        "no-such-file",
    );
}

/// Issue 11.1: one self-contained HTML report with provenance, checklist, figures, stations, assumptions.
#[test]
fn report_design_and_analyze_are_self_contained_html() {
    let d = fresh_dir("report");
    let out = d.join("design.html");
    let o = parkjump(&["report", "design", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let html = std::fs::read_to_string(&out).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>") && html.trim_end().ends_with("</html>"));
    // Self-contained: inline SVG and CSS, nothing loaded from elsewhere.
    assert!(html.contains("<svg") && html.contains("<style>"));
    for bad in ["<script", "<link", "src=", "href=", "@import", "url(http"] {
        assert!(!html.contains(bad), "report loads something: {bad}");
    }
    for needed in [
        "parkjump version",
        "date (UTC)",
        "command line",
        "EFH along the landing",
        "straight takeoff at the design speed",
        "transition radial acceleration",
        "inversion",
        "approach length vs distance to 80 % of terminal speed",
        "landing width",
        "PASS",
        "Eq. 20",
        "Build sheet",
        "short steep drop",
        "Appendix: effective inputs",
    ] {
        assert!(html.contains(needed), "no '{needed}' in the design report");
    }
    // The same as data.
    let v = json(&["report", "design", "--json"]);
    let criteria = v["criteria"].as_array().unwrap();
    assert!(criteria.len() >= 7);
    for c in criteria {
        for k in ["name", "value", "limit", "unit", "pass"] {
            assert!(c.get(k).is_some(), "{c}");
        }
    }
    assert!(v["parkjump_version"].is_string() && v["inputs"].is_object());

    let survey = d.join("survey.csv");
    std::fs::write(&survey, SURVEY).unwrap();
    let out = d.join("analyze.html");
    let o = parkjump(&[
        "report",
        "analyze",
        survey.to_str().unwrap(),
        "--takeoff-deg",
        "20",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let html = std::fs::read_to_string(&out).unwrap();
    // The survey's SHA-256, as `sha256sum` prints it.
    use sha2::Digest as _;
    let sha: String = sha2::Sha256::digest(SURVEY.as_bytes()).iter().map(|b| format!("{b:02x}")).collect();
    assert!(html.contains(&sha), "no SHA-256 {sha}");
    assert!(html.contains("survey.csv") && html.contains("not assessed"));
    let v = json(&["report", "analyze", survey.to_str().unwrap(), "--takeoff-deg", "20", "--json"]);
    let efh = v["criteria"].as_array().unwrap().iter().find(|c| c["name"] == "EFH along the landing").unwrap();
    assert_eq!(efh["limit"], 1.5);
    assert_eq!(efh["pass"], Value::Bool(f(efh, "value") <= 1.5));
    // Without --out or --json: exit 2 naming the flag.
    fails(&["report", "design"], "--out");
}

/// Issue 11.3: the groomer's build sheet.
#[test]
fn build_sheet_is_staked_along_the_slope_to_the_centimetre() {
    let d = fresh_dir("buildsheet");
    let path = d.join("sheet.csv");
    let o = parkjump(&["design", "--build-sheet", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let body = csv_body(&path);
    let mut lines = body.lines();
    assert_eq!(
        lines.next().unwrap(),
        "station_along_slope_m,x_m,ground_y_m,surface_y_m,snow_depth_m,width_m,part,landmark"
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert!(rows.len() > 50);
    let mut lips = 0;
    for r in &rows {
        for cell in &r[..6] {
            assert!(!cell.starts_with("-0.00"), "{r:?}");
            let (_, decimals) = cell.split_once('.').unwrap_or_else(|| panic!("{r:?}"));
            assert_eq!(decimals.len(), 2, "not to the centimetre: {r:?}");
        }
        if r[7].split('+').any(|m| m == "lip") {
            lips += 1;
            assert_eq!(r[0], "0.00", "the lip is the default stake");
        }
        // Regular stations every 1 m along the slope from the stake.
        if r[7].is_empty() {
            let s: f64 = r[0].parse().unwrap();
            assert!((s - s.round()).abs() < 1e-9, "{r:?}");
        }
        let (g, s, depth): (f64, f64, f64) = (r[2].parse().unwrap(), r[3].parse().unwrap(), r[4].parse().unwrap());
        assert!((s - g - depth).abs() <= 0.011, "{r:?}");
    }
    assert_eq!(lips, 1);
    for m in ["transition_start", "takeoff_start", "landing_start", "design_landing_point", "bucket", "run_out"] {
        assert!(rows.iter().any(|r| r[7].split('+').any(|x| x == m)), "no {m} row");
    }
    // From the start of the approach, in feet: the foot of the takeoff is 100 m = 328.08 ft up the slope.
    let o = parkjump(&["design", "--build-sheet", path.to_str().unwrap(), "--stake", "start", "--units", "ft"]);
    assert!(o.status.success());
    let body = csv_body(&path);
    assert!(body.starts_with("station_along_slope_ft,x_ft,ground_y_ft,surface_y_ft,snow_depth_ft,width_ft,"));
    let first: Vec<&str> = body.lines().nth(1).unwrap().split(',').collect();
    assert_eq!((first[0], first[7]), ("328.08", "transition_start"));
    fails(&["design", "--build-sheet", path.to_str().unwrap(), "--stake", "middle"], "--stake");
    fails(&["design", "--station-step", "0", "--build-sheet", path.to_str().unwrap()], "--station-step");
}

/// Issue 11.4: --units ft reaches tables, CSV headers and figure axes; JSON stays SI.
#[test]
fn feet_reach_tables_csv_headers_and_figures() {
    let d = fresh_dir("feet");
    let survey = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/survey-ft.csv");
    let (csv, svg) = (d.join("s.csv"), d.join("s.svg"));
    let o = parkjump(&[
        "analyze",
        survey.to_str().unwrap(),
        "--takeoff-deg",
        "20",
        "--units",
        "ft",
        "--csv",
        csv.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table = String::from_utf8_lossy(&o.stdout);
    assert!(table.contains("x (ft)") && table.contains("takeoff (mph)") && table.contains("EFH (ft)"), "{table}");
    assert!(csv_body(&csv).starts_with("x_ft,y_ft,takeoff_speed_mph,impact_speed_mph,landing_angle_deg,efh_ft,"));
    let fig = std::fs::read_to_string(&svg).unwrap();
    assert!(fig.contains("x from the lip (ft)") && !fig.contains("x from the lip (m)"));
    // The design: speeds in mph, the drawing in feet; its JSON in SI.
    let o = parkjump(&["design", "--units", "ft", "--svg", svg.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&o.stdout).contains(" mph"));
    assert!(std::fs::read_to_string(&svg).unwrap().contains("x from the start of the approach (ft)"));
    let o = parkjump(&["design", "--units", "ft", "--csv", csv.to_str().unwrap()]);
    assert!(o.status.success());
    assert!(csv_body(&csv).starts_with("x_ft,ground_y_ft,surface_y_ft,snow_depth_ft,pitch_deg"));
    let si = json(&["design", "--json"]);
    let ft = json(&["design", "--units", "ft", "--json"]);
    assert_eq!(f(&si, "design_speed_m_s"), f(&ft, "design_speed_m_s"));
}

fn example(name: &str) -> String {
    format!("{}/../../examples/{name}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn analyze_sparse_gapped_surveys_with_a_band() {
    // Four points 7–20 m apart (refused before): the straight landing's EFH
    // is Eq. 14 (drag-free); every station has its band and nearest point; each gap is
    // a warning naming its extent.
    let v = json(&["analyze", &example("survey-4-points.csv"), "--takeoff-deg", "20", "--no-drag", "--json"]);
    let t = 30f64.to_radians().tan();
    for s in v["stations"].as_array().unwrap() {
        let x = f(s, "x_m");
        let e14 = parkjump::impact::efh_eq14_m(x, -1.5 - t * x, -t, 20f64.to_radians()).unwrap();
        // The file's heights are rounded to 0.1 mm: 1e-3 m of EFH covers it.
        assert!((f(s, "efh_m") - e14).abs() < 1e-3, "x = {x}");
        assert!(f(s, "efh_low_m") <= f(s, "efh_m") && f(s, "efh_m") <= f(s, "efh_high_m"));
        assert!(f(s, "nearest_survey_point_m") >= 0.0);
    }
    let sv = &v["survey"];
    assert_eq!(sv["points"], 4);
    assert!((f(&sv["largest_gap"], "length_m") - 20.0).abs() < 1e-9);
    for k in ["median_spacing_m", "estimated_noise_m", "max_residual_m", "survey_sigma_m"] {
        assert!(sv[k].is_number(), "survey.{k} in {sv}");
    }
    assert!(sv["smoothing"]["chosen_by"].is_string() && sv["farthest_points"].is_array() && sv["extent"].is_object());
    let w: Vec<&str> = v["warnings"].as_array().unwrap().iter().filter_map(Value::as_str).collect();
    assert!(w.iter().any(|w| w.contains("20.00 m gap") && w.contains("x = 10.00 m to 30.00 m")), "{w:?}");
    assert_eq!(w.iter().filter(|w| w.contains(" gap in the landing")).count(), 3, "{w:?}");
    // --survey-sigma-m is honoured and reported; a bad one exits 2 naming it.
    let v = json(&[
        "analyze",
        &example("survey-4-points.csv"),
        "--takeoff-deg",
        "20",
        "--survey-sigma-m",
        "0.05",
        "--json",
    ]);
    assert_eq!(f(&v["survey"], "survey_sigma_m"), 0.05);
    fails(
        &["analyze", &example("survey-4-points.csv"), "--takeoff-deg", "20", "--survey-sigma-m", "-1"],
        "--survey-sigma-m",
    );
}

#[test]
fn analyze_says_what_it_assumed_of_a_survey_that_starts_past_the_lip_repeats_an_x_or_has_a_ramp() {
    let warnings = |v: &Value| -> Vec<String> {
        v["warnings"].as_array().unwrap().iter().filter_map(Value::as_str).map(String::from).collect()
    };
    // The landing surveyed from 8 m past the lip: a gap or step, said (fly and
    // envelope profile said it; analyze did not), and no station before it.
    let gap = temp_file("analyze-gap.csv", "x,y\n8,-1\n10,-2.1547\n14,-4.4641\n20,-7.9282\n30,-13.6017\n");
    let v = json(&["analyze", gap.to_str().unwrap(), "--takeoff-deg", "20", "--json"]);
    assert!(warnings(&v).iter().any(|w| w.contains("starts 8.00 m past the lip") && w.contains("no EFH")), "{v}");
    assert!(v["stations"].as_array().unwrap().iter().all(|s| f(s, "x_m") >= 8.0));
    // A 1 m step surveyed as its top and foot at one x (rows 4 and 5 of the
    // file): merged to the mean, which is now said, with the row.
    let step = temp_file("analyze-step.csv", "x,y\n0,0\n2,-0.6\n4,-1.2\n4,-2.2\n6,-3.3\n8,-4.4\n10,-5.5\n12,-6.6\n");
    let v = json(&["analyze", step.to_str().unwrap(), "--takeoff-deg", "20", "--json"]);
    let w = warnings(&v);
    assert!(w.iter().any(|w| w.contains("the 2 points at x = 4.00 m differ in height by 1.000 m")), "{w:?}");
    let d = &v["survey"]["widest_duplicate"];
    assert_eq!((d["row"].as_u64(), d["points"].as_u64()), (Some(4), Some(2)), "{d}");
    assert!((f(d, "spread_m") - 1.0).abs() < 1e-12 && (f(d, "mean_y_m") + 1.7).abs() < 1e-12, "{d}");
    // Two shots 5 mm apart at one x are within a 1 cm survey's error: no word.
    let shots = temp_file("analyze-shots.csv", "x,y\n0,0\n2,-0.6\n2,-0.605\n4,-1.2\n6,-2.3\n8,-3.4\n10,-4.5\n");
    let v = json(&["analyze", shots.to_str().unwrap(), "--takeoff-deg", "20", "--json"]);
    assert!(!warnings(&v).iter().any(|w| w.contains("differ in height")), "{v}");
    assert!((f(&v["survey"]["widest_duplicate"], "spread_m") - 0.005).abs() < 1e-12);
    // Points before the lip are the takeoff ramp: the text says how many.
    let ramp = temp_file("analyze-ramp.csv", "x,y\n-3,-1\n-1,-0.36\n0,0\n2,-0.6\n4,-1.2\n6,-2.3\n8,-3.4\n10,-4.5\n");
    let o = parkjump(&["analyze", ramp.to_str().unwrap(), "--takeoff-deg", "20"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("2 points before the lip (x < 0), read as the takeoff ramp"), "{text}");
    // A survey in site elevations whose first point is just past the lip:
    // no station can be reached; refused (it printed an empty analysis, exit 0).
    let site: String = std::iter::once("x,y\n".to_string())
        .chain((1..=80).map(|i| format!("{},{}\n", 0.5 * i as f64, 2000.0 - 0.5 * (i - 1) as f64 * 0.57735)))
        .collect();
    let site = temp_file("analyze-site.csv", &site);
    fails(
        &["analyze", site.to_str().unwrap(), "--takeoff-deg", "20"],
        "no station of the surveyed landing can be reached",
    );
    fails(&["analyze", site.to_str().unwrap(), "--takeoff-deg", "20"], "--takeoff-x-m and --takeoff-y-m");
    let out = fresh_dir("analyze-site").join("site.html");
    let out = out.to_str().unwrap();
    fails(&["report", "analyze", site.to_str().unwrap(), "--takeoff-deg", "20", "--out", out], "can be reached");
    assert!(!std::path::Path::new(out).exists(), "a report was written after the failure");
    // Snow rising 2 m over the first 4 m past a 20° lip: every path starts
    // inside it (it reported a soft-landing zone 8 m behind it).
    let wall: String = ["x,y\n0,0\n4,2\n5,2\n6,2\n".to_string()]
        .into_iter()
        .chain((1..=60).map(|i| format!("{},{}\n", 6.0 + 0.5 * i as f64, 2.0 - 0.5 * i as f64 * 0.57735)))
        .collect();
    let wall = temp_file("analyze-wall.csv", &wall);
    fails(&["analyze", wall.to_str().unwrap(), "--takeoff-deg", "20"], "hits the snow earlier, upstream of it");
}

#[test]
fn analyze_enz_equals_the_xy_survey() {
    // The tabletop as easting, northing, elevation on a 137° line with ±2 cm
    // of cross-track scatter: the fitted line's azimuth and scatter are
    // reported, and the EFH equals that of the same points as x,y to 1 cm.
    let enz = json(&[
        "analyze",
        &example("survey-enz.csv"),
        "--format",
        "enz",
        "--lip-row",
        "16",
        "--takeoff-deg",
        "20",
        "--no-drag",
        "--json",
    ]);
    let pr = &enz["survey"]["projection"];
    assert!((f(pr, "azimuth_deg") - 137.0).abs() < 0.05, "{pr}");
    // ±2 cm off the true line; measured from the fitted one.
    assert!(f(pr, "cross_track_max_m") <= 0.025 && pr["fitted"] == true, "{pr}");
    // The same points as x,y (along the line, elevation − the lip's).
    let text = std::fs::read_to_string(example("survey-enz.csv")).unwrap();
    let rows: Vec<(f64, f64, f64)> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('e'))
        .map(|l| {
            let c: Vec<f64> = l.split(',').map(|v| v.parse().unwrap()).collect();
            (c[0], c[1], c[2])
        })
        .collect();
    let (e0, n0, z0) = rows[15];
    let az = 137f64.to_radians();
    let xy: String =
        rows.iter().map(|&(e, n, z)| format!("{},{}\n", (e - e0) * az.sin() + (n - n0) * az.cos(), z - z0)).collect();
    let path = temp_file("enz-as-xy.csv", &xy);
    let plain = json(&["analyze", path.to_str().unwrap(), "--takeoff-deg", "20", "--no-drag", "--json"]);
    let (a, b) = (enz["stations"].as_array().unwrap(), plain["stations"].as_array().unwrap());
    assert_eq!(a.len(), b.len());
    for (s, t) in a.iter().zip(b) {
        if let (Some(x), Some(y)) = (s["efh_m"].as_f64(), t["efh_m"].as_f64()) {
            assert!((x - y).abs() < 0.01, "x = {}: {x} vs {y}", f(s, "x_m"));
        }
    }
    fails(
        &["analyze", &example("survey-enz.csv"), "--format", "enz", "--lip-row", "999", "--takeoff-deg", "20"],
        "--lip-row",
    );
    fails(&["analyze", &example("survey-4-points.csv"), "--format", "enz", "--takeoff-deg", "20"], "elevation");
}

#[test]
fn analyze_an_inclinometer_survey_whose_lip_is_not_the_first_reading() {
    // Reading 9 is the lip: its angle is the takeoff angle, the readings
    // before it are the ramp (drawn as surveyed, used for the inversion), the
    // landing rises past the lip on a rounded top and is not refused.
    let d = fresh_dir("dirtjump");
    let svg = d.join("dirt.svg");
    let v = json(&[
        "analyze",
        &example("dirt-jump-inclinometer.csv"),
        "--format",
        "distance-angle",
        "--lip-row",
        "9",
        "--json",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!((f(&v, "takeoff_deg") - 20.0).abs() < 1e-9);
    assert_eq!(v["survey"]["lip_row"], 9);
    assert_eq!(v["survey"]["ramp_points"], 8);
    assert!(v["inversion"].is_object());
    assert!(v["stations"].as_array().unwrap().iter().filter(|s| f(s, "x_m") > 4.0).all(|s| s["efh_m"].is_number()));
    let figure = std::fs::read_to_string(&svg).unwrap();
    assert!(figure.contains("takeoff ramp (surveyed)") && figure.contains("EFH range over the plausible surfaces"));
}

#[test]
fn inversion_of_a_whole_jump_survey_uses_the_ramp() {
    // The tabletop example surveys ramp, deck and landing: the takeoff angle
    // is the ramp's 20°, not the −20.8° the deck bent it to.
    let v = json(&[
        "inversion",
        "--profile",
        &example("survey-tabletop.csv"),
        "--takeoff-speed-m-s",
        "10",
        "--landing-deg",
        "30",
        "--jump-distance-m",
        "10",
        "--json",
    ]);
    assert!((f(&v, "takeoff_deg") - 20.0).abs() < 0.05, "{}", v["takeoff_deg"]);
}

// ---- Random flag combinations against the binary (issue 8.7) ----

/// A small deterministic generator (xorshift64*), so a failing combination
/// is reproducible from the printed arguments without a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A value for a flag of range [lo, hi]: mostly inside (ends included),
/// sometimes just outside, sometimes absurd.
fn random_value(rng: &mut Rng, lo: f64, hi: f64) -> String {
    match rng.below(20) {
        0 => "nan".into(),
        1 => "inf".into(),
        2 => "-1e308".into(),
        3 => "1e-308".into(),
        4 => "abc".into(),
        5 => format!("{}", lo - (hi - lo) * 0.01 - 1e-3),
        6 => format!("{}", hi + (hi - lo) * 0.01 + 1e-3),
        7 => format!("{lo}"),
        8 => format!("{hi}"),
        _ => format!("{:.4}", lo + (hi - lo) * rng.unit()),
    }
}

/// The release binary, as issue 8.7 asks the random flags to be run against
/// (built once per test run: `cargo build --release --bin parkjump`, a no-op
/// when `.ci/run` has built it already or nothing changed, so it is never
/// stale). Under `cargo test --release` it is the binary under test itself.
fn release_binary() -> PathBuf {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    BUILT
        .get_or_init(|| {
            let under_test = PathBuf::from(env!("CARGO_BIN_EXE_parkjump"));
            let profile_dir = under_test.parent().expect("the binary's folder");
            if profile_dir.file_name().is_some_and(|n| n == "release") {
                return under_test;
            }
            let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
            let status = Command::new(cargo)
                .args(["build", "--release", "--bin", "parkjump", "-p", "parkjump-cli"])
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .env("CARGO_TARGET_DIR", profile_dir.parent().expect("the target folder"))
                .status()
                .expect("run cargo build --release");
            assert!(status.success(), "cargo build --release --bin parkjump failed");
            let release = profile_dir.parent().unwrap().join("release").join(under_test.file_name().unwrap());
            assert!(release.is_file(), "no release binary at {}", release.display());
            release
        })
        .clone()
}

/// Whether a refusal names what to change: a flag as typed (`--x`) or a
/// file (the spec, survey or output path).
fn names_a_flag_or_file(message: &str, args: &[String]) -> bool {
    let typed = |a: &String| a.starts_with("--") && message.contains(a.as_str());
    let file = |a: &String| a.contains('/') && message.contains(a.as_str());
    args.iter().any(|a| typed(a) || file(a))
        || message.split(|c: char| !(c.is_ascii_alphanumeric() || c == '-')).any(|w| {
            w.len() > 2
                && w.starts_with("--")
                && w[2..].chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
        })
}

/// Text that only a leaked Rust value would print.
fn leaks_internals(text: &str) -> Option<&'static str> {
    ["panicked", "Some(", "None", "Arc {", "Err(", "Ok(", "::", "RUST_BACKTRACE", "NaN", "inf "]
        .into_iter()
        .find(|n| text.contains(n))
}

#[test]
fn random_flag_combinations_exit_0_with_finite_output_or_2_with_a_message() {
    let rider: &[(&str, f64, f64)] = &[
        ("--mass-kg", 10.0, 300.0),
        ("--cda-m2", 0.0, 2.0),
        ("--friction", 0.0, 1.0),
        ("--lift-drag-ratio", 0.0, 1.0),
        ("--wind-m-s", -60.0, 60.0),
        ("--air-density", 0.3, 2.0),
    ];
    type Flags = &'static [(&'static str, f64, f64)];
    let commands: &[(&[&str], Flags)] = &[
        (
            &["fly", "--speed-m-s", "12", "--takeoff-deg", "20"],
            &[
                ("--speed-m-s", 1.0, 60.0),
                ("--takeoff-deg", 1.0, 60.0),
                ("--pop-m-s", -3.0, 3.0),
                ("--lateral-m-s", -10.0, 10.0),
                ("--lip-height-m", 0.0, 20.0),
                ("--deck-m", 0.0, 100.0),
                ("--landing-deg", 0.0, 60.0),
                ("--landing-length-m", 0.1, 2000.0),
                ("--max-flight-time-s", 0.1, 600.0),
            ],
        ),
        (
            &["takeoff", "--approach-deg", "15", "--takeoff-deg", "20", "--radius-m", "15"],
            &[
                ("--approach-deg", 0.5, 45.0),
                ("--takeoff-deg", 1.0, 60.0),
                ("--radius-m", 1.0, 200.0),
                ("--takeoff-length-m", 0.0, 50.0),
                ("--approach-length-m", 0.1, 2000.0),
            ],
        ),
        (
            &["approach", "--slope-deg", "15", "--length-m", "100"],
            &[
                ("--slope-deg", 0.5, 45.0),
                ("--length-m", 0.1, 2000.0),
                ("--start-speed-m-s", 0.0, 60.0),
                ("--sample-m", 0.01, 100.0),
            ],
        ),
        (
            &["tabletop", "--takeoff-deg", "20"],
            &[
                ("--takeoff-deg", 1.0, 60.0),
                ("--lip-height-m", 0.0, 20.0),
                ("--deck-m", 0.0, 100.0),
                ("--landing-deg", 0.0, 60.0),
                ("--landing-length-m", 0.1, 2000.0),
                ("--spacing-m", 0.01, 100.0),
                ("--criterion-m", 0.05, 5.0),
                ("--pop-m-s", -3.0, 3.0),
                ("--max-takeoff-speed-m-s", 1.0, 100.0),
            ],
        ),
        (
            &[
                "inversion",
                "--takeoff-speed-m-s",
                "12",
                "--takeoff-deg",
                "20",
                "--landing-deg",
                "30",
                "--jump-distance-m",
                "10",
            ],
            &[
                ("--takeoff-speed-m-s", 1.0, 60.0),
                ("--radius-m", 1.0, 200.0),
                ("--takeoff-deg", 1.0, 60.0),
                ("--landing-deg", 0.0, 60.0),
                ("--jump-distance-m", 0.1, 500.0),
                ("--straight-length-m", 0.0, 50.0),
                ("--warn-deg", 1.0, 360.0),
                ("--danger-deg", 1.0, 360.0),
            ],
        ),
        (
            &["efh-surface", "--takeoff-deg", "20", "--efh-m", "1", "--end-x-m", "20", "--end-y-m", "-8", "--no-drag"],
            &[
                ("--takeoff-deg", 1.0, 60.0),
                ("--efh-m", 0.05, 5.0),
                ("--end-x-m", 0.1, 500.0),
                ("--end-y-m", -500.0, 500.0),
                ("--spacing-m", 0.01, 100.0),
                ("--buildable-deg", 5.0, 60.0),
            ],
        ),
        (
            &["design", "--no-drag"],
            &[
                ("--slope-deg", 0.5, 45.0),
                ("--approach-length-m", 0.1, 2000.0),
                ("--takeoff-deg", 1.0, 60.0),
                ("--efh-m", 0.05, 5.0),
                ("--radius-m", 1.0, 200.0),
                ("--buildable-deg", 5.0, 60.0),
                ("--bucket-max-g", 1.2, 10.0),
                ("--takeoff-width-m", 0.1, 50.0),
                ("--design-pop-m-s", -3.0, 3.0),
            ],
        ),
        (
            &["sweep", "--takeoff-deg", "20", "--speeds-m-s", "8:16:5"],
            &[
                ("--takeoff-deg", 1.0, 60.0),
                ("--criterion-m", 0.05, 5.0),
                ("--lip-height-m", 0.0, 20.0),
                ("--deck-m", 0.0, 100.0),
                ("--landing-deg", 0.0, 60.0),
            ],
        ),
    ];
    let dir = fresh_dir("random");
    let seed = std::env::var("PARKJUMP_FUZZ_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(0x9E37_79B9_7F4A_7C15);
    let mut rng = Rng(seed);
    let binary = release_binary();
    let (mut ok, mut refused) = (0, 0);
    let mut unnamed = Vec::new();
    for case in 0..300 {
        let (base, flags) = commands[case % commands.len()];
        let mut args: Vec<String> = base.iter().map(|s| s.to_string()).collect();
        for _ in 0..1 + rng.below(3) {
            let (flag, lo, hi) = flags[rng.below(flags.len())];
            // Drop an earlier value of the same flag so clap does not refuse a repeat.
            if let Some(i) = args.iter().position(|a| a == flag) {
                args.drain(i..i + 2);
            }
            args.push(flag.into());
            args.push(random_value(&mut rng, lo, hi));
        }
        if rng.below(3) == 0 {
            let (flag, lo, hi) = rider[rng.below(rider.len())];
            if !(flag == "--cda-m2" && args.iter().any(|a| a == "--no-drag")) {
                args.push(flag.into());
                args.push(random_value(&mut rng, lo, hi));
            }
        }
        let csv = dir.join(format!("case{case}.csv"));
        let writes_csv = matches!(base[0], "tabletop" | "efh-surface" | "design" | "sweep") && rng.below(2) == 0;
        if writes_csv {
            args.push("--csv".into());
            args.push(csv.to_str().unwrap().into());
        }
        let json_out = rng.below(2) == 0;
        if json_out {
            args.push("--json".into());
        }
        let child = Command::new(&binary)
            .args(&args)
            .env_remove("RUST_BACKTRACE")
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // Never a hang: every combination answers within a minute (the
        // output is read by a thread, so a full pipe cannot block it).
        let pid = child.id();
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || tx.send(child.wait_with_output()));
        let o = match rx.recv_timeout(std::time::Duration::from_secs(60)) {
            Ok(o) => o.unwrap(),
            Err(_) => {
                let _ = Command::new("kill").arg(pid.to_string()).status();
                panic!("{args:?} did not finish within 60 s");
            }
        };
        let (out, err) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
        match o.status.code() {
            Some(0) => {
                ok += 1;
                assert!(err.is_empty(), "{args:?}: exit 0 with stderr {err}");
                if json_out {
                    let v: Value =
                        serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: bad JSON ({e}): {out}"));
                    assert!(v["warnings"].is_array() && v["parkjump_version"].is_string(), "{args:?}");
                } else if let Some(leak) = leaks_internals(&out) {
                    panic!("{args:?}: '{leak}' in the output:\n{out}");
                }
                if writes_csv {
                    let text = std::fs::read_to_string(&csv).unwrap_or_else(|e| panic!("{args:?}: no CSV: {e}"));
                    assert!(!text.contains("NaN") && !text.contains("inf"), "{args:?}: non-finite cell in the CSV");
                }
            }
            Some(2) => {
                refused += 1;
                assert!(err.starts_with("error: "), "{args:?}: stderr does not start with 'error: ': {err}");
                assert!(err.lines().next().unwrap_or("").len() > 12, "{args:?}: no message: {err}");
                if let Some(leak) = leaks_internals(&err) {
                    panic!("{args:?}: '{leak}' in the message: {err}");
                }
                assert!(!csv.exists(), "{args:?}: a file was written by a failed command");
                // Every refusal names what to change, physics ones ("no solution", the rider stops) too.
                if !names_a_flag_or_file(&err, &args) {
                    unnamed.push(format!("{args:?}\n    {}", err.trim()));
                }
            }
            other => panic!("{args:?}: exit code {other:?}; stderr: {err}"),
        }
    }
    assert!(unnamed.is_empty(), "{} refusals name no flag or file:\n{}", unnamed.len(), unnamed.join("\n"));
    // Both outcomes are exercised.
    assert!(ok > 60 && refused > 60, "{ok} succeeded, {refused} refused");
}

#[test]
fn random_spec_files_exit_0_or_2_naming_the_key_and_file() {
    // Spec reading (issue 8.7): TOML files with random keys and values, in
    // range, out of range, NaN/inf (TOML has them), wrong types and unknown keys.
    let keys: &[(&str, f64, f64)] = &[
        ("slope_deg", 0.5, 45.0),
        ("approach_length_m", 0.1, 2000.0),
        ("start_height_m", 0.1, 500.0),
        ("takeoff_deg", 1.0, 60.0),
        ("efh_m", 0.05, 5.0),
        ("radius_m", 1.0, 200.0),
        ("bucket_max_g", 1.2, 10.0),
        ("buildable_deg", 5.0, 60.0),
        ("takeoff_width_m", 0.1, 50.0),
        ("design_pop_m_s", -3.0, 3.0),
        ("station_step", 0.05, 50.0),
    ];
    let d = fresh_dir("specs");
    let mut rng = Rng(0xD1B5_4A32_D192_ED03);
    for case in 0..40 {
        let mut text = String::new();
        let mut used = Vec::new();
        for _ in 0..1 + rng.below(3) {
            let (key, lo, hi) = keys[rng.below(keys.len())];
            if used.contains(&key) {
                continue;
            }
            used.push(key);
            let value = match rng.below(12) {
                0 => "nan".to_string(),
                1 => "inf".to_string(),
                2 => "\"steep\"".to_string(),
                3 => format!("{:e}", hi * 1e6 + 1.0),
                _ => format!("{:.3}", lo + (hi - lo) * rng.unit()),
            };
            text.push_str(&format!("{key} = {value}\n"));
        }
        if rng.below(8) == 0 {
            text.push_str("slop_deg = 15\n");
        }
        let spec = d.join(format!("spec{case}.toml"));
        std::fs::write(&spec, &text).unwrap();
        let out = d.join(format!("out{case}.csv"));
        let o = parkjump(&["design", "--no-drag", "--spec", spec.to_str().unwrap(), "--csv", out.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        match o.status.code() {
            Some(0) => assert!(csv_body(&out).starts_with("x_m,"), "{text}"),
            Some(2) => {
                assert!(err.starts_with("error: ") && !err.contains("panicked"), "{text}: {err}");
                assert!(!out.exists(), "{text}: a file was written by a failed command");
                // A bad value in the file is reported with the file's name.
                if text.contains("nan") || text.contains("inf") || text.contains("steep") || text.contains("slop_deg") {
                    assert!(err.contains(&format!("spec{case}.toml")), "{text}: {err}");
                }
            }
            other => panic!("{text}: exit {other:?}: {err}"),
        }
    }
}

/// Issue 8.1: a negative value after a space (`--friction -0.1`, `-inf`, a
/// list starting with a minus) reaches the flag's own range message on every
/// command, not clap's "unexpected argument '-0' found".
#[test]
fn negative_values_after_a_space_name_their_flag() {
    fails(&["approach", "--slope-deg", "15", "--length-m", "40", "--friction", "-0.1"], "--friction");
    fails(&["approach", "--slope-deg", "15", "--length-m", "40", "--cda-m2", "-2e-06"], "--cda-m2");
    fails(&["fly", "--speed-m-s", "10", "--takeoff-deg", "20", "--mass-kg", "-inf"], "--mass-kg");
    fails(&["design", "--start-height-m", "-inf"], "--start-height-m");
    fails(&["tabletop", "--takeoff-deg", "20", "--sweep", "deck", "--values", "-1,2"], "--values");
    let o = parkjump(&["fly", "--speed-m-s", "10", "--takeoff-deg", "20", "--pop-m-s", "-1", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // Without --sweep, --values would be ignored: it is an error instead.
    fails(&["tabletop", "--takeoff-deg", "20", "--values", "nan"], "--sweep");
}

/// Issue 8.1: tiny values inside their ranges print readably (no 300-digit
/// expansions), in metres and in feet, and build a profile.
#[test]
fn tiny_values_print_readably() {
    for args in [
        &["tabletop", "--takeoff-deg", "20", "--lip-height-m", "1e-308"][..],
        &["fly", "--speed-m-s", "10", "--takeoff-deg", "20", "--pop-m-s", "1e-308"],
        &[
            "takeoff",
            "--approach-deg",
            "15",
            "--takeoff-deg",
            "20",
            "--radius-m",
            "15",
            "--approach-length-m",
            "30",
            "--takeoff-length-m",
            "1e-308",
        ],
    ] {
        for units in ["m", "ft"] {
            let mut a = args.to_vec();
            a.extend(["--units", units]);
            let o = parkjump(&a);
            let text = String::from_utf8_lossy(&o.stdout).to_string() + &String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(0), "{a:?}: {text}");
            assert!(!text.contains("0000000000"), "{a:?}: {text}");
            assert!(!text.contains("Line {"), "{a:?}: {text}");
        }
    }
    fails(&["design", "--station-step", "1e-308"], "got 1e-308 m");
}

/// Issue 8: a file that is not a survey is quoted back short, and a value
/// no survey can hold is refused before it overflows a row count.
#[test]
fn absurd_survey_cells_are_refused_readably() {
    let long = temp_file("long-cell.csv", &format!("x_m,y_m\n{},2\n", "1".repeat(100_000)));
    let o = parkjump(&["analyze", long.to_str().unwrap(), "--takeoff-deg", "20"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2));
    assert!(err.len() < 200 && err.contains("100000 characters"), "{err}");
    let huge = temp_file("huge-values.csv", "x_m,y_m\n0,0\n1e308,-1e308\n");
    for args in [
        &["analyze", huge.to_str().unwrap(), "--takeoff-deg", "20"][..],
        &["approach", "--profile", huge.to_str().unwrap()],
    ] {
        let o = parkjump(args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("row 3, column 1") && !err.contains("inf") && !err.contains("NaN"), "{args:?}: {err}");
    }
}

/// Issue 8.4: `report design --spec s.toml --out s.toml` refuses to overwrite
/// the spec, and the commands' own output flags, which the report does not
/// write, are refused rather than silently ignored.
#[test]
fn report_refuses_its_inputs_and_unwritten_outputs() {
    let spec = temp_file("report-spec.toml", "slope_deg = 15\n");
    let s = spec.to_str().unwrap();
    fails(&["report", "design", "--spec", s, "--out", s], "input file");
    assert_eq!(std::fs::read_to_string(&spec).unwrap(), "slope_deg = 15\n");
    let out = spec.with_file_name("report-unwritten.html");
    let o = out.to_str().unwrap();
    fails(&["report", "design", "--out", o, "--build-sheet", "b.csv"], "--build-sheet");
    fails(&["report", "design", "--out", o, "--csv", "c.csv"], "--csv");
    fails(
        &[
            "report",
            "analyze",
            "../../examples/survey-tabletop.csv",
            "--takeoff-deg",
            "20",
            "--out",
            o,
            "--svg",
            "s.svg",
        ],
        "--svg",
    );
    assert!(!out.exists());
}

/// Issue 8: spec-file type errors in the user's words, not Rust's (`f64`).
#[test]
fn spec_type_errors_name_no_rust_types() {
    for (text, key) in [
        ("slope_deg = \"15\"\n", "slope_deg"),
        ("friction_range = 0.04\n", "friction_range"),
        ("efh_m = [1]\n", "efh_m"),
    ] {
        let p = temp_file("typed-spec.toml", text);
        let o = parkjump(&["design", "--spec", p.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{text}: {err}");
        assert!(err.contains(key) && !err.contains("f64") && !err.contains("sequence"), "{text}: {err}");
    }
}

/// An output in a missing directory: the reason once, not twice, with the flag.
#[test]
fn unwritable_output_says_why_once() {
    let o = parkjump(&["approach", "--slope-deg", "15", "--length-m", "40", "--csv", "/nonexistent-dir/a.csv"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.matches("does not exist").count(), 1, "{err}");
    assert!(err.contains("--csv: cannot write '/nonexistent-dir/a.csv'"), "{err}");
}

/// An output file that cannot be created is refused before the run: exit 2
/// naming the flag and the path, nothing on stdout, no file (envelope printed
/// its whole table, then failed to write the file).
#[test]
fn envelope_and_design_search_check_their_output_paths_first() {
    let d = fresh_dir("output-paths");
    let plain = d.join("plain.txt");
    std::fs::write(&plain, "x\n").unwrap();
    let missing = d.join("no-such-dir").join("f.csv");
    let under_file = plain.join("f.svg");
    let (m, u) = (missing.to_str().unwrap(), under_file.to_str().unwrap());
    let mut space = vec!["--frictions", "0.04:0.12:2"];
    space.extend(&ONE_RIDER[..12]);
    let with = |head: &[&'static str], tail: &[&str]| -> Vec<String> {
        head.iter().chain(&space).chain(tail).map(|s| s.to_string()).collect()
    };
    let search = ["design", "--for-envelope", "--search-takeoff-deg", "20", "--search-efh-m", "1"];
    for (args, flag, path) in [
        (with(&["envelope", "tabletop"], &["--csv", m]), "--csv", m),
        (with(&["envelope", "tabletop"], &["--map", "pop_m_s,friction", "--svg", u]), "--svg", u),
        (with(&["envelope", "design"], &["--json", "--csv", m]), "--csv", m),
        (with(&search, &["--build-sheet", m]), "--build-sheet", m),
        (with(&search, &["--json", "--build-sheet", u]), "--build-sheet", u),
    ] {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = parkjump(&a);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{a:?}: {err}");
        assert!(err.contains(&format!("{flag}: cannot write '{path}'")), "{a:?}: {err}");
        assert!(o.stdout.is_empty(), "{a:?} printed: {}", String::from_utf8_lossy(&o.stdout));
    }
    assert!(!missing.exists() && !missing.parent().unwrap().exists());
    assert_eq!(std::fs::read_to_string(&plain).unwrap(), "x\n");
    let names: Vec<_> = std::fs::read_dir(&d).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names, ["plain.txt"]);
}

#[test]
fn fly_into_a_survey_that_rises_steeper_than_the_takeoff_is_refused_where_it_strikes() {
    // Surveyed through the lip and rising at 45° (then 40°) over a 2 m crest:
    // the path from a 20° lip is under the snow from the lip on. It used to
    // come out past the crest and "land" at x ≈ 19 m within the criterion;
    // now every speed, with drag and without, and in --json, is refused at
    // the lip (x = 0.000 m: the strike begins within 1e-4 m of it), naming
    // the takeoff angle and the lip's position, and writes nothing.
    let survey =
        temp_file("wall-at-the-lip.csv", "x,y\n0,0\n0.2,0.2\n0.5,0.45\n1,0.6\n2,0.7\n4,0.5\n8,-1\n15,-5\n25,-11\n");
    let dir = fresh_dir("wall-at-the-lip");
    let csv = dir.join("path.csv");
    for v in ["8", "12", "16"] {
        for extra in [None, Some("--no-drag"), Some("--json")] {
            let mut args = vec!["fly", "--speed-m-s", v, "--takeoff-deg", "20", "--landing-profile"];
            args.extend([survey.to_str().unwrap(), "--csv", csv.to_str().unwrap()]);
            args.extend(extra);
            fails(&args, "wall-at-the-lip.csv: the surveyed landing rises steeper than the 20° takeoff past the lip");
            fails(&args, "at x = 0.000 m from the lip");
            fails(&args, "check --takeoff-deg against the surveyed slope at the lip");
            fails(&args, "(--takeoff-x-m, --takeoff-y-m)");
            assert!(!csv.exists(), "a refused flight wrote its path");
        }
    }
    // The same survey rising at 15° instead (less than the takeoff) is flown
    // and lands past the crest, coming down onto it from above.
    let gentle = temp_file(
        "gentle-at-the-lip.csv",
        "x,y\n0,0\n0.2,0.0536\n0.5,0.134\n1,0.268\n2,0.45\n4,0.3\n8,-1\n15,-5\n25,-11\n",
    );
    let v = json(&[
        "fly",
        "--speed-m-s",
        "12",
        "--takeoff-deg",
        "20",
        "--landing-profile",
        gentle.to_str().unwrap(),
        "--json",
    ]);
    assert!(f(&v, "landing_x_m") > 4.0, "{v}");
    // `envelope profile` flies mass centres over the survey's offset: at the
    // kinked wall they start inside it (refused per rider height, as before);
    // over a survey leaving the lip at 20° and curving up (y = x tan 20° +
    // 0.15 x² − 0.1 x³, crest at x = 1.7 m) they start on it and go into it:
    // every case fails, with the strike as its reason.
    let curve: String = std::iter::once("x,y\n".to_string())
        .chain((0..=48).map(|i| {
            let x = 0.125 * f64::from(i);
            format!("{x},{:.6}\n", x * 20f64.to_radians().tan() + 0.15 * x * x - 0.1 * x * x * x)
        }))
        .collect();
    let curve = temp_file("curving-up.csv", &curve);
    let e = json(&[
        "envelope",
        "profile",
        curve.to_str().unwrap(),
        "--takeoff-deg",
        "20",
        "--speeds-m-s",
        "8:16:3",
        "--quiet",
        "--json",
    ]);
    for c in e["criteria"].as_array().unwrap() {
        assert_eq!(c["passed"], 0, "{c}");
        let why = c["worst"]["failure"].as_str().unwrap();
        assert!(why.starts_with("the rider's path goes into the surface as it leaves the lip"), "{why}");
    }
}

/// Where `text` (a command's text output with `--units ft`) writes a number
/// in metres: a digit, a space and `m` (`1.5 m`, `8 m/s`, `1020 m³`, not the
/// `m²` of a drag area or a `kg/m³`), or a `(m)`, `(m/s)`, `(m³)` header;
/// the lines of the rebuild commands (`parkjump …`, flags in metres) are
/// left out. Each hit is its line.
fn metres_in_feet_output(text: &str) -> Vec<String> {
    let mut hits = Vec::new();
    for line in text.lines().filter(|l| !l.trim_start().starts_with("parkjump ")) {
        let c: Vec<char> = line.chars().collect();
        let number_in_m = (1..c.len().saturating_sub(1)).any(|i| {
            c[i - 1].is_ascii_digit()
                && c[i] == ' '
                && c[i + 1] == 'm'
                && c.get(i + 2).is_none_or(|&n| n == '³' || !(n.is_alphanumeric() || n == '²'))
        });
        if number_in_m || ["(m)", "(m/s)", "(m³)"].iter().any(|u| line.contains(u)) {
            hits.push(line.to_string());
        }
    }
    hits
}

#[test]
fn metres_in_feet_output_finds_metres_only() {
    for metric in ["EFH 1.50 m", "at 8 m/s", "snow 1020 m³", "x (m)", "pop (m/s)", "R 4 m, then", "x = 3 m"] {
        assert_eq!(metres_in_feet_output(metric).len(), 1, "{metric}");
    }
    for fine in ["C_dA 0.557 m², ρ 0.850 kg/m³", "4.92 ft, 10 mph", "in 3 min", "parkjump design --efh-m=1 1 m"] {
        assert!(metres_in_feet_output(fine).is_empty(), "{fine}");
    }
}

/// The first number of the text line that starts (after spaces) with `first`.
fn number_after(text: &str, first: &str, column: usize) -> f64 {
    let line = text.lines().find(|l| l.trim_start().starts_with(first)).unwrap_or_else(|| panic!("{first}: {text}"));
    let cells: Vec<&str> = line.split_whitespace().collect();
    cells[column].trim_end_matches('*').parse().unwrap_or_else(|_| panic!("{line}"))
}

/// `--units ft`: every length and speed of the envelope commands' and
/// `design --for-envelope`'s text is in feet and mph (the map table's
/// values and headers too; the rebuild command lines keep their flags'
/// metres), and a converted number is its JSON's SI value converted, not a
/// rounded metre value converted.
#[test]
fn envelope_text_in_feet_has_no_metres() {
    const FT: f64 = 1.0 / 0.3048;
    let survey = "../../examples/survey-tabletop.csv";
    let commands: [&[&str]; 4] = [
        &["envelope", "tabletop", "--map", "pop_m_s,friction", "--approach-lengths-m", "30:40:3"],
        &[
            "envelope",
            "design",
            "--approach-lengths-m",
            "30:60:4",
            "--rider-heights-m",
            "0.8:1:3",
            "--map",
            "approach_length_m,rider_height_m",
        ],
        &[
            "envelope",
            "profile",
            survey,
            "--takeoff-deg",
            "20",
            "--speeds-m-s",
            "8:14:4",
            "--map",
            "takeoff_speed_m_s,lift_drag_ratio",
        ],
        &["design", "--for-envelope", "--frictions", "0.04:0.12:2"],
    ];
    for args in commands {
        let mut a = args.to_vec();
        a.extend(["--units", "ft", "--quiet"]);
        let o = parkjump(&a);
        let text = String::from_utf8_lossy(&o.stdout).to_string();
        assert!(o.status.success(), "{a:?}: {}", String::from_utf8_lossy(&o.stderr));
        assert!(text.contains(" ft") && text.contains(" mph"), "{a:?}: {text}");
        let hits = metres_in_feet_output(&text);
        assert!(hits.is_empty(), "{a:?} writes metres with --units ft:\n{}", hits.join("\n"));
        a.push("--json");
        let v = json(&a);
        if args[0] == "envelope" {
            // The map table: headed by the parameters' labels in feet/mph, each
            // value the JSON's in feet.
            let m = &v["maps"][0];
            assert!(!text.contains("pop_m_s") && !text.contains("approach_length_m \\"), "{text}");
            assert!(text.contains("Worst EFH (ft) over "), "{text}");
            let first_y =
                format!("{:.3}", m["y_values"][0].as_f64().unwrap() * if args[1] == "design" { FT } else { 1.0 });
            let (ix, cell) = m["worst_efh_m"][0]
                .as_array()
                .unwrap()
                .iter()
                .enumerate()
                .find_map(|(i, e)| e.as_f64().map(|e| (i, e)))
                .expect("a cell with a value");
            let shown = number_after(&text[text.find("Worst EFH (ft) over").unwrap()..], &first_y, ix + 1);
            assert!((shown - cell * FT).abs() <= 0.005 + 1e-9, "{a:?}: {shown} ft against {cell} m");
        } else {
            let alt = &v["alternatives"][0];
            assert!(text.contains("snow (ft³)"), "{text}");
            let row = text.lines().skip_while(|l| !l.contains("snow (ft³)")).nth(2).unwrap();
            let cells: Vec<f64> = row.split_whitespace().map(|c| c.parse().unwrap()).collect();
            assert!((cells[1] - f(alt, "efh_m") * FT).abs() <= 0.005 + 1e-9, "{row}");
            assert!((cells[6] - f(alt, "snow_volume_m3") * FT.powi(3)).abs() <= 0.5 + 1e-6, "{row}");
        }
    }
}

/// `analyze --units ft`: the farthest survey point's coordinates are in
/// feet, each the JSON's (SI) converted.
#[test]
fn analyze_writes_the_farthest_point_in_feet() {
    let args = ["analyze", "../../examples/survey-tabletop.csv", "--takeoff-deg", "20", "--units", "ft"];
    let o = parkjump(&args);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout).to_string();
    let line = text.lines().find(|l| l.contains("farthest point")).unwrap();
    assert!(metres_in_feet_output(line).is_empty(), "{line}");
    let mut a = args.to_vec();
    a.push("--json");
    let far = &json(&a)["survey"]["farthest_points"][0];
    let want = format!("x = {:.2} ft, y = {:.3} ft", f(far, "x_m") / 0.3048, f(far, "y_m") / 0.3048);
    assert!(line.contains(&want), "{line}: want {want}");
}
