//! Snow accounting and the build sheet: the cross-section and volume of snow
//! between the jump surface and the ground, the deepest snow, the refusal of
//! a cut, and the stations a groomer stakes out.
//!
//! # Widths
//! For the volume (prismatic: vertical sides, the side slopes of the pile are
//! not counted):
//! * transition and takeoff: the takeoff width w_T;
//! * from the lip to the design landing point x_L: growing linearly from w_T
//!   to 3 w_T (Sec. II.B: the sideways miss is the jump distance times the
//!   ratio of sideways to downhill takeoff velocity, so it grows linearly
//!   with x; the guideline asks for 3 w_T at the design landing point);
//! * beyond x_L to the end of the bucket: 3 w_T + 2 (x − x_L) tan 10° (the
//!   guideline's 10° outward taper on each side).

use super::spec::Ground;
use crate::error::{Error, Result};
use crate::numerics::quadrature::gauss_legendre_pair_batched;
use crate::surfaces::{JoinedProfile, Profile};
use serde::Serialize;

/// Guideline: landing width over takeoff width at the design landing point (Sec. II.B).
pub const LANDING_WIDTH_FACTOR: f64 = 3.0;
/// Guideline: outward taper of each side beyond the design landing point, rad (10°).
pub const LANDING_TAPER_RAD: f64 = 10.0 * std::f64::consts::PI / 180.0;
/// Deepest the designed surface may dip below the ground before the design is
/// refused as needing a cut, m (1 cm: grooming tolerance, not excavation).
const MAX_CUT_M: f64 = 0.01;
/// Longest Gauss–Legendre panel of the snow integrals, m. Between the knots
/// (every joint of the surface and of a terrain, the lip, x_L) depth and
/// width are smooth, and 5 points on 0.5 m panels agree with 1 cm Simpson
/// panels to 5e-10 relative (the Sec. V design: 2e-7 m² in 414 m², 8e-7 m³
/// in 3955 m³), for a tenth of the heights.
const SNOW_PANEL_M: f64 = 0.5;
/// Samples per piece between knots for the deepest snow and the cut check
/// (a piece is at most tens of metres: 200 samples is ≤ 10 cm apart).
const DEPTH_SAMPLES_PER_PIECE: usize = 200;
/// Stations closer than this are one station, m (a landmark on a spacing multiple).
const STATION_MERGE_M: f64 = 1e-6;
/// Cap on the shoelace polygon's vertices per piece (bounds the work of a
/// tiny `spacing_m`).
const MAX_POLYGON_POINTS_PER_PIECE: usize = 1_000_000;

/// One build-sheet station, ground frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BuildRow {
    /// x from the start of the approach, m.
    pub x_m: f64,
    /// Parent ground height, m.
    pub ground_y_m: f64,
    /// Finished snow surface height, m.
    pub surface_y_m: f64,
    /// surface − ground, m (negative would be a cut).
    pub snow_depth_m: f64,
    /// Width of the snow there (see the module docs), m.
    pub width_m: f64,
    /// Which part of the jump the station is on (the part that starts there, at a landmark).
    pub part: JumpPart,
}

/// The parts of a jump along the build sheet, in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum JumpPart {
    /// The curved transition from the approach.
    Transition,
    /// The straight takeoff ramp (starts where the transition ends).
    Takeoff,
    /// The lip: the top of the takeoff, then the short drop to the landing.
    Lip,
    /// The constant-EFH landing surface.
    ConstantEfhLanding,
    /// The straight landing at (at most) the buildable pitch after it.
    StraightLanding,
    /// The landing transition back to the ground.
    Bucket,
    /// Where the bucket rejoins the ground.
    RunOut,
}

impl std::fmt::Display for JumpPart {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Transition => "transition",
            Self::Takeoff => "takeoff",
            Self::Lip => "lip",
            Self::ConstantEfhLanding => "constant-EFH landing",
            Self::StraightLanding => "straight landing",
            Self::Bucket => "bucket",
            Self::RunOut => "run-out",
        })
    }
}

/// The outline of the snow: the jump surface over the ground, with the
/// x positions that fix its widths and parts. Ground frame, m.
pub(crate) struct Outline<'a> {
    /// The jump surface.
    pub surface: &'a JoinedProfile,
    /// The ground.
    pub ground: Ground<'a>,
    /// Where the snow starts (the transition), m.
    pub start_x_m: f64,
    /// The lip's x, m.
    pub lip_x_m: f64,
    /// x_L, from the lip, m.
    pub jump_length_m: f64,
    /// Where the snow ends (the bucket rejoins the ground), m.
    pub end_x_m: f64,
    /// w_T, m.
    pub takeoff_width_m: f64,
}

/// The snow a design takes and its build sheet.
pub(crate) struct Snow {
    /// Cross-section, m² per metre of width.
    pub area_m2: f64,
    /// Volume with the widths of the module docs, m³.
    pub volume_m3: f64,
    /// Deepest snow, m.
    pub max_depth_m: f64,
    /// The stations.
    pub build_sheet: Vec<BuildRow>,
}

impl Outline<'_> {
    /// Snow depth (surface − ground) at x, m.
    pub fn depth_m(&self, x_m: f64) -> f64 {
        self.surface.height_m(x_m) - self.ground.y(x_m)
    }
    /// Snow depths at the ascending `xs_m`, m: [`Outline::depth_m`] at each,
    /// to the bit, with the surface and the ground read along the run.
    fn depths_ascending_m(&self, xs_m: &[f64]) -> Vec<f64> {
        let (mut surface, mut ground) = (Vec::with_capacity(xs_m.len()), Vec::with_capacity(xs_m.len()));
        self.surface.heights_ascending_m(xs_m, &mut surface);
        self.ground.heights_ascending_m(xs_m, &mut ground);
        surface.iter().zip(ground).map(|(s, g)| s - g).collect()
    }
    /// Width of the snow at x, m (see the module docs).
    pub fn width_m(&self, x_m: f64) -> f64 {
        let w = self.takeoff_width_m;
        let xl = self.lip_x_m + self.jump_length_m;
        if x_m <= self.lip_x_m {
            w
        } else if x_m <= xl {
            w + (LANDING_WIDTH_FACTOR - 1.0) * w * (x_m - self.lip_x_m) / self.jump_length_m
        } else {
            LANDING_WIDTH_FACTOR * w + 2.0 * (x_m - xl) * LANDING_TAPER_RAD.tan()
        }
    }
    /// Knots for piecewise integration: the joints of the surface and of the
    /// ground inside the snow, and x_L (where the width's growth stops).
    fn knots(&self) -> Vec<f64> {
        let (a, b) = (self.start_x_m, self.end_x_m);
        let mut k = vec![a];
        k.extend(self.surface.breakpoints_m().into_iter().filter(|&x| x > a && x < b));
        k.extend(self.ground.breakpoints_m().into_iter().filter(|&x| x > a && x < b));
        k.push(self.lip_x_m + self.jump_length_m);
        k.push(b);
        k.sort_by(f64::total_cmp);
        k.dedup();
        k
    }
    /// Snow cross-section by the shoelace formula on the outline sampled every
    /// `spacing_m`, m².
    pub fn area_polygon_m2(&self, spacing_m: f64) -> f64 {
        let mut xs = Vec::new();
        for w in self.knots().windows(2) {
            let n = (((w[1] - w[0]) / spacing_m).ceil() as usize).clamp(1, MAX_POLYGON_POINTS_PER_PIECE);
            xs.extend((0..n).map(|i| w[0] + (w[1] - w[0]) * i as f64 / n as f64));
        }
        xs.push(self.end_x_m);
        let mut pts: Vec<(f64, f64)> = xs.iter().map(|&x| (x, self.surface.height_m(x))).collect();
        pts.extend(xs.iter().rev().map(|&x| (x, self.ground.y(x))));
        let mut a = 0.0;
        for i in 0..pts.len() {
            let (p, q) = (pts[i], pts[(i + 1) % pts.len()]);
            a += p.0 * q.1 - q.0 * p.1;
        }
        -0.5 * a
    }
    /// Stations every `spacing_m` from the start, plus each landmark (the
    /// part that starts there) and the end.
    fn build_sheet(&self, spacing_m: f64, marks: &[(JumpPart, f64)]) -> Vec<BuildRow> {
        let (a, b) = (self.start_x_m, self.end_x_m);
        let n = ((b - a) / spacing_m).floor() as usize;
        let mut rows: Vec<f64> = (0..=n).map(|i| a + spacing_m * i as f64).collect();
        rows.extend(marks.iter().map(|m| m.1).filter(|&x| x > a && x < b));
        rows.push(b);
        rows.sort_by(f64::total_cmp);
        rows.dedup_by(|x, y| (*x - *y).abs() < STATION_MERGE_M);
        rows.into_iter()
            .map(|x| {
                let (gy, sy) = (self.ground.y(x), self.surface.height_m(x));
                let part =
                    marks.iter().rev().find(|m| x >= m.1 - STATION_MERGE_M).map_or(JumpPart::Transition, |m| m.0);
                BuildRow {
                    x_m: x,
                    ground_y_m: gy,
                    surface_y_m: sy,
                    snow_depth_m: sy - gy,
                    width_m: self.width_m(x),
                    part,
                }
            })
            .collect()
    }
    /// Area, volume, deepest snow and the build sheet.
    ///
    /// # Errors
    /// The surface dips more than 1 cm below the ground (a cut): the message
    /// gives where and by how much, from `describe_cut(depth_m, x_from_lip_m)`.
    pub fn account(
        &self,
        spacing_m: f64,
        marks: &[(JumpPart, f64)],
        describe_cut: impl Fn(f64, f64) -> Error,
    ) -> Result<Snow> {
        let knots = self.knots();
        let (mut area_m2, mut volume_m3) = (0.0, 0.0);
        for w in knots.windows(2) {
            let (a, v) = gauss_legendre_pair_batched(w[0], w[1], SNOW_PANEL_M, |xs, out| {
                out.extend(self.depths_ascending_m(xs).into_iter().zip(xs).map(|(d, &x)| (d, d * self.width_m(x))));
            });
            area_m2 += a;
            volume_m3 += v;
        }
        let n = DEPTH_SAMPLES_PER_PIECE;
        // Piece by piece: a piece's last sample may round an ulp past the next one's first.
        let depths: Vec<(f64, f64)> = knots
            .windows(2)
            .flat_map(|w| {
                let xs: Vec<f64> = (0..=n).map(|i| w[0] + (w[1] - w[0]) * i as f64 / n as f64).collect();
                let d = self.depths_ascending_m(&xs);
                xs.into_iter().zip(d)
            })
            .collect();
        let max_depth_m = depths.iter().map(|p| p.1).fold(0.0, f64::max);
        // A snow jump is built on the ground: a surface below it would be a cut.
        if let Some(&(x, depth)) = depths.iter().min_by(|a, b| a.1.total_cmp(&b.1)).filter(|p| p.1 < -MAX_CUT_M) {
            return Err(describe_cut(-depth, x - self.lip_x_m));
        }
        Ok(Snow { area_m2, volume_m3, max_depth_m, build_sheet: self.build_sheet(spacing_m, marks) })
    }
}
