//! How hard a landing is: equivalent fall height (Eq. 7), the energy bound
//! (Eq. 8), and the drag-free closed forms: Eq. 13 inverted (the speed
//! through a point), the energy height E(x, y), Eq. 14 for any landing,
//! Eq. 16 for the tabletop and Eq. 20's tangent for the constant-EFH surface.

/// Equivalent fall height h = v⊥²/2g (Eq. 7), m, from the in-plane landing
/// velocity (vx, vy) m/s and the surface tangent angle `surface_angle_rad`
/// (atan y_L', negative descending) at the landing point:
/// v⊥ = v_J sin(θ_J − θ_L), the velocity component normal to the snow.
pub fn efh_m(vx_m_s: f64, vy_m_s: f64, surface_angle_rad: f64, g_m_s2: f64) -> f64 {
    let v_perp = normal_speed_m_s(vx_m_s, vy_m_s, surface_angle_rad);
    v_perp * v_perp / (2.0 * g_m_s2)
}

/// Speed into the snow, m/s: the velocity component along the inward surface
/// normal (positive when moving into the snow).
pub fn normal_speed_m_s(vx_m_s: f64, vy_m_s: f64, surface_angle_rad: f64) -> f64 {
    // Outward normal n = (−sin θ_L, cos θ_L); into the snow is −v·n.
    vx_m_s * surface_angle_rad.sin() - vy_m_s * surface_angle_rad.cos()
}

/// Upper bound on the energy the rider absorbs at landing including the
/// tangential component, Eq. 8: ΔU ≤ [2 − (1−μ)²] m g h, in joules.
pub fn energy_bound_j(efh_m: f64, friction: f64, mass_kg: f64, g_m_s2: f64) -> f64 {
    (2.0 - (1.0 - friction).powi(2)) * mass_kg * g_m_s2 * efh_m
}

/// The Eq. 8 bound as an equivalent height, ΔU/(m g), m.
pub fn energy_bound_height_m(efh_m: f64, friction: f64) -> f64 {
    (2.0 - (1.0 - friction).powi(2)) * efh_m
}

/// Rise of the ramp line over (x, y): x tan θ_T − y, m, when a drag-free
/// no-pop jump from the lip can reach the point (x > 0, the point below the
/// ramp line, everything finite); `None` otherwise. The guard every
/// closed form of Eqs. 13–20 shares.
fn reachable_rise_m(x_m: f64, y_m: f64, takeoff_angle_rad: f64) -> Option<f64> {
    let rise = x_m * takeoff_angle_rad.tan() - y_m;
    (x_m.is_finite() && y_m.is_finite() && x_m > 0.0 && rise > 0.0 && rise.is_finite()).then_some(rise)
}

/// The energy height E = x² / (4 cos²θ_T (x tanθ_T − y)) − y, m, from its
/// parts (`rise` = x tanθ_T − y, `cos2_t` = cos²θ_T), unchecked: the landing
/// speed²/2g of the drag-free jump through (x, y). For the integrator of
/// Eq. 20, which floors `rise` in its trial stages.
pub(crate) fn energy_height_from_rise_m(x_m: f64, y_m: f64, rise_m: f64, cos2_t: f64) -> f64 {
    x_m * x_m / (4.0 * cos2_t * rise_m) - y_m
}

/// Eq. 13's path angle θ_J at (x, y) for the jump from the lip through it,
/// atan(2y/x − tanθ_T), rad (negative descending), unchecked.
pub(crate) fn path_angle_through_rad(x_m: f64, y_m: f64, tan_t: f64) -> f64 {
    (2.0 * y_m / x_m - tan_t).atan()
}

/// The energy height E(x, y) of Eqs. 14 and 20, m: the landing speed²/2g of
/// the drag-free no-pop jump from the lip (angle `takeoff_angle_rad`) through
/// (x, y); `None` where no such jump exists (see [`efh_eq14_m`]).
pub fn energy_height_m(x_m: f64, y_m: f64, takeoff_angle_rad: f64) -> Option<f64> {
    let rise = reachable_rise_m(x_m, y_m, takeoff_angle_rad)?;
    Some(energy_height_from_rise_m(x_m, y_m, rise, takeoff_angle_rad.cos().powi(2)))
}

/// Eq. 14: drag-free EFH of a landing at (x, y_L(x)) with surface slope
/// y_L'(x), for a no-pop takeoff at angle `takeoff_angle_rad` from the lip at
/// the origin: E sin²(θ_J − atan y'). Independent of g and of the takeoff
/// speed (which the point determines). `None` (never NaN) where no drag-free
/// path from the lip reaches the point (x ≤ 0, the point on or above the ramp
/// line y = x tan θ_T, or a non-finite input).
pub fn efh_eq14_m(x_m: f64, y_m: f64, slope: f64, takeoff_angle_rad: f64) -> Option<f64> {
    if !slope.is_finite() {
        return None;
    }
    let e = energy_height_m(x_m, y_m, takeoff_angle_rad)?;
    let s = (path_angle_through_rad(x_m, y_m, takeoff_angle_rad.tan()) - slope.atan()).sin();
    Some(e * s * s)
}

/// Eq. 13 inverted: the drag-free no-pop takeoff speed whose path passes
/// through (x, y), v₀ = √(g x² / (2 cos²θ (x tanθ − y))), m/s; `None` if the
/// point is unreachable (as [`efh_eq14_m`]) or g is not positive and finite.
pub fn takeoff_speed_through_m_s(x_m: f64, y_m: f64, takeoff_angle_rad: f64, g_m_s2: f64) -> Option<f64> {
    let rise = reachable_rise_m(x_m, y_m, takeoff_angle_rad)?;
    if !(g_m_s2.is_finite() && g_m_s2 > 0.0) {
        return None;
    }
    let c = takeoff_angle_rad.cos();
    Some((g_m_s2 * x_m * x_m / (2.0 * c * c * rise)).sqrt())
}

/// Eq. 20's tangent angle, rad: the angle atan(y') of the constant-EFH
/// surface of EFH `h_m` through (x, y), θ_J + asin √(h/E). `None` where no
/// jump reaches the point or h > E (no such surface passes through it).
pub fn eq20_tangent_angle_rad(x_m: f64, y_m: f64, h_m: f64, takeoff_angle_rad: f64) -> Option<f64> {
    let e = energy_height_m(x_m, y_m, takeoff_angle_rad)?;
    let r = h_m / e;
    (r.is_finite() && (0.0..=1.0).contains(&r))
        .then(|| path_angle_through_rad(x_m, y_m, takeoff_angle_rad.tan()) + r.sqrt().asin())
}

/// Eq. 16: the tabletop's drag-free EFH at landing distance `x_m`, m, for lip
/// height H, deck length D, landing pitch θ_L (positive descending) and
/// takeoff angle θ_T. At x = D this is the landing-side value; the deck-side
/// limit is [`tabletop_efh_eq16_deck_m`].
pub fn tabletop_efh_eq16_m(
    x_m: f64,
    lip_height_m: f64,
    deck_m: f64,
    landing_pitch_rad: f64,
    takeoff_angle_rad: f64,
) -> f64 {
    if x_m >= deck_m {
        let (tl, tt) = (landing_pitch_rad.tan(), takeoff_angle_rad.tan());
        let (cl, ct) = (landing_pitch_rad.cos(), takeoff_angle_rad.cos());
        cl * cl * (lip_height_m - deck_m * tl)
            + x_m * x_m * (landing_pitch_rad + takeoff_angle_rad).sin().powi(2)
                / (4.0 * ct * ct * (x_m * (tt + tl) + lip_height_m - deck_m * tl))
    } else {
        tabletop_efh_eq16_deck_m(x_m, lip_height_m, takeoff_angle_rad)
    }
}

/// Eq. 16, deck branch (x < D): H + x² tan²θ_T / (4(x tan θ_T + H)), m.
pub fn tabletop_efh_eq16_deck_m(x_m: f64, lip_height_m: f64, takeoff_angle_rad: f64) -> f64 {
    let tt = takeoff_angle_rad.tan();
    lip_height_m + x_m * x_m * tt * tt / (4.0 * (x_m * tt + lip_height_m))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::{Profile, Tabletop};

    #[test]
    fn eq16_equals_eq14_on_eq15() {
        // Eq. 16 is Eq. 14 applied to Eq. 15; agreement to rounding (1e-9 m)
        // over decks, heights and angles of Figs. 3–4.
        for &(h, d, tl, tt) in
            &[(1.0, 6.1, 30.0, 20.0), (2.0, 6.1, 30.0, 20.0), (1.5, 9.1, 10.0, 20.0), (1.5, 3.0, 30.0, 30.0)]
        {
            let t = Tabletop {
                lip_height_m: h,
                deck_m: d,
                landing_pitch_rad: f64::to_radians(tl),
                landing_length_x_m: 40.0,
            };
            let p = t.profile().unwrap();
            for i in 1..400 {
                let x = i as f64 * 0.1;
                if (x - d).abs() < 1e-9 {
                    continue;
                }
                let e14 = efh_eq14_m(x, p.height_m(x), p.slope(x), f64::to_radians(tt)).unwrap();
                let e16 = tabletop_efh_eq16_m(x, h, d, f64::to_radians(tl), f64::to_radians(tt));
                assert!((e14 - e16).abs() < 1e-9, "x={x}: Eq14 {e14} Eq16 {e16}");
            }
        }
    }

    #[test]
    fn eq7_vertical_drop_and_matched_angle() {
        // Falling straight down onto flat snow: h = v²/2g.
        assert!((efh_m(0.0, -5.0, 0.0, 9.81) - 25.0 / 19.62).abs() < 1e-12);
        // Landing exactly along the surface: zero.
        let a = -0.5f64;
        assert!(efh_m(10.0 * a.cos(), 10.0 * a.sin(), a, 9.81).abs() < 1e-12);
        // Eq. 8 with μ = 0 is exactly h (1 − 1 = 0 extra); μ = 0.12 adds 22.6 %.
        assert!((energy_bound_height_m(1.0, 0.0) - 1.0).abs() < 1e-15);
        assert!((energy_bound_height_m(1.0, 0.12) - 1.2256).abs() < 1e-12);
    }

    #[test]
    fn unreachable_points_are_none() {
        assert!(efh_eq14_m(0.0, -1.0, 0.0, 0.3).is_none());
        assert!(efh_eq14_m(5.0, 5.0, 0.0, 0.3).is_none());
        assert!(takeoff_speed_through_m_s(-1.0, -1.0, 0.3, 9.81).is_none());
    }

    #[test]
    fn closed_forms_share_one_guard_and_agree() {
        let t = 25f64.to_radians();
        // Unreachable or non-finite points: None from every closed form, never NaN.
        for (x, y) in [(0.0, -1.0), (-1.0, -1.0), (10.0, 10.0), (f64::NAN, -1.0), (10.0, f64::INFINITY)] {
            assert!(energy_height_m(x, y, t).is_none() && efh_eq14_m(x, y, -0.5, t).is_none());
            assert!(takeoff_speed_through_m_s(x, y, t, 9.81).is_none());
            assert!(eq20_tangent_angle_rad(x, y, 1.0, t).is_none());
        }
        assert!(takeoff_speed_through_m_s(10.0, -5.0, t, 0.0).is_none());
        assert!(efh_eq14_m(10.0, -5.0, f64::NAN, t).is_none());
        // E = v0²/2g − y with v0 from Eq. 13 inverted.
        let (x, y, g) = (12.0, -4.0, 9.81);
        let v0 = takeoff_speed_through_m_s(x, y, t, g).unwrap();
        assert!((energy_height_m(x, y, t).unwrap() - (v0 * v0 / (2.0 * g) - y)).abs() < 1e-12);
        // A surface along Eq. 20's tangent has EFH h there by Eq. 14.
        let a = eq20_tangent_angle_rad(x, y, 1.0, t).unwrap();
        assert!((efh_eq14_m(x, y, a.tan(), t).unwrap() - 1.0).abs() < 1e-12);
        // h > E: no member passes through the point.
        assert!(eq20_tangent_angle_rad(x, y, 1e3, t).is_none());
    }
}
