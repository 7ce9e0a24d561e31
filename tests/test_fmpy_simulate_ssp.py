"""The packaged systems in fmpy's own SSP simulator (``fmpy.ssp.simulation.simulate_ssp``, FMPy
0.3.32), unchanged: the whole mission against our master in fmpy's coupling order
(docs/master.md, "fmpy's simulate_ssp"), every step of its start, and what it does with the
parameter bindings.

Its coupling order, read from its source (fmpy/ssp/simulation.py and ssd.py):

- one step size for every FMU, its ``step_size`` argument: it reads no annotation, so the
  controller steps at the base step, as in ``<stem>_omsimulator.ssp`` (its commands reach the
  plant one base step earlier than under our order: ecos's difference, test_ecos.py);
- it reads no DefaultExperiment (``stop_time`` is an argument, 1 s by default) and runs
  ``while t < stop_time`` with ``t += h`` in doubles, ``fmi2DoStep(t, h)``: the summed grid of
  our ``time_grid="summed"``. The sum after 120100 steps is 1200.9999999990528 s, so a
  ``stop_time`` of 1201 would take a 120101st step; FMPY_STOP_S = 1201 - h/2 takes the mission's
  120100;
- per component: fmi2Instantiate, fmi2SetupExperiment(start), the values of its
  ``parameter_set`` argument, enter and exit initialization mode at once: nothing is transferred
  during initialization, and every connector's value starts at 0, so the first step sees 0
  (false) on every connected input: our ``initial_inputs="zero"``. The controller's first
  sample finds a mass of 0, is skipped and gives the safe command (pump stopped, valves shut)
  for its first 0.02 s;
- each step, components in .ssd order: every input set from its connector, fmi2DoStep, every
  output read; then every connection copied (Jacobi, one step late, as ours);
- a row per step, labelled with the step's start time, holding the connectors' values at its
  end; no row at the start;
- the .ssp's ParameterBindings are parsed (each .ssv validated) but never applied: only the
  ``parameter_set`` argument is, with ``component.variable`` names. We pass it the bindings
  (``bindings``); the nominal .ssv values equal the FMUs' start values, so on the nominal
  mission this changes nothing, but it makes the run the system the .ssp describes. Its
  Boolean values need Python bools (``literal``): it sets the literal "false" as true.

So the prediction is our fmpy master on the OMSimulator variant with ``time_grid="summed"``
and ``initial_inputs="zero"``, and fmpy must equal it to the last bit: the tolerance is zero.
Its final altitude differs from ours by what our master computes between the two orders
(vpa: 2.99e-6 m, docs/master.md gives each part).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp as fmpy_simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, find_components, read_ssd

from fmu_support import simulate_ssp  # the fmpy engine
from fmu_support import BASE_STEP_S, COMPARED, MISSION_STOP_S, existing, rust_final, variant_of, with_ssv_value

FMPY_COUPLING = {"time_grid": "summed", "initial_inputs": "zero"}  # with the variant: fmpy's order
START_S = 2.0  # the start compared step by step: the first-step zeros and 99 controller samples
# Outputs of every type compared every second of the mission, beside COMPARED.
CONTROLLER = ("controller.pump_speed_cmd", "controller.mission_phase", "controller.cargo_release")


def literal(p: Parameter):
    """The value fmpy's simulate_ssp sets for `p` as it means: it sets a Boolean to
    ``value != 0.0`` (its own "TODO: convert literals"), so the parsed literal "false" would set
    it true; a Python bool is set as it is."""
    return p.value == "true" if p.type == "Boolean" else p.value


def bindings(ssp: Path) -> ParameterSet:
    """The values of the .ssp's parameter bindings, as fmpy parses them, in the one form its
    simulate_ssp applies: a ParameterSet of ``component.variable`` names."""
    components = find_components(read_ssd(str(ssp)).system)
    return ParameterSet(parameters=[
        Parameter(name=f"{component.name}.{p.name}", type=p.type, value=literal(p))
        for component in components for binding in component.parameterBindings
        for values in binding.parameterValues for p in values.parameters
    ])


def output_connectors(ssp: Path) -> list[str]:
    """``component.connector`` of every output connector of the .ssd: the outputs fmpy records."""
    components = find_components(read_ssd(str(ssp)).system)
    return [f"{c.name}.{connector.name}" for c in components for connector in c.connectors if connector.kind == "output"]


def fmpy_run(ssp: Path, stop_s: float, parameter_set: ParameterSet | None) -> np.ndarray:
    """fmpy's simulate_ssp on `ssp` at the base step for the stop_s / h steps to `stop_s`."""
    rows = fmpy_simulate_ssp(str(ssp), stop_time=stop_s - BASE_STEP_S / 2, step_size=BASE_STEP_S,
                             parameter_set=parameter_set)
    assert len(rows) == round(stop_s / BASE_STEP_S)
    return rows


def predicted_run(ssp: Path, stop_s: float, record_s: float, outputs=None) -> np.ndarray:
    """Our fmpy master on the variant of `ssp` (`<stem>_omsimulator.ssp` beside it) in fmpy's
    coupling order."""
    return simulate_ssp(variant_of(ssp), stop_time=stop_s, record_interval=record_s, outputs=outputs,
                        **FMPY_COUPLING)


def test_fmpy_simulate_ssp_steps_as_our_master_in_its_coupling_order(ssp_dir):
    """Every output connector of the .ssd (93: every output fmpy records) at every step of the
    first START_S, to the last bit."""
    packaged = existing(ssp_dir / "cargo_airship_vpa.ssp")
    theirs = fmpy_run(packaged, START_S, bindings(packaged))
    predicted = predicted_run(packaged, START_S, BASE_STEP_S, output_connectors(packaged))
    # fmpy's row k is labelled t_k and holds the outputs at t_{k+1}: our row k + 1
    assert np.array_equal(theirs["time"], predicted["time"][:-1])
    for name in predicted.dtype.names[1:]:
        assert np.array_equal(theirs[name], predicted[name][1:]), name
    # The first step's zero inputs: the controller's sample at t = 0 is skipped (safe command),
    # the one at 0.02 s finds the real inputs.
    fault, pump = theirs["controller.input_fault"], theirs["controller.pump_speed_cmd"]
    assert fault[0] and fault[1] and not fault[2:].any()
    assert pump[0] == 0 and pump[2] > 0


def test_fmpy_simulate_ssp_applies_its_parameter_set_not_the_bindings(ssp_dir, tmp_path):
    """An .ssv edit (start at 3 m) changes nothing in fmpy unless the bindings are passed as its
    parameter_set; then it flies the edited system as our master predicts."""
    packaged = existing(ssp_dir / "cargo_airship_vpa.ssp")
    edited = with_ssv_value(packaged, "airship.ssv", "initial_altitude", "3", tmp_path / "at_3_m.ssp")
    with_ssv_value(variant_of(packaged), "airship.ssv", "initial_altitude", "3", tmp_path / "at_3_m_omsimulator.ssp")
    ignored = fmpy_run(edited, START_S, None)["airship.altitude"]
    assert np.array_equal(ignored, fmpy_run(packaged, START_S, None)["airship.altitude"])
    assert ignored[0] > 49  # the FMU's start value, 50 m
    applied = fmpy_run(edited, START_S, bindings(edited))["airship.altitude"]
    predicted = predicted_run(edited, START_S, BASE_STEP_S, ["airship.altitude"])["airship.altitude"]
    assert np.array_equal(applied, predicted[1:])
    assert abs(applied[0] - 3) < 0.01  # 10 ms after a start at rest at 3 m


@pytest.mark.parametrize("system", ["cargo_airship_vpa", "cargo_airship_frozen"])
def test_fmpy_simulate_ssp_flies_the_mission_as_our_master_in_its_coupling_order(system, ssp_dir, tools_exe,
                                                                                  tmp_path):
    packaged = existing(ssp_dir / f"{system}.ssp")
    theirs = fmpy_run(packaged, MISSION_STOP_S, bindings(packaged))
    names = [*COMPARED, *CONTROLLER]
    predicted = predicted_run(packaged, MISSION_STOP_S, 1.0, names)
    every = round(1.0 / BASE_STEP_S)
    for name in names:  # every second, to the last bit
        assert np.array_equal(theirs[name][every - 1::every], predicted[name][1:]), name
    # The mission was flown: down from 50 m, cargo released, climbed out to about 167 m.
    assert theirs["controller.mission_phase"][-1] == 4 and theirs["controller.cargo_release"][-1]
    assert theirs["airship.altitude"].min() < 10 and theirs["airship.altitude"][-1] > 150

    # fmpy's final state differs from our master's on the .ssp and from our master's on the
    # variant (fmpy's order has the first-step zeros and the summed grid besides the early
    # commands) in every compared variable, so the equality above tells the three orders apart.
    final = theirs[-1]
    ours = rust_final(tools_exe, packaged, tmp_path / "ours.csv")
    ours_early_commands = rust_final(tools_exe, variant_of(packaged), tmp_path / "variant.csv")
    for name in COMPARED:
        assert final[name] != ours[name] and final[name] != ours_early_commands[name], name
