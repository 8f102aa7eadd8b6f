//! The damping laws beyond the paper's viscous grade, as the simulation steps them: Maxwell
//! branches (internal variables) on the layer springs, Rayleigh's mass-proportional forces on
//! the links, and Coulomb friction in the flap bearing. The stiffness-proportional part of
//! Rayleigh damping is a plain damper beside each spring and needs nothing here
//! ([`crate::model::Derived`]).

mod bearing_friction;
mod mass_proportional;
mod maxwell;

pub use bearing_friction::{BearingFriction, FrictionStep};
pub use mass_proportional::MassProportional;
pub use maxwell::{BranchStep, SpringLoad, SpringMemory};
