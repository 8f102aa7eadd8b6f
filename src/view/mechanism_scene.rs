//! The 3D scene of one instant of the mechanism: instanced boxes, cylinders and spheres built
//! from a [`Snapshot`] and the planar [`Layout`] (side view in x–y, bearing axis along z), with
//! its HUD lines and colour legend. This is the only place that turns the domain into drawables.

use glam::{DVec2, Mat4, Quat, Vec3};

use super::overlays::{LayerColoring, Overlays};
use crate::model::Preset;
use crate::render::mesh::MeshKind;
use crate::render::scene::{Instance, Legend, Scene};
use crate::sim::Snapshot;
use crate::sim::layout::{Chain, Layout, rotate};

const CFC: [f32; 4] = [0.045, 0.05, 0.055, 1.0];
const CFC_FLAP: [f32; 4] = [0.06, 0.065, 0.075, 1.0];
const MFC: [f32; 4] = [0.75, 0.36, 0.09, 1.0];
const STEEL: [f32; 4] = [0.55, 0.57, 0.6, 1.0];
const FRAME: [f32; 4] = [0.28, 0.3, 0.34, 1.0];
const GROUND: [f32; 4] = [0.6, 0.62, 0.64, 1.0];
const JOINT: [f32; 4] = [0.8, 0.8, 0.82, 1.0];
const TRACE: [f32; 4] = [0.1, 0.45, 0.9, 1.0];

/// Drawn thickness of the layers, m: the real 0.25/0.28 mm would be sub-pixel.
const DRAWN_PASSIVE_THICKNESS_M: f64 = 1.2e-3;
const DRAWN_ACTIVE_THICKNESS_M: f64 = 1.3e-3;
/// Height of the ground plate below B0, m.
const GROUND_Y_M: f32 = -0.135;

/// Blue → white → red for `v` in −1…1.
pub fn diverging(v: f64) -> [f32; 4] {
    let v = v.clamp(-1.0, 1.0) as f32;
    if v >= 0.0 {
        [1.0, 1.0 - 0.85 * v, 1.0 - 0.9 * v, 1.0]
    } else {
        [1.0 + 0.9 * v, 1.0 + 0.7 * v, 1.0, 1.0]
    }
}

fn mix(a: [f32; 4], b: [f32; 4], t: f32) -> [f32; 4] {
    let t = t.clamp(0.0, 1.0);
    [
        a[0] + (b[0] - a[0]) * t,
        a[1] + (b[1] - a[1]) * t,
        a[2] + (b[2] - a[2]) * t,
        1.0,
    ]
}

/// Collects instances.
#[derive(Default)]
struct Builder {
    out: Vec<Instance>,
}

impl Builder {
    fn push(
        &mut self,
        mesh: MeshKind,
        scale: Vec3,
        rotation: Quat,
        translation: Vec3,
        color: [f32; 4],
    ) {
        self.out.push(Instance {
            mesh,
            model: Mat4::from_scale_rotation_translation(scale, rotation, translation),
            color,
        });
    }

    /// A box from a to b in the side plane, offset along the left normal, with drawn
    /// thickness (in-plane) and width (along z) centred on z.
    fn slab(
        &mut self,
        a: DVec2,
        b: DVec2,
        offset: f64,
        thickness: f64,
        width: f64,
        color: [f32; 4],
    ) {
        let d = b - a;
        let len = d.length();
        if len <= 0.0 {
            return;
        }
        let angle = d.y.atan2(d.x);
        let n = DVec2::new(-d.y, d.x) / len;
        let c = 0.5 * (a + b) + offset * n;
        self.push(
            MeshKind::Cube,
            Vec3::new(len as f32, thickness as f32, width as f32),
            Quat::from_rotation_z(angle as f32),
            Vec3::new(c.x as f32, c.y as f32, 0.0),
            color,
        );
    }

    /// A cylinder along z at a side-plane point.
    fn pin(&mut self, p: DVec2, radius: f32, length: f32, z: f32, color: [f32; 4]) {
        self.push(
            MeshKind::Cylinder,
            Vec3::new(2.0 * radius, 2.0 * radius, length),
            Quat::IDENTITY,
            Vec3::new(p.x as f32, p.y as f32, z),
            color,
        );
    }
}

/// World-frame pose of a chain: element start nodes, centre joints and end tip.
struct ChainPose {
    /// Per element: start node, centre joint, end node (world).
    elements: Vec<(DVec2, DVec2, DVec2)>,
}

fn chain_pose(chain: &Chain, bends: &[f64], body_angle: f64) -> ChainPose {
    let (links, tip) = chain.pose(bends);
    let to_world = |p: DVec2| rotate(p, body_angle);
    let mut elements = Vec::with_capacity(links.len());
    let mut start = chain.clamp_m;
    for (k, (joint, _)) in links.iter().enumerate() {
        let end = match links.get(k + 1) {
            Some((next_joint, next_angle)) => {
                *next_joint - 0.5 * chain.elements[k + 1].length_m * rotate(DVec2::X, *next_angle)
            }
            None => tip,
        };
        elements.push((to_world(start), to_world(*joint), to_world(end)));
        start = end;
    }
    ChainPose { elements }
}

/// The scene of `snap`. `trace` holds earlier flap angles (rad, oldest first) for the trace.
pub fn build_scene(
    preset: &Preset,
    layout: &Layout,
    snap: &Snapshot,
    trace: &[f64],
    overlays: &Overlays,
) -> Scene {
    let mut b = Builder::default();
    let phi = snap.flap_angle_rad;
    let f = &preset.flap;
    let a = &preset.actuator;
    let width_p = a.passive_width_m;
    let width_a = a.active_width_m;
    let bearing_z = 0.5 * f.width_m as f32 + 0.012;

    // Ground plate, bearing posts with bearings at B0, and the bracket holding A0.
    b.push(
        MeshKind::Cube,
        Vec3::new(0.56, 0.008, 0.2),
        Quat::IDENTITY,
        Vec3::new(0.02, GROUND_Y_M - 0.004, 0.0),
        GROUND,
    );
    // The post on the viewer's side is left out so the side view shows the joint B0.
    let h = -GROUND_Y_M;
    b.push(
        MeshKind::Cube,
        Vec3::new(0.016, h, 0.008),
        Quat::IDENTITY,
        Vec3::new(0.0, GROUND_Y_M + 0.5 * h, -bearing_z),
        FRAME,
    );
    for z in [-bearing_z, bearing_z] {
        b.pin(DVec2::ZERO, 0.009, 0.012, z, STEEL);
    }
    let a0 = layout.frame_chain.clamp_m;
    let bracket_h = (a0.y as f32 - GROUND_Y_M).max(0.0);
    b.push(
        MeshKind::Cube,
        Vec3::new(0.012, bracket_h + 0.006, 0.09),
        Quat::IDENTITY,
        Vec3::new(a0.x as f32 + 0.008, GROUND_Y_M + 0.5 * bracket_h, 0.0),
        FRAME,
    );
    b.slab(
        a0 + rotate(DVec2::new(-0.004, 0.0), layout.frame_chain.clamp_angle_rad),
        a0 + rotate(DVec2::new(0.004, 0.0), layout.frame_chain.clamp_angle_rad),
        0.0,
        0.006,
        0.085,
        FRAME,
    );

    // Flap: plate, shaft to the counterweight, counterweight sized by its mass (steel), clamp block.
    let flap_dir = rotate(DVec2::X, phi);
    b.slab(
        DVec2::ZERO,
        flap_dir * f.length_m,
        0.0,
        f.thickness_m.max(1.5e-3),
        f.width_m,
        CFC_FLAP,
    );
    let shaft_end = f.counterweight_position_m.min(-0.02) - 0.02;
    b.push(
        MeshKind::Cylinder,
        Vec3::new(0.005, 0.005, 2.0 * bearing_z + 0.02),
        Quat::IDENTITY,
        Vec3::ZERO,
        STEEL,
    );
    b.slab(DVec2::ZERO, flap_dir * shaft_end, 0.0, 0.004, 0.004, STEEL);
    if f.counterweight_mass_kg > 0.0 {
        let volume = f.counterweight_mass_kg / 7850.0;
        let d = (4.0 * volume / std::f64::consts::PI).cbrt(); // a cylinder as long as it is wide
        let c = flap_dir * f.counterweight_position_m;
        b.push(
            MeshKind::Cylinder,
            Vec3::new(d as f32, d as f32, d as f32),
            Quat::IDENTITY,
            Vec3::new(c.x as f32, c.y as f32, 0.0),
            STEEL,
        );
    }
    let clamp_b = rotate(layout.flap_chain.clamp_m, phi);
    b.slab(
        clamp_b - 0.005 * flap_dir,
        clamp_b + 0.005 * flap_dir,
        0.0015,
        0.006,
        0.08,
        FRAME,
    );

    // Actuators, element by element: passive layer and MFC layer as half-element boxes.
    let max_strain = 2.5e-4;
    let mut max_moment: f64 = 1e-9;
    let mut max_force: f64 = 1e-9;
    for k in 0..2 {
        max_moment = snap.moment_n_m[k]
            .iter()
            .fold(max_moment, |m, v| m.max(v.abs()));
        max_force = snap.traction_force_n[k]
            .iter()
            .fold(max_force, |m, v| m.max(v.abs()));
    }
    for (k, chain, body_angle) in [(0, &layout.frame_chain, 0.0), (1, &layout.flap_chain, phi)] {
        let pose = chain_pose(chain, &snap.bends_rad[k], body_angle);
        let side = -chain.mfc_sense();
        let mfc_offset = side * 0.5 * (DRAWN_PASSIVE_THICKNESS_M + DRAWN_ACTIVE_THICKNESS_M);
        for (j, (start, centre, end)) in pose.elements.iter().enumerate() {
            let el = &chain.elements[j];
            b.slab(
                *start,
                *centre,
                0.0,
                DRAWN_PASSIVE_THICKNESS_M,
                width_p,
                CFC,
            );
            b.slab(*centre, *end, 0.0, DRAWN_PASSIVE_THICKNESS_M, width_p, CFC);
            if el.active {
                let x4 = snap.extension_m[k][j];
                let color = match overlays.layer_coloring {
                    LayerColoring::Material => MFC,
                    LayerColoring::Voltage => {
                        let share =
                            (snap.voltage_v / preset.excitation.voltage_max_v.max(1.0)) as f32;
                        mix([0.16, 0.08, 0.03, 1.0], [1.0, 0.62, 0.12, 1.0], share)
                    }
                    LayerColoring::Strain => diverging(x4 / el.length_m / max_strain),
                };
                // Exaggerated extension: both halves stretched about the element centre.
                let stretch = 0.5 * f64::from(overlays.exaggeration - 1.0).max(-0.9) * x4;
                let grow = |from: DVec2, to: DVec2| -> DVec2 {
                    to + (to - from).normalize_or_zero() * stretch
                };
                b.slab(
                    grow(*end, *start),
                    *centre,
                    mfc_offset,
                    DRAWN_ACTIVE_THICKNESS_M,
                    width_a,
                    color,
                );
                b.slab(
                    *centre,
                    grow(*start, *end),
                    mfc_offset,
                    DRAWN_ACTIVE_THICKNESS_M,
                    width_a,
                    color,
                );
                if overlays.springs {
                    let load = snap.traction_force_n[k][j] / max_force;
                    b.slab(
                        *start,
                        *end,
                        mfc_offset + side * 2.0e-3,
                        0.8e-3,
                        4e-3,
                        diverging(load),
                    );
                }
            }
            let joint_color = if overlays.springs {
                diverging(snap.moment_n_m[k][j] / max_moment)
            } else {
                JOINT
            };
            let radius = if overlays.springs { 2.4e-3 } else { 1.4e-3 };
            b.pin(*centre, radius, width_p as f32 + 0.004, 0.0, joint_color);
        }
        if k == 0
            && let Some((_, _, tip)) = pose.elements.last()
        {
            b.pin(*tip, 2.2e-3, width_p as f32 + 0.01, 0.0, STEEL);
        }
    }

    let focus = focus_box(&b.out[1..], f.length_m, shaft_end);

    if overlays.trace {
        for (i, angle) in trace.iter().enumerate() {
            let p = rotate(DVec2::X, *angle) * f.length_m;
            let fade = (i + 1) as f32 / trace.len().max(1) as f32;
            let r = 1.6e-3 * (0.4 + 0.6 * fade);
            b.push(
                MeshKind::Sphere,
                Vec3::splat(2.0 * r),
                Quat::IDENTITY,
                Vec3::new(p.x as f32, p.y as f32, 0.5 * f.width_m as f32 + 0.003),
                mix([0.75, 0.85, 1.0, 1.0], TRACE, fade),
            );
        }
    }

    let numbers = format!(
        "t = {:7.3} s   U = {:6.1} V   φ = {:+7.2}°   f = {:.3} Hz",
        snap.time_s,
        snap.voltage_v,
        snap.flap_angle_rad.to_degrees(),
        snap.frequency_hz.max(if snap.cycle.is_some() {
            preset.excitation.frequency_hz
        } else {
            0.0
        }),
    );
    let numbers = crate::i18n::decimal_mark(numbers);
    let mut hud = vec![format!(
        "{numbers}   {}",
        match snap.cycle {
            Some((k, n)) =>
                crate::i18n::tr_args("hud-cycle", &[("k", k.to_string()), ("n", n.to_string())]),
            None => crate::i18n::tr("hud-input-off"),
        }
    )];
    if (overlays.exaggeration - 1.0).abs() > 1e-6 {
        hud.push(format!(
            "active-layer extension drawn ×{} (not to scale)",
            overlays.exaggeration
        ));
    }
    let legend = match overlays.layer_coloring {
        LayerColoring::Material => None,
        LayerColoring::Voltage => Some(Legend {
            title: "MFC voltage, V".into(),
            low: (0.0, [0.16, 0.08, 0.03, 1.0]),
            high: (preset.excitation.voltage_max_v, [1.0, 0.62, 0.12, 1.0]),
        }),
        LayerColoring::Strain => Some(Legend {
            title: "MFC strain x4/L, µm/m".into(),
            low: (-max_strain * 1e6, diverging(-1.0)),
            high: (max_strain * 1e6, diverging(1.0)),
        }),
    };
    Scene {
        instances: b.out,
        hud,
        legend,
        focus,
    }
}

/// How far the flap may swing either way that framing keeps in view, rad (the paper's largest
/// openings are about 25°).
const FRAMED_SWING_RAD: f64 = 0.5;

/// The box to frame: the mechanism without the ground plate (`parts`), grown to hold the flap's
/// tip (`flap_length_m`) and the shaft's end (`shaft_end_m`, negative) swung ±[`FRAMED_SWING_RAD`].
fn focus_box(parts: &[Instance], flap_length_m: f64, shaft_end_m: f64) -> Option<(Vec3, Vec3)> {
    let (mut lo, mut hi) = crate::render::scene::bounds(parts)?;
    for angle in [-FRAMED_SWING_RAD, FRAMED_SWING_RAD] {
        for r in [flap_length_m, shaft_end_m] {
            let p = rotate(DVec2::X, angle) * r;
            let p = Vec3::new(p.x as f32, p.y as f32, lo.z);
            lo = lo.min(p);
            hi = hi.max(p);
        }
    }
    Some((lo, hi))
}

/// Opacity of a ghost (a pinned run drawn over the current one).
pub const GHOST_ALPHA: f32 = 0.4;
/// The hue a ghost is tinted towards (linear RGB), so that it reads as "the other run".
const GHOST_TINT: [f32; 4] = [0.1, 0.3, 0.95, 1.0];

/// `scene`'s instances as a translucent, blue-tinted ghost to draw over another run. Parts that
/// coincide with the other run's (the ground, the posts) are hidden by its depth.
pub fn ghost(scene: Scene) -> Vec<Instance> {
    scene
        .instances
        .into_iter()
        .map(|i| {
            let c = mix(i.color, GHOST_TINT, 0.55);
            Instance {
                color: [c[0], c[1], c[2], GHOST_ALPHA],
                ..i
            }
        })
        .collect()
}
