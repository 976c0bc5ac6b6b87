//! The paper as data: every number McNeil, Hubbard & Swedberg state in
//! *Designing tomorrow's snow park jump* that parkjump checks, with how the
//! model computes it, the tolerance it is held to and the verdict expected
//! of it (agrees, or disagrees and why).
//!
//! * [`claims()`] lists them, in paper order, as typed [`Claim`] records;
//! * [`Evaluator::evaluate`] computes a claim's model value through the
//!   library (nothing here is physics of its own) and [`Claim::judge`]
//!   decides whether it agrees;
//! * [`setups`] holds the paper's configurations (the Sec. V.A jump, the
//!   Figs. 3–4 tabletops, the Sec. IV takeoff…), so that whoever draws the
//!   figures uses the same ones.
//!
//! A test below pins every claim's verdict: a change in a model number, a
//! paper number or a tolerance that flips one shows. The CLI's
//! `parkjump reproduce` only renders these records (CSV, SVG, REPORT.md).
//!
//! Several printed numbers do not follow from the paper's own equations
//! (see [`crate::conventions`]); those claims are expected to disagree, and
//! their [`Expected::Disagrees`] says why.
//!
//! # Example
//! ```
//! use parkjump::paper::{claims, Evaluator};
//! let mut ev = Evaluator::new();
//! let table_ii = claims().into_iter().find(|c| c.item == "Table II").unwrap();
//! let model = ev.evaluate(&table_ii.quantity)?;
//! assert!(table_ii.judge(&model) && table_ii.expected.agrees());
//! # Ok::<(), parkjump::Error>(())
//! ```

mod claims;
mod evaluate;
pub mod setups;

pub use claims::claims;
pub use evaluate::{Evaluator, Fig11, Fig9};

/// One checked statement of the paper.
#[derive(Debug, Clone, PartialEq)]
pub struct Claim {
    /// Where the paper makes it: "Table II", "Fig. 4(b)", "Sec. IV"…
    pub item: &'static str,
    /// What the paper says, in words ("height of takeoff, θT = 10°, R = 15 m").
    pub statement: String,
    /// The paper's value, as printed.
    pub paper: PaperValue,
    /// The model quantity compared with it, with its parameters (how it is computed).
    pub quantity: Quantity,
    /// How close the model must come, and why that close.
    pub tolerance: Tolerance,
    /// The verdict this model is expected to reach, and why where it disagrees.
    pub expected: Expected,
}

/// A number or statement as the paper prints it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PaperValue {
    /// A number in `unit` ("m", "m/s", "°", "kg/m³"…).
    Number {
        /// The value as printed.
        value: f64,
        /// Its unit, as displayed.
        unit: &'static str,
    },
    /// A qualitative statement ("nearly cancels", "marginal", "true").
    Words(&'static str),
}

/// How a model value is held against the paper's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tolerance {
    /// |model − paper| ≤ `abs` (in the paper value's unit).
    Within {
        /// The largest difference that still agrees.
        abs: f64,
        /// Why that tolerance (figure-reading precision, printed digits…);
        /// empty when it is simply the printed precision.
        why: &'static str,
    },
    /// The model value (a [`ModelValue::Number`]) is below `limit`: how a
    /// qualitative statement is made testable.
    Below {
        /// The exclusive upper bound.
        limit: f64,
        /// What the bound means.
        why: &'static str,
    },
    /// The model value is a [`ModelValue::Flag`] that must hold.
    Holds,
}

/// The verdict a claim is expected to reach.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Expected {
    /// The model agrees within the tolerance.
    Agrees,
    /// The model disagrees; `why` is the explanation (typically: the printed
    /// number does not follow from the paper's own equation, or it is a
    /// figure reading inconsistent with another of the paper's statements).
    Disagrees {
        /// The explanation, for a reader of the report.
        why: &'static str,
    },
}

impl Expected {
    /// Whether the model is expected to agree.
    pub fn agrees(&self) -> bool {
        matches!(self, Self::Agrees)
    }
}

/// A model value computed for a claim.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelResult {
    /// The value.
    pub value: ModelValue,
    /// A fuller account when one number does not say it all (the
    /// ranges being compared, where a maximum lies); shown instead of the
    /// bare number.
    pub detail: Option<String>,
}

/// A model value: a number (in the claim's paper unit) or a statement's truth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModelValue {
    /// A number, in the unit of the claim's [`PaperValue`] (NaN when the
    /// model has no such value, e.g. a crossing that never happens: then
    /// the claim disagrees).
    Number(f64),
    /// Whether a statement holds.
    Flag(bool),
}

impl Claim {
    /// Whether `model` agrees with the paper under this claim's tolerance.
    /// A NaN model value never agrees.
    pub fn judge(&self, model: &ModelResult) -> bool {
        match (self.tolerance, model.value) {
            (Tolerance::Within { abs, .. }, ModelValue::Number(m)) => match self.paper {
                PaperValue::Number { value, .. } => (value - m).abs() <= abs,
                PaperValue::Words(_) => false,
            },
            (Tolerance::Below { limit, .. }, ModelValue::Number(m)) => m < limit,
            (Tolerance::Holds, ModelValue::Flag(b)) => b,
            _ => false,
        }
    }

    /// The paper value's unit ("" for a statement).
    pub fn unit(&self) -> &'static str {
        match self.paper {
            PaperValue::Number { unit, .. } => unit,
            PaperValue::Words(_) => "",
        }
    }
}

/// One of the paper's tabletops (Figs. 3–4): drag-free, landing to x = 30 m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TabletopCase {
    /// Lip height above the deck H, m.
    pub lip_height_m: f64,
    /// Deck length D, m.
    pub deck_m: f64,
    /// Landing pitch θ_L, rad (positive descending).
    pub landing_pitch_rad: f64,
    /// Takeoff angle θ_T, rad (positive rising).
    pub takeoff_angle_rad: f64,
}

/// Which end of the paper's friction range (μ = 0.04 or 0.12).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrictionEnd {
    /// μ = 0.04, waxed skis on fast snow.
    Low,
    /// μ = 0.12, slow snow.
    High,
}

/// Smallest or largest over a range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Extreme {
    /// The smallest value.
    Min,
    /// The largest value.
    Max,
}

/// What the model computes for a claim, with its parameters: each variant
/// says how in its doc. Conditions not named are the paper's Sec. III.B
/// rider ([`crate::Conditions::default`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Quantity {
    /// Eq. 3: air density, kg/m³.
    AirDensity {
        /// Altitude, m.
        altitude_m: f64,
        /// Air temperature, °C.
        temperature_c: f64,
    },
    /// Eq. 6: terminal speed on a straight slope, m/s.
    TerminalSpeed {
        /// Slope pitch, rad.
        pitch_rad: f64,
        /// Friction coefficient μ.
        friction: f64,
        /// Air density, kg/m³.
        air_density_kg_m3: f64,
    },
    /// `fraction` of Eq. 6's terminal speed, m/s.
    TerminalSpeedFraction {
        /// Slope pitch, rad.
        pitch_rad: f64,
        /// Friction coefficient μ.
        friction: f64,
        /// Fraction of the terminal speed.
        fraction: f64,
    },
    /// Distance along a straight slope from rest to `fraction` of the
    /// terminal speed, m: from the closed form v² = (a/η)(1 − e^{−2ηs}).
    DistanceToTerminalFraction {
        /// Slope pitch, rad.
        pitch_rad: f64,
        /// Friction coefficient μ.
        friction: f64,
        /// Fraction of the terminal speed.
        fraction: f64,
    },
    /// The same distance from the numerical slide (Eq. 1), read at
    /// `resolution_m` along the slope, m.
    SlideDistanceToTerminalFraction {
        /// Slope pitch, rad.
        pitch_rad: f64,
        /// Friction coefficient μ.
        friction: f64,
        /// Fraction of the terminal speed.
        fraction: f64,
        /// Sampling step along the slope, m.
        resolution_m: f64,
    },
    /// Drag-free tabletop (Eq. 16): where the EFH first exceeds 1.5 m after
    /// the knuckle, x from the lip, m.
    TabletopSoftLandingEnd(TabletopCase),
    /// Drag-free tabletop (Eq. 16): length of the soft-landing region after
    /// the knuckle, m.
    TabletopSoftLandingLength(TabletopCase),
    /// Eq. 16's deck branch at the knuckle (x → D⁻), m of EFH.
    TabletopKnuckleEfhDeck(TabletopCase),
    /// Eq. 16 just after the knuckle (x = D⁺), m of EFH.
    TabletopKnuckleEfhLanding(TabletopCase),
    /// Approach study of Figs. 5–6 ([`setups::approach_study_spec`]):
    /// shortest approach whose landing reaches the knuckle, m.
    ApproachToClearKnuckle(FrictionEnd),
    /// Approach study: landing distance from the lip after an approach of
    /// `approach_length_m`, m.
    LandingDistanceAfterApproach {
        /// Which end of the friction range.
        friction: FrictionEnd,
        /// Approach length along the slope, m (a grid value of the study).
        approach_length_m: f64,
    },
    /// Approach study at μ = 0.04 with a transition of `radius_m`: the
    /// approach length at which the peak v²/R reaches 2 g, m.
    ApproachAtRadialLimit {
        /// Transition radius, m (15 or 20).
        radius_m: f64,
    },
    /// Approach study: no single approach length keeps the EFH ≤ 1.5 m at
    /// both friction extremes (a flag).
    ApproachDilemma,
    /// Sec. IV ([`setups::sec4_inversion_spec`]): rotation in the air φ
    /// (Eq. 18), °.
    InversionRotation,
    /// Sec. IV: total backward angle to the landing normal Φ (Eq. 19), °.
    InversionTotalBackwardAngle,
    /// Sec. IV: the USTPC minimum straight takeoff (0.3 s at the takeoff speed), m.
    InversionMinimumStraightTakeoff,
    /// Table II: height of the standard takeoff above the parent slope, m.
    LipHeight {
        /// Takeoff angle θ_T, rad.
        takeoff_angle_rad: f64,
        /// Transition radius R, m.
        radius_m: f64,
    },
    /// Eq. 13 inverted: the drag-free takeoff speed of the path through
    /// (x, y) from the lip, m/s.
    TakeoffSpeedThrough {
        /// x from the lip, m.
        x_m: f64,
        /// y from the lip, m (negative below).
        y_m: f64,
        /// Takeoff angle θ_T, rad.
        takeoff_angle_rad: f64,
    },
    /// Fig. 9 ([`setups::fig9_surface_spec`], 17 m/s): how much of the range
    /// a +1.2 m/s pop adds drag takes back, as |x(pop, drag) − x(no pop,
    /// no drag)| / |x(pop, no drag) − x(no pop, no drag)| (0 = cancels fully).
    PopDragRangeResidual,
    /// Sec. V: largest height difference between the constant-EFH surface
    /// with drag and Eq. 20's over the Fig. 9 landing, m.
    DragSurfaceDifference,
    /// Fig. 9: the smallest or largest drag-free EFH over the no-pop takeoff
    /// speeds of [`setups::fig9_pop_sweep`] with pop `pop_m_s`, m.
    PopEfh {
        /// Pop speed, m/s.
        pop_m_s: f64,
        /// Smallest or largest over the speeds.
        extreme: Extreme,
    },
    /// Fig. 10: design speed of the Sec. V.A jump ([`setups::sec5_jump_spec`]), m/s.
    DesignSpeed {
        /// Takeoff angle θ_T, rad.
        takeoff_angle_rad: f64,
    },
    /// Fig. 11 ([`setups::fig11_jump_spec`]): pitch of the tabletop landing
    /// that meets the parent slope at the design path, °.
    Fig11TabletopLandingPitch,
    /// Fig. 11: where the design path meets the parent slope, x from the lip, m.
    Fig11LandingEnd,
    /// Fig. 11: end of the tabletop's first stretch under the 1.5 m
    /// criterion, x from the lip, m.
    Fig11TabletopSoftUntil,
    /// Fig. 11: Eq. 16 on the tabletop's landing line (extended) at `x_m`, m of EFH.
    Fig11TabletopEfhAt {
        /// x from the lip, m.
        x_m: f64,
    },
    /// Fig. 11: where the constant-EFH landing reaches the 30° limit, x from the lip, m.
    Fig11EfhSurfaceEnd,
    /// Fig. 11: snow per metre of width of the tabletop's landing (lip to
    /// the parent slope; the shared transition and takeoff excluded), m².
    Fig11TabletopLandingSnow,
    /// Fig. 11: snow per metre of width of the constant-EFH landing (lip to
    /// the end of the bucket; the shared transition and takeoff excluded), m².
    Fig11ConstantLandingSnow,
    /// Fig. 11: the largest EFH with the Sec. III.B drag on the constant-EFH
    /// landing up to the design landing, m.
    Fig11MaxEfhWithDrag,
}

/// The paper's number for the one claim of `quantity` (optionally only
/// those of `item`): how the library's own tests elsewhere take a paper
/// number, instead of a private copy.
///
/// # Panics
/// When no claim or more than one matches, or the claim is not numeric.
#[cfg(test)]
pub(crate) fn paper_number_in(item: Option<&str>, quantity: &Quantity) -> f64 {
    let found: Vec<Claim> =
        claims().into_iter().filter(|c| c.quantity == *quantity && item.is_none_or(|i| c.item == i)).collect();
    match found.as_slice() {
        [Claim { paper: PaperValue::Number { value, .. }, .. }] => *value,
        other => panic!("{item:?} {quantity:?}: expected one numeric claim, found {other:?}"),
    }
}

/// [`paper_number_in`] over every item.
#[cfg(test)]
pub(crate) fn paper_number(quantity: &Quantity) -> f64 {
    paper_number_in(None, quantity)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_claim_reaches_its_expected_verdict() {
        let mut ev = Evaluator::new();
        let all = claims();
        let mut wrong = Vec::new();
        for c in &all {
            let m = ev.evaluate(&c.quantity).unwrap_or_else(|e| panic!("{} {}: {e}", c.item, c.statement));
            if c.judge(&m) != c.expected.agrees() {
                wrong.push(format!(
                    "{} | {} | paper {:?} | model {:?} | expected {:?}",
                    c.item, c.statement, c.paper, m, c.expected
                ));
            }
        }
        assert!(wrong.is_empty(), "verdicts changed:\n{}", wrong.join("\n"));
        // The report's totals: 62 claims, 50 agreeing, 12 explained.
        assert_eq!(all.len(), 62);
        assert_eq!(all.iter().filter(|c| c.expected.agrees()).count(), 50);
    }

    #[test]
    fn claims_are_well_formed() {
        for c in claims() {
            let what = format!("{} {}", c.item, c.statement);
            match (c.paper, c.tolerance) {
                (PaperValue::Number { value, unit }, Tolerance::Within { abs, .. }) => {
                    assert!(value.is_finite() && abs > 0.0 && !unit.is_empty(), "{what}");
                }
                (PaperValue::Words(_), Tolerance::Below { limit, why }) => {
                    assert!(limit > 0.0 && !why.is_empty(), "{what}")
                }
                (PaperValue::Words(_), Tolerance::Holds) => {}
                other => panic!("{what}: paper value and tolerance do not fit: {other:?}"),
            }
            if let Expected::Disagrees { why } = c.expected {
                assert!(why.len() > 20, "{what}: a disagreement needs its explanation");
            }
        }
    }

    #[test]
    fn judging_is_strict_about_nan_and_kinds() {
        let c = Claim {
            item: "x",
            statement: "y".into(),
            paper: PaperValue::Number { value: 1.0, unit: "m" },
            quantity: Quantity::InversionRotation,
            tolerance: Tolerance::Within { abs: 0.1, why: "" },
            expected: Expected::Agrees,
        };
        let num = |v| ModelResult { value: ModelValue::Number(v), detail: None };
        assert!(c.judge(&num(1.05)));
        assert!(!c.judge(&num(1.2)));
        assert!(!c.judge(&num(f64::NAN)));
        assert!(!c.judge(&ModelResult { value: ModelValue::Flag(true), detail: None }));
    }
}
