"""The FMUs seen from outside, through third-party importers (issue 2).

fmpy validates every FMU and simulates the moc FMU; libcosimpy loads and steps it. The FMI 2.0
interface is then probed through fmpy's FMU2Slave: every bad call must return fmi2Error with a
logged reason and leave the process alive; FMU state save/restore and serialization must be
bit-identical; instances must not leak and must not interfere across threads.
"""

from __future__ import annotations

import math
import os
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from fmu_support import FMI2_ERROR, FMU_NAMES, assert_refused, existing

# The paper's reference case (SPEC section 8): peak valve reaction 4.507 kN, Q0 = 0.01 m3/s
# closed along a half-cosine over t_v = 0.25 s.
PEAK_REACTION_N = 4507.0
INITIAL_FLOW_M3_S = 0.01
CLOSURE_DURATION_S = 0.25
STEP_S = 1e-3


@pytest.fixture(scope="module")
def moc(open_fmu):
    return open_fmu("moc")


@pytest.fixture
def slave(moc):
    instance = moc.slave("moc")
    yield instance
    instance.free()


def run(instance, start_time: float, steps: int, names=("reaction_force", "valve_head")):
    """Steps `steps` times by STEP_S from `start_time`; returns the outputs as an array."""
    rows = []
    for k in range(steps):
        instance.slave.doStep(start_time + k * STEP_S, STEP_S)
        rows.append(instance.get(*names))
    return np.array(rows)


# --- third-party importers -------------------------------------------------------------------


@pytest.mark.parametrize("name", FMU_NAMES)
def test_fmpy_validation_finds_no_problem(fmu_paths, name):
    assert validate_fmu(str(existing(fmu_paths[name]))) == []


def test_fmpy_simulates_the_reference_closure_in_co_simulation(moc):
    result = simulate_fmu(
        str(moc.path),
        fmi_type="CoSimulation",
        stop_time=2.0,
        output_interval=STEP_S,
        output=["valve_flow", "reaction_force"],
    )
    assert result["time"][-1] == pytest.approx(2.0)
    time, flow, force = result["time"], result["valve_flow"], result["reaction_force"]
    assert flow[0] == pytest.approx(INITIAL_FLOW_M3_S)
    # Closed after t_v (the outputs belong to the last CFL-one grid point, <= 0.42 ms behind).
    assert np.all(np.abs(flow[time >= CLOSURE_DURATION_S + 1e-3]) < 1e-12)
    assert force.max() == pytest.approx(PEAK_REACTION_N, abs=5.0)


def test_libcosimpy_loads_and_steps_the_moc_fmu(moc):
    execution = CosimExecution.from_step_size(step_size=int(STEP_S * 1e9))
    index = execution.add_local_slave(
        local_slave=CosimLocalSlave(fmu_path=str(moc.path), instance_name="moc")
    )
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    assert execution.simulate_until(target_time=int(0.1e9))
    vr = [moc.vr["reaction_force"], moc.vr["grid_time"]]
    force, grid_time = observer.last_real_values(slave_index=index, variable_references=vr)

    # The same 100 steps through fmpy.
    instance = moc.slave("reference")
    instance.initialize()
    expected_force, expected_grid_time = run(instance, 0.0, 100, ("reaction_force", "grid_time"))[-1]
    instance.free()
    assert grid_time == pytest.approx(expected_grid_time, abs=1e-12)
    assert force == pytest.approx(expected_force, rel=1e-12)
    assert force > 1000.0  # mid-closure: the surge is under way


# --- robustness: every bad call is fmi2Error with a logged reason ---------------------------


def test_wrong_call_order_is_refused(slave):
    s = slave.slave
    assert_refused(slave, lambda: s.doStep(0.0, STEP_S), "fmi2DoStep")
    assert_refused(slave, lambda: s.exitInitializationMode(), "fmi2ExitInitializationMode")
    slave.initialize()
    assert_refused(slave, lambda: s.setupExperiment(startTime=0.0), "fmi2SetupExperiment")
    assert_refused(slave, lambda: s.enterInitializationMode(), "fmi2EnterInitializationMode")
    # Still usable after the refusals.
    s.doStep(0.0, STEP_S)


def test_unknown_value_references_and_wrong_types_are_refused(slave, moc):
    s = slave.slave
    unknown = max(moc.vr.values()) + 1000
    slave.initialize()
    assert_refused(slave, lambda: s.getReal([unknown]), str(unknown))
    assert_refused(slave, lambda: s.setReal([unknown], [1.0]), str(unknown))
    # cells is an Integer: reading it as Real is a wrong base type.
    assert_refused(slave, lambda: s.getReal([moc.vr["cells"]]), str(moc.vr["cells"]))


def test_nan_and_infinite_values_are_refused(slave, moc):
    s = slave.slave
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    assert_refused(slave, lambda: s.setReal([moc.vr["pipe_length"]], [math.nan]), "pipe_length")
    s.exitInitializationMode()
    assert_refused(slave, lambda: s.setReal([moc.vr["valve_flow_in"]], [math.inf]), "valve_flow_in")
    assert_refused(slave, lambda: s.doStep(math.nan, STEP_S), "fmi2DoStep")


def test_negative_parameters_are_refused_when_set(slave, moc):
    s = slave.slave
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    assert_refused(slave, lambda: s.setReal([moc.vr["pipe_length"]], [-50.0]), "pipe_length")
    assert_refused(slave, lambda: s.setReal([moc.vr["friction_factor"]], [-0.02]), "friction_factor")
    assert_refused(slave, lambda: s.setInteger([moc.vr["cells"]], [-100]), "cells")
    # None of the refused values was applied: initialization succeeds with the defaults.
    s.exitInitializationMode()
    assert s.getInteger([moc.vr["cells"]]) == [100]
    assert slave.get("pipe_length") == [50.0]


def test_out_of_range_parameters_are_refused_at_exit_initialization_mode(slave, moc):
    s = slave.slave
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    # Within the declared min (0) but not physical: the model rejects it when initializing.
    s.setReal([moc.vr["closure_duration"]], [0.0])
    assert_refused(slave, lambda: s.exitInitializationMode(), "closure_duration")
    # The importer can fix the parameter and initialize.
    s.setReal([moc.vr["closure_duration"]], [CLOSURE_DURATION_S])
    s.exitInitializationMode()


def test_zero_and_negative_steps_are_refused_and_tiny_steps_accepted(slave):
    s = slave.slave
    slave.initialize()
    assert_refused(slave, lambda: s.doStep(0.0, 0.0), "communicationStepSize")
    assert_refused(slave, lambda: s.doStep(0.0, -STEP_S), "communicationStepSize")
    # OMSimulator ends runs with steps of this size (SPEC section 3).
    s.doStep(0.0, 2e-14)
    s.doStep(2e-14, STEP_S)


def test_setting_a_fixed_parameter_after_initialization_is_refused(slave, moc):
    slave.initialize()
    assert_refused(slave, lambda: slave.slave.setReal([moc.vr["pipe_length"]], [60.0]), "pipe_length")
    assert slave.get("pipe_length") == [50.0]


def test_null_pointers_are_refused(slave, moc):
    s = slave.slave
    slave.initialize()
    assert_refused(slave, lambda: s.fmi2GetReal(s.component, None, 1, None), "fmi2GetReal")
    # A null instance has no logger to report through: only the status can tell.
    with pytest.raises(FMICallException) as raised:
        s.fmi2DoStep(None, 0.0, STEP_S, 1)
    assert raised.value.status == FMI2_ERROR


def test_with_two_live_instances_each_error_reaches_the_log_of_its_own_instance(moc):
    # fmpy hands every instance's messages to the logger registered last (second's), so only
    # the componentEnvironment the FMU passes back with each message tells them apart.
    first, second = moc.slave("first"), moc.slave("second")
    assert_refused(first, lambda: first.slave.doStep(0.0, STEP_S), "fmi2DoStep")
    assert second.messages == []
    assert_refused(second, second.slave.exitInitializationMode, "fmi2ExitInitializationMode")
    assert not any("fmi2ExitInitializationMode" in message for message in first.errors())
    first.free()
    second.free()


# --- FMU state -------------------------------------------------------------------------------


def test_fmu_state_restore_and_re_step_is_bit_identical(slave):
    s = slave.slave
    slave.initialize()
    run(slave, 0.0, 100)
    state = s.getFMUstate()
    first = run(slave, 0.1, 200)
    s.setFMUstate(state)
    second = run(slave, 0.1, 200)
    s.freeFMUstate(state)
    assert np.ptp(first[:, 0]) > 1000.0  # the surge is in the window
    assert first.tobytes() == second.tobytes()


def test_serialized_state_restores_in_a_new_instance(moc):
    original = moc.slave("original")
    original.initialize()
    run(original, 0.0, 100)
    state = original.slave.getFMUstate()
    serialized = original.slave.serializeFMUstate(state)
    original.slave.freeFMUstate(state)
    expected = run(original, 0.1, 200)
    original.free()

    restored = moc.slave("restored")
    restored.initialize()
    state = restored.slave.deSerializeFMUstate(serialized)
    restored.slave.setFMUstate(state)
    assert restored.slave.serializeFMUstate(state) == serialized
    restored.slave.freeFMUstate(state)
    got = run(restored, 0.1, 200)
    restored.free()
    assert got.tobytes() == expected.tobytes()


# --- resources and threads ---------------------------------------------------------------------


def resident_bytes() -> int:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_1000_instantiate_free_cycles_do_not_grow_memory(moc):
    cells = 20_000  # about 0.3 MB of grid per instance, so a leak would be plain
    holder = moc.slave("cycle")
    s = holder.slave

    def cycle():
        s.fmi2FreeInstance(s.component)
        s.instantiate(callbacks=holder.callbacks)
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.setInteger([moc.vr["cells"]], [cells])
        s.exitInitializationMode()
        s.doStep(0.0, 1e-4)
        s.freeFMUstate(s.getFMUstate())

    for _ in range(100):  # let the allocator reach its steady state
        cycle()
    before = resident_bytes()
    for _ in range(1000):
        cycle()
    growth = resident_bytes() - before
    holder.free()
    # Leaking only the grid of every instance would be 1000 * 2 * (cells + 1) * 8 B = 320 MB.
    assert growth < 16 * 2**20, f"resident memory grew by {growth / 2**20:.1f} MiB"
    assert holder.errors() == []


def test_four_instances_in_four_threads_give_the_results_of_one(moc):
    def trajectory(name: str, barrier: threading.Barrier | None) -> bytes:
        instance = moc.slave(name)
        instance.initialize()
        if barrier is not None:
            barrier.wait()  # all four step at the same time
        result = run(instance, 0.0, 1000)
        instance.free()
        return result.tobytes()

    alone = trajectory("alone", None)
    barrier = threading.Barrier(4)
    with ThreadPoolExecutor(max_workers=4) as pool:
        together = list(pool.map(lambda i: trajectory(f"thread {i}", barrier), range(4)))
    assert together == [alone] * 4
