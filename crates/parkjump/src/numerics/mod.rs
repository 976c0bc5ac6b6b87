//! Generic numerics, with no physics in them: the ODE integrator ([`ode`]),
//! bracketing by scanning ([`bracket`]),
//! scalar roots and maximisation ([`root`]), shooting ([`shoot`]) and
//! quadrature.
//!
//! The equations of motion live in [`crate::motion`]; these are the tools
//! they and the design searches are solved with.

pub mod bracket;
pub mod ode;
pub(crate) mod quadrature;
pub mod root;
pub mod shoot;
