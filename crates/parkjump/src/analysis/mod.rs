pub mod landing;
pub mod tabletop;
