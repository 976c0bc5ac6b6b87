//! Designing jump components from a safety target: constant-EFH landing
//! surfaces (Sec. V, Eq. 20) in [`efh_surface`].

pub mod efh_surface;

pub use efh_surface::{
    constant_efh_surface, efh_drag_free_m, efh_surface_family, takeoff_speed_to_reach_m_s, EdgeReason, EfhSurface,
    EfhSurfaceSpec, EfhTarget, ForwardEnd,
};
pub mod compare;
pub mod drag_surface;
pub mod jump;

pub use drag_surface::{
    constant_efh_surface_with_drag, takeoff_through_with_drag, DragEfhSurface, DragEfhSurfaceSpec, DragSurfaceOptions,
    PassThrough,
};
