//! Issue 11.2 and 11.4 over every command, mechanically: every `--json`
//! carries its provenance and names every number's unit the same way
//! everywhere (docs/json.md), and `--units ft` reaches every human output
//! (text, CSV columns, figure axes, the report) with exact conversions.

use super::{example, fresh_dir, parkjump};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;

/// Every command (and form) with the flags of a small, quick run.
fn commands() -> Vec<(&'static str, Vec<String>)> {
    let tabletop = example("survey-tabletop.csv");
    let ramp = example("ramp.csv");
    let owned = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    vec![
        ("approach", owned(&["approach", "--slope-deg", "15", "--length-m", "60"])),
        (
            "takeoff",
            owned(&[
                "takeoff",
                "--approach-deg",
                "15",
                "--takeoff-deg",
                "20",
                "--radius-m",
                "15",
                "--approach-length-m",
                "60",
            ]),
        ),
        ("fly", owned(&["fly", "--speed-m-s", "14", "--takeoff-deg", "20", "--pop-m-s", "0.5"])),
        ("analyze", owned(&["analyze", &tabletop, "--takeoff-deg", "20", "--spacing-m", "1"])),
        (
            "tabletop",
            owned(&[
                "tabletop",
                "--takeoff-deg",
                "20",
                "--spacing-m",
                "1",
                "--approach-deg",
                "15",
                "--radius-m",
                "15",
                "--approach-max-m",
                "60",
            ]),
        ),
        ("tabletop-sweep", owned(&["tabletop", "--takeoff-deg", "20", "--sweep", "deck", "--values", "6,9"])),
        (
            "inversion",
            owned(&[
                "inversion",
                "--takeoff-speed-m-s",
                "7.2",
                "--profile",
                &ramp,
                "--landing-deg",
                "30",
                "--jump-distance-m",
                "7",
            ]),
        ),
        (
            "inversion-radius",
            owned(&[
                "inversion",
                "--takeoff-speed-m-s",
                "9",
                "--radius-m",
                "8",
                "--takeoff-deg",
                "25",
                "--landing-deg",
                "30",
                "--jump-distance-m",
                "9",
                "--straight-length-m",
                "1",
            ]),
        ),
        (
            "design",
            owned(&[
                "design",
                "--slope-deg",
                "15",
                "--approach-length-m",
                "40",
                "--takeoff-deg",
                "25",
                "--efh-m",
                "0.5",
            ]),
        ),
        (
            "compare",
            owned(&[
                "compare",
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
            ]),
        ),
        (
            "efh-surface",
            owned(&[
                "efh-surface",
                "--takeoff-deg",
                "25",
                "--efh-m",
                "1",
                "--end-x-m",
                "30",
                "--end-y-m",
                "-8",
                "--spacing-m",
                "2",
                "--no-drag",
            ]),
        ),
        ("sweep", owned(&["sweep", "--takeoff-deg", "20", "--speeds-m-s", "8:14:3", "--pops-m-s", "-1:1:2"])),
        (
            "envelope-design",
            owned(&[
                "envelope",
                "design",
                "--frictions",
                "0.04:0.12:2",
                "--cdas-m2",
                "0.557",
                "--pops-m-s",
                "0:1:2",
                "--lateral-speeds-m-s",
                "0",
                "--rider-heights-m",
                "0.9",
                "--map",
                "pop_m_s,friction",
                "--quiet",
            ]),
        ),
        (
            "envelope-tabletop",
            owned(&[
                "envelope",
                "tabletop",
                "--frictions",
                "0.04:0.12:2",
                "--approach-lengths-m",
                "40:120:3",
                "--pops-m-s",
                "0",
                "--lateral-speeds-m-s",
                "0",
                "--rider-heights-m",
                "0",
                "--map",
                "approach_length_m,friction",
                "--quiet",
            ]),
        ),
        (
            "envelope-profile",
            owned(&[
                "envelope",
                "profile",
                &tabletop,
                "--takeoff-deg",
                "20",
                "--speeds-m-s",
                "8:14:3",
                "--lateral-speeds-m-s",
                "0",
                "--map",
                "takeoff_speed_m_s,pop_m_s",
                "--quiet",
            ]),
        ),
        (
            "report-design",
            owned(&[
                "report",
                "design",
                "--slope-deg",
                "15",
                "--approach-length-m",
                "40",
                "--takeoff-deg",
                "25",
                "--efh-m",
                "0.5",
            ]),
        ),
        ("report-analyze", owned(&["report", "analyze", &tabletop, "--takeoff-deg", "20", "--spacing-m", "1"])),
    ]
}

/// Whether the command (form) writes a `--csv` (or `design`'s `--build-sheet`).
fn writes_csv(name: &str) -> bool {
    !(name.starts_with("report")
        || name == "tabletop-sweep"
        || name.starts_with("inversion")
        || matches!(name, "takeoff" | "compare"))
}

fn run_ok(args: &[String]) -> std::process::Output {
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    let o = parkjump(&a);
    assert!(o.status.success(), "{a:?} failed: {}", String::from_utf8_lossy(&o.stderr));
    o
}

fn json_of(args: &[String]) -> Value {
    let mut a = args.to_vec();
    a.push("--json".into());
    serde_json::from_slice(&run_ok(&a).stdout).unwrap_or_else(|e| panic!("{a:?}: not JSON: {e}"))
}

/// The keys docs/json.md lists between two marker lines (one per line, `- key: …`).
fn documented(section: &str) -> Vec<String> {
    let doc = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/json.md")).unwrap();
    let start = format!("<!-- {section} -->");
    let body = doc.split(&start).nth(1).unwrap_or_else(|| panic!("docs/json.md has no {start}"));
    let body = body.split("<!-- end -->").next().unwrap();
    body.lines()
        .filter_map(|l| l.trim().strip_prefix("- `"))
        .filter_map(|l| l.split('`').next())
        .map(String::from)
        .collect()
}

/// The unit suffixes every number's key ends in (docs/json.md).
fn has_unit(key: &str, suffixes: &[String]) -> bool {
    suffixes.iter().any(|s| key.ends_with(&format!("_{s}")))
}

fn camel(s: &str) -> bool {
    let mut c = s.chars();
    c.next().is_some_and(|f| f.is_ascii_uppercase())
        && s.chars().all(|ch| ch.is_ascii_alphanumeric())
        && s.chars().skip(1).any(|ch| ch.is_ascii_uppercase())
}

struct Audit<'a> {
    suffixes: &'a [String],
    unitless: &'a [String],
    problems: Vec<String>,
}

impl Audit<'_> {
    fn key_ok(&self, key: &str) -> bool {
        has_unit(key, self.suffixes) || self.unitless.iter().any(|u| u == key)
    }

    /// Every value under `root` (named `name`), held to docs/json.md.
    ///
    /// A work list, not recursion: rustc 1.95 (LLVM 22) miscompiled the
    /// recursive form in release builds. Its IPSCCP pass skips a recursive
    /// call when it propagates argument constants (llvm/llvm-project#219503,
    /// fixed by #219826), so it took `parent` to be the `""` of the outer call
    /// everywhere, and every `min`/`max`/`lo`/`hi`/`count` under a key with a
    /// unit (`ranges.efh_m.max`) was reported as a number without one: 122 in
    /// release, none in debug, the outputs the same.
    /// `audit_accepts_the_documented_forms_and_nothing_else` fails on that.
    fn walk(&mut self, name: &str, root: &Value) {
        // (path, the key holding the value's parent, the value's own key, the value, whether a unit is beside it)
        let mut todo: Vec<(String, String, String, &Value, bool)> =
            vec![(name.to_string(), String::new(), String::new(), root, false)];
        while let Some((path, parent, key, v, unit)) = todo.pop() {
            match v {
                Value::Object(m) => {
                    let unit = unit || m.get("unit").is_some_and(Value::is_string);
                    for (k, x) in m {
                        if k.chars().any(|c| c.is_ascii_uppercase()) {
                            self.problems.push(format!("{path}.{k}: a key with capitals (a Rust name?)"));
                        }
                        if k.ends_with("_rad") {
                            self.problems.push(format!("{path}.{k}: angles are in degrees (`_deg`) at the edge"));
                        }
                        todo.push((format!("{path}.{k}"), key.clone(), k.clone(), x, unit));
                    }
                }
                Value::Array(a) => {
                    for x in a.iter().take(20) {
                        // An array's numbers take its own key's unit (`landing_x_range_m: [lo, hi]`).
                        todo.push((format!("{path}[]"), parent.clone(), key.clone(), x, unit));
                    }
                }
                Value::Number(_) => {
                    let generic = matches!(key.as_str(), "min" | "max" | "lo" | "hi" | "count") && self.key_ok(&parent);
                    let with_unit = matches!(key.as_str(), "value" | "limit" | "margin") && unit;
                    if !(self.key_ok(&key) || generic || with_unit) {
                        self.problems.push(format!("{path}: a number without a unit suffix (docs/json.md)"));
                    }
                }
                Value::String(s) if camel(s) => self.problems.push(format!("{path} = {s:?}: a Rust variant name")),
                _ => {}
            }
        }
        // The work list pops the last pushed first: report in document order.
        self.problems.sort();
    }
}

/// The audit itself, in every profile: the generic children of a key with a
/// unit, `value`/`limit` beside a `unit`, an array under a unit key and the
/// documented unitless keys pass; a bare number, a capital and a `_rad` key
/// do not. (The recursive walk this replaced failed the first in release.)
#[test]
fn audit_accepts_the_documented_forms_and_nothing_else() {
    let suffixes = documented("unit suffixes");
    let unitless = documented("unitless keys");
    let v: Value = serde_json::json!({
        "ranges": {"efh_m": {"min": 0.9, "max": 1.4}},
        "space": {"pop_m_s": {"lo": 0.0, "hi": 1.0, "count": 2}},
        "criteria": [{"name": "efh", "value": 1.2, "limit": 1.5, "unit": "m"}],
        "landing_x_range_m": [3.0, 19.0],
        "cases": 8,
        "wrong": 1.0,
        "nested": {"max": 2.0},
        "Capital_m": 1.0,
        "angle_rad": 0.1,
    });
    let mut audit = Audit { suffixes: &suffixes, unitless: &unitless, problems: Vec::new() };
    audit.walk("t", &v);
    assert_eq!(
        audit.problems,
        [
            "t.Capital_m: a key with capitals (a Rust name?)",
            "t.angle_rad: a number without a unit suffix (docs/json.md)",
            "t.angle_rad: angles are in degrees (`_deg`) at the edge",
            "t.nested.max: a number without a unit suffix (docs/json.md)",
            "t.wrong: a number without a unit suffix (docs/json.md)",
        ]
    );
}

/// Issue 11.2: every `--json` has `parkjump_version`, `inputs` (every flag,
/// defaults included) and `warnings`; every number's key names its unit or is
/// a documented unitless key; no Rust names; one spelling per quantity.
#[test]
fn every_json_has_provenance_and_unit_keys() {
    let suffixes = documented("unit suffixes");
    let unitless = documented("unitless keys");
    let retired = documented("retired spellings");
    assert!(suffixes.len() > 8 && unitless.len() > 8 && !retired.is_empty(), "docs/json.md lists");
    let mut problems = Vec::new();
    let mut takeoff_keys: BTreeMap<String, Vec<&str>> = BTreeMap::new();
    for (name, args) in commands() {
        let v = json_of(&args);
        assert_eq!(v["parkjump_version"], env!("CARGO_PKG_VERSION"), "{name}");
        assert!(v["warnings"].is_array(), "{name}: no warnings list");
        let inputs = v["inputs"].as_object().unwrap_or_else(|| panic!("{name}: no inputs object"));
        // Every flag, defaults included: the rider's effective conditions and the display units at least.
        for k in ["conditions", "units", "mass_kg", "friction", "json"] {
            assert!(inputs.contains_key(k), "{name}: inputs has no {k}");
        }
        assert_eq!(inputs["conditions"]["mass_kg"], 75.0, "{name}: the default mass is an effective input");
        let mut audit = Audit { suffixes: &suffixes, unitless: &unitless, problems: Vec::new() };
        audit.walk(name, &v);
        problems.extend(audit.problems);
        let text = v.to_string();
        for r in &retired {
            if text.contains(&format!("\"{r}\":")) {
                problems.push(format!("{name}: the retired key {r} (docs/json.md gives the one spelling)"));
            }
        }
        for k in ["takeoff_deg", "takeoff_angle_deg"] {
            if v.get(k).is_some() || v["result"].get(k).is_some() {
                takeoff_keys.entry(k.to_string()).or_default().push(name);
            }
        }
    }
    assert!(problems.is_empty(), "{} problems:\n{}", problems.len(), problems.join("\n"));
    assert_eq!(takeoff_keys.keys().collect::<Vec<_>>(), ["takeoff_deg"], "one spelling of the takeoff angle");
}

/// Issue 11.2: every CSV starts with the same provenance as the JSON: the
/// version and command, then `# inputs:` holding the JSON's `inputs`.
#[test]
fn every_csv_header_holds_the_json_provenance() {
    let d = fresh_dir("csv-provenance");
    for (name, args) in commands() {
        let path = d.join(format!("{name}.csv"));
        if !writes_csv(name) {
            continue;
        }
        let csv_flag = if name == "design" { "--build-sheet" } else { "--csv" };
        let mut a = args.clone();
        a.extend([csv_flag.to_string(), path.to_str().unwrap().to_string()]);
        run_ok(&a);
        let text = std::fs::read_to_string(&path).unwrap();
        let mut lines = text.lines();
        let first = lines.next().unwrap();
        assert!(first.starts_with(&format!("# parkjump {} ", env!("CARGO_PKG_VERSION"))), "{name}: {first}");
        let inputs: Value = serde_json::from_str(lines.next().unwrap().strip_prefix("# inputs: ").unwrap()).unwrap();
        let from_json = json_of(&args)["inputs"].clone();
        for (k, x) in from_json.as_object().unwrap() {
            if k != "json" && k != "csv" && k != "build_sheet" {
                assert_eq!(&inputs[k], x, "{name}: CSV and JSON inputs differ at {k}");
            }
        }
    }
}

/// Metric unit symbols left in a human text: a number followed by ` m` or
/// ` m/s`, or an `(m)` / `(m/s)` label. (`m²` of C_dA and `kg/m³` are rider
/// and air parameters, which stay SI.)
fn metric_left(text: &str) -> Vec<String> {
    let c: Vec<char> = text.chars().collect();
    let mut found = Vec::new();
    for i in 2..c.len() {
        let unit_m = c[i] == 'm' && c[i - 1] == ' ' && c[i - 2].is_ascii_digit();
        let next = c.get(i + 1).copied().unwrap_or(' ');
        let bare = !(next.is_alphanumeric() || "²³/_".contains(next));
        let speed = next == '/' && c.get(i + 2) == Some(&'s') && !c.get(i + 3).is_some_and(|x| x.is_alphanumeric());
        if unit_m && (bare || speed) {
            found.push(c[i.saturating_sub(25)..(i + 3).min(c.len())].iter().collect());
        }
    }
    for label in ["(m)", "(m/s)"] {
        if text.contains(label) {
            found.push(label.into());
        }
    }
    found
}

fn csv_table(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    (header, lines.map(|l| l.split(',').map(String::from).collect()).collect())
}

/// Issue 11.4: with `--units ft` no human output of any command keeps a
/// metric length or speed (text, CSV columns, SVG axes and captions, the
/// report), and every CSV number is the metric run's number converted:
/// x_ft = x_m / 0.3048, v_mph = v_m_s / 0.44704.
#[test]
fn feet_reach_every_human_output_and_convert_exactly() {
    let d = fresh_dir("feet-everywhere");
    let mut problems = Vec::new();
    for (name, args) in commands() {
        let has_csv = writes_csv(name);
        let has_svg = !name.starts_with("report") && name != "tabletop-sweep";
        let files = |u: &str| {
            let mut a = args.clone();
            if name.starts_with("report") {
                a.extend(["--out".into(), d.join(format!("{name}-{u}.html")).to_str().unwrap().into()]);
            }
            if has_csv {
                a.extend(["--csv".into(), d.join(format!("{name}-{u}.csv")).to_str().unwrap().into()]);
            }
            if has_svg {
                a.extend(["--svg".into(), d.join(format!("{name}-{u}.svg")).to_str().unwrap().into()]);
            }
            a.extend(["--units".into(), u.into()]);
            // The same survey in both runs: it is in metres.
            if ["analyze", "inversion", "envelope-profile", "report-analyze"].contains(&name) {
                a.extend(["--file-units".into(), "m".into()]);
            }
            a
        };
        let metric = run_ok(&files("m"));
        let feet = run_ok(&files("ft"));
        let text = String::from_utf8_lossy(&feet.stdout);
        for m in metric_left(&text) {
            problems.push(format!("{name} text: {m:?}"));
        }
        assert!(
            String::from_utf8_lossy(&metric.stdout).contains(" m")
                || name == "tabletop-sweep"
                || name.starts_with("report"),
            "{name}: the metric run shows metres"
        );
        if has_svg {
            let svg = std::fs::read_to_string(d.join(format!("{name}-ft.svg"))).unwrap();
            for m in metric_left(&svg) {
                problems.push(format!("{name} SVG: {m:?}"));
            }
        }
        if name.starts_with("report") {
            let html = std::fs::read_to_string(d.join(format!("{name}-ft.html"))).unwrap();
            // The appendix lists the flags as given, in their SI names: leave it out.
            let body = html.split("Appendix: effective inputs").next().unwrap();
            for m in metric_left(body) {
                problems.push(format!("{name} report: {m:?}"));
            }
        }
        if has_csv {
            let (hm, rm) = csv_table(&d.join(format!("{name}-m.csv")));
            let (hf, rf) = csv_table(&d.join(format!("{name}-ft.csv")));
            assert_eq!(rm.len(), rf.len(), "{name}: the same rows in both units");
            for (i, (km, kf)) in hm.iter().zip(&hf).enumerate() {
                let (expect, factor): (String, f64) = if let Some(s) = km.strip_suffix("_m_s") {
                    (format!("{s}_mph"), 1.0 / 0.44704)
                } else if let Some(s) = km.strip_suffix("_m") {
                    (format!("{s}_ft"), 1.0 / 0.3048)
                } else {
                    (km.clone(), 1.0)
                };
                if kf.ends_with("_m") || kf.ends_with("_m_s") {
                    problems.push(format!("{name} CSV column {kf}: metric"));
                }
                if !matches!(km.as_str(), "x_parameter" | "y_parameter") {
                    assert_eq!(kf, &expect, "{name}: column {i}");
                }
                for (a, b) in rm.iter().zip(&rf) {
                    if let (Ok(x), Ok(y)) = (a[i].parse::<f64>(), b[i].parse::<f64>()) {
                        // An envelope map's x and y take the unit of the parameter named beside them.
                        let factor = match (km.as_str(), i.checked_sub(1).map(|j| a[j].as_str())) {
                            ("x" | "y", Some(p)) if p.ends_with("_m_s") => 1.0 / 0.44704,
                            ("x" | "y", Some(p)) if p.ends_with("_m") => 1.0 / 0.3048,
                            _ => factor,
                        };
                        // Exact up to the last bit of the shortest round-trip text.
                        let want = x * factor;
                        assert!(
                            (y - want).abs() <= 1e-12 * want.abs(),
                            "{name} {kf}: {y} is not {x} converted ({want})"
                        );
                    }
                }
            }
        }
    }
    assert!(problems.is_empty(), "{} metric units with --units ft:\n{}", problems.len(), problems.join("\n"));
}

/// The JSON is the same data in either unit (SI keys and values).
#[test]
fn json_stays_si_with_feet() {
    for (name, args) in commands().into_iter().filter(|(n, _)| ["fly", "analyze", "design"].contains(n)) {
        let mut ft = args.clone();
        ft.extend(["--units", "ft", "--file-units", "m"].map(String::from));
        if name != "analyze" {
            ft.truncate(ft.len() - 2);
        }
        let (m, f) = (json_of(&args), json_of(&ft));
        for k in ["efh_m", "max_efh_m", "landing_x_m", "design_speed_m_s", "impact_speed_m_s"] {
            assert_eq!(m.get(k), f.get(k), "{name}: {k}");
        }
        assert_eq!(m["stations"], f["stations"], "{name}");
    }
}
