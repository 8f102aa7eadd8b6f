//! Parameters of the mechanism with units (SI inside), loaded from `assets/*.toml`,
//! validated, and the spring/damper values derived from them (Eq. 2–6, 12).
//! Knows nothing of physics engines or graphics.

pub mod control;
pub mod damping;
pub mod derived;
pub mod key_reference;
pub mod keys;
pub mod load;
pub mod named_enum;
pub mod params;
pub mod scene;
pub mod shaper;
pub mod thermal;
pub mod validate;

pub use control::{ControlMode, ControlTable, SetpointKind};
pub use damping::{DampingModel, MaxwellBranch};
pub use derived::{Derived, Element, Table2};
pub use keys::KeyChange;
pub use load::{ModelError, Override, load, load_file, load_with};
pub use params::*;
pub use shaper::{ShaperKind, ShaperTable};
pub use validate::{
    MAX_SHAPED_MODES, MFC_VOLTAGE_RANGE_V, Problem, Rule, SHAPER_TOLERANCE_RANGE, validate,
};
