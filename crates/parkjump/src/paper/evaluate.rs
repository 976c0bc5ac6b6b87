//! Computing each claim's model value through the library.

use super::setups::{self, PopRow};
use super::{Extreme, FrictionEnd, ModelResult, ModelValue, Quantity, TabletopCase};
use crate::analysis::approach::{approach_study, ApproachOptions, ApproachStudy, FrictionCurve, GridPoint};
use crate::analysis::inversion::{inversion, Inversion};
use crate::analysis::landing::{efh_profile, EfhProfile, LandingOptions};
use crate::analysis::tabletop::TabletopAnalysis;
use crate::conditions::{air_density_kg_m3, Conditions};
use crate::design::compare::{compare_with_tabletop, Comparison, TabletopSpec};
use crate::design::jump::{design_jump, JumpDesign};
use crate::design::{
    constant_efh_surface, constant_efh_surface_with_drag, DragEfhSurfaceSpec, DragSurfaceOptions, EfhSurface,
    EfhSurfaceSpec,
};
use crate::error::Result;
use crate::impact::tabletop_efh_eq16_m;
use crate::motion::flight::{fly, FlightOptions, Launch};
use crate::motion::slide::{slide, SlideOptions};
use crate::surfaces::PiecewiseBuilder;

/// The Fig. 11 comparison: the constant-EFH jump, the tabletop beside it,
/// and the EFH with drag on the constant-EFH landing.
#[derive(Debug, Clone)]
pub struct Fig11 {
    /// The constant-EFH jump ([`setups::fig11_jump_spec`]).
    pub design: JumpDesign,
    /// The comparison with the [`TabletopSpec::default`] tabletop.
    pub comparison: Comparison,
    /// EFH with the Sec. III.B drag along the constant-EFH landing, from
    /// 0.5 m to where the design path meets the ground.
    pub with_drag: EfhProfile,
}

/// The Fig. 9 studies: the constant-EFH surface and the flights onto it.
#[derive(Debug, Clone)]
pub struct Fig9 {
    /// The drag-free constant-EFH surface ([`setups::fig9_surface_spec`]).
    pub surface: EfhSurface,
    /// The drag-free landings at every speed and pop ([`setups::fig9_pop_sweep`]).
    pub rows: Vec<PopRow>,
}

/// Computes claims' model values, each study (an approach study, a design)
/// once however many claims read it.
#[derive(Debug, Default)]
pub struct Evaluator {
    approach: Option<ApproachStudy>,
    approach_r20: Option<ApproachStudy>,
    fig9: Option<Fig9>,
    fig11: Option<Fig11>,
    designs: Vec<(f64, JumpDesign)>,
}

/// How close, m, a claim's approach length (a round number such as 100 m)
/// must be to a length of the study's grid to be that point: the grid's
/// lengths are computed, so they may differ from it by float rounding.
const GRID_MATCH_TOL_M: f64 = 1e-9;

/// `cell`'s value, computed by `make` the first time.
fn cached<T>(cell: &mut Option<T>, make: impl FnOnce() -> Result<T>) -> Result<&T> {
    if cell.is_none() {
        *cell = Some(make()?);
    }
    Ok(cell.as_ref().expect("set just above"))
}

fn number(v: f64) -> ModelResult {
    ModelResult { value: ModelValue::Number(v), detail: None }
}

impl Evaluator {
    /// An evaluator with nothing computed yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// The Figs. 5–6 approach study with a transition of 15 m (all
    /// frictions) or 20 m (μ = 0.04 only).
    ///
    /// # Errors
    /// As [`approach_study`].
    pub fn approach_study(&mut self, radius_m: f64) -> Result<&ApproachStudy> {
        let r20 = radius_m == setups::FIG6A_WIDE_RADIUS_M;
        let cell = if r20 { &mut self.approach_r20 } else { &mut self.approach };
        cached(cell, || approach_study(&setups::approach_study_spec(radius_m, r20), &ApproachOptions::default()))
    }

    /// The Fig. 9 surface and flights.
    ///
    /// # Errors
    /// As [`constant_efh_surface`] and [`setups::fig9_pop_sweep`].
    pub fn fig9(&mut self) -> Result<&Fig9> {
        cached(&mut self.fig9, || {
            let surface = constant_efh_surface(&setups::fig9_surface_spec(), &setups::tight_ode())?;
            let rows = setups::fig9_pop_sweep(&surface)?;
            Ok(Fig9 { surface, rows })
        })
    }

    /// The Sec. V.A jump at `takeoff_angle_rad` ([`setups::sec5_jump_spec`]).
    ///
    /// # Errors
    /// As [`design_jump`].
    pub fn sec5_design(&mut self, takeoff_angle_rad: f64) -> Result<&JumpDesign> {
        let i = match self.designs.iter().position(|(t, _)| *t == takeoff_angle_rad) {
            Some(i) => i,
            None => {
                self.designs.push((takeoff_angle_rad, design_jump(&setups::sec5_jump_spec(takeoff_angle_rad))?));
                self.designs.len() - 1
            }
        };
        Ok(&self.designs[i].1)
    }

    /// The Fig. 11 jump, its comparison with the tabletop and its EFH with drag.
    ///
    /// # Errors
    /// As [`design_jump`], [`compare_with_tabletop`] and [`efh_profile`].
    pub fn fig11(&mut self) -> Result<&Fig11> {
        cached(&mut self.fig11, || {
            let design = design_jump(&setups::fig11_jump_spec())?;
            let comparison = compare_with_tabletop(&design, &TabletopSpec::default())?;
            let spacing = setups::FIG11_DRAG_SPACING_M;
            let with_drag = efh_profile(
                &design.landing_from_lip,
                design.takeoff_angle_rad,
                0.0,
                &Conditions::default(),
                spacing,
                comparison.design_path_ground_x_m,
                &LandingOptions { spacing_m: spacing, ..Default::default() },
            )?;
            Ok(Fig11 { design, comparison, with_drag })
        })
    }

    /// The model value of `quantity` (see each [`Quantity`] variant for how).
    ///
    /// # Errors
    /// A library error from the computation (none for the paper's claims:
    /// a test evaluates them all).
    pub fn evaluate(&mut self, quantity: &Quantity) -> Result<ModelResult> {
        use Quantity as Q;
        let base = Conditions::default();
        Ok(match *quantity {
            Q::AirDensity { altitude_m, temperature_c } => number(air_density_kg_m3(altitude_m, temperature_c)?),
            Q::TerminalSpeed { pitch_rad, friction, air_density_kg_m3 } => {
                let c = Conditions { friction, air_density_kg_m3, ..base };
                number(c.terminal_speed_m_s(pitch_rad).unwrap_or(f64::NAN))
            }
            Q::TerminalSpeedFraction { pitch_rad, friction, fraction } => {
                let c = Conditions { friction, ..base };
                number(fraction * c.terminal_speed_m_s(pitch_rad).unwrap_or(f64::NAN))
            }
            Q::DistanceToTerminalFraction { pitch_rad, friction, fraction } => {
                let c = Conditions { friction, ..base };
                number(c.distance_to_terminal_fraction_m(pitch_rad, fraction).unwrap_or(f64::NAN))
            }
            Q::SlideDistanceToTerminalFraction { pitch_rad, friction, fraction, resolution_m } => {
                number(slide_distance_to_fraction_m(pitch_rad, friction, fraction, resolution_m)?)
            }
            Q::TabletopSoftLandingEnd(t) => number(tabletop(t)?.soft_landing_end_x_m.unwrap_or(f64::NAN)),
            Q::TabletopSoftLandingLength(t) => number(tabletop(t)?.soft_landing_length_m.unwrap_or(f64::NAN)),
            Q::TabletopKnuckleEfhDeck(t) => number(tabletop(t)?.knuckle_efh_deck_m),
            Q::TabletopKnuckleEfhLanding(t) => number(tabletop(t)?.knuckle_efh_landing_m),
            Q::ApproachToClearKnuckle(end) => number(
                friction_curve(self.approach_study(setups::FIGS5_6_RADIUS_M)?, end)
                    .approach_to_clear_knuckle
                    .length_m()
                    .unwrap_or(f64::NAN),
            ),
            Q::LandingDistanceAfterApproach { friction, approach_length_m } => {
                number(self.landing_distance_after_approach_m(friction, approach_length_m)?)
            }
            Q::ApproachAtRadialLimit { radius_m } => {
                let study = self.approach_study(radius_m)?;
                number(study.curves[0].approach_at_radial_limit.length_m().unwrap_or(f64::NAN))
            }
            Q::ApproachDilemma => {
                let study = self.approach_study(setups::FIGS5_6_RADIUS_M)?;
                ModelResult { value: ModelValue::Flag(study.dilemma), detail: Some(study.message.clone()) }
            }
            Q::InversionRotation => number(sec4()?.rotation_rad.to_degrees()),
            Q::InversionTotalBackwardAngle => number(sec4()?.total_backward_angle_rad.to_degrees()),
            Q::InversionMinimumStraightTakeoff => number(sec4()?.ustpc_straight.required_m),
            Q::LipHeight { takeoff_angle_rad, radius_m } => {
                number(setups::table_ii_geometry(takeoff_angle_rad, radius_m).lip_height_m())
            }
            Q::TakeoffSpeedThrough { x_m, y_m, takeoff_angle_rad } => number(
                crate::impact::takeoff_speed_through_m_s(x_m, y_m, takeoff_angle_rad, base.gravity_m_s2)
                    .unwrap_or(f64::NAN),
            ),
            Q::PopDragRangeResidual => self.pop_drag_residual()?,
            Q::DragSurfaceDifference => self.drag_surface_difference()?,
            Q::PopEfh { pop_m_s, extreme } => number(self.pop_efh_m(pop_m_s, extreme)?),
            Q::DesignSpeed { takeoff_angle_rad } => number(self.sec5_design(takeoff_angle_rad)?.design_speed_m_s),
            Q::Fig11TabletopLandingPitch => number(self.fig11()?.comparison.tabletop_landing_pitch_rad.to_degrees()),
            Q::Fig11LandingEnd => number(self.fig11()?.comparison.design_path_ground_x_m),
            Q::Fig11TabletopSoftUntil => {
                number(self.fig11()?.comparison.tabletop_under_criterion_m.first().map_or(f64::NAN, |z| z.1))
            }
            Q::Fig11TabletopEfhAt { x_m } => number(self.fig11_tabletop_efh_m(x_m)?),
            Q::Fig11EfhSurfaceEnd => number(self.fig11()?.design.efh_end_x_from_lip_m),
            Q::Fig11TabletopLandingSnow => {
                let c = &self.fig11()?.comparison;
                number(c.tabletop_snow_area_m2 - c.takeoff_snow_area_m2)
            }
            Q::Fig11ConstantLandingSnow => {
                let c = &self.fig11()?.comparison;
                number(c.constant_snow_area_m2 - c.takeoff_snow_area_m2)
            }
            Q::Fig11MaxEfhWithDrag => number(self.fig11_max_efh_with_drag_m()?),
        })
    }

    /// Fig. 5's landing distance, m, after the approach of `approach_length_m`
    /// on its grid with the `friction` end's snow.
    fn landing_distance_after_approach_m(&mut self, friction: FrictionEnd, approach_length_m: f64) -> Result<f64> {
        let curve = friction_curve(self.approach_study(setups::FIGS5_6_RADIUS_M)?, friction);
        Ok(curve
            .grid
            .iter()
            .filter_map(GridPoint::point)
            .find(|p| (p.approach_length_m - approach_length_m).abs() < GRID_MATCH_TOL_M)
            .map_or(f64::NAN, |p| p.landing_x_m))
    }

    /// Fig. 9's largest height difference between the drag and drag-free
    /// constant-EFH surfaces, m, with where it is.
    fn drag_surface_difference(&mut self) -> Result<ModelResult> {
        let spec = EfhSurfaceSpec { forward_to_x_m: None, ..setups::fig9_surface_spec() };
        let drag = constant_efh_surface_with_drag(
            &DragEfhSurfaceSpec { base: spec, conditions: Conditions::default(), pop_m_s: 0.0 },
            &DragSurfaceOptions::default(),
        )?;
        let (dy, at_x) = drag.max_difference_from_m(&self.fig9()?.surface)?;
        Ok(ModelResult { value: ModelValue::Number(dy), detail: Some(format!("{dy:.3} m at x = {at_x:.1} m")) })
    }

    /// Fig. 9's smallest or largest EFH, m, over the speeds with pop `pop_m_s`.
    fn pop_efh_m(&mut self, pop_m_s: f64, extreme: Extreme) -> Result<f64> {
        let k = setups::FIG9_POPS_M_S.iter().position(|&p| p == pop_m_s).unwrap_or(usize::MAX);
        let efhs = self.fig9()?.rows.iter().filter_map(|r| r.landings.get(k)).map(|l| l.1);
        Ok(match extreme {
            Extreme::Min => efhs.fold(f64::INFINITY, f64::min),
            Extreme::Max => efhs.fold(f64::NEG_INFINITY, f64::max),
        })
    }

    /// Fig. 11's tabletop EFH (Eq. 16), m, at `x_m` from the lip.
    fn fig11_tabletop_efh_m(&mut self, x_m: f64) -> Result<f64> {
        let f = self.fig11()?;
        let t = TabletopSpec::default();
        let pitch = f.comparison.tabletop_landing_pitch_rad;
        Ok(tabletop_efh_eq16_m(x_m, t.lip_height_m, t.deck_m, pitch, f.design.takeoff_angle_rad))
    }

    /// Fig. 11's largest EFH with drag, m, over the constant-EFH part (with
    /// the buildable-line rule the straight part after it, where the EFH
    /// rises by design, is not this claim).
    fn fig11_max_efh_with_drag_m(&mut self) -> Result<f64> {
        let f = self.fig11()?;
        let up_to = f.design.efh_end_x_from_lip_m;
        Ok(f.with_drag.stations.iter().filter(|s| s.x_m <= up_to).filter_map(|s| s.efh_m).fold(0.0, f64::max))
    }

    /// Fig. 9's "the drag effect nearly cancels the effect on range from the
    /// positive pop", at 17 m/s with pop +1.2 m/s.
    fn pop_drag_residual(&mut self) -> Result<ModelResult> {
        let theta = setups::fig9_surface_spec().takeoff_angle_rad;
        let (v, pop) = (setups::FIG9_SPEED_M_S, setups::FIG9_POPS_M_S[2]);
        let surface = &self.fig9()?.surface;
        let opts = FlightOptions::default();
        let land = |launch: Launch, c: &Conditions| fly(&launch, c, surface, &opts).map(|f| f.landing.x_m);
        let free = Conditions::drag_free();
        let x_free = land(Launch::from_lip(v, theta), &free)?;
        let x_popped_free = land(Launch::from_lip(v, theta).with_pop(pop), &free)?;
        let x_popped_drag = land(Launch::from_lip(v, theta).with_pop(pop), &Conditions::default())?;
        Ok(ModelResult {
            value: ModelValue::Number((x_popped_drag - x_free).abs() / (x_popped_free - x_free).abs()),
            detail: Some(format!("{x_popped_drag:.2} m vs {x_free:.2} m (pop without drag: {x_popped_free:.2} m)")),
        })
    }
}

fn tabletop(t: TabletopCase) -> Result<TabletopAnalysis> {
    t.analyze()
}

fn sec4() -> Result<Inversion> {
    inversion(&setups::sec4_inversion_spec(setups::SEC4_JUMP_DISTANCE_M))
}

fn friction_curve(study: &ApproachStudy, end: FrictionEnd) -> &FrictionCurve {
    match end {
        FrictionEnd::Low => &study.curves[0],
        FrictionEnd::High => &study.curves[study.curves.len() - 1],
    }
}

/// Distance along a straight slope, from rest, at which the numerical slide
/// first reaches `fraction` of Eq. 6's terminal speed (read every
/// `resolution_m`; NaN if it never does within [`setups::FIG2_SLOPE_LENGTH_M`]).
fn slide_distance_to_fraction_m(pitch_rad: f64, friction: f64, fraction: f64, resolution_m: f64) -> Result<f64> {
    let c = Conditions { friction, ..Conditions::default() };
    let vt = c.terminal_speed_m_s(pitch_rad).unwrap_or(f64::NAN);
    let p = PiecewiseBuilder::new(0.0, 0.0, -pitch_rad).line(setups::FIG2_SLOPE_LENGTH_M).build()?;
    let s = slide(&p, 0.0, 0.0, &c, &SlideOptions::default())?;
    Ok(s.samples_every_m(&p, resolution_m).iter().find(|x| x.speed_m_s >= fraction * vt).map_or(f64::NAN, |x| x.s_m))
}
