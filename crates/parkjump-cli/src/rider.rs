//! Rider and condition flags shared by every command (Table I).

use clap::Args;
use parkjump::Conditions;

/// Rider, snow and air. Defaults: the paper's Sec. III.B values.
/// The same keys (snake_case) may be given in a `design --spec` TOML file; flags win.
#[derive(Debug, Clone, Default, Args, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
#[command(next_help_heading = "Rider, snow and air (every command)")]
pub struct RiderArgs {
    /// Rider mass, kg [default: 75]
    #[arg(long, value_name = "KG", global = true)]
    pub mass_kg: Option<f64>,
    /// Drag area C_dA, m² (0.279 tucked, 0.557 sideways, 0.836 standing forward) [default: 0.557]
    #[arg(long, value_name = "M2", global = true)]
    pub cda_m2: Option<f64>,
    /// Air density, kg/m³ [default: 0.90]; or give --altitude-m and --temperature-c (Eq. 3). Also
    /// --air-density (and `air_density` in a spec file)
    #[arg(long, value_name = "KG_M3", global = true, conflicts_with = "altitude_m", visible_alias = "air-density")]
    #[serde(alias = "air_density")]
    pub air_density_kg_m3: Option<f64>,
    /// Altitude above sea level, m, for the air density of Eq. 3 (needs --temperature-c)
    #[arg(long, value_name = "M", global = true, requires = "temperature_c")]
    pub altitude_m: Option<f64>,
    /// Air temperature, °C, for the air density of Eq. 3 (needs --altitude-m)
    #[arg(long, value_name = "C", global = true, requires = "altitude_m", allow_hyphen_values = true)]
    pub temperature_c: Option<f64>,
    /// Kinetic friction coefficient μ of snow on ski/board (0.04–0.12 typical) [default: 0.04]
    #[arg(long, value_name = "MU", global = true)]
    pub friction: Option<f64>,
    /// Lift-to-drag ratio (0–0.1) [default: 0]
    #[arg(long, value_name = "RATIO", global = true)]
    pub lift_drag_ratio: Option<f64>,
    /// Horizontal wind, m/s, positive blowing downhill (tailwind), negative a headwind [default: 0]
    #[arg(long, value_name = "M_S", global = true, allow_hyphen_values = true)]
    pub wind_m_s: Option<f64>,
    /// No air drag (C_dA = 0): the paper's closed forms
    #[arg(long, global = true, conflicts_with = "cda_m2")]
    pub no_drag: bool,
}

impl RiderArgs {
    /// The keys of these flags in a spec file.
    pub const SPEC_KEYS: &'static [&'static str] = &[
        "mass_kg",
        "cda_m2",
        "air_density_kg_m3",
        "air_density",
        "altitude_m",
        "temperature_c",
        "friction",
        "lift_drag_ratio",
        "wind_m_s",
        "no_drag",
    ];

    /// Flags over file values.
    pub fn merged(&self, file: &RiderArgs) -> RiderArgs {
        RiderArgs {
            mass_kg: self.mass_kg.or(file.mass_kg),
            cda_m2: self.cda_m2.or(file.cda_m2),
            air_density_kg_m3: self.air_density_kg_m3.or(file.air_density_kg_m3),
            altitude_m: self.altitude_m.or(file.altitude_m),
            temperature_c: self.temperature_c.or(file.temperature_c),
            friction: self.friction.or(file.friction),
            lift_drag_ratio: self.lift_drag_ratio.or(file.lift_drag_ratio),
            wind_m_s: self.wind_m_s.or(file.wind_m_s),
            no_drag: self.no_drag || file.no_drag,
        }
    }

    /// The conditions these flags describe, validated.
    pub fn conditions(&self) -> anyhow::Result<Conditions> {
        let d = Conditions::default();
        let air = match (self.air_density_kg_m3, self.altitude_m, self.temperature_c) {
            (Some(rho), _, _) => rho,
            (None, Some(alt), Some(t)) => parkjump::air_density_kg_m3(alt, t)?,
            _ => d.air_density_kg_m3,
        };
        let c = Conditions {
            mass_kg: self.mass_kg.unwrap_or(d.mass_kg),
            cda_m2: if self.no_drag { 0.0 } else { self.cda_m2.unwrap_or(d.cda_m2) },
            air_density_kg_m3: air,
            friction: self.friction.unwrap_or(d.friction),
            lift_drag_ratio: self.lift_drag_ratio.unwrap_or(d.lift_drag_ratio),
            wind_x_m_s: self.wind_m_s.unwrap_or(0.0),
            wind_y_m_s: 0.0,
            gravity_m_s2: d.gravity_m_s2,
        };
        c.validate()?;
        Ok(c)
    }
}
