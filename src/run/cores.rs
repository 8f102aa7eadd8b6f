//! How many threads the runs of a process, or of one batch in it, may keep busy: a run's error
//! estimate steps its companions on a thread of their own only where a core is free, else
//! after the run on the run's own thread.
//!
//! Every run counts its own thread in the budget it runs under ([`CoreBudget::enter`]) and asks
//! for one more for its companions ([`CoreBudget::try_extra`]). A batch (`study --jobs N`, a
//! sweep, a fit) runs its workers under a budget of N ([`within`]), nested in the process's
//! (the machine's cores): with N workers busy no run gets a companion thread, so `--jobs N`
//! keeps N threads busy, not 2·N; a lone run (or the batch's last) takes the free core. Two
//! threads of a caller (two Python threads each running `simulate`) share the process's budget:
//! the second run steps its companions itself instead of putting a third thread on two cores.

use std::cell::RefCell;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

/// A number of threads that runs may keep busy, and how many they do.
#[derive(Debug)]
pub struct CoreBudget {
    limit: usize,
    in_use: AtomicUsize,
    extras_granted: AtomicUsize,
    parent: Option<Arc<CoreBudget>>,
}

/// One thread counted in a budget (and in the budgets it is nested in) until dropped.
#[derive(Debug)]
pub struct CoreClaim {
    chain: Vec<Arc<CoreBudget>>,
}

impl Drop for CoreClaim {
    fn drop(&mut self) {
        for budget in &self.chain {
            budget.in_use.fetch_sub(1, Ordering::SeqCst);
        }
    }
}

impl CoreBudget {
    /// A budget of `limit` threads (at least 1) nested in the process's.
    pub fn new(limit: usize) -> Arc<Self> {
        Arc::new(Self {
            limit: limit.max(1),
            in_use: AtomicUsize::new(0),
            extras_granted: AtomicUsize::new(0),
            parent: Some(Arc::clone(process())),
        })
    }

    /// Threads the budget allows.
    pub fn limit(&self) -> usize {
        self.limit
    }

    /// Threads counted in it now.
    pub fn in_use(&self) -> usize {
        self.in_use.load(Ordering::SeqCst)
    }

    /// How many extra threads ([`CoreBudget::try_extra`]) it has granted so far.
    pub fn extras_granted(&self) -> usize {
        self.extras_granted.load(Ordering::SeqCst)
    }

    /// Counts the calling thread (a run's own), whether or not the budget has room: a caller's
    /// thread runs anyway.
    pub fn enter(self: &Arc<Self>) -> CoreClaim {
        let mut chain = Vec::new();
        let mut at = Some(self);
        while let Some(b) = at {
            b.in_use.fetch_add(1, Ordering::SeqCst);
            chain.push(Arc::clone(b));
            at = b.parent.as_ref();
        }
        CoreClaim { chain }
    }

    /// One more thread, if this budget and every one it is nested in has room for it.
    pub fn try_extra(self: &Arc<Self>) -> Option<CoreClaim> {
        let mut chain: Vec<Arc<CoreBudget>> = Vec::new();
        let mut at = Some(self);
        while let Some(b) = at {
            let took = b
                .in_use
                .fetch_update(Ordering::SeqCst, Ordering::SeqCst, |n| {
                    (n < b.limit).then_some(n + 1)
                })
                .is_ok();
            if !took {
                // Dropping the partial claim gives back what the inner budgets took.
                drop(CoreClaim { chain });
                return None;
            }
            chain.push(Arc::clone(b));
            at = b.parent.as_ref();
        }
        self.extras_granted.fetch_add(1, Ordering::SeqCst);
        Some(CoreClaim { chain })
    }
}

/// The process's budget: the machine's cores (`std::thread::available_parallelism`).
pub fn process() -> &'static Arc<CoreBudget> {
    static PROCESS: OnceLock<Arc<CoreBudget>> = OnceLock::new();
    PROCESS.get_or_init(|| {
        Arc::new(CoreBudget {
            limit: std::thread::available_parallelism().map_or(1, |n| n.get()),
            in_use: AtomicUsize::new(0),
            extras_granted: AtomicUsize::new(0),
            parent: None,
        })
    })
}

thread_local! {
    /// The budget this thread is counted in by [`within`], if any.
    static CURRENT: RefCell<Option<Arc<CoreBudget>>> = const { RefCell::new(None) };
}

/// The budget a run on this thread runs under — the one [`within`] counts the thread in, else
/// the process's — and the run's own claim on it: None where [`within`] counts the thread
/// already (a batch's worker), else the thread counted in the process's budget for the run.
pub fn for_run() -> (Arc<CoreBudget>, Option<CoreClaim>) {
    match CURRENT.with(|c| c.borrow().clone()) {
        Some(budget) => (budget, None),
        None => {
            let process = Arc::clone(process());
            let claim = process.enter();
            (process, Some(claim))
        }
    }
}

/// Runs `f` on this thread counted in `budget` (a batch's worker, for its whole life): the runs
/// it makes run under `budget` ([`for_run`]) and ask it for their companions' threads.
pub fn within<R>(budget: &Arc<CoreBudget>, f: impl FnOnce() -> R) -> R {
    let _counted = budget.enter();
    let previous = CURRENT.with(|c| c.replace(Some(Arc::clone(budget))));
    // Restored also when `f` unwinds.
    struct Restore(Option<Arc<CoreBudget>>);
    impl Drop for Restore {
        fn drop(&mut self) {
            let previous = self.0.take();
            CURRENT.with(|c| *c.borrow_mut() = previous);
        }
    }
    let _restore = Restore(previous);
    f()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_full_budget_grants_no_extra_thread_and_gives_back_what_it_took() {
        let budget = CoreBudget::new(2);
        let a = budget.enter();
        // Granted or not depending on the process's other runs (tests run in parallel).
        let extra = budget.try_extra();
        let b = budget.enter();
        assert!(budget.try_extra().is_none(), "{} in use", budget.in_use());
        drop((a, b, extra));
        assert_eq!(budget.in_use(), 0);
        let one = CoreBudget::new(1);
        let _run = one.enter();
        assert!(one.try_extra().is_none());
        assert_eq!(one.extras_granted(), 0);
    }

    #[test]
    fn within_counts_the_thread_and_restores_the_previous_budget() {
        let budget = CoreBudget::new(1);
        within(&budget, || {
            let (b, claim) = for_run();
            assert!(Arc::ptr_eq(&b, &budget) && claim.is_none());
            assert_eq!(budget.in_use(), 1);
        });
        assert_eq!(budget.in_use(), 0);
        let (b, claim) = for_run();
        assert!(Arc::ptr_eq(&b, process()) && claim.is_some());
    }

    fn short_run() -> crate::run::RunOutput {
        let preset = crate::model::Preset::demonstrator();
        let options = crate::sim::SimOptions {
            time_step_s: 4e-3,
            ..crate::sim::SimOptions::from_preset(&preset)
        };
        crate::run::RunRequest::new(&preset, options, 1.0)
            .estimate_error()
            .run()
            .expect("a run")
    }

    /// A batch whose workers fill its budget starts no companion thread: each run steps its
    /// companions itself, with the same result.
    #[test]
    fn workers_that_fill_the_budget_get_no_companion_threads_and_the_same_results() {
        let budget = CoreBudget::new(2);
        let barrier = std::sync::Barrier::new(2);
        let runs: Vec<_> = std::thread::scope(|scope| {
            let workers: Vec<_> = (0..2)
                .map(|_| {
                    scope.spawn(|| {
                        within(&budget, || {
                            barrier.wait();
                            let runs = (short_run(), short_run());
                            // Both stay counted until both are done: a worker that left
                            // early would free a core for the other's last run (seen on a
                            // loaded CI machine).
                            barrier.wait();
                            runs
                        })
                    })
                })
                .collect();
            workers
                .into_iter()
                .map(|w| w.join().expect("a worker"))
                .collect()
        });
        assert_eq!(
            budget.extras_granted(),
            0,
            "no run had a core of its own for its companions"
        );
        let one = CoreBudget::new(1);
        let alone = within(&one, short_run);
        assert_eq!(one.extras_granted(), 0);
        let beside = short_run(); // the process's budget: a companion thread if a core is free
        for (a, b) in &runs {
            for r in [a, b] {
                assert!(r.error_estimate.is_some());
                assert_eq!(r.error_estimate, alone.error_estimate);
                assert_eq!(r.error_estimate, beside.error_estimate);
                assert_eq!(r.table.column("flap_deg"), alone.table.column("flap_deg"));
            }
        }
    }
}
