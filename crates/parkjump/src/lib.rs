#![doc = "parkjump: the physics of snow-park jumps."]
#![warn(missing_docs)]

/// Analyses built on flights: EFH along any landing ([`analysis::landing`]), the tabletop ([`analysis::tabletop`]).
pub mod analysis;
pub mod conditions;
pub mod error;
pub mod impact;
pub mod motion;
pub mod surfaces;

pub use conditions::{air_density_kg_m3, Conditions};
pub use error::{Error, Result};
