//! The panels of the window, one file each, and the widgets they share.

pub mod controls;
pub mod excitation;
pub mod measured;
pub mod mechanism;
pub mod params_table;
pub mod presets;
pub mod slider_keys;
pub mod transport;
pub mod vector_params;
pub mod widgets;

pub use controls::controls_ui;
pub use excitation::excitation_ui;
pub use measured::measured_ui;
pub use mechanism::mechanism_ui;
pub use presets::presets_ui;
pub use transport::{transport_keys, transport_ui};
