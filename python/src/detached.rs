//! Work off the GIL: the library's run on a worker thread while the calling thread, every
//! 50 ms, reports progress to a Python callable and checks for Ctrl-C (which raises the
//! work's cancel flag; the `KeyboardInterrupt` is raised once the work has stopped). A panic
//! becomes a `SimulationError`, never a `PanicException`.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::Duration;

use pyo3::prelude::*;

use crate::errors::{Kind, error};

/// How often the calling thread looks at progress and signals.
const POLL: Duration = Duration::from_millis(50);

/// What the work shares with the calling thread.
#[derive(Default)]
pub struct Watch {
    /// Raised on Ctrl-C or an exception in the progress callable.
    pub cancel: Arc<AtomicBool>,
    /// Units done (a fit counts its model runs straight into it).
    pub done: Arc<AtomicUsize>,
    total: AtomicU64,
}

impl Watch {
    /// Reports `done` of `total` units (0: unknown total).
    pub fn set(&self, done: u64, total: u64) {
        self.done.store(done as usize, Ordering::Relaxed);
        self.total.store(total, Ordering::Relaxed);
    }

    fn read(&self) -> (u64, u64) {
        (
            self.done.load(Ordering::Relaxed) as u64,
            self.total.load(Ordering::Relaxed),
        )
    }
}

/// Runs `work` on a worker thread with the GIL released; `progress(done, total)` (total
/// None when unknown) is called from this thread whenever the count moved, and once at the end.
pub fn run<T: Send>(
    py: Python<'_>,
    progress: Option<&Bound<'_, PyAny>>,
    work: impl FnOnce(&Watch) -> T + Send,
) -> PyResult<T> {
    let progress: Option<Py<PyAny>> = progress
        .filter(|p| !p.is_none())
        .map(|p| p.clone().unbind());
    let watch = Watch::default();
    py.detach(|| {
        std::thread::scope(|scope| {
            let (tx, rx) = mpsc::channel();
            let watch = &watch;
            scope.spawn(move || {
                let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(watch)));
                let _ = tx.send(result);
            });
            let mut shown = (u64::MAX, u64::MAX);
            let mut report = |final_call: bool| -> PyResult<()> {
                let now = watch.read();
                Python::attach(|py| {
                    if let Some(cb) = &progress
                        && (now != shown || final_call)
                        && now != (0, 0)
                    {
                        shown = now;
                        let total = (now.1 > 0).then_some(now.1);
                        cb.call1(py, (now.0, total))?;
                    }
                    if final_call {
                        Ok(())
                    } else {
                        py.check_signals()
                    }
                })
            };
            loop {
                match rx.recv_timeout(POLL) {
                    Ok(result) => {
                        return match result {
                            Ok(value) => report(true).map(|_| value),
                            Err(panic) => Err(error(
                                Kind::Simulation,
                                format!(
                                    "internal error (a bug: please report it): {}",
                                    panic_text(&panic)
                                ),
                            )),
                        };
                    }
                    Err(mpsc::RecvTimeoutError::Timeout) => {
                        if let Err(interrupt) = report(false) {
                            watch.cancel.store(true, Ordering::Relaxed);
                            let _ = rx.recv();
                            return Err(interrupt);
                        }
                    }
                    Err(mpsc::RecvTimeoutError::Disconnected) => {
                        return Err(error(
                            Kind::Simulation,
                            "the worker thread ended without a result",
                        ));
                    }
                }
            }
        })
    })
}

fn panic_text(panic: &Box<dyn std::any::Any + Send>) -> String {
    panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".into())
}
