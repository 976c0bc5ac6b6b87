//! What every command prints and writes: the common JSON envelope
//! (`parkjump_version`, `inputs`, `warnings`), the `#` header of every CSV,
//! the output files committed all at once, and readable tables.
//!
//! One [`Run`] per command invocation. A command records its effective
//! inputs ([`Run::input`]) and warnings ([`Run::warn`]), stages its files
//! ([`Run::csv`], [`Run::file`]) and prints its result ([`Run::print_json`]
//! or its own table); `main` then prints the warnings under a text table and
//! commits the files, only when the command succeeded.

use anyhow::Context as _;
use parkjump_io::OutputSet;
use serde::Serialize;
use serde_json::{Map, Value};
use std::cell::RefCell;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;

/// The version written into every output.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// Writes to standard output (what this binary's `print!`/`println!` call).
///
/// Like other Unix filters, the program ends quietly, with success, when the
/// reader of its output has gone away (`parkjump … | head`: the write fails
/// with a broken pipe, as Rust ignores SIGPIPE), instead of std's panic. Any
/// other write failure (a full disk) is an error: message, exit code 2.
///
/// Text is printed in the display units of the running command (see
/// [`crate::units`]: `--units ft` turns "1.50 m" into "4.92 ft"); JSON goes
/// through [`write_stdout_raw`] and stays SI.
pub fn write_stdout(args: std::fmt::Arguments<'_>) {
    let d = crate::units::current();
    if d.ft {
        write_stdout_raw(format_args!("{}", d.text(&args.to_string())));
    } else {
        write_stdout_raw(args);
    }
}

/// [`write_stdout`] without any unit conversion (for JSON).
pub fn write_stdout_raw(args: std::fmt::Arguments<'_>) {
    if let Err(e) = std::io::stdout().lock().write_fmt(args) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: writing to standard output: {e}");
        std::process::exit(2);
    }
}

/// The warning for a figure that leaves out example flights which failed:
/// how many of how many, and why the first one failed (never dropped quietly).
pub fn omitted_flights(failed: usize, of: usize, first_reason: &str) -> String {
    format!("the figure leaves out {failed} of its {of} example flights, which fail (first: {first_reason})")
}

thread_local! {
    /// `Some` while [`capture_json`] runs on this thread: what `print_json` printed.
    static CAPTURED: RefCell<Option<Option<Value>>> = const { RefCell::new(None) };
}

/// Prints `value` as pretty JSON (or hands it to [`capture_json`]).
pub fn print_json(value: &Value) {
    let captured = CAPTURED.with(|c| match c.borrow_mut().as_mut() {
        Some(slot) => {
            *slot = Some(value.clone());
            true
        }
        None => false,
    });
    if !captured {
        write_stdout_raw(format_args!("{}\n", serde_json::to_string_pretty(value).unwrap_or_else(|_| "null".into())));
    }
}

/// Whether [`capture_json`] is running: a command that streams its JSON to
/// stdout must then print it with [`print_json`] instead.
pub fn capturing() -> bool {
    CAPTURED.with(|c| c.borrow().is_some())
}

/// Runs `f` and returns, instead of printing, the JSON it printed with
/// [`print_json`]: how `parkjump serve` answers exactly what `--json` prints.
pub fn capture_json<T>(f: impl FnOnce() -> T) -> (T, Option<Value>) {
    struct Reset;
    impl Drop for Reset {
        fn drop(&mut self) {
            CAPTURED.with(|c| *c.borrow_mut() = None);
        }
    }
    CAPTURED.with(|c| *c.borrow_mut() = Some(None));
    let _reset = Reset;
    let out = f();
    let json = CAPTURED.with(|c| c.borrow_mut().take().flatten());
    (out, json)
}

/// A CSV staged until the command ends, so that its header holds every warning.
struct PendingCsv {
    path: std::path::PathBuf,
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

/// One command invocation: its inputs, warnings and output files.
pub struct Run {
    command: String,
    inputs: Map<String, Value>,
    warnings: Vec<String>,
    json_printed: bool,
    csvs: Vec<PendingCsv>,
    /// The output files, renamed into place by [`Run::finish`].
    pub files: OutputSet,
}

impl Run {
    /// A run of `command` whose parsed flags are `args` (every flag, with
    /// clap's defaults filled in, keyed by its snake_case name).
    pub fn new(command: &str, args: &impl Serialize) -> Self {
        let inputs = match serde_json::to_value(args) {
            Ok(Value::Object(m)) => m,
            _ => Map::new(),
        };
        Self {
            command: command.into(),
            inputs,
            warnings: Vec::new(),
            json_printed: false,
            csvs: Vec::new(),
            files: OutputSet::new(),
        }
    }

    /// Adds every key of `value` (an object, e.g. the rider flags) to the inputs.
    pub fn inputs_from(&mut self, value: &impl Serialize) {
        if let Ok(Value::Object(m)) = serde_json::to_value(value) {
            self.inputs.extend(m);
        }
    }

    /// Records an effective input value (e.g. the rider's conditions after
    /// defaults, or a default the library chose), under `key`.
    pub fn input(&mut self, key: &str, value: impl Serialize) {
        self.inputs.insert(key.into(), serde_json::to_value(value).unwrap_or(Value::Null));
    }

    /// Registers an input file: no output of this run may overwrite it.
    pub fn input_file(&mut self, path: &Path) {
        self.files.input(path);
    }

    /// Checks the output paths a command was given, each with the flag that
    /// gave it, before it does any work: none may be an input file (register
    /// inputs first), a directory or a special file, its directory must exist
    /// (and be a directory), and no two may be the same file. A command that
    /// would fail to write its file at the end fails here instead, before it
    /// prints anything.
    ///
    /// # Errors
    /// The first refused path, named by its flag.
    pub fn check_outputs(&self, outputs: &[(&str, Option<&Path>)]) -> anyhow::Result<()> {
        let given: Vec<(&str, &Path)> = outputs.iter().filter_map(|(f, p)| p.map(|p| (*f, p))).collect();
        for (i, (flag, p)) in given.iter().enumerate() {
            self.files.check(p).map_err(|e| anyhow::anyhow!("{flag}: {e}"))?;
            check_directory(flag, p)?;
            if let Some((first, _)) = given[..i].iter().find(|(_, q)| q == p) {
                anyhow::bail!("{flag}: '{}' is given for two outputs of one command (also {first})", p.display());
            }
        }
        Ok(())
    }

    /// Adds a warning: it goes into `warnings` of the JSON, under the text
    /// table, and into every CSV header.
    pub fn warn(&mut self, text: impl Into<String>) {
        let t = text.into();
        if !self.warnings.contains(&t) {
            self.warnings.push(t);
        }
    }

    /// `body` with the common keys added: `parkjump_version`, `command`,
    /// `inputs` and `warnings` (existing keys of `body` are kept).
    pub fn envelope(&self, body: Value) -> Value {
        let mut o = match body {
            Value::Object(m) => m,
            other => {
                let mut m = Map::new();
                m.insert("result".into(), other);
                m
            }
        };
        o.entry("parkjump_version").or_insert_with(|| Value::from(VERSION));
        o.entry("command").or_insert_with(|| Value::from(self.command.clone()));
        o.entry("inputs").or_insert_with(|| Value::Object(self.inputs.clone()));
        o.insert("warnings".into(), Value::from(self.warnings.clone()));
        Value::Object(o)
    }

    /// Records that the command printed its JSON itself (streamed, with
    /// [`Run::envelope`]), so the warnings are not printed again as text.
    pub fn json_done(&mut self) {
        self.json_printed = true;
    }

    /// The `# warning: …` lines of a CSV, for one that is streamed and
    /// learns its warnings at the end (readers skip `#` lines anywhere).
    pub fn csv_warning_lines(&self) -> Vec<String> {
        self.warnings.iter().map(|w| format!("# warning: {}\n", w.replace('\n', " "))).collect()
    }

    /// Prints `body` in the envelope as pretty JSON.
    pub fn print_json(&mut self, body: Value) {
        self.json_printed = true;
        print_json(&self.envelope(body));
    }

    /// The `#` comment header of a CSV: version, command, inputs (one
    /// compact JSON object) and warnings. Readers of parkjump's own files
    /// skip `#` lines.
    pub fn csv_header(&self) -> String {
        let mut s = format!("# parkjump {VERSION} {}\n", self.command);
        let _ = writeln!(s, "# inputs: {}", Value::Object(self.inputs.clone()));
        for w in &self.warnings {
            let _ = writeln!(s, "# warning: {}", w.replace('\n', " "));
        }
        s
    }

    /// Stages a CSV of text cells (use [`parkjump_io::csv_number`] for
    /// numbers) at `path`; it is written, with its header, by [`Run::finish`].
    ///
    /// # Errors
    /// The path is refused (an input file, given twice, not a regular file).
    ///
    /// Columns whose key ends in `_m` or `_m_s` are written in the display
    /// units (`_ft`, `_mph`; see [`crate::units::Display::column`]).
    pub fn csv(&mut self, path: &Path, header: &[&str], rows: Vec<Vec<String>>) -> anyhow::Result<()> {
        self.check_path(path)?;
        let d = crate::units::current();
        let (header, factors): (Vec<String>, Vec<f64>) = header.iter().map(|h| d.column(h)).unzip();
        let rows = rows
            .into_iter()
            .map(|r| {
                r.into_iter()
                    .enumerate()
                    .map(|(i, c)| match (factors.get(i), c.parse::<f64>()) {
                        (Some(&k), Ok(v)) if k != 1.0 => parkjump_io::csv_number(Some(v * k)),
                        _ => c,
                    })
                    .collect()
            })
            .collect();
        self.csvs.push(PendingCsv { path: path.into(), header, rows });
        Ok(())
    }

    /// Stages a CSV of numbers (every value finite; a non-finite one is an
    /// empty cell).
    ///
    /// # Errors
    /// As [`Run::csv`].
    pub fn csv_numbers(
        &mut self,
        path: &Path,
        header: &[&str],
        rows: impl IntoIterator<Item = Vec<f64>>,
    ) -> anyhow::Result<()> {
        let rows =
            rows.into_iter().map(|r| r.into_iter().map(|v| parkjump_io::csv_number(Some(v))).collect()).collect();
        self.csv(path, header, rows)
    }

    /// Stages a figure as SVG, in the display units (see [`crate::units::figure_in`]).
    ///
    /// # Errors
    /// As [`Run::file`].
    pub fn figure(&mut self, path: &Path, figure: parkjump_plot::Figure) -> anyhow::Result<()> {
        let svg = crate::units::figure_in(crate::units::current(), figure).to_svg();
        self.file(path, svg.as_bytes())
    }

    /// Stages a file with the given content (an SVG, a report).
    ///
    /// # Errors
    /// As [`Run::csv`], or the temporary file cannot be written.
    pub fn file(&mut self, path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
        if self.csvs.iter().any(|c| c.path == path) {
            anyhow::bail!("'{}' is given for two outputs of one command", path.display());
        }
        self.files.write(path, bytes)?;
        Ok(())
    }

    fn check_path(&mut self, path: &Path) -> anyhow::Result<()> {
        // Every check now, before the command does its work; again at the end.
        if self.csvs.iter().any(|c| c.path == path) {
            anyhow::bail!("'{}' is given for two outputs of one command", path.display());
        }
        self.files.check(path)?;
        Ok(())
    }

    /// Ends a successful command: prints the warnings under a text table,
    /// writes the staged CSVs, and renames every output into place.
    ///
    /// # Errors
    /// An output that cannot be written; then no existing file is changed.
    pub fn finish(mut self) -> anyhow::Result<()> {
        if !self.json_printed && !self.warnings.is_empty() {
            for w in &self.warnings {
                println!("WARNING: {w}");
            }
        }
        let header = self.csv_header();
        for c in std::mem::take(&mut self.csvs) {
            let mut w = self.files.create(&c.path)?;
            use std::io::Write as _;
            w.write_all(header.as_bytes()).with_context(|| format!("cannot write {}", c.path.display()))?;
            let cols: Vec<&str> = c.header.iter().map(String::as_str).collect();
            parkjump_io::write_csv_text(&mut w, &cols, c.rows)
                .with_context(|| format!("cannot write {}", c.path.display()))?;
            w.flush().with_context(|| format!("cannot write {}", c.path.display()))?;
        }
        self.files.commit()?;
        Ok(())
    }
}

/// The directory an output file will be written in exists and is a
/// directory, and the path names a file in it (not `dir/` or `..`).
fn check_directory(flag: &str, path: &Path) -> anyhow::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let shown = path.display();
    if path.file_name().is_none() || path.as_os_str().to_string_lossy().ends_with(std::path::MAIN_SEPARATOR) {
        anyhow::bail!("{flag}: cannot write '{shown}': it names a directory, not a file");
    }
    match std::fs::metadata(dir) {
        Ok(m) if m.is_dir() => Ok(()),
        Ok(_) => anyhow::bail!("{flag}: cannot write '{shown}': '{}' is not a directory", dir.display()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            anyhow::bail!("{flag}: cannot write '{shown}': the directory '{}' does not exist", dir.display())
        }
        Err(e) => anyhow::bail!("{flag}: cannot write '{shown}': its directory '{}': {e}", dir.display()),
    }
}

/// A two-column "quantity  value" table.
#[derive(Default)]
pub struct KeyValues {
    rows: Vec<(String, String)>,
}

impl KeyValues {
    pub fn new() -> Self {
        Self::default()
    }
    /// Adds a row with a number printed to `decimals`, and its SI unit
    /// (shown in the display units: `m` in ft, `m/s` in mph with `--units ft`).
    pub fn num(&mut self, name: &str, value: f64, decimals: usize, unit: &str) -> &mut Self {
        self.rows.push((name.into(), crate::units::current().format(value, decimals, unit)));
        self
    }
    /// Adds an optional number ("n/a" when absent).
    pub fn opt(&mut self, name: &str, value: Option<f64>, decimals: usize, unit: &str) -> &mut Self {
        match value {
            Some(v) => self.num(name, v, decimals, unit),
            None => self.text(name, "n/a"),
        }
    }
    /// Adds a text row (its lengths and speeds are shown in the display
    /// units when printed: see [`write_stdout`]).
    pub fn text(&mut self, name: &str, value: impl Into<String>) -> &mut Self {
        self.rows.push((name.into(), value.into()));
        self
    }
    /// Renders with aligned columns.
    pub fn render(&self) -> String {
        let w = self.rows.iter().map(|r| r.0.chars().count()).max().unwrap_or(0);
        let mut s = String::new();
        for (k, v) in &self.rows {
            let _ = writeln!(s, "  {k:<w$}  {v}");
        }
        s
    }
}

/// A cell of a [`Table`].
pub enum Cell {
    /// Text, its numbers scaled with its column's unit (a number rounded
    /// in SI, then converted: for text that holds more than one number).
    Text(String),
    /// A number in its column's SI unit, converted and then written to its
    /// decimals ("-" when there is none).
    Number(Option<f64>, usize),
}

/// A table with a header row and right-aligned numeric columns.
pub struct Table {
    header: Vec<String>,
    rows: Vec<Vec<Cell>>,
}

impl Table {
    pub fn new(header: &[&str]) -> Self {
        Self { header: header.iter().map(|s| s.to_string()).collect(), rows: Vec::new() }
    }
    pub fn row(&mut self, cells: Vec<String>) {
        self.rows.push(cells.into_iter().map(Cell::Text).collect());
    }
    /// A row of cells, text or numbers (see [`Cell`]).
    pub fn row_cells(&mut self, cells: Vec<Cell>) {
        self.rows.push(cells);
    }
    /// Renders with aligned columns; a column whose header has `(m)`,
    /// `(m/s)` or `(m³)` is shown in the display units (its numbers
    /// converted), and so is every length and speed written with its unit in
    /// a cell ("1.50 m"), before the columns are aligned.
    pub fn render(&self) -> String {
        let d = crate::units::current();
        let (header, factors): (Vec<String>, Vec<f64>) = self.header.iter().map(|h| d.label(h)).unzip();
        let rows: Vec<Vec<String>> = self
            .rows
            .iter()
            .map(|r| {
                r.iter()
                    .enumerate()
                    .map(|(i, c)| {
                        let k = factors.get(i).copied().unwrap_or(1.0);
                        match c {
                            Cell::Text(t) => d.text(&crate::units::scale_cell(t, k)),
                            Cell::Number(Some(v), decimals) => crate::units::fixed(v * k, *decimals),
                            Cell::Number(None, _) => "-".into(),
                        }
                    })
                    .collect()
            })
            .collect();
        render_aligned(&header, &rows)
    }
}

/// `rows` under `header`, each column right-aligned to its widest cell.
fn render_aligned(header: &[String], rows: &[Vec<String>]) -> String {
    let n = header.len();
    let mut w: Vec<usize> = header.iter().map(|h| h.chars().count()).collect();
    for r in rows {
        for (i, c) in r.iter().enumerate().take(n) {
            w[i] = w[i].max(c.chars().count());
        }
    }
    let mut s = String::new();
    let line = |cells: &[String], s: &mut String| {
        let parts: Vec<String> = cells.iter().enumerate().map(|(i, c)| format!("{c:>width$}", width = w[i])).collect();
        let _ = writeln!(s, "  {}", parts.join("  "));
    };
    line(header, &mut s);
    let rule: Vec<String> = w.iter().map(|&k| "-".repeat(k)).collect();
    line(&rule, &mut s);
    for r in rows {
        line(r, &mut s);
    }
    s
}

/// `w` as one word of a POSIX shell command line: as it is when it holds
/// only characters no shell treats specially, else in single quotes (a
/// quote inside as `'\''`). The report's command line and the design
/// search's rebuild commands.
pub fn shell_word(w: &str) -> String {
    if !w.is_empty() && w.chars().all(|c| c.is_ascii_alphanumeric() || "-_./:,=+@%".contains(c)) {
        w.to_string()
    } else {
        format!("'{}'", w.replace('\'', r"'\''"))
    }
}
