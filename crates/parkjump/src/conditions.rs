//! The rider, the snow and the air: the physical parameters of Table I.
//!
//! All values are SI. Defaults are the paper's Sec. III.B values
//! (m = 75 kg, C_dA = 0.557 m², ρ = 0.90 kg/m³, μ = 0.04, no lift, no wind,
//! g = 9.81 m/s²).

use crate::error::{positive, Result};
use serde::{Deserialize, Serialize};

/// Gravitational acceleration used by the paper (Table I), m/s².
pub const G_M_S2: f64 = 9.81;

/// Eq. 3 reference density ρ₀, kg/m³.
pub const RHO0_KG_M3: f64 = 1.1839;
/// Eq. 3 reference temperature T₀, K.
pub const T0_K: f64 = 298.15;
/// Eq. 3 scale height Y₀, m.
pub const Y0_M: f64 = 8.772e3;
/// Kelvin offset of the Celsius scale.
pub const CELSIUS_TO_KELVIN: f64 = 273.15;

/// Air density from altitude and temperature, Eq. 3 of the paper, exactly as
/// printed: ρ = ρ₀ (T₀/T) exp(−(T₀/T)(Y/Y₀)).
///
/// Note: the paper quotes 0.928 kg/m³ at 3000 m and −10 °C; the equation as
/// printed gives 0.910 kg/m³ (see `conventions.md`). We implement the equation.
///
/// # Errors
/// Non-finite inputs, altitude outside −500…9000 m, temperature outside
/// −60…50 °C.
///
/// # Example
/// ```
/// let rho = parkjump::air_density_kg_m3(3000.0, -10.0).unwrap();
/// assert!((rho - 0.910).abs() < 5e-4);
/// ```
pub fn air_density_kg_m3(altitude_m: f64, temperature_c: f64) -> Result<f64> {
    crate::ranges::ALTITUDE_M.check("altitude_m", altitude_m)?;
    crate::ranges::TEMPERATURE_C.check("temperature_c", temperature_c)?;
    let t_k = temperature_c + CELSIUS_TO_KELVIN;
    let r = T0_K / t_k;
    Ok(RHO0_KG_M3 * r * (-r * altitude_m / Y0_M).exp())
}

/// Rider and environment parameters (Table I).
///
/// Wind is the velocity of the air, m/s, in the jump's plane: `wind_x_m_s`
/// positive blows downhill (a tailwind for the rider), `wind_y_m_s` positive
/// blows upward.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Conditions {
    /// Rider mass m, kg. Default 75 (Table I).
    pub mass_kg: f64,
    /// Drag area C_dA, m². Default 0.557 (standing sideways, Hoerner; Sec. III.B).
    pub cda_m2: f64,
    /// Air density ρ, kg/m³. Default 0.90 (Sec. III.B).
    pub air_density_kg_m3: f64,
    /// Kinetic friction coefficient μ (dimensionless). Default 0.04 (Sec. III.B, low end of 0.04–0.12).
    pub friction: f64,
    /// Lift-to-drag ratio ρ_ld (dimensionless). Default 0 (Table I range 0–0.1).
    pub lift_drag_ratio: f64,
    /// Horizontal wind, m/s, positive toward +x (downhill). Default 0.
    pub wind_x_m_s: f64,
    /// Vertical wind, m/s, positive up. Default 0.
    pub wind_y_m_s: f64,
    /// Gravitational acceleration g, m/s². Default 9.81 (Table I).
    pub gravity_m_s2: f64,
}

impl Default for Conditions {
    fn default() -> Self {
        Self {
            mass_kg: 75.0,
            cda_m2: 0.557,
            air_density_kg_m3: 0.90,
            friction: 0.04,
            lift_drag_ratio: 0.0,
            wind_x_m_s: 0.0,
            wind_y_m_s: 0.0,
            gravity_m_s2: G_M_S2,
        }
    }
}

impl Conditions {
    /// The paper's Sec. III.B conditions without air drag (C_dA = 0), for the
    /// closed forms (Eqs. 10–20).
    pub fn drag_free() -> Self {
        Self { cda_m2: 0.0, ..Self::default() }
    }

    /// [`Self::drag_free`] with gravity `gravity_m_s2` (m/s²): the drag-free
    /// rider of a design made for another g.
    pub fn drag_free_with_g(gravity_m_s2: f64) -> Self {
        Self { gravity_m_s2, ..Self::drag_free() }
    }

    /// Checks every field; every solver calls this first.
    ///
    /// # Errors
    /// Names the field and value when one is outside its range in
    /// [`crate::ranges`] (mass, C_dA, ρ, μ, lift-to-drag, wind), g ≤ 0, or any
    /// NaN/infinite value.
    pub fn validate(&self) -> Result<()> {
        use crate::ranges::{AIR_DENSITY_KG_M3, CDA_M2, FRICTION, LIFT_DRAG_RATIO, MASS_KG, WIND_M_S};
        MASS_KG.check("mass_kg", self.mass_kg)?;
        CDA_M2.check("cda_m2", self.cda_m2)?;
        AIR_DENSITY_KG_M3.check("air_density_kg_m3", self.air_density_kg_m3)?;
        FRICTION.check("friction", self.friction)?;
        LIFT_DRAG_RATIO.check("lift_drag_ratio", self.lift_drag_ratio)?;
        WIND_M_S.check("wind_x_m_s", self.wind_x_m_s)?;
        WIND_M_S.check("wind_y_m_s", self.wind_y_m_s)?;
        positive("gravity_m_s2", self.gravity_m_s2)?;
        Ok(())
    }

    /// Drag parameter η = C_dA ρ / (2m), 1/m (Eq. 2): drag acceleration is −η|v|v.
    pub fn eta_per_m(&self) -> f64 {
        self.cda_m2 * self.air_density_kg_m3 / (2.0 * self.mass_kg)
    }

    /// True when there is neither drag nor lift nor wind, so the flight is the
    /// closed-form parabola of Eqs. 10–11.
    pub fn is_drag_free(&self) -> bool {
        self.cda_m2 == 0.0
    }

    /// Terminal speed on a straight slope of pitch `pitch_rad` (positive
    /// downhill), Eq. 6: v_T = sqrt(2mg(sin θ − μ cos θ) / (C_dA ρ)). Without
    /// wind. Returns `None` when there is no drag (no terminal speed), the
    /// drag is so small that the terminal speed is not a finite number, or the
    /// slope is too shallow to keep the rider moving.
    pub fn terminal_speed_m_s(&self, pitch_rad: f64) -> Option<f64> {
        let a = self.gravity_m_s2 * (pitch_rad.sin() - self.friction * pitch_rad.cos());
        let eta = self.eta_per_m();
        (eta > 0.0 && a > 0.0).then(|| (a / eta).sqrt()).filter(|v| v.is_finite())
    }

    /// Squared speed after sliding `distance_m` along a straight slope of
    /// pitch `pitch_rad` from speed `start_speed_m_s`, closed form of the
    /// linear ODE du/ds = 2(a − ηu): u = a/η + (u₀ − a/η) e^{−2ηs}; with η = 0,
    /// u = u₀ + 2as. Without wind. May be negative (the rider would have stopped).
    pub fn straight_slope_speed_sq(&self, pitch_rad: f64, start_speed_m_s: f64, distance_m: f64) -> f64 {
        let a = self.gravity_m_s2 * (pitch_rad.sin() - self.friction * pitch_rad.cos());
        let eta = self.eta_per_m();
        let u0 = start_speed_m_s * start_speed_m_s;
        if eta == 0.0 {
            u0 + 2.0 * a * distance_m
        } else {
            a / eta + (u0 - a / eta) * (-2.0 * eta * distance_m).exp()
        }
    }

    /// Distance along a straight slope of pitch `pitch_rad`, from rest, to
    /// reach `fraction` (e.g. 0.8, the USTPC rule) of the terminal speed:
    /// s = −ln(1 − f²) / (2η). `None` without drag or on too shallow a slope.
    pub fn distance_to_terminal_fraction_m(&self, pitch_rad: f64, fraction: f64) -> Option<f64> {
        self.terminal_speed_m_s(pitch_rad)?;
        if !(0.0..1.0).contains(&fraction) {
            return None;
        }
        Some(-(1.0 - fraction * fraction).ln() / (2.0 * self.eta_per_m())).filter(|d| d.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq3_as_printed() {
        // Hand evaluation of Eq. 3: T = 263.15 K, T0/T = 1.133004, exponent
        // −1.133004·3000/8772 = −0.387481, ρ = 1.1839·1.133004·0.678769 = 0.91047.
        let rho = air_density_kg_m3(3000.0, -10.0).unwrap();
        assert!((rho - 0.91047).abs() < 1e-4, "{rho}");
        // Sea level at T0 gives ρ0 exactly.
        assert!((air_density_kg_m3(0.0, 25.0).unwrap() - RHO0_KG_M3).abs() < 1e-12);
        // The paper's quoted 0.928 is 2 % off its own equation.
        let quoted = crate::paper::paper_number(&crate::paper::Quantity::AirDensity {
            altitude_m: 3000.0,
            temperature_c: -10.0,
        });
        assert!((rho - quoted).abs() > 0.01, "{quoted}");
    }

    #[test]
    fn eq6_as_printed() {
        // 15°, 75 kg, μ = 0.04, ρ = 0.928, C_dA = 0.557: the equation gives
        // 25.0 m/s (the paper prints 24.5; conventions.md).
        let c = Conditions { air_density_kg_m3: 0.928, ..Conditions::default() };
        let v = c.terminal_speed_m_s(15f64.to_radians()).unwrap();
        let by_hand =
            (2.0 * 75.0 * 9.81 * (15f64.to_radians().sin() - 0.04 * 15f64.to_radians().cos()) / (0.557 * 0.928)).sqrt();
        assert!((v - by_hand).abs() < 1e-12);
        assert!((v - 25.0).abs() < 0.05, "{v}");
        let quoted = crate::paper::paper_number(&crate::paper::Quantity::TerminalSpeed {
            pitch_rad: 15f64.to_radians(),
            friction: 0.04,
            air_density_kg_m3: 0.928,
        });
        assert!((v - quoted).abs() > 0.5, "{quoted}");
    }

    #[test]
    fn bad_values_are_named() {
        let bad = [
            Conditions { mass_kg: 0.0, ..Default::default() },
            Conditions { friction: -0.1, ..Default::default() },
            Conditions { air_density_kg_m3: 0.0, ..Default::default() },
            Conditions { cda_m2: f64::NAN, ..Default::default() },
            Conditions { mass_kg: f64::INFINITY, ..Default::default() },
        ];
        let fields = ["mass_kg", "friction", "air_density_kg_m3", "cda_m2", "mass_kg"];
        for (c, f) in bad.iter().zip(fields) {
            let e = c.validate().unwrap_err();
            assert_eq!(e.field(), Some(f), "{e}");
        }
        assert!(air_density_kg_m3(f64::NAN, 0.0).is_err());
        assert!(air_density_kg_m3(0.0, -300.0).unwrap_err().field() == Some("temperature_c"));
    }

    #[test]
    fn a_vanishing_drag_has_no_terminal_speed_rather_than_an_infinite_one() {
        let c = Conditions { cda_m2: 1e-308, ..Conditions::default() };
        assert_eq!(c.terminal_speed_m_s(15f64.to_radians()), None);
        assert_eq!(c.distance_to_terminal_fraction_m(15f64.to_radians(), 0.8), None);
    }

    #[test]
    fn eighty_percent_distance_matches_closed_form_speed() {
        let c = Conditions::default();
        let p = 15f64.to_radians();
        let s = c.distance_to_terminal_fraction_m(p, 0.8).unwrap();
        let v = c.straight_slope_speed_sq(p, 0.0, s).sqrt();
        assert!((v / c.terminal_speed_m_s(p).unwrap() - 0.8).abs() < 1e-12);
    }
}
