//! FMU state as a record of what made it: the preset text, the parameters, the start time and
//! every input and communication step since the run was built. Restoring builds the run again
//! and replays the record — the model is deterministic, so the bodies, joints, the impulse
//! joint's warm start, the hysteresis and creep history and the estimate's companion come back
//! bit for bit (on the same binary; across CPU kinds to rounding, as every acmlab run). The
//! bytes are self-contained and versioned: a foreign, truncated or other FMU's string is
//! refused. Restoring costs a run up to the state's time (acmlab steps at 60–300× real time).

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
