"""Studies on the caller's engine: a 2-worker dask LocalCluster, a spawned process pool, a
thread pool and a map callable give the rows of ``jobs=1``; a SIGKILLed dask worker loses
nothing; a point that aborts its process fails its chunk only; a cancelled study resumes with
only the missing chunks; the plan pickles; bad arguments speak Python."""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import os
import pickle
import signal
import threading
import time

import pandas as pd
import pytest

import acmlab
import engine_faults
from acmlab._engines import StudyPlan

#: A Saltelli study of two keys, N = 4: 16 short runs.
STUDY = dict(
    vary={"flap.counterweight_mass_kg": "0.044:0.052", "excitation.voltage_amplitude_v": "500:900"},
    sample="saltelli:4",
    cycles=2,
    duration=2.0,
    dt=0.004,
)


def rows(frame: pd.DataFrame) -> pd.DataFrame:
    """The table without its wall times (the one column that differs run to run)."""
    return frame.drop(columns=["wall_time_s"]).sort_values("point").reset_index(drop=True)


@pytest.fixture(scope="module")
def reference() -> pd.DataFrame:
    return rows(acmlab.study(jobs=1, **STUDY))


@pytest.fixture(scope="module")
def dask_client():
    distributed = pytest.importorskip("distributed")
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    )
    client = distributed.Client(cluster)
    yield client
    client.close()
    cluster.close()


def test_a_thread_pool_a_spawned_process_pool_and_a_map_callable_give_the_rows_of_one_job(reference, tmp_path, cli):
    with cf.ThreadPoolExecutor(2) as pool:
        pd.testing.assert_frame_equal(rows(acmlab.study(executor=pool, chunk_size=3, **STUDY)), reference)
    spawn = multiprocessing.get_context("spawn")
    with cf.ProcessPoolExecutor(2, mp_context=spawn) as pool:
        got = acmlab.study(executor=pool, parts=tmp_path / "parts", **STUDY)
    pd.testing.assert_frame_equal(rows(got), reference)
    parts = sorted(p.name for p in (tmp_path / "parts").glob("part-*.csv"))
    assert len(parts) == 8, parts  # 16 points in chunks of 2 (a small study's default)
    assert all((tmp_path / "parts" / f"{p}.manifest.json").is_file() for p in parts)
    with spawn.Pool(2) as pool:
        pd.testing.assert_frame_equal(rows(acmlab.study(executor=pool.imap, **STUDY)), reference)
    # The parts are `--shard` parts: the CLI merges them too.
    assert got.attrs["acmlab"]["design"] == "saltelli:4"
    merged = tmp_path / "merged.csv"
    cli("study", "merge", *[str(tmp_path / "parts" / p) for p in parts], "--out", str(merged))
    pd.testing.assert_frame_equal(rows(pd.read_csv(merged)), reference)


def test_a_dask_cluster_gives_the_rows_of_one_job_and_survives_a_killed_worker(reference, dask_client, tmp_path):
    pd.testing.assert_frame_equal(rows(acmlab.study(executor=dask_client, chunk_size=2, **STUDY)), reference)
    pids = list(dask_client.run(os.getpid).values())
    killed: list[int] = []

    def kill_one(done: int, total: int | None) -> None:
        if done > 0 and not killed:
            killed.append(pids[0])
            os.kill(pids[0], signal.SIGKILL)

    got = acmlab.study(executor=dask_client, chunk_size=1, progress=kill_one, parts=tmp_path / "p", **STUDY)
    assert killed
    pd.testing.assert_frame_equal(rows(got), reference)
    assert sorted(got["point"]) == list(range(16)), "nothing missing or doubled"


def test_a_point_that_aborts_its_process_fails_only_its_chunk(reference, dask_client, tmp_path):
    aborting = engine_faults.Wrapping(dask_client.get_executor(), engine_faults.abort_at, 5)
    got = rows(acmlab.study(executor=aborting, chunk_size=4, parts=tmp_path / "p", **STUDY))
    failed = got[got["status"] != "ok"]
    assert list(failed["point"]) == [4, 5, 6, 7], failed
    assert all(s.startswith("failed: KilledWorker") for s in failed["status"]), list(failed["status"])
    ok = got["status"] == "ok"
    pd.testing.assert_frame_equal(got[ok], reference[ok])
    assert sorted(p.name.endswith("-failed.csv") for p in (tmp_path / "p").glob("part-*.csv")) == [False] * 3 + [True]


def test_retries_recover_a_chunk_that_raised_twice(reference, tmp_path):
    marker = tmp_path / "tries"
    marker.mkdir()
    with cf.ThreadPoolExecutor(2) as pool:
        flaky = engine_faults.Wrapping(pool, engine_faults.raise_first, str(marker))
        got = acmlab.study(executor=flaky, chunk_size=8, retries=2, **STUDY)
        pd.testing.assert_frame_equal(rows(got), reference)
        flaky = engine_faults.Wrapping(pool, engine_faults.raise_first, str(tmp_path))
        failed = rows(acmlab.study(executor=flaky, chunk_size=8, retries=1, **STUDY))
    assert set(failed["status"]) == {"failed: RuntimeError: a transient fault on chunk 0",
                                     "failed: RuntimeError: a transient fault on chunk 8"}


def test_a_cancelled_study_resumes_with_only_the_missing_chunks(reference, tmp_path):
    parts = tmp_path / "parts"
    with cf.ThreadPoolExecutor(1) as pool:
        seen = 0
        for chunk in acmlab.iter_study(executor=pool, chunk_size=2, parts=parts, progress=False, **STUDY):
            assert len(chunk) == 2 and set(chunk["status"]) == {"ok"}
            seen += 1
            if seen == 3:
                break
    assert len(list(parts.glob("part-*.csv"))) == 3
    with cf.ThreadPoolExecutor(2) as pool:
        counting = engine_faults.Wrapping(pool)
        got = acmlab.study(executor=counting, chunk_size=2, parts=parts, resume=True, **STUDY)
    assert counting.submitted == 8 - 3
    pd.testing.assert_frame_equal(rows(got), reference)


def test_the_plan_and_the_payload_pickle_plainly_and_with_cloudpickle():
    described = acmlab._acmlab.study_task(
        ["flap.counterweight_mass_kg=0.044:0.052"], None, {"duration": 1.0}, "saltelli:2", None, 1, False
    )
    plan = StudyPlan.of(described)
    payload = (plan.spec, plan.chunks(2)[0])
    for dumps, loads in [(pickle.dumps, pickle.loads)] + (
        [(pytest.importorskip("cloudpickle").dumps, pickle.loads)]
    ):
        assert loads(dumps(plan)) == plan
        assert loads(dumps(payload)) == payload
        fn = loads(dumps(acmlab._engines._run_chunk))
        assert fn is acmlab._engines._run_chunk
    task = acmlab._acmlab.StudyTask(plan.spec)
    assert task.spec_hash == plan.spec_hash and task.total_points == 6


def test_two_threads_each_running_a_study_run_at_once():
    """Each study runs its chunks off the GIL: the two threads' progress interleaves (the
    speed ratio is a benchmark: benches/python_overhead.py)."""
    events: list[tuple[str, float]] = []
    lock = threading.Lock()

    def work(name: str) -> None:
        def progress(done: int, total: int | None) -> None:
            with lock:
                events.append((name, time.monotonic()))

        with cf.ThreadPoolExecutor(1) as pool:
            acmlab.study(executor=pool, chunk_size=2, progress=progress, **STUDY)

    threads = [threading.Thread(target=work, args=(n,)) for n in "ab"]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    times = {n: [t for m, t in events if m == n] for n in "ab"}
    assert times["b"][1] < times["a"][-1] and times["a"][1] < times["b"][-1], events


def test_bad_arguments_speak_python():
    with pytest.raises(acmlab.SpecError, match=r"^vary = \{\}: nothing varies"):
        acmlab.study(vary={})
    with pytest.raises(acmlab.SpecError, match=r"vary\['excitation.frequency_hz'\] = \[inf\]: inf is not a finite number"):
        acmlab.study(vary={"excitation.frequency_hz": [float("inf")]})
    with pytest.raises(TypeError, match="vary: a mapping"):
        acmlab.study(vary=["excitation.frequency_hz=1"])  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"concurrent.futures.Executor.*dask.*map-like callable.*not builtins.int"):
        acmlab.study(executor=42, **STUDY)
    with pytest.raises(ValueError, match="spawn"):
        with cf.ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("fork")) as pool:
            acmlab.study(executor=pool, **STUDY)
    with pytest.raises(acmlab.SpecError, match="chunk_size = 0: allowed 1"):
        acmlab.study(executor=lambda f, it: map(f, it), chunk_size=0, **STUDY)
    with pytest.raises(acmlab.SpecError, match=r"sample = 'saltelli:1000'|512 or 1024"):
        acmlab.study(vary={"flap.counterweight_mass_kg": "0.044:0.052"}, sample="saltelli:1000")
    with pytest.raises(acmlab.SpecError, match="needs parts=DIR"):
        acmlab.study(executor=lambda f, it: map(f, it), resume=True, **STUDY)
    # iter_study refuses at the call, not at the first next().
    with pytest.raises(TypeError, match="executor: expected"):
        acmlab.iter_study(executor="dask", **STUDY)


def test_a_point_that_cannot_run_is_a_status_row_on_an_engine():
    got = acmlab.study(
        vary={"flap.counterweight_mass_kg": [0.048, -1.0]}, duration=1.0, dt=0.004,
        executor=lambda f, it: map(f, it),
    )
    assert list(got["status"].str.slice(0, 7)) == ["ok", "invalid"]
