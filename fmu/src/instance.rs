//! One FMU instance: its preset (from the FMU's resources), the parameters set before
//! initialisation, the stepped run once initialised, and the calls FMI 2.0 allows in each
//! state. No global state: everything an instance knows is here.

use acmlab::fmu::description::{
    VR_ENERGY, VR_ERROR_ESTIMATE, VR_FLAP_ANGLE, VR_FLAP_RATE, VR_INTERNAL_EXCITATION, VR_STROKE_A,
    VR_STROKE_B, VR_TIME_STEP, VR_TOLERANCE,
};
use acmlab::fmu::{Variable, VariableKind, variables};
use acmlab::model::{Override, Preset};
use acmlab::run::stepper::Stepper;

use crate::ffi::{DISCARD, ERROR, Log, OK, Status};
use crate::state::{Event, Live, State};

/// Where an instance is in FMI 2.0's state machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// After fmi2Instantiate: parameters may be set.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    Initializing,
    /// Stepping.
    Running,
    /// After fmi2Terminate (or an error the instance cannot go on from).
    Terminated,
}

/// Slack of a communication point against the instance's time, s (importers accumulate
/// their time in floating point).
const TIME_SLACK_S: f64 = 1e-9;

/// One instance.
pub struct Instance {
    /// Its log.
    pub log: Log,
    /// Its phase.
    pub phase: Phase,
    preset_text: String,
    variables: Vec<Variable>,
    /// Parameter values as set (in the variables' units), by value reference.
    values: Vec<(u32, f64)>,
    input_v: f64,
    stepper: Option<Stepper>,
    start_time_s: f64,
    guid: String,
    /// The input when the run was built, V.
    initial_input_v: f64,
    /// What happened since the run was built (the FMU state's record).
    events: Vec<Event>,
}

impl Instance {
    /// An instance of the preset text `preset_text` (the FMU's resources), logging to `log`.
    pub fn new(log: Log, preset_text: String, guid: String) -> Result<Self, String> {
        let preset =
            acmlab::model::load::from_text_with(&preset_text, "resources/preset.toml", &[], &[])
                .map_err(|e| e.to_string())?;
        let variables = variables(&preset);
        let values = variables
            .iter()
            .filter(|v| v.kind == VariableKind::Parameter)
            .map(|v| (v.value_reference, v.start))
            .collect();
        Ok(Self {
            log,
            phase: Phase::Instantiated,
            preset_text,
            variables,
            values,
            input_v: 0.0,
            stepper: None,
            start_time_s: 0.0,
            guid,
            initial_input_v: 0.0,
            events: Vec::new(),
        })
    }

    fn variable(&self, vr: u32) -> Option<&Variable> {
        self.variables.iter().find(|v| v.value_reference == vr)
    }

    fn parameter(&self, vr: u32) -> f64 {
        self.values
            .iter()
            .find(|(r, _)| *r == vr)
            .map_or(f64::NAN, |(_, v)| *v)
    }

    /// fmi2SetupExperiment's start time.
    pub fn setup(&mut self, start_time_s: f64) -> Status {
        if !start_time_s.is_finite() {
            return self.log.error(
                ERROR,
                &format!(
                    "fmi2SetupExperiment: startTime = {start_time_s}: must be a finite number"
                ),
            );
        }
        self.start_time_s = start_time_s;
        OK
    }

    /// The preset with the parameters applied, validated.
    fn preset(&self) -> Result<Preset, String> {
        let mut typed = Vec::new();
        for v in self
            .variables
            .iter()
            .filter(|v| v.kind == VariableKind::Parameter && !v.preset_key.is_empty())
        {
            let value = self.parameter(v.value_reference);
            match v.value_reference {
                VR_TIME_STEP if value == 0.0 => continue,
                VR_TOLERANCE => typed.push(Override::float(v.preset_key, value.to_degrees())),
                _ => typed.push(Override::float(v.preset_key, value)),
            }
        }
        acmlab::model::load::from_text_with(&self.preset_text, "resources/preset.toml", &[], &typed)
            .map_err(|e| e.to_string())
    }

    /// fmi2ExitInitializationMode: builds the run (a bad parameter is refused here).
    pub fn initialise(&mut self) -> Status {
        let preset = match self.preset() {
            Ok(p) => p,
            Err(e) => {
                return self
                    .log
                    .error(ERROR, &format!("a parameter is out of range: {e}"));
            }
        };
        let internal = self.parameter(VR_INTERNAL_EXCITATION) != 0.0;
        match Stepper::new(&preset, internal) {
            Ok(mut s) => {
                if let Err(e) = s.set_input_v(self.input_v) {
                    return self.log.error(ERROR, &e);
                }
                self.log.log(
                    OK,
                    "logEvents",
                    &format!("the run steps at {} s", s.time_step_s()),
                );
                self.stepper = Some(s);
                self.phase = Phase::Running;
                self.initial_input_v = self.input_v;
                self.events.clear();
                OK
            }
            Err(e) => self
                .log
                .error(ERROR, &format!("the model cannot start: {e}")),
        }
    }

    /// fmi2SetReal of one variable.
    pub fn set_real(&mut self, vr: u32, value: f64) -> Status {
        let Some(v) = self.variable(vr).cloned() else {
            return self.log.error(
                ERROR,
                &format!("fmi2SetReal: no variable has value reference {vr}"),
            );
        };
        match v.kind {
            VariableKind::Input => {
                if let Some(s) = self.stepper.as_mut() {
                    if let Err(e) = s.set_input_v(value) {
                        return self.log.error(ERROR, &format!("{}: {e}", v.name));
                    }
                    self.events.push(Event::Input(value));
                } else {
                    let (lo, hi) = acmlab::run::stepper::INPUT_RANGE_V;
                    if !(value.is_finite() && (lo..=hi).contains(&value)) {
                        return self.log.error(
                            ERROR,
                            &format!("{} = {value}: must be within {lo} … {hi} V", v.name),
                        );
                    }
                }
                self.input_v = value;
                OK
            }
            VariableKind::Parameter if v.boolean => self.log.error(
                ERROR,
                &format!("{} is a Boolean: set it with fmi2SetBoolean", v.name),
            ),
            VariableKind::Parameter => {
                if self.phase == Phase::Running || self.phase == Phase::Terminated {
                    return self.log.error(
                        ERROR,
                        &format!(
                            "{}: a parameter is set before fmi2ExitInitializationMode, not after",
                            v.name
                        ),
                    );
                }
                if !value.is_finite() {
                    return self.log.error(
                        ERROR,
                        &format!("{} = {value}: must be a finite number", v.name),
                    );
                }
                if let Some(slot) = self.values.iter_mut().find(|(r, _)| *r == vr) {
                    slot.1 = value;
                }
                OK
            }
            VariableKind::Output => self
                .log
                .error(ERROR, &format!("{} is an output: it cannot be set", v.name)),
        }
    }

    /// fmi2SetBoolean of one variable.
    pub fn set_boolean(&mut self, vr: u32, value: bool) -> Status {
        match self.variable(vr) {
            Some(v) if v.boolean => {
                if self.phase == Phase::Running || self.phase == Phase::Terminated {
                    return self.log.error(
                        ERROR,
                        &format!(
                            "{}: a parameter is set before fmi2ExitInitializationMode, not after",
                            v.name
                        ),
                    );
                }
                if let Some(slot) = self.values.iter_mut().find(|(r, _)| *r == vr) {
                    slot.1 = if value { 1.0 } else { 0.0 };
                }
                OK
            }
            _ => self.log.error(
                ERROR,
                &format!("fmi2SetBoolean: no Boolean has value reference {vr}"),
            ),
        }
    }

    /// fmi2GetReal of one variable.
    pub fn get_real(&self, vr: u32) -> Result<f64, Status> {
        let Some(v) = self.variable(vr) else {
            return Err(self.log.error(
                ERROR,
                &format!("fmi2GetReal: no variable has value reference {vr}"),
            ));
        };
        if v.boolean {
            return Err(self.log.error(
                ERROR,
                &format!("{} is a Boolean: get it with fmi2GetBoolean", v.name),
            ));
        }
        match v.kind {
            VariableKind::Input => Ok(self.input_v),
            VariableKind::Parameter => Ok(self.parameter(vr)),
            VariableKind::Output => {
                let Some(s) = self.stepper.as_ref() else {
                    // Before the run is built the outputs are those of the state at rest: 0.
                    return Ok(0.0);
                };
                let o = s.outputs();
                Ok(match vr {
                    VR_FLAP_ANGLE => o.flap_angle_rad,
                    VR_FLAP_RATE => o.flap_rate_rad_s,
                    VR_STROKE_A | VR_STROKE_B => o.stroke_m,
                    VR_ENERGY => o.mechanical_energy_j,
                    VR_ERROR_ESTIMATE => o.error_estimate_deg.to_radians(),
                    _ => f64::NAN,
                })
            }
        }
    }

    /// fmi2GetBoolean of one variable.
    pub fn get_boolean(&self, vr: u32) -> Result<bool, Status> {
        match self.variable(vr) {
            Some(v) if v.boolean => Ok(self.parameter(vr) != 0.0),
            _ => Err(self.log.error(
                ERROR,
                &format!("fmi2GetBoolean: no Boolean has value reference {vr}"),
            )),
        }
    }

    /// The instance's time, s.
    pub fn time_s(&self) -> f64 {
        self.start_time_s + self.stepper.as_ref().map_or(0.0, Stepper::time_s)
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, current_s: f64, step_s: f64) -> Status {
        if self.phase != Phase::Running {
            return self.log.error(
                ERROR,
                "fmi2DoStep before fmi2ExitInitializationMode or after fmi2Terminate",
            );
        }
        let now = self.time_s();
        if !(current_s.is_finite() && (current_s - now).abs() <= TIME_SLACK_S * now.abs().max(1.0))
        {
            return self.log.error(ERROR, &format!("fmi2DoStep: currentCommunicationPoint = {current_s} s, but the FMU is at {now} s"));
        }
        if !(step_s.is_finite() && step_s > 0.0) {
            return self.log.error(
                ERROR,
                &format!("fmi2DoStep: communicationStepSize = {step_s} s: must be positive"),
            );
        }
        if !self.events.iter().any(|e| matches!(e, Event::Step(_))) {
            let status = self.fit_step_to(step_s);
            if status != OK {
                return status;
            }
        }
        let Some(s) = self.stepper.as_mut() else {
            return ERROR;
        };
        match s.advance(step_s) {
            Ok(()) => {
                self.events.push(Event::Step(step_s));
                OK
            }
            Err(acmlab::run::stepper::StepperError::CommunicationStep(m)) => {
                self.log.error(ERROR, &m)
            }
            Err(e) => {
                self.log.log(
                    DISCARD,
                    "logStatusDiscard",
                    &format!("the step could not be taken: {e}"),
                );
                self.phase = Phase::Terminated;
                DISCARD
            }
        }
    }

    /// Before the first communication step: if `step_s` is not a whole number of the run's
    /// steps, the run is built again at the largest step under its own that divides it (an
    /// importer's fixed step then always fits; nothing has run yet, so nothing is lost).
    fn fit_step_to(&mut self, step_s: f64) -> Status {
        let Some(s) = self.stepper.as_ref() else {
            return ERROR;
        };
        let h = s.time_step_s();
        let n = step_s / h;
        if (n - n.round()).abs() <= 1e-6 * n.round().max(1.0) && n.round() >= 1.0 {
            return OK;
        }
        let fitted = step_s / (step_s / h).ceil();
        let preset = match self.preset() {
            Ok(p) => p,
            Err(e) => return self.log.error(ERROR, &e),
        };
        let options = acmlab::sim::SimOptions {
            time_step_s: fitted,
            ..acmlab::sim::SimOptions::from_preset(&preset)
        };
        let internal = self.parameter(VR_INTERNAL_EXCITATION) != 0.0;
        match Stepper::with_options(&preset, options, internal) {
            Ok(mut rebuilt) => {
                if let Err(e) = rebuilt.set_input_v(self.input_v) {
                    return self.log.error(ERROR, &e);
                }
                if self.log.debug {
                    self.log.log(OK, "logEvents", &format!("the run steps at {fitted} s, dividing the communication step of {step_s} s"));
                }
                self.stepper = Some(rebuilt);
                OK
            }
            Err(e) => self.log.error(
                ERROR,
                &format!("the model cannot start at {fitted} s steps: {e}"),
            ),
        }
    }

    /// The instance's state (fmi2GetFMUstate): the record that made it.
    pub fn snapshot(&self) -> State {
        State {
            acmlab_version: env!("CARGO_PKG_VERSION").to_string(),
            guid: self.guid.clone(),
            running: self.stepper.is_some(),
            terminated: self.phase == Phase::Terminated,
            values: self.values.clone(),
            input_v: if self.stepper.is_some() {
                self.initial_input_v
            } else {
                self.input_v
            },
            start_time_s: self.start_time_s,
            events: self.events.clone(),
            live: Live(
                self.stepper
                    .as_ref()
                    .map(|s| (Box::new(s.clone()), self.input_v)),
            ),
        }
    }

    /// Restores `state` (fmi2SetFMUstate): the parameters, and the run — its copy where the state
    /// holds one (taken in this process), else built again and its record replayed.
    pub fn restore(&mut self, state: &State) -> Status {
        if state.guid != self.guid {
            return self
                .log
                .error(ERROR, "fmi2SetFMUstate: the state belongs to another FMU");
        }
        self.values = state.values.clone();
        self.input_v = state.input_v;
        self.start_time_s = state.start_time_s;
        self.stepper = None;
        self.events.clear();
        self.phase = Phase::Instantiated;
        if let (true, Live(Some((stepper, input_v)))) = (state.running, &state.live) {
            self.stepper = Some((**stepper).clone());
            self.input_v = *input_v;
            self.initial_input_v = state.input_v;
            self.events = state.events.clone();
            self.phase = Phase::Running;
            self.log.log(
                OK,
                "logEvents",
                "fmi2SetFMUstate: the state's copy of the run put back",
            );
        } else if state.running {
            let s = self.initialise();
            if s != OK {
                return s;
            }
            let Some(stepper) = self.stepper.as_mut() else {
                return ERROR;
            };
            for e in &state.events {
                let replayed = match *e {
                    Event::Input(v) => stepper.set_input_v(v).map(|()| self.input_v = v),
                    Event::Step(h) => stepper.advance(h).map_err(|e| e.to_string()),
                };
                if let Err(m) = replayed {
                    return self.log.error(
                        ERROR,
                        &format!("fmi2SetFMUstate: the state does not replay ({m})"),
                    );
                }
            }
            self.events = state.events.clone();
            self.log.log(
                OK,
                "logEvents",
                &format!(
                    "fmi2SetFMUstate: the run built again and {} communication steps replayed",
                    state
                        .events
                        .iter()
                        .filter(|e| matches!(e, Event::Step(_)))
                        .count()
                ),
            );
        }
        if state.terminated {
            self.phase = Phase::Terminated;
        }
        OK
    }

    /// The FMU's GUID.
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// fmi2Reset: back to the instantiated state with the start values.
    pub fn reset(&mut self) -> Status {
        self.values = self
            .variables
            .iter()
            .filter(|v| v.kind == VariableKind::Parameter)
            .map(|v| (v.value_reference, v.start))
            .collect();
        self.input_v = 0.0;
        self.stepper = None;
        self.events.clear();
        self.phase = Phase::Instantiated;
        OK
    }
}
