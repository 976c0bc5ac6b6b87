//! Where a constant-EFH surface starts and ends and why: the extent both the
//! drag-free ([`crate::design::efh_surface`]) and the drag
//! ([`crate::design::drag_surface`]) surfaces report, with its accessors
//! written once.

use super::efh_surface::{EdgeReason, ForwardEnd};

/// The extent of a computed constant-EFH surface, lip frame, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceExtent {
    pub(crate) edge_x_m: f64,
    pub(crate) edge_y_m: f64,
    pub(crate) edge_reason: EdgeReason,
    pub(crate) end_x_m: f64,
    pub(crate) end_y_m: f64,
    pub(crate) forward_end: Option<ForwardEnd>,
}

impl SurfaceExtent {
    /// x where the backward integration stopped (the start of the surface), m.
    pub fn edge_x_m(&self) -> f64 {
        self.edge_x_m
    }
    /// y there, m (close to −h at the singular point).
    pub fn edge_y_m(&self) -> f64 {
        self.edge_y_m
    }
    /// Why the backward integration stopped there.
    pub fn edge_reason(&self) -> EdgeReason {
        self.edge_reason
    }
    /// Last x of the surface, m: x_F, or where the forward continuation ended.
    pub fn end_x_m(&self) -> f64 {
        self.end_x_m
    }
    /// y at [`Self::end_x_m`], m.
    pub fn end_y_m(&self) -> f64 {
        self.end_y_m
    }
    /// How the forward continuation ended (`None` if none was asked for).
    pub fn forward_end(&self) -> Option<ForwardEnd> {
        self.forward_end
    }
    /// Whether `x_m` lies on the surface (edge to end).
    pub fn contains(&self, x_m: f64) -> bool {
        (self.edge_x_m..=self.end_x_m).contains(&x_m)
    }
}
