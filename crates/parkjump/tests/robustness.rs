//! Nothing panics and nothing hangs on arbitrary input: every public entry
//! point returns `Ok` or a named `Err` for values drawn across and beyond
//! their valid ranges (NaN and infinities included).

use parkjump::analysis::landing::{efh_profile, LandingOptions};
use parkjump::design::jump::{design_jump, JumpSpec, Parent};
use parkjump::design::{constant_efh_surface, EfhSurfaceSpec, EfhTarget};
use parkjump::motion::flight::{fly, FlightOptions, Launch};
use parkjump::motion::slide::{slide, SlideOptions};
use parkjump::numerics::ode::OdeOptions;
use parkjump::surfaces::{MeasuredProfile, SmoothingOptions, StandardTakeoff, Tabletop};
use parkjump::Conditions;
use proptest::prelude::*;

/// Mostly ordinary values, sometimes wild ones.
fn num(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => lo..hi,
        1 => prop::num::f64::ANY,
        1 => Just(0.0),
    ]
}

fn conditions() -> impl Strategy<Value = Conditions> {
    (num(40.0, 120.0), num(0.0, 1.0), num(0.7, 1.3), num(0.0, 0.2), num(0.0, 0.1), num(-10.0, 10.0)).prop_map(
        |(m, cda, rho, mu, ld, w)| Conditions {
            mass_kg: m,
            cda_m2: cda,
            air_density_kg_m3: rho,
            friction: mu,
            lift_drag_ratio: ld,
            wind_x_m_s: w,
            ..Conditions::default()
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn flights_never_panic(c in conditions(), v in num(0.0, 30.0), t in num(-10.0, 40.0), pop in num(-3.0, 2.0),
                           h in num(0.0, 3.0), d in num(0.0, 15.0), l in num(5.0, 45.0)) {
        let table = Tabletop { lip_height_m: h, deck_m: d, landing_pitch_rad: l.to_radians(), landing_length_x_m: 60.0 };
        if let Ok(p) = table.profile() {
            let r = fly(&Launch::from_lip(v, t.to_radians()).with_pop(pop), &c, &p, &FlightOptions::default());
            if let Ok(f) = r {
                prop_assert!(f.landing.efh_m().is_finite() && f.landing.efh_m() >= 0.0);
            }
        }
    }

    #[test]
    fn slides_never_panic(c in conditions(), a in num(0.0, 40.0), len in num(1.0, 200.0), r in num(1.0, 40.0),
                          t in num(0.0, 40.0), v0 in num(0.0, 20.0)) {
        let geo = StandardTakeoff { approach_pitch_rad: a.to_radians(), approach_length_m: len, radius_m: r,
                                    takeoff_angle_rad: t.to_radians(), takeoff_length_m: 4.0 };
        if let Ok(p) = geo.profile() {
            if let Ok(s) = slide(&p, 0.0, v0, &c, &SlideOptions::default()) {
                prop_assert!(s.end_speed_m_s().is_finite());
            }
        }
    }

    #[test]
    fn measured_profiles_never_panic(pts in prop::collection::vec((num(-50.0, 50.0), num(-20.0, 20.0)), 0..60),
                                     w in num(0.1, 5.0)) {
        let mut pts = pts;
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let opts = SmoothingOptions { bandwidth_m: Some(w), ..SmoothingOptions::default() };
        if let Ok(p) = MeasuredProfile::fit(&pts, &opts) {
            let lo = parkjump::surfaces::Profile::x_start_m(&p);
            let _ = parkjump::surfaces::Profile::eval(&p, lo + 0.5);
            let _ = efh_profile(&p, 0.3, 0.0, &Conditions::drag_free(), lo + 0.1, lo + 3.0,
                                &LandingOptions { spacing_m: 0.5, ..LandingOptions::default() });
        }
    }

    #[test]
    fn efh_surfaces_never_panic(t in num(0.0, 60.0), h in num(0.0, 3.0), x in num(0.0, 60.0), y in num(-30.0, 5.0)) {
        let spec = EfhSurfaceSpec { takeoff_angle_rad: t.to_radians(), efh: EfhTarget::Constant(h), end_x_m: x,
                                    end_y_m: y, forward_to_x_m: None, gravity_m_s2: 9.81 };
        let _ = constant_efh_surface(&spec, &OdeOptions::default());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 16, ..ProptestConfig::default() })]

    #[test]
    fn designs_never_panic(slope in num(2.0, 40.0), len in num(5.0, 150.0), t in num(0.0, 40.0), h in num(0.0, 3.0),
                           pop in num(-2.6, 1.2)) {
        let spec = JumpSpec { parent: Parent::Slope { pitch_rad: slope.to_radians() }, approach_length_m: len,
                              takeoff_angle_rad: t.to_radians(), efh_m: h, design_pop_m_s: pop, ..JumpSpec::default() };
        if let Ok(d) = design_jump(&spec) {
            prop_assert!(d.build_sheet.iter().all(|r| r.snow_depth_m > -1e-6));
        }
    }
}
