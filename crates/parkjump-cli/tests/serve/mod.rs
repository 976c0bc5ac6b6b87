//! `parkjump serve` end to end: the real binary listening on loopback, every
//! API route answering what the same binary's `--json` prints for the same
//! inputs, and each error code.

use serde_json::{json, Value};
use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Command, Stdio};

/// A running `parkjump serve --port 0`, stopped when dropped.
struct Server {
    child: Child,
    addr: String,
}

impl Server {
    fn start() -> Self {
        let mut child = Command::new(env!("CARGO_BIN_EXE_parkjump"))
            .args(["serve", "--port", "0"])
            .env_remove("RUST_BACKTRACE")
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("start parkjump serve");
        let mut line = String::new();
        BufReader::new(child.stdout.take().unwrap()).read_line(&mut line).unwrap();
        let url = line.trim().strip_prefix("listening on http://").unwrap_or_else(|| panic!("first line: {line:?}"));
        assert!(url.starts_with("127.0.0.1:"), "binds to loopback by default: {url}");
        Server { child, addr: url.to_string() }
    }

    /// One HTTP/1.1 request; returns the status and the body.
    fn request(&self, method: &str, path: &str, body: &[u8]) -> (u16, String) {
        let mut s = TcpStream::connect(&self.addr).unwrap();
        let head = format!(
            "{method} {path} HTTP/1.1\r\nHost: {}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
            self.addr,
            body.len()
        );
        s.write_all(head.as_bytes()).unwrap();
        // A server may answer (413) before reading the whole body and close.
        let _ = s.write_all(body);
        let mut raw = Vec::new();
        let _ = s.read_to_end(&mut raw);
        let text = String::from_utf8_lossy(&raw).into_owned();
        let status: u16 = text.split(' ').nth(1).and_then(|c| c.parse().ok()).unwrap_or_else(|| panic!("{text}"));
        let (headers, body) = text.split_once("\r\n\r\n").unwrap_or((&text, ""));
        let body = if headers.to_ascii_lowercase().contains("transfer-encoding: chunked") {
            unchunk(body)
        } else {
            body.into()
        };
        (status, body)
    }

    fn post(&self, path: &str, body: &Value) -> (u16, String) {
        self.request("POST", path, body.to_string().as_bytes())
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn unchunk(body: &str) -> String {
    let mut out = String::new();
    let mut rest = body;
    while let Some((size, tail)) = rest.split_once("\r\n") {
        let n = usize::from_str_radix(size.trim(), 16).unwrap_or(0);
        if n == 0 {
            break;
        }
        out.push_str(&tail[..n]);
        rest = &tail[n + 2..];
    }
    out
}

fn ok_json(server: &Server, path: &str, body: &Value) -> Value {
    let (status, text) = server.post(path, body);
    assert_eq!(status, 200, "{path} {body}: {text}");
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: not JSON ({e}): {text}"))
}

fn error_of(text: &str) -> String {
    let v: Value = serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"));
    v["error"].as_str().unwrap_or_else(|| panic!("no error: {text}")).to_string()
}

#[test]
fn every_route_answers_what_the_cli_prints() {
    let server = Server::start();
    let (status, text) = server.request("GET", "/api/health", b"");
    assert_eq!((status, text.contains("ok")), (200, true), "{text}");

    let design = json!({"slope_deg": 12, "approach_length_m": 35, "takeoff_deg": 22, "efh_m": 0.8,
        "friction_range": [0.05, 0.1], "design_pop_m_s": 0.5, "buildable_line": false, "units": "ft"});
    let cli = super::json(&[
        "design",
        "--slope-deg",
        "12",
        "--approach-length-m",
        "35",
        "--takeoff-deg",
        "22",
        "--efh-m",
        "0.8",
        "--friction-range",
        "0.05,0.1",
        "--design-pop-m-s",
        "0.5",
        "--units",
        "ft",
        "--json",
    ]);
    assert_eq!(ok_json(&server, "/api/design", &design), cli);

    let survey = super::tabletop_survey("x,y\n", 1.0);
    let path = super::temp_file("serve-survey.csv", &survey);
    let analyze = json!({"survey_csv": survey, "takeoff_deg": 20, "pop_m_s": 0.5, "cda_m2": 0.3});
    let mut cli = super::json(&[
        "analyze",
        path.to_str().unwrap(),
        "--takeoff-deg",
        "20",
        "--pop-m-s",
        "0.5",
        "--cda-m2",
        "0.3",
        "--json",
    ]);
    // The API names the upload by its key where the CLI names the file.
    assert_eq!(cli["inputs"]["file"], json!(path.to_str().unwrap()));
    cli["inputs"]["file"] = json!("survey_csv");
    assert_eq!(ok_json(&server, "/api/analyze", &analyze), cli);

    let tabletop = json!({"takeoff_deg": 20, "lip_height_m": 1.5, "deck_m": 9.1, "landing_deg": 30, "approach_deg": 15, "radius_m": 15});
    let cli = super::json(&[
        "tabletop",
        "--takeoff-deg",
        "20",
        "--lip-height-m",
        "1.5",
        "--deck-m",
        "9.1",
        "--landing-deg",
        "30",
        "--approach-deg",
        "15",
        "--radius-m",
        "15",
        "--json",
    ]);
    assert_eq!(ok_json(&server, "/api/tabletop", &tabletop), cli);

    let sweep = json!({"takeoff_deg": 20, "speeds_m_s": "8:16:5", "pops_m_s": "-1:1:3", "frictions": "0.04:0.12:2"});
    let cli = super::json(&[
        "sweep",
        "--takeoff-deg",
        "20",
        "--speeds-m-s",
        "8:16:5",
        "--pops-m-s",
        "-1:1:3",
        "--frictions",
        "0.04:0.12:2",
        "--json",
    ]);
    assert_eq!(ok_json(&server, "/api/sweep", &sweep), cli);

    // The figures are the SVG files the CLI's --svg writes.
    let svg_path = super::temp_file("serve-design.svg", "");
    let o = super::parkjump(&["design", "--slope-deg", "12", "--svg", svg_path.to_str().unwrap()]);
    assert!(o.status.success());
    let (status, svg) = server.post("/api/design/svg", &json!({"slope_deg": 12}));
    assert_eq!(status, 200);
    assert_eq!(svg, std::fs::read_to_string(&svg_path).unwrap());
    let (status, svg) = server.post("/api/analyze/svg", &analyze);
    assert!(status == 200 && svg.contains("<svg"), "{status}");
    let (status, csv) = server.post("/api/analyze/csv", &analyze);
    assert!(status == 200 && csv.lines().count() > 10, "{status}: {csv}");
}

#[test]
fn each_error_code() {
    let server = Server::start();
    let (status, text) = server.request("POST", "/api/design", b"{\"slope_deg\": 15,");
    assert_eq!(status, 400, "{text}");
    assert!(error_of(&text).contains("malformed JSON"), "{text}");

    // 422 names the key (not the flag), the value and the range.
    let (status, text) = server.post("/api/design", &json!({"friction": 2, "slope_deg": 15}));
    assert_eq!(status, 422, "{text}");
    let e = error_of(&text);
    assert!(e.contains("friction") && e.contains('2') && e.contains('1') && !e.contains("--"), "{e}");
    let (status, text) = server.post("/api/design", &json!({"slope_deg": "steep"}));
    assert_eq!(status, 422);
    let e = error_of(&text);
    assert!(e.contains("slope_deg") && e.contains("steep"), "{e}");
    let (status, text) = server.post("/api/design", &json!({"csv": "/tmp/x.csv"}));
    assert_eq!(status, 422, "paths on the server are not inputs: {text}");
    let (status, text) = server.post("/api/analyze", &json!({"survey_csv": "x,y\nnot,numbers\n"}));
    assert_eq!(status, 422, "{text}");
    assert!(!error_of(&text).contains("parkjump-serve-"), "{text}");

    let big = vec![b' '; 10 * 1024 * 1024 + 1];
    let (status, _) = server.request("POST", "/api/design", &big);
    assert_eq!(status, 413);
    let (status, _) = server.post("/api/nope", &json!({}));
    assert_eq!(status, 404);
    let (status, _) = server.request("GET", "/nope", b"");
    assert_eq!(status, 404);
    let (status, _) = server.post("/api/design/pdf", &json!({}));
    assert_eq!(status, 404);
    let (status, _) = server.request("GET", "/api/design", b"");
    assert_eq!(status, 405);
    let (status, _) = server.request("PUT", "/api/health", b"");
    assert_eq!(status, 405);
    // Still serving.
    let (status, _) = server.post("/api/design", &json!({}));
    assert_eq!(status, 200);
}

#[test]
fn pages_are_served_with_their_assets() {
    let server = Server::start();
    for page in ["/", "/analyze", "/tabletop", "/sweep"] {
        let (status, html) = server.request("GET", page, b"");
        assert_eq!(status, 200, "{page}");
        assert!(html.contains("/assets/app.js") && html.contains("id=\"figure\""), "{page}");
        assert!(html.contains("id=\"warnings\""), "{page}");
        assert!(!html.contains("http://") && !html.contains("https://"), "{page} refers outside the server");
    }
    let (_, analyze) = server.request("GET", "/analyze", b"");
    assert!(analyze.contains("name=\"survey\"") && analyze.contains("name=\"takeoff_deg\""));
    assert!(analyze.contains("id=\"stations\""));
    for asset in ["/assets/app.js", "/assets/app.css", "/assets/example-survey.csv", "/favicon.ico"] {
        let (status, body) = server.request("GET", asset, b"");
        assert_eq!(status, 200, "{asset}");
        assert!(!body.contains("https://"), "{asset} refers outside the server");
    }
    let (status, _) = server.request("PUT", "/", b"");
    assert_eq!(status, 405);
}

/// Every input of the design page is an API key of `design`: the page cannot
/// send a key the CLI does not take.
#[test]
fn every_page_input_is_an_api_key() {
    let server = Server::start();
    for (page, command) in [("/", "design"), ("/analyze", "analyze"), ("/tabletop", "tabletop"), ("/sweep", "sweep")] {
        let (_, html) = server.request("GET", page, b"");
        for chunk in html.split("<input").chain(html.split("<select")).skip(1) {
            let tag = &chunk[..chunk.find('>').unwrap()];
            let Some(name) = tag.split("name=\"").nth(1).map(|r| &r[..r.find('"').unwrap()]) else { continue };
            if tag.contains("data-local") || name == "survey" || name.ends_with("_csv") {
                continue;
            }
            // An empty value for every key would be a default; a null is "not given".
            let (status, text) = server.post(&format!("/api/{command}"), &json!({ name: null }));
            assert!(
                status == 200 || (status == 422 && !error_of(&text).contains("unknown input")),
                "{page}: input {name} is not an input of {command}: {text}"
            );
        }
    }
}

/// The design page's TOML download holds rider keys next to the design keys;
/// `design --spec` reads them back to the same design as the flags.
#[test]
fn a_spec_with_rider_keys_is_the_same_design_as_the_flags() {
    let spec = super::temp_file(
        "serve-rider.toml",
        "slope_deg = 12\ntakeoff_deg = 22\nefh_m = 0.8\nfriction = 0.06\ncda_m2 = 0.3\nwind_m_s = -2\nmass_kg = 80\n",
    );
    let from_spec = super::json(&["design", "--spec", spec.to_str().unwrap(), "--json"]);
    let from_flags = super::json(&[
        "design",
        "--slope-deg",
        "12",
        "--takeoff-deg",
        "22",
        "--efh-m",
        "0.8",
        "--friction",
        "0.06",
        "--cda-m2",
        "0.3",
        "--wind-m-s=-2",
        "--mass-kg",
        "80",
        "--json",
    ]);
    for key in ["design_speed_m_s", "jump_length_m", "lip_height_m", "snow_area_m2", "max_efh_m", "build_sheet"] {
        assert_eq!(from_spec[key], from_flags[key], "{key}");
    }
    // Flags still win over the file.
    let v = super::json(&["design", "--spec", spec.to_str().unwrap(), "--friction", "0.1", "--json"]);
    assert_ne!(v["design_speed_m_s"], from_spec["design_speed_m_s"]);
    // And the file's rider values are range-checked like the flags.
    let bad = super::temp_file("serve-rider-bad.toml", "slope_deg = 12\nfriction = 3\n");
    super::fails(&["design", "--spec", bad.to_str().unwrap()], "friction");
}

/// An uploaded terrain (`terrain_csv`) is the same design as `--terrain FILE`.
#[test]
fn a_terrain_upload_is_the_cli_terrain() {
    let server = Server::start();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/ground.csv");
    let text = std::fs::read_to_string(path).unwrap();
    let body = json!({"terrain_csv": text, "start_height_m": 12, "takeoff_deg": 20, "efh_m": 1});
    let api = ok_json(&server, "/api/design", &body);
    let mut cli = super::json(&[
        "design",
        "--terrain",
        path,
        "--start-height-m",
        "12",
        "--takeoff-deg",
        "20",
        "--efh-m",
        "1",
        "--json",
    ]);
    assert_eq!(cli["inputs"]["terrain"], json!(path));
    cli["inputs"]["terrain"] = json!("terrain_csv");
    assert_eq!(api, cli);
    // A terrain and a straight slope are alternatives, named by their keys.
    let (status, text) = server.post("/api/design", &json!({"terrain_csv": text, "slope_deg": 15}));
    assert_eq!(status, 422, "{text}");
    let e = error_of(&text);
    assert!(e.contains("slope_deg") && e.contains("terrain") && !e.contains("--"), "{e}");
}
