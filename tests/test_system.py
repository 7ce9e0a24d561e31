"""The cargo-airship system (ssp/SystemStructure.ssd as packaged by `tools build`) through the
three masters of docs/master.md, with a third-party controller, and with bad input.

- The Rust master runs through the CLI (`target/release/tools run`) and is read back from its
  CSV; the fmpy master is `airship_cosim.simulate_ssp`; libcosimpy 0.0.6 runs the .ssp itself.
- Both packaged systems fly the whole mission (MISSION_STOP_S, 1201 s); nothing here depends on
  the mission's exact numbers (the controller is being tuned), only on the masters agreeing
  with each other and with the documented coupling order. fmpy's own simulate_ssp and ecos,
  whose coupling orders differ, are in test_fmpy_simulate_ssp.py and test_ecos.py.
"""

from __future__ import annotations

import math
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from airship_cosim import MasterError
from fmu_support import BASE_STEP_S, MISSION_STOP_S, existing, libcosim_ssp, read_csv, run_cli
from fmu_support import simulate_ssp  # the fmpy engine

MINIMAL_SOURCE = Path(__file__).resolve().parent / "minimal_controller"
SYSTEMS = ("cargo_airship_vpa", "cargo_airship_frozen")
RECORD_S = 0.1
CONTROLLER_STEP_S = 0.02  # the .ssd's osp:StepSizeHint
RATED_SPEED_RAD_S = 151.84364492350667  # 1450 rpm, the interface's top pump speed


@pytest.fixture(scope="module")
def ssp(ssp_dir):
    return lambda system: existing(ssp_dir / f"{system}.ssp")


@pytest.fixture(scope="module")
def rust_mission(ssp, tools_exe, tmp_path_factory):
    """The Rust master's CSV of the mission (every output every RECORD_S), per system, run once."""
    cache = {}

    def run(system: str) -> np.ndarray:
        if system not in cache:
            csv = tmp_path_factory.mktemp("rust") / f"{system}.csv"
            done = run_cli(tools_exe, ssp(system), "--stop-time", MISSION_STOP_S, "--out", csv)
            assert done.returncode == 0, done.stderr
            cache[system] = read_csv(csv)
        return cache[system]

    return run


# --- 1. Rust master vs fmpy master --------------------------------------------------------

@pytest.mark.parametrize("system", SYSTEMS)
def test_rust_and_fmpy_masters_are_bit_identical_on_the_mission(system, ssp, rust_mission):
    """Same FMU binaries, same FMI calls in the same order (libcosim's Jacobi order,
    docs/master.md), same doubles for the times and steps: every recorded column, altitude,
    pitch, total mass and tank volumes included, is equal to the last bit at every row of the
    1201 s mission; no tolerance is needed."""
    rust = rust_mission(system)
    ours = simulate_ssp(ssp(system), stop_time=MISSION_STOP_S)
    phase = ours["controller.mission_phase"]
    altitude = ours["airship.altitude"]
    assert phase[0] == 1 and phase[-1] == 4, "the mission must go from the descent to the climb"
    assert altitude[0] - altitude.min() > 40 and altitude[-1] > 150, "down from 50 m, up to about 167 m"
    assert len(ours) == round(MISSION_STOP_S / RECORD_S) + 1
    assert rust.dtype.names == ours.dtype.names
    for name in ours.dtype.names:
        assert np.array_equal(rust[name], ours[name].astype(float)), name


# --- 2. libcosimpy ------------------------------------------------------------------------

LIBCOSIM_COLUMNS = {
    "airship.altitude": "real",
    "airship.pitch": "real",
    "airship.total_mass": "real",
    "sbs.volume_middle": "real",
    "controller.pump_speed_cmd": "real",
    "controller.valve_middle_cmd": "real",
    "controller.fill_split": "real",
    "controller.mission_phase": "integer",
    "controller.cargo_release": "boolean",
}


LIBCOSIM_RECORD_S = 1.0  # the observer is read through ctypes: every 0.1 s would take 2.5 x as long


def libcosim_run(ssp_path: Path, stop_s: float, every_s: float) -> dict[str, np.ndarray]:
    """libcosimpy on the .ssp archive itself (from_ssp_file also takes the unpacked folder or its
    SystemStructure.ssd): base step and the controller's 0.02 s from the OSP annotations,
    the last-value observer read every `every_s`."""
    execution, observer, refs = libcosim_ssp(ssp_path, LIBCOSIM_COLUMNS)
    readers = {
        name: (getattr(observer, f"last_{kind}_values"), *refs[name]) for name, kind in LIBCOSIM_COLUMNS.items()
    }
    base_steps = round(every_s / BASE_STEP_S)
    rows = {name: [] for name in LIBCOSIM_COLUMNS}
    for _ in range(round(stop_s / every_s)):
        assert execution.step(base_steps)
        for name, (read, slave, ref) in readers.items():
            rows[name].append(read(slave, [ref])[0])
    assert execution.status().current_time == round(stop_s * 1e9)
    return {name: np.array(values, dtype=float) for name, values in rows.items()}


@pytest.mark.parametrize("system", SYSTEMS)
def test_libcosimpy_flies_the_mission_multi_rate_with_our_trajectory(system, ssp, rust_mission):
    """libcosim 0.11 (inside libcosimpy 0.0.6) reads the same OSP step sizes (0.01 s base,
    controller 0.02 s) and its fixed_step_algorithm has the coupling order both our masters
    reproduce: Jacobi, every connection one macro step late, a slow producer's output held
    until its next step ends, transfers every lcm of the two step multipliers, times as
    integer nanoseconds. Its other differences from us (parameters set before
    fmi2SetupExperiment, only the first parameter binding of a component) do not apply: our
    FMUs treat parameters set before and after setup alike and each component has one binding.
    So the tolerance is zero: altitude, pitch, mass, a tank volume and the controller's outputs
    (Real, Integer and Boolean) are bit-identical every second of the 1201 s mission.

    That libcosim really stepped the controller at 0.02 s is shown by the same system without
    the step-size hint (``<stem>_omsimulator.ssp``: controller at 0.01 s, its commands reach
    the plant one base step sooner): that trajectory is a different one."""
    every = round(LIBCOSIM_RECORD_S / RECORD_S)
    ours = rust_mission(system)[every::every]
    theirs = libcosim_run(ssp(system), MISSION_STOP_S, LIBCOSIM_RECORD_S)
    for name, values in theirs.items():
        assert np.array_equal(values, ours[name]), name
    assert theirs["controller.mission_phase"][-1] == 4 and theirs["controller.cargo_release"].any()

    single = rust_mission(f"{system}_omsimulator")[every::every]
    for name in ("controller.pump_speed_cmd", "airship.altitude", "airship.pitch", "sbs.volume_middle"):
        assert not np.array_equal(single[name], theirs[name]), name


# --- 3. a third-party controller ----------------------------------------------------------

@pytest.fixture(scope="module")
def minimal_fmu(tmp_path_factory) -> Path:
    """tests/minimal_controller compiled with gcc (no project code, no FMI headers) and zipped."""
    build = tmp_path_factory.mktemp("minimal_controller")
    binary = build / "binaries" / "linux64" / "minimal_controller.so"
    binary.parent.mkdir(parents=True)
    subprocess.run(
        ["gcc", "-std=c99", "-O2", "-ffp-contract=off", "-Wall", "-Wextra", "-Werror", "-shared", "-fPIC",
         "-o", str(binary), str(MINIMAL_SOURCE / "controller.c"), "-lm"],
        check=True,
    )
    fmu = build / "minimal_controller.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.write(MINIMAL_SOURCE / "modelDescription.xml", "modelDescription.xml")
        archive.write(binary, "binaries/linux64/minimal_controller.so")
        archive.write(MINIMAL_SOURCE / "controller.c", "sources/controller.c")
    return fmu


def interface(fmu: Path) -> list[tuple[str, str, str]]:
    md = read_model_description(str(fmu))
    return [(v.name, v.type, v.causality) for v in md.modelVariables if v.causality in ("input", "output")]


def test_the_minimal_controller_is_a_valid_fmu_with_the_published_interface(minimal_fmu, fmu_paths):
    assert validate_fmu(str(minimal_fmu)) == []
    theirs = read_model_description(str(minimal_fmu))
    ours = read_model_description(str(existing(fmu_paths["controller_vpa"])))
    assert theirs.guid != ours.guid and theirs.coSimulation.modelIdentifier == "minimal_controller"
    # Written from docs/controller-interface.md alone; our controllers conform to the same tables.
    assert sorted(interface(minimal_fmu)) == sorted(interface(fmu_paths["controller_vpa"]))


def minimal_law(rows: np.ndarray) -> dict[str, np.ndarray]:
    """The law of tests/minimal_controller/controller.c evaluated on each recorded row's sensor
    readings (what the controller reads). A controller step from t_k uses the inputs of t_k and
    its outputs are read when the step ends, so with rows every controller step the outputs of
    row i are the law of row i-1."""
    altitude, climb = rows["sensors.baro_altitude"][:-1], rows["sensors.gnss_climb_rate"][:-1]
    excess = climb - np.clip(0.1 * (3.0 - altitude), -0.7, 0.7)
    released = np.logical_or.accumulate((np.abs(altitude - 3.0) <= 0.5) & (np.abs(climb) <= 0.05))
    return {
        "controller.pump_speed_cmd": RATED_SPEED_RAD_S * np.clip(5.0 * excess, 0.0, 1.0),
        "controller.valve_middle_cmd": np.clip(-2.0 * excess, 0.0, 1.0),
        "controller.cargo_release": released,
        "controller.mission_phase": np.where(released, 2, 1),
    }


def test_tools_run_flies_the_minimal_controller_with_its_own_law(minimal_fmu, ssp, tools_exe, tmp_path):
    csv = tmp_path / "minimal.csv"
    system = ssp("cargo_airship_vpa")
    done = run_cli(tools_exe, system, "--controller", minimal_fmu, "--stop-time", 60,
                   "--record-interval", CONTROLLER_STEP_S, "--out", csv)
    assert done.returncode == 0, done.stderr
    rows = read_csv(csv)
    assert len(rows) == 3001 and rows["time"][-1] == 60
    # Before the first step: the at-rest command (the FMU's start values).
    first = rows[0]
    assert first["controller.pump_speed_cmd"] == 0 and first["controller.valve_middle_cmd"] == 0
    assert first["controller.fill_split"] == 0.5 and first["controller.mission_phase"] == 1
    # After it: exactly the minimal law, not our controller's.
    law = minimal_law(rows)
    for name, expected in law.items():
        assert np.array_equal(rows[name][1:], expected.astype(float)), name
    for name in ("valve_front_cmd", "valve_rear_cmd", "allocation_residual", "pitch_moment_request", "input_fault"):
        assert not rows[f"controller.{name}"].any(), name
    assert np.all(rows["controller.fill_split"] == 0.5)
    # Until a release, phase_time is the time since the start: t_k + h computed in the FMU,
    # the master's t_{k+1} to within rounding.
    descent = np.concatenate(([True], ~law["controller.cargo_release"]))
    assert descent.sum() > 100
    assert np.allclose(rows["controller.phase_time"][descent], rows["time"][descent], rtol=0, atol=1e-12)
    # The plant flew these commands: the pump ran, water came in, the ship went down.
    assert rows["sbs.pump_speed"].max() > 0 and rows["sbs.volume_middle"].max() > 0.01
    assert rows["airship.altitude"][-1] < 45

    # The fmpy master with the same controller swap gives the same file.
    ours = simulate_ssp(system, controller=minimal_fmu, stop_time=60, record_interval=CONTROLLER_STEP_S)
    assert ours.dtype.names == rows.dtype.names
    for name in ours.dtype.names:
        assert np.array_equal(ours[name].astype(float), rows[name]), name


def test_the_minimal_controllers_cargo_release_reaches_the_plant_one_step_later(minimal_fmu, ssp, tools_exe, tmp_path):
    """Started at the hover the law releases at its first sample; the airship sees the Boolean
    one controller step later (Jacobi) and unloads from then on. On ideal sensors, so that the
    first sample reads the start at rest as it is (on measurements the GNSS climb rate's
    0.08 m/s noise decides at which sample the C law's 0.05 m/s release condition holds)."""
    csv = tmp_path / "release.csv"
    done = run_cli(tools_exe, ssp("cargo_airship_vpa_ideal"), "--controller", minimal_fmu, "--stop-time", 2,
                   "--record-interval", CONTROLLER_STEP_S, "--param", "airship.initial_altitude=3", "--out", csv)
    assert done.returncode == 0, done.stderr
    rows = read_csv(csv)
    release, phase = rows["controller.cargo_release"], rows["controller.mission_phase"]
    assert release[0] == 0 and np.all(release[1:] == 1) and np.all(phase[1:] == 2)
    releasing, cargo = rows["airship.cargo_releasing"], rows["airship.cargo_mass"]
    assert releasing[1] == 0 and np.all(releasing[2:] == 1)
    assert cargo[1] == cargo[0] and np.all(np.diff(cargo[1:]) < 0)


# --- 4. bad input through the CLI ---------------------------------------------------------

@pytest.fixture(scope="module")
def unpacked(ssp, tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("unpacked") / "cargo_airship_vpa"
    with zipfile.ZipFile(ssp("cargo_airship_vpa")) as archive:
        archive.extractall(folder)
    return folder


def edit_ssd(folder: Path, old: str, new: str) -> int:
    """Replaces the one occurrence of `old` in the .ssd; returns its line number."""
    ssd = folder / "SystemStructure.ssd"
    text = ssd.read_text()
    assert text.count(old) == 1, old
    ssd.write_text(text.replace(old, new))
    return text[: text.index(old)].count("\n") + 1


def line_of(folder: Path, fragment: str) -> int:
    text = (folder / "SystemStructure.ssd").read_text()
    assert text.count(fragment) == 1, fragment
    return text[: text.index(fragment)].count("\n") + 1


def malformed_xml(folder):
    line = edit_ssd(folder, 'name="roll" kind="output"><ssc:Real/></ssd:Connector>',
                    'name="roll" kind="output"><ssc:Real/></ssd:Connecter>')
    return [], [f"SystemStructure.ssd:{line}: malformed XML", "</ssd:Connecter>"]


def missing_fmu(folder):
    (folder / "resources" / "sbs.fmu").unlink()
    line = line_of(folder, '<ssd:Component name="sbs"')
    return [], [f"SystemStructure.ssd:{line}: component 'sbs': FMU 'resources/sbs.fmu' is missing"]


def missing_controller_fmu(folder):
    line = line_of(folder, '<ssd:Component name="controller"')
    return ["--controller", folder / "no_such_controller.fmu"], [
        f"SystemStructure.ssd:{line}: component 'controller'", "no_such_controller.fmu: No such file"]


def unknown_connector(folder):
    line = edit_ssd(folder, 'endElement="controller" endConnector="gnss_climb_rate"',
                    'endElement="controller" endConnector="gnss_climbrate"')
    return [], [f"SystemStructure.ssd:{line}: connection names connector 'gnss_climbrate', which component 'controller' does not declare"]


def connection_type_mismatch(folder):
    line = edit_ssd(folder, 'startElement="controller" startConnector="cargo_release"',
                    'startElement="controller" startConnector="fill_split"')
    return [], [f"SystemStructure.ssd:{line}: connection controller.fill_split -> airship.cargo_release: type mismatch, Real -> Boolean"]


def declared_type_differs_from_the_fmu(folder):
    # Both ends declared Real, so the connection agrees with itself but not with the FMUs.
    airship = edit_ssd(folder, '<ssd:Connector name="cargo_release" kind="input"><ssc:Boolean/>',
                       '<ssd:Connector name="cargo_release" kind="input"><ssc:Real/>')
    controller = edit_ssd(folder, '<ssd:Connector name="cargo_release" kind="output"><ssc:Boolean/>',
                          '<ssd:Connector name="cargo_release" kind="output"><ssc:Real/>')
    places = {airship: "airship", controller: "controller"}
    return [], [lambda err: any(
        f"SystemStructure.ssd:{line}: component '{component}': connector 'cargo_release' is declared Real "
        "but the FMU's variable is Boolean" in err for line, component in places.items())]


def unknown_parameter(folder):
    return ["--param", "airship.no_such_parameter=1"], [
        "parameter override 'airship.no_such_parameter=1': no variable of that name in FMU 'airship'"]


def unknown_component_parameter(folder):
    return ["--param", "ship.initial_altitude=3"], [
        "parameter override 'ship.initial_altitude=3': no component 'ship' (components: airship, sbs, sensors, controller)"]


def parameter_value_of_the_wrong_type(folder):
    return ["--param", "airship.initial_altitude=high"], [
        "parameter override 'airship.initial_altitude=high': \"high\" is not a valid Real value"]


@pytest.mark.parametrize("case", [
    malformed_xml, missing_fmu, missing_controller_fmu, unknown_connector, connection_type_mismatch,
    declared_type_differs_from_the_fmu, unknown_parameter, unknown_component_parameter,
    parameter_value_of_the_wrong_type,
], ids=lambda case: case.__name__)
def test_bad_input_is_refused_before_the_run_naming_the_place(case, unpacked, tools_exe, tmp_path):
    folder = tmp_path / "system"
    shutil.copytree(unpacked, folder)
    args, expected = case(folder)
    csv = tmp_path / "run.csv"
    done = run_cli(tools_exe, folder, *args, "--stop-time", 1, "--out", csv)
    assert done.returncode != 0
    assert done.stderr.startswith("error: ") and "panicked" not in done.stderr
    for fragment in expected:
        assert fragment(done.stderr) if callable(fragment) else fragment in done.stderr, done.stderr
    assert not csv.exists(), "nothing ran, so no results file"


FAILURE = "airship.enable_buoyancy=false"  # the ship falls through the ISA troposphere's floor


def test_an_fmu_failing_mid_run_stops_it_keeping_every_row_until_then(ssp, tools_exe, tmp_path):
    system = ssp("cargo_airship_vpa")
    csv = tmp_path / "falling.csv"
    done = run_cli(tools_exe, system, "--param", FAILURE, "--stop-time", 300, "--out", csv)
    assert done.returncode != 0 and "panicked" not in done.stderr
    message = done.stderr
    assert f"the rows up to the failure are in {csv}" in message
    assert "component 'airship' failed at t = " in message
    assert "fmi2DoStep returned fmi2Error" in message and "left the ISA troposphere" in message
    failed_at = float(message.split("failed at t = ")[1].split(" s")[0])
    assert 1.0 < failed_at < 300.0  # mid-run, not at initialization nor at the end

    # Complete up to the failure: a row every 0.1 s from 0, the last one the last recording time
    # at or before the start of the failed step, every field a finite number.
    lines = csv.read_text().splitlines()
    header = lines[0].split(",")
    assert all(len(line.split(",")) == len(header) and "" not in line.split(",") for line in lines[1:])
    rows = read_csv(csv)
    times = rows["time"]
    assert np.array_equal(times, np.arange(len(rows)) * 100_000_000 / 1e9)  # the master's nanosecond grid
    assert len(rows) == math.floor(failed_at / RECORD_S + 1e-9) + 1
    assert 0 <= failed_at - times[-1] < RECORD_S
    assert all(np.all(np.isfinite(rows[name])) for name in rows.dtype.names)
    # The last row is the state before the failed step: still inside the troposphere, falling.
    assert -1000.0 <= rows["airship.altitude"][-1] < rows["airship.altitude"][0]
    assert rows["airship.vertical_speed"][-1] < -1.0

    # The fmpy master stops at the same step with the same rows.
    with pytest.raises(MasterError) as failure:
        simulate_ssp(system, parameters={"airship.enable_buoyancy": False}, stop_time=300)
    assert str(failure.value).startswith(f"component 'airship' failed at t = {failed_at} s")
    assert "left the ISA troposphere" in str(failure.value)
    partial = failure.value.partial
    assert partial.dtype.names == rows.dtype.names
    for name in rows.dtype.names:
        assert np.array_equal(partial[name].astype(float), rows[name]), name
