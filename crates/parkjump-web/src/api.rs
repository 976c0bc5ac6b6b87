//! The JSON API: `POST /api/{command}` answers what `parkjump {command} --json`
//! prints; `POST /api/{command}/{artifact}` the file an output flag writes.

use crate::{Engine, InputError, Inputs, Outcome, ServeOptions};
use axum::body::Bytes;
use axum::extract::{DefaultBodyLimit, Path, State};
use axum::http::{header, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use serde_json::{json, Value};
use std::sync::Arc;
use std::time::Duration;
use tokio::sync::Semaphore;
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::limit::RequestBodyLimitLayer;
use tower_http::timeout::TimeoutLayer;

/// The commands the API serves, each at `POST /api/{command}`.
pub const API_COMMANDS: &[&str] = &["design", "analyze", "tabletop", "sweep"];

#[derive(Clone)]
struct AppState {
    engine: Arc<dyn Engine>,
    slots: Arc<Semaphore>,
    compute_timeout: Duration,
}

/// The API routes with their limits (body size, time, concurrency, panics).
pub fn router(engine: Arc<dyn Engine>, options: &ServeOptions) -> Router {
    let state = AppState {
        engine,
        slots: Arc::new(Semaphore::new(options.max_concurrent.max(1))),
        compute_timeout: options.compute_timeout,
    };
    Router::new()
        .route("/api/health", get(health))
        .route("/api/{command}", post(run_json))
        .route("/api/{command}/{artifact}", post(run_artifact))
        .fallback(not_found)
        .with_state(state)
        .layer(DefaultBodyLimit::disable())
        .layer(RequestBodyLimitLayer::new(options.body_limit_bytes))
        .layer(TimeoutLayer::with_status_code(StatusCode::REQUEST_TIMEOUT, options.request_timeout))
        .layer(CatchPanicLayer::custom(|_: Box<dyn std::any::Any + Send>| {
            error(StatusCode::INTERNAL_SERVER_ERROR, "internal error: the server caught a panic and keeps serving")
        }))
}

/// 200 with the version and, per command, the files `POST /api/{command}/{output}` gives.
async fn health(State(s): State<AppState>) -> Json<Value> {
    let outputs: serde_json::Map<String, Value> = API_COMMANDS
        .iter()
        .map(|c| (c.to_string(), json!(s.engine.artifacts(c).iter().map(|a| a.name).collect::<Vec<_>>())))
        .collect();
    Json(json!({ "status": "ok", "parkjump_version": env!("CARGO_PKG_VERSION"), "outputs": outputs }))
}

/// A JSON 404 under `/api/`, a page elsewhere.
async fn not_found(uri: axum::http::Uri) -> Response {
    if uri.path().starts_with("/api/") {
        error(
            StatusCode::NOT_FOUND,
            format!("no route {} (POST /api/design, /api/analyze, /api/tabletop, /api/sweep)", uri.path()),
        )
    } else {
        crate::pages::not_found()
    }
}

async fn run_json(State(s): State<AppState>, Path(command): Path<String>, body: Bytes) -> Response {
    match compute(&s, command, None, &body).await {
        Ok(o) => Json(o.json).into_response(),
        Err(r) => r,
    }
}

async fn run_artifact(
    State(s): State<AppState>,
    Path((command, artifact)): Path<(String, String)>,
    body: Bytes,
) -> Response {
    let Some(a) = s.engine.artifacts(&command).into_iter().find(|a| a.name == artifact) else {
        return error(StatusCode::NOT_FOUND, format!("{command} has no output '{artifact}'"));
    };
    match compute(&s, command.clone(), Some(a.name), &body).await {
        Ok(Outcome { file: Some(bytes), .. }) => ([(header::CONTENT_TYPE, a.content_type)], bytes).into_response(),
        Ok(Outcome { file: None, .. }) => {
            error(StatusCode::INTERNAL_SERVER_ERROR, format!("{command} wrote no {artifact}"))
        }
        Err(r) => r,
    }
}

/// Parses the body and runs the engine on the blocking pool, within the slot and time limits.
async fn compute(
    s: &AppState,
    command: String,
    artifact: Option<&'static str>,
    body: &[u8],
) -> Result<Outcome, Response> {
    if !API_COMMANDS.contains(&command.as_str()) {
        return Err(error(
            StatusCode::NOT_FOUND,
            format!("no API command '{command}' (design, analyze, tabletop, sweep)"),
        ));
    }
    let inputs = parse_inputs(body)?;
    let engine = Arc::clone(&s.engine);
    let slots = Arc::clone(&s.slots);
    let work = async move {
        let permit = slots.acquire_owned().await.expect("the semaphore is never closed");
        // The permit moves into the blocking task, so a computation whose
        // client gave up still counts against the limit until it ends.
        tokio::task::spawn_blocking(move || {
            let _permit = permit;
            engine.run(&command, &inputs, artifact)
        })
        .await
    };
    match tokio::time::timeout(s.compute_timeout, work).await {
        Err(_) => Err(error(
            StatusCode::SERVICE_UNAVAILABLE,
            format!("the computation did not finish within {} s: try fewer cases", s.compute_timeout.as_secs_f64()),
        )),
        Ok(Err(join)) if join.is_panic() => Err(error(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal error: the computation panicked (a bug; please report the inputs); the server keeps serving",
        )),
        Ok(Err(_)) => Err(error(StatusCode::INTERNAL_SERVER_ERROR, "internal error: the computation was cancelled")),
        Ok(Ok(Err(InputError { message }))) => Err(error(StatusCode::UNPROCESSABLE_ENTITY, message)),
        Ok(Ok(Ok(o))) => Ok(o),
    }
}

/// The body must be one JSON object (an empty body means no inputs: every default).
fn parse_inputs(body: &[u8]) -> Result<Inputs, Response> {
    if body.iter().all(u8::is_ascii_whitespace) {
        return Ok(Inputs::new());
    }
    match serde_json::from_slice::<Value>(body) {
        Ok(Value::Object(m)) => Ok(m),
        Ok(other) => Err(error(
            StatusCode::BAD_REQUEST,
            format!("the body must be a JSON object of inputs (e.g. {{\"slope_deg\": 15}}), not {}", kind(&other)),
        )),
        Err(e) => Err(error(StatusCode::BAD_REQUEST, format!("malformed JSON: {e}"))),
    }
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "a list",
        Value::Object(_) => "an object",
    }
}

fn error(status: StatusCode, message: impl Into<String>) -> Response {
    (status, Json(json!({ "error": message.into() }))).into_response()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Artifact;
    use axum::body::Body;
    use axum::http::Request;
    use http_body_util::BodyExt;
    use tower::ServiceExt;

    /// An engine that echoes its inputs, refuses `bad`, panics on `panic`, sleeps on `sleep_ms`.
    struct Echo;

    impl Engine for Echo {
        fn artifacts(&self, command: &str) -> Vec<Artifact> {
            if command == "design" {
                vec![Artifact { name: "svg", content_type: "image/svg+xml" }]
            } else {
                vec![]
            }
        }
        fn run(&self, command: &str, inputs: &Inputs, artifact: Option<&str>) -> Result<Outcome, InputError> {
            if let Some(v) = inputs.get("bad") {
                return Err(InputError::new(format!("bad = {v} is outside [0, 1]")));
            }
            if inputs.contains_key("panic") {
                panic!("a bug");
            }
            if let Some(ms) = inputs.get("sleep_ms").and_then(Value::as_u64) {
                std::thread::sleep(Duration::from_millis(ms));
            }
            Ok(Outcome {
                json: json!({ "command": command, "inputs": inputs }),
                file: artifact.map(|a| format!("<{a}/>").into_bytes()),
            })
        }
    }

    fn app(options: &ServeOptions) -> Router {
        router(Arc::new(Echo), options)
    }

    async fn send(app: &Router, method: &str, uri: &str, body: impl Into<Body>) -> (StatusCode, String) {
        let req = Request::builder().method(method).uri(uri).body(body.into()).unwrap();
        let res = app.clone().oneshot(req).await.unwrap();
        let status = res.status();
        let bytes = res.into_body().collect().await.unwrap().to_bytes();
        (status, String::from_utf8_lossy(&bytes).into_owned())
    }

    fn error_text(body: &str) -> String {
        let v: Value = serde_json::from_str(body).unwrap_or_else(|e| panic!("not JSON ({e}): {body}"));
        v["error"].as_str().unwrap_or_else(|| panic!("no error key: {body}")).to_string()
    }

    #[tokio::test]
    async fn health_and_good_input() {
        let app = app(&ServeOptions::default());
        let (s, b) = send(&app, "GET", "/api/health", Body::empty()).await;
        assert_eq!(s, StatusCode::OK);
        assert!(b.contains("\"ok\""));
        let v: Value = serde_json::from_str(&b).unwrap();
        assert_eq!(v["outputs"]["design"], json!(["svg"]));
        let (s, b) = send(&app, "POST", "/api/design", r#"{"slope_deg": 15}"#).await;
        assert_eq!(s, StatusCode::OK, "{b}");
        let v: Value = serde_json::from_str(&b).unwrap();
        assert_eq!(v, json!({"command": "design", "inputs": {"slope_deg": 15}}));
        // An empty body is every default.
        let (s, _) = send(&app, "POST", "/api/sweep", Body::empty()).await;
        assert_eq!(s, StatusCode::OK);
    }

    #[tokio::test]
    async fn artifacts_have_their_content_type() {
        let app = app(&ServeOptions::default());
        let req = Request::builder().method("POST").uri("/api/design/svg").body(Body::from("{}")).unwrap();
        let res = app.clone().oneshot(req).await.unwrap();
        assert_eq!(res.status(), StatusCode::OK);
        assert_eq!(res.headers()[header::CONTENT_TYPE], "image/svg+xml");
        let (s, b) = send(&app, "POST", "/api/analyze/svg", "{}").await;
        assert_eq!(s, StatusCode::NOT_FOUND, "{b}");
    }

    #[tokio::test]
    async fn each_error_code() {
        let app = app(&ServeOptions { body_limit_bytes: 1000, ..ServeOptions::default() });
        let (s, b) = send(&app, "POST", "/api/design", "{\"slope_deg\": ").await;
        assert_eq!(s, StatusCode::BAD_REQUEST);
        assert!(error_text(&b).contains("malformed JSON"), "{b}");
        let (s, b) = send(&app, "POST", "/api/design", "[1, 2]").await;
        assert_eq!(s, StatusCode::BAD_REQUEST);
        assert!(error_text(&b).contains("JSON object"), "{b}");
        let (s, b) = send(&app, "POST", "/api/design", r#"{"bad": 7}"#).await;
        assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
        assert_eq!(error_text(&b), "bad = 7 is outside [0, 1]");
        let big = format!("{{\"x\": \"{}\"}}", "a".repeat(2000));
        let (s, _) = send(&app, "POST", "/api/design", big).await;
        assert_eq!(s, StatusCode::PAYLOAD_TOO_LARGE);
        let (s, b) = send(&app, "POST", "/api/nonsense", "{}").await;
        assert_eq!(s, StatusCode::NOT_FOUND);
        assert!(error_text(&b).contains("nonsense"));
        let (s, _) = send(&app, "GET", "/api/a/b/c", Body::empty()).await;
        assert_eq!(s, StatusCode::NOT_FOUND);
        let (s, _) = send(&app, "GET", "/api/design", Body::empty()).await;
        assert_eq!(s, StatusCode::METHOD_NOT_ALLOWED);
        let (s, _) = send(&app, "DELETE", "/api/health", Body::empty()).await;
        assert_eq!(s, StatusCode::METHOD_NOT_ALLOWED);
    }

    #[tokio::test]
    async fn a_panic_is_a_500_and_the_server_keeps_serving() {
        let app = app(&ServeOptions::default());
        let (s, b) = send(&app, "POST", "/api/design", r#"{"panic": true}"#).await;
        assert_eq!(s, StatusCode::INTERNAL_SERVER_ERROR);
        assert!(error_text(&b).contains("keeps serving"));
        let (s, _) = send(&app, "POST", "/api/design", "{}").await;
        assert_eq!(s, StatusCode::OK);
    }

    #[tokio::test]
    async fn a_client_that_never_finishes_its_request_is_disconnected() {
        use tokio::io::{AsyncReadExt, AsyncWriteExt};
        let options = ServeOptions { header_read_timeout: Duration::from_millis(200), ..ServeOptions::default() };
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let addr = listener.local_addr().unwrap();
        let server = tokio::spawn(crate::serve_on(listener, app(&options), &options, std::future::pending()));
        let mut slow = tokio::net::TcpStream::connect(addr).await.unwrap();
        slow.write_all(b"POST /api/design HTTP/1.1\r\nHost: x\r\n").await.unwrap();
        // The server hangs up (an end of stream, or an error) instead of waiting for ever.
        let mut buf = Vec::new();
        let closed = tokio::time::timeout(Duration::from_secs(10), slow.read_to_end(&mut buf)).await;
        assert!(closed.is_ok(), "the slow client is still connected");
        // Meanwhile and after, others are served.
        let mut fast = tokio::net::TcpStream::connect(addr).await.unwrap();
        fast.write_all(b"GET /api/health HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n").await.unwrap();
        let mut reply = String::new();
        fast.read_to_string(&mut reply).await.unwrap();
        assert!(reply.starts_with("HTTP/1.1 200"), "{reply}");
        server.abort();
    }

    #[tokio::test]
    async fn slow_computations_time_out_and_free_their_slot() {
        let options =
            ServeOptions { max_concurrent: 1, compute_timeout: Duration::from_millis(50), ..ServeOptions::default() };
        let app = app(&options);
        let (s, b) = send(&app, "POST", "/api/design", r#"{"sleep_ms": 300}"#).await;
        assert_eq!(s, StatusCode::SERVICE_UNAVAILABLE);
        assert!(error_text(&b).contains("did not finish"));
        // The abandoned computation still holds the only slot; once it ends the next one runs.
        tokio::time::sleep(Duration::from_millis(400)).await;
        let (s, _) = send(&app, "POST", "/api/design", "{}").await;
        assert_eq!(s, StatusCode::OK);
    }
}
