//! acmlab's mechanism as an FMI 2.0 co-simulation FMU: every `fmi2*` function of the standard
//! (FMPy resolves them all when it loads the binary), conversions only — the model steps
//! through `acmlab::run::stepper`, its variables and GUID come from `acmlab::fmu`.
//!
//! Every entry point catches panics (`fmi2Fatal` with a message, never an abort), checks its
//! pointers, and logs why it refuses a call; instances share nothing (each is its own
//! `Mutex<Instance>`), so several run in one process and from several threads. The model
//! exchange functions, FMU state, input and output derivatives and directional derivatives
//! are not provided (the model description says so): they log and return `fmi2Error`. FMU
//! state is the record that made it, replayed on restore (`state`).

// The entry points take the importer's raw pointers, checked before use; FMI's documentation
// of each function is the standard's.
#![allow(clippy::missing_safety_doc)]

mod ffi;
mod instance;
mod state;

use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;

use ffi::{Boolean, CallbackFunctions, ERROR, FATAL, Log, OK, Status, ValueReference};
use instance::{Instance, Phase};

type Component = *mut c_void;

/// `fmi2CoSimulation`.
const CO_SIMULATION: i32 = 1;

fn component<'a>(c: Component) -> Option<&'a Mutex<Instance>> {
    // SAFETY: a non-null component is one fmi2Instantiate returned (a leaked Box), until
    // fmi2FreeInstance.
    (!c.is_null()).then(|| unsafe { &*(c as *const Mutex<Instance>) })
}

/// Runs `f` on the instance `c`, a panic becoming `fmi2Fatal`.
fn with(c: Component, what: &str, f: impl FnOnce(&mut Instance) -> Status) -> Status {
    let Some(m) = component(c) else {
        return ERROR;
    };
    let mut guard = match m.lock() {
        Ok(g) => g,
        Err(poisoned) => poisoned.into_inner(),
    };
    match catch_unwind(AssertUnwindSafe(|| f(&mut guard))) {
        Ok(s) => s,
        Err(p) => {
            let why = p
                .downcast_ref::<String>()
                .map(String::as_str)
                .or_else(|| p.downcast_ref::<&str>().copied())
                .unwrap_or("a panic");
            guard.phase = Phase::Terminated;
            guard
                .log
                .error(FATAL, &format!("{what}: internal error ({why})"))
        }
    }
}

fn text(p: *const c_char) -> Option<String> {
    // SAFETY: a non-null fmi2String is a C string (the standard's contract).
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// The folder a `file:` URI names (percent-decoded).
fn path_of_uri(uri: &str) -> Option<std::path::PathBuf> {
    let rest = uri
        .strip_prefix("file://")
        .or_else(|| uri.strip_prefix("file:"))?;
    // file://host/path: only the local host (empty or localhost).
    let rest = rest.strip_prefix("localhost").unwrap_or(rest);
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(std::path::PathBuf::from(String::from_utf8(out).ok()?))
}

/// Like `with`, for the functions that are not provided.
fn unsupported(c: Component, name: &str) -> Status {
    with(c, name, |i| {
        i.log.error(
            ERROR,
            &format!(
                "{name} is not provided by this FMU (co-simulation only; see its model description)"
            ),
        )
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: *const c_char,
    fmu_type: i32,
    fmu_guid: *const c_char,
    fmu_resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: Boolean,
    logging_on: Boolean,
) -> Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: checked non-null; the importer's struct outlives the call (it is copied).
    let callbacks = unsafe { *functions };
    let name = text(instance_name).unwrap_or_else(|| "acmlab_flap".into());
    let mut log = Log::new(callbacks, &name);
    log.debug = logging_on != 0;
    let made = catch_unwind(AssertUnwindSafe(|| -> Result<Instance, String> {
        if fmu_type != CO_SIMULATION {
            return Err(
                "fmi2Instantiate: this FMU is for co-simulation only (fmuType = fmi2CoSimulation)"
                    .into(),
            );
        }
        let location = text(fmu_resource_location).ok_or(
            "fmi2Instantiate: fmuResourceLocation is NULL: the FMU needs its resources/preset.toml",
        )?;
        let folder = path_of_uri(&location).ok_or_else(|| {
            format!("fmi2Instantiate: fmuResourceLocation = {location}: expected a file: URI")
        })?;
        let preset_path = folder.join("preset.toml");
        let preset_text = std::fs::read_to_string(&preset_path).map_err(|e| {
            format!(
                "fmi2Instantiate: {}: cannot read ({e})",
                preset_path.display()
            )
        })?;
        let expected = acmlab::fmu::guid_of(&preset_text);
        match text(fmu_guid) {
            Some(g) if g == expected => {}
            Some(g) => {
                return Err(format!(
                    "fmi2Instantiate: GUID {g} is not this FMU's ({expected}): a model description of another FMU or version"
                ));
            }
            None => {
                return Err(format!(
                    "fmi2Instantiate: fmuGUID is NULL (this FMU's is {expected})"
                ));
            }
        }
        Instance::new(log.clone(), preset_text, expected)
    }));
    match made {
        Ok(Ok(i)) => Box::into_raw(Box::new(Mutex::new(i))) as Component,
        Ok(Err(m)) => {
            log.error(ERROR, &m);
            std::ptr::null_mut()
        }
        Err(_) => {
            log.error(FATAL, "fmi2Instantiate: internal error");
            std::ptr::null_mut()
        }
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
    if !c.is_null() {
        // SAFETY: the Box fmi2Instantiate leaked; the importer frees it once.
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Mutex<Instance>) }));
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Component,
    logging_on: Boolean,
    _n_categories: usize,
    _categories: *const *const c_char,
) -> Status {
    with(c, "fmi2SetDebugLogging", |i| {
        i.log.debug = logging_on != 0;
        OK
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Component,
    _tolerance_defined: Boolean,
    _tolerance: f64,
    start_time: f64,
    _stop_time_defined: Boolean,
    _stop_time: f64,
) -> Status {
    with(c, "fmi2SetupExperiment", |i| {
        if i.phase != Phase::Instantiated {
            return i.log.error(
                ERROR,
                "fmi2SetupExperiment after fmi2EnterInitializationMode",
            );
        }
        i.setup(start_time)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Component) -> Status {
    with(c, "fmi2EnterInitializationMode", |i| {
        if i.phase != Phase::Instantiated {
            return i.log.error(ERROR, "fmi2EnterInitializationMode twice");
        }
        i.phase = Phase::Initializing;
        OK
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Component) -> Status {
    with(c, "fmi2ExitInitializationMode", |i| {
        if i.phase != Phase::Initializing {
            return i.log.error(
                ERROR,
                "fmi2ExitInitializationMode without fmi2EnterInitializationMode",
            );
        }
        i.initialise()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Component) -> Status {
    with(c, "fmi2Terminate", |i| {
        i.phase = Phase::Terminated;
        OK
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Component) -> Status {
    with(c, "fmi2Reset", Instance::reset)
}

/// The importer's arrays as slices (empty for n = 0; None for a NULL array of n > 0).
unsafe fn slices<'a, A, B>(a: *const A, b: *mut B, n: usize) -> Option<(&'a [A], &'a mut [B])> {
    if n == 0 {
        return Some((&[], &mut []));
    }
    if a.is_null() || b.is_null() {
        return None;
    }
    // SAFETY: the importer passes arrays of n elements (the standard's contract).
    Some(unsafe {
        (
            std::slice::from_raw_parts(a, n),
            std::slice::from_raw_parts_mut(b, n),
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut f64,
) -> Status {
    with(c, "fmi2GetReal", |i| {
        // SAFETY: see slices.
        let Some((vr, value)) = (unsafe { slices(vr, value, n) }) else {
            return i.log.error(ERROR, "fmi2GetReal: a NULL array");
        };
        for (r, v) in vr.iter().zip(value.iter_mut()) {
            match i.get_real(*r) {
                Ok(x) => *v = x,
                Err(s) => return s,
            }
        }
        OK
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const f64,
) -> Status {
    with(c, "fmi2SetReal", |i| {
        // SAFETY: see slices (read only: the cast to mut is never written through).
        let Some((vr, value)) = (unsafe { slices(vr, value as *mut f64, n) }) else {
            return i.log.error(ERROR, "fmi2SetReal: a NULL array");
        };
        for (r, v) in vr.iter().zip(value.iter()) {
            let s = i.set_real(*r, *v);
            if s != OK {
                return s;
            }
        }
        OK
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut Boolean,
) -> Status {
    with(c, "fmi2GetBoolean", |i| {
        // SAFETY: see slices.
        let Some((vr, value)) = (unsafe { slices(vr, value, n) }) else {
            return i.log.error(ERROR, "fmi2GetBoolean: a NULL array");
        };
        for (r, v) in vr.iter().zip(value.iter_mut()) {
            match i.get_boolean(*r) {
                Ok(x) => *v = Boolean::from(x),
                Err(s) => return s,
            }
        }
        OK
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const Boolean,
) -> Status {
    with(c, "fmi2SetBoolean", |i| {
        // SAFETY: see slices (read only).
        let Some((vr, value)) = (unsafe { slices(vr, value as *mut Boolean, n) }) else {
            return i.log.error(ERROR, "fmi2SetBoolean: a NULL array");
        };
        for (r, v) in vr.iter().zip(value.iter()) {
            let s = i.set_boolean(*r, *v != 0);
            if s != OK {
                return s;
            }
        }
        OK
    })
}

/// Integer and String variables: this FMU has none, so only an empty call succeeds.
fn no_such(c: Component, name: &str, n: usize) -> Status {
    with(c, name, |i| {
        if n == 0 {
            OK
        } else {
            i.log.error(
                ERROR,
                &format!("{name}: this FMU has no variables of that type"),
            )
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Component,
    _vr: *const ValueReference,
    n: usize,
    _value: *mut i32,
) -> Status {
    no_such(c, "fmi2GetInteger", n)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Component,
    _vr: *const ValueReference,
    n: usize,
    _value: *const i32,
) -> Status {
    no_such(c, "fmi2SetInteger", n)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Component,
    _vr: *const ValueReference,
    n: usize,
    _value: *mut *const c_char,
) -> Status {
    no_such(c, "fmi2GetString", n)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Component,
    _vr: *const ValueReference,
    n: usize,
    _value: *const *const c_char,
) -> Status {
    no_such(c, "fmi2SetString", n)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Component,
    current: f64,
    step: f64,
    _no_set_prior: Boolean,
) -> Status {
    with(c, "fmi2DoStep", |i| i.do_step(current, step))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Component) -> Status {
    unsupported(c, "fmi2CancelStep")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: Component, _kind: i32, _value: *mut Status) -> Status {
    unsupported(c, "fmi2GetStatus")
}

/// `fmi2LastSuccessfulTime`.
const LAST_SUCCESSFUL_TIME: i32 = 2;
/// `fmi2Terminated`.
const TERMINATED: i32 = 3;

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: Component, kind: i32, value: *mut f64) -> Status {
    with(c, "fmi2GetRealStatus", |i| {
        if kind != LAST_SUCCESSFUL_TIME || value.is_null() {
            return i.log.error(
                ERROR,
                "fmi2GetRealStatus: only fmi2LastSuccessfulTime, into a non-NULL value",
            );
        }
        // SAFETY: checked non-null.
        unsafe { *value = i.time_s() };
        OK
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Component,
    _kind: i32,
    _value: *mut i32,
) -> Status {
    unsupported(c, "fmi2GetIntegerStatus")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Component,
    kind: i32,
    value: *mut Boolean,
) -> Status {
    with(c, "fmi2GetBooleanStatus", |i| {
        if kind != TERMINATED || value.is_null() {
            return i.log.error(
                ERROR,
                "fmi2GetBooleanStatus: only fmi2Terminated, into a non-NULL value",
            );
        }
        // SAFETY: checked non-null.
        unsafe { *value = Boolean::from(i.phase == Phase::Terminated) };
        OK
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Component,
    _kind: i32,
    _value: *mut *const c_char,
) -> Status {
    unsupported(c, "fmi2GetStringStatus")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Component,
    _vr: *const ValueReference,
    _n: usize,
    _order: *const i32,
    _value: *const f64,
) -> Status {
    unsupported(c, "fmi2SetRealInputDerivatives")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Component,
    _vr: *const ValueReference,
    _n: usize,
    _order: *const i32,
    _value: *mut f64,
) -> Status {
    unsupported(c, "fmi2GetRealOutputDerivatives")
}

/// An FMU state handed to the importer: a leaked box, until fmi2FreeFMUstate.
type StatePointer = *mut c_void;

fn state_ref<'a>(p: StatePointer) -> Option<&'a state::State> {
    // SAFETY: a non-null state pointer is one fmi2GetFMUstate or fmi2DeSerializeFMUstate made.
    (!p.is_null()).then(|| unsafe { &*(p as *const state::State) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, out: *mut StatePointer) -> Status {
    with(c, "fmi2GetFMUstate", |i| {
        if out.is_null() {
            return i.log.error(ERROR, "fmi2GetFMUstate: FMUstate is NULL");
        }
        let snapshot = i.snapshot();
        // SAFETY: checked non-null; an existing state there is ours and is overwritten in place.
        unsafe {
            match state_ref(*out) {
                Some(_) => *(*out as *mut state::State) = snapshot,
                None => *out = Box::into_raw(Box::new(snapshot)) as StatePointer,
            }
        }
        OK
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, s: StatePointer) -> Status {
    with(c, "fmi2SetFMUstate", |i| match state_ref(s) {
        Some(state) => {
            let state = state.clone();
            i.restore(&state)
        }
        None => i.log.error(ERROR, "fmi2SetFMUstate: FMUstate is NULL"),
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, s: *mut StatePointer) -> Status {
    with(c, "fmi2FreeFMUstate", |_| {
        // SAFETY: the importer hands back a pointer fmi2GetFMUstate made (or NULL), once.
        unsafe {
            if !s.is_null() && !(*s).is_null() {
                drop(Box::from_raw(*s as *mut state::State));
                *s = std::ptr::null_mut();
            }
        }
        OK
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Component,
    s: StatePointer,
    size: *mut usize,
) -> Status {
    with(c, "fmi2SerializedFMUstateSize", |i| {
        match (state_ref(s), size.is_null()) {
            (Some(state), false) => {
                // SAFETY: checked non-null.
                unsafe { *size = state.to_bytes().len() };
                OK
            }
            _ => i
                .log
                .error(ERROR, "fmi2SerializedFMUstateSize: a NULL state or size"),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Component,
    s: StatePointer,
    bytes: *mut c_char,
    size: usize,
) -> Status {
    with(c, "fmi2SerializeFMUstate", |i| {
        let Some(state) = state_ref(s) else {
            return i
                .log
                .error(ERROR, "fmi2SerializeFMUstate: FMUstate is NULL");
        };
        let data = state.to_bytes();
        if bytes.is_null() || size < data.len() {
            return i.log.error(
                ERROR,
                &format!(
                    "fmi2SerializeFMUstate: the buffer holds {size} bytes, the state needs {}",
                    data.len()
                ),
            );
        }
        // SAFETY: the importer's buffer of `size` ≥ data.len() bytes.
        unsafe { std::ptr::copy_nonoverlapping(data.as_ptr(), bytes as *mut u8, data.len()) };
        OK
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Component,
    bytes: *const c_char,
    size: usize,
    out: *mut StatePointer,
) -> Status {
    with(c, "fmi2DeSerializeFMUstate", |i| {
        if bytes.is_null() || out.is_null() {
            return i
                .log
                .error(ERROR, "fmi2DeSerializeFMUstate: a NULL buffer or FMUstate");
        }
        // SAFETY: the importer's buffer of `size` bytes.
        let data = unsafe { std::slice::from_raw_parts(bytes as *const u8, size) };
        match state::State::from_bytes(data, i.guid()) {
            Ok(state) => {
                // SAFETY: checked non-null; the importer frees it with fmi2FreeFMUstate.
                unsafe { *out = Box::into_raw(Box::new(state)) as StatePointer };
                OK
            }
            Err(m) => i.log.error(ERROR, &format!("fmi2DeSerializeFMUstate: {m}")),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Component,
    _unknown: *const ValueReference,
    _n_unknown: usize,
    _known: *const ValueReference,
    _n_known: usize,
    _dv_known: *const f64,
    _dv_unknown: *mut f64,
) -> Status {
    unsupported(c, "fmi2GetDirectionalDerivative")
}

// Model exchange: not provided (the FMU is co-simulation only), but present, as importers
// resolve every symbol.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: Component) -> Status {
    unsupported(c, "fmi2EnterEventMode")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: Component, _info: *mut c_void) -> Status {
    unsupported(c, "fmi2NewDiscreteStates")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Component) -> Status {
    unsupported(c, "fmi2EnterContinuousTimeMode")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Component,
    _no_set_prior: Boolean,
    _enter_event: *mut Boolean,
    _terminate: *mut Boolean,
) -> Status {
    unsupported(c, "fmi2CompletedIntegratorStep")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: Component, _time: f64) -> Status {
    unsupported(c, "fmi2SetTime")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: Component,
    _x: *const f64,
    _n: usize,
) -> Status {
    unsupported(c, "fmi2SetContinuousStates")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(c: Component, _dx: *mut f64, _n: usize) -> Status {
    unsupported(c, "fmi2GetDerivatives")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(c: Component, _ei: *mut f64, _n: usize) -> Status {
    unsupported(c, "fmi2GetEventIndicators")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(c: Component, _x: *mut f64, _n: usize) -> Status {
    unsupported(c, "fmi2GetContinuousStates")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Component,
    _x: *mut f64,
    _n: usize,
) -> Status {
    unsupported(c, "fmi2GetNominalsOfContinuousStates")
}

/// Every `fmi2*` symbol this library exports (the tests load the binary and look for each).
pub const SYMBOLS: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];
