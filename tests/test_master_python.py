"""The fmpy master (python/airship_cosim) on a two-moc system: A runs the built-in valve
closure, B (external_valve_flow = true from b.ssv) takes A's valve_flow as its valve_flow_in.
Checked against the analytic coupling delay, against libcosimpy on the same .ssp (with the
OSP step-size hints) and against the Rust master's CSV. All three use libcosim 0.11's
fixed-step order (docs/master.md), so they agree bit for bit."""

from __future__ import annotations

import math
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

from airship_cosim import MasterError, SspError
from fmu_support import existing, libcosim_ssp
from fmu_support import simulate_ssp  # the fmpy engine

ROOT = Path(__file__).resolve().parent.parent
BASE_STEP = 0.005
Q0, T_V = 0.01, 0.25  # moc defaults: initial valve flow, closure duration

SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="two_moc"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations">
  <ssd:System name="pipes">
    <ssd:Elements>
      <ssd:Component name="A" source="resources/moc.fmu">
        <ssd:Connectors>
          <ssd:Connector name="valve_flow" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="B" source="resources/moc.fmu">
        <ssd:Connectors>
          <ssd:Connector name="valve_flow_in" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="valve_flow" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding source="b.ssv"/></ssd:ParameterBindings>
        B_ANNOTATIONS
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="A" startConnector="valve_flow" endElement="B" endConnector="valve_flow_in"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.5">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.005"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"""

HINT = """<ssd:Annotations><ssc:Annotation type="com.opensimulationplatform">
          <osp:StepSizeHint value="VALUE"/></ssc:Annotation></ssd:Annotations>"""

B_SSV = """<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet version="1.0" name="driven" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssv:Parameters>
    <ssv:Parameter name="external_valve_flow"><ssv:Boolean value="true"/></ssv:Parameter>EXTRA
  </ssv:Parameters>
</ssv:ParameterSet>
"""


@pytest.fixture(scope="module")
def moc_fmu(fmu_paths) -> Path:
    return existing(fmu_paths["moc"])


@pytest.fixture
def make_ssp(tmp_path, moc_fmu):
    """Writes a two-moc .ssp; ``hint`` is B's OSP step-size hint, ``extra`` more b.ssv lines."""

    def make(hint: str | None = None, extra: str = "", name: str = "two_moc.ssp") -> Path:
        path = tmp_path / name
        annotations = HINT.replace("VALUE", hint) if hint else ""
        with zipfile.ZipFile(path, "w") as archive:
            archive.writestr("SystemStructure.ssd", SSD.replace("B_ANNOTATIONS", annotations))
            archive.writestr("b.ssv", B_SSV.replace("EXTRA", extra))
            archive.write(moc_fmu, "resources/moc.fmu")
        return path

    return make


def closure_flow(t: float) -> float:
    """The moc's built-in half-cosine closure Q0 (1 + cos(pi t / t_v)) / 2."""
    if t <= 0:
        return Q0
    if t >= T_V:
        return 0.0
    return 0.5 * Q0 * (1 + math.cos(math.pi * t / T_V))


def test_b_sees_as_valve_flow_one_macro_step_late(make_ssp):
    result = simulate_ssp(make_ssp(), record_interval=BASE_STEP)
    assert result.dtype.names[0] == "time"
    assert "B.valve_flow" in result.dtype.names and "A.grid_time" in result.dtype.names
    assert len(result) == 101
    a, b = result["A.valve_flow"], result["B.valve_flow"]
    for k, t in enumerate(result["time"]):
        assert t == k * 5_000_000 / 1e9
        assert abs(a[k] - closure_flow(t)) < 1e-15
    # B's flow over step k-1 is A's output at t_{k-1}, held: exactly one macro step of delay.
    assert b[0] == Q0
    assert np.array_equal(b[1:], a[:-1])
    assert b[25] - a[25] > 1e-4  # mid-closure the delay is h dQ/dt


def test_b_at_twice_the_base_step_holds_and_lags_by_its_own_step(make_ssp):
    result = simulate_ssp(make_ssp(hint="0.01"), record_interval=BASE_STEP)
    a, b = result["A.valve_flow"], result["B.valve_flow"]
    for k in range(len(result)):
        started = k // 2 * 2 - 2  # B's latest completed step started here
        assert b[k] == (a[started] if started >= 0 else Q0), k


def test_other_importers_time_grid_and_initial_inputs(make_ssp):
    """The two options that make our master predict ecos and fmpy's simulate_ssp
    (docs/master.md): times summed in doubles; no initial transfer, every input 0 at the first
    step, then one step late as before."""
    summed = simulate_ssp(make_ssp(), record_interval=BASE_STEP, time_grid="summed")
    times = [0.0]
    for _ in range(100):
        times.append(times[-1] + BASE_STEP)
    assert list(summed["time"]) == times and times[-1] != 0.5
    a, b = summed["A.valve_flow"], summed["B.valve_flow"]
    assert np.array_equal(b[1:], a[:-1])

    zero = simulate_ssp(make_ssp(), record_interval=BASE_STEP, initial_inputs="zero")
    a, b = zero["A.valve_flow"], zero["B.valve_flow"]
    assert a[0] == Q0 and b[1] == 0.0  # B's first step took 0, not A's initial output
    assert np.array_equal(b[2:], a[1:-1])
    with pytest.raises(MasterError, match="time_grid 'seconds': expected 'nanoseconds' or 'summed'"):
        simulate_ssp(make_ssp(), time_grid="seconds")
    with pytest.raises(MasterError, match="initial_inputs 'none': expected 'transferred' or 'zero'"):
        simulate_ssp(make_ssp(), initial_inputs="none")


def test_bindings_overrides_outputs_and_replacements(make_ssp, moc_fmu):
    ssp = make_ssp()
    same = simulate_ssp(ssp, parameters={"B.external_valve_flow": False}, outputs=["A.valve_flow", "B.valve_flow"])
    assert same.dtype.names == ("time", "A.valve_flow", "B.valve_flow")
    assert len(same) == 6  # 0.5 s at the default 0.1 s interval, plus t = 0
    assert np.array_equal(same["A.valve_flow"], same["B.valve_flow"])
    faster = simulate_ssp(ssp, parameters={"A.closure_duration": "0.1"}, outputs=["B.valve_flow"], stop_time=0.2)
    assert faster["time"][-1] == 0.2 and faster["B.valve_flow"][-1] == 0.0
    # The FMU of a component can be replaced (what controller= does for "controller").
    swapped = simulate_ssp(ssp, fmus={"B": moc_fmu}, outputs=["B.valve_flow"])
    assert np.array_equal(swapped["B.valve_flow"], simulate_ssp(ssp, outputs=["B.valve_flow"])["B.valve_flow"])


def test_errors_name_the_place(make_ssp, tmp_path):
    ssp = make_ssp()
    with pytest.raises(MasterError, match=r"parameter override 'A.cels=3': no variable of that name in FMU 'moc'"):
        simulate_ssp(ssp, parameters={"A.cels": 3})
    with pytest.raises(MasterError, match=r"no component 'C' \(components: A, B\)"):
        simulate_ssp(ssp, parameters={"C.cells": 3})
    with pytest.raises(MasterError, match="cannot replace the FMU of 'controller': no such component"):
        simulate_ssp(ssp, controller=tmp_path / "x.fmu")
    with pytest.raises(MasterError, match="step size hint 0.0075 s is not an integer multiple of the base step 0.005 s"):
        simulate_ssp(make_ssp(hint="0.0075", name="bad_hint.ssp"))
    folder = tmp_path / "unpacked"
    with zipfile.ZipFile(ssp) as archive:
        archive.extractall(folder)
    (folder / "resources" / "moc.fmu").unlink()
    with pytest.raises(SspError, match=r"SystemStructure.ssd:9: component 'A': FMU 'resources/moc.fmu' is missing"):
        simulate_ssp(folder)
    ssd = folder / "SystemStructure.ssd"
    ssd.write_text(ssd.read_text().replace('startConnector="valve_flow"', 'startConnector="valve_flux"'))
    with pytest.raises(SspError, match=r"SystemStructure.ssd:24: connection names connector 'valve_flux'"):
        simulate_ssp(folder)


def test_a_failing_fmu_stops_the_run_keeping_the_rows_until_then(make_ssp):
    # Explicit friction with R |Q| > B is unstable: B's state overflows once its valve moves
    # (a 13.5 mm pipe at the declared largest friction factor; 14 mm stays stable to 0.5 s).
    extra = ('\n    <ssv:Parameter name="friction_factor"><ssv:Real value="1.0"/></ssv:Parameter>'
             '\n    <ssv:Parameter name="pipe_diameter"><ssv:Real value="0.0135"/></ssv:Parameter>')
    with pytest.raises(MasterError) as failure:
        simulate_ssp(make_ssp(extra=extra), record_interval=0.01)
    message = str(failure.value)
    assert message.startswith("component 'B' failed at t = ")
    assert "non-finite" in message
    failed_at = float(message.split("t = ")[1].split(" s")[0])
    partial = failure.value.partial
    assert 0.02 < failed_at < 0.5
    assert np.allclose(partial["time"], np.arange(len(partial)) * 0.01)
    assert 0 <= failed_at - partial["time"][-1] < 0.01


def libcosim_run(ssp: Path, steps: int, names: list[str]) -> np.ndarray:
    """libcosimpy on the same .ssp (base step and hints from the OSP annotations), the
    last-value observer read after every base step."""
    execution, observer, refs = libcosim_ssp(ssp, names)
    rows = []
    for _ in range(steps):
        assert execution.step()
        rows.append([observer.last_real_values(i, [vr])[0] for i, vr in refs.values()])
    return np.array(rows)


@pytest.mark.parametrize("hint", [None, "0.01"])
def test_libcosimpy_gives_the_same_trajectories(make_ssp, hint):
    ssp = make_ssp(hint=hint)
    names = ["A.valve_flow", "A.reaction_force", "B.valve_flow", "B.valve_head", "B.reaction_force", "B.valve_flow_rate"]
    ours = simulate_ssp(ssp, record_interval=BASE_STEP, outputs=names)
    theirs = libcosim_run(ssp, 100, names)
    for column, name in enumerate(names):
        # Same coupling order, same time grid: identical to the last bit.
        assert np.array_equal(ours[name][1:], theirs[:, column]), name


@pytest.mark.parametrize("hint", [None, "0.01"])
def test_the_rust_master_writes_the_same_results(make_ssp, tmp_path, hint):
    ssp = make_ssp(hint=hint)
    csv = tmp_path / "rust.csv"
    subprocess.run(
        ["cargo", "run", "--release", "-q", "-p", "tools", "--", "run", str(ssp), "--out", str(csv), "--record-interval", "0.005"],
        cwd=ROOT,
        check=True,
    )
    rust = np.genfromtxt(csv, delimiter=",", names=True, deletechars="")
    ours = simulate_ssp(ssp, record_interval=BASE_STEP)
    assert rust.dtype.names == ours.dtype.names
    for name in ours.dtype.names:
        assert np.array_equal(rust[name], ours[name].astype(float)), name
