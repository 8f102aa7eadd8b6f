"""A study on Ray: ``ray.util.multiprocessing.Pool().map`` (a map callable, SciPy's
``workers=`` convention) and its lazy ``imap`` give the rows of ``jobs=1``. Ray starts a local
instance (about 9 s), so the test is marked slow; it is skipped where Ray is not installed."""

from __future__ import annotations

import pandas as pd
import pytest

import acmlab
from test_engines import STUDY, rows

ray = pytest.importorskip("ray")


@pytest.mark.slow
def test_a_ray_pool_gives_the_rows_of_one_job():
    from ray.util.multiprocessing import Pool

    reference = rows(acmlab.study(jobs=1, **STUDY))
    ray.init(num_cpus=2, include_dashboard=False, object_store_memory=100 * 2**20)
    try:
        pool = Pool(2)
        try:
            pd.testing.assert_frame_equal(rows(acmlab.study(executor=pool.map, **STUDY)), reference)
            pd.testing.assert_frame_equal(rows(acmlab.study(executor=pool.imap, chunk_size=3, **STUDY)), reference)
        finally:
            pool.terminate()
    finally:
        ray.shutdown()
