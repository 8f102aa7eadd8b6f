//! # acmlab — a lab for active compliant mechanisms
//!
//! A carbon-fibre flap driven by two piezo (MFC) bending actuators, modelled as chains of
//! pseudo-rigid-body two-layer cells (Mărgineanu et al.). The layers, each looking only down:
//!
//! - [`model`]: parameters with units (SI inside), loaded from `assets/*.toml` and validated;
//!   the derived spring/damper values of Eq. 2–6 and the stroke of Eq. 12.
//! - [`excitation`]: the input voltage signals (pulsating, step, sine, chirp).
//! - [`hysteresis`]: the MFC's hysteresis and creep (Prandtl–Ishlinskii) and its inverse.
//! - [`analytic`]: the exact 1-DOF solution of the active layer (Eq. 11–21, corrected).
//! - [`analysis`]: identification (free decay, harmonic fits) and run summaries.
//! - [`io`]: atomic output files and CSV tables; [`i18n`]: the window's words in English or
//!   German (Fluent) and numbers with the language's decimal mark.
//! - [`sim`]: the rapier3d multibody model (condensed or full cells), statics, recorder.
//! - [`view`]: turns a simulation state into a scene (instances, HUD, legend), frames, charts.
//! - [`render`]: wgpu meshes, instances, cameras, targets and the HUD band (no domain types).
//! - [`run`]: one run and the analyses asked of it (series, snapshots, summary, analogue,
//!   energies, the numerical-damping meter, the modes report) — the only caller of the
//!   simulation's stepping above [`sim`]; [`mod@bench`]: the speed and accuracy tables.
//! - [`sweep`], [`study`]: many runs — a frequency sweep; design studies over any preset keys
//!   (grid, Latin hypercube, Sobol, Morris screening), sharded and merged; [`fit`]: preset keys
//!   calibrated to a measured flap curve, with uncertainties.
//! - [`still`]: one rendered frame of a run at a simulated time (`render --still`, Python).
//! - [`app`]: the eframe window: panels, plots and the simulation worker.

pub mod analysis;
pub mod analytic;
pub mod app;
pub mod bench;
pub mod control;
pub mod excitation;
pub mod fit;
pub mod fmu;
pub mod hysteresis;
pub mod i18n;
pub mod io;
pub mod lessons;
pub mod model;
pub mod render;
pub mod run;
pub mod sim;
pub mod still;
pub mod study;
pub mod sweep;
pub mod view;
