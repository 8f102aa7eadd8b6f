//! Where the window's frame time goes, shown by `--report-fps` and measured every frame.

/// Where a frame's time goes (exponential moving averages), ms.
#[derive(Clone, Copy, Debug, Default)]
pub struct FrameBudget {
    /// Reading the worker's record (snapshots and plot rows).
    pub simulation_ms: f64,
    /// The side panels (controls, analyses).
    pub panels_ms: f64,
    /// The plots.
    pub plots_ms: f64,
    /// The 3D view (scene build and render).
    pub view_ms: f64,
    /// Whole frame interval, including egui's paint and the present.
    pub frame_ms: f64,
}

impl FrameBudget {
    /// Exponential moving average: 0.9·old + 0.1·new (the first value as it is), ms.
    pub fn blend(old: f64, new: f64) -> f64 {
        if old == 0.0 {
            new
        } else {
            0.9 * old + 0.1 * new
        }
    }

    /// The budget as one line.
    pub fn line(&self) -> String {
        let rest =
            (self.frame_ms - self.simulation_ms - self.panels_ms - self.plots_ms - self.view_ms)
                .max(0.0);
        format!(
            "frame {:.1} ms = simulation read {:.1} + panels {:.1} + plots {:.1} + 3D {:.1} + paint/present {:.1}",
            self.frame_ms, self.simulation_ms, self.panels_ms, self.plots_ms, self.view_ms, rest
        )
    }
}
