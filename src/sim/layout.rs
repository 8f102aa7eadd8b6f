//! Planar geometry of the mechanism (side view, SI): the actuator chains of pseudo-rigid-body
//! elements, their joint positions for given bend angles, and the mass of every link.
//! Pure math, shared by the rapier builder, the statics solver and the tests.

use glam::DVec2;

use crate::model::{Derived, Element, Preset};

/// Rotates `v` by `angle` rad (counter-clockwise).
pub fn rotate(v: DVec2, angle: f64) -> DVec2 {
    DVec2::from_angle(angle).rotate(v)
}

/// Mass, centre of mass and in-plane inertia of a rigid link, in the link's frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlanarMass {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Centre of mass in the link frame, m.
    pub com_m: DVec2,
    /// Moment of inertia about the z axis through the centre of mass, kg·m².
    pub inertia_kg_m2: f64,
}

impl PlanarMass {
    /// A point mass at `at`.
    pub fn point(mass_kg: f64, at: DVec2) -> Self {
        Self {
            mass_kg,
            com_m: at,
            inertia_kg_m2: 0.0,
        }
    }

    /// A uniform straight rod from `a` to `b`.
    pub fn rod(mass_kg: f64, a: DVec2, b: DVec2) -> Self {
        Self {
            mass_kg,
            com_m: 0.5 * (a + b),
            inertia_kg_m2: mass_kg * a.distance_squared(b) / 12.0,
        }
    }

    /// The two combined (parallel-axis theorem).
    pub fn combine(self, other: Self) -> Self {
        let m = self.mass_kg + other.mass_kg;
        if m <= 0.0 {
            return Self::default();
        }
        let com = (self.mass_kg * self.com_m + other.mass_kg * other.com_m) / m;
        let inertia = self.inertia_kg_m2
            + self.mass_kg * self.com_m.distance_squared(com)
            + other.inertia_kg_m2
            + other.mass_kg * other.com_m.distance_squared(com);
        Self {
            mass_kg: m,
            com_m: com,
            inertia_kg_m2: inertia,
        }
    }

    /// Inertia about `point` (z axis), kg·m².
    pub fn inertia_about(&self, point: DVec2) -> f64 {
        self.inertia_kg_m2 + self.mass_kg * self.com_m.distance_squared(point)
    }
}

/// One actuator: a chain of elements clamped to a body (the frame or the flap), running from the
/// clamp to the pin A. Each element bends at a joint at its centre (the condensed PRBM).
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    /// Short name, "A0A" or "AB".
    pub name: &'static str,
    /// Clamp point in the clamping body's frame, m.
    pub clamp_m: DVec2,
    /// Tangent at the clamp in the clamping body's frame, rad.
    pub clamp_angle_rad: f64,
    /// Free curvature κ0, 1/m (counter-clockwise positive along the chain).
    pub curvature_per_m: f64,
    /// The elements, clamp to pin.
    pub elements: Vec<Element>,
}

impl Chain {
    /// Unstressed bend angle of each element joint, κ0·L_j, rad.
    pub fn rest_bends_rad(&self) -> Vec<f64> {
        self.elements
            .iter()
            .map(|e| self.curvature_per_m * e.length_m)
            .collect()
    }

    /// +1 or −1: the sense in which an MFC extension bends the chain. The MFC sits on the
    /// convex side, so its extension increases |κ| (a straight actuator bends clockwise).
    pub fn mfc_sense(&self) -> f64 {
        if self.curvature_per_m > 0.0 {
            1.0
        } else {
            -1.0
        }
    }

    /// Length of each moving link: from joint k to joint k+1 (half of element k plus half of
    /// element k+1), the last from the last joint to the tip, m.
    pub fn link_lengths_m(&self) -> Vec<f64> {
        let n = self.elements.len();
        (0..n)
            .map(|k| {
                let next = if k + 1 < n {
                    0.5 * self.elements[k + 1].length_m
                } else {
                    0.0
                };
                0.5 * self.elements[k].length_m + next
            })
            .collect()
    }

    /// Mass of moving link k in its own frame (origin at joint k, x towards the next joint):
    /// each element's mass spread along its chord, split at its joint.
    pub fn link_mass(&self, k: usize) -> PlanarMass {
        let e = &self.elements[k];
        let half = 0.5 * e.length_m;
        let mut m = PlanarMass::rod(0.5 * e.mass_kg(), DVec2::ZERO, DVec2::new(half, 0.0));
        if let Some(next) = self.elements.get(k + 1) {
            let b = DVec2::new(half + 0.5 * next.length_m, 0.0);
            m = m.combine(PlanarMass::rod(
                0.5 * next.mass_kg(),
                DVec2::new(half, 0.0),
                b,
            ));
        }
        m
    }

    /// Mass of the clamped half of the first element, in the clamping body's frame.
    pub fn clamped_mass(&self) -> PlanarMass {
        let e = &self.elements[0];
        let dir = rotate(DVec2::X, self.clamp_angle_rad);
        PlanarMass::rod(
            0.5 * e.mass_kg(),
            self.clamp_m,
            self.clamp_m + 0.5 * e.length_m * dir,
        )
    }

    /// Joint positions and link angles for absolute bend angles `bends` (one per element),
    /// in the clamping body's frame: (joint k position, angle of link k), plus the tip.
    pub fn pose(&self, bends: &[f64]) -> (Vec<(DVec2, f64)>, DVec2) {
        let lengths = self.link_lengths_m();
        let mut p =
            self.clamp_m + 0.5 * self.elements[0].length_m * rotate(DVec2::X, self.clamp_angle_rad);
        let mut angle = self.clamp_angle_rad;
        let mut links = Vec::with_capacity(self.elements.len());
        for (k, len) in lengths.iter().enumerate() {
            angle += bends[k];
            links.push((p, angle));
            p += *len * rotate(DVec2::X, angle);
        }
        (links, p)
    }
}

/// The whole mechanism's planar layout and masses.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Actuator A0A, clamped to the frame.
    pub frame_chain: Chain,
    /// Actuator AB, clamped to the flap.
    pub flap_chain: Chain,
    /// Flap plate, clamp block and counterweight, in the flap frame (origin B0, x along the
    /// flap). The condensed model adds AB's clamped half element ([`Chain::clamped_mass`]).
    pub flap_mass: PlanarMass,
    /// Gravity, m/s² (acting along −y).
    pub gravity_m_s2: f64,
    /// The MFCs' thermal strain as a stroke-equivalent voltage, V, added to every held
    /// voltage (0 at the reference temperature; [`Derived::thermal_offset_v`]).
    pub thermal_offset_v: f64,
}

impl Layout {
    /// The layout a validated preset describes.
    pub fn new(preset: &Preset) -> Self {
        let derived = Derived::new(preset);
        let g = &preset.geometry;
        let frame_chain = Chain {
            name: "A0A",
            clamp_m: DVec2::from(g.frame_clamp_m),
            clamp_angle_rad: g.frame_clamp_angle_rad(),
            curvature_per_m: g.frame_actuator_curvature_per_m,
            elements: derived.elements.clone(),
        };
        let flap_chain = Chain {
            name: "AB",
            clamp_m: DVec2::from(g.flap_clamp_m),
            clamp_angle_rad: g.flap_clamp_angle_rad(),
            curvature_per_m: g.flap_actuator_curvature_per_m,
            elements: derived.elements.clone(),
        };
        let f = &preset.flap;
        let plate = PlanarMass::rod(f.mass_kg, DVec2::ZERO, DVec2::new(f.length_m, 0.0));
        let flap_mass = plate
            .combine(PlanarMass::point(f.clamp_mass_kg, flap_chain.clamp_m))
            .combine(PlanarMass::point(
                f.counterweight_mass_kg,
                DVec2::new(f.counterweight_position_m, 0.0),
            ));
        Self {
            frame_chain,
            flap_chain,
            flap_mass,
            gravity_m_s2: preset.environment.gravity_m_s2,
            thermal_offset_v: derived.thermal_offset_v,
        }
    }

    /// Distance between the two unstressed chain tips at φ = 0, m (0 for a consistent layout).
    pub fn rest_gap_m(&self) -> f64 {
        let (_, a1) = self.frame_chain.pose(&self.frame_chain.rest_bends_rad());
        let (_, a2) = self.flap_chain.pose(&self.flap_chain.rest_bends_rad());
        a1.distance(a2)
    }
}
