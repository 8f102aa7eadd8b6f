//! The window's frame rate, and the software renderer's floor measured in the same run: with
//! `--report-fps` the window first draws nothing at all (the clear colour only) for
//! [`FLOOR_PHASE_S`], so the lab's rate can be stated as a share of what this machine's
//! compositor and rasteriser allow for an empty window of the same size, at the same moment.

use std::time::{Duration, Instant};

/// How long the empty-window phase lasts, s.
pub const FLOOR_PHASE_S: f64 = 2.0;

/// Frame counters: the recent rate (status bar), the empty-window floor and the lab's mean.
#[derive(Debug)]
pub struct FrameRate {
    /// Frames/s over the last second (status bar).
    pub recent: f64,
    recent_frames: u32,
    recent_since: Instant,
    /// End of the empty-window phase (None: no such phase).
    floor_until: Option<Instant>,
    floor_frames: u64,
    floor_started: Instant,
    floor_fps: Option<f64>,
    lab_frames: u64,
    lab_since: Instant,
}

impl FrameRate {
    /// Counters starting now; `measure_floor` starts with the empty-window phase.
    pub fn new(measure_floor: bool) -> Self {
        let now = Instant::now();
        Self {
            recent: 0.0,
            recent_frames: 0,
            recent_since: now,
            floor_until: measure_floor.then(|| now + Duration::from_secs_f64(FLOOR_PHASE_S)),
            floor_frames: 0,
            floor_started: now,
            floor_fps: None,
            lab_frames: 0,
            lab_since: now,
        }
    }

    /// Counts a frame; true while the empty-window phase lasts (draw nothing then).
    pub fn tick(&mut self) -> bool {
        let now = Instant::now();
        if let Some(until) = self.floor_until {
            if now < until {
                self.floor_frames += 1;
                return true;
            }
            let s = now.duration_since(self.floor_started).as_secs_f64();
            self.floor_fps = Some(self.floor_frames as f64 / s.max(1e-9));
            self.floor_until = None;
            self.lab_since = now;
            self.recent_since = now;
        }
        self.lab_frames += 1;
        self.recent_frames += 1;
        let since = now.duration_since(self.recent_since).as_secs_f64();
        if since >= 1.0 {
            self.recent = f64::from(self.recent_frames) / since;
            self.recent_frames = 0;
            self.recent_since = now;
        }
        false
    }

    /// The empty window's frames/s, once measured.
    pub fn floor_fps(&self) -> Option<f64> {
        self.floor_fps
    }

    /// The lab's mean frames/s since the empty-window phase ended (or since the start).
    pub fn lab_mean_fps(&self) -> f64 {
        self.lab_frames as f64 / self.lab_since.elapsed().as_secs_f64().max(1e-9)
    }

    /// The lines `--report-fps` prints.
    pub fn report(&self) -> Vec<String> {
        let mean = self.lab_mean_fps();
        let mut lines = vec![format!("frames/s: {mean:.1}")];
        if let Some(floor) = self.floor_fps {
            lines.push(format!(
                "empty window, same run (nothing drawn, first {FLOOR_PHASE_S} s): {floor:.1} frames/s; the lab draws {:.2} × that",
                mean / floor.max(1e-9)
            ));
        }
        lines
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_floor_phase_draws_nothing_then_the_lab_is_counted_on_its_own() {
        let mut r = FrameRate::new(true);
        assert!(r.tick(), "first frame is in the floor phase");
        r.floor_until = Some(Instant::now());
        assert!(!r.tick(), "the phase is over");
        assert!(r.floor_fps().is_some());
        assert_eq!(r.lab_frames, 1);
        assert_eq!(r.report().len(), 2);
        let mut plain = FrameRate::new(false);
        assert!(!plain.tick());
        assert_eq!(plain.report().len(), 1);
        assert!(plain.report()[0].starts_with("frames/s: "));
    }
}
