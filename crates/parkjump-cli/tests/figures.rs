//! Visual regression test: every figure parkjump draws (every command's
//! `--svg`, the folder of `reproduce`, the inline figures of `report`) is
//! rendered and compared, element by element, with a reviewed reference SVG
//! in `tests/figures/`. Numbers may differ by [`COORD_TOL_PX`]; everything else
//! (elements, attributes, colours, text) must be identical.
//!
//! A deliberate change is blessed by regenerating the references:
//! `PARKJUMP_BLESS_FIGURES=1 cargo test -p parkjump-cli --test figures`,
//! then looking at each changed figure (`rsvg-convert -o x.png x.svg`)
//! before committing it.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Tolerance on every number of the SVG, px: a quarter pixel, invisible on
/// screen and paper, but above the few hundredths by which coordinates move
/// when the library is built with other features (`cargo test -p` vs
/// `--workspace` sum in a different order).
const COORD_TOL_PX: f64 = 0.25;

/// (reference name, command); `OUT` is replaced by the SVG path. A name
/// ending in `.html` is a report: each of its inline figures is compared
/// with `NAME-N.svg`; a name ending in `/` is a folder of figures, each
/// compared with `NAME-FILE.svg`.
const FIGURES: &[(&str, &[&str])] = &[
    ("envelope", &["envelope", "design", "--map", "pop_m_s,friction", "--svg", "OUT", "--quiet"]),
    ("reproduce/", &["reproduce", "--out", "OUT"]),
    ("report-design.html", &["report", "design", "--out", "OUT"]),
    (
        "report-analyze.html",
        &["report", "analyze", "examples/survey-tabletop.csv", "--takeoff-deg", "20", "--out", "OUT"],
    ),
    ("design", &["design", "--svg", "OUT"]),
    ("analyze", &["analyze", "examples/survey-tabletop.csv", "--takeoff-deg", "20", "--svg", "OUT"]),
    (
        "compare",
        &[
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
            "--buildable-line",
            "--svg",
            "OUT",
        ],
    ),
    ("approach", &["approach", "--slope-deg", "15", "--length-m", "200", "--svg", "OUT"]),
    (
        "takeoff",
        &[
            "takeoff",
            "--approach-deg",
            "15",
            "--takeoff-deg",
            "20",
            "--radius-m",
            "15",
            "--approach-length-m",
            "100",
            "--svg",
            "OUT",
        ],
    ),
    (
        "fly",
        &[
            "fly",
            "--speed-m-s",
            "15",
            "--takeoff-deg",
            "20",
            "--lip-height-m",
            "1.5",
            "--deck-m",
            "9.1",
            "--landing-deg",
            "30",
            "--pop-m-s",
            "1.2",
            "--svg",
            "OUT",
        ],
    ),
    (
        "inversion",
        &[
            "inversion",
            "--takeoff-speed-m-s",
            "7.2",
            "--profile",
            "examples/ramp.csv",
            "--landing-deg",
            "30",
            "--jump-distance-m",
            "7",
            "--svg",
            "OUT",
        ],
    ),
    ("sweep", &["sweep", "--takeoff-deg", "20", "--speeds-m-s", "6:18:25", "--pops-m-s", "-2.6:1.2:9", "--svg", "OUT"]),
    (
        "tabletop",
        &[
            "tabletop",
            "--takeoff-deg",
            "20",
            "--lip-height-m",
            "1.5",
            "--deck-m",
            "9.1",
            "--landing-deg",
            "30",
            "--svg",
            "OUT",
        ],
    ),
    (
        "efh-surface",
        &[
            "efh-surface",
            "--takeoff-deg",
            "25",
            "--efh-m",
            "1.0",
            "--end-x-m",
            "40",
            "--end-y-m",
            "-10",
            "--svg",
            "OUT",
        ],
    ),
];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap()
}

/// An element as compared: its name, its attributes with every number
/// pulled out (compared with a tolerance) and its own text.
#[derive(Debug)]
struct Node {
    name: String,
    attrs: Vec<(String, String, Vec<f64>)>,
    text: String,
}

/// Splits `s` into its non-numeric skeleton (numbers replaced by `#`) and its numbers.
fn numbers(s: &str) -> (String, Vec<f64>) {
    let (mut skel, mut nums, mut cur) = (String::new(), Vec::new(), String::new());
    let flush = |cur: &mut String, skel: &mut String, nums: &mut Vec<f64>| {
        if !cur.is_empty() {
            match cur.parse::<f64>() {
                Ok(v) if cur != "-" && cur != "." => {
                    nums.push(v);
                    skel.push('#');
                }
                _ => skel.push_str(cur),
            }
            cur.clear();
        }
    };
    for c in s.chars() {
        if c.is_ascii_digit() || c == '.' || (c == '-' && cur.is_empty()) {
            cur.push(c);
        } else {
            flush(&mut cur, &mut skel, &mut nums);
            skel.push(c);
        }
    }
    flush(&mut cur, &mut skel, &mut nums);
    (skel, nums)
}

fn nodes(svg: &str) -> Vec<Node> {
    let doc = roxmltree::Document::parse(svg).expect("the figure is well-formed XML");
    doc.descendants()
        .filter(|n| n.is_element())
        .map(|n| {
            let mut attrs: Vec<(String, String, Vec<f64>)> = n
                .attributes()
                .map(|a| {
                    let (skel, nums) = numbers(a.value());
                    (a.name().to_string(), skel, nums)
                })
                .collect();
            attrs.sort_by(|a, b| a.0.cmp(&b.0));
            let text = n.children().filter(|c| c.is_text()).filter_map(|c| c.text()).collect::<String>();
            Node { name: n.tag_name().name().to_string(), attrs, text: text.trim().to_string() }
        })
        .collect()
}

/// The first difference between two figures, if any.
fn difference(reference: &str, actual: &str) -> Option<String> {
    let (r, a) = (nodes(reference), nodes(actual));
    for (i, (x, y)) in r.iter().zip(&a).enumerate() {
        if x.name != y.name || x.text != y.text {
            return Some(format!("element {i}: <{}>{:?} became <{}>{:?}", x.name, x.text, y.name, y.text));
        }
        if x.attrs.len() != y.attrs.len() {
            return Some(format!("element {i} <{}>: attributes {:?} became {:?}", x.name, x.attrs, y.attrs));
        }
        for (p, q) in x.attrs.iter().zip(&y.attrs) {
            let close = p.2.len() == q.2.len() && p.2.iter().zip(&q.2).all(|(u, v)| (u - v).abs() <= COORD_TOL_PX);
            if p.0 != q.0 || p.1 != q.1 || !close {
                return Some(format!(
                    "element {i} <{}>: {}={:?} {:?} became {}={:?} {:?}",
                    x.name, p.0, p.1, p.2, q.0, q.1, q.2
                ));
            }
        }
    }
    (r.len() != a.len()).then(|| format!("{} elements became {}", r.len(), a.len()))
}

/// The figures one command wrote to `out`, each with its reference name.
fn figures_of(name: &str, out: &Path) -> Vec<(String, String)> {
    let read =
        |p: &Path| std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{name}: no figure {}: {e}", p.display()));
    if let Some(stem) = name.strip_suffix('/') {
        let mut files: Vec<PathBuf> = std::fs::read_dir(out)
            .unwrap_or_else(|e| panic!("{name}: no folder: {e}"))
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "svg"))
            .collect();
        files.sort();
        assert!(!files.is_empty(), "{name}: no figures in {}", out.display());
        return files
            .iter()
            .map(|p| (format!("{stem}-{}", p.file_stem().unwrap().to_string_lossy()), read(p)))
            .collect();
    }
    if let Some(stem) = name.strip_suffix(".html") {
        let html = read(out);
        let svgs: Vec<String> = html
            .match_indices("<svg")
            .map(|(i, _)| {
                let end = html[i..].find("</svg>").expect("a closed inline figure") + i + "</svg>".len();
                html[i..end].to_string()
            })
            .collect();
        assert!(!svgs.is_empty(), "{name}: no inline figure");
        return svgs.into_iter().enumerate().map(|(i, s)| (format!("{stem}-{}", i + 1), s)).collect();
    }
    vec![(name.to_string(), read(out))]
}

#[test]
fn every_figure_matches_its_reviewed_reference() {
    let bless = std::env::var_os("PARKJUMP_BLESS_FIGURES").is_some();
    let refs = root().join("crates/parkjump-cli/tests/figures");
    let scratch = std::env::temp_dir().join(format!("parkjump-figures-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).unwrap();
    let mut failures = Vec::new();
    for (name, args) in FIGURES {
        let out = match name {
            n if n.ends_with('/') => scratch.join(n.trim_end_matches('/')),
            n if n.ends_with(".html") => scratch.join(n),
            n => scratch.join(format!("{n}.svg")),
        };
        let _ = std::fs::remove_file(&out);
        let _ = std::fs::remove_dir_all(&out);
        let args: Vec<String> =
            args.iter().map(|a| if *a == "OUT" { out.to_string_lossy().into_owned() } else { a.to_string() }).collect();
        let o = Command::new(env!("CARGO_BIN_EXE_parkjump"))
            .args(&args)
            .current_dir(root())
            .env_remove("RUST_BACKTRACE")
            .output()
            .unwrap();
        assert!(o.status.success(), "{name}: {}", String::from_utf8_lossy(&o.stderr));
        for (reference_name, actual) in figures_of(name, &out) {
            let path = refs.join(format!("{reference_name}.svg"));
            if bless {
                std::fs::create_dir_all(&refs).unwrap();
                std::fs::write(&path, &actual).unwrap();
                continue;
            }
            match std::fs::read_to_string(&path) {
                Err(_) => failures.push(format!("{reference_name}: no reference {}", path.display())),
                Ok(reference) => {
                    if let Some(d) = difference(&reference, &actual) {
                        failures.push(format!("{reference_name}: {d} (new figure in {})", out.display()));
                    }
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "figures differ from their references; look at them, then bless with \
         PARKJUMP_BLESS_FIGURES=1 cargo test -p parkjump-cli --test figures:\n{}",
        failures.join("\n")
    );
}

#[test]
fn comparison_tolerates_rounding_and_nothing_else() {
    let a =
        r##"<svg xmlns="http://www.w3.org/2000/svg"><path d="M1.00 2.00L3.5 4"/><text x="1">EFH 1.5 m</text></svg>"##;
    assert!(difference(a, &a.replace("3.5 4", "3.51 4")).is_none());
    assert!(difference(a, &a.replace("3.5 4", "3.6 4")).is_none());
    assert!(difference(a, &a.replace("3.5 4", "3.8 4")).is_some());
    assert!(difference(a, &a.replace("EFH 1.5 m", "EFH 1.6 m")).is_some());
    assert!(difference(a, &a.replace("<text", "<rect/><text")).is_some());
    assert_eq!(numbers("M1.00 -2.5L3"), ("M# #L#".to_string(), vec![1.0, -2.5, 3.0]));
}
