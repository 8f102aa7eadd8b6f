"""Runs release the GIL: two Python threads simulate at the same time. Shown by their
progress callbacks overlapping; the speed ratio is a benchmark (benches/python_overhead.py)."""

from __future__ import annotations

import threading
import time

import acmlab


def test_two_threads_simulate_at_once():
    events: list[tuple[str, float]] = []
    lock = threading.Lock()

    def work(name: str) -> None:
        def progress(done: int, total: int | None) -> None:
            with lock:
                events.append((name, time.monotonic()))

        acmlab.simulate(frequency=0.5, cycles=6, dt=0.002, progress=progress)

    threads = [threading.Thread(target=work, args=(n,)) for n in "ab"]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    times = {n: [t for m, t in events if m == n] for n in "ab"}
    assert len(times["a"]) >= 3 and len(times["b"]) >= 3, events
    # Each thread reported progress while the other was still running.
    assert times["b"][0] < times["a"][-1] and times["a"][0] < times["b"][-1], events
    names = [m for m, _ in events]
    switches = sum(1 for x, y in zip(names, names[1:]) if x != y)
    assert switches >= 2, names


def test_progress_reaches_the_total():
    seen: list[tuple[int, int | None]] = []
    acmlab.simulate(frequency=2.0, cycles=2, duration=2.0, dt=0.004, progress=lambda d, t: seen.append((d, t)))
    assert seen and seen[-1][0] == seen[-1][1] and seen[-1][1] == 500


def test_python_threads_run_while_a_simulation_steps():
    """Without a callback to run, the calling thread waits off the GIL: a pure-Python thread
    keeps counting all through the run (it would stand still if the wait held the GIL)."""
    counted = [0]
    stop = threading.Event()

    def count() -> None:
        while not stop.is_set():
            counted[0] += 1

    counter = threading.Thread(target=count)
    counter.start()
    # The counter's own pace, while this thread sleeps (off the GIL).
    t0, c0 = time.monotonic(), counted[0]
    time.sleep(0.3)
    pace = (counted[0] - c0) / (time.monotonic() - t0)
    t0, c0 = time.monotonic(), counted[0]
    acmlab.simulate(frequency=0.5, cycles=6, dt=0.002, estimate=False)
    share = (counted[0] - c0) / (pace * (time.monotonic() - t0))
    stop.set()
    counter.join()
    # Held, the counter would get only the switch intervals around the call (a few %).
    assert share > 0.3, share
