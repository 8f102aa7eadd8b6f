//! `acmlab params`: the preset and the derived spring/damper values (Table 2).

use acmlab::model::derived::NM_PER_RAD_TO_NMM_PER_DEG;
use acmlab::model::{Derived, Preset};

use super::common::{PresetArgs, load_preset};

/// Output format of `params`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Format {
    /// Human-readable: the preset as TOML, then the derived values.
    #[default]
    Table,
    /// Machine-readable JSON: {"preset": …, "derived": …}.
    Json,
}

#[derive(clap::Args, Debug)]
pub struct ParamsArgs {
    #[command(flatten)]
    preset: PresetArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

pub fn run(args: ParamsArgs) -> anyhow::Result<()> {
    let preset = load_preset(&args.preset, &[])?;
    let derived = Derived::new(&preset);
    match args.format {
        Format::Table => print!("{}", table_text(&preset, &derived)),
        Format::Json => println!(
            "{}",
            serde_json::to_string_pretty(&json(&preset, &derived))?
        ),
    }
    Ok(())
}

fn json(preset: &Preset, d: &Derived) -> serde_json::Value {
    let elements: Vec<serde_json::Value> = d
        .elements
        .iter()
        .map(|e| {
            serde_json::json!({
                "length_m": e.length_m,
                "active": e.active,
                "mass_kg": e.mass_kg(),
                "torsion_stiffness_n_m_per_rad": e.torsion_stiffness_n_m_per_rad,
                "torsion_damping_n_m_s_per_rad": e.torsion_damping_n_m_s_per_rad,
                "traction_stiffness_n_per_m": e.traction_stiffness_n_per_m,
                "traction_damping_n_s_per_m": e.traction_damping_n_s_per_m,
                "stroke_per_volt_m_per_v": e.stroke_per_volt_m_per_v,
                "condensed_stiffness_n_m_per_rad": e.condensed_stiffness_n_m_per_rad(d.layer_offset_m),
                "condensed_damping_n_m_s_per_rad": e.condensed_damping_n_m_s_per_rad(d.layer_offset_m),
            })
        })
        .collect();
    serde_json::json!({
        "preset": preset,
        "derived": {
            "layer_offset_m": d.layer_offset_m,
            "stroke_m": d.stroke_m,
            "table2": d.table2(),
            "elements": elements,
        }
    })
}

fn table_text(preset: &Preset, d: &Derived) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(s, "# preset (SI; the suffix of each key names its unit)");
    s.push_str(&preset.to_toml_string());
    let t = d.table2();
    let l0_mm = d.first_active().map_or(0.0, |e| e.length_m * 1e3);
    let _ = writeln!(
        s,
        "\n# derived, first active cell (L0 = {l0_mm:.1} mm), units of the paper's Table 2"
    );
    let rows = [
        (
            "torsion spring rigidity, each of 2 (Eq. 2)",
            t.torsion_rigidity_nmm_per_deg,
            "N·mm/°",
            None,
        ),
        (
            "torsion damping coefficient (Eq. 3)",
            t.torsion_damping_nmm_per_deg_s,
            "N·mm/(°/s)",
            None,
        ),
        (
            "traction spring rigidity k_l (Eq. 5)",
            t.traction_rigidity_n_per_mm,
            "N/mm",
            Some("16.700 (= 16,700)"),
        ),
        (
            "traction damping coefficient d_l (Eq. 6)",
            t.traction_damping_n_per_mm_s,
            "N/(mm/s)",
            Some("100"),
        ),
        (
            "linear motor stroke A_a (Eq. 12)",
            t.stroke_mm,
            "mm",
            Some("0.02"),
        ),
    ];
    let _ = writeln!(
        s,
        "{:<44} {:>12} {:<11} paper, Table 2",
        "quantity", "value", "unit"
    );
    for (name, v, unit, paper) in rows {
        let _ = writeln!(
            s,
            "{name:<44} {v:>12.5} {unit:<11} {}",
            paper.unwrap_or("(not legible)")
        );
    }
    let _ = writeln!(
        s,
        "layer offset e = (H_p + H_a)/2 = {:.3} mm; stroke at {} V",
        d.layer_offset_m * 1e3,
        preset.excitation.voltage_amplitude_v
    );
    let _ = writeln!(
        s,
        "\n# elements of one actuator, clamp → pin (condensed joint: K = E_p·I/L + k_l·e², C = d_θ/2 + d_l·e²)"
    );
    let _ = writeln!(
        s,
        "{:>3} {:>8} {:>7} {:>9} {:>14} {:>14} {:>16}",
        "j", "L mm", "active", "mass g", "K N·mm/°", "C N·mm·s/°", "stroke µm/kV"
    );
    for (j, e) in d.elements.iter().enumerate() {
        let _ = writeln!(
            s,
            "{:>3} {:>8.2} {:>7} {:>9.3} {:>14.4} {:>14.5} {:>16.3}",
            j + 1,
            e.length_m * 1e3,
            if e.active { "MFC" } else { "-" },
            e.mass_kg() * 1e3,
            e.condensed_stiffness_n_m_per_rad(d.layer_offset_m) * NM_PER_RAD_TO_NMM_PER_DEG,
            e.condensed_damping_n_m_s_per_rad(d.layer_offset_m) * NM_PER_RAD_TO_NMM_PER_DEG,
            e.stroke_per_volt_m_per_v * 1e9,
        );
    }
    s
}
