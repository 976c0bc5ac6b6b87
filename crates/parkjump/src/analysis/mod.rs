//! Design studies built on the motion models: approach coupling (Sec. III.B) and inversion hazard (Sec. IV).

pub mod approach;
pub mod inversion;
