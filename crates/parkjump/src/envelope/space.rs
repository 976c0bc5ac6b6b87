//! The parameter space of an envelope: every physical and rider parameter
//! of Sec. II.C as an [`Axis`] of values, and the criteria each case is held to.

use crate::conditions::Conditions;
use crate::error::{positive, within, Error, Result};
use crate::ranges::{MAX_ABS_LATERAL_M_S, MAX_ABS_POP_M_S};
use crate::surfaces::offset::MAX_RIDER_HEIGHT_M;
use crate::sweep::{Axis, ConditionAxes, MAX_CASES};
use serde::Serialize;

/// Default rider height: mass centre 0.9 m above the snow (an adult standing
/// on skis or a board, knees slightly bent).
pub const DEFAULT_RIDER_HEIGHT_M: f64 = 0.9;

/// One parameter of the space, named as in the JSON (`pop_m_s`, `friction`, …).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Parameter {
    /// Kinetic friction μ.
    Friction,
    /// Drag area C_dA, m².
    CdaM2,
    /// Air density ρ, kg/m³.
    AirDensityKgM3,
    /// Horizontal wind, m/s (positive downhill).
    WindMS,
    /// Lift-to-drag ratio.
    LiftDragRatio,
    /// Rider mass, kg.
    MassKg,
    /// Mass-centre height above the snow, m.
    RiderHeightM,
    /// Pop, m/s.
    PopMS,
    /// Sideways takeoff speed, m/s.
    LateralSpeedMS,
    /// Approach length (start point), m along the slope — or, for a jump
    /// without an approach, the no-pop takeoff speed (see [`Parameter::TakeoffSpeedMS`]).
    ApproachLengthM,
    /// No-pop takeoff speed at the lip, m/s (jumps given without an approach).
    TakeoffSpeedMS,
}

impl Parameter {
    /// Every parameter, in the order of [`Parameters`].
    pub const ALL: [Parameter; 11] = [
        Self::Friction,
        Self::CdaM2,
        Self::AirDensityKgM3,
        Self::WindMS,
        Self::LiftDragRatio,
        Self::MassKg,
        Self::RiderHeightM,
        Self::PopMS,
        Self::LateralSpeedMS,
        Self::ApproachLengthM,
        Self::TakeoffSpeedMS,
    ];
    /// The JSON name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Friction => "friction",
            Self::CdaM2 => "cda_m2",
            Self::AirDensityKgM3 => "air_density_kg_m3",
            Self::WindMS => "wind_m_s",
            Self::LiftDragRatio => "lift_drag_ratio",
            Self::MassKg => "mass_kg",
            Self::RiderHeightM => "rider_height_m",
            Self::PopMS => "pop_m_s",
            Self::LateralSpeedMS => "lateral_speed_m_s",
            Self::ApproachLengthM => "approach_length_m",
            Self::TakeoffSpeedMS => "takeoff_speed_m_s",
        }
    }
    /// The parameter as a reader names it, its SI unit symbol (`""` for a
    /// pure number) and the decimals its values are written with:
    /// `("pop", "m/s", 2)`, `("drag area C_dA", "m²", 3)`. The one place a
    /// figure takes a parameter's words from; see [`Parameter::label`] and
    /// [`Parameter::value_text`].
    pub fn quantity(self) -> (&'static str, &'static str, usize) {
        match self {
            Self::Friction => ("friction μ", "", 3),
            Self::CdaM2 => ("drag area C_dA", "m²", 3),
            Self::AirDensityKgM3 => ("air density ρ", "kg/m³", 2),
            Self::WindMS => ("downhill wind", "m/s", 1),
            Self::LiftDragRatio => ("lift-to-drag ratio", "", 2),
            Self::MassKg => ("rider mass", "kg", 0),
            Self::RiderHeightM => ("mass-centre height", "m", 2),
            Self::PopMS => ("pop", "m/s", 2),
            Self::LateralSpeedMS => ("sideways takeoff speed", "m/s", 2),
            Self::ApproachLengthM => ("approach length", "m", 1),
            Self::TakeoffSpeedMS => ("no-pop takeoff speed", "m/s", 2),
        }
    }
    /// An axis label: the quantity with its unit in parentheses,
    /// `"pop (m/s)"`, `"friction μ"` (no unit).
    pub fn label(self) -> String {
        match self.quantity() {
            (q, "", _) => q.to_string(),
            (q, u, _) => format!("{q} ({u})"),
        }
    }
    /// One value as text, the unit after the number: `"pop = 1.20 m/s"`,
    /// `"friction μ = 0.040"`.
    pub fn value_text(self, v: f64) -> String {
        let (q, u, d) = self.quantity();
        if u.is_empty() {
            format!("{q} = {v:.d$}")
        } else {
            format!("{q} = {v:.d$} {u}")
        }
    }
    /// The parameter with JSON name `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }
}

impl std::fmt::Display for Parameter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The values of one case.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Parameters {
    /// μ.
    pub friction: f64,
    /// C_dA, m².
    pub cda_m2: f64,
    /// ρ, kg/m³.
    pub air_density_kg_m3: f64,
    /// Horizontal wind, m/s.
    pub wind_m_s: f64,
    /// Lift-to-drag ratio.
    pub lift_drag_ratio: f64,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Mass-centre height, m.
    pub rider_height_m: f64,
    /// Pop, m/s.
    pub pop_m_s: f64,
    /// Sideways takeoff speed, m/s.
    pub lateral_speed_m_s: f64,
    /// Approach length the rider started from, m (`None`: no approach).
    pub approach_length_m: Option<f64>,
    /// No-pop takeoff speed at the lip, m/s (`None`: the rider never got there).
    pub takeoff_speed_m_s: Option<f64>,
}

/// Every parameter's values. Defaults ([`Space::paper`]): the paper's ranges.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Space {
    /// Friction, drag area, air density, wind, lift/drag and mass (the sweep's axes).
    pub conditions: ConditionAxes,
    /// Mass-centre height above the snow, m.
    pub rider_height_m: Axis,
    /// Pop speed v_p, m/s (Eq. 12).
    pub pop_m_s: Axis,
    /// Sideways takeoff speed, m/s (only |v| matters: the landing is symmetric).
    pub lateral_speed_m_s: Axis,
    /// Approach lengths (start points) along the slope, m; `None`: the jump's own start.
    pub approach_length_m: Option<Axis>,
}

impl Space {
    /// The paper's ranges (Table I, Sec. II): μ 0.04–0.12 (5 values),
    /// C_dA 0.279–0.836 m² (3), ρ 0.85–1.2 kg/m³ (2), lift/drag 0–0.1 (2),
    /// pop −2.6 to +1.2 m/s (5, McNeil's field range), mass 75 kg, no wind,
    /// rider height 0.9 m, sideways speed 0 and 1 m/s. The paper gives no
    /// field range for the sideways speed ("most riders land within a few
    /// meters of the center line"); 1 m/s is 7 % of a 15 m/s takeoff, well
    /// inside its width-to-length bound on the ratio.
    pub fn paper() -> Self {
        let base = Conditions::default();
        let mut conditions = ConditionAxes::fixed(base);
        conditions.friction = Axis { lo: 0.04, hi: 0.12, count: 5 };
        conditions.cda_m2 = Axis { lo: 0.279, hi: 0.836, count: 3 };
        conditions.air_density_kg_m3 = Axis { lo: 0.85, hi: 1.2, count: 2 };
        conditions.lift_drag_ratio = Axis { lo: 0.0, hi: 0.1, count: 2 };
        Self {
            conditions,
            rider_height_m: Axis::fixed(DEFAULT_RIDER_HEIGHT_M),
            pop_m_s: Axis { lo: -2.6, hi: 1.2, count: 5 },
            lateral_speed_m_s: Axis { lo: 0.0, hi: 1.0, count: 2 },
            approach_length_m: None,
        }
    }

    /// A single case: every axis fixed at `c`'s values, no pop, no sideways
    /// speed, the given rider height.
    pub fn single(c: Conditions, rider_height_m: f64) -> Self {
        Self {
            conditions: ConditionAxes::fixed(c),
            rider_height_m: Axis::fixed(rider_height_m),
            pop_m_s: Axis::fixed(0.0),
            lateral_speed_m_s: Axis::fixed(0.0),
            approach_length_m: None,
        }
    }

    /// The values of `p`, if it is an axis of this space (`TakeoffSpeedMS`
    /// belongs to the jump, not the space).
    pub fn axis(&self, p: Parameter) -> Option<Axis> {
        let c = &self.conditions;
        Some(match p {
            Parameter::Friction => c.friction,
            Parameter::CdaM2 => c.cda_m2,
            Parameter::AirDensityKgM3 => c.air_density_kg_m3,
            Parameter::WindMS => c.wind_x_m_s,
            Parameter::LiftDragRatio => c.lift_drag_ratio,
            Parameter::MassKg => c.mass_kg,
            Parameter::RiderHeightM => self.rider_height_m,
            Parameter::PopMS => self.pop_m_s,
            Parameter::LateralSpeedMS => self.lateral_speed_m_s,
            Parameter::ApproachLengthM => self.approach_length_m?,
            Parameter::TakeoffSpeedMS => return None,
        })
    }

    /// Checks every axis.
    ///
    /// # Errors
    /// An axis with no values or non-finite ends, a corner outside the
    /// conditions' ranges, a rider height outside 0…3 m, an approach length
    /// ≤ 0.
    pub fn validate(&self) -> Result<()> {
        self.conditions.validate()?;
        self.rider_height_m.validate("rider_height_m")?;
        self.pop_m_s.validate("pop_m_s")?;
        self.lateral_speed_m_s.validate("lateral_speed_m_s")?;
        for h in [self.rider_height_m.lo, self.rider_height_m.hi] {
            within("rider_height_m", h, 0.0, MAX_RIDER_HEIGHT_M, " m")?;
        }
        for v in [self.pop_m_s.lo, self.pop_m_s.hi] {
            within("pop_m_s", v, -MAX_ABS_POP_M_S, MAX_ABS_POP_M_S, " m/s")?;
        }
        for v in [self.lateral_speed_m_s.lo, self.lateral_speed_m_s.hi] {
            within("lateral_speed_m_s", v, -MAX_ABS_LATERAL_M_S, MAX_ABS_LATERAL_M_S, " m/s")?;
        }
        if let Some(a) = self.approach_length_m {
            a.validate("approach_length_m")?;
            positive("approach_length_m", a.lo.min(a.hi))?;
        }
        Ok(())
    }

    /// Flights per takeoff: lift × rider height × pop × sideways speed.
    pub(crate) fn flights_per_takeoff(&self) -> usize {
        [self.conditions.lift_drag_ratio, self.rider_height_m, self.pop_m_s, self.lateral_speed_m_s]
            .iter()
            .fold(1usize, |n, a| n.saturating_mul(a.count))
    }
}

/// Checks a number of cases against [`MAX_CASES`].
pub(crate) fn check_cases(n: usize) -> Result<()> {
    if n > MAX_CASES {
        return Err(Error::OutOfRange {
            field: "number of cases",
            value: n as f64,
            limit: format!("must be at most {MAX_CASES}; use fewer values per parameter"),
        });
    }
    Ok(())
}

/// What every case must meet. Defaults: the USTPC and paper limits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Criteria {
    /// Largest EFH, m (USTPC: 1.5).
    pub efh_max_m: f64,
    /// Largest peak radial acceleration v²/R in the transition, g (2 g, Sec. II.A).
    pub transition_radial_max_g: f64,
    /// Shortest straight takeoff, in seconds of the rider's lip speed (USTPC:
    /// 1.5 reaction times ≈ 0.3 s × the takeoff speed, Sec. IV).
    pub straight_takeoff_min_s: f64,
}

impl Default for Criteria {
    fn default() -> Self {
        Self {
            efh_max_m: 1.5,
            transition_radial_max_g: 2.0,
            straight_takeoff_min_s: crate::design::jump::TAKEOFF_TIME_S,
        }
    }
}

impl Criteria {
    /// Checks the limits.
    ///
    /// # Errors
    /// A limit that is not finite and > 0.
    pub fn validate(&self) -> Result<()> {
        positive("efh criterion (m)", self.efh_max_m)?;
        positive("transition g limit", self.transition_radial_max_g)?;
        positive("straight takeoff time (s)", self.straight_takeoff_min_s)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_parameter_has_a_human_label_with_its_unit() {
        assert_eq!(Parameter::PopMS.label(), "pop (m/s)");
        assert_eq!(Parameter::CdaM2.label(), "drag area C_dA (m²)");
        assert_eq!(Parameter::LateralSpeedMS.label(), "sideways takeoff speed (m/s)");
        assert_eq!(Parameter::AirDensityKgM3.label(), "air density ρ (kg/m³)");
        assert_eq!(Parameter::ApproachLengthM.label(), "approach length (m)");
        assert_eq!(Parameter::Friction.label(), "friction μ");
        assert_eq!(Parameter::PopMS.value_text(-2.6), "pop = -2.60 m/s");
        assert_eq!(Parameter::Friction.value_text(0.04), "friction μ = 0.040");
        for p in Parameter::ALL {
            let label = p.label();
            assert!(!label.contains('_') || p == Parameter::CdaM2, "{label} reads as a key name");
            assert_ne!(label, p.name());
            // The unit the JSON name ends in is the one the label gives.
            let (_, unit, _) = p.quantity();
            let suffix = match unit {
                "m/s" => "_m_s",
                "m" => "_m",
                "m²" => "_m2",
                "kg/m³" => "_kg_m3",
                "kg" => "_kg",
                "" => "",
                other => panic!("{p}: unit {other} not checked"),
            };
            assert!(p.name().ends_with(suffix), "{p}: {unit}");
            assert_eq!(unit.is_empty(), matches!(p, Parameter::Friction | Parameter::LiftDragRatio), "{p}");
        }
    }
}
