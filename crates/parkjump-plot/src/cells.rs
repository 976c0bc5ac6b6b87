//! Heat maps: a grid of values drawn as filled cells, their colour bar, and
//! the contour where the values cross a level.

use crate::color::Color;

/// How values become colours: two ramps split at `level`, so the side of the
/// level a cell is on is seen at a glance (e.g. EFH within or over the
/// criterion). A value ≤ `level` takes the lower ramp (the same rule as a
/// criterion "value ≤ limit passes"), a larger one the upper ramp.
#[derive(Debug, Clone, PartialEq)]
pub struct ColorScale {
    /// Bottom of the scale (data units); smaller values take its colour.
    pub lo: f64,
    /// Where the lower ramp ends and the upper starts (data units).
    pub level: f64,
    /// Top of the scale (data units); larger values take its colour.
    pub hi: f64,
    /// Lower ramp, from `lo` to `level`.
    pub below: (Color, Color),
    /// Upper ramp, from just above `level` to `hi`.
    pub above: (Color, Color),
    /// The colour bar marks `level` with a line in the criterion colour (a
    /// criterion's limit); `false` for a level that is only the middle of
    /// the ramps.
    pub mark_level: bool,
}

impl ColorScale {
    /// The scale for values read against a criterion: pale to full bluish
    /// green up to the criterion, orange to dark brown above it (the bar
    /// colours of "within" and "over" in the EFH charts; no red, which is
    /// the criterion's own colour). The upper ramp reaches at least as far
    /// above `level` as the lower one below it, so a value just over the
    /// criterion is a light orange, not the darkest brown.
    pub fn criterion(lo: f64, level: f64, hi: f64) -> Self {
        let lo = lo.min(level);
        ColorScale {
            lo,
            level,
            hi: hi.max(2.0 * level - lo),
            below: (Color(214, 239, 231), Color(0, 140, 102)),
            above: (Color(240, 190, 90), Color(120, 50, 0)),
            mark_level: true,
        }
    }

    /// The scale for a share of cases that pass, 0 to 100 (%): dark brown
    /// (none passes) through a pale sand at 50 % to the full bluish green
    /// of "within" (every case passes), the same ends as
    /// [`ColorScale::criterion`] so that green reads "passes" in both.
    /// The 50 % level is not a criterion and is not marked.
    pub fn share() -> Self {
        let middle = Color(246, 236, 205);
        ColorScale {
            lo: 0.0,
            level: 50.0,
            hi: 100.0,
            below: (Color(120, 50, 0), middle),
            above: (middle, Color(0, 140, 102)),
            mark_level: false,
        }
    }

    /// The colour of `v`.
    pub fn color(&self, v: f64) -> Color {
        let mix = |(a, b): (Color, Color), t: f64| {
            let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
            let c = |p: u8, q: u8| (p as f64 + (q as f64 - p as f64) * t).round() as u8;
            Color(c(a.0, b.0), c(a.1, b.1), c(a.2, b.2))
        };
        if v <= self.level {
            mix(self.below, (v - self.lo) / (self.level - self.lo))
        } else {
            mix(self.above, (v - self.level) / (self.hi - self.level))
        }
    }
}

/// A grid of values on cell centres `xs` × `ys` (each increasing), drawn as
/// filled rectangles whose edges lie halfway between neighbouring centres
/// (half a spacing beyond the outer centres). A cell without a value is
/// drawn light grey and listed in the legend as `missing_label`.
#[derive(Debug, Clone, PartialEq)]
pub struct Cells {
    /// Cell centres in x, data units, increasing.
    pub xs: Vec<f64>,
    /// Cell centres in y, data units, increasing.
    pub ys: Vec<f64>,
    /// `values[iy][ix]` at `(xs[ix], ys[iy])`; `None` where there is no value.
    pub values: Vec<Vec<Option<f64>>>,
    /// Value to colour.
    pub scale: ColorScale,
    /// Label of the colour bar, with the unit, e.g. `"largest EFH (m)"`.
    pub label: String,
    /// Legend text for cells without a value, e.g. `"no landing"`.
    pub missing_label: String,
    /// Text written at each cell's centre, `labels[iy][ix]` (e.g. the
    /// value), in black or white for contrast with the cell. Empty: none.
    /// Drawn only when every label fits inside its cell.
    pub labels: Vec<Vec<String>>,
    /// The axes' ticks sit on the cell centres (the values the grid was
    /// computed at), every second or third one when their labels would
    /// crowd, instead of at round numbers.
    pub centre_ticks: bool,
}

/// Colour of a cell without a value.
pub(crate) const MISSING_COLOR: Color = Color(225, 225, 225);

impl Cells {
    /// The value at (ix, iy), if finite.
    pub(crate) fn at(&self, ix: usize, iy: usize) -> Option<f64> {
        self.values.get(iy).and_then(|r| r.get(ix)).copied().flatten().filter(|v| v.is_finite())
    }

    /// Whether any cell has no value.
    pub(crate) fn has_missing(&self) -> bool {
        (0..self.ys.len()).any(|iy| (0..self.xs.len()).any(|ix| self.at(ix, iy).is_none()))
    }

    /// The cell edges along one axis: halfway between centres, half a
    /// spacing beyond the ends (±0.5 around a single centre).
    pub(crate) fn edges(c: &[f64]) -> Vec<f64> {
        match c.len() {
            0 => Vec::new(),
            1 => vec![c[0] - 0.5, c[0] + 0.5],
            n => {
                let mut e = vec![c[0] - (c[1] - c[0]) / 2.0];
                e.extend(c.windows(2).map(|w| (w[0] + w[1]) / 2.0));
                e.push(c[n - 1] + (c[n - 1] - c[n - 2]) / 2.0);
                e
            }
        }
    }

    /// The label of (ix, iy), if any and not empty.
    pub(crate) fn label(&self, ix: usize, iy: usize) -> Option<&str> {
        self.labels.get(iy).and_then(|r| r.get(ix)).map(String::as_str).filter(|l| !l.is_empty())
    }

    /// Every cell as (x0, x1, y0, y1, colour), data units.
    pub(crate) fn rects(&self) -> Vec<(f64, f64, f64, f64, Color)> {
        let (ex, ey) = (Self::edges(&self.xs), Self::edges(&self.ys));
        let mut out = Vec::new();
        for iy in 0..self.ys.len() {
            for ix in 0..self.xs.len() {
                let color = self.at(ix, iy).map_or(MISSING_COLOR, |v| self.scale.color(v));
                out.push((ex[ix], ex[ix + 1], ey[iy], ey[iy + 1], color));
            }
        }
        out
    }

    /// The extent of the cells in x and y, data units.
    pub(crate) fn extent(&self) -> Option<((f64, f64), (f64, f64))> {
        let (ex, ey) = (Self::edges(&self.xs), Self::edges(&self.ys));
        Some(((*ex.first()?, *ex.last()?), (*ey.first()?, *ey.last()?)))
    }

    /// The contour where the values cross `level`, as polylines separated by
    /// a non-finite point (ready for [`crate::Series::line`]).
    ///
    /// Marching squares on the grid of centres: each square of four values
    /// is cut where an edge's ends lie on opposite sides of `level` (a value
    /// ≤ `level` is "below", as in [`ColorScale`]), at the linearly
    /// interpolated point; a saddle (opposite corners on the same side) is
    /// resolved by the mean of the four. A square with a missing corner has
    /// no contour. Written here rather than taken from the `contour` crate,
    /// which works on GeoJSON geometries for isobands: one isoline on a small
    /// grid is ~60 lines and keeps this crate dependency-free.
    pub fn contour(&self, level: f64) -> Vec<(f64, f64)> {
        let (nx, ny) = (self.xs.len(), self.ys.len());
        // An edge crossing, keyed by the edge: (ix, iy, horizontal?) of its first corner.
        type Edge = (usize, usize, bool);
        let point = |e: Edge| -> Option<(f64, f64)> {
            let (ix, iy, horizontal) = e;
            let (jx, jy) = if horizontal { (ix + 1, iy) } else { (ix, iy + 1) };
            let (a, b) = (self.at(ix, iy)?, self.at(jx, jy)?);
            let t = ((level - a) / (b - a)).clamp(0.0, 1.0);
            let (x0, y0, x1, y1) = (self.xs[ix], self.ys[iy], self.xs[jx], self.ys[jy]);
            Some((x0 + t * (x1 - x0), y0 + t * (y1 - y0)))
        };
        let mut segments: Vec<(Edge, Edge)> = Vec::new();
        for iy in 0..ny.saturating_sub(1) {
            for ix in 0..nx.saturating_sub(1) {
                let (Some(a), Some(b), Some(c), Some(d)) =
                    (self.at(ix, iy), self.at(ix + 1, iy), self.at(ix + 1, iy + 1), self.at(ix, iy + 1))
                else {
                    continue;
                };
                // Corners counter-clockwise from bottom-left; edges bottom, right, top, left.
                let over = [a > level, b > level, c > level, d > level];
                let edges = [(ix, iy, true), (ix + 1, iy, false), (ix, iy + 1, true), (ix, iy, false)];
                let cut: Vec<usize> = (0..4).filter(|&k| over[k] != over[(k + 1) % 4]).collect();
                match cut.len() {
                    2 => segments.push((edges[cut[0]], edges[cut[1]])),
                    4 => {
                        // Saddle: the centre's side decides which corners connect.
                        let centre_over = (a + b + c + d) / 4.0 > level;
                        if centre_over == over[0] {
                            segments.push((edges[0], edges[1]));
                            segments.push((edges[2], edges[3]));
                        } else {
                            segments.push((edges[3], edges[0]));
                            segments.push((edges[1], edges[2]));
                        }
                    }
                    _ => {}
                }
            }
        }
        // Chain the segments through shared edges into polylines.
        let mut used = vec![false; segments.len()];
        let mut out = Vec::new();
        for start in 0..segments.len() {
            if used[start] {
                continue;
            }
            used[start] = true;
            let mut chain = std::collections::VecDeque::from([segments[start].0, segments[start].1]);
            for front in [false, true] {
                loop {
                    let end = if front { chain[0] } else { chain[chain.len() - 1] };
                    let next =
                        (0..segments.len()).find(|&k| !used[k] && (segments[k].0 == end || segments[k].1 == end));
                    let Some(k) = next else { break };
                    used[k] = true;
                    let other = if segments[k].0 == end { segments[k].1 } else { segments[k].0 };
                    if front {
                        chain.push_front(other);
                    } else {
                        chain.push_back(other);
                    }
                }
            }
            if !out.is_empty() {
                out.push((f64::NAN, f64::NAN));
            }
            out.extend(chain.into_iter().filter_map(point));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(f: impl Fn(f64, f64) -> f64) -> Cells {
        let xs: Vec<f64> = (0..11).map(|i| i as f64).collect();
        let ys: Vec<f64> = (0..6).map(|i| i as f64 * 2.0).collect();
        let values = ys.iter().map(|&y| xs.iter().map(|&x| Some(f(x, y))).collect()).collect();
        Cells {
            xs,
            ys,
            values,
            scale: ColorScale::criterion(0.0, 1.5, 3.0),
            label: "v".into(),
            missing_label: "none".into(),
            labels: Vec::new(),
            centre_ticks: false,
        }
    }

    #[test]
    fn a_linear_field_has_its_exact_straight_contour() {
        // v = x/4 + y/8 is linear, so linear interpolation on every edge is
        // exact: each contour point lies on x/4 + y/8 + 0.1 = 1.5.
        let c = grid(|x, y| x / 4.0 + y / 8.0 + 0.1).contour(1.5);
        assert!(c.len() >= 6, "{c:?}");
        assert!(c.iter().all(|p| p.0.is_finite()), "one piece: {c:?}");
        for &(x, y) in &c {
            assert!((x / 4.0 + y / 8.0 + 0.1 - 1.5).abs() < 1e-12, "({x}, {y}) is off the contour");
        }
        // It runs from the bottom edge (y = 0, x = 5.6) to the top (y = 10, x = 0.6).
        let (a, b) = (c[0], c[c.len() - 1]);
        let near = |p: (f64, f64), q: (f64, f64)| (p.0 - q.0).abs() < 1e-12 && (p.1 - q.1).abs() < 1e-12;
        assert!(
            near(a, (5.6, 0.0)) && near(b, (0.6, 10.0)) || near(b, (5.6, 0.0)) && near(a, (0.6, 10.0)),
            "{a:?} {b:?}"
        );
    }

    #[test]
    fn a_closed_contour_around_a_peak_and_no_contour_off_range() {
        let c = grid(|x, y| 3.0 - ((x - 5.0).powi(2) + (y - 5.0).powi(2)).sqrt() / 2.0).contour(1.5);
        assert!(c.iter().all(|p| p.0.is_finite()));
        assert_eq!(c.first(), c.last(), "a closed ring");
        for &(x, y) in &c {
            let r = ((x - 5.0).powi(2) + (y - 5.0).powi(2)).sqrt();
            assert!((r - 3.0).abs() < 0.25, "radius {r} at ({x}, {y})");
        }
        assert!(grid(|_, _| 1.0).contour(1.5).is_empty());
        assert!(grid(|_, _| 1.5).contour(1.5).is_empty(), "a value at the level is below it");
    }

    #[test]
    fn missing_values_leave_a_gap_and_grey_cells() {
        let mut g = grid(|x, _| x / 4.0);
        g.values[2][6] = None;
        assert!(g.has_missing());
        let c = g.contour(1.5);
        assert!(c.iter().any(|p| p.0.is_nan()), "split around the hole: {c:?}");
        assert_eq!(g.rects().iter().filter(|r| r.4 == MISSING_COLOR).count(), 1);
    }

    #[test]
    fn edges_and_colours() {
        assert_eq!(Cells::edges(&[1.0, 2.0, 4.0]), [0.5, 1.5, 3.0, 5.0]);
        assert_eq!(Cells::edges(&[2.0]), [1.5, 2.5]);
        let s = ColorScale::criterion(0.0, 1.5, 3.0);
        assert_eq!(s.color(1.5), s.below.1, "the level itself is within");
        assert_eq!(s.color(-1.0), s.below.0);
        assert_eq!(s.color(9.0), s.above.1);
        assert_ne!(s.color(1.500001), s.below.1);
        let share = ColorScale::share();
        assert_eq!(share.color(0.0), Color(120, 50, 0));
        assert_eq!(share.color(100.0), s.below.1, "all pass: the green of within");
        assert!(!share.mark_level && s.mark_level);
    }
}
