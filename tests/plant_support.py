"""Helpers of the plant, ballast-system and controller FMU tests (issues 3-5): typed reads by
name on a :class:`fmu_support.LoggedSlave`, runs that read outputs after every step, level
crossings of a sampled signal, and one FMU run with prescribed start values through libcosimpy
and through fmpy, read at checkpoints and compared.
"""

from __future__ import annotations

import numpy as np
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from fmu_support import FMI2_OK, Fmu, LoggedSlave

G = 9.80665  # m/s^2 (SPEC section 4)


def initialized(fmu: Fmu, name: str, values: dict | None = None) -> LoggedSlave:
    """A new instance, set up at t = 0 with `values` (any type) set in initialization mode."""
    instance = fmu.slave(name)
    instance.initialize(values)
    return instance


def get_integer(instance: LoggedSlave, name: str) -> int:
    return instance.slave.getInteger([instance.fmu.vr[name]])[0]


def get_boolean(instance: LoggedSlave, name: str) -> bool:
    return bool(instance.slave.getBoolean([instance.fmu.vr[name]])[0])


def step(instance: LoggedSlave, time_s: float, step_s: float) -> None:
    """One fmi2DoStep that must return fmi2OK (fmpy's doStep lets fmi2Warning pass)."""
    s = instance.slave
    assert s.fmi2DoStep(s.component, time_s, step_s, 1) == FMI2_OK


def run_steps(instance: LoggedSlave, step_s: float, start_s: float, seconds: float, *names: str) -> np.ndarray:
    """Steps `seconds` at `step_s` from `start_s`; the Real outputs `names` at the end of every
    step (rows)."""
    n = round(seconds / step_s)
    rows = np.empty((n, len(names)))
    for k in range(n):
        step(instance, start_s + k * step_s, step_s)
        rows[k] = instance.get(*names)
    return rows


def upward_crossings(time_s: np.ndarray, signal: np.ndarray, level: float) -> np.ndarray:
    """Times at which `signal` crosses `level` upwards (linear interpolation)."""
    below, above = signal[:-1] < level, signal[1:] >= level
    k = np.nonzero(below & above)[0]
    fraction = (level - signal[k]) / (signal[k + 1] - signal[k])
    return time_s[k] + fraction * (time_s[k + 1] - time_s[k])


def cosim_grid(step_s: float, steps: int) -> list[tuple[float, float]]:
    """The (communication point, step size) pairs libcosim passes to fmi2DoStep: its clock is
    integer nanoseconds, converted to seconds at both ends of each step, so a step is
    t_(k+1) - t_k and not exactly `step_s` (0.010000000000000009 s for some 0.01 s steps)."""
    step_ns = round(step_s * 1e9)
    times = [k * step_ns / 1e9 for k in range(steps + 1)]
    return [(t0, t1 - t0) for t0, t1 in zip(times[:-1], times[1:])]


def fmpy_reals(
    instance: LoggedSlave, step_s: float, checkpoints_s: list[float], outputs: list[str]
) -> np.ndarray:
    """The same run as :func:`cosim_reals` through fmpy: stepped on libcosim's grid, the
    Real `outputs` read at each checkpoint (rows)."""
    wanted = {round(t / step_s) for t in checkpoints_s}
    rows = []
    for k, (time_s, size_s) in enumerate(cosim_grid(step_s, max(wanted))):
        step(instance, time_s, size_s)
        if k + 1 in wanted:
            rows.append(instance.get(*outputs))
    return np.array(rows)


def libcosimpy_run_like_fmpy(
    fmu: Fmu, step_s: float, checkpoints_s: list[float], outputs: list[str], start_values: dict
) -> np.ndarray:
    """The run of :func:`cosim_reals`, asserted bit-identical to the same run through fmpy
    (:func:`fmpy_reals`); returns its rows."""
    cosim = cosim_reals(fmu, step_s, checkpoints_s, outputs, start_values)
    instance = initialized(fmu, "fmpy", start_values)
    expected = fmpy_reals(instance, step_s, checkpoints_s, outputs)
    instance.free()
    np.testing.assert_array_equal(cosim, expected)
    return cosim


def cosim_reals(
    fmu: Fmu,
    step_s: float,
    checkpoints_s: list[float],
    outputs: list[str],
    start_values: dict[str, float | bool] | None = None,
) -> np.ndarray:
    """Runs the FMU alone in libcosimpy at the base step `step_s` with `start_values` (Real or
    Boolean, by name) as initial values, and returns the Real `outputs` read at each
    checkpoint (rows) through a last-value observer."""
    execution = CosimExecution.from_step_size(step_size=round(step_s * 1e9))
    slave = CosimLocalSlave(fmu_path=str(fmu.path), instance_name=fmu.path.stem)
    index = execution.add_local_slave(local_slave=slave)
    for name, value in (start_values or {}).items():
        vr = fmu.vr[name]
        if isinstance(value, bool):
            assert execution.boolean_initial_value(slave_index=index, variable_reference=vr, value=value)
        else:
            assert execution.real_initial_value(slave_index=index, variable_reference=vr, value=float(value))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    vrs = [fmu.vr[name] for name in outputs]
    rows = []
    for time_s in checkpoints_s:
        assert execution.simulate_until(target_time=round(time_s * 1e9))
        rows.append(observer.last_real_values(slave_index=index, variable_references=vrs))
    return np.array(rows)
