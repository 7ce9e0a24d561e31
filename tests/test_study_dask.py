"""The dispersion study on Dask (`python -m airship_cosim study dispersion`, study.py): its rows
equal `tools study dispersion`'s cases.csv value for value for the same seed and case indices,
its summary equals results.json's, and a worker killed mid-study loses no case and counts
none twice."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from airship_cosim import study
from conftest import TEMPORARY_PREFIXES
from test_system import ssp  # noqa: F401 (a fixture)

# The check: 200 cases, a worker killed mid-study. The CLI run flies the first CLI_RUNS.
RUNS, CLI_RUNS, SEED, CHUNK = 200, 24, 777, 8


@pytest.fixture(scope="module")
def tools_study(ssp_dir, tools_exe, tmp_path_factory) -> Path:
    """`tools study dispersion`'s output folder for RUNS cases of SEED."""
    out = tmp_path_factory.mktemp("tools_study")
    subprocess.run([str(tools_exe), "study", "dispersion", "--ssp-dir", str(ssp_dir), "--out", str(out),
                    "--dispersion-runs", str(RUNS), "--seed", str(SEED), "--jobs", "2"],
                   check=True, capture_output=True, cwd=tools_exe.parent.parent.parent)
    return out / "dispersion"


@pytest.fixture(scope="module")
def tools_cases(tools_study) -> list[dict]:
    with open(tools_study / "cases.csv", newline="") as f:
        return list(csv.DictReader(f))


def assert_summary_is_tools(statistics: dict, tools_study: Path):
    """The summary equals results.json's as-drawn `large` statistics exactly."""
    large = json.loads((tools_study / "results.json").read_text())["large"]
    assert statistics["wilson_95"] == tuple(large["wilson_95"])
    del statistics["wilson_95"]
    assert statistics == large["statistics"]


def assert_rows_equal(rows: dict, expected: list[dict]):
    """Every cell of cases.csv (but the rerun command) equals the Parquet row's: floats to the
    last bit (the CSV writes the shortest text that reads back to the same f64)."""
    assert list(rows["stream"]) == list(range(len(expected)))
    for k, row in enumerate(expected):
        for name, kind in study.COLUMNS:
            ours, theirs = rows[name][k], row[name]
            if kind == "float64":
                theirs = float(theirs) if theirs != "" else float("nan")
                assert ours == theirs or (np.isnan(ours) and np.isnan(theirs)), (k, name, ours, theirs)
            elif kind == "bool_":
                assert str(bool(ours)).lower() == theirs, (k, name)
            else:
                assert str(ours) == theirs, (k, name, ours, theirs)


def test_the_cli_on_a_local_cluster_gives_tools_studys_rows(ssp_dir, tools_cases, tmp_path):
    worker_tmp = tmp_path / "worker tmp"
    worker_tmp.mkdir()
    done = subprocess.run([sys.executable, "-m", "airship_cosim", "study", "dispersion", "--runs", str(CLI_RUNS),
                           "--seed", str(SEED), "--chunk", str(CHUNK // 2), "--workers", "2",
                           "--ssp-dir", str(ssp_dir), "--out", str(tmp_path)],
                          capture_output=True, text=True, env={**os.environ, "TMPDIR": str(worker_tmp)})
    assert done.returncode == 0, done.stderr
    passes = sum(r["pass"] == "true" for r in tools_cases[:CLI_RUNS])
    assert f"{CLI_RUNS} cases, {passes} pass" in done.stdout
    assert_rows_equal(study.read(tmp_path / "dispersion.parquet"), tools_cases[:CLI_RUNS])
    left = [p.name for p in worker_tmp.iterdir() if p.name.startswith(TEMPORARY_PREFIXES)]
    assert not left, f"the workers left unpacked files: {left}"


def test_a_killed_worker_loses_no_case_and_counts_none_twice(ssp, tools_cases, tools_study, tmp_path):
    from distributed import Client, LocalCluster

    killed = {}
    # The killed worker cannot clean up its unpacked files: they go to a folder of this test's.
    worker_tmp = tmp_path / "worker tmp"
    worker_tmp.mkdir()
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                      env={"TMPDIR": str(worker_tmp)}) as cluster, Client(cluster) as client:

        def kill_a_busy_worker(chunks_done: int):
            if killed or chunks_done != 1:
                return
            busy = {w: keys for w, keys in client.processing().items() if keys}
            address, keys = next(iter(busy.items()))
            pid = client.run(os.getpid, workers=[address])[address]
            os.kill(pid, signal.SIGKILL)
            killed.update(address=address, keys=list(keys))

        summary = study.dispersion(ssp("cargo_airship_vpa"), RUNS, tmp_path / "rows.parquet", seed=SEED, chunk=CHUNK,
                                   client=client, progress=False, on_chunk=kill_a_busy_worker)
    assert killed["keys"], "the killed worker was flying a chunk"
    rows = study.read(tmp_path / "rows.parquet")
    assert len(rows["stream"]) == RUNS and sorted(rows["stream"]) == list(range(RUNS))  # each case exactly once
    assert summary.runs == RUNS and summary.passes == sum(r["pass"] == "true" for r in tools_cases)
    assert_rows_equal(rows, tools_cases)
    assert_summary_is_tools(summary.statistics, tools_study)
