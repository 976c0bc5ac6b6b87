//! Designing jump components from a safety target: constant-EFH landing
//! surfaces (Sec. V, Eq. 20) in [`efh_surface`].

pub mod efh_surface;
pub mod extent;

pub use efh_surface::{
    constant_efh_surface, efh_surface_family, EdgeReason, EfhSurface, EfhSurfaceSpec, EfhTarget, ForwardEnd,
};
pub mod compare;
pub mod drag_surface;
pub mod jump;
mod landing;
mod member;
pub mod snow;
pub mod spec;
pub mod stakes;
pub mod takeoff;

/// Farthest a landing search looks from the lip, m (no park jump is longer).
pub const MAX_LANDING_X_M: f64 = 300.0;
/// Scan step for line/path–ground intersections before Brent refines, m
/// (finer than any feature of a park-scale surface).
const SCAN_STEP_M: f64 = 0.5;
/// Root tolerance in x, m (far below any built precision; Brent gets there
/// in a few extra iterations).
const X_TOL_M: f64 = 1e-10;

pub use drag_surface::{
    constant_efh_surface_with_drag, takeoff_through_with_drag, DragEfhSurface, DragEfhSurfaceSpec, DragSurfaceOptions,
    PassThrough,
};
