//! Reading a surveyed profile from a file into a smoothed [`MeasuredProfile`].

use anyhow::{anyhow, Context};
use clap::Args;
use parkjump::ranges::MAX_ABS_TAKEOFF_DEG;
use parkjump::surfaces::measured::{Projection, MAX_SURVEY_ANGLE_DEG};
use parkjump::surfaces::{inclinometer_to_xy, project_enz, MeasuredProfile, SmoothingOptions};
use parkjump::Error;
use parkjump_io::{Layout, Units};
use std::path::Path;

/// How to read a profile file.
#[derive(Debug, Clone, Args, serde::Serialize)]
#[command(next_help_heading = "Reading profile files")]
pub struct ProfileFormatArgs {
    #[command(flatten)]
    #[serde(flatten)]
    pub units: crate::units::UnitsArgs,
    /// Length unit of the input files when it differs from --units: m or ft (e.g. a survey in metres,
    /// shown in feet: --units ft --file-units m) [default: the --units unit]
    #[arg(long, value_name = "UNIT", global = true, value_parser = checked::<Units>)]
    pub file_units: Option<String>,
    /// Layout: xy (x, y columns), distance-angle (distance along the surface, surface angle in degrees
    /// from the horizontal, positive where it rises in the direction of travel: a takeoff reads positive,
    /// a landing negative) or enz (easting, northing, elevation: projected onto the jump's centre line)
    #[arg(long, default_value = "xy", value_name = "LAYOUT", global = true, value_parser = checked::<Layout>)]
    pub format: String,
    /// 1-based data row of the takeoff lip (distance-angle and enz; also xy): readings before it are the
    /// ramp, after it the landing; the lip becomes the origin [default: the first row]
    #[arg(long, value_name = "N", global = true)]
    pub lip_row: Option<usize>,
    /// Azimuth of the jump's centre line for enz surveys, degrees clockwise from north, in the direction
    /// of travel [default: fitted to the points]
    #[arg(long, value_name = "DEG", global = true)]
    pub azimuth_deg: Option<f64>,
    /// The survey's error, m: the surface passes within this of every surveyed point
    #[arg(long, default_value_t = SmoothingOptions::default().survey_sigma_m, value_name = "M", global = true)]
    pub survey_sigma_m: f64,
    /// Smoothing bandwidth of the survey, m [default: chosen from the data by cross-validation]
    #[arg(long, value_name = "M", global = true)]
    pub smoothing_m: Option<f64>,
}

/// A profile read from a file, with the file's row numbers.
pub struct LoadedProfile {
    pub profile: MeasuredProfile,
    /// The points in metres, origin at the lip (x,y files shifted by the
    /// given origin; with a lip row, by the lip point).
    pub points_m: Vec<(f64, f64)>,
    /// The file row of each point.
    pub rows: Vec<usize>,
    /// The representation options used.
    pub smoothing: SmoothingOptions,
    /// The lip's reading angle, rad (distance-angle files): the ramp angle at the lip.
    pub first_angle_rad: Option<f64>,
    /// The lip's data row (1-based) when one was given or implied (distance-angle, enz).
    pub lip_row: Option<usize>,
    /// How an enz survey was projected.
    pub projection: Option<Projection>,
    /// Where the lip's reading is, for messages: "data row 1 (row 2 of FILE)".
    lip_place: Option<String>,
}

impl LoadedProfile {
    /// The file row of the 1-based point `point` of `subset`, whose points
    /// are a subset of [`Self::points_m`] (found by value).
    pub fn row_of(&self, subset: &[(f64, f64)], point: usize) -> Option<usize> {
        let p = subset.get(point.checked_sub(1)?)?;
        self.points_m.iter().position(|q| q == p).and_then(|i| self.rows.get(i).copied())
    }

    /// The lip's reading of a distance-angle survey taken as the takeoff
    /// angle, rad (`None` for other layouts): within ±[`MAX_ABS_TAKEOFF_DEG`]
    /// (the library's bound on a takeoff angle), else refused naming the
    /// file's row, since no `--takeoff-deg` was typed.
    ///
    /// # Errors
    /// The lip's reading is steeper than ±[`MAX_ABS_TAKEOFF_DEG`].
    pub fn lip_takeoff_rad(&self) -> anyhow::Result<Option<f64>> {
        let (Some(rad), Some(place)) = (self.first_angle_rad, &self.lip_place) else { return Ok(None) };
        let deg = rad.to_degrees();
        if deg.abs() > MAX_ABS_TAKEOFF_DEG {
            anyhow::bail!(
                "{place}, the lip: angle = {}° is out of range: the lip's reading is the takeoff angle, which must be \
                 between -{MAX_ABS_TAKEOFF_DEG}° and {MAX_ABS_TAKEOFF_DEG}°",
                parkjump::ranges::readable(deg)
            );
        }
        Ok(Some(rad))
    }
}

/// "data row 2 (row 3 of FILE)": a survey row as `--lip-row` counts it (the
/// 1-based data row) and as the file shows it (its line, or its spreadsheet row).
fn place(path: &Path, index: usize, source_rows: &[usize]) -> String {
    let data_row = index + 1;
    match source_rows.get(index) {
        Some(r) => format!("{}: data row {data_row} (row {r} of the file)", path.display()),
        None => format!("{}: data row {data_row}", path.display()),
    }
}

/// Every reading of a distance-angle survey, the lip's included (whose
/// angle is the ramp's, not used for the landing's shape), within the
/// library's ±[`MAX_SURVEY_ANGLE_DEG`], named by its row.
fn check_readings(path: &Path, angles_deg: &[f64], source_rows: &[usize]) -> anyhow::Result<()> {
    for (i, &a) in angles_deg.iter().enumerate() {
        if a.abs() >= MAX_SURVEY_ANGLE_DEG {
            anyhow::bail!(
                "{}: angle = {}° is out of range: a surface angle must be strictly between -{MAX_SURVEY_ANGLE_DEG}° \
                 and {MAX_SURVEY_ANGLE_DEG}°",
                place(path, i, source_rows),
                parkjump::ranges::readable(a)
            );
        }
    }
    Ok(())
}

/// A parser that checks a word flag (`--format`, `--units`, `--file-units`)
/// when it is parsed, so a bad value is refused even when no file is read,
/// and keeps the text as given.
pub fn checked<T: std::str::FromStr>(text: &str) -> Result<String, String>
where
    T::Err: std::fmt::Display,
{
    text.parse::<T>().map(|_| text.to_string()).map_err(|e| e.to_string())
}

impl ProfileFormatArgs {
    fn parsed(&self) -> anyhow::Result<(Layout, Units)> {
        let units: Units = match &self.file_units {
            Some(u) => u.parse().map_err(|e| anyhow!("--file-units: {e}"))?,
            None => self.units.file_units()?,
        };
        let layout: Layout = self.format.parse().map_err(|e| anyhow!("--format: {e}"))?;
        Ok((layout, units))
    }

    /// The representation options of the flags.
    pub fn smoothing(&self) -> anyhow::Result<SmoothingOptions> {
        let s = self.survey_sigma_m;
        if !(s.is_finite() && s > 0.0) {
            anyhow::bail!("--survey-sigma-m: {s} is not a positive number of metres");
        }
        if let Some(b) = self.smoothing_m {
            if !(b.is_finite() && b > 0.0) {
                anyhow::bail!("--smoothing-m: {b} is not a positive number of metres");
            }
        }
        Ok(SmoothingOptions { survey_sigma_m: s, bandwidth_m: self.smoothing_m })
    }

    /// Reads `path`, given as the argument `arg` (`FILE`, `--terrain`, named
    /// in a read error), shifting x,y data so that `origin_m` becomes (0, 0).
    pub fn load(&self, arg: &str, path: &Path, origin_m: (f64, f64)) -> anyhow::Result<LoadedProfile> {
        self.load_with(arg, path, origin_m, false)
    }

    /// As [`Self::load`]; with `lip_first`, a distance-angle survey read
    /// without `--lip-row` has its lip at the first reading: its angle is the
    /// ramp's (returned as `first_angle_rad`), and the surface from the lip
    /// to the second reading is taken at the second reading's angle, since
    /// the lip angle describes the ramp behind the lip, not the landing after
    /// it. With `--lip-row N` (any layout) point N becomes the origin and, for
    /// distance-angle data, its reading is the ramp angle at the lip; the
    /// angle is taken as varying linearly between every pair of readings.
    pub fn load_with(
        &self,
        arg: &str,
        path: &Path,
        origin_m: (f64, f64),
        lip_first: bool,
    ) -> anyhow::Result<LoadedProfile> {
        let (layout, units) = self.parsed()?;
        let smoothing = self.smoothing()?;
        let rows = parkjump_io::read_file(path, layout, units).map_err(|e| read_error(arg, path, e))?;
        let n = rows.values.len();
        if let Some(lip) = self.lip_row {
            if lip == 0 || lip > n {
                anyhow::bail!("--lip-row: {lip} is not a data row of {} (it has {n} data rows)", path.display());
            }
        }
        let lip_index = self.lip_row.map(|r| r - 1);
        let mut projection = None;
        let mut lip_place = None;
        let (mut points, first_angle_rad, lip_row) = match layout {
            Layout::Xy => {
                (rows.values.iter().map(|&(x, y)| (x - origin_m.0, y - origin_m.1)).collect::<Vec<_>>(), None, None)
            }
            Layout::DistanceAngle => {
                let d: Vec<f64> = rows.values.iter().map(|r| r.0).collect();
                let mut a: Vec<f64> = rows.values.iter().map(|r| r.1).collect();
                let lip = lip_index.unwrap_or(0);
                let lip_angle = a.get(lip).copied();
                // Before the lip's reading is replaced below: a bad one is named by its own row.
                check_readings(path, &a, &rows.source_rows)?;
                lip_place = Some(place(path, lip, &rows.source_rows));
                if lip_first && self.lip_row.is_none() && a.len() > 1 {
                    a[0] = a[1];
                }
                let pts = inclinometer_to_xy(&d, &a, (0.0, 0.0))
                    .map_err(|e| map_row(e, &rows.source_rows))
                    .with_context(|| format!("in {}", path.display()))?;
                (pts, lip_angle.map(f64::to_radians), Some(lip + 1))
            }
            Layout::Enz => {
                let lip = lip_index.unwrap_or(0);
                let enz: Vec<(f64, f64, f64)> =
                    rows.values.iter().zip(&rows.third).map(|(&(e, n), &z)| (e, n, z)).collect();
                let origin = enz.get(lip).map(|p| (p.0, p.1));
                let proj = project_enz(&enz, self.azimuth_deg.map(f64::to_radians), origin)
                    .map_err(|e| anyhow!("{}: {e}", path.display()))?;
                let pts = proj.points_m.clone();
                projection = Some(proj);
                (pts, None, Some(lip + 1))
            }
        };
        if let Some(lip) = lip_index.or(lip_row.map(|r| r - 1)) {
            // The lip point is the origin (enz: the lip's elevation is y = 0).
            let (lx, ly) = points[lip];
            let dx = if layout == Layout::Enz { 0.0 } else { lx };
            points.iter_mut().for_each(|p| *p = (p.0 - dx, p.1 - ly));
        }
        // An enz survey may come in any order along the line: sort by x (rows kept).
        let mut order: Vec<usize> = (0..points.len()).collect();
        if layout == Layout::Enz {
            order.sort_by(|&i, &j| points[i].0.total_cmp(&points[j].0));
        }
        let points: Vec<(f64, f64)> = order.iter().map(|&i| points[i]).collect();
        let file_rows: Vec<usize> = order.iter().map(|&i| rows.source_rows[i]).collect();
        let profile = MeasuredProfile::fit(&points, &smoothing)
            .map_err(|e| map_row(e, &file_rows))
            .with_context(|| format!("in {}", path.display()))?;
        Ok(LoadedProfile {
            profile,
            points_m: points,
            rows: file_rows,
            smoothing,
            first_angle_rad,
            lip_row: lip_row.or(self.lip_row),
            projection,
            lip_place,
        })
    }
}

/// A file that could not be read (or parsed into rows), named by the
/// argument that gave it as typed (`FILE`, `--landing-profile`): the path and
/// the OS's reason when it cannot be read, the path and the cell otherwise.
pub fn read_error(arg: &str, path: &Path, e: parkjump_io::ReadError) -> anyhow::Error {
    use parkjump_io::ReadError as R;
    match e {
        R::Io { .. } | R::NotAFile { .. } | R::TooLarge { .. } => anyhow!("{arg}: {e}"),
        e => anyhow!("{arg} '{}': {e}", path.display()),
    }
}

/// Rewrites a library error's point index (1-based) into the file's row number.
fn map_row(e: Error, source_rows: &[usize]) -> anyhow::Error {
    match e {
        Error::XDecreasing { row, x_m, previous_x_m } => {
            let file_row = source_rows.get(row.saturating_sub(1)).copied().unwrap_or(row);
            anyhow!("row {file_row}: x = {x_m} m is less than the previous x = {previous_x_m} m (x must not decrease)")
        }
        other => anyhow!(other),
    }
}
