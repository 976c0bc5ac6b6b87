//! `parkjump serve`: the workbench in a browser. The HTTP side lives in the
//! `parkjump-web` crate; this module is its [`Engine`]: an API call's inputs
//! become this CLI's own flags, the command runs in-process, and the answer is
//! the JSON its `--json` prints, so the API and the CLI cannot drift apart.

use crate::output::capture_json;
use crate::Cli;
use base64::Engine as _;
use clap::{ArgAction, Args, CommandFactory};
use parkjump_web::{Artifact, Engine, InputError, Inputs, Outcome, ServeOptions};
use serde_json::Value;
use std::path::Path;
use std::sync::{Arc, OnceLock};

#[derive(Debug, Args, serde::Serialize)]
pub struct ServeArgs {
    /// Address to listen on. The default, 127.0.0.1, is reachable only from this computer. Any other
    /// address (0.0.0.0, a LAN address) exposes the pages and the API, unauthenticated and over plain
    /// HTTP, to every machine that can reach it: anyone there can run computations on this computer
    #[arg(long, default_value = "127.0.0.1", value_name = "HOST")]
    pub host: String,
    /// Port to listen on; 0 picks a free port (the address is printed: `listening on http://HOST:PORT`)
    #[arg(long, default_value_t = 8080, value_name = "PORT")]
    pub port: u16,
    /// Open the design page in the default browser once listening
    #[arg(long)]
    pub open: bool,
}

pub fn run(a: &ServeArgs) -> anyhow::Result<()> {
    let open = a.open;
    parkjump_web::serve_blocking(Arc::new(CliEngine), &a.host, a.port, &ServeOptions::default(), |url| {
        if open {
            open_browser(url);
        }
    })
    .map_err(|e| anyhow::anyhow!("--host {} --port {}: {e}", a.host, a.port))
}

fn open_browser(url: &str) {
    let opener = if cfg!(target_os = "macos") {
        "open"
    } else if cfg!(windows) {
        "explorer"
    } else {
        "xdg-open"
    };
    if let Err(e) = std::process::Command::new(opener).arg(url).spawn() {
        eprintln!("warning: --open: cannot start {opener} ({e}); open {url} yourself");
    }
}

/// Commands' input files: (the flag's key, the API key's stem). The API takes
/// a file as text under `{stem}_csv`, or an XLSX workbook as base64 under
/// `{stem}_xlsx`. A positional file (the survey of `analyze`) has the stem `survey`.
const INPUT_FILES: &[(&str, &str)] =
    &[("terrain", "terrain"), ("landing_profile", "landing_profile"), ("profile", "profile")];
const POSITIONAL_FILE_STEM: &str = "survey";

/// The file kinds an upload can be: (API key suffix, file extension).
const UPLOAD_KINDS: &[&str] = &["csv", "xlsx"];

/// Output flags the API returns as files: (flag, content type).
const OUTPUT_FILES: &[(&str, &str)] =
    &[("svg", "image/svg+xml"), ("csv", "text/csv; charset=utf-8"), ("build-sheet", "text/csv; charset=utf-8")];

/// Runs the CLI's own commands in-process.
pub struct CliEngine;

/// One flag of a command, as the API sees it.
#[derive(Clone)]
struct Flag {
    /// The API key: the long flag with underscores, or the text key of an input file.
    key: String,
    /// `--long`, or empty for the positional.
    long: String,
    value_name: Option<String>,
    switch: bool,
    /// An uploaded file: `csv` (text) or `xlsx` (base64).
    upload: Option<&'static str>,
}

/// The flags of `command`, read once from the CLI's own definitions.
fn flags(command: &str) -> Option<Vec<Flag>> {
    static ALL: OnceLock<Vec<(String, Vec<Flag>)>> = OnceLock::new();
    let all = ALL.get_or_init(|| {
        let root = Cli::command();
        root.get_subcommands().filter_map(|c| Some((c.get_name().to_string(), read_flags(c.get_name())?))).collect()
    });
    all.iter().find(|(name, _)| name == command).map(|(_, f)| f.clone())
}

fn read_flags(command: &str) -> Option<Vec<Flag>> {
    let root = Cli::command();
    let sub = root.find_subcommand(command)?;
    let mut out: Vec<Flag> = Vec::new();
    for arg in root.get_arguments().chain(sub.get_arguments()) {
        let value_name = arg.get_value_names().and_then(|v| v.first()).map(|s| s.to_string());
        let (stem, long) = match arg.get_long() {
            Some(long) => {
                let key = long.replace('-', "_");
                match INPUT_FILES.iter().find(|(f, _)| *f == key) {
                    Some((_, stem)) => (Some(*stem), long.to_string()),
                    None => {
                        let switch = matches!(arg.get_action(), ArgAction::SetTrue);
                        // A flag's aliases (`--air-density` for `--air-density-kg-m3`) are keys too.
                        let aliases = arg.get_all_aliases().unwrap_or_default();
                        for key in std::iter::once(key).chain(aliases.iter().map(|a| a.replace('-', "_"))) {
                            if !out.iter().any(|f| f.key == key) {
                                let value_name = value_name.clone();
                                out.push(Flag { key, long: long.to_string(), value_name, switch, upload: None });
                            }
                        }
                        continue;
                    }
                }
            }
            None if arg.is_positional() => (Some(POSITIONAL_FILE_STEM), String::new()),
            None => continue,
        };
        for kind in UPLOAD_KINDS {
            let key = format!("{}_{kind}", stem.unwrap_or_default());
            if !out.iter().any(|f| f.key == key) {
                out.push(Flag {
                    key,
                    long: long.clone(),
                    value_name: value_name.clone(),
                    switch: false,
                    upload: Some(kind),
                });
            }
        }
    }
    Some(out)
}

/// Keys that do not reach the command: output switches and paths on the server.
fn refused(f: &Flag) -> bool {
    let path = matches!(f.value_name.as_deref(), Some("FILE" | "DIR"));
    matches!(f.key.as_str(), "json" | "help" | "version") || (path && f.upload.is_none())
}

/// The flag's value as one command-line word.
fn word(key: &str, v: &Value) -> Result<String, InputError> {
    match v {
        Value::Number(n) => Ok(n.to_string()),
        Value::String(s) => Ok(s.clone()),
        Value::Array(items) => {
            let words: Result<Vec<String>, InputError> = items
                .iter()
                .map(|x| match x {
                    Value::Number(_) | Value::String(_) => word(key, x),
                    _ => Err(InputError::new(format!("{key}: a list of numbers, got {v}"))),
                })
                .collect();
            Ok(words?.join(","))
        }
        _ => Err(InputError::new(format!("{key}: expected a number, text or a list, got {v}"))),
    }
}

impl CliEngine {
    /// The command line the inputs stand for, with input files written into `dir`.
    fn argv(command: &str, inputs: &Inputs, artifact: Option<&str>, dir: &Path) -> Result<Vec<String>, InputError> {
        let flags = flags(command).ok_or_else(|| InputError::new(format!("no command '{command}'")))?;
        let mut argv = vec!["parkjump".to_string(), command.to_string()];
        let mut positional = None;
        for (key, value) in inputs {
            let Some(f) = flags.iter().find(|f| &f.key == key && !refused(f)) else {
                let known: Vec<&str> = flags.iter().filter(|f| !refused(f)).map(|f| f.key.as_str()).collect();
                return Err(InputError::new(format!(
                    "unknown input '{key}' for {command}; the inputs are: {}",
                    known.join(", ")
                )));
            };
            if value.is_null() {
                continue;
            }
            if f.switch {
                match value {
                    Value::Bool(true) => argv.push(format!("--{}", f.long)),
                    Value::Bool(false) => {}
                    _ => return Err(InputError::new(format!("{key}: expected true or false, got {value}"))),
                }
                continue;
            }
            let text = word(key, value)?;
            if let Some(kind) = f.upload {
                if f.long.is_empty() && positional.is_some() {
                    return Err(InputError::new(format!("{key}: give one survey (survey_csv or survey_xlsx)")));
                }
                let bytes = match kind {
                    "xlsx" => base64::engine::general_purpose::STANDARD
                        .decode(text.trim())
                        .map_err(|e| InputError::new(format!("{key}: not base64 ({e})")))?,
                    _ => text.into_bytes(),
                };
                let path = dir.join(format!("{key}.{kind}"));
                std::fs::write(&path, bytes)
                    .map_err(|e| InputError::new(format!("{key}: cannot store the uploaded file ({e})")))?;
                let path = path.to_string_lossy().into_owned();
                if f.long.is_empty() {
                    positional = Some(path);
                } else {
                    argv.push(format!("--{}={path}", f.long));
                }
            } else {
                argv.push(format!("--{}={text}", f.long));
            }
        }
        if let Some(name) = artifact {
            argv.push(format!("--{name}={}", dir.join(format!("out.{name}")).to_string_lossy()));
        }
        argv.push("--json".into());
        if let Some(p) = positional {
            argv.push("--".into());
            argv.push(p);
        }
        Ok(argv)
    }

    /// Rewrites the CLI's words in a message into the API's: `--slope-deg` → `slope_deg`,
    /// the temporary file of an upload → its key.
    fn api_words(command: &str, message: &str, dir: &Path) -> String {
        let mut flags = flags(command).unwrap_or_default();
        flags.retain(|f| !f.long.is_empty());
        flags.sort_by_key(|f| std::cmp::Reverse(f.long.len()));
        let mut m = message.to_string();
        for f in &flags {
            if let Some(v) = &f.value_name {
                m = m.replace(&format!("--{} <{v}>", f.long), &f.key);
            }
            m = m.replace(&format!("--{}", f.long), &f.key);
        }
        upload_paths_to_keys(&m, dir)
    }
}

/// `text` with the temporary path of every upload replaced by the upload's key.
fn upload_paths_to_keys(text: &str, dir: &Path) -> String {
    let mut t = text.to_string();
    for stem in INPUT_FILES.iter().map(|(_, k)| *k).chain([POSITIONAL_FILE_STEM]) {
        for kind in UPLOAD_KINDS {
            let key = format!("{stem}_{kind}");
            t = t.replace(&*dir.join(format!("{key}.{kind}")).to_string_lossy(), &key);
        }
    }
    t
}

/// Replaces the temporary path of every upload in `v`'s texts by the upload's key.
fn uploads_by_key(v: &mut Value, dir: &Path) {
    match v {
        Value::String(s) if s.contains(&*dir.to_string_lossy()) => *s = upload_paths_to_keys(s, dir),
        Value::Array(items) => items.iter_mut().for_each(|x| uploads_by_key(x, dir)),
        Value::Object(m) => m.values_mut().for_each(|x| uploads_by_key(x, dir)),
        _ => {}
    }
}

impl Engine for CliEngine {
    fn artifacts(&self, command: &str) -> Vec<Artifact> {
        let Some(flags) = flags(command) else { return Vec::new() };
        OUTPUT_FILES
            .iter()
            .filter(|(name, _)| flags.iter().any(|f| f.long == *name))
            .map(|&(name, content_type)| Artifact { name, content_type })
            .collect()
    }

    fn run(&self, command: &str, inputs: &Inputs, artifact: Option<&str>) -> Result<Outcome, InputError> {
        let dir = tempfile::Builder::new()
            .prefix("parkjump-serve-")
            .tempdir()
            .map_err(|e| InputError::new(format!("cannot create a temporary folder: {e}")))?;
        let argv = Self::argv(command, inputs, artifact, dir.path())?;
        let cli = crate::parse_cli(&argv).map_err(|e| {
            let text = e.render().to_string();
            let first = text.lines().next().unwrap_or_default().trim_start_matches("error: ");
            InputError::new(Self::api_words(command, first, dir.path()))
        })?;
        let (result, json) = capture_json(|| crate::run(&cli));
        if let Err(e) = result {
            return Err(InputError::new(Self::api_words(command, &format!("{e:#}"), dir.path())));
        }
        let mut json = json.unwrap_or_else(|| panic!("`parkjump {command} --json` printed no JSON"));
        // The envelope's `inputs` name the uploads by their keys, not by temporary paths.
        uploads_by_key(&mut json, dir.path());
        let file = artifact.map(|name| {
            std::fs::read(dir.path().join(format!("out.{name}")))
                .unwrap_or_else(|e| panic!("`parkjump {command} --{name}` wrote no file: {e}"))
        });
        Ok(Outcome { json, file })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn inputs(v: Value) -> Inputs {
        v.as_object().unwrap().clone()
    }

    /// What the CLI prints for this command line, run the way `main` runs it.
    fn cli_json(args: &[&str]) -> Value {
        let mut argv = vec!["parkjump"];
        argv.extend_from_slice(args);
        argv.push("--json");
        let cli = crate::parse_cli(&argv).unwrap();
        let (r, json) = capture_json(|| crate::run(&cli));
        r.unwrap();
        json.unwrap()
    }

    /// The CLI's JSON as the API gives it: the survey's path replaced by its key.
    fn uploads_named(v: &mut Value, path: &str) {
        let inputs = v["inputs"].as_object_mut().expect("an inputs object");
        for x in inputs.values_mut() {
            if x.as_str() == Some(path) {
                *x = json!("survey_csv");
            }
        }
    }

    #[test]
    fn keys_become_the_cli_flags() {
        let dir = tempfile::tempdir().unwrap();
        let argv = CliEngine::argv(
            "design",
            &inputs(json!({"slope_deg": 15, "friction_range": [0.04, 0.1], "buildable_line": true, "no_drag": false})),
            Some("svg"),
            dir.path(),
        )
        .unwrap();
        assert_eq!(&argv[..2], ["parkjump", "design"]);
        assert!(argv.contains(&"--slope-deg=15".to_string()), "{argv:?}");
        assert!(argv.contains(&"--friction-range=0.04,0.1".to_string()), "{argv:?}");
        assert!(argv.contains(&"--buildable-line".to_string()), "{argv:?}");
        assert!(!argv.iter().any(|a| a.contains("no-drag")), "{argv:?}");
        assert!(argv.iter().any(|a| a.starts_with("--svg=")) && argv.last().unwrap() == "--json", "{argv:?}");
    }

    #[test]
    fn design_equals_the_cli() {
        let out = CliEngine
            .run("design", &inputs(json!({"slope_deg": 12, "takeoff_deg": 20, "efh_m": 0.8, "friction": 0.06})), None)
            .unwrap();
        let cli =
            cli_json(&["design", "--slope-deg", "12", "--takeoff-deg", "20", "--efh-m", "0.8", "--friction", "0.06"]);
        assert_eq!(out.json, cli);
        assert!(out.json["design_speed_m_s"].as_f64().unwrap() > 5.0);
    }

    #[test]
    fn the_figure_is_the_svg_the_cli_writes() {
        let out = CliEngine.run("design", &Inputs::new(), Some("svg")).unwrap();
        let svg = String::from_utf8(out.file.unwrap()).unwrap();
        assert!(svg.starts_with("<svg") || svg.starts_with("<?xml"), "{}", &svg[..80]);
        assert!(svg.contains("Constant-EFH jump"));
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("cli.svg");
        let cli = crate::parse_cli(["parkjump", "design", "--svg", path.to_str().unwrap()]).unwrap();
        let _ = capture_json(|| crate::run(&cli));
        assert_eq!(std::fs::read_to_string(path).unwrap(), svg);
    }

    #[test]
    fn analyze_reads_the_survey_text() {
        let survey =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/survey-tabletop.csv"))
                .unwrap();
        let out = CliEngine.run("analyze", &inputs(json!({"survey_csv": survey, "takeoff_deg": 20})), None).unwrap();
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/survey-tabletop.csv");
        let mut cli = cli_json(&["analyze", path, "--takeoff-deg", "20"]);
        uploads_named(&mut cli, path);
        assert_eq!(out.json, cli);
    }

    #[test]
    fn an_xlsx_survey_comes_as_base64() {
        let csv = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/survey-tabletop.csv"))
            .unwrap();
        let mut book = rust_xlsxwriter::Workbook::new();
        let sheet = book.add_worksheet();
        sheet.write_string(0, 0, "x").unwrap();
        sheet.write_string(0, 1, "y").unwrap();
        let rows: Vec<(f64, f64)> = csv
            .lines()
            .filter_map(|l| l.split_once(','))
            .filter_map(|(x, y)| Some((x.trim().parse().ok()?, y.trim().parse().ok()?)))
            .collect();
        for (i, (x, y)) in rows.iter().enumerate() {
            sheet.write_number(i as u32 + 1, 0, *x).unwrap();
            sheet.write_number(i as u32 + 1, 1, *y).unwrap();
        }
        let b64 = base64::engine::general_purpose::STANDARD.encode(book.save_to_buffer().unwrap());
        let from_xlsx =
            CliEngine.run("analyze", &inputs(json!({"survey_xlsx": b64, "takeoff_deg": 20})), None).unwrap();
        let from_csv = CliEngine.run("analyze", &inputs(json!({"survey_csv": csv, "takeoff_deg": 20})), None).unwrap();
        assert!(rows.len() > 100);
        assert_eq!(from_xlsx.json["stations"], from_csv.json["stations"]);
        assert_eq!(from_xlsx.json["inputs"]["file"], json!("survey_xlsx"));
        let e = CliEngine.run("analyze", &inputs(json!({"survey_xlsx": "not base64!"})), None).unwrap_err();
        assert!(e.message.contains("survey_xlsx: not base64"), "{e}");
    }

    #[test]
    fn errors_name_the_key() {
        let e = CliEngine.run("design", &inputs(json!({"slope_deg": "steep"})), None).unwrap_err();
        assert!(e.message.contains("slope_deg") && e.message.contains("steep"), "{e}");
        assert!(!e.message.contains("--"), "{e}");
        let e = CliEngine.run("design", &inputs(json!({"slop_deg": 15})), None).unwrap_err();
        assert!(e.message.contains("unknown input 'slop_deg'") && e.message.contains("slope_deg"), "{e}");
        let e = CliEngine.run("design", &inputs(json!({"svg": "/etc/passwd"})), None).unwrap_err();
        assert!(e.message.contains("unknown input 'svg'"), "{e}");
        let e = CliEngine.run("design", &inputs(json!({"buildable_line": 3})), None).unwrap_err();
        assert!(e.message.contains("buildable_line: expected true or false"), "{e}");
        let e = CliEngine.run("analyze", &inputs(json!({"survey_csv": "x,y\n0,0\n"})), None).unwrap_err();
        assert!(!e.message.contains("parkjump-serve-"), "the temporary path leaked: {e}");
    }
}
