//! Helpers shared by the unit tests (compiled only for them).

/// xorshift64*: a tiny deterministic PRNG for survey noise and random cases
/// (the state is the tuple field; [`Rng::new`] mixes a seed into it).
pub(crate) struct Rng(pub(crate) u64);

impl Rng {
    /// A generator from `seed` (any value: it is mixed and made odd).
    pub(crate) fn new(seed: u64) -> Self {
        Self(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// Uniform in [−1, 1).
    pub(crate) fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let r = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (r >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// A gap jump's landing in the lip frame: a 30° line from 8 m past the lip,
/// 1 m below it (nothing surveyed between).
pub(crate) fn gap_landing() -> crate::surfaces::Piecewise {
    crate::surfaces::PiecewiseBuilder::new(8.0, -1.0, -30f64.to_radians()).line(30.0).build().unwrap()
}

/// A step-up's landing in the lip frame: from 6 m past the lip and 1.5 m
/// above it, a 3 m level deck, then 25° down.
pub(crate) fn step_up_landing() -> crate::surfaces::Piecewise {
    crate::surfaces::PiecewiseBuilder::new(6.0, 1.5, 0.0)
        .line(3.0)
        .kink_to_angle(-25f64.to_radians())
        .line(20.0)
        .build()
        .unwrap()
}

/// docs/modelling.md, which documents the numerical slack on each limit
/// (tests hold it to the constants).
pub(crate) fn modelling_doc() -> String {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/modelling.md");
    std::fs::read_to_string(p).expect("docs/modelling.md")
}
