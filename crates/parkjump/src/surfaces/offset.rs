//! The rider's mass centre above the snow (rider height, Sec. II.C: "a range
//! for the rider's mass and height"): the surface the *mass centre* meets.
//!
//! # Model (the one place rider height enters the physics)
//! * The mass centre rides at a fixed distance `h` (m) from the snow along
//!   the snow's outward normal n̂ = (−sin α, cos α), α the tangent angle.
//! * At the lip the rider's feet are on the lip and the mass centre is at
//!   lip + h·n̂(θ_T) ([`mass_centre_at_lip_m`]); it flies from there.
//! * The rider lands when the mass centre first comes within `h` of the snow,
//!   i.e. when its path crosses the *offset surface* [`OffsetProfile`]: the
//!   upper envelope of the circles of radius `h` round every snow point.
//!   On a smooth piece that is the parallel curve (x − h sin α, y + h cos α),
//!   whose tangent is parallel to the snow's at the foot point, so the
//!   landing angle and the EFH (Eq. 7) use the snow's angle under the feet.
//!   At a convex corner (the tabletop knuckle, the lip) it is an arc of
//!   radius `h` round the corner: a rider landing there touches the corner
//!   and the contact normal points from the corner to the mass centre. At a
//!   concave corner the two parallel curves cross and the higher one holds.
//! * A landing that starts past the lip (a gap jump, a step-up) has nothing
//!   surveyed under the gap: as the landing analysis does, the gap is a pit
//!   with a face down from the landing's first point (leaning back 1 in
//!   10⁴), which is then a convex edge. A rider who comes up short strikes
//!   the arc of radius `h` round the edge (the foot is the edge), or, passing
//!   below the edge, the face offset by `h` (the foot is the mass centre's x).
//!   A contact before the edge (the face, the lip, the arc's front, where its
//!   normal points back past the vertical) is short of the landing
//!   ([`OffsetProfile::short_of_gap`]): the rider strikes the step or falls in.
//! * Not modelled: the mass centre's smaller radius in a transition (R − h
//!   instead of R: the slide treats the rider as a point on the snow, a
//!   relative change of h/R in the transition's radial acceleration), and
//!   any change of h during the flight (a rider who extends or absorbs).
//!
//! With h = 0 the offset surface is the snow itself.

use super::{BendRange, Bends, ConvexCorner, Line, Profile, SurfacePoint};
use crate::error::{within, Error, Result};

/// Most Newton iterations for the foot point of one x (each one evaluation of
/// the snow surface; converges quadratically from the one-step guess, 3–4 suffice).
const MAX_NEWTON: usize = 12;
/// Foot-point tolerance, m (far below any survey's resolution).
const FOOT_TOL_M: f64 = 1e-12;
/// Smallest 1 − hκ accepted in the Newton step: a concave piece tighter than
/// the rider height (radius < h / 0.9) has no regular parallel curve there.
const MIN_STRETCH: f64 = 0.1;
/// Tallest rider height accepted, m (a mass centre above 3 m is no rider).
pub const MAX_RIDER_HEIGHT_M: f64 = 3.0;
/// Offset of a breakpoint used to read the tangent just before/after it, m.
const SIDE_M: f64 = 1e-9;
/// A snow surface whose start is this close to the origin (x and y), m,
/// starts at the lip (rounding of a computed start, not a gap).
const AT_LIP_TOL_M: f64 = 1e-9;
/// Least height of the arc round a corner above its centre, m, so that its
/// slope −d/r stays finite at the arc's ends.
const MIN_ARC_HEIGHT_M: f64 = 1e-12;
/// Slope (rise over run) of the face under a gap's landing edge: it leans
/// back 1 in 10⁴ (0.1 mm per metre of depth) instead of standing vertical so
/// that the surface is continuous there. A path that strikes the face then
/// meets it at a height the landing search resolves (1 mm below the edge is
/// 0.1 µm before the edge's arc, against a landing found to ~1e-11 m), where
/// at a jump rounding would pick the face or the edge's arc; and the face
/// reaches 1 km down over the first 0.1 m of the gap, deeper than a rider
/// falls before meeting it.
pub(crate) const FACE_SLOPE: f64 = 1e4;

/// A landing whose first point lies at most this far past the lip, m,
/// starts at the lip, not past a gap: a narrower gap is survey error (the
/// landing analysis takes the same 3 cm as the survey's tolerance at the
/// lip, [`crate::analysis::landing::LandingOptions::lip_tolerance_m`]). An
/// edge that close would otherwise stand within a rider height of the mass
/// centre at takeoff whenever it is a few millimetres above the lip, and
/// every flight would start inside the snow.
pub const GAP_MIN_M: f64 = 0.03;

/// One piece of the offset surface, in offset-frame x (`xa..xb`).
#[derive(Debug, Clone, Copy)]
enum Piece {
    /// Parallel curve of the snow between feet `a..b` (the foot is kept in
    /// `a..b`, inset from a breakpoint so the piece's own slope is read);
    /// `line` when the snow is straight there ([`Profile::straight_between`]):
    /// the foot is then x + h sin α in closed form, which is where the Newton
    /// search stops after its second evaluation, so the same point to rounding.
    Parallel { a: f64, b: f64, xa: f64, xb: f64, line: Option<Straight> },
    /// Arc of radius h round a convex corner at snow point (cx, cy).
    Corner { cx: f64, cy: f64, xa: f64, xb: f64 },
    /// The face under a gap's landing edge, offset by h, from the end of the
    /// lip's arc (`xa`) up to where the edge's arc starts (`xb`, at the
    /// edge's height `yb`): [`face`]. No snow is under the mass centre; the
    /// foot is its x.
    Face { xa: f64, xb: f64, yb: f64 },
    /// The takeoff ramp through the lip (0, 0) at slope `slope`, offset by h,
    /// for x up to `xb` (where the mass centre leaves): y = h / cos α + x tan α
    /// (`lift_m` = h / cos α), foot x + h sin α (`foot_shift_m`).
    Ramp { slope: f64, xb: f64, lift_m: f64, foot_shift_m: f64 },
}

impl Piece {
    /// The offset-x range the piece covers (ends inclusive), m.
    fn x_range(&self) -> (f64, f64) {
        match *self {
            Piece::Parallel { xa, xb, .. } | Piece::Corner { xa, xb, .. } | Piece::Face { xa, xb, .. } => (xa, xb),
            Piece::Ramp { xb, .. } => (f64::NEG_INFINITY, xb),
        }
    }
}

/// A straight snow piece and its offset's constants, computed once: a flight
/// asks for the offset surface at every integration stage and event
/// iteration (10⁶ envelope flights ask about 10⁷ times), and these are the
/// same expressions, so the same bits, as the per-call formulas of a curved
/// piece.
#[derive(Debug, Clone, Copy)]
struct Straight {
    line: Line,
    /// h sin α: the foot lies this far downhill of the mass centre's x, m.
    foot_shift_m: f64,
    /// h cos α: the mass centre lies this far above the foot, m.
    rise_m: f64,
}

impl Straight {
    fn new(line: Line, h: f64) -> Self {
        let c = 1.0 / (1.0 + line.slope * line.slope).sqrt();
        Self { line, foot_shift_m: h * slope_sin(line.slope), rise_m: h * c }
    }
}

/// The ramp piece of slope `slope` up to `xb` (see [`Piece::Ramp`]).
fn ramp(h: f64, slope: f64, xb: f64) -> Piece {
    let c = 1.0 / (1.0 + slope * slope).sqrt();
    Piece::Ramp { slope, xb, lift_m: h / c, foot_shift_m: h * slope * c }
}

/// The surface the rider's mass centre meets: `base` offset by `height_m`
/// along its normal (see the module docs).
#[derive(Debug, Clone)]
pub struct OffsetProfile<P> {
    base: P,
    height_m: f64,
    pieces: Vec<Piece>,
    /// Upper bounds of the height over cells of x (see [`Profile::clearance_m`]).
    bounds: HeightBounds,
    /// (x_start, x_end), m, once the pieces are known (every flight asks for
    /// the end; it costs two calls into the base surface).
    extent_m: (f64, f64),
    /// The arcs round the snow's convex corners (the snow's own kinks when
    /// there is no rider height), once the pieces are known: every flight
    /// asks for them.
    corners: Vec<ConvexCorner>,
    /// Where the surface may bend down ([`Profile::bends`]), once the pieces
    /// are known.
    bends: Bends,
    /// Behind a lip, for a landing that starts past it (farther than
    /// [`GAP_MIN_M`]): the landing's first point (x, y), m, the edge at the
    /// top of the gap's face ([`Self::gap_edge_m`]). Without a rider height
    /// the surface is the snow, and the face stands in for it before that x;
    /// with one, the face and the arc round the edge are pieces.
    gap_edge_m: Option<(f64, f64)>,
}

/// Margin round each range of [`Bends::down`], m: the ranges' ends are
/// computed in floating point, and a cliff (the lip arc's end over a
/// tabletop's vertical face) lies exactly at one.
const BEND_MARGIN_M: f64 = 1e-6;

/// Width of the cells of [`HeightBounds`], m: a flight's landing checks are
/// 1–2 m apart, so a rider high above the snow is above a 0.1 m cell's
/// highest point at nearly every check.
const BOUND_CELL_M: f64 = 0.1;
/// 1 / [`BOUND_CELL_M`], per m (a cell's index by a product, not a
/// division; the bounds' margin covers the rounding at a cell's edge).
const CELLS_PER_M: f64 = 10.0;
/// Most cells of [`HeightBounds`] (10 km at 0.1 m); a longer surface has
/// none and every height is computed.
const MAX_BOUND_CELLS: usize = 100_000;
/// Margin added to each cell's highest point, m: the cell's ends are
/// computed in floating point (an x that rounds into a neighbouring cell is
/// still under it), and the closed-form maxima carry rounding (~1e-14 m).
const BOUND_MARGIN_M: f64 = 1e-9;

/// The highest the offset surface reaches over each cell
/// [x0 + k·w, x0 + (k+1)·w] of x, in closed form from its pieces (+∞ where a
/// curved piece, whose height has none, meets the cell). Empty when there is
/// no rider height or the surface is not bounded in x.
#[derive(Debug, Clone, Default)]
struct HeightBounds {
    x0_m: f64,
    max_m: Vec<f64>,
    /// Per cell, the one piece that meets it, when only one does
    /// ([`NO_PIECE`] otherwise): the height there is that piece's, without
    /// comparing the others (a flight asks for about ten exact heights).
    only: Vec<u32>,
}

/// [`HeightBounds::only`] for a cell that several pieces (or none) meet.
const NO_PIECE: u32 = u32::MAX;

impl HeightBounds {
    /// The cell holding `x`, when there is one.
    #[inline]
    fn cell(&self, x: f64) -> Option<usize> {
        // Truncation is the floor here (u ≥ 0), without a libm call.
        let u = (x - self.x0_m) * CELLS_PER_M;
        (u >= 0.0 && u < self.max_m.len() as f64).then_some(u as usize)
    }
    /// The bound at `x`, when a cell holds it.
    fn at(&self, x: f64) -> Option<f64> {
        self.cell(x).map(|k| self.max_m[k])
    }
    /// The one piece meeting the cell that holds `x`, when there is one.
    fn only_piece(&self, x: f64) -> Option<usize> {
        self.cell(x).map(|k| self.only[k]).filter(|&i| i != NO_PIECE).map(|i| i as usize)
    }
}

/// Where the mass centre is when the feet leave a lip at the origin with the
/// ramp at `takeoff_angle_rad`: h·(−sin θ_T, cos θ_T), m.
pub fn mass_centre_at_lip_m(height_m: f64, takeoff_angle_rad: f64) -> (f64, f64) {
    let (s, c) = takeoff_angle_rad.sin_cos();
    (-height_m * s, height_m * c)
}

impl<P: Profile> OffsetProfile<P> {
    /// Offsets `base` by `height_m` (0 ≤ h ≤ [`MAX_RIDER_HEIGHT_M`]).
    ///
    /// # Errors
    /// `height_m` outside that range or not finite.
    pub fn new(base: P, height_m: f64) -> Result<Self> {
        let mut o = Self::unbounded(base, height_m)?;
        o.finish();
        Ok(o)
    }

    /// [`Self::new`] without its height bounds (a caller that adds pieces
    /// computes them once, after).
    fn unbounded(base: P, height_m: f64) -> Result<Self> {
        within("rider_height_m", height_m, 0.0, MAX_RIDER_HEIGHT_M, " m")?;
        let h = height_m;
        let (x0, x1) = (base.x_start_m(), base.x_end_m());
        let mut knots = vec![x0];
        knots.extend(base.breakpoints_m().into_iter().filter(|&b| b > x0 && b < x1));
        knots.push(x1);
        let shift = |x: f64, slope: f64| x - h * slope_sin(slope);
        let mut pieces = Vec::with_capacity(2 * knots.len());
        for (i, w) in knots.windows(2).enumerate() {
            let (a, b) = (w[0], w[1]);
            let sa = base.slope(if i == 0 { a } else { a + SIDE_M });
            let sb = base.slope(if i + 2 == knots.len() { b } else { b - SIDE_M });
            // The ends of the surface extend along their tangents (the Profile
            // convention), so the first and last pieces reach ±∞.
            let (first, last) = (i == 0, i + 2 == knots.len());
            let xa = if first { f64::NEG_INFINITY } else { shift(a, sa) };
            let xb = if last { f64::INFINITY } else { shift(b, sb) };
            if i > 0 {
                // Corner at `a`: the slope before it is the previous piece's end.
                let before = base.slope(a - SIDE_M);
                if before > sa && h > 0.0 {
                    pieces.push(Piece::Corner { cx: a, cy: base.height_m(a), xa: shift(a, before), xb: shift(a, sa) });
                }
            }
            // Feet past the surface's ends follow its end tangents; at a joint, stay on this piece.
            let foot_a = if first { f64::NEG_INFINITY } else { a + SIDE_M };
            let foot_b = if last { f64::INFINITY } else { b - SIDE_M };
            let line = base.straight_between(foot_a, foot_b).map(|l| Straight::new(l, h));
            pieces.push(Piece::Parallel { a: foot_a, b: foot_b, xa, xb, line });
        }
        Ok(Self {
            base,
            height_m,
            pieces,
            bounds: HeightBounds::default(),
            extent_m: (x0, x1),
            corners: Vec::new(),
            bends: Bends::unknown(),
            gap_edge_m: None,
        })
    }

    /// As [`Self::new`] for a landing in the lip frame behind a takeoff ramp
    /// at `takeoff_angle_rad` ending at the lip (0, 0): adds the ramp's offset
    /// line up to where the mass centre leaves ([`mass_centre_at_lip_m`]) and
    /// the arc round the lip (to the landing's first point, or down a
    /// vertical face when the landing starts below the lip, as a tabletop's
    /// deck does), instead of extending the landing's first piece back past
    /// the lip. A landing that starts past the lip (a gap, a step-up) starts
    /// at an edge over a pit (see the module docs): the arc round the edge,
    /// from over the face below it (x − h) to the landing's first parallel
    /// piece, and the face, offset by h, back to the lip's arc.
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn behind_lip(base: P, height_m: f64, takeoff_angle_rad: f64) -> Result<Self> {
        let mut o = Self::unbounded(base, height_m)?;
        let h = height_m;
        let x0 = o.base.x_start_m();
        let s0 = o.base.slope(x0);
        if let Some(Piece::Parallel { a, xa, .. }) = o.pieces.first_mut() {
            *a = x0;
            *xa = x0 - h * slope_sin(s0);
        }
        let starts_at_lip = x0.abs() < AT_LIP_TOL_M && o.base.height_m(x0).abs() < AT_LIP_TOL_M;
        let arc_end = if starts_at_lip { -h * slope_sin(s0) } else { h };
        let (leave_x, _) = mass_centre_at_lip_m(h, takeoff_angle_rad);
        o.pieces.push(ramp(h, takeoff_angle_rad.tan(), leave_x));
        o.pieces.push(Piece::Corner { cx: 0.0, cy: 0.0, xa: leave_x, xb: arc_end });
        // A landing that starts past the lip's x: its first point is an edge
        // over a gap (its tangent continued back would be snow that is not
        // there). The edge's arc turns from the face's normal (−1, 0) to the
        // landing's; the face, offset by h, runs down from the arc's start.
        o.gap_edge_m = gap_edge_of(&o.base);
        if let Some((x0, y0)) = o.gap_edge_m {
            if h > 0.0 {
                let face_x = x0 - h;
                o.pieces.push(Piece::Corner { cx: x0, cy: y0, xa: face_x, xb: x0 - h * slope_sin(s0) });
                // The face runs down from the arc's start: to the lip arc's
                // end over a gap; into the lip's arc for an edge within 2h of
                // the lip (a step-up close to it), where without it the
                // surface would jump up at the arc's start and a path could
                // pass through the step.
                // (Close to the lip the face reaches 1 m below the lip's
                // lowest and its ramp's, at FACE_SLOPE: a fraction of a mm.)
                let under_lip = (y0.abs() + 2.0 * h + 1.0) / FACE_SLOPE;
                let face_from = if face_x > arc_end { arc_end } else { face_x - under_lip };
                o.pieces.push(Piece::Face { xa: face_from, xb: face_x, yb: y0 });
            }
        }
        o.finish();
        let first = o.pieces.first().map_or(arc_end, |p| p.x_range().0);
        if h > 0.0 && !starts_at_lip && o.gap_edge_m.is_none() && first > arc_end {
            // A landing that starts within GAP_MIN_M past the lip, whose first
            // piece's offset begins past the lip arc's end (a steep one): in
            // between the surface is that piece's tangent continued back, not
            // convex, so all of it may bend down.
            let mut down = std::mem::take(&mut o.bends.down);
            down.push(BendRange { lo_m: arc_end - BEND_MARGIN_M, hi_m: first + BEND_MARGIN_M, arc: None });
            o.bends = Bends::new(down, o.bends.max_abs_slope);
        }
        Ok(o)
    }

    /// The landing's first point (x, y), m, when it starts past the lip (a
    /// gap or a step-up, farther than [`GAP_MIN_M`]): the edge over the gap
    /// (see the module docs).
    pub fn gap_edge_m(&self) -> Option<(f64, f64)> {
        self.gap_edge_m
    }

    /// The gap's edge ([`Self::gap_edge_m`]) when a contact of the mass
    /// centre at x `x_m` with foot point `foot_x_m` (as
    /// [`Profile::eval_with_foot`] gives them) is short of it: on the face
    /// below it or back on the lip (the foot before the edge), or on the
    /// front of the arc round the edge (the foot at the edge, the mass centre
    /// before it: the contact normal points back past the vertical). Such a
    /// rider strikes the step or falls into the gap; one whose mass centre is
    /// at or past the edge comes down on top of it.
    pub fn short_of_gap(&self, x_m: f64, foot_x_m: f64) -> Option<(f64, f64)> {
        self.gap_edge_m.filter(|&(x0, _)| foot_x_m < x0 || (foot_x_m <= x0 && x_m < x0))
    }

    /// The gap's edge when a rider still in the air at (`x_m`, `y_m`) has
    /// fallen into the gap: short of the edge and below it, so the mass
    /// centre can no longer come down on the landing (what it may yet meet is
    /// the gap's face, which is short of it too).
    pub fn fallen_into_gap(&self, x_m: f64, y_m: f64) -> Option<(f64, f64)> {
        self.gap_edge_m.filter(|&(x0, y0)| x_m < x0 && y_m < y0)
    }

    /// A flight's error told in terms of the gap, when there is one: no
    /// landing within the time limit with the rider fallen into the gap
    /// ([`Self::fallen_into_gap`]) is [`Error::FallsIntoGap`]; a rider
    /// never above the snow ([`Error::NeverAboveSnow`],
    /// [`Error::NeverLeavesSnow`]), or whose path goes into the step short of
    /// its edge before it has been above the snow
    /// ([`Error::StrikesRisingSurface`]), is [`Error::RollsIntoGap`]; a launch
    /// below the surface, which before the edge is the step's face or the arc
    /// round the edge, is [`Error::StrikesEdgeAtTakeoff`] (for a lip with the
    /// ramp at `takeoff_angle_rad`, as [`Self::behind_lip`] was given). Other
    /// errors are returned as they are.
    pub fn gap_error(&self, e: Error, takeoff_angle_rad: f64) -> Error {
        let Some((x0, y0)) = self.gap_edge_m else { return e };
        match e {
            Error::NoLanding { limit_s, x_m, y_m } | Error::NeverLeavesSnow { limit_s, x_m, y_m, .. }
                if self.fallen_into_gap(x_m, y_m).is_some() =>
            {
                Error::FallsIntoGap { x_m, y_m, landing_start_x_m: x0, landing_start_y_m: y0, limit_s }
            }
            Error::NeverAboveSnow { .. } | Error::NeverLeavesSnow { .. } => {
                Error::RollsIntoGap { landing_start_x_m: x0, landing_start_y_m: y0 }
            }
            // Short of the edge the surface above the takeoff line is the
            // step's face or the arc round its edge: the step the rider meets.
            Error::StrikesRisingSurface { x_m, .. } if x_m < x0 => {
                Error::RollsIntoGap { landing_start_x_m: x0, landing_start_y_m: y0 }
            }
            Error::StartsBelowSurface { x_m, .. } if x_m < x0 => {
                let (xc, yc) = mass_centre_at_lip_m(self.height_m, takeoff_angle_rad);
                Error::StrikesEdgeAtTakeoff {
                    rider_height_m: self.height_m,
                    edge_x_m: x0,
                    edge_y_m: y0,
                    distance_m: (x0 - xc).hypot(y0 - yc),
                }
            }
            e => e,
        }
    }

    /// Without a rider height, the gap's face at `x_m` when `x_m` is before
    /// the gap's edge (the surface is the snow from the edge on).
    fn bare_face(&self, x_m: f64) -> Option<SurfacePoint> {
        self.gap_edge_m.filter(|&(x0, _)| x_m < x0).map(|(x0, y0)| face(x_m, x0, y0))
    }

    /// Once every piece is in: the extent, then the height bounds over it.
    fn finish(&mut self) {
        let x = self.base.x_start_m();
        let ramp = self.pieces.iter().find_map(|p| match *p {
            Piece::Ramp { xb, .. } => Some(xb),
            _ => None,
        });
        let x_start = ramp.unwrap_or(x - self.height_m * slope_sin(self.base.slope(x)));
        let x = self.base.x_end_m();
        self.extent_m = (x_start, x - self.height_m * slope_sin(self.base.slope(x)));
        self.bounds = self.height_bounds();
        self.corners = if self.height_m == 0.0 {
            let mut c = self.base.convex_corners().into_owned();
            // The edge over a gap is a kink of the surface the flight sees.
            if let Some((x0, y0)) = self.gap_edge_m {
                c.insert(0, ConvexCorner { x_m: x0, y_m: y0, radius_m: 0.0 });
            }
            c
        } else {
            let mut c: Vec<ConvexCorner> = self
                .pieces
                .iter()
                .filter_map(|p| match *p {
                    Piece::Corner { cx, cy, .. } => Some(ConvexCorner { x_m: cx, y_m: cy, radius_m: self.height_m }),
                    _ => None,
                })
                .collect();
            c.sort_by(|a, b| a.x_m.total_cmp(&b.x_m));
            c
        };
        self.bends = match (self.height_m == 0.0, self.gap_edge_m) {
            (false, _) => self.offset_bends(),
            // The snow knows nothing of the face in front of it.
            (true, Some(_)) => Bends::unknown(),
            (true, None) => self.base.bends().into_owned(),
        };
    }

    /// Where the offset surface may bend down: over each corner's arc and
    /// over each curved parallel piece (whose curvature's sign is not looked
    /// for), and over a gap's face (straight, but far steeper than the slope
    /// bound should hold); elsewhere it is made of the offsets of straight
    /// pieces and the ramp, the higher where two overlap (a concave kink), so
    /// convex. The arc decides over a corner's range ([`BendRange::arc`])
    /// unless another piece reaches into it above the corner's centre.
    fn offset_bends(&self) -> Bends {
        let m = BEND_MARGIN_M;
        let mut down = Vec::new();
        let mut steepest: f64 = 0.0;
        // Every piece's range, by start, and the farthest end among those
        // starting before each: what reaches into a corner's arc.
        let mut ranges: Vec<(f64, f64)> = self.pieces.iter().map(Piece::x_range).collect();
        ranges.sort_by(|a, b| a.0.total_cmp(&b.0));
        let reach: Vec<f64> = ranges
            .iter()
            .scan(f64::NEG_INFINITY, |far, r| {
                let before = *far;
                *far = far.max(r.1);
                Some(before)
            })
            .collect();
        let alone = |xa: f64, xb: f64| {
            let i = ranges.partition_point(|r| r.0 < xa);
            let inside = ranges[i..].iter().take_while(|r| r.0 < xb).filter(|&&r| r != (xa, xb)).count();
            reach.get(i).is_some_and(|&far| far <= xa) && inside == 0
        };
        // The arc decides over its range when every other piece that reaches
        // into it lies below the corner's centre there (a tabletop's deck
        // under its lip): a point above the centre and outside the circle is
        // above them all. Looked for piece by piece only where the cheap
        // test finds another piece in the range (the lip of a tabletop).
        let below = |me: &Piece, xa: f64, xb: f64, cy: f64| {
            self.pieces.iter().filter(|&q| !std::ptr::eq(q, me)).all(|q| {
                let (qa, qb) = q.x_range();
                qa >= xb || qb <= xa || self.piece_max_m(q, xa - m, xb + m).is_some_and(|y| y < cy)
            })
        };
        for p in &self.pieces {
            match *p {
                Piece::Corner { cx, cy, xa, xb } => {
                    let decides = alone(xa, xb) || below(p, xa, xb, cy);
                    let arc = decides.then_some(ConvexCorner { x_m: cx, y_m: cy, radius_m: self.height_m });
                    down.push(BendRange { lo_m: xa - m, hi_m: xb + m, arc });
                }
                Piece::Parallel { xa, xb, line: None, .. } => {
                    down.push(BendRange { lo_m: xa - m, hi_m: xb + m, arc: None })
                }
                Piece::Parallel { line: Some(st), .. } => steepest = steepest.max(st.line.slope.abs()),
                Piece::Ramp { slope, .. } => steepest = steepest.max(slope.abs()),
                Piece::Face { xa, xb, .. } => down.push(BendRange { lo_m: xa - m, hi_m: xb + m, arc: None }),
            }
        }
        Bends::new(down, steepest)
    }

    /// The snow surface underneath.
    pub fn base(&self) -> &P {
        &self.base
    }

    /// Rider height h, m.
    pub fn rider_height_m(&self) -> f64 {
        self.height_m
    }

    /// Foot point on piece `[a, b]` for offset x `x` (x_f − h sin α(x_f) = x)
    /// and the snow there. Newton from the one-step guess; the residual is
    /// checked at each evaluation, so a straight piece costs two evaluations.
    fn foot(&self, a: f64, b: f64, x: f64) -> (f64, SurfacePoint) {
        let h = self.height_m;
        let mut f = (x + h * slope_sin(self.base.slope(x.clamp(a, b)))).clamp(a, b);
        let mut p = self.base.eval(f);
        for _ in 0..MAX_NEWTON {
            let residual = f - h * slope_sin(p.slope) - x;
            if residual.abs() < FOOT_TOL_M {
                break;
            }
            // d/dx_f (x_f − h sin α) = 1 − hκ (κ the signed curvature).
            let stretch = (1.0 - h * p.curvature_per_m).max(MIN_STRETCH);
            let next = (f - residual / stretch).clamp(a, b);
            if next == f {
                break; // held at the piece's end
            }
            f = next;
            p = self.base.eval(f);
        }
        (f, p)
    }

    /// The offset point and foot x of `piece` at offset x `x`, when the piece
    /// covers `x`.
    #[inline(always)]
    fn candidate(&self, piece: &Piece, x: f64) -> Option<(SurfacePoint, f64)> {
        let h = self.height_m;
        Some(match *piece {
            Piece::Parallel { a, b, xa, xb, line: Some(st) } if x >= xa && x <= xb => {
                // The curved case's arithmetic with κ = 0 and its constants precomputed.
                let (l, f) = (st.line, (x + st.foot_shift_m).clamp(a, b));
                let y_m = l.y0 + l.slope * (f - l.x0) + st.rise_m;
                (SurfacePoint { y_m, slope: l.slope, curvature_per_m: 0.0 }, f)
            }
            Piece::Parallel { a, b, xa, xb, line: None } if x >= xa && x <= xb => {
                let (f, p) = self.foot(a, b, x);
                let k = p.curvature_per_m;
                let c = 1.0 / (1.0 + p.slope * p.slope).sqrt();
                let point = SurfacePoint {
                    y_m: p.y_m + h * c,
                    slope: p.slope,
                    curvature_per_m: k / (1.0 - h * k).max(MIN_STRETCH),
                };
                (point, f)
            }
            Piece::Corner { cx, cy, xa, xb } if x >= xa && x <= xb => {
                let d = x - cx;
                let r = (h * h - d * d).max(0.0).sqrt().max(MIN_ARC_HEIGHT_M);
                (SurfacePoint { y_m: cy + r, slope: -d / r, curvature_per_m: -1.0 / h }, cx)
            }
            Piece::Ramp { slope, xb, lift_m, foot_shift_m } if x <= xb => {
                (SurfacePoint { y_m: lift_m + slope * x, slope, curvature_per_m: 0.0 }, x + foot_shift_m)
            }
            Piece::Face { xa, xb, yb } if x >= xa && x <= xb => (face(x, xb, yb), x),
            _ => return None,
        })
    }

    /// (offset point, foot x) of the highest piece over `x`.
    fn best(&self, x: f64) -> (SurfacePoint, f64) {
        if let Some(cand) = self.bounds.only_piece(x).and_then(|i| self.candidate(&self.pieces[i], x)) {
            return cand;
        }
        let mut best: Option<(SurfacePoint, f64)> = None;
        for piece in &self.pieces {
            let Some(cand) = self.candidate(piece, x) else { continue };
            if best.is_none_or(|(b, _)| cand.0.y_m > b.y_m) {
                best = Some(cand);
            }
        }
        // Every x is covered (the end pieces reach ±∞; behind a lip the ramp, the
        // arcs and a gap's face come before the landing); keep a finite fallback anyway.
        best.unwrap_or_else(|| {
            let p = self.base.eval(x);
            (SurfacePoint { y_m: p.y_m + self.height_m, ..p }, x)
        })
    }

    /// The cells' upper bounds over the surface's extent (none without a
    /// rider height: the surface is the snow itself).
    fn height_bounds(&self) -> HeightBounds {
        let (x0, x1) = (self.x_start_m(), self.x_end_m());
        let cells = ((x1 - x0) / BOUND_CELL_M).ceil();
        if self.height_m == 0.0 || !(cells >= 1.0 && cells <= MAX_BOUND_CELLS as f64) {
            return HeightBounds::default();
        }
        let n = cells as usize;
        let mut max_m = vec![f64::NEG_INFINITY; n];
        // Piece by piece, over the cells its range meets (a cell more each side
        // for rounding: a cell it misses gets −∞ from it): linear in the pieces
        // and the cells.
        let cell_of = |x: f64| ((x - x0) / BOUND_CELL_M).floor().clamp(0.0, (n - 1) as f64) as usize;
        // Which piece meets each cell: none yet, one (its index), several.
        const NONE_YET: u32 = NO_PIECE - 1;
        let mut only = vec![NONE_YET; n];
        for (i, p) in self.pieces.iter().enumerate() {
            let (xa, xb) = p.x_range();
            let (k0, k1) = (cell_of(xa).saturating_sub(1), (cell_of(xb) + 1).min(n - 1));
            for (k, (m, o)) in max_m.iter_mut().zip(only.iter_mut()).enumerate().take(k1 + 1).skip(k0) {
                let lo = x0 + k as f64 * BOUND_CELL_M - BOUND_MARGIN_M;
                let hi = x0 + (k + 1) as f64 * BOUND_CELL_M + BOUND_MARGIN_M;
                *m = self.piece_max_m(p, lo, hi).map_or(f64::INFINITY, |y| m.max(y));
                if lo.max(xa) <= hi.min(xb) {
                    *o = if *o == NONE_YET { i as u32 } else { NO_PIECE };
                }
            }
        }
        // Every x is covered by some piece; a cell none reached has no bound.
        let max_m = max_m.into_iter().map(|m| if m.is_finite() { m + BOUND_MARGIN_M } else { f64::INFINITY }).collect();
        let only = only.into_iter().map(|o| if o == NONE_YET { NO_PIECE } else { o }).collect();
        HeightBounds { x0_m: x0, max_m, only }
    }

    /// The highest `piece` reaches over offset x in [lo, hi] (its range
    /// meeting it), m: in closed form, at the ends of the common range (a
    /// line's, the ramp's) or at the top of a corner's arc; `None` for a
    /// curved parallel piece (its height has no closed form) and
    /// `Some(−∞)` for a piece that does not reach [lo, hi].
    fn piece_max_m(&self, piece: &Piece, lo: f64, hi: f64) -> Option<f64> {
        let (xa, xb) = piece.x_range();
        let (p, q) = (lo.max(xa), hi.min(xb));
        if p > q {
            return Some(f64::NEG_INFINITY);
        }
        let y = |x: f64| self.candidate(piece, x).map_or(f64::NEG_INFINITY, |c| c.0.y_m);
        match *piece {
            Piece::Parallel { line: None, .. } => None,
            Piece::Corner { cx, .. } if (p..=q).contains(&cx) => Some(y(cx)),
            _ => Some(y(p).max(y(q))),
        }
    }

    /// The highest the surface reaches in the 0.1 m cell holding `x_m`, m:
    /// +∞ where no closed form bounds it (a curved piece meets the cell,
    /// outside the cells, no rider height).
    fn height_bound_m(&self, x_m: f64) -> f64 {
        self.bounds.at(x_m).unwrap_or(f64::INFINITY)
    }

    /// x of the snow point under the mass centre at offset x `x_m` (the foot
    /// point; a corner's x when the rider is on a corner arc), m.
    pub fn foot_x_m(&self, x_m: f64) -> f64 {
        self.eval_with_foot(x_m).1
    }
}

/// The edge over a gap that `landing` (in the lip frame, the lip at x = 0)
/// begins with: its first point, when that lies more than [`GAP_MIN_M`]
/// past the lip; `None` for a landing that starts at the lip.
pub fn gap_edge_of(landing: &impl Profile) -> Option<(f64, f64)> {
    let x0 = landing.x_start_m();
    (x0 > GAP_MIN_M).then(|| (x0, landing.height_m(x0)))
}

/// The face of a gap at offset x `x`, whose top is (`top_x`, `top_y`), m:
/// leaning back at [`FACE_SLOPE`].
fn face(x: f64, top_x: f64, top_y: f64) -> SurfacePoint {
    SurfacePoint { y_m: top_y - FACE_SLOPE * (top_x - x), slope: FACE_SLOPE, curvature_per_m: 0.0 }
}

/// sin α for α = atan(slope), without trigonometric calls.
fn slope_sin(slope: f64) -> f64 {
    slope / (1.0 + slope * slope).sqrt()
}

impl<P: Profile> Profile for OffsetProfile<P> {
    fn x_start_m(&self) -> f64 {
        self.extent_m.0
    }
    fn x_end_m(&self) -> f64 {
        self.extent_m.1
    }
    fn eval(&self, x_m: f64) -> SurfacePoint {
        self.eval_with_foot(x_m).0
    }
    fn height_m(&self, x_m: f64) -> f64 {
        if self.height_m == 0.0 {
            return self.bare_face(x_m).map_or_else(|| self.base.height_m(x_m), |p| p.y_m);
        }
        self.best(x_m).0.y_m
    }
    fn eval_with_foot(&self, x_m: f64) -> (SurfacePoint, f64) {
        if self.height_m == 0.0 {
            return (self.bare_face(x_m).unwrap_or_else(|| self.base.eval(x_m)), x_m);
        }
        self.best(x_m)
    }
    /// Above the highest point of the 0.1 m cell holding `x_m` (from the
    /// pieces' closed forms), the height above that point; otherwise (near
    /// or below the snow, a cell a curved piece meets, outside the cells, no
    /// rider height) the exact clearance.
    fn clearance_m(&self, x_m: f64, y_m: f64) -> f64 {
        let bound = self.height_bound_m(x_m);
        if y_m > bound {
            y_m - bound
        } else {
            y_m - self.height_m(x_m)
        }
    }
    fn convex_corners(&self) -> std::borrow::Cow<'_, [ConvexCorner]> {
        std::borrow::Cow::Borrowed(&self.corners)
    }
    fn bends(&self) -> std::borrow::Cow<'_, Bends> {
        std::borrow::Cow::Borrowed(&self.bends)
    }
    fn breakpoints_m(&self) -> Vec<f64> {
        let mut out: Vec<f64> = self
            .pieces
            .iter()
            .flat_map(|p| match *p {
                Piece::Parallel { xa, xb, .. } | Piece::Corner { xa, xb, .. } | Piece::Face { xa, xb, .. } => [xa, xb],
                Piece::Ramp { xb, .. } => [xb, xb],
            })
            .filter(|x| x.is_finite())
            .collect();
        out.sort_by(f64::total_cmp);
        out.dedup();
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::{PiecewiseBuilder, Tabletop};
    use crate::test_support::{gap_landing, step_up_landing};

    /// The paper's tabletop (H 1.5 m, D 9.1 m, 30° landing `length_m` long in x).
    fn tabletop(length_m: f64) -> crate::surfaces::Piecewise {
        Tabletop { lip_height_m: 1.5, deck_m: 9.1, landing_pitch_rad: 30f64.to_radians(), landing_length_x_m: length_m }
            .profile()
            .unwrap()
    }

    /// A landing with a curved piece between two lines.
    fn bent() -> crate::surfaces::Piecewise {
        PiecewiseBuilder::new(0.0, -1.0, -0.2).line(5.0).arc_to_angle(12.0, -0.6).line(20.0).build().unwrap()
    }

    #[test]
    fn height_bounds_are_never_below_the_surface_and_tight_on_lines() {
        // The flight's landing search trusts the clearance's sign, so the cell
        // bounds must be ≥ the height everywhere (or it could miss a landing):
        // cell edges and an ulp either side, outside the cells, random x; lines
        // and corners bounded within a cell's rise, curved pieces not bounded
        // (the exact clearance).
        let curved = bent();
        let table = OffsetProfile::behind_lip(tabletop(80.0), 0.9, 20f64.to_radians()).unwrap();
        let mixed = OffsetProfile::behind_lip(curved.clone(), 1.2, 15f64.to_radians()).unwrap();
        let gap = OffsetProfile::behind_lip(gap_landing(), 0.9, 20f64.to_radians()).unwrap();
        let up = OffsetProfile::behind_lip(step_up_landing(), 0.9, 20f64.to_radians()).unwrap();
        let mut rng = crate::test_support::Rng::new(11);
        for o in [&table, &mixed, &gap, &up] {
            let (a, b) = (o.x_start_m(), o.x_end_m());
            let mut xs: Vec<f64> = (0..=((b - a) / BOUND_CELL_M) as usize + 1)
                .map(|k| a + k as f64 * BOUND_CELL_M)
                .flat_map(|x| [x, x.next_up(), x.next_down()])
                .collect();
            xs.extend((0..5000).map(|_| a + (b - a) * (0.5 + 0.6 * rng.unit())));
            for x in xs {
                let (y, bound) = (o.height_m(x), o.height_bound_m(x));
                assert!(bound >= y, "x = {x}: bound {bound} < height {y}");
                // The clearance: of the exact sign, and exact at or below the snow.
                for dy in [-1.0, -1e-9, 0.0, 1e-9, 0.05, 3.0] {
                    let (c, exact) = (o.clearance_m(x, y + dy), y + dy - y);
                    assert!(c <= exact && (c > 0.0) == (exact > 0.0), "x = {x}, dy = {dy}: {c} vs {exact}");
                    if exact <= 0.0 {
                        assert_eq!(c, (y + dy) - o.height_m(x));
                    }
                }
            }
        }
        // The tabletop's landing (a 30° line): within a cell's rise of the height.
        for i in 0..2000 {
            let x = 10.0 + 70.0 * i as f64 / 2000.0;
            let gap = table.height_bound_m(x) - table.height_m(x);
            assert!((0.0..=BOUND_CELL_M * 30f64.to_radians().tan() + 1e-8).contains(&gap), "x = {x}: {gap}");
        }
        // On the arc of the curved snow, no closed form: the exact clearance.
        assert_eq!(mixed.clearance_m(8.0, 2.0), 2.0 - mixed.height_m(8.0));
        // No rider height: the snow itself, no bounds.
        let zero = OffsetProfile::new(&curved, 0.0).unwrap();
        assert!(zero.bounds.max_m.is_empty() && zero.clearance_m(3.0, 2.0) == 2.0 - curved.height_m(3.0));
    }

    #[test]
    fn a_straight_line_moves_by_h_along_its_normal() {
        let pitch = 30f64.to_radians();
        let line = PiecewiseBuilder::new(0.0, -1.0, -pitch).line(20.0).build().unwrap();
        let o = OffsetProfile::new(line, 0.9).unwrap();
        // A line offset along its normal is the same line raised by h / cos θ.
        for x in [2.0, 5.0, 11.0] {
            let want = -1.0 - pitch.tan() * x + 0.9 / pitch.cos();
            assert!((o.height_m(x) - want).abs() < 1e-10, "{x}: {} vs {want}", o.height_m(x));
            assert!((o.slope(x) + pitch.tan()).abs() < 1e-12);
            // The foot is h sin θ further uphill (the normal leans downhill).
            assert!((o.foot_x_m(x) - (x - 0.9 * pitch.sin())).abs() < 1e-10);
        }
    }

    #[test]
    fn convex_corners_are_the_kinks_and_the_arcs_round_them() {
        // The snow of a tabletop: one convex kink, the knuckle (the deck's start
        // is a concave step, not listed). Its mass-centre surface behind the lip:
        // the arcs round the lip and the knuckle, radius h; with h = 0 the kink.
        let snow = Tabletop { lip_height_m: 1.5, deck_m: 9.1, landing_pitch_rad: 0.5, landing_length_x_m: 30.0 };
        let snow = snow.profile().unwrap();
        let kink = ConvexCorner { x_m: 9.1, y_m: -1.5, radius_m: 0.0 };
        let near = |a: &ConvexCorner, b: &ConvexCorner| {
            (a.x_m - b.x_m).abs() < 1e-9 && (a.y_m - b.y_m).abs() < 1e-9 && a.radius_m == b.radius_m
        };
        let corners = snow.convex_corners();
        assert!(corners.len() == 1 && near(&corners[0], &kink), "{corners:?}");
        let rider = OffsetProfile::behind_lip(&snow, 0.9, 0.3).unwrap();
        let arcs = rider.convex_corners();
        assert_eq!(arcs.len(), 2, "{arcs:?}");
        assert!(near(&arcs[0], &ConvexCorner { x_m: 0.0, y_m: 0.0, radius_m: 0.9 }));
        assert!(near(&arcs[1], &ConvexCorner { radius_m: 0.9, ..kink }));
        let bare = OffsetProfile::new(&snow, 0.0).unwrap();
        assert!(bare.convex_corners().len() == 1 && near(&bare.convex_corners()[0], &kink));
    }

    #[test]
    fn it_may_bend_down_only_round_its_arcs_and_down_the_lip_face() {
        // A tabletop's mass-centre surface behind a 20° lip: straight but for
        // the lip's arc (from where the mass centre leaves to x = h, where it
        // drops to the deck, which starts at the lip's x but lies below the
        // lip: the arc decides there) and the knuckle's arc (from 9.1 to
        // 9.1 + h sin 30°, the arc alone). Steepest elsewhere: the 30° landing.
        let snow = Tabletop {
            lip_height_m: 1.5,
            deck_m: 9.1,
            landing_pitch_rad: 30f64.to_radians(),
            landing_length_x_m: 30.0,
        };
        let h = 0.9;
        let rider = OffsetProfile::behind_lip(snow.profile().unwrap(), h, 20f64.to_radians()).unwrap();
        let b = rider.bends();
        assert_eq!(b.down.len(), 2, "{b:?}");
        let (lip, knuckle) = (b.down[0], b.down[1]);
        let leave = -h * 20f64.to_radians().sin();
        assert!((lip.lo_m - leave).abs() < 2e-6 && (lip.hi_m - h).abs() < 2e-6, "{lip:?}");
        assert_eq!(lip.arc, Some(ConvexCorner { x_m: 0.0, y_m: 0.0, radius_m: h }));
        assert!((knuckle.lo_m - 9.1).abs() < 2e-6 && (knuckle.hi_m - (9.1 + 0.5 * h)).abs() < 2e-6, "{knuckle:?}");
        assert_eq!(knuckle.arc, Some(ConvexCorner { x_m: 9.1, y_m: -1.5, radius_m: h }));
        assert!((b.max_abs_slope - 30f64.to_radians().tan()).abs() < 1e-12, "{}", b.max_abs_slope);
        // Between and beyond them the surface is convex: its slope never drops.
        for (a, z) in [(lip.hi_m, knuckle.lo_m), (knuckle.hi_m, 45.0)] {
            let mut last = f64::NEG_INFINITY;
            for i in 0..=1000 {
                let x = a + (z - a) * i as f64 / 1000.0;
                let s = rider.slope(x);
                assert!(s >= last - 1e-12, "x {x}");
                last = s;
            }
        }
        // A landing that starts under the lip's arc but above the lip (a step
        // up): the arc no longer decides there.
        let up = PiecewiseBuilder::new(0.0, 0.3, 0.0).line(9.1).build().unwrap();
        let up = OffsetProfile::behind_lip(up, h, 20f64.to_radians()).unwrap();
        assert!(up.bends().down[0].lo_m < 0.0 && up.bends().down[0].arc.is_none(), "{:?}", up.bends());
        // Without a rider height the snow's own knowledge holds (none here);
        // overlapping ranges merge and lose their arc.
        assert_eq!(OffsetProfile::new(snow.profile().unwrap(), 0.0).unwrap().bends().into_owned(), Bends::unknown());
        let arc = Some(ConvexCorner { x_m: 1.0, y_m: 0.0, radius_m: 0.5 });
        let merged = Bends::new(
            vec![
                BendRange { lo_m: 3.0, hi_m: 4.0, arc: None },
                BendRange { lo_m: 0.5, hi_m: 1.5, arc },
                BendRange { lo_m: 1.4, hi_m: 2.0, arc },
            ],
            0.1,
        );
        assert_eq!(
            merged.down,
            [BendRange { lo_m: 0.5, hi_m: 2.0, arc: None }, BendRange { lo_m: 3.0, hi_m: 4.0, arc: None }]
        );
    }

    #[test]
    fn a_convex_knuckle_is_an_arc_round_the_corner_and_h_zero_is_the_snow() {
        let snow = tabletop(40.0);
        let h = 0.9;
        let o = OffsetProfile::new(&snow, h).unwrap();
        // Over the deck: h above it; over the corner: distance h from the knuckle.
        assert!((o.height_m(4.0) - (-1.5 + h)).abs() < 1e-12);
        for x in [9.1 + 1e-6, 9.2, 9.3, 9.1 + 0.5 * h - 1e-6] {
            let y = o.height_m(x);
            let d = (x - 9.1).hypot(y + 1.5);
            assert!((d - h).abs() < 1e-9, "{x}: distance {d}");
            assert_eq!(o.foot_x_m(x), 9.1);
        }
        // Continuous at the ends of the arc (no step for a flight to hit).
        for x in [9.1, 9.1 + h * 0.5] {
            assert!((o.height_m(x - 1e-9) - o.height_m(x + 1e-9)).abs() < 1e-6);
        }
        // Every point of the offset surface is at least h from the snow.
        for i in 0..400 {
            let x = 0.5 + 0.1 * i as f64;
            let y = o.height_m(x);
            let nearest = (0..=40_000)
                .map(|j| {
                    let xs = j as f64 * 0.001;
                    (x - xs).hypot(y - snow.height_m(xs))
                })
                .fold(f64::INFINITY, f64::min);
            assert!(nearest > h - 2e-3, "x = {x}: nearest snow {nearest} m");
        }
        let zero = OffsetProfile::new(&snow, 0.0).unwrap();
        for x in [1.0, 9.1, 20.0] {
            assert_eq!(zero.eval(x), snow.eval(x));
        }
        assert!(OffsetProfile::new(&snow, -0.1).is_err());
        assert!(OffsetProfile::new(&snow, f64::NAN).is_err());
    }

    #[test]
    fn behind_the_lip_the_mass_centre_leaves_from_the_ramp_offset() {
        let (h, tt) = (0.9, 20f64.to_radians());
        let o = OffsetProfile::behind_lip(tabletop(40.0), h, tt).unwrap();
        let (x0, y0) = mass_centre_at_lip_m(h, tt);
        // The mass centre leaves exactly on the offset surface …
        assert!((o.height_m(x0) - y0).abs() < 1e-12 && o.x_start_m() == x0);
        // … which is the ramp raised by h before it and the arc round the lip after it.
        assert!((o.height_m(x0 - 1.0) - (y0 - tt.tan())).abs() < 1e-12);
        for x in [0.0, 0.3, 0.8] {
            assert!((o.height_m(x).hypot(x) - h).abs() < 1e-12);
        }
        // Past the vertical face the deck, h above it.
        assert!((o.height_m(1.0) - (-1.5 + h)).abs() < 1e-12);
    }

    /// Checks that `o` is, from x = cx − h to `xb`, the arc of radius h round
    /// the landing's first point (cx, cy), foot at that point; below it the
    /// gap's face, offset by h, back to the lip's arc (x = h), foot the mass
    /// centre's x; continuous at the arc's ends.
    fn starts_at_its_edge(o: &OffsetProfile<&crate::surfaces::Piecewise>, (cx, cy): (f64, f64), xb: f64) {
        let h = o.rider_height_m();
        let xa = cx - h;
        for i in 1..100 {
            let x = xa + (xb - xa) * i as f64 / 100.0;
            let (p, foot) = o.eval_with_foot(x);
            let r = (h * h - (x - cx) * (x - cx)).sqrt();
            assert!((p.y_m - (cy + r)).abs() < 1e-12, "x = {x}: {} vs {}", p.y_m, cy + r);
            assert!((p.slope + (x - cx) / r).abs() < 1e-9 && foot == cx, "x = {x}: {p:?}, foot {foot}");
        }
        assert!((o.height_m(xa) - cy).abs() < 1e-9 && (o.height_m(xa.next_down()) - cy).abs() < 1e-9);
        assert!((o.height_m(xb.next_down()) - o.height_m(xb.next_up())).abs() < 1e-9);
        for x in [h + 1e-3, 0.5 * (h + xa), xa - 1e-3] {
            let (p, foot) = o.eval_with_foot(x);
            assert!(p.y_m == cy - FACE_SLOPE * (xa - x) && p.slope == FACE_SLOPE && foot == x, "x = {x}: {p:?}");
        }
    }

    #[test]
    fn a_gap_landing_starts_at_the_arc_round_its_edge_over_its_face() {
        // Behind a 20° lip, h = 0.9: the lip's arc ends at x = h over the lip's
        // face; the gap's face rises to the edge's height at x = 8 − h; the arc
        // of radius h round the edge (8, −1) runs from there to 8 + h sin 30°,
        // where the foot leaves the edge; then the landing's parallel line,
        // the same to the bit as the line's offset alone.
        let (h, tt, pitch) = (0.9, 20f64.to_radians(), 30f64.to_radians());
        let snow = gap_landing();
        let o = OffsetProfile::behind_lip(&snow, h, tt).unwrap();
        let xb = 8.0 + h * pitch.sin();
        starts_at_its_edge(&o, (8.0, -1.0), xb);
        assert!((o.height_m(xb) - (-1.0 + h * pitch.cos())).abs() < 1e-12);
        let alone = OffsetProfile::new(&snow, h).unwrap();
        for x in [xb.next_up(), 9.0, 15.0, 30.0] {
            assert_eq!(o.eval_with_foot(x), alone.eval_with_foot(x), "x = {x}");
        }
        // The lip's and the edge's arcs; one range of bends from where the mass
        // centre leaves to the end of the edge's arc (the face is steep);
        // elsewhere the 30° line.
        let arc = |x_m: f64, y_m: f64| ConvexCorner { x_m, y_m, radius_m: h };
        assert_eq!(o.convex_corners().into_owned(), [arc(0.0, 0.0), arc(8.0, -1.0)]);
        let b = o.bends();
        let leave = -h * tt.sin();
        assert!(
            b.down.len() == 1 && (b.down[0].lo_m - leave).abs() < 2e-6 && (b.down[0].hi_m - xb).abs() < 2e-6,
            "{b:?}"
        );
        assert!((b.max_abs_slope - pitch.tan()).abs() < 1e-12, "{b:?}");
    }

    #[test]
    fn a_step_up_starts_at_the_arc_round_its_edge_over_its_riser() {
        // The deck 1.5 m above the lip from 6 m past it: the arc round the edge
        // (6, 1.5) from 6 − h to 6 (the deck is level: the foot leaves the edge
        // right above it), then h above the deck, then the knuckle's arc.
        let h = 0.9;
        let snow = step_up_landing();
        let o = OffsetProfile::behind_lip(&snow, h, 20f64.to_radians()).unwrap();
        starts_at_its_edge(&o, (6.0, 1.5), 6.0);
        for x in [6.0, 7.0, 8.5] {
            assert_eq!(o.eval_with_foot(x), (SurfacePoint { y_m: 1.5 + h, slope: 0.0, curvature_per_m: 0.0 }, x));
        }
        let arcs: Vec<f64> = o.convex_corners().iter().map(|c| c.x_m).collect();
        assert_eq!(arcs, [0.0, 6.0, 9.0]);
    }

    #[test]
    fn short_of_a_gap_is_the_face_the_lip_and_the_front_of_the_edge() {
        // The gap (edge (8, −1), 30° down) and the step-up (edge (6, 1.5),
        // level), h = 0.9 and 0: a contact is short while the foot is before
        // the edge (the face, the lip), or at the edge with the mass centre
        // before it (the arc's front, whose normal points back); at or past
        // the edge it is a landing. Tabletops have no gap.
        let tt = 20f64.to_radians();
        for (snow, edge) in [(gap_landing(), 8.0), (step_up_landing(), 6.0)] {
            let o = OffsetProfile::behind_lip(&snow, 0.9, tt).unwrap();
            assert_eq!(o.gap_edge_m(), Some((edge, snow.height_m(edge))));
            let short = |x: f64| {
                let (_, foot) = o.eval_with_foot(x);
                o.short_of_gap(x, foot).is_some()
            };
            for x in [0.0, 0.5, 3.0, edge - 0.9, edge - 0.5, edge - 1e-9] {
                assert!(short(x), "x = {x}");
            }
            for x in [edge, edge + 0.2, edge + 1.0, 20.0] {
                assert!(!short(x), "x = {x}");
            }
            let bare = OffsetProfile::behind_lip(&snow, 0.0, tt).unwrap();
            assert!(bare.short_of_gap(edge - 1e-9, edge - 1e-9).is_some() && bare.short_of_gap(edge, edge).is_none());
        }
        let table = OffsetProfile::behind_lip(tabletop(40.0), 0.9, tt).unwrap();
        assert_eq!(table.gap_edge_m(), None);
        assert!(table.short_of_gap(-0.2, 0.0).is_none());
    }

    #[test]
    fn a_landing_that_starts_within_survey_error_of_the_lip_has_no_gap() {
        // A 30° landing whose first point is 1 cm past the lip and 5 mm above
        // it (inside GAP_MIN_M): no edge over a gap, whose arc would hold the
        // mass centre's start (0.898 m from it) and put every flight inside
        // the snow; 5 cm past it, a gap.
        let (h, tt) = (0.9, 20f64.to_radians());
        let near = PiecewiseBuilder::new(0.01, 0.005, -30f64.to_radians()).line(20.0).build().unwrap();
        let o = OffsetProfile::behind_lip(&near, h, tt).unwrap();
        assert_eq!(o.gap_edge_m(), None);
        let (x0, y0) = mass_centre_at_lip_m(h, tt);
        assert!(((x0 - 0.01).hypot(y0 - 0.005) - h) < 0.0, "the edge's circle holds the start");
        assert!(o.height_m(x0) <= y0 + 1e-12, "{} vs {y0}", o.height_m(x0));
        let far = PiecewiseBuilder::new(0.05, -0.2, -30f64.to_radians()).line(20.0).build().unwrap();
        assert_eq!(OffsetProfile::behind_lip(&far, h, tt).unwrap().gap_edge_m(), Some((0.05, -0.2)));
    }

    #[test]
    fn without_rider_height_a_gap_is_the_face_under_the_landing_edge() {
        // The snow itself from the landing's first point on; before it the face
        // (the lip above it, so the flight starts); the edge a kink; no bends
        // known. A landing that starts at the lip's x (a tabletop) is the snow.
        let tt = 20f64.to_radians();
        let snow = gap_landing();
        let o = OffsetProfile::behind_lip(&snow, 0.0, tt).unwrap();
        for x in [8.0, 8.5, 20.0] {
            assert_eq!(o.eval_with_foot(x), (snow.eval(x), x));
            assert_eq!(o.height_m(x), snow.height_m(x));
        }
        for x in [-1.0, 0.0, 4.0, 8.0 - 1e-3, 8f64.next_down()] {
            assert_eq!(o.eval_with_foot(x), (face(x, 8.0, -1.0), x));
            assert_eq!(o.height_m(x), face(x, 8.0, -1.0).y_m);
        }
        assert!(o.height_m(0.0) < -1.0);
        assert_eq!(o.convex_corners().into_owned(), [ConvexCorner { x_m: 8.0, y_m: -1.0, radius_m: 0.0 }]);
        assert_eq!(o.bends().into_owned(), Bends::unknown());
        let table = tabletop(40.0);
        let bare = OffsetProfile::behind_lip(&table, 0.0, tt).unwrap();
        for x in [-0.5, 0.0, 0.5, 9.1, 20.0] {
            assert_eq!(bare.eval_with_foot(x), (table.eval(x), x));
        }
    }

    #[test]
    fn on_a_circle_the_offset_is_the_concentric_circle() {
        // A concave arc of radius 20: the mass centre rides on radius 20 − h.
        let arc = PiecewiseBuilder::new(0.0, 0.0, -0.5).arc_to_angle(20.0, 0.3).build().unwrap();
        let o = OffsetProfile::new(&arc, 0.9).unwrap();
        let (x0, y0) = (0.0, 0.0);
        // Centre of the arc: from the start, along the inward normal.
        let (cx, cy) = (x0 - 20.0 * (-0.5f64).sin(), y0 + 20.0 * (-0.5f64).cos());
        for x in [2.0, 6.0, 10.0] {
            let y = o.height_m(x);
            assert!(((x - cx).hypot(y - cy) - 19.1).abs() < 1e-9);
            assert!((o.curvature_per_m(x) - 1.0 / 19.1).abs() < 1e-9);
        }
    }

    /// A surface that hides its straight pieces (only `eval`): the offset
    /// then searches every foot point by Newton.
    #[derive(Debug)]
    struct Opaque<P>(P);

    impl<P: Profile> Profile for Opaque<P> {
        fn x_start_m(&self) -> f64 {
            self.0.x_start_m()
        }
        fn x_end_m(&self) -> f64 {
            self.0.x_end_m()
        }
        fn eval(&self, x_m: f64) -> SurfacePoint {
            self.0.eval(x_m)
        }
        fn breakpoints_m(&self) -> Vec<f64> {
            self.0.breakpoints_m()
        }
    }

    #[test]
    fn straight_pieces_in_closed_form_are_the_newton_feet() {
        // A tabletop (lines and a knuckle) behind a lip, and a landing with a
        // curved piece between lines: the closed-form feet on the straight
        // pieces give the Newton search's surface, foot and slope to rounding.
        for snow in [tabletop(40.0), bent()] {
            let (h, tt) = (0.9, 20f64.to_radians());
            let fast = OffsetProfile::behind_lip(&snow, h, tt).unwrap();
            let slow = OffsetProfile::behind_lip(Opaque(&snow), h, tt).unwrap();
            assert!(fast.pieces.iter().any(|p| matches!(p, Piece::Parallel { line: Some(_), .. })));
            assert!(slow
                .pieces
                .iter()
                .all(|p| matches!(p, Piece::Parallel { line: None, .. } | Piece::Corner { .. } | Piece::Ramp { .. })));
            for i in 0..=900 {
                let x = -1.0 + 0.05 * i as f64;
                let (a, b) = (fast.eval(x), slow.eval(x));
                assert!((a.y_m - b.y_m).abs() < 1e-12, "x = {x}: {a:?} vs {b:?}");
                assert!((a.slope - b.slope).abs() < 1e-12 && (a.curvature_per_m - b.curvature_per_m).abs() < 1e-12);
                assert!((fast.foot_x_m(x) - slow.foot_x_m(x)).abs() < 1e-12, "x = {x}");
            }
        }
    }
}
