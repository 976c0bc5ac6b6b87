//! One module per subcommand.

pub mod analyze;
pub mod approach;
pub mod design;
pub mod efh_surface;
pub mod envelope;
pub mod fly;
pub mod inversion;
pub mod report;
pub mod reproduce;
pub mod serve;
pub mod sweep;
pub mod tabletop;
pub mod takeoff;
