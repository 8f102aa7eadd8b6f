//! The FMU's variables and its `modelDescription.xml` (FMI 2.0, co-simulation).
//!
//! One input (`voltage`, V: one voltage drives both actuators, as in the CLI), the outputs (the
//! flap angle and rate in rad with display units in degrees, each actuator's free stroke, the
//! mechanical energy, the step's error estimate) and the parameters a user tunes (start values
//! from the preset, changeable before initialisation). Value references are fixed here; the
//! binary looks them up in [`variables`].

use crate::model::Preset;

/// The FMU's model identifier: the binary's name (`binaries/linux64/acmlab_flap.so`).
pub const MODEL_IDENTIFIER: &str = "acmlab_flap";

/// What a variable is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VariableKind {
    /// The input voltage.
    Input,
    /// A result.
    Output,
    /// A tunable parameter (before initialisation).
    Parameter,
}

/// One scalar variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Its name in the model description.
    pub name: &'static str,
    /// Its value reference.
    pub value_reference: u32,
    /// Input, output or parameter.
    pub kind: VariableKind,
    /// Whether it is a Boolean (else a Real).
    pub boolean: bool,
    /// Its unit (declared in the unit definitions), empty for none.
    pub unit: &'static str,
    /// The preset key a parameter sets (in the preset's units), empty otherwise.
    pub preset_key: &'static str,
    /// The start value (parameters and the input), in the variable's unit.
    pub start: f64,
    /// What it is.
    pub description: &'static str,
}

/// The input's value reference.
pub const VR_VOLTAGE: u32 = 0;
/// The flap angle's.
pub const VR_FLAP_ANGLE: u32 = 1;
/// The flap rate's.
pub const VR_FLAP_RATE: u32 = 2;
/// Actuator A's stroke.
pub const VR_STROKE_A: u32 = 3;
/// Actuator B's stroke.
pub const VR_STROKE_B: u32 = 4;
/// The mechanical energy's.
pub const VR_ENERGY: u32 = 5;
/// The error estimate's.
pub const VR_ERROR_ESTIMATE: u32 = 6;
/// The internal-excitation switch's (a Boolean).
pub const VR_INTERNAL_EXCITATION: u32 = 100;
/// The time step's (0: chosen by the tolerance).
pub const VR_TIME_STEP: u32 = 101;
/// The tolerance's.
pub const VR_TOLERANCE: u32 = 102;

/// The FMU's variables for `preset` (the parameters' start values from it), in the model
/// description's order.
pub fn variables(preset: &Preset) -> Vec<Variable> {
    let a = &preset.actuator;
    let real = |name, value_reference, kind, unit, description| Variable {
        name,
        value_reference,
        kind,
        boolean: false,
        unit,
        preset_key: "",
        start: 0.0,
        description,
    };
    let parameter = |name, value_reference, unit, preset_key, start, description| Variable {
        name,
        value_reference,
        kind: VariableKind::Parameter,
        boolean: false,
        unit,
        preset_key,
        start,
        description,
    };
    use VariableKind::{Input, Output};
    vec![
        real(
            "voltage",
            VR_VOLTAGE,
            Input,
            "V",
            "the voltage on both MFCs, held over each communication step (added to the preset's excitation with internal_excitation)",
        ),
        real(
            "flap_angle",
            VR_FLAP_ANGLE,
            Output,
            "rad",
            "the flap's angle from the horizontal, positive opening",
        ),
        real(
            "flap_rate",
            VR_FLAP_RATE,
            Output,
            "rad/s",
            "the flap's angular rate",
        ),
        real(
            "stroke_A",
            VR_STROKE_A,
            Output,
            "m",
            "actuator A's free stroke (d33 U L / t; one voltage drives both)",
        ),
        real(
            "stroke_B",
            VR_STROKE_B,
            Output,
            "m",
            "actuator B's free stroke (d33 U L / t; one voltage drives both)",
        ),
        real(
            "mechanical_energy",
            VR_ENERGY,
            Output,
            "J",
            "kinetic, elastic and gravitational (from the start) energy",
        ),
        real(
            "error_estimate",
            VR_ERROR_ESTIMATE,
            Output,
            "rad",
            "the flap angle's error estimate at the last instant the run and its companion at twice the step shared",
        ),
        Variable {
            name: "internal_excitation",
            value_reference: VR_INTERNAL_EXCITATION,
            kind: VariableKind::Parameter,
            boolean: true,
            unit: "",
            preset_key: "",
            start: 0.0,
            description: "run the preset's own excitation inside (the input adds to it), so that an FMU run equals `acmlab simulate`",
        },
        parameter(
            "time_step",
            VR_TIME_STEP,
            "s",
            "simulation.time_step_s",
            preset.simulation.time_step_s.unwrap_or(0.0),
            "the run's step; 0: the step the tolerance's cost model chooses (each communication step must be a whole number of it)",
        ),
        parameter(
            "tolerance",
            VR_TOLERANCE,
            "rad",
            "simulation.tolerance_deg",
            preset
                .simulation
                .tolerance_deg
                .unwrap_or(crate::model::params::DEFAULT_TOLERANCE_DEG)
                .to_radians(),
            "the flap angle's RMS error the step is chosen for",
        ),
        parameter(
            "counterweight_mass",
            103,
            "kg",
            "flap.counterweight_mass_kg",
            preset.flap.counterweight_mass_kg,
            "the counterweight on the flap's shaft",
        ),
        parameter(
            "passive_youngs_modulus",
            104,
            "Pa",
            "actuator.passive_youngs_modulus_pa",
            a.passive_youngs_modulus_pa,
            "E_p of the CFC layer",
        ),
        parameter(
            "active_youngs_modulus",
            105,
            "Pa",
            "actuator.active_youngs_modulus_pa",
            a.active_youngs_modulus_pa,
            "E_a of the MFC layer",
        ),
        parameter(
            "passive_damping_grade",
            106,
            "",
            "actuator.passive_damping_grade",
            a.passive_damping_grade,
            "D_p of Eq. 3",
        ),
        parameter(
            "active_damping_grade",
            107,
            "",
            "actuator.active_damping_grade",
            a.active_damping_grade,
            "D_a of Eq. 6",
        ),
        parameter(
            "d33",
            108,
            "m/V",
            "actuator.d33_m_per_v",
            a.d33_m_per_v,
            "the MFC's d33",
        ),
    ]
}

/// The GUID of an FMU of the preset text `preset_toml`: this acmlab's version and the text,
/// hashed — the binary computes it again from its resources and refuses another.
pub fn guid_of(preset_toml: &str) -> String {
    // FNV-1a, 64 bit, twice with different seeds: 128 bits for the GUID's 32 hex digits.
    let h = |seed: &str| {
        format!("{seed}{}{preset_toml}", env!("CARGO_PKG_VERSION"))
            .bytes()
            .fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
                (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
            })
    };
    let (a, b) = (h("acmlab-fmu-a"), h("acmlab-fmu-b"));
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `modelDescription.xml` of an FMU of `preset` (its text `preset_toml`, for the GUID), with
/// a default experiment of `stop_s` at `step_s`.
pub fn model_description(preset: &Preset, preset_toml: &str, stop_s: f64, step_s: f64) -> String {
    let vars = variables(preset);
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{MODEL_IDENTIFIER}\" guid=\"{}\" description=\"acmlab: a carbon-fibre flap driven by two piezo (MFC) bending actuators, a rapier3d multibody\" generationTool=\"acmlab {}\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n",
        guid_of(preset_toml),
        env!("CARGO_PKG_VERSION")
    ));
    x.push_str(&format!(
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>\n"
    ));
    x.push_str(concat!(
        "  <UnitDefinitions>\n",
        "    <Unit name=\"J\"><BaseUnit kg=\"1\" m=\"2\" s=\"-2\"/></Unit>\n",
        "    <Unit name=\"Pa\"><BaseUnit kg=\"1\" m=\"-1\" s=\"-2\"/></Unit>\n",
        "    <Unit name=\"V\"><BaseUnit kg=\"1\" m=\"2\" s=\"-3\" A=\"-1\"/></Unit>\n",
        "    <Unit name=\"kg\"><BaseUnit kg=\"1\"/></Unit>\n",
        "    <Unit name=\"m\"><BaseUnit m=\"1\"/><DisplayUnit name=\"mm\" factor=\"1000\"/><DisplayUnit name=\"um\" factor=\"1000000\"/></Unit>\n",
        "    <Unit name=\"m/V\"><BaseUnit kg=\"-1\" m=\"-1\" s=\"3\" A=\"1\"/></Unit>\n",
        "    <Unit name=\"rad\"><BaseUnit rad=\"1\"/><DisplayUnit name=\"deg\" factor=\"57.29577951308232\"/></Unit>\n",
        "    <Unit name=\"rad/s\"><BaseUnit s=\"-1\" rad=\"1\"/><DisplayUnit name=\"deg/s\" factor=\"57.29577951308232\"/></Unit>\n",
        "    <Unit name=\"s\"><BaseUnit s=\"1\"/></Unit>\n",
        "  </UnitDefinitions>\n",
        "  <LogCategories>\n",
        "    <Category name=\"logStatusError\" description=\"errors: a refused value, a wrong call\"/>\n",
        "    <Category name=\"logStatusDiscard\" description=\"a step the physics could not take\"/>\n",
        "    <Category name=\"logEvents\" description=\"what the FMU chose (the step)\"/>\n",
        "  </LogCategories>\n",
    ));
    x.push_str(&format!(
        "  <DefaultExperiment startTime=\"0\" stopTime=\"{stop_s}\" stepSize=\"{step_s}\"/>\n"
    ));
    x.push_str("  <ModelVariables>\n");
    for v in &vars {
        let (causality, variability, initial) = match v.kind {
            VariableKind::Input => ("input", "continuous", None),
            VariableKind::Output => ("output", "continuous", Some("calculated")),
            VariableKind::Parameter => ("parameter", "fixed", Some("exact")),
        };
        x.push_str(&format!(
            "    <ScalarVariable name=\"{}\" valueReference=\"{}\" causality=\"{causality}\" variability=\"{variability}\"{} description=\"{}\">\n",
            v.name,
            v.value_reference,
            initial.map_or(String::new(), |i| format!(" initial=\"{i}\"")),
            escape(v.description)
        ));
        let start = match v.kind {
            VariableKind::Output => String::new(),
            _ if v.boolean => format!(" start=\"{}\"", v.start != 0.0),
            _ => format!(" start=\"{}\"", crate::io::format_number(v.start)),
        };
        if v.boolean {
            x.push_str(&format!("      <Boolean{start}/>\n"));
        } else {
            let display = match v.unit {
                "rad" => " displayUnit=\"deg\"",
                "rad/s" => " displayUnit=\"deg/s\"",
                "m" => " displayUnit=\"um\"",
                _ => "",
            };
            let unit = if v.unit.is_empty() {
                String::new()
            } else {
                format!(" unit=\"{}\"", v.unit)
            };
            x.push_str(&format!("      <Real{unit}{display}{start}/>\n"));
        }
        x.push_str("    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.kind == VariableKind::Output)
        .map(|(i, _)| i + 1)
        .collect();
    // No output feeds through from the input: each depends on the state only.
    for i in &outputs {
        x.push_str(&format!(
            "      <Unknown index=\"{i}\" dependencies=\"\"/>\n"
        ));
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for i in &outputs {
        x.push_str(&format!("      <Unknown index=\"{i}\"/>\n"));
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}
