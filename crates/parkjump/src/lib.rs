#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod analysis;
pub mod conditions;
pub mod conventions;
pub mod criteria;
pub mod design;
pub mod envelope;
pub mod error;
pub mod impact;
pub mod motion;
pub mod numerics;
pub mod paper;
pub mod ranges;
pub mod surfaces;
pub mod sweep;

pub use conditions::{air_density_kg_m3, Conditions};
pub use error::{Error, Result};
