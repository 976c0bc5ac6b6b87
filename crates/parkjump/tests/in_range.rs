//! Property tests over the documented ranges (`parkjump::ranges`): for every
//! value inside its range each library entry point gives `Ok` with finite
//! numbers, or a named error whose message reads without NaN or a Rust type;
//! never a panic, never NaN in a result. (`robustness.rs` covers values
//! beyond the ranges.)

use parkjump::analysis::landing::{efh_profile, LandingOptions};
use parkjump::analysis::tabletop::analyze_tabletop;
use parkjump::design::jump::{design_jump, JumpSpec, Parent};
use parkjump::motion::flight::{fly, FlightOptions, Launch};
use parkjump::motion::slide::{slide, SlideOptions};
use parkjump::ranges::{self as r, Range};
use parkjump::surfaces::{MeasuredProfile, SmoothingOptions, StandardTakeoff, Tabletop};
use parkjump::Conditions;
use proptest::prelude::*;

/// A value anywhere in the range, ends included.
fn inside(range: Range) -> impl Strategy<Value = f64> {
    prop_oneof![8 => range.min..=range.max, 1 => Just(range.min), 1 => Just(range.max)]
}

fn conditions() -> impl Strategy<Value = Conditions> {
    (
        inside(r::MASS_KG),
        inside(r::CDA_M2),
        inside(r::AIR_DENSITY_KG_M3),
        inside(r::FRICTION),
        inside(r::LIFT_DRAG_RATIO),
    )
        .prop_map(|(m, cda, rho, mu, ld)| Conditions {
            mass_kg: m,
            cda_m2: cda,
            air_density_kg_m3: rho,
            friction: mu,
            lift_drag_ratio: ld,
            ..Conditions::default()
        })
}

/// An error is named and readable: no NaN, no Rust value, no 300-digit number.
fn readable(e: &parkjump::Error) -> Result<(), TestCaseError> {
    let m = e.to_string();
    prop_assert!(!m.contains("NaN") && !m.contains("Some(") && !m.contains(" { "), "unreadable error: {m}");
    prop_assert!(!m.split(|c: char| !c.is_ascii_digit()).any(|d| d.len() > 20), "a huge number in: {m}");
    Ok(())
}

fn finite(what: &str, v: f64) -> Result<(), TestCaseError> {
    prop_assert!(v.is_finite(), "{what} = {v}");
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn flights_in_range_are_finite(c in conditions(), v in inside(r::SPEED_M_S), t in inside(r::TAKEOFF_DEG),
                                   pop in inside(r::POP_M_S), side in inside(r::LATERAL_M_S),
                                   h in inside(r::LIP_HEIGHT_M), d in inside(r::DECK_M), l in inside(r::LANDING_DEG)) {
        let table = Tabletop { lip_height_m: h, deck_m: d, landing_pitch_rad: l.to_radians(), landing_length_x_m: 200.0 };
        match table.profile() {
            Err(e) => readable(&e)?,
            Ok(p) => {
                let launch = Launch { lateral_m_s: side, ..Launch::from_lip(v, t.to_radians()).with_pop(pop) };
                match fly(&launch, &c, &p, &FlightOptions::default()) {
                    Err(e) => readable(&e)?,
                    Ok(f) => {
                        let l = &f.landing;
                        for (n, x) in [("x", l.x_m), ("y", l.y_m), ("z", l.z_m), ("efh", l.efh_m()), ("speed", l.speed_m_s()),
                                       ("time", f.flight_time_s()), ("apex", f.apex().2), ("air", f.air_height_m(&p).map_err(|e| TestCaseError::fail(e.to_string()))?.0)] {
                            finite(n, x)?;
                        }
                        prop_assert!(l.efh_m() >= 0.0);
                    }
                }
            }
        }
    }

    #[test]
    fn slides_in_range_are_finite(c in conditions(), a in inside(r::SLOPE_DEG), len in inside(r::LENGTH_M),
                                  rad in inside(r::RADIUS_M), t in inside(r::TAKEOFF_DEG), lto in inside(r::TAKEOFF_LENGTH_M),
                                  v0 in inside(r::START_SPEED_M_S), step in inside(r::SPACING_M)) {
        let geo = StandardTakeoff { approach_pitch_rad: a.to_radians(), approach_length_m: len, radius_m: rad,
                                    takeoff_angle_rad: t.to_radians(), takeoff_length_m: lto };
        match geo.profile() {
            Err(e) => readable(&e)?,
            Ok(p) => match slide(&p, 0.0, v0, &c, &SlideOptions::default()) {
                Err(e) => readable(&e)?,
                Ok(s) => {
                    finite("end speed", s.end_speed_m_s())?;
                    finite("duration", s.duration_s())?;
                    if r::check_rows("spacing", step, s.last.s_m).is_ok() {
                        for q in s.samples_every_m(&p, step) {
                            for (n, x) in [("s", q.s_m), ("v", q.speed_m_s), ("radial", q.radial_accel_g), ("normal", q.normal_accel_g)] {
                                finite(n, x)?;
                            }
                        }
                    }
                }
            },
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 16, ..ProptestConfig::default() })]

    #[test]
    fn tabletop_analyses_in_range_are_finite(t in inside(r::TAKEOFF_DEG), h in inside(r::LIP_HEIGHT_M),
                                             d in inside(r::DECK_M), l in inside(r::LANDING_DEG),
                                             pop in inside(r::POP_M_S), crit in inside(r::EFH_M)) {
        let table = Tabletop { lip_height_m: h, deck_m: d, landing_pitch_rad: l.to_radians(), landing_length_x_m: 40.0 };
        let opts = LandingOptions { spacing_m: 1.0, criterion_m: crit, ..LandingOptions::default() };
        match analyze_tabletop(&table, t.to_radians(), pop, &Conditions::drag_free(), &opts) {
            Err(e) => readable(&e)?,
            Ok(a) => {
                finite("knuckle deck", a.knuckle_efh_deck_m)?;
                finite("knuckle landing", a.knuckle_efh_landing_m)?;
                for s in &a.profile.stations {
                    for x in [s.takeoff_speed_m_s, s.efh_m, s.impact_speed_m_s, s.landing_angle_rad].into_iter().flatten() {
                        finite("station value", x)?;
                    }
                    prop_assert!(s.efh_m.is_some() || s.reason.is_some(), "a station without EFH says why");
                }
            }
        }
    }

    #[test]
    fn surveys_in_range_are_analysed_to_finite_stations(drop_m in 0.5f64..5.0, pitch in inside(r::LANDING_DEG),
                                                        noise in prop::collection::vec(-0.01f64..0.01, 41),
                                                        t in inside(r::TAKEOFF_DEG), w in inside(r::SMOOTHING_M)) {
        // A surveyed landing: a drop at the lip, then a slope, every 0.5 m with centimetre noise.
        let pts: Vec<(f64, f64)> = noise.iter().enumerate()
            .map(|(i, n)| { let x = 0.5 * i as f64; (x, -drop_m - x * pitch.to_radians().tan() + n) }).collect();
        let opts = SmoothingOptions { bandwidth_m: Some(w), ..SmoothingOptions::default() };
        match MeasuredProfile::fit(&pts, &opts) {
            Err(e) => readable(&e)?,
            Ok(p) => match efh_profile(&p, t.to_radians(), 0.0, &Conditions::drag_free(), 0.5, 20.0,
                                       &LandingOptions { spacing_m: 1.0, ..LandingOptions::default() }) {
                Err(e) => readable(&e)?,
                Ok(prof) => for s in &prof.stations {
                    for x in [s.takeoff_speed_m_s, s.efh_m, s.impact_speed_m_s].into_iter().flatten() {
                        finite("station value", x)?;
                    }
                },
            },
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 10, ..ProptestConfig::default() })]

    #[test]
    fn designs_in_range_are_finite(slope in inside(r::SLOPE_DEG), len in 20.0f64..200.0, t in inside(r::TAKEOFF_DEG),
                                   h in inside(r::EFH_M), pop in inside(r::POP_M_S)) {
        let spec = JumpSpec { parent: Parent::Slope { pitch_rad: slope.to_radians() }, approach_length_m: len,
                              takeoff_angle_rad: t.to_radians(), efh_m: h, design_pop_m_s: pop,
                              rider: Conditions::drag_free(), cda_range_m2: (0.0, 0.0), ..JumpSpec::default() };
        match design_jump(&spec) {
            Err(e) => readable(&e)?,
            Ok(d) => {
                for (n, x) in [("speed", d.design_speed_m_s), ("lip", d.lip_height_m), ("jump", d.jump_length_m),
                               ("snow", d.snow_area_m2), ("volume", d.snow_volume_m3), ("depth", d.max_snow_depth_m),
                               ("air", d.air_height_m), ("time", d.flight_time_s), ("bucket", d.bucket_radius_m)] {
                    finite(n, x)?;
                }
                for row in &d.build_sheet {
                    finite("build sheet", row.surface_y_m)?;
                    finite("build sheet", row.snow_depth_m)?;
                }
            }
        }
    }
}
