//! Reading a surveyed profile from a file into a smoothed [`MeasuredProfile`].

use anyhow::{anyhow, Context};
use clap::Args;
use parkjump::surfaces::{inclinometer_to_xy, MeasuredProfile, SmoothingOptions};
use parkjump::Error;
use parkjump_io::{Layout, Units};
use std::path::Path;

/// How to read a profile file.
#[derive(Debug, Clone, Args, serde::Serialize)]
#[command(next_help_heading = "Reading profile files")]
pub struct ProfileFormatArgs {
    /// Length unit of the file: m or ft (angles are always degrees)
    #[arg(long, default_value = "m", value_name = "UNIT", global = true)]
    pub units: String,
    /// Layout: xy (x, y columns) or distance-angle (distance along the surface, surface angle in degrees
    /// from the horizontal, positive where it rises in the direction of travel: a takeoff reads positive,
    /// a landing negative; for `analyze` the first reading is the lip)
    #[arg(long, default_value = "xy", value_name = "LAYOUT", global = true)]
    pub format: String,
    /// Half width of the local smoothing window for slope and curvature, m [default: 2.5; 1.0 for `analyze`]
    #[arg(long, value_name = "M", global = true)]
    pub smoothing_m: Option<f64>,
}

/// Default smoothing half-window for a landing analysed by `analyze`, m: EFH
/// depends on the slope, not the curvature, and a local quadratic over ±1 m of
/// points every 0.1 m with ±1 cm noise gives the slope to about 0.2°, while
/// rounding a knuckle over only ±1 m (the library default of ±2.5 m is sized
/// for 5 % curvature, which sliding needs).
pub const LANDING_SMOOTHING_M: f64 = 1.0;

/// A profile read from a file, with the file's row numbers.
pub struct LoadedProfile {
    pub profile: MeasuredProfile,
    /// The points in metres, origin at the lip (x,y files shifted by the given origin).
    pub points_m: Vec<(f64, f64)>,
    /// The smoothing used.
    pub smoothing: SmoothingOptions,
    /// Angle of the first inclinometer reading, rad (distance-angle files).
    pub first_angle_rad: Option<f64>,
}

impl ProfileFormatArgs {
    fn parsed(&self) -> anyhow::Result<(Layout, Units)> {
        let units: Units = self.units.parse().map_err(|e| anyhow!("--units: {e}"))?;
        let layout: Layout = self.format.parse().map_err(|e| anyhow!("--format: {e}"))?;
        Ok((layout, units))
    }

    /// Reads `path`, shifting x,y data so that `origin_m` becomes (0, 0).
    pub fn load(&self, path: &Path, origin_m: (f64, f64)) -> anyhow::Result<LoadedProfile> {
        self.load_with(path, origin_m, false)
    }

    /// As [`Self::load`]; with `lip_first`, a distance-angle survey's first
    /// reading is the takeoff lip: its angle is the ramp's (returned as
    /// `first_angle_rad`), and the surface from the lip to the second reading
    /// is taken at the second reading's angle, since the lip angle describes
    /// the ramp behind the lip, not the landing after it.
    pub fn load_with(&self, path: &Path, origin_m: (f64, f64), lip_first: bool) -> anyhow::Result<LoadedProfile> {
        self.load_full(path, origin_m, lip_first, None)
    }

    /// As [`Self::load_with`], with a command-specific default smoothing window.
    pub fn load_full(
        &self,
        path: &Path,
        origin_m: (f64, f64),
        lip_first: bool,
        default_window_m: Option<f64>,
    ) -> anyhow::Result<LoadedProfile> {
        let (layout, units) = self.parsed()?;
        let rows = parkjump_io::read_file(path, layout, units)?;
        let mut options = SmoothingOptions::default();
        if let Some(w) = self.smoothing_m.or(default_window_m) {
            options.half_window_m = w;
        }
        let (points, first_angle_rad) = match layout {
            Layout::Xy => {
                (rows.values.iter().map(|&(x, y)| (x - origin_m.0, y - origin_m.1)).collect::<Vec<_>>(), None)
            }
            Layout::DistanceAngle => {
                let d: Vec<f64> = rows.values.iter().map(|r| r.0).collect();
                let mut a: Vec<f64> = rows.values.iter().map(|r| r.1).collect();
                let first = a.first().copied();
                if lip_first && a.len() > 1 {
                    a[0] = a[1];
                }
                let pts = inclinometer_to_xy(&d, &a, (0.0, 0.0)).map_err(|e| map_row(e, &rows.source_rows))?;
                (pts, first.map(f64::to_radians))
            }
        };
        let profile = MeasuredProfile::fit(&points, &options)
            .map_err(|e| map_row(e, &rows.source_rows))
            .with_context(|| format!("in {}", path.display()))?;
        Ok(LoadedProfile { profile, points_m: points, smoothing: options, first_angle_rad })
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
