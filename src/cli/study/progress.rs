//! A study's progress on standard error.

use std::io::IsTerminal;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

/// Progress: a bar with its ETA on a terminal, else a plain line every 10 % (cluster logs).
pub struct Progress {
    bar: Option<ProgressBar>,
    started: Instant,
    last_tenth: std::sync::atomic::AtomicUsize,
}

impl Progress {
    pub fn new(total: usize) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::new(total as u64);
            if let Ok(style) = ProgressStyle::with_template(
                "study [{bar:40}] {pos}/{len} points, {elapsed} elapsed, eta {eta}",
            ) {
                bar.set_style(style.progress_chars("=> "));
            }
            bar
        });
        Self {
            bar,
            started: Instant::now(),
            last_tenth: 0.into(),
        }
    }

    pub fn set(&self, done: usize, total: usize) {
        if let Some(bar) = &self.bar {
            bar.set_position(done as u64);
            return;
        }
        let tenth = done * 10 / total.max(1);
        if tenth
            > self
                .last_tenth
                .swap(tenth, std::sync::atomic::Ordering::Relaxed)
        {
            let elapsed = self.started.elapsed().as_secs_f64();
            let eta = elapsed * (total - done) as f64 / done.max(1) as f64;
            eprintln!(
                "study: {done}/{total} points ({}%), {elapsed:.1} s elapsed, eta {eta:.0} s",
                done * 100 / total.max(1)
            );
        }
    }

    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
