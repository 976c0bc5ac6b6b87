//! Moving a rider: on the snow ([`slide`]) and in the air ([`flight`]).
//!
//! The equations of motion live here; the integrator and root finders are
//! generic numerics in [`crate::numerics`]. A run and its result are separate
//! things: a run validates its inputs, integrates, and returns a
//! typed result with samples and the event that ended it.

pub mod flight;
pub mod slide;
