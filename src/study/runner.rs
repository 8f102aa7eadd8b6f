//! Runs the points of a study on `jobs` threads of one pool, under a budget of `jobs` threads in
//! all (a run's estimate steps its companions on a thread of its own only where the budget has
//! one free, [`crate::run::cores`]), and hands the outcomes on in point order, as soon as each is next in line — so an
//! output written from them is a growing, complete prefix however the threads finish.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;

use super::design::Plan;
use super::factor::Factor;
use super::outcome::{PointOutcome, StudyBase};

/// Runs the points `indices` (ascending) of `plan` on `jobs` threads; `emit(i, outcome)` is
/// called in index order from this thread (it may write a file; an error stops the study after
/// the runs in flight); `progress(done, total)` after each run. Once `base.cancel` is raised no
/// point starts and nothing more is emitted (the runs in flight stop at their next step), so
/// what was emitted stays a complete prefix; the caller tells a cancelled study by the flag.
pub fn run_points<E>(
    base: &StudyBase,
    factors: &[Factor],
    plan: &Plan,
    indices: &[usize],
    jobs: usize,
    mut emit: impl FnMut(usize, PointOutcome) -> Result<(), E>,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<(), E> {
    let cancelled = || {
        base.cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::Relaxed))
    };
    let next = AtomicUsize::new(0);
    let stop = std::sync::atomic::AtomicBool::new(false);
    let total = indices.len();
    let (tx, rx) = mpsc::channel::<(usize, PointOutcome)>();
    let budget = crate::run::cores::CoreBudget::new(jobs);
    std::thread::scope(|scope| {
        for _ in 0..jobs.clamp(1, total.max(1)) {
            let tx = tx.clone();
            let (next, stop, budget) = (&next, &stop, &budget);
            scope.spawn(move || {
                crate::run::cores::within(budget, || {
                    while !stop.load(Ordering::Relaxed) && !cancelled() {
                        let position = next.fetch_add(1, Ordering::SeqCst);
                        let Some(&i) = indices.get(position) else {
                            break;
                        };
                        let outcome = base.run(i, factors, &plan.levels[i]);
                        if tx.send((position, outcome)).is_err() {
                            break;
                        }
                    }
                });
            });
        }
        drop(tx);
        // Outcomes that arrived before their turn, by position in `indices`.
        let mut waiting: BTreeMap<usize, PointOutcome> = BTreeMap::new();
        let mut turn = 0;
        let mut result = Ok(());
        for (position, outcome) in rx {
            waiting.insert(position, outcome);
            while let Some(o) = waiting.remove(&turn) {
                if cancelled() {
                    stop.store(true, Ordering::Relaxed);
                }
                if result.is_ok() && !stop.load(Ordering::Relaxed) {
                    result = emit(indices[turn], o);
                    if result.is_err() {
                        stop.store(true, Ordering::Relaxed);
                    }
                }
                turn += 1;
                progress(turn, total);
            }
        }
        result
    })
}
