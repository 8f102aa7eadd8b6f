//! FMU state: a copy of the running model, and the record of what made it — the preset text,
//! the parameters, the start time and every input and communication step since the run was
//! built. In the process that took it, restoring puts the copy back (bodies, joints and the
//! impulse joint's warm start, the hysteresis and creep history, the estimate's companion: a
//! copy steps on bit for bit, `tests/sim_snapshot.rs`), whatever the state's time. Serialised,
//! the state is the record alone: restoring it builds the run again and replays the record —
//! the model is deterministic, so it comes back bit for bit too (on the same binary; across CPU
//! kinds to rounding, as every acmlab run), at the cost of a run up to the state's time (acmlab
//! steps at 60–300× real time). The bytes are self-contained and versioned: a foreign,
//! truncated or other FMU's string is refused.

use serde::{Deserialize, Serialize};

/// What the bytes start with: the format and its version.
const MAGIC: &str = "acmlab-fmu-state 1\n";

/// One thing that happened to a running instance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Event {
    /// The input was set, V.
    Input(f64),
    /// A communication step was taken, s.
    Step(f64),
}

/// An instance's state, as the record that made it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// The acmlab version that wrote it.
    pub acmlab_version: String,
    /// The GUID of the FMU it belongs to.
    pub guid: String,
    /// Whether the run had been built (after fmi2ExitInitializationMode).
    pub running: bool,
    /// Whether the instance was terminated.
    pub terminated: bool,
    /// The parameters as set, by value reference.
    pub values: Vec<(u32, f64)>,
    /// The input before the run was built, V.
    pub input_v: f64,
    /// fmi2SetupExperiment's start time, s.
    pub start_time_s: f64,
    /// What happened since the run was built, in order.
    pub events: Vec<Event>,
    /// The running model itself, where the state was taken in this process (not serialised).
    #[serde(skip)]
    pub live: Live,
}

/// A copy of the running model and its input, V; empty after deserialisation. Two states compare
/// by their records: the copy is what the record makes.
#[derive(Clone, Default)]
pub struct Live(pub Option<(Box<acmlab::run::stepper::Stepper>, f64)>);

impl PartialEq for Live {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for Live {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.is_some() {
            "Live(a copy)"
        } else {
            "Live(none)"
        })
    }
}

impl State {
    /// The state's bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = MAGIC.as_bytes().to_vec();
        // A record of plain numbers and strings always serialises.
        out.extend(serde_json::to_vec(self).unwrap_or_default());
        out
    }

    /// A state from bytes `to_bytes` wrote, for the FMU of `guid`; refused with the reason
    /// otherwise.
    pub fn from_bytes(bytes: &[u8], guid: &str) -> Result<Self, String> {
        let body = bytes.strip_prefix(MAGIC.as_bytes()).ok_or_else(|| {
            "the bytes are not an acmlab FMU state (or of another format version)".to_string()
        })?;
        let state: State = serde_json::from_slice(body)
            .map_err(|e| format!("the FMU state is damaged or cut off ({e})"))?;
        if state.guid != guid {
            return Err(format!(
                "the FMU state belongs to another FMU (GUID {}, this one {guid})",
                state.guid
            ));
        }
        Ok(state)
    }
}
