//! Sec. V.A step 4, built: the landing in the lip frame — the short lip
//! face, the chosen constant-EFH member, its straight continuation, the
//! bucket and the run-out — and the whole ground-frame jump surface.

use super::member::{Choice, LipFrame, Tail};
use super::spec::{JumpSpec, Parent};
use super::X_TOL_M;
use crate::design::efh_surface::{constant_efh_surface, EfhSurface, EfhSurfaceSpec, EfhTarget};
use crate::error::{Error, Result};
use crate::numerics::ode::OdeOptions;
use crate::numerics::root::brent;
use crate::surfaces::{JoinedProfile, Line, PiecewiseBuilder, Profile};
use std::sync::Arc;

/// Run-out drawn past the bucket in the landing profile, m (for flights of
/// popped riders that overshoot).
const RUN_OUT_M: f64 = 60.0;
/// Half-width of the bracket, around the straight-slope answer, in which the
/// bucket's tangent point on a terrain is searched, m: a bucket is at most a
/// few metres long, so ±10 m holds it on any terrain a groomer can use.
const TERRAIN_BUCKET_SEARCH_HALF_WIDTH_M: f64 = 10.0;

/// The built landing, lip frame.
pub(crate) struct Landing {
    /// Lip face, member, straight, bucket, run-out.
    pub profile: JoinedProfile,
    /// The constant-EFH member.
    pub member: EfhSurface,
    /// The bucket (its start moved onto the terrain's tangent circle on a terrain).
    pub tail: Tail,
    /// Where the bucket rejoins the ground, m from the lip.
    pub bucket_end_x: f64,
}

/// Integrates the chosen member (Eq. 20, backward from its end) once.
fn integrate_member(spec: &JumpSpec, theta: f64, c: &Choice) -> Result<EfhSurface> {
    constant_efh_surface(
        &EfhSurfaceSpec {
            takeoff_angle_rad: theta,
            efh: EfhTarget::Constant(spec.efh_m),
            end_x_m: c.member_end.0,
            end_y_m: c.member_end.1,
            forward_to_x_m: None,
            gravity_m_s2: spec.rider.gravity_m_s2,
        },
        &OdeOptions::default(),
    )
}

/// Where the bucket starts, (x, y, angle at its end): on a straight slope the
/// fillet of the tail; on a terrain the circle of radius R tangent both to
/// the straight landing line and to the terrain itself (not to its tangent
/// line at the corner), found by bounded Brent around the straight-slope answer.
fn bucket_start(f: &LipFrame, c: &Choice, tail: &mut Tail) -> Result<(f64, f64, f64)> {
    let (qx, qy) = c.continuation_from;
    let slope = -c.pitch.tan();
    let p = match f.parent {
        Parent::Slope { .. } => return Ok((tail.start_x, qy + slope * (tail.start_x - qx), -tail.ground_pitch)),
        Parent::Terrain(p) => p,
    };
    let lip = f.lip;
    let a1 = -c.pitch;
    let n1 = (-a1.sin(), a1.cos());
    let ground = |x: f64| (x, p.height_m(x + lip.0) - lip.1, p.angle_rad(x + lip.0));
    let centre = |x: f64| {
        let (xe, ye, ae) = ground(x);
        (xe - tail.radius * ae.sin(), ye + tail.radius * ae.cos())
    };
    let gap = |x: f64| {
        let (cx, cy) = centre(x);
        (cx - qx) * n1.0 + (cy - qy) * n1.1 - tail.radius
    };
    let bx0 = tail.start_x + tail.radius * (a1 + tail.ground_pitch).abs().sin();
    let (lo, hi) = ((bx0 - TERRAIN_BUCKET_SEARCH_HALF_WIDTH_M).max(qx), bx0 + TERRAIN_BUCKET_SEARCH_HALF_WIDTH_M);
    let xe = brent(gap, lo, hi, gap(lo), gap(hi), X_TOL_M)
        .map_err(|_| Error::BucketCannotJoinTerrain { near_x_from_lip_m: bx0, radius_m: tail.radius })?;
    let (cx, cy) = centre(xe);
    let (sx, sy) = (cx - tail.radius * n1.0, cy - tail.radius * n1.1);
    tail.start_x = sx;
    Ok((sx, sy, ground(xe).2))
}

/// Builds the landing after the chosen member, lip frame.
pub(crate) fn build_landing(spec: &JumpSpec, f: &LipFrame, theta: f64, c: &Choice) -> Result<Landing> {
    let member = integrate_member(spec, theta, c)?;
    let lip = f.lip;
    let mut profile = JoinedProfile::new();
    let (ex, ey) = (member.edge_x_m(), member.edge_y_m());
    profile.push(0.0, ex, 0.0, 0.0, Arc::new(Line { x0: 0.0, x1: ex, y0: 0.0, slope: ey / ex }));
    profile.push(ex, c.member_end.0, 0.0, 0.0, Arc::new(member.clone()));
    let (qx, qy) = c.continuation_from;
    let mut tail = c.tail;
    let (start_x, start_y, end_angle) = bucket_start(f, c, &mut tail)?;
    profile.push(qx, start_x, 0.0, 0.0, Arc::new(Line { x0: qx, x1: start_x, y0: qy, slope: -c.pitch.tan() }));
    let arc = PiecewiseBuilder::new(start_x, start_y, -c.pitch).arc_to_angle(tail.radius, end_angle).build()?;
    let (bx, _) = arc.end_point_m();
    profile.push(start_x, bx, 0.0, 0.0, Arc::new(arc));
    let run_out: Arc<dyn Profile> = match &spec.parent {
        Parent::Slope { pitch_rad } => Arc::new(Line {
            x0: bx + lip.0,
            x1: bx + lip.0 + RUN_OUT_M,
            y0: spec.parent.y(bx + lip.0),
            slope: -pitch_rad.tan(),
        }),
        Parent::Terrain(p) => p.clone(),
    };
    profile.push(bx, bx + RUN_OUT_M, -lip.0, -lip.1, run_out);
    Ok(Landing { profile, member, tail, bucket_end_x: bx })
}
