//! The `[shaper]` table of a preset: an input shaper on the command, designed for modes
//! given here or, by default, for the flap mode at the run's operating point.

use serde::{Deserialize, Serialize};

crate::named_enum! {
    /// The kind of input shaper (Singer & Seering; Singhose): a train of positive impulses
    /// whose convolution with the command leaves no (or little) residual vibration.
    pub enum ShaperKind ("shaper") {
        /// No shaper: the command as given.
        None = "none",
        /// Zero vibration: two impulses half a damped period apart.
        Zv = "zv",
        /// Modified zero vibration: three impulses over 3/4 of a damped period.
        Mzv = "mzv",
        /// Zero vibration and zero derivative: three impulses over one damped period.
        Zvd = "zvd",
        /// ZVD with a zero second derivative too: four impulses over 1.5 periods.
        Zvdd = "zvdd",
        /// Extra-insensitive: residual ≤ V_tol at the design frequency, zero on either side.
        Ei = "ei",
        /// Two-hump extra-insensitive: zero at the design frequency, humps of V_tol beside it.
        Ei2 = "ei2",
        /// Three-hump extra-insensitive.
        Ei3 = "ei3",
        /// Specified insensitivity: residual ≤ V_tol over a frequency band, the shortest such
        /// positive shaper.
        Si = "si",
    }
}

/// The `[shaper]` table (SI units). Absent or at its defaults it is not written back.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ShaperTable {
    /// Which shaper (default: none).
    pub kind: ShaperKind,
    /// Undamped natural frequencies f_n of the modes to shape, Hz (several: the shapers are
    /// convolved). Empty: the flap mode at the operating point.
    pub mode_hz: Vec<f64>,
    /// Damping ratio ζ of each mode (one value: for all). Empty: the flap mode's at the
    /// operating point.
    pub zeta: Vec<f64>,
    /// The residual vibration the insensitive shapers (ei, ei2, ei3, si) allow, as a share
    /// of the unshaped.
    pub vibration_tolerance: f64,
    /// Lower end of the band `si` holds the residual over, Hz (unset: the flap mode's lowest
    /// over the voltages the command passes through).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub band_low_hz: Option<f64>,
    /// Upper end of that band, Hz (unset: the flap mode's highest over those voltages).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub band_high_hz: Option<f64>,
}

impl Default for ShaperTable {
    /// No shaper; 5 % tolerance for the insensitive kinds (Singhose's usual value).
    fn default() -> Self {
        Self {
            kind: ShaperKind::None,
            mode_hz: Vec::new(),
            zeta: Vec::new(),
            vibration_tolerance: 0.05,
            band_low_hz: None,
            band_high_hz: None,
        }
    }
}

impl ShaperTable {
    /// Whether a shaper is on.
    pub fn is_active(&self) -> bool {
        self.kind != ShaperKind::None
    }

    /// True for no shaper at the default settings: not written into saved presets.
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }
}
