//! Profiles laid end to end: a straight [`Line`] and a [`JoinedProfile`] of
//! shifted pieces (the whole designed jump is one).

use super::{Profile, SurfacePoint};
use std::sync::Arc;

/// A straight line y = y0 + slope (x − x0) on [x0, x1], m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line {
    /// First x, m.
    pub x0: f64,
    /// Last x, m.
    pub x1: f64,
    /// y at `x0`, m.
    pub y0: f64,
    /// dy/dx (negative descending).
    pub slope: f64,
}

impl Profile for Line {
    fn x_start_m(&self) -> f64 {
        self.x0
    }
    fn x_end_m(&self) -> f64 {
        self.x1
    }
    fn eval(&self, x: f64) -> SurfacePoint {
        SurfacePoint { y_m: self.y0 + self.slope * (x - self.x0), slope: self.slope, curvature_per_m: 0.0 }
    }
    fn straight_between(&self, _x0_m: f64, _x1_m: f64) -> Option<Line> {
        Some(*self)
    }
}

#[derive(Debug, Clone)]
struct Part {
    x0: f64,
    x1: f64,
    dx: f64,
    dy: f64,
    profile: Arc<dyn Profile>,
}

/// Profiles laid end to end in x, each shifted by (dx, dy): the whole jump
/// surface. Beyond its ends it continues as its first/last piece does.
///
/// Built by [`JoinedProfile::push`]; evaluating an empty one panics, so
/// builders push at least one piece before handing it out.
#[derive(Debug, Clone, Default)]
pub struct JoinedProfile {
    parts: Vec<Part>,
}

impl JoinedProfile {
    /// An empty profile, to [`push`](Self::push) pieces onto.
    pub fn new() -> Self {
        Self::default()
    }
    /// Appends `profile` moved by (dx, dy) on [x0, x1] (joined-frame x, m);
    /// an empty interval (x1 ≤ x0) adds nothing.
    pub fn push(&mut self, x0: f64, x1: f64, dx: f64, dy: f64, profile: Arc<dyn Profile>) {
        if x1 > x0 {
            self.parts.push(Part { x0, x1, dx, dy, profile });
        }
    }
    /// Appends every piece of `other`, as it is.
    pub fn append(&mut self, other: &JoinedProfile) {
        self.parts.extend(other.parts.iter().cloned());
    }
    /// Whether no piece has been pushed.
    pub fn is_empty(&self) -> bool {
        self.parts.is_empty()
    }
    /// The same surface moved by (dx, dy), m.
    pub fn shifted(&self, dx: f64, dy: f64) -> Self {
        let parts = self
            .parts
            .iter()
            .map(|p| Part { x0: p.x0 + dx, x1: p.x1 + dx, dx: p.dx + dx, dy: p.dy + dy, profile: p.profile.clone() })
            .collect();
        Self { parts }
    }
    fn part(&self, x: f64) -> &Part {
        let i = self.parts.partition_point(|p| p.x1 < x).min(self.parts.len() - 1);
        &self.parts[i]
    }
}

impl Profile for JoinedProfile {
    fn x_start_m(&self) -> f64 {
        self.parts[0].x0
    }
    fn x_end_m(&self) -> f64 {
        self.parts[self.parts.len() - 1].x1
    }
    fn eval(&self, x: f64) -> SurfacePoint {
        let p = self.part(x);
        let mut s = p.profile.eval(x - p.dx);
        s.y_m += p.dy;
        s
    }
    fn height_m(&self, x: f64) -> f64 {
        let p = self.part(x);
        p.profile.height_m(x - p.dx) + p.dy
    }
    /// The part holding `piece_x_m`, continued by its own profile.
    fn eval_continued(&self, piece_x_m: f64, x_m: f64) -> SurfacePoint {
        let p = self.part(piece_x_m);
        let mut s = p.profile.eval_continued(piece_x_m - p.dx, x_m - p.dx);
        s.y_m += p.dy;
        s
    }
    /// The parts in turn, each asked for the heights of its run of `xs_m`
    /// (the part is the one [`JoinedProfile::height_m`] picks for each x).
    fn heights_ascending_m(&self, xs_m: &[f64], out: &mut Vec<f64>) {
        debug_assert!(
            xs_m.windows(2).all(|w| w[1] >= w[0] || w[1].is_nan() || w[0].is_nan()),
            "heights_ascending_m needs ascending x"
        );
        let last = self.parts.len() - 1;
        let (mut i, mut rest, mut shifted) = (0, xs_m, Vec::new());
        while let Some(&x) = rest.first() {
            while i < last && self.parts[i].x1 < x {
                i += 1;
            }
            let p = &self.parts[i];
            // At least one x per turn, so a NaN (which no part covers) cannot stall it.
            let n = if i == last { rest.len() } else { rest.partition_point(|&x| x <= p.x1).max(1) };
            shifted.clear();
            shifted.extend(rest[..n].iter().map(|&x| x - p.dx));
            let start = out.len();
            p.profile.heights_ascending_m(&shifted, out);
            out[start..].iter_mut().for_each(|y| *y += p.dy);
            rest = &rest[n..];
        }
    }
    /// Straight where one piece covers [x0, x1] and is straight there.
    fn straight_between(&self, x0_m: f64, x1_m: f64) -> Option<Line> {
        let p = self.part(x0_m);
        if !std::ptr::eq(p, self.part(x1_m)) {
            return None;
        }
        let l = p.profile.straight_between(x0_m - p.dx, x1_m - p.dx)?;
        Some(Line { x0: l.x0 + p.dx, x1: l.x1 + p.dx, y0: l.y0 + p.dy, slope: l.slope })
    }
    fn breakpoints_m(&self) -> Vec<f64> {
        let mut out = Vec::new();
        for (i, p) in self.parts.iter().enumerate() {
            if i > 0 {
                out.push(p.x0);
            }
            out.extend(p.profile.breakpoints_m().into_iter().map(|b| b + p.dx).filter(|&b| b > p.x0 && b < p.x1));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joined_lines_shift_and_report_their_joint() {
        let mut j = JoinedProfile::new();
        j.push(0.0, 1.0, 0.0, 0.0, Arc::new(Line { x0: 0.0, x1: 1.0, y0: 0.0, slope: -1.0 }));
        // Second piece defined on [0, 2] in its own frame, placed at x = 1, y = −1.
        j.push(1.0, 3.0, 1.0, -1.0, Arc::new(Line { x0: 0.0, x1: 2.0, y0: 0.0, slope: -0.5 }));
        assert_eq!(j.breakpoints_m(), vec![1.0]);
        assert!((j.height_m(2.0) - (-1.5)).abs() < 1e-15);
        let s = j.shifted(10.0, 5.0);
        assert!((s.height_m(12.0) - 3.5).abs() < 1e-15);
        assert_eq!(s.x_end_m(), 13.0);
    }
}
