//! Designing the Fig. 9 constant-EFH landing surface (θ_T = 25°, h = 1 m,
//! through (40 m, −10 m)) by backward integration to the edge near the lip:
//! drag-free (Eq. 20, default `OdeOptions`, rtol 1e-9) against with drag
//! (the paper's Sec. III.B rider, C_dA 0.557 m², ρ 0.90 kg/m³, m 75 kg;
//! default `DragSurfaceOptions`: surface rtol 1e-8, every point's takeoff
//! speed by shooting to 1e-9 m).

use parkjump::design::drag_surface::{constant_efh_surface_with_drag, DragEfhSurfaceSpec, DragSurfaceOptions};
use parkjump::design::efh_surface::{constant_efh_surface, EfhSurfaceSpec, EfhTarget};
use parkjump::numerics::ode::OdeOptions;
use parkjump::Conditions;

fn main() {
    divan::main();
}

fn fig9() -> EfhSurfaceSpec {
    EfhSurfaceSpec {
        takeoff_angle_rad: 25f64.to_radians(),
        efh: EfhTarget::Constant(1.0),
        end_x_m: 40.0,
        end_y_m: -10.0,
        forward_to_x_m: None,
        gravity_m_s2: 9.81,
    }
}

#[divan::bench]
fn fig9_surface_drag_free(b: divan::Bencher) {
    let (spec, o) = (fig9(), OdeOptions::default());
    b.bench(|| constant_efh_surface(divan::black_box(&spec), &o).expect("design").edge_x_m());
}

#[divan::bench]
fn fig9_surface_with_drag(b: divan::Bencher) {
    let spec = DragEfhSurfaceSpec { base: fig9(), conditions: Conditions::default(), pop_m_s: 0.0 };
    let o = DragSurfaceOptions::default();
    b.bench(|| constant_efh_surface_with_drag(divan::black_box(&spec), &o).expect("design").shots());
}
