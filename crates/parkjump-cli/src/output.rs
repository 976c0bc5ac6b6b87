//! Readable tables and JSON for the terminal.

use serde_json::Value;
use std::fmt::Write as _;

/// Prints `value` as pretty JSON.
pub fn print_json(value: &Value) {
    println!("{}", serde_json::to_string_pretty(value).unwrap_or_else(|_| "null".into()));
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
    /// Adds a row with a number printed to `decimals`, and a unit.
    pub fn num(&mut self, name: &str, value: f64, decimals: usize, unit: &str) -> &mut Self {
        self.rows.push((name.into(), format!("{value:.decimals$} {unit}").trim_end().into()));
        self
    }
    /// Adds an optional number ("n/a" when absent).
    pub fn opt(&mut self, name: &str, value: Option<f64>, decimals: usize, unit: &str) -> &mut Self {
        match value {
            Some(v) => self.num(name, v, decimals, unit),
            None => self.text(name, "n/a"),
        }
    }
    /// Adds a text row.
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

/// A table with a header row and right-aligned numeric columns.
pub struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    pub fn new(header: &[&str]) -> Self {
        Self { header: header.iter().map(|s| s.to_string()).collect(), rows: Vec::new() }
    }
    pub fn row(&mut self, cells: Vec<String>) {
        self.rows.push(cells);
    }
    pub fn render(&self) -> String {
        let n = self.header.len();
        let mut w: Vec<usize> = self.header.iter().map(|h| h.chars().count()).collect();
        for r in &self.rows {
            for (i, c) in r.iter().enumerate().take(n) {
                w[i] = w[i].max(c.chars().count());
            }
        }
        let mut s = String::new();
        let line = |cells: &[String], s: &mut String| {
            let parts: Vec<String> =
                cells.iter().enumerate().map(|(i, c)| format!("{c:>width$}", width = w[i])).collect();
            let _ = writeln!(s, "  {}", parts.join("  "));
        };
        line(&self.header, &mut s);
        let rule: Vec<String> = w.iter().map(|&k| "-".repeat(k)).collect();
        line(&rule, &mut s);
        for r in &self.rows {
            line(r, &mut s);
        }
        s
    }
}
