//! The groomer's build sheet: stations staked along the slope from a named
//! point on the hill, with the height of snow to build at each.
//!
//! A crew measures with a tape **along the hill** (the parent ground, before
//! any snow is moved) from a stake, not horizontally from the start. So each
//! row gives its distance along the ground from the stake
//! (`station_along_slope_m`, negative uphill of it), its ground-frame x, the
//! ground and the finished surface heights, the snow depth between them, the
//! width of the snow and the part of the jump; the landmarks (foot of the
//! takeoff, start of the straight takeoff, lip, end of the drop below the lip,
//! design landing point, end of the constant-EFH landing, bucket, run-out)
//! are rows of their own, named, so that each can be staked.
//!
//! The short steep drop after the lip of a constant-EFH landing: Eq. 20's
//! surfaces converge on (0, −h) at the lip, so the landing starts a little
//! below and beyond the lip, joined to it by a short steep face. Nobody who
//! leaves the lip at a riding speed lands on it (a rider lands there only at
//! a walking pace); it is not a landing zone, and is built as steep as the
//! snow stands.

use super::jump::JumpDesign;
use super::snow::JumpPart;
use crate::error::{Error, Result};
use crate::surfaces::Profile;
use serde::Serialize;

/// Fewest and most stations a sheet may have: a step that gives more than
/// this is a typo (a 1 mm step), not a build sheet.
pub const MAX_STAKE_ROWS: usize = 20_000;
/// Spacing of the ground samples the along-slope distance is integrated on,
/// m: 1 cm, the precision the sheet is printed to.
const GROUND_SAMPLE_M: f64 = 0.01;
/// Two landmark rows closer than this (m, in x) are the same point: 5 mm,
/// half the printed centimetre.
const SAME_POINT_M: f64 = 0.005;

/// The point on the hill the stations are measured from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stake {
    /// The start of the approach (x = 0).
    Start,
    /// The foot of the takeoff, where the transition leaves the approach.
    Takeoff,
    /// The takeoff lip (on the ground below it).
    Lip,
}

impl std::str::FromStr for Stake {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "start" => Ok(Self::Start),
            "takeoff" => Ok(Self::Takeoff),
            "lip" => Ok(Self::Lip),
            other => Err(format!("'{other}' is not a stake: use start, takeoff or lip")),
        }
    }
}

/// A named point of the jump, staked on its own row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Landmark {
    /// Where the transition leaves the approach: the foot of the takeoff.
    TransitionStart,
    /// Where the straight takeoff ramp starts.
    TakeoffStart,
    /// The lip: the top of the takeoff.
    Lip,
    /// The foot of the short drop below the lip: the constant-EFH landing starts here.
    LandingStart,
    /// Where the design rider lands.
    DesignLandingPoint,
    /// The end of the constant-EFH landing (the straight landing starts).
    ConstantEfhEnd,
    /// The start of the bucket (the landing transition).
    Bucket,
    /// Where the bucket rejoins the ground.
    RunOut,
}

/// One row of the sheet (metres, ground frame, heights up).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StakeRow {
    /// Distance along the parent ground from the stake, m (negative uphill).
    pub station_along_slope_m: f64,
    /// Ground-frame x, m.
    pub x_m: f64,
    /// Parent ground height, m.
    pub ground_y_m: f64,
    /// Finished snow surface height, m.
    pub surface_y_m: f64,
    /// Snow to build, surface − ground, m.
    pub snow_depth_m: f64,
    /// Width of the snow, m.
    pub width_m: f64,
    /// The part of the jump at this station.
    pub part: JumpPart,
    /// The landmarks this row stakes (empty for a regular station; two when
    /// two landmarks fall on the same point, e.g. the design landing point
    /// at the end of the constant-EFH landing).
    pub landmarks: Vec<Landmark>,
}

/// The landmarks of a design, ground-frame x, in order.
pub fn landmarks(d: &JumpDesign) -> Vec<(Landmark, f64)> {
    let lx = d.lip_m.0;
    let marks = d.landmarks_x_m();
    let at = |p: JumpPart| marks.iter().find(|m| m.0 == p).map(|m| m.1);
    let mut out = vec![(Landmark::TransitionStart, d.transition_start_x_m)];
    if let Some(x) = at(JumpPart::Takeoff) {
        out.push((Landmark::TakeoffStart, x));
    }
    out.push((Landmark::Lip, lx));
    out.push((Landmark::LandingStart, lx + d.efh_edge_x_from_lip_m));
    out.push((Landmark::DesignLandingPoint, lx + d.jump_length_m));
    if let Some(x) = at(JumpPart::StraightLanding) {
        out.push((Landmark::ConstantEfhEnd, x));
    }
    if let Some(x) = at(JumpPart::Bucket) {
        out.push((Landmark::Bucket, x));
    }
    out.push((Landmark::RunOut, d.snow_end_x_m()));
    out.sort_by(|a, b| a.1.total_cmp(&b.1));
    out
}

/// The stake's ground-frame x.
pub fn stake_x_m(d: &JumpDesign, stake: Stake) -> f64 {
    match stake {
        Stake::Start => 0.0,
        Stake::Takeoff => d.transition_start_x_m,
        Stake::Lip => d.lip_m.0,
    }
}

/// The build sheet of `d`: a station every `step_m` along the ground from
/// `stake` over the snow (foot of the takeoff to the run-out), and a row at
/// each landmark.
///
/// The along-slope distance is the arc length of the ground, integrated by
/// the trapezoid rule on 1 cm samples (exact for a straight slope; for a
/// survey, the survey's own resolution is coarser).
///
/// # Errors
/// [`Error::OutOfRange`] for a step that is not finite and > 0, or that
/// would give more than [`MAX_STAKE_ROWS`] rows.
pub fn stake_sheet(d: &JumpDesign, stake: Stake, step_m: f64) -> Result<Vec<StakeRow>> {
    let (a, b) = (d.transition_start_x_m, d.snow_end_x_m());
    let x0 = stake_x_m(d, stake);
    let (lo, hi) = (a.min(x0), b.max(x0));
    let n = ((hi - lo) / GROUND_SAMPLE_M).ceil().max(1.0) as usize;
    let xs: Vec<f64> = (0..=n).map(|i| lo + (hi - lo) * i as f64 / n as f64).collect();
    let mut s = vec![0.0; xs.len()];
    for i in 1..xs.len() {
        let (dx, dy) = (xs[i] - xs[i - 1], d.ground_y_m(xs[i]) - d.ground_y_m(xs[i - 1]));
        s[i] = s[i - 1] + dx.hypot(dy);
    }
    let s_at = |x: f64| interp(&xs, &s, x);
    let x_at = |t: f64| interp(&s, &xs, t);
    let s0 = s_at(x0);
    let (sa, sb) = (s_at(a) - s0, s_at(b) - s0);
    if !(step_m.is_finite() && step_m > 0.0) || (sb - sa) / step_m > MAX_STAKE_ROWS as f64 {
        return Err(Error::OutOfRange {
            field: "station step",
            value: step_m,
            limit: format!("must be > 0 and give at most {MAX_STAKE_ROWS} stations over {:.1} m", sb - sa),
        });
    }
    let marks = landmarks(d);
    let mut rows: Vec<(f64, Vec<Landmark>)> = Vec::new();
    let k0 = (sa / step_m).ceil() as i64;
    let k1 = (sb / step_m).floor() as i64;
    for k in k0..=k1 {
        rows.push((x_at(s0 + k as f64 * step_m), Vec::new()));
    }
    for &(m, x) in &marks {
        // A landmark replaces a regular station at the same point, and joins a landmark there.
        rows.retain(|r| !r.1.is_empty() || (r.0 - x).abs() >= SAME_POINT_M);
        match rows.iter_mut().find(|r| !r.1.is_empty() && (r.0 - x).abs() < SAME_POINT_M) {
            Some(r) => r.1.push(m),
            None => rows.push((x, vec![m])),
        }
    }
    rows.sort_by(|p, q| p.0.total_cmp(&q.0));
    let parts = d.landmarks_x_m();
    Ok(rows
        .into_iter()
        .map(|(x, landmarks)| {
            let ground = d.ground_y_m(x);
            let is_lip = landmarks.contains(&Landmark::Lip);
            // The lip row is the top of the takeoff, not the foot of the drop beyond it.
            let surface = if is_lip { d.lip_m.1 } else { d.surface.height_m(x) };
            let part = if is_lip {
                JumpPart::Lip
            } else {
                parts.iter().rev().find(|p| x >= p.1 - SAME_POINT_M).map_or(JumpPart::Transition, |p| p.0)
            };
            StakeRow {
                station_along_slope_m: s_at(x) - s0,
                x_m: x,
                ground_y_m: ground,
                surface_y_m: surface,
                snow_depth_m: (surface - ground).max(0.0),
                width_m: d.width_m(x),
                part,
                landmarks,
            }
        })
        .collect())
}

/// Linear interpolation of `ys` over increasing `xs`, clamped at the ends.
fn interp(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let i = xs.partition_point(|&v| v < x);
    if i == 0 {
        return ys[0];
    }
    if i >= xs.len() {
        return ys[ys.len() - 1];
    }
    let (x0, x1) = (xs[i - 1], xs[i]);
    let t = if x1 > x0 { (x - x0) / (x1 - x0) } else { 0.0 };
    ys[i - 1] + t * (ys[i] - ys[i - 1])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::jump::{design_jump, JumpSpec};

    fn design() -> JumpDesign {
        design_jump(&JumpSpec::default()).unwrap()
    }

    #[test]
    fn stations_are_along_the_slope_from_the_lip() {
        let d = design();
        let rows = stake_sheet(&d, Stake::Lip, 1.0).unwrap();
        let lip = rows.iter().find(|r| r.landmarks.contains(&Landmark::Lip)).unwrap();
        assert_eq!(lip.station_along_slope_m, 0.0);
        assert_eq!(lip.surface_y_m, d.lip_m.1);
        // One lip row only.
        assert_eq!(rows.iter().filter(|r| r.part == JumpPart::Lip && r.landmarks.contains(&Landmark::Lip)).count(), 1);
        // On a straight 15° parent slope a 1 m step along it is cos 15° in x (to the 1 cm sampling).
        let regular: Vec<&StakeRow> = rows.iter().filter(|r| r.landmarks.is_empty()).collect();
        for w in regular.windows(2) {
            let ds = w[1].station_along_slope_m - w[0].station_along_slope_m;
            if (ds - 1.0).abs() < 1e-6 {
                let dx = w[1].x_m - w[0].x_m;
                assert!((dx - 15f64.to_radians().cos()).abs() < 1e-6, "{dx}");
            }
        }
        // Whole metres from the lip (the stake) on every regular station.
        for r in &regular {
            assert!((r.station_along_slope_m - r.station_along_slope_m.round()).abs() < 1e-6, "{r:?}");
        }
        // Depth is surface − ground and never negative; rows run from the foot of the takeoff to the run-out.
        for r in &rows {
            assert!(
                r.snow_depth_m >= 0.0 && (r.surface_y_m - r.ground_y_m - r.snow_depth_m).abs() < 1e-9
                    || r.surface_y_m < r.ground_y_m
            );
        }
        assert_eq!(rows.first().unwrap().landmarks, vec![Landmark::TransitionStart]);
        assert_eq!(rows.last().unwrap().landmarks, vec![Landmark::RunOut]);
        assert!(rows.first().unwrap().station_along_slope_m < 0.0);
    }

    #[test]
    fn every_stake_gives_the_same_points_shifted() {
        let d = design();
        let lip = stake_sheet(&d, Stake::Lip, 1.0).unwrap();
        let start = stake_sheet(&d, Stake::Start, 1.0).unwrap();
        let foot = stake_sheet(&d, Stake::Takeoff, 1.0).unwrap();
        let at = |rows: &[StakeRow], m: Landmark| {
            rows.iter().find(|r| r.landmarks.contains(&m)).unwrap().station_along_slope_m
        };
        // The lip is the approach (100 m along the 15° slope) plus the transition's ground below it.
        let shift = at(&start, Landmark::Lip) - at(&lip, Landmark::Lip);
        assert!((at(&start, Landmark::RunOut) - at(&lip, Landmark::RunOut) - shift).abs() < 1e-9);
        assert!(
            (at(&start, Landmark::TransitionStart) - 100.0).abs() < 0.01,
            "{}",
            at(&start, Landmark::TransitionStart)
        );
        assert_eq!(at(&foot, Landmark::TransitionStart), 0.0);
    }

    #[test]
    fn bad_steps_are_errors() {
        let d = design();
        assert!(stake_sheet(&d, Stake::Lip, 0.0).is_err());
        assert!(stake_sheet(&d, Stake::Lip, f64::NAN).is_err());
        assert!(stake_sheet(&d, Stake::Lip, 1e-4).is_err());
        assert!("middle".parse::<Stake>().is_err());
    }
}
