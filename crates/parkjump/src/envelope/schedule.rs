//! Start points per snow condition (the paper's Fig. 6 dilemma, Sec. III.B):
//! when no single approach length keeps every criterion over the friction
//! range, which start to use for which snow, and the fewest marked starts.

use super::jump::Approach;
use crate::error::Result;
use crate::sweep::Axis;
use serde::Serialize;

/// The approach lengths that pass for one friction.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrictionStarts {
    /// μ.
    pub friction: f64,
    /// Shortest and longest swept length of the widest run of lengths where
    /// every case passes, m (`None`: no swept length passes).
    pub approach_length_low_m: Option<f64>,
    /// See `approach_length_low_m`.
    pub approach_length_high_m: Option<f64>,
}

/// One marked start point and the snow it serves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StartBand {
    /// Lowest friction served.
    pub friction_low: f64,
    /// Highest friction served.
    pub friction_high: f64,
    /// Shortest approach that passes for every friction of the band, m.
    pub approach_length_low_m: f64,
    /// Longest approach that passes for every friction of the band, m.
    pub approach_length_high_m: f64,
    /// The start to mark: the middle swept length of that range, m.
    pub marked_approach_length_m: f64,
    /// Its height above the lip, m.
    pub marked_start_height_above_lip_m: f64,
}

/// The schedule.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StartSchedule {
    /// Per friction, lowest first.
    pub per_friction: Vec<FrictionStarts>,
    /// The fewest start points covering the frictions that have one, in
    /// friction order (a band per marked start).
    pub bands: Vec<StartBand>,
    /// True when one start serves every friction.
    pub single_start: bool,
    /// Frictions for which no swept approach length passes.
    pub frictions_without_start: Vec<f64>,
}

/// The widest run of consecutive passing indices, (first, last).
fn widest_run(pass: impl Iterator<Item = bool>) -> Option<(usize, usize)> {
    let mut best: Option<(usize, usize)> = None;
    let mut start: Option<usize> = None;
    let mut last = 0;
    for (i, ok) in pass.enumerate() {
        last = i;
        match (ok, start) {
            (true, None) => start = Some(i),
            (false, Some(s)) => {
                if best.is_none_or(|(a, b)| i - 1 - s > b - a) {
                    best = Some((s, i - 1));
                }
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        if best.is_none_or(|(a, b)| last - s > b - a) {
            best = Some((s, last));
        }
    }
    best
}

/// Builds the schedule from per-(friction, length) counts `(cases, passed)`,
/// indexed `friction + n_friction × length`.
///
/// Resolution: the swept grid (a length passes when every case at it
/// passes; between two grid lengths nothing is assumed). Each friction keeps
/// its widest passing run; then, going up in friction, a band grows while
/// the intersection of its runs is not empty (greedy, which gives the fewest
/// bands of consecutive frictions).
pub(crate) fn start_schedule(
    frictions: Axis,
    lengths: Axis,
    counts: &[(u32, u32)],
    approach: &Approach,
) -> Result<StartSchedule> {
    let nf = frictions.count;
    let runs: Vec<Option<(usize, usize)>> = (0..nf)
        .map(|i| {
            widest_run((0..lengths.count).map(|j| {
                let (n, p) = counts[i + nf * j];
                n > 0 && p == n
            }))
        })
        .collect();
    let per_friction = runs
        .iter()
        .enumerate()
        .map(|(i, r)| FrictionStarts {
            friction: frictions.value(i),
            approach_length_low_m: r.map(|r| lengths.value(r.0)),
            approach_length_high_m: r.map(|r| lengths.value(r.1)),
        })
        .collect();
    let mut bands = Vec::new();
    let mut without = Vec::new();
    let mut cur: Option<(usize, usize, (usize, usize))> = None;
    let close = |c: (usize, usize, (usize, usize)), bands: &mut Vec<StartBand>| -> Result<()> {
        let (f0, f1, (a, b)) = c;
        let mid = lengths.value((a + b) / 2);
        bands.push(StartBand {
            friction_low: frictions.value(f0),
            friction_high: frictions.value(f1),
            approach_length_low_m: lengths.value(a),
            approach_length_high_m: lengths.value(b),
            marked_approach_length_m: mid,
            marked_start_height_above_lip_m: approach.start_height_above_lip_m(mid)?,
        });
        Ok(())
    };
    for (i, r) in runs.iter().enumerate() {
        match (*r, cur) {
            (None, c) => {
                without.push(frictions.value(i));
                if let Some(c) = c {
                    close(c, &mut bands)?;
                }
                cur = None;
            }
            (Some(run), None) => cur = Some((i, i, run)),
            (Some(run), Some((f0, _, (a, b)))) => {
                let (lo, hi) = (a.max(run.0), b.min(run.1));
                if lo <= hi {
                    cur = Some((f0, i, (lo, hi)));
                } else {
                    close(cur.unwrap_or((f0, i, run)), &mut bands)?;
                    cur = Some((i, i, run));
                }
            }
        }
    }
    if let Some(c) = cur {
        close(c, &mut bands)?;
    }
    let single_start = bands.len() == 1 && without.is_empty();
    Ok(StartSchedule { per_friction, bands, single_start, frictions_without_start: without })
}

#[cfg(test)]
mod tests {
    use super::widest_run;

    #[test]
    fn widest_run_of_passing_lengths() {
        let r = |v: &[u8]| widest_run(v.iter().map(|&b| b == 1));
        assert_eq!(r(&[0, 1, 1, 0, 1, 1, 1]), Some((4, 6)));
        assert_eq!(r(&[1, 1, 0, 1]), Some((0, 1)));
        assert_eq!(r(&[0, 0]), None);
        assert_eq!(r(&[1]), Some((0, 0)));
    }
}
