//! The progress bar of a long run (`envelope`, `design --for-envelope`): on
//! stderr, only once the run has taken [`PROGRESS_AFTER`], and never when
//! stderr is not a terminal, with `--quiet`, or with `--json` (a program
//! reading the JSON may read stderr too). The library reports its progress
//! through a callback and knows nothing of terminals.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// A run shorter than this shows no progress bar.
pub const PROGRESS_AFTER: Duration = Duration::from_secs(1);

/// Whether a run may draw its bar at all: not with `--quiet` or `--json`,
/// and only on a terminal.
pub fn may_show(quiet: bool, json: bool, stderr_is_terminal: bool) -> bool {
    !quiet && !json && stderr_is_terminal
}

/// A bar counting `total` steps of `what` ("cases", "designs").
pub struct Progress {
    bar: ProgressBar,
    started: Instant,
    shown: AtomicBool,
    enabled: bool,
}

impl Progress {
    /// A bar for this process's stderr, shown as [`may_show`] says.
    pub fn new(total: usize, what: &str, quiet: bool, json: bool) -> Self {
        Self::with(total, what, may_show(quiet, json, std::io::stderr().is_terminal()), Instant::now())
    }

    fn with(total: usize, what: &str, enabled: bool, started: Instant) -> Self {
        let bar = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template(&format!("{{bar:40}} {{pos}}/{{len}} {what}, {{eta}} left")) {
            bar.set_style(style);
        }
        Self { bar, started, shown: AtomicBool::new(false), enabled }
    }

    /// `n` more steps done; the bar appears once the run has taken [`PROGRESS_AFTER`].
    pub fn tick(&self, n: usize) {
        self.bar.inc(n as u64);
        if self.enabled && !self.shown.load(Ordering::Relaxed) && self.started.elapsed() > PROGRESS_AFTER {
            self.shown.store(true, Ordering::Relaxed);
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
        }
    }

    /// Whether the bar has been put on stderr.
    #[cfg(test)]
    fn shown(&self) -> bool {
        self.shown.load(Ordering::Relaxed)
    }

    /// Clears the bar (if it was drawn).
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bar_shows_only_on_a_terminal_without_quiet_or_json() {
        assert!(may_show(false, false, true));
        assert!(!may_show(true, false, true), "--quiet");
        assert!(!may_show(false, true, true), "--json");
        assert!(!may_show(false, false, false), "stderr is not a terminal");
    }

    #[test]
    fn the_bar_appears_only_after_a_second_and_only_when_enabled() {
        let long_ago = Instant::now().checked_sub(2 * PROGRESS_AFTER).unwrap_or_else(Instant::now);
        // A run that has just started: hidden, even when it may show.
        let p = Progress::with(10, "designs", true, Instant::now() + Duration::from_secs(3600));
        p.tick(1);
        assert!(!p.shown());
        // A long run: shown when enabled, never when not.
        let p = Progress::with(10, "designs", true, long_ago);
        p.tick(1);
        assert!(p.shown());
        p.finish();
        let p = Progress::with(10, "cases", false, long_ago);
        p.tick(5);
        assert!(!p.shown());
        assert_eq!(p.bar.position(), 5);
    }
}
