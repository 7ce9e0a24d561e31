"""The native engine (`simulate_ssp(engine="native")`, the default): our Rust master, the
library crate airship-cosim, in this process through the PyO3 module airship_cosim._native.
Checked bit for bit against `tools run` on the whole mission and against the fmpy engine where
that is bit-identical to the Rust master (the two-moc systems, the minimal C controller), its
errors against the Rust master's messages, the acceptance metrics against `tools mission`, the
dispersion's cases against `tools study dispersion`, and the GIL released while it flies."""

from __future__ import annotations

import csv
import json
import subprocess
import threading
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest

import airship_cosim
from airship_cosim import MasterError, SspError, System, judge
from airship_cosim import simulate_ssp as native
from fmu_support import MISSION_STOP_S, existing, read_csv, run_cli
from fmu_support import simulate_ssp as fmpy_engine
from test_master_python import B_SSV, HINT, SSD
from test_system import minimal_fmu, ssp  # noqa: F401 (fixtures)

SYSTEMS = ("cargo_airship_vpa", "cargo_airship_frozen")
FAILURE = "airship.enable_buoyancy=false"  # the ship falls through the ISA troposphere's floor


def assert_identical(ours: np.ndarray, theirs: np.ndarray, as_float: bool = False):
    """Same fields, same dtypes (unless `as_float`: a CSV), every value equal to the last bit."""
    assert ours.dtype.names == theirs.dtype.names
    if not as_float:
        assert ours.dtype == theirs.dtype
    assert len(ours) == len(theirs)
    for name in ours.dtype.names:
        assert np.array_equal(ours[name].astype(float), theirs[name].astype(float)), name


def test_native_is_the_default_engine_and_fmpy_stays_selectable():
    import inspect

    assert inspect.signature(airship_cosim.simulate_ssp).parameters["engine"].default == "native"
    with pytest.raises(MasterError, match=r"engine 'julia': expected 'native' or 'fmpy'"):
        native("x.ssp", engine="julia")
    with pytest.raises(MasterError, match="options of engine='fmpy' only"):
        native("x.ssp", time_grid="summed")


# --- bit for bit ----------------------------------------------------------------------------

@pytest.mark.parametrize("system", SYSTEMS)
def test_native_equals_tools_run_on_the_whole_mission(system, ssp, tools_exe, tmp_path):
    csv_path = tmp_path / "rust.csv"
    done = run_cli(tools_exe, ssp(system), "--stop-time", MISSION_STOP_S, "--out", csv_path)
    assert done.returncode == 0, done.stderr
    ours = native(ssp(system), stop_time=MISSION_STOP_S)
    assert ours["controller.mission_phase"][-1] == 4 and ours["airship.altitude"][-1] > 150
    assert_identical(ours, read_csv(csv_path), as_float=True)


@pytest.fixture
def two_moc(tmp_path, fmu_paths):
    def make(hint: str | None = None) -> Path:
        path = tmp_path / f"two_moc_{hint}.ssp"
        with zipfile.ZipFile(path, "w") as archive:
            archive.writestr("SystemStructure.ssd", SSD.replace("B_ANNOTATIONS", HINT.replace("VALUE", hint) if hint else ""))
            archive.writestr("b.ssv", B_SSV.replace("EXTRA", ""))
            archive.write(existing(fmu_paths["moc"]), "resources/moc.fmu")
        return path

    return make


@pytest.mark.parametrize("hint", [None, "0.01", "0.015"])
def test_native_equals_the_fmpy_engine_on_the_two_moc_systems(two_moc, hint):
    system = two_moc(hint)
    options = dict(record_interval=0.005, parameters={"A.closure_duration": 0.2})
    assert_identical(native(system, **options), fmpy_engine(system, **options))
    outputs = ["B.valve_flow", "A.grid_time"]
    assert_identical(native(system, outputs=outputs), fmpy_engine(system, outputs=outputs))


def test_native_equals_the_fmpy_engine_with_the_minimal_controller(minimal_fmu, ssp):
    """A controller swap with integer and boolean columns: same dtypes, same values."""
    options = dict(controller=minimal_fmu, stop_time=30, record_interval=0.02,
                   parameters={"airship.pitch_inertia_scale": 1.3, "sensors.ideal": True})
    ours, theirs = native(ssp("cargo_airship_vpa"), **options), fmpy_engine(ssp("cargo_airship_vpa"), **options)
    assert ours.dtype["controller.mission_phase"] == np.int32 and ours.dtype["sbs.tank_front_full"] == np.bool_
    assert_identical(ours, theirs)


# --- errors ---------------------------------------------------------------------------------

@pytest.mark.parametrize(
    "args, kwargs",
    [
        (["--param", "airship.nope=1"], dict(parameters={"airship.nope": 1})),
        (["--param", "autopilot.gain=1"], dict(parameters={"autopilot.gain": 1})),
        (["--param", "airship.pitch_inertia_scale=heavy"], dict(parameters={"airship.pitch_inertia_scale": "heavy"})),
        (["--record-interval", "0.015"], dict(record_interval=0.015)),
        (["--stop-time=-5"], dict(stop_time=-5.0)),
        (["--controller", "/nonexistent/controller.fmu"], dict(controller="/nonexistent/controller.fmu")),
    ],
)
def test_bad_arguments_raise_with_the_rust_masters_message(args, kwargs, ssp, tools_exe, tmp_path):
    done = run_cli(tools_exe, ssp("cargo_airship_vpa"), *args, "--out", tmp_path / "x.csv")
    assert done.returncode != 0
    expected = done.stderr.strip().removeprefix("error: ")
    with pytest.raises((MasterError, SspError)) as raised:
        native(ssp("cargo_airship_vpa"), **kwargs)
    assert str(raised.value) == expected
    assert "panicked" not in str(raised.value)


def test_a_missing_system_and_bad_types_raise_python_exceptions(ssp, tmp_path):
    with pytest.raises(SspError, match="nope.ssp: No such file or directory"):
        native(tmp_path / "nope.ssp")
    with System(ssp("cargo_airship_vpa")) as system:
        with pytest.raises(TypeError):
            system.simulate(outputs=[1, 2])
        with pytest.raises(ValueError):
            system.simulate(record_interval="often")
        with pytest.raises(MasterError, match="'pitch': expected component.variable"):
            system.nominal("pitch")
    with pytest.raises(MasterError, match="the system is closed"):
        system.simulate()
    with pytest.raises(MasterError, match="the acceptance needs the column 'airship.altitude'"):
        judge(np.zeros(3, dtype=[("time", float), ("x", float)]))


def test_a_failing_fmu_raises_with_the_rows_up_to_the_failure(ssp, tools_exe, tmp_path):
    csv_path = tmp_path / "falling.csv"
    done = run_cli(tools_exe, ssp("cargo_airship_vpa"), "--param", FAILURE, "--stop-time", 300, "--out", csv_path)
    cause = done.stderr.split("caused by: ", 1)[1].strip()
    with pytest.raises(MasterError) as raised:
        native(ssp("cargo_airship_vpa"), parameters={"airship.enable_buoyancy": False}, stop_time=300)
    assert str(raised.value) == cause
    assert "left the ISA troposphere" in cause
    assert_identical(raised.value.partial, read_csv(csv_path), as_float=True)
    assert judge(raised.value.partial, finished=False)["pass"] is False


# --- acceptance and dispersion: the Rust definitions ----------------------------------------

def test_judge_gives_tools_missions_acceptance(ssp_dir, ssp, tools_exe, tmp_path):
    out = tmp_path / "mission"
    subprocess.run([str(tools_exe), "mission", "--ssp-dir", str(ssp_dir), "--out", str(out)],
                   check=True, capture_output=True, cwd=tools_exe.parent.parent.parent)
    expected = json.loads((out / "acceptance.json").read_text())
    for system, controller in zip(SYSTEMS, ("controller_vpa", "controller_frozen")):
        flight = native(ssp(system))
        assert judge(flight) == expected[controller]["mission"], system
        # either engine's array is judged the same: the metrics read only the acceptance columns
        assert judge(flight[["time", *airship_cosim.ACCEPTANCE_COLUMNS]]) == expected[controller]["mission"]
    long = native(ssp("cargo_airship_vpa"), stop_time=2400, outputs=list(airship_cosim.ACCEPTANCE_COLUMNS))
    assert airship_cosim.judge_equilibrium(long) == expected["controller_vpa"]["equilibrium"]


def test_dispersion_cases_are_tools_studys_cases(ssp_dir, ssp, tools_exe, tmp_path):
    out = tmp_path / "study"
    runs, seed = 3, 4242
    subprocess.run([str(tools_exe), "study", "dispersion", "--ssp-dir", str(ssp_dir), "--out", str(out),
                    "--dispersion-runs", str(runs), "--seed", str(seed), "--jobs", "2"],
                   check=True, capture_output=True, cwd=tools_exe.parent.parent.parent)
    with open(out / "dispersion" / "cases.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == runs
    with System(ssp("cargo_airship_vpa")) as system:
        for k, row in enumerate(rows):
            check_case(system, k, seed, row)


def same(ours: float, written: str) -> bool:
    """`ours` is the value a CSV cell wrote (Rust's shortest round-trip text, NaN as "NaN")."""
    theirs = float(written)
    return ours == theirs or (np.isnan(ours) and np.isnan(theirs))


def check_case(system, k: int, seed: int, row: dict):
    """Case k of `seed` drawn and flown here is the row `tools study dispersion` wrote."""
    assert (int(row["seed"]), int(row["stream"])) == (seed, k)
    parameters = system.dispersion_parameters(k, seed)
    assert {p.split("=")[0]: float(p.split("=")[1]) for p in row["parameters"].split(" ")} == parameters
    factors = airship_cosim.dispersion_factors(k, seed)
    assert all(parameters[n] == system.nominal(n) * f for n, f in zip(airship_cosim.DISPERSED, factors))
    acceptance = judge(system.simulate(parameters, outputs=list(airship_cosim.ACCEPTANCE_COLUMNS)))
    assert str(acceptance["pass"]).lower() == row["pass"]
    for metric in ("altitude_error_m", "pitch_rms_deg", "residual_p95", "final_ballast_kg", "max_abs_pitch_deg"):
        assert same(acceptance[metric], row[metric]), (k, metric, acceptance[metric], row[metric])


# --- the GIL --------------------------------------------------------------------------------

def test_missions_fly_with_the_gil_released(ssp):
    """Two missions in two threads overlap in time, and a Python thread keeps ticking while they
    fly; their results equal a mission flown alone."""
    with System(ssp("cargo_airship_vpa")) as system:
        fly_two_in_threads(system)


def fly_two_in_threads(system):
    outputs = list(airship_cosim.ACCEPTANCE_COLUMNS)
    alone = system.simulate(outputs=outputs)
    spans, results = {}, {}

    def fly(name):
        start = time.perf_counter()
        results[name] = system.simulate(outputs=outputs)
        spans[name] = (start, time.perf_counter())

    threads = [threading.Thread(target=fly, args=(name,)) for name in ("a", "b")]
    ticks = []
    for t in threads:
        t.start()
    while any(t.is_alive() for t in threads):
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    for t in threads:
        t.join()
    (a0, a1), (b0, b1) = spans["a"], spans["b"]
    overlap = min(a1, b1) - max(a0, b0)
    assert overlap > 0.5 * min(a1 - a0, b1 - b0), spans
    during = [t for t in ticks if max(a0, b0) < t < min(a1, b1)]
    assert len(during) > 10 and max(np.diff(during)) < 0.1, "the ticking thread stalled"
    for name in ("a", "b"):
        assert_identical(results[name], alone)
