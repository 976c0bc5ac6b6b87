//! The parkjump workbench in a browser: an HTTP server, its pages and its JSON API.
//!
//! This crate knows HTTP and nothing of physics or of the command line. It
//! meets the rest of parkjump at one trait, [`Engine`]: "run the command
//! `design` with these inputs and give me what `--json` prints (and the files
//! its output flags would write)". The CLI implements it by parsing the inputs
//! as its own flags, so the API answers exactly what the CLI prints.
//!
//! What the server guarantees:
//! - every asset is compiled into the binary (no CDN, no network);
//! - the engine runs on the blocking thread pool, at most
//!   [`ServeOptions::max_concurrent`] at a time, each answer within
//!   [`ServeOptions::compute_timeout`] (503 otherwise);
//! - request bodies over [`ServeOptions::body_limit_bytes`] are refused (413),
//!   a request that takes longer than [`ServeOptions::request_timeout`] in
//!   total (a slow or abandoned client) gets 408;
//! - a client that has not sent its request head within
//!   [`ServeOptions::header_read_timeout`] is disconnected, and at most
//!   [`ServeOptions::max_connections`] are served at once;
//! - a panic in the engine or a handler becomes a 500 and the server keeps serving;
//! - malformed JSON is a 400, bad values a 422 `{"error": "..."}`.

mod api;
mod pages;

use axum::Router;
use serde_json::{Map, Value};
use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;

pub use api::{router, API_COMMANDS};

/// Inputs of one API call: keys are the CLI's flag names with underscores
/// (`slope_deg` for `--slope-deg`), values JSON numbers, strings, booleans
/// (a `true` switch flag) or lists (comma-separated flag values).
pub type Inputs = Map<String, Value>;

/// What a command produced.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// Exactly what the command's `--json` prints.
    pub json: Value,
    /// The file an output flag wrote, when one was asked for (e.g. the SVG of `--svg`).
    pub file: Option<Vec<u8>>,
}

/// A file output of a command, requested as `POST /api/{command}/{name}`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Artifact {
    /// URL segment and the CLI flag that writes it (`svg` for `--svg`).
    pub name: &'static str,
    /// The HTTP content type of the file.
    pub content_type: &'static str,
}

/// The commands behind the API.
pub trait Engine: Send + Sync + 'static {
    /// The file outputs `command` can produce (empty for an unknown command).
    fn artifacts(&self, command: &str) -> Vec<Artifact>;

    /// Runs `command` with `inputs`; with `artifact`, also returns that file.
    ///
    /// # Errors
    /// [`InputError`] when the inputs are refused or have no solution: its
    /// message names the input key as the caller spelled it, the value and
    /// the accepted range. Anything else is a bug, and may panic.
    fn run(&self, command: &str, inputs: &Inputs, artifact: Option<&str>) -> Result<Outcome, InputError>;
}

/// Bad input, or no solution for it: a 422 with this message.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct InputError {
    /// Names the key, the value and the accepted range.
    pub message: String,
}

impl InputError {
    /// An error with this message.
    pub fn new(message: impl Into<String>) -> Self {
        Self { message: message.into() }
    }
}

/// Limits of the server.
#[derive(Debug, Clone)]
pub struct ServeOptions {
    /// Largest request body accepted, bytes (413 above).
    pub body_limit_bytes: usize,
    /// Engine runs at once; further requests wait for a slot.
    pub max_concurrent: usize,
    /// Longest wait for a slot plus computation, after which the answer is 503.
    pub compute_timeout: Duration,
    /// Longest whole request, body upload included, after which the answer is 408.
    pub request_timeout: Duration,
    /// Longest wait for a request's head (method, path, headers); a client
    /// slower than this is disconnected.
    pub header_read_timeout: Duration,
    /// Connections served at once; further clients wait to be accepted.
    pub max_connections: usize,
}

/// Largest request body by default: 10 MB, room for a survey of about 300 000 points.
pub const DEFAULT_BODY_LIMIT_BYTES: usize = 10 * 1024 * 1024;

impl Default for ServeOptions {
    fn default() -> Self {
        let cores = std::thread::available_parallelism().map_or(2, |n| n.get());
        Self {
            body_limit_bytes: DEFAULT_BODY_LIMIT_BYTES,
            // A design takes milliseconds: a few per core keeps every core busy
            // without letting a burst of sweeps pile up unbounded work.
            max_concurrent: 2 * cores,
            compute_timeout: Duration::from_secs(20),
            request_timeout: Duration::from_secs(30),
            header_read_timeout: Duration::from_secs(10),
            // Far above what a few browser tabs and scripts open, far below
            // the usual limit of 1024 open files.
            max_connections: 256,
        }
    }
}

/// The whole application: the pages and the API.
pub fn app(engine: Arc<dyn Engine>, options: &ServeOptions) -> Router {
    pages::router().merge(router(engine, options))
}

/// Binds `host:port` (port 0: a free one), prints `listening on http://HOST:PORT`
/// on stdout and serves until Ctrl-C.
///
/// # Errors
/// When the address cannot be bound or the runtime cannot start.
pub fn serve_blocking(
    engine: Arc<dyn Engine>,
    host: &str,
    port: u16,
    options: &ServeOptions,
    on_listening: impl FnOnce(&str),
) -> std::io::Result<()> {
    let runtime = tokio::runtime::Builder::new_multi_thread().enable_all().build()?;
    runtime.block_on(async move {
        let listener = tokio::net::TcpListener::bind((host, port)).await?;
        let addr: SocketAddr = listener.local_addr()?;
        let url = format!("http://{}", addr);
        println!("listening on {url}");
        on_listening(&url);
        let app = app(engine, options);
        serve_on(listener, app, options, async {
            let _ = tokio::signal::ctrl_c().await;
        })
        .await
    })
}

/// Serves `app` on `listener` until `shutdown` resolves: each connection in its
/// own task, at most [`ServeOptions::max_connections`] at once, and a client
/// that does not finish sending its request head within
/// [`ServeOptions::header_read_timeout`] is disconnected (a slow or abandoned
/// client cannot hold a connection open).
///
/// # Errors
/// None in practice: a failed accept (e.g. out of file descriptors) is
/// reported on stderr and the loop goes on.
pub fn serve_on(
    listener: tokio::net::TcpListener,
    app: Router,
    options: &ServeOptions,
    shutdown: impl std::future::Future<Output = ()>,
) -> impl std::future::Future<Output = std::io::Result<()>> {
    let connections = Arc::new(tokio::sync::Semaphore::new(options.max_connections.max(1)));
    let header_timeout = options.header_read_timeout;
    accept_loop(listener, app, connections, header_timeout, shutdown)
}

async fn accept_loop(
    listener: tokio::net::TcpListener,
    app: Router,
    connections: Arc<tokio::sync::Semaphore>,
    header_timeout: Duration,
    shutdown: impl std::future::Future<Output = ()>,
) -> std::io::Result<()> {
    use hyper_util::rt::{TokioExecutor, TokioIo, TokioTimer};
    use hyper_util::service::TowerToHyperService;
    tokio::pin!(shutdown);
    loop {
        let permit = tokio::select! {
            p = Arc::clone(&connections).acquire_owned() => p.expect("the semaphore is never closed"),
            () = &mut shutdown => return Ok(()),
        };
        let stream = tokio::select! {
            r = listener.accept() => match r {
                Ok((stream, _)) => stream,
                Err(e) => {
                    eprintln!("warning: accepting a connection: {e}");
                    tokio::time::sleep(Duration::from_millis(50)).await;
                    continue;
                }
            },
            () = &mut shutdown => return Ok(()),
        };
        let service = TowerToHyperService::new(app.clone());
        tokio::spawn(async move {
            let _permit = permit;
            let mut builder = hyper_util::server::conn::auto::Builder::new(TokioExecutor::new());
            builder.http1().timer(TokioTimer::new()).header_read_timeout(header_timeout);
            // A client that goes away mid-request is not an error of the server.
            let _ = builder.serve_connection(TokioIo::new(stream), service).await;
        });
    }
}
