//! Where the window's frame time goes: measured every frame, shown in the "Performance"
//! section and printed by `--report-fps`.

/// Where a frame's time goes (exponential moving averages), ms.
#[derive(Clone, Copy, Debug, Default)]
pub struct FrameBudget {
    /// Reading the worker's record (snapshots and plot rows).
    pub simulation_ms: f64,
    /// The side panels (controls, analyses).
    pub panels_ms: f64,
    /// The plots.
    pub plots_ms: f64,
    /// The 3D view (scene build and render submission).
    pub view_ms: f64,
    /// eframe's CPU time of a frame (our UI code, egui's tessellation and the paint's
    /// submission; without waiting for the surface), as eframe reports it.
    pub cpu_ms: f64,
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

    /// Our own UI code: the worker's record, panels, plots, 3D view, ms.
    pub fn ui_ms(&self) -> f64 {
        self.simulation_ms + self.panels_ms + self.plots_ms + self.view_ms
    }

    /// egui's tessellation and paint submission (eframe's CPU time less our UI code), ms.
    pub fn egui_paint_ms(&self) -> f64 {
        (self.cpu_ms - self.ui_ms()).max(0.0)
    }

    /// Rasterising and presenting: the rest of the frame interval, ms. On a software
    /// rasteriser (lavapipe) this is where the pixels are shaded.
    pub fn present_ms(&self) -> f64 {
        (self.frame_ms - self.ui_ms() - self.egui_paint_ms()).max(0.0)
    }

    /// The parts as (message ID of the name, ms), in frame order.
    pub fn parts(&self) -> [(&'static str, f64); 6] {
        [
            ("budget-simulation", self.simulation_ms),
            ("budget-panels", self.panels_ms),
            ("budget-plots", self.plots_ms),
            ("tab-3d-view", self.view_ms),
            ("budget-egui", self.egui_paint_ms()),
            ("budget-present", self.present_ms()),
        ]
    }

    /// The budget as one line.
    pub fn line(&self) -> String {
        let parts: Vec<String> = self
            .parts()
            .iter()
            .map(|(name, ms)| format!("{} {ms:.1}", crate::i18n::tr(name)))
            .collect();
        format!("frame {:.1} ms = {}", self.frame_ms, parts.join(" + "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_parts_add_up_to_the_frame() {
        let b = FrameBudget {
            simulation_ms: 0.5,
            panels_ms: 1.0,
            plots_ms: 2.0,
            view_ms: 1.5,
            cpu_ms: 8.0,
            frame_ms: 25.0,
        };
        assert_eq!(b.egui_paint_ms(), 3.0);
        assert_eq!(b.present_ms(), 17.0);
        let sum: f64 = b.parts().iter().map(|p| p.1).sum();
        assert!((sum - b.frame_ms).abs() < 1e-12);
        assert!(
            b.line()
                .starts_with("frame 25.0 ms = simulation read 0.5 + panels 1.0")
        );
    }
}
