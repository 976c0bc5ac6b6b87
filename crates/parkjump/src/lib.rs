#![doc = include_str!("../README.md")]
#![warn(missing_docs)]
// No function of the library over 80 lines (clippy.toml's threshold; clippy
// counts code lines, not blank lines or comments), so that each does one job
// (issue 9.2). Library code only: the unit tests' test build is exempt, where
// a long table of published numbers in one test is clearer than split parts.
#![cfg_attr(not(test), warn(clippy::too_many_lines))]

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
#[cfg(test)]
mod test_support;

pub use conditions::{air_density_kg_m3, Conditions};
pub use error::{Error, Result};
