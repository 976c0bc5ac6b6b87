//! The paper's configurations, as library values: the claims are computed
//! on them and the figures of `parkjump reproduce` are drawn from them, so a
//! figure and the number checked beside it cannot drift apart.

use super::TabletopCase;
use crate::analysis::approach::ApproachStudySpec;
use crate::analysis::inversion::{InversionSpec, InversionThresholds};
use crate::analysis::landing::LandingOptions;
use crate::analysis::tabletop::{analyze_tabletop, TabletopAnalysis};
use crate::conditions::Conditions;
use crate::design::jump::{JumpSpec, LandingRule};
use crate::design::{EfhSurface, EfhSurfaceSpec, EfhTarget};
use crate::error::Result;
use crate::motion::flight::{fly, FlightOptions, Launch};
use crate::numerics::ode::OdeOptions;
use crate::surfaces::{Piecewise, PiecewiseBuilder, StandardTakeoff, Tabletop};

/// Pitch of the paper's parent slope and approach (Figs. 2, 10, 11, Table II), rad.
pub fn parent_pitch_rad() -> f64 {
    15f64.to_radians()
}

/// Air density of the Sec. V.A example and of Eq. 6's quoted terminal speed, kg/m³
/// (Sec. III.B's rider otherwise uses 0.90).
pub const SEC5_AIR_DENSITY_KG_M3: f64 = 0.928;

/// The Sec. V.A rider: Sec. III.B's, at ρ = 0.928 kg/m³.
pub fn sec5_rider() -> Conditions {
    Conditions { air_density_kg_m3: SEC5_AIR_DENSITY_KG_M3, ..Conditions::default() }
}

/// Integrator settings for the paper's constant-EFH surfaces: tighter than
/// the default so that figure-scale numbers carry no integration error.
pub fn tight_ode() -> OdeOptions {
    OdeOptions { rtol: 1e-10, atol: 1e-12, ..Default::default() }
}

/// Table II's geometry: 15° approach (10 m, any length gives the same lip
/// height), circular transition of `radius_m`, straight 4 m takeoff at
/// `takeoff_angle_rad`.
pub fn table_ii_geometry(takeoff_angle_rad: f64, radius_m: f64) -> StandardTakeoff {
    StandardTakeoff {
        approach_pitch_rad: parent_pitch_rad(),
        approach_length_m: 10.0,
        radius_m,
        takeoff_angle_rad,
        takeoff_length_m: 4.0,
    }
}

/// Where the Figs. 3–4 landings end, x from the lip, m (past every reading).
pub const FIGS3_4_LANDING_END_X_M: f64 = 30.0;

/// Station spacing of the Figs. 3–4 EFH curves, m (finer than their
/// ±0.5 m figure-reading precision).
pub const FIGS3_4_SPACING_M: f64 = 0.05;

impl TabletopCase {
    /// A case from the paper's degrees (H m, D m, θ_L °, θ_T °).
    pub fn from_deg(lip_height_m: f64, deck_m: f64, landing_pitch_deg: f64, takeoff_angle_deg: f64) -> Self {
        Self {
            lip_height_m,
            deck_m,
            landing_pitch_rad: landing_pitch_deg.to_radians(),
            takeoff_angle_rad: takeoff_angle_deg.to_radians(),
        }
    }

    /// The tabletop, its landing running to x = [`FIGS3_4_LANDING_END_X_M`].
    pub fn tabletop(&self) -> Tabletop {
        Tabletop {
            lip_height_m: self.lip_height_m,
            deck_m: self.deck_m,
            landing_pitch_rad: self.landing_pitch_rad,
            landing_length_x_m: FIGS3_4_LANDING_END_X_M - self.deck_m,
        }
    }

    /// The drag-free analysis of Sec. III.A (Eq. 16 along the landing).
    ///
    /// # Errors
    /// An invalid tabletop (not for the paper's cases).
    pub fn analyze(&self) -> Result<TabletopAnalysis> {
        analyze_tabletop(
            &self.tabletop(),
            self.takeoff_angle_rad,
            0.0,
            &Conditions::drag_free(),
            &LandingOptions { spacing_m: FIGS3_4_SPACING_M, ..Default::default() },
        )
    }
}

/// The Figs. 5–6 approach study: Sec. III.B's rider, the study's default
/// tabletop and standard takeoff, with a transition of `radius_m`; all
/// frictions (μ 0.04 to 0.12) or, with `lowest_friction_only`, μ = 0.04 alone.
pub fn approach_study_spec(radius_m: f64, lowest_friction_only: bool) -> ApproachStudySpec {
    let base = ApproachStudySpec { conditions: Conditions::default(), ..ApproachStudySpec::default() };
    ApproachStudySpec {
        geometry: StandardTakeoff { radius_m, ..base.geometry },
        friction_count: if lowest_friction_only { 1 } else { base.friction_count },
        ..base
    }
}

/// The Sec. IV jump distance x_L, m. The paper gives R = 8.1 m, v₀ = 7.2 m/s,
/// φ ≈ 63° and Φ ≈ 126° but not x_L, θ_T, θ_L; θ_T = θ_L = 31.5° and
/// x_L = 7.59 m reproduce both (φ + θ_T + θ_L = 126°).
pub const SEC4_JUMP_DISTANCE_M: f64 = 7.59;

/// The Sec. IV curved takeoff (R = 8.1 m, 7.2 m/s, θ_T = θ_L = 31.5°),
/// landing `jump_distance_m` from the lip.
pub fn sec4_inversion_spec(jump_distance_m: f64) -> InversionSpec {
    InversionSpec {
        takeoff_speed_m_s: 7.2,
        takeoff_radius_m: 8.1,
        takeoff_angle_rad: 31.5f64.to_radians(),
        landing_pitch_rad: 31.5f64.to_radians(),
        jump_distance_m,
        straight_length_m: None,
        thresholds: InversionThresholds::default(),
    }
}

/// The Fig. 9 constant-EFH surface: θ_T = 25°, h = 1.0 m, boundary
/// (40 m, −10 m), continued forward to x = 80 m for popped landings.
pub fn fig9_surface_spec() -> EfhSurfaceSpec {
    EfhSurfaceSpec {
        takeoff_angle_rad: 25f64.to_radians(),
        efh: EfhTarget::Constant(1.0),
        end_x_m: 40.0,
        end_y_m: -10.0,
        forward_to_x_m: Some(80.0),
        gravity_m_s2: Conditions::default().gravity_m_s2,
    }
}

/// The pops of Fig. 9, m/s.
pub const FIG9_POPS_M_S: [f64; 3] = [-1.2, 0.0, 1.2];

/// The takeoff speed of Fig. 9's drawn paths, m/s.
pub const FIG9_SPEED_M_S: f64 = 17.0;

/// One no-pop takeoff speed of Fig. 9 and its drag-free landing with each
/// pop of [`FIG9_POPS_M_S`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PopRow {
    /// No-pop takeoff speed, m/s.
    pub speed_m_s: f64,
    /// For each pop: landing x from the lip (m) and EFH (m).
    pub landings: [(f64, f64); 3],
}

/// Fig. 9's lower panel: drag-free flights onto `surface` (the
/// [`fig9_surface_spec`] surface) at no-pop takeoff speeds 8 to 18 m/s
/// every 0.25 m/s, each with the three pops.
///
/// # Errors
/// A flight that does not land (not for the paper's surface).
pub fn fig9_pop_sweep(surface: &EfhSurface) -> Result<Vec<PopRow>> {
    let theta = fig9_surface_spec().takeoff_angle_rad;
    let free = Conditions::drag_free();
    (0..=40)
        .map(|i| {
            let speed_m_s = 8.0 + 0.25 * f64::from(i);
            let mut landings = [(0.0, 0.0); 3];
            for (l, pop) in landings.iter_mut().zip(FIG9_POPS_M_S) {
                let f =
                    fly(&Launch::from_lip(speed_m_s, theta).with_pop(pop), &free, surface, &FlightOptions::default())?;
                *l = (f.landing.x_m, f.landing.efh_m());
            }
            Ok(PopRow { speed_m_s, landings })
        })
        .collect()
}

/// The Sec. V.A example jump (Fig. 10): 15° parent, 100 m approach,
/// R = 15 m, 4 m takeoff at `takeoff_angle_rad`, μ = 0.04, C_dA 0.557 to
/// 0.836 m², ρ = 0.928 kg/m³.
pub fn sec5_jump_spec(takeoff_angle_rad: f64) -> JumpSpec {
    JumpSpec {
        takeoff_angle_rad,
        takeoff_length_m: Some(4.0),
        cda_range_m2: (0.557, 0.836),
        rider: sec5_rider(),
        ..JumpSpec::default()
    }
}

/// The Fig. 11 constant-EFH jump: the Sec. V.A jump at θ_T = 13° with a
/// 15 m/s design speed, its landing the buildable line to the design path.
pub fn fig11_jump_spec() -> JumpSpec {
    JumpSpec {
        landing_rule: LandingRule::BuildableLineToDesignPath,
        design_speed_override_m_s: Some(15.0),
        ..sec5_jump_spec(13f64.to_radians())
    }
}

/// Station spacing for the Fig. 11 EFH with drag, m.
pub const FIG11_DRAG_SPACING_M: f64 = 0.5;

/// The paper's friction range (Fig. 2, Eq. 6): waxed skis on fast snow to slow snow.
pub const FRICTIONS: [f64; 3] = [0.04, 0.08, 0.12];

/// Length of the Fig. 2 straight slope, m (long enough for every friction
/// to come within 1 % of its terminal speed).
pub const FIG2_SLOPE_LENGTH_M: f64 = 300.0;

/// Transition radius of the Figs. 5–6 approach study, m (Sec. III.A's
/// standard takeoff, R = 15 m).
pub const FIGS5_6_RADIUS_M: f64 = 15.0;

/// The wider transition radius of Fig. 6(a)'s second v²/R curve, m
/// (computed for μ = 0.04 only).
pub const FIG6A_WIDE_RADIUS_M: f64 = 20.0;

/// The Fig. 2 straight slope: [`parent_pitch_rad`], from the origin, [`FIG2_SLOPE_LENGTH_M`] long.
///
/// # Errors
/// None for these values (as [`PiecewiseBuilder::build`]).
pub fn fig2_slope() -> Result<Piecewise> {
    PiecewiseBuilder::new(0.0, 0.0, -parent_pitch_rad()).line(FIG2_SLOPE_LENGTH_M).build()
}
