//! Control of the flap's vibration: input shapers designed from a mode's frequency and damping
//! (closed forms, the extra-insensitive shapers' constraints, a specified-insensitivity band).
//! Pure numerics: the modes come from `sim`, the run layer puts the two together.

pub mod shaping;
