//! Control of the flap's vibration: input shapers designed from a mode's frequency and damping
//! (closed forms, the extra-insensitive shapers' constraints, a specified-insensitivity band).
//! A discrete PID with its sensor and setpoint, and the linear loop analysis (margins,
//! bandwidth, step response, tuning). Pure numerics: the modes and the linearised plant come
//! from `sim`, the run layer puts the two together.

pub mod linear;
pub mod pid;
pub mod sensor;
pub mod setpoint;
pub mod shaping;
