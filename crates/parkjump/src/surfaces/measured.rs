//! Measured profiles (to be written).
