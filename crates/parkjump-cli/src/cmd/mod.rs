//! One module per subcommand.

pub mod approach;
pub mod fly;
pub mod reproduce;
pub mod takeoff;
