//! Display units at the edge, in one place: `--units ft` shows lengths in
//! feet and speeds in mph in every human output (text tables, CSV columns,
//! figure axes and captions, the report, the build sheet). JSON stays SI,
//! its keys naming the unit (`efh_m`, `speed_m_s`).
//!
//! Inside, everything is SI; a command never converts by hand. What it
//! prints goes through [`crate::output::KeyValues`] and
//! [`crate::output::Table`], its CSVs through [`crate::output::Run`], its
//! figures through [`figure_in`]: each asks [`current`] (set by `main` from
//! the command's `--units` for the duration of one command) and converts
//! with the functions here.
//!
//! What converts: a number followed by ` m` or ` m/s` in text; a column or
//! axis whose label ends in `(m)` or `(m/s)`; a CSV column whose key ends in
//! `_m` or `_m_s` (renamed `_ft`, `_mph`); snow in ft² per ft of width and
//! ft³. What stays as given: angles (°),
//! times (s), accelerations (g), and the rider and air parameters, whose
//! flags are SI (mass kg, C_dA m², air density kg/m³).

use parkjump_plot::Figure;
use std::cell::Cell;

/// Metres per international foot.
pub const M_PER_FT: f64 = parkjump_io::METRES_PER_FOOT;
/// mph per m/s (1 mile = 1609.344 m).
pub const MPH_PER_M_S: f64 = 3600.0 / 1609.344;

/// The help of `--units`, the same on every command.
const UNITS_HELP: &str = "Length unit of every table, CSV column, figure and report, and of the input files \
                          (surveys, terrain; see --file-units): m, or ft (speeds then in mph). JSON stays SI (its \
                          keys name the unit); flags keep the unit in their names (--lip-height-m is metres), \
                          except --station-step";

/// The `--units` flag, shared by every command.
#[derive(Debug, Clone, clap::Args, serde::Serialize)]
pub struct UnitsArgs {
    #[arg(long, default_value = "m", value_name = "UNIT", global = true, help = UNITS_HELP,
          value_parser = crate::input::checked::<parkjump_io::Units>)]
    pub units: String,
}

impl UnitsArgs {
    /// The unit of lengths in input files, unless `--file-units` says otherwise.
    ///
    /// # Errors
    /// The flag is neither m nor ft.
    pub fn file_units(&self) -> anyhow::Result<parkjump_io::Units> {
        self.units.parse().map_err(|e| anyhow::anyhow!("--units: {e}"))
    }

    /// The display units of the flag.
    ///
    /// # Errors
    /// As [`Self::file_units`].
    pub fn display(&self) -> anyhow::Result<Display> {
        Ok(Display { ft: self.file_units()? == parkjump_io::Units::Feet })
    }
}

/// Lengths and speeds as a reader wants them.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Display {
    /// Feet and mph instead of metres and m/s.
    pub ft: bool,
}

thread_local! {
    /// The display units of the command running on this thread.
    static CURRENT: Cell<Display> = const { Cell::new(Display { ft: false }) };
}

/// The display units of the command running on this thread (metres when none is).
pub fn current() -> Display {
    CURRENT.with(Cell::get)
}

/// While alive, [`current`] is the given units; dropping it restores the previous ones.
pub struct Scope(Display);

impl Drop for Scope {
    fn drop(&mut self) {
        CURRENT.with(|c| c.set(self.0));
    }
}

/// Sets the display units of this thread's command (see [`Scope`]).
pub fn scoped(d: Display) -> Scope {
    Scope(CURRENT.with(|c| c.replace(d)))
}

impl Display {
    /// The display units of a command's parsed flags (`units` key of its
    /// inputs), metres when it has none.
    ///
    /// # Errors
    /// The flag is neither m nor ft.
    pub fn of_inputs(inputs: &serde_json::Value) -> anyhow::Result<Display> {
        match inputs.get("units").and_then(|u| u.as_str()) {
            Some(u) => UnitsArgs { units: u.to_string() }.display(),
            None => Ok(Display::default()),
        }
    }
    /// A length in the display unit.
    pub fn len(self, m: f64) -> f64 {
        if self.ft {
            m / M_PER_FT
        } else {
            m
        }
    }
    /// The length unit's symbol.
    pub fn len_unit(self) -> &'static str {
        if self.ft {
            "ft"
        } else {
            "m"
        }
    }
    /// A speed in the display unit.
    pub fn speed(self, m_s: f64) -> f64 {
        if self.ft {
            m_s * MPH_PER_M_S
        } else {
            m_s
        }
    }
    /// The speed unit's symbol.
    pub fn speed_unit(self) -> &'static str {
        if self.ft {
            "mph"
        } else {
            "m/s"
        }
    }
    /// The speed unit as a CSV/JSON key suffix.
    pub fn speed_key(self) -> &'static str {
        if self.ft {
            "mph"
        } else {
            "m_s"
        }
    }

    /// A value with SI unit symbol `unit` ("m", "m/s", "m³" of snow;
    /// anything else is kept) in the display units: (value, unit).
    pub fn quantity(self, value: f64, unit: &str) -> (f64, String) {
        match (self.ft, unit) {
            (true, "m") => (self.len(value), "ft".into()),
            (true, "m/s") => (self.speed(value), "mph".into()),
            (true, "m³") => (value * M_PER_FT.powi(-3), "ft³".into()),
            _ => (value, unit.into()),
        }
    }

    /// A value with SI unit symbol `unit` written to `decimals` in the
    /// display units, its unit after it: `1.5, 2, "m"` is "1.50 m", or
    /// "4.92 ft" in feet (converted before it is rounded, not after).
    pub fn format(self, value: f64, decimals: usize, unit: &str) -> String {
        let (value, unit) = self.quantity(value, unit);
        format!("{} {unit}", fixed(value, decimals)).trim_end().into()
    }

    /// A CSV column key in the display units, with the factor for its
    /// values: `x_m` → `x_ft`, `speed_m_s` → `speed_mph`; other keys (`_deg`,
    /// `_s`, `_g`, `_kg`, `cda_m2`, …) unchanged with factor 1.
    pub fn column(self, key: &str) -> (String, f64) {
        if !self.ft {
            return (key.into(), 1.0);
        }
        if let Some(stem) = key.strip_suffix("_m_s") {
            (format!("{stem}_mph"), MPH_PER_M_S)
        } else if let Some(stem) = key.strip_suffix("_m") {
            (format!("{stem}_ft"), 1.0 / M_PER_FT)
        } else {
            (key.into(), 1.0)
        }
    }

    /// A human label (table header, axis label) in the display units, with
    /// the factor for its numbers: `x (m)` → `x (ft)`, `speed (m/s)` →
    /// `speed (mph)`.
    pub fn label(self, label: &str) -> (String, f64) {
        if !self.ft {
            return (label.into(), 1.0);
        }
        if label.contains("(m/s)") {
            (label.replace("(m/s)", "(mph)"), MPH_PER_M_S)
        } else if label.contains("(m³)") {
            (label.replace("(m³)", "(ft³)"), M_PER_FT.powi(-3))
        } else if label.contains("(m)") {
            (label.replace("(m)", "(ft)"), 1.0 / M_PER_FT)
        } else {
            (label.into(), 1.0)
        }
    }

    /// Free text in the display units: every number (or range of numbers
    /// joined by `–`, `…`, ` to `) followed by ` m` or ` m/s` is converted,
    /// with its decimals kept (at least one for a converted integer), and
    /// `(m)`, `(m/s)` become `(ft)`, `(mph)`. Other units are left alone.
    pub fn text(self, s: &str) -> String {
        if !self.ft {
            return s.into();
        }
        let s = s.replace("(m/s)", "(mph)").replace("(m)", "(ft)");
        let c: Vec<char> = s.chars().collect();
        let mut out = String::with_capacity(s.len() + 8);
        let mut i = 0;
        while i < c.len() {
            let boundary = i == 0 || !(c[i - 1].is_alphanumeric() || matches!(c[i - 1], '.' | '_'));
            if let Some(run) = boundary.then(|| number_run(&c, i)).flatten() {
                let mut j = run.end;
                while j < c.len() && c[j] == ' ' {
                    j += 1;
                }
                if let Some((len, factor, unit)) = unit_at(&c, j) {
                    let mut at = i;
                    for &(a, b) in &run.numbers {
                        out.extend(&c[at..a]);
                        out.push_str(&scale_number(&c[a..b].iter().collect::<String>(), factor));
                        at = b;
                    }
                    out.extend(&c[at..j]);
                    out.push_str(unit);
                    i = j + len;
                    continue;
                }
                out.extend(&c[i..run.end]);
                i = run.end;
                continue;
            }
            out.push(c[i]);
            i += 1;
        }
        out
    }
}

/// Numbers (start, end char indices) joined by range separators, and where the run ends.
struct NumberRun {
    numbers: Vec<(usize, usize)>,
    end: usize,
}

fn number_at(c: &[char], i: usize) -> Option<usize> {
    let mut j = i;
    if j < c.len() && matches!(c[j], '-' | '+' | '−') {
        j += 1;
    }
    let digits = |mut k: usize| {
        while k < c.len() && c[k].is_ascii_digit() {
            k += 1;
        }
        k
    };
    let k = digits(j);
    if k == j {
        return None;
    }
    let k = if k + 1 < c.len() && c[k] == '.' && c[k + 1].is_ascii_digit() { digits(k + 1) } else { k };
    // An exponent (`1e-308 m`, as `ranges::readable` writes a tiny value):
    // part of the number, so that it is scaled whole.
    if k < c.len() && matches!(c[k], 'e' | 'E') {
        let sign = usize::from(k + 1 < c.len() && matches!(c[k + 1], '-' | '+'));
        let start = k + 1 + sign;
        let end = digits(start);
        if end > start && (end >= c.len() || !c[end].is_alphanumeric()) {
            return Some(end);
        }
    }
    Some(k)
}

fn number_run(c: &[char], i: usize) -> Option<NumberRun> {
    let first = number_at(c, i)?;
    let mut run = NumberRun { numbers: vec![(i, first)], end: first };
    loop {
        let rest: String = c[run.end..c.len().min(run.end + 5)].iter().collect();
        let sep =
            ["–", " – ", "…", " … ", " to "].iter().filter(|s| rest.starts_with(**s)).map(|s| s.chars().count()).max();
        let Some(n) = sep else { break };
        match number_at(c, run.end + n) {
            Some(e) => {
                run.numbers.push((run.end + n, e));
                run.end = e;
            }
            None => break,
        }
    }
    Some(run)
}

/// A length, speed or snow unit at `j` ("m/s"; "m" not followed by a
/// letter, digit, `²`, `³` or `/`; "m² per m of width"; "m³"): (chars,
/// factor, display unit). A bare "m²" (C_dA) is a rider parameter and stays.
fn unit_at(c: &[char], j: usize) -> Option<(usize, f64, &'static str)> {
    let free = |k: usize| k >= c.len() || !(c[k].is_alphanumeric() || matches!(c[k], '²' | '³' | '/' | '_'));
    if c.get(j) != Some(&'m') {
        return None;
    }
    let ahead: String = c[j..c.len().min(j + 18)].iter().collect();
    if ahead.starts_with("m² per m of width") {
        // Snow cross-section per unit width: an area over a length.
        return Some((17, 1.0 / M_PER_FT, "ft² per ft of width"));
    }
    if ahead.starts_with('m') && c.get(j + 1) == Some(&'³') && free(j + 2) {
        return Some((2, M_PER_FT.powi(-3), "ft³"));
    }
    if c.get(j + 1) == Some(&'/') && c.get(j + 2) == Some(&'s') && free(j + 3) {
        return Some((3, MPH_PER_M_S, "mph"));
    }
    free(j + 1).then_some((1, 1.0 / M_PER_FT, "ft"))
}

/// `text` (a number) times `factor`, with as many decimals as it had (at
/// least one when it had none and is converted).
pub fn scale_number(text: &str, factor: f64) -> String {
    let t = text.replace('−', "-");
    let Ok(v) = t.parse::<f64>() else { return text.into() };
    if factor == 1.0 {
        return text.into();
    }
    if t.contains(['e', 'E']) {
        return parkjump::ranges::readable(v * factor);
    }
    let decimals = t.split_once('.').map_or(1, |(_, d)| d.len());
    let r = fixed(v * factor, decimals);
    let zero = r.chars().all(|ch| ch == '0' || ch == '.');
    if text.starts_with('+') && v >= 0.0 && !zero {
        format!("+{r}")
    } else {
        r
    }
}

/// `v` to `decimals`, a value that rounds to zero without its sign (`-0.0`
/// reads as a sign error on a build sheet).
pub fn fixed(v: f64, decimals: usize) -> String {
    let r = format!("{v:.decimals$}");
    if r.trim_start_matches('-').chars().all(|ch| ch == '0' || ch == '.') {
        r.trim_start_matches('-').to_string()
    } else {
        r
    }
}

/// Decimals of every EFH a figure or table writes (its cells, its lines'
/// labels), and so of the criterion they are read against.
pub const EFH_DECIMALS: usize = 2;

/// A limit in metres as text, "1.50 m", to be read against values written
/// to `decimals`: with that many decimals (more when the limit needs them to
/// be exact, up to 6), so that `--units ft`, which keeps a number's
/// decimals, shows it as precisely as those values ("4.92 ft", where "1.5 m"
/// would read "4.9 ft" beside a cell of 4.95 that is over it).
pub fn limit_text(limit_m: f64, decimals: usize) -> String {
    let exact = (decimals..=6)
        .find(|&d| {
            let k = 10f64.powi(d as i32);
            ((limit_m * k).round() / k - limit_m).abs() <= 1e-9 * limit_m.abs().max(1.0)
        })
        .unwrap_or(6.max(decimals));
    format!("{} m", fixed(limit_m, exact))
}

/// Every number in a table cell times `factor` (a cell like `1.20 … 1.45`).
pub fn scale_cell(cell: &str, factor: f64) -> String {
    if factor == 1.0 {
        return cell.into();
    }
    let c: Vec<char> = cell.chars().collect();
    let mut out = String::new();
    let mut i = 0;
    while i < c.len() {
        let boundary = i == 0 || !(c[i - 1].is_alphanumeric() || c[i - 1] == '.');
        if let Some(e) = boundary.then(|| number_at(&c, i)).flatten() {
            out.push_str(&scale_number(&c[i..e].iter().collect::<String>(), factor));
            i = e;
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

/// A heat-map cell's label in a unit `k` times the SI one: a label that is
/// the cell's SI value written to some decimals is written again from the
/// converted value, to as many ("1.50" of 1.5049 m is "4.94" ft, not the
/// "4.92" that converting the rounded label gives); any other label has its
/// numbers scaled.
fn cell_label(label: &str, si: Option<f64>, k: f64) -> String {
    if let (Some(v), Ok(shown), Some((_, d))) = (si, label.parse::<f64>(), label.split_once('.')) {
        let decimals = d.len();
        if d.chars().all(|c| c.is_ascii_digit()) && fixed(v, decimals) == fixed(shown, decimals) {
            return fixed(v * k, decimals);
        }
    }
    scale_cell(label, k)
}

/// The figure in the display units: an axis whose label has `(m)` is
/// scaled to feet, `(m/s)` to mph, and the labels say so; the title,
/// subtitle and every legend and landmark text read in the same units; a
/// heat map's values and the numbers of its cell labels follow its colour
/// bar's label (`largest EFH (m)`).
pub fn figure_in(d: Display, mut f: Figure) -> Figure {
    if !d.ft {
        return f;
    }
    f.title = d.text(&f.title);
    f.subtitle = d.text(&f.subtitle);
    f.charts = f
        .charts
        .into_iter()
        .map(|c| {
            let (xl, kx) = d.label(&c.x_label);
            let (yl, ky) = d.label(&c.y_label);
            let mut c = c.scaled(kx, ky);
            c.x_label = xl;
            c.y_label = yl;
            c.y2_label = c.y2_label.map(|l| d.text(&l));
            c.title = d.text(&c.title);
            for s in &mut c.series {
                s.label = d.text(&s.label);
            }
            for h in &mut c.hlines {
                h.label = d.text(&h.label);
            }
            for m in &mut c.marks {
                m.label = d.text(&m.label);
            }
            // A heat map's values (and its colour scale) in the unit of its colour bar's label.
            if let Some(cells) = &mut c.cells {
                let (label, k) = d.label(&cells.label);
                cells.label = label;
                cells.missing_label = d.text(&cells.missing_label);
                // Labels first, from the SI values they were written from.
                for (labels, values) in cells.labels.iter_mut().zip(&cells.values) {
                    for (l, v) in labels.iter_mut().zip(values.iter().chain(std::iter::repeat(&None))) {
                        *l = cell_label(l, *v, k);
                    }
                }
                cells.values.iter_mut().flatten().flatten().for_each(|v| *v *= k);
                let sc = &mut cells.scale;
                (sc.lo, sc.level, sc.hi) = (sc.lo * k, sc.level * k, sc.hi * k);
            }
            c
        })
        .collect();
    f
}

#[cfg(test)]
mod tests {
    use super::*;
    use parkjump_plot::{Chart, Color};

    const FT: Display = Display { ft: true };

    #[test]
    fn feet_and_mph() {
        assert!((FT.len(0.3048) - 1.0).abs() < 1e-12);
        assert!((FT.speed(10.0) - 22.369).abs() < 1e-3);
        let c = Chart::new("", "x from the lip (m)", "speed (m/s)").line("v", vec![(3.048, 1.0)], Color::palette(0));
        let f = figure_in(FT, Figure::new("t", "s", vec![c]));
        assert_eq!(f.charts[0].x_label, "x from the lip (ft)");
        assert_eq!(f.charts[0].y_label, "speed (mph)");
        let p = f.charts[0].series[0].points[0];
        assert!((p.0 - 10.0).abs() < 1e-9 && (p.1 - MPH_PER_M_S).abs() < 1e-12);
    }

    #[test]
    fn text_converts_lengths_and_speeds_only() {
        assert_eq!(FT.text("EFH 1.50 m, above"), "EFH 4.92 ft, above");
        assert_eq!(FT.text("at 10.0 m/s from x = 3.048 m."), "at 22.4 mph from x = 10.000 ft.");
        assert_eq!(FT.text("zone 3.048–6.096 m long"), "zone 10.000–20.000 ft long");
        assert_eq!(FT.text("from 0.3048 to 3.048 m"), "from 1.0000 to 10.000 ft");
        assert_eq!(FT.text("x (m)"), "x (ft)");
        // Not lengths: a mass symbol, minutes, areas, a time, g, an equation number.
        for s in ["m = 75 kg", "in 3 min", "C_dA = 0.557 m²", "in 12.5 ms", "2 g", "Eq. 20", "10 mph"] {
            assert_eq!(FT.text(s), s);
        }
        assert_eq!(Display { ft: false }.text("1.5 m"), "1.5 m");
        assert_eq!(FT.text("an integer 4 m"), "an integer 13.1 ft");
        assert_eq!(FT.text("snow 3.048 m² per m of width, 1 m³"), "snow 10.000 ft² per ft of width, 35.3 ft³");
        assert_eq!(FT.text("x = -0.001 m"), "x = -0.003 ft");
        // A tiny or huge value written with an exponent is scaled whole.
        assert_eq!(FT.text("lip 1e-308 m above"), "lip 3.28084e-308 ft above");
        assert_eq!(FT.text("pop 3e5 m/s"), "pop 671081 mph");
    }

    #[test]
    fn columns_and_labels() {
        assert_eq!(FT.column("x_m"), ("x_ft".into(), 1.0 / M_PER_FT));
        assert_eq!(FT.column("takeoff_speed_m_s"), ("takeoff_speed_mph".into(), MPH_PER_M_S));
        for k in ["pitch_deg", "cda_m2", "air_density_kg_m3", "flight_time_s", "friction"] {
            assert_eq!(FT.column(k), (k.into(), 1.0));
        }
        assert_eq!(FT.label("EFH low … high (m)").0, "EFH low … high (ft)");
        assert_eq!(scale_cell("0.3048 … 0.6096", 1.0 / M_PER_FT), "1.0000 … 2.0000");
        assert_eq!(scale_cell("-", 1.0 / M_PER_FT), "-");
        assert_eq!(scale_number("-0.00", 1.0 / M_PER_FT), "0.00");
    }

    #[test]
    fn a_limit_reads_as_precisely_as_the_values_it_is_compared_with() {
        assert_eq!(limit_text(1.5, EFH_DECIMALS), "1.50 m");
        assert_eq!(FT.text(&limit_text(1.5, EFH_DECIMALS)), "4.92 ft");
        // A limit that needs more decimals keeps them.
        assert_eq!(limit_text(1.234, 2), "1.234 m");
        assert_eq!(limit_text(1.0, 2), "1.00 m");
        assert_eq!(limit_text(1.0 / 3.0, 2), "0.333333 m");
    }

    #[test]
    fn snow_volumes_convert_before_they_are_rounded() {
        assert_eq!(FT.format(1020.45, 0, "m³"), "36037 ft³");
        assert_eq!(FT.label("snow (m³)"), ("snow (ft³)".into(), M_PER_FT.powi(-3)));
        assert_eq!(FT.format(-0.0001, 2, "m"), "0.00 ft");
        assert_eq!(Display { ft: false }.format(1.5, 2, "m"), "1.50 m");
    }

    #[test]
    fn a_heat_map_cell_label_is_written_again_from_its_value() {
        use parkjump_plot::{Cells, ColorScale};
        // 1.5049 m is over a 1.5 m limit: "1.50" in metres, 4.937 ft; the
        // rounded label converted would read 4.92, the limit itself.
        let cells = Cells {
            xs: vec![0.0, 1.0],
            ys: vec![0.0],
            values: vec![vec![Some(1.5049), None]],
            scale: ColorScale::criterion(0.0, 1.5, 2.0),
            label: "worst EFH (m)".into(),
            missing_label: "none".into(),
            labels: vec![vec!["1.50".into(), "-".into()]],
            centre_ticks: true,
        };
        let c = Chart::new("", "x (m)", "y (m)").with_cells(cells);
        let f = figure_in(FT, Figure::new("t", "s", vec![c]));
        let labels = &f.charts[0].cells.as_ref().unwrap().labels;
        assert_eq!(labels[0], vec!["4.94".to_string(), "-".to_string()]);
        assert_eq!(cell_label("about 1.50", Some(1.5049), 1.0 / M_PER_FT), "about 4.92");
    }
}
