//! Analyses built on the motion models: the EFH along any landing ([`landing`]),
//! the knuckle of a measured landing ([`landmarks`]), the tabletop ([`tabletop`], Sec. III.A), the approach–speed–landing coupling
//! ([`approach`], Sec. III.B) and the inversion hazard of a curved takeoff
//! ([`inversion`], Sec. IV).

pub mod approach;
pub mod inversion;
pub mod landing;
pub mod landmarks;
pub mod tabletop;
