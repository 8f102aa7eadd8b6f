//! The FMU's binary as an importer loads it: every `fmi2*` function of FMI 2.0 is exported
//! (FMPy resolves all of them, model exchange's too, when it loads a library), and the two
//! that take no instance answer as the standard says.

use std::ffi::{CStr, c_char};
use std::path::PathBuf;

/// The cdylib cargo built beside this test (target/<profile>/libacmlab_fmu.so).
fn library() -> PathBuf {
    let exe = std::env::current_exe().expect("test binary");
    let profile = exe
        .parent()
        .and_then(|deps| deps.parent())
        .expect("profile folder");
    profile.join("libacmlab_fmu.so")
}

#[test]
fn every_fmi2_symbol_is_exported_and_the_version_is_2_0() {
    let path = library();
    assert!(
        path.is_file(),
        "{} (cargo builds it with the tests)",
        path.display()
    );
    // SAFETY: the library is this crate's own; loading runs no initialisers of its own.
    let lib = unsafe { libloading::Library::new(&path) }.expect("loads");
    for name in acmlab_fmu::SYMBOLS {
        // SAFETY: only looked up, not called.
        let found = unsafe { lib.get::<*const ()>(name.as_bytes()) };
        assert!(found.is_ok(), "{name} is missing from {}", path.display());
    }
    type Text = unsafe extern "C" fn() -> *const c_char;
    // SAFETY: both take nothing and return a static C string.
    unsafe {
        let version = lib.get::<Text>(b"fmi2GetVersion").expect("version")();
        assert_eq!(CStr::from_ptr(version).to_str(), Ok("2.0"));
        let platform = lib.get::<Text>(b"fmi2GetTypesPlatform").expect("platform")();
        assert_eq!(CStr::from_ptr(platform).to_str(), Ok("default"));
    }
}
