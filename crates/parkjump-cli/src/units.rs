//! Display units at the edge: `--units ft` shows lengths in feet and speeds
//! in mph in tables, CSV headers, figures and reports. JSON stays SI.

use parkjump_plot::Figure;

/// Metres per international foot.
pub const M_PER_FT: f64 = 0.3048;
/// mph per m/s (1 mile = 1609.344 m).
pub const MPH_PER_M_S: f64 = 3600.0 / 1609.344;

/// Lengths and speeds as a reader wants them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Display {
    /// Feet and mph instead of metres and m/s.
    pub ft: bool,
}

impl Display {
    /// A length in the display unit.
    pub fn len(self, m: f64) -> f64 {
        if self.ft {
            m / M_PER_FT
        } else {
            m
        }
    }
    /// The length unit's symbol.
    pub fn len_unit(self) -> &'static str {
        if self.ft {
            "ft"
        } else {
            "m"
        }
    }
    /// A speed in the display unit.
    pub fn speed(self, m_s: f64) -> f64 {
        if self.ft {
            m_s * MPH_PER_M_S
        } else {
            m_s
        }
    }
    /// The speed unit's symbol.
    pub fn speed_unit(self) -> &'static str {
        if self.ft {
            "mph"
        } else {
            "m/s"
        }
    }
    /// The speed unit as a CSV/JSON key suffix.
    pub fn speed_key(self) -> &'static str {
        if self.ft {
            "mph"
        } else {
            "m_s"
        }
    }
}

/// The figure with its axes in feet and mph: an axis whose label ends in
/// `(m)` is scaled to feet, `(m/s)` to mph; the labels say so.
pub fn figure_in(d: Display, mut f: Figure) -> Figure {
    if !d.ft {
        return f;
    }
    let factor = |label: &str| -> Option<(f64, String)> {
        if let Some(stem) = label.strip_suffix("(m)") {
            Some((1.0 / M_PER_FT, format!("{stem}(ft)")))
        } else {
            label.strip_suffix("(m/s)").map(|stem| (MPH_PER_M_S, format!("{stem}(mph)")))
        }
    };
    f.charts = f
        .charts
        .into_iter()
        .map(|c| {
            let (kx, xl) = factor(&c.x_label).unwrap_or((1.0, c.x_label.clone()));
            let (ky, yl) = factor(&c.y_label).unwrap_or((1.0, c.y_label.clone()));
            let mut c = c.scaled(kx, ky);
            c.x_label = xl;
            c.y_label = yl;
            c
        })
        .collect();
    f
}

#[cfg(test)]
mod tests {
    use super::*;
    use parkjump_plot::{Chart, Color};

    #[test]
    fn feet_and_mph() {
        let d = Display { ft: true };
        assert!((d.len(0.3048) - 1.0).abs() < 1e-12);
        assert!((d.speed(10.0) - 22.369).abs() < 1e-3);
        let c = Chart::new("", "x from the lip (m)", "speed (m/s)").line("v", vec![(3.048, 1.0)], Color::palette(0));
        let f = figure_in(d, Figure::new("t", "s", vec![c]));
        assert_eq!(f.charts[0].x_label, "x from the lip (ft)");
        assert_eq!(f.charts[0].y_label, "speed (mph)");
        let p = f.charts[0].series[0].points[0];
        assert!((p.0 - 10.0).abs() < 1e-9 && (p.1 - MPH_PER_M_S).abs() < 1e-12);
    }
}
