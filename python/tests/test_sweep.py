"""Sweeps and combinations: a local process pool and a Dask LocalCluster give the same table.

Goal: one row per variant (and per combination of a scene with cases), parameters and summary
columns; failed variants are rows with the error class and message, never a lost sweep; keys
the scene cannot hold refuse the sweep before anything is solved (as ``tensionless sweep``);
the Dask sweep equals the local one. Scene: ex33-center at n = 8 (a few ms a variant). The
values compared are the engine's deterministic outputs, so equality is exact; only ``seconds``
(wall time) differs between runs and is dropped.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

import tensionless as tl


def _small() -> tl.Scene:
    return tl.example("ex33-center").with_values({"mesh.nx": 8, "mesh.ny": 8})


PARAMS = {"foundation.modulus": [0.02, 0.082944, -1.0], "load[0].x": [0.0, 0.25]}


@pytest.fixture(scope="module")
def local() -> pd.DataFrame:
    return tl.sweep(_small(), PARAMS, fields=("w", "probes.centre.w"), max_workers=2)


def test_one_row_per_variant_last_key_fastest(local):
    assert len(local) == 6
    assert list(local.columns[:2]) == ["foundation.modulus", "load[0].x"]
    assert list(local["load[0].x"]) == [0.0, 0.25] * 3
    assert list(local["foundation.modulus"]) == [0.02, 0.02, 0.082944, 0.082944, -1.0, -1.0]
    for col in ("max_deflection", "contact_fraction", "max_w", "complementarity", "error_class", "seconds"):
        assert col in local.columns


def test_rows_equal_single_runs(local):
    row = local.iloc[3]
    r = tl.run(_small().with_values({"foundation.modulus": 0.082944, "load[0].x": 0.25}))
    assert row["max_deflection"] == r.summary["max_deflection"]
    assert row["contact_fraction"] == r.summary["contact_fraction"]
    assert np.array_equal(row["w"], r.w) and row["probes.centre.w"] == r.probes["centre"]["w"]
    assert row["error_class"] == ""


def test_failed_variants_are_rows(local):
    bad = local[local["foundation.modulus"] == -1.0]
    assert len(bad) == 2 and set(bad["error_class"]) == {"SceneError"}
    assert all("foundation.modulus" in e for e in bad["error"])
    assert bad["max_deflection"].isna().all()


def test_unknown_key_refuses_the_sweep():
    with pytest.raises(tl.SceneError, match="foundation.nosuch"):
        tl.sweep(_small(), {"foundation.nosuch": [1.0]})
    with pytest.raises(TypeError, match="foundation.modulus"):
        tl.sweep(_small(), {"foundation.modulus": "soft"})
    with pytest.raises(TypeError, match=r"foundation.modulus\[1\]"):
        tl.sweep(_small(), {"foundation.modulus": [1.0, "soft"]})


def test_combinations_are_rows_per_combination():
    scene = tl.example("piled-raft")
    frame = tl.combinations(scene, max_workers=1)
    assert list(frame["combination"]) == scene.combinations
    whole = tl.run(scene)
    for _, row in frame.iterrows():
        assert row["max_deflection"] == whole[row["combination"]].summary["max_deflection"]


def _comparable(frame: pd.DataFrame) -> pd.DataFrame:
    f = frame.drop(columns=["seconds", "w"], errors="ignore")
    return f.reset_index(drop=True)


def test_dask_local_cluster_sweep_equals_the_local_sweep(local):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            remote = tl.sweep(_small(), PARAMS, client=client, fields=("w", "probes.centre.w"))
    pd.testing.assert_frame_equal(_comparable(remote), _comparable(local), check_exact=True)
    for a, b in zip(remote["w"], local["w"]):
        assert (a is None and b is None) or (isinstance(a, float) and np.isnan(a)) or np.array_equal(a, b)


def test_two_dask_sweeps_of_the_same_scene_in_a_row():
    # the scattered scene text of the first sweep must not be released under the second
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            a = tl.sweep(_small(), {"foundation.modulus": [0.05]}, client=client)
            b = tl.sweep(_small(), {"foundation.modulus": [0.05, 0.06, 0.07, 0.08]}, client=client)
    assert (a["error_class"] == "").all() and (b["error_class"] == "").all() and len(b) == 4
    assert b["max_deflection"].iloc[0] == a["max_deflection"].iloc[0]
