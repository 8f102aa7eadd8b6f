//! FMI 2.0's C types (fmi2TypesPlatform.h, fmi2FunctionTypes.h) as Rust sees them.

use std::ffi::{CString, c_char, c_void};

/// `fmi2Status`.
pub type Status = i32;
/// `fmi2OK`.
pub const OK: Status = 0;
/// `fmi2Discard`.
pub const DISCARD: Status = 2;
/// `fmi2Error`.
pub const ERROR: Status = 3;
/// `fmi2Fatal`.
pub const FATAL: Status = 4;

/// `fmi2Boolean` (a C int).
pub type Boolean = i32;
/// `fmi2ValueReference`.
pub type ValueReference = u32;

/// `fmi2CallbackLogger`: variadic, called here with `"%s"` and one message.
pub type Logger = unsafe extern "C" fn(
    env: *mut c_void,
    instance_name: *const c_char,
    status: Status,
    category: *const c_char,
    message: *const c_char,
    ...
);

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct CallbackFunctions {
    /// The logger (may be NULL, then nothing is logged).
    pub logger: Option<Logger>,
    /// `allocateMemory` (unused: canNotUseMemoryManagementFunctions).
    pub allocate_memory: *const c_void,
    /// `freeMemory` (unused).
    pub free_memory: *const c_void,
    /// `stepFinished` (unused: no asynchronous steps).
    pub step_finished: *const c_void,
    /// The importer's pointer, handed back to the logger.
    pub component_environment: *mut c_void,
}

/// What an instance logs through: the importer's callbacks and its instance name.
#[derive(Clone)]
pub struct Log {
    callbacks: CallbackFunctions,
    name: CString,
    /// Whether the importer asked for debug logging (errors are logged regardless).
    pub debug: bool,
}

// SAFETY: the callbacks are the importer's, valid for the instance's life and callable from any
// thread the importer calls the instance from (FMI 2.0 §2.1.5: the importer serialises calls).
unsafe impl Send for Log {}

impl Log {
    /// A log with the importer's `callbacks` for `name`.
    pub fn new(callbacks: CallbackFunctions, name: &str) -> Self {
        Self {
            callbacks,
            name: CString::new(name.replace('\0', " ")).unwrap_or_default(),
            debug: false,
        }
    }

    /// Logs `message` with `status` under `category` (never NULL pointers; `%` is passed
    /// through the format as an argument, not as the format).
    pub fn log(&self, status: Status, category: &str, message: &str) {
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let category = CString::new(category).unwrap_or_default();
        let message = CString::new(message.replace('\0', " ")).unwrap_or_default();
        // SAFETY: the logger is the importer's; every pointer is a valid C string here.
        unsafe {
            logger(
                self.callbacks.component_environment,
                self.name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }

    /// Logs an error (category `logStatusError`) and returns `status`.
    pub fn error(&self, status: Status, message: &str) -> Status {
        self.log(status, "logStatusError", message);
        status
    }
}
