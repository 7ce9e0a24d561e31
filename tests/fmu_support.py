"""Helpers shared by the Python tests: FMU names, an extracted FMU with its value references,
an fmpy FMU2Slave whose logger records every message of its own instance, the assertion that
a call is refused with a logged reason, libcosimpy on a packaged system, the Rust master's CLI,
the mission's final state by our two masters, and a package with one .ssv value edited."""

from __future__ import annotations

import functools
import itertools
import os
import shutil
import subprocess
import weakref
import zipfile
from ctypes import byref
from pathlib import Path

import numpy as np
import pytest
from fmpy import calloc, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

from airship_cosim import simulate_ssp as _simulate_ssp

# The fmpy engine: the tests that import `simulate_ssp` from here are of the pure-Python master
# (test_native.py checks the native engine, the default, against it and against `tools run`).
simulate_ssp = functools.partial(_simulate_ssp, engine="fmpy")

# Every FMU `tools build` writes (SPEC section 1).
FMU_NAMES = ("airship", "sbs", "controller_vpa", "controller_frozen", "moc", "sensors")

# The packaged systems' mission (ssd:DefaultExperiment stopTime, osp:FixedStepAlgorithm
# baseStepSize) and the final state the importer tests compare: altitude, pitch, total mass and
# a tank volume.
MISSION_STOP_S = 1201.0
BASE_STEP_S = 0.01
COMPARED = ("airship.altitude", "airship.pitch", "airship.total_mass", "sbs.volume_middle")

FMI2_OK = 0
FMI2_WARNING = 1
FMI2_ERROR = 3


def existing(path: Path) -> Path:
    assert path.is_file(), f"tools build did not write {path.name}"
    return path


class Fmu:
    """An extracted FMU with its model description and value references by name."""

    def __init__(self, path: Path, unzipped: Path):
        self.path = path
        self.unzipped = unzipped
        self.model_description = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.model_description.modelVariables}
        self.kind = {v.name: v.type for v in self.model_description.modelVariables}

    def slave(self, instance_name: str = "instance") -> LoggedSlave:
        return LoggedSlave(self, instance_name)


# fmpy's native logger proxy (it formats the printf-style message) hands the messages of every
# instance to the Python logger of the latest addLoggerProxy call. So all instances share one
# logger, which routes each message by the componentEnvironment the instance was given at
# fmi2Instantiate, as python/airship_cosim's master does. The registry holds its instances
# weakly: a message for an instance no test holds any more is dropped.
_logs: weakref.WeakValueDictionary[int, LoggedSlave] = weakref.WeakValueDictionary()
_environments = itertools.count(1)


def _route_message(environment, _instance, status, category, message):
    instance = _logs.get(environment)
    if instance is not None:
        instance.messages.append((status, category.decode(), message.decode()))


_LOGGER = fmi2CallbackLoggerTYPE(_route_message)


class LoggedSlave:
    """fmpy's FMU2Slave, instantiated with a logger that records every message of this instance.

    ``messages`` holds ``(status, category, message)`` tuples; ``callbacks`` (which carry the
    instance's componentEnvironment) can be passed to ``slave.instantiate`` again after
    ``slave.fmi2FreeInstance``.
    """

    def __init__(self, fmu: Fmu, instance_name: str):
        self.messages: list[tuple[int, str, str]] = []
        environment = next(_environments)
        _logs[environment] = self

        # Kept as an attribute: the C callbacks must outlive the instances that use them.
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = _LOGGER
        self.callbacks.componentEnvironment = environment
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))

        self.fmu = fmu
        self.slave = FMU2Slave(
            guid=fmu.model_description.guid,
            unzipDirectory=str(fmu.unzipped),
            modelIdentifier=fmu.model_description.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.slave.instantiate(callbacks=self.callbacks)

    def logged(self, status: int) -> list[str]:
        """The messages logged with `status` (FMI2_WARNING, FMI2_ERROR, ...)."""
        return [message for logged_status, _, message in self.messages if logged_status == status]

    def errors(self) -> list[str]:
        return self.logged(FMI2_ERROR)

    def warnings(self) -> list[str]:
        return self.logged(FMI2_WARNING)

    def set(self, values: dict[str, float | int | bool | str]) -> None:
        """Sets each variable by name with the setter of its FMI type."""
        s = self.slave
        for name, value in values.items():
            vr, kind = [self.fmu.vr[name]], self.fmu.kind[name]
            if kind == "Real":
                s.setReal(vr, [float(value)])
            elif kind == "Integer":
                s.setInteger(vr, [int(value)])
            elif kind == "Boolean":
                s.setBoolean(vr, [bool(value)])
            else:
                s.setString(vr, [str(value)])

    def initialize(self, start_values: dict | None = None, start_time=0.0):
        """setupExperiment and initialization mode, setting the given start values (any type)."""
        self.slave.setupExperiment(startTime=start_time)
        self.slave.enterInitializationMode()
        self.set(start_values or {})
        self.slave.exitInitializationMode()

    def get(self, *names: str) -> list[float]:
        return self.slave.getReal([self.fmu.vr[name] for name in names])

    def free(self):
        self.slave.freeInstance()


def assert_refused(instance: LoggedSlave, call, *words: str) -> list[str]:
    """`call` raises fmpy's FMICallException with fmi2Error and logs an error on `instance`
    containing every one of `words`; returns the logged errors."""
    instance.messages.clear()
    with pytest.raises(FMICallException) as raised:
        call()
    assert raised.value.status == FMI2_ERROR
    errors = instance.errors()
    assert errors, "fmi2Error without a logged message"
    for word in words:
        assert any(word in message for message in errors), (word, errors)
    return errors


def libcosim_ssp(ssp: Path, names) -> tuple[CosimExecution, CosimObserver, dict[str, tuple[int, int]]]:
    """libcosimpy on a packaged system (.ssp archive or folder; base step and step-size hints
    from its OSP annotations) with a last-value observer, and the (slave index, value
    reference) of each ``component.variable`` in `names`."""
    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_ssp_file(ssp_path=str(ssp))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    index = {info.name.decode(): info.index for info in execution.slave_infos()}
    refs = {}
    for name in names:
        component, variable = name.split(".", 1)
        found = {v.name.decode(): v.reference for v in execution.slave_variables(index[component])}
        refs[name] = (index[component], found[variable])
    return execution, observer, refs


def run_cli(tools_exe: Path, *args) -> subprocess.CompletedProcess:
    """`tools run ARGS` (the Rust master); without RUST_BACKTRACE an error report is the
    message alone."""
    env = {k: v for k, v in os.environ.items() if k not in ("RUST_BACKTRACE", "RUST_LIB_BACKTRACE")}
    root = tools_exe.parent.parent.parent
    return subprocess.run([str(tools_exe), "run", *map(str, args)], cwd=root, env=env, capture_output=True, text=True)


def read_csv(path: Path) -> np.ndarray:
    """A CSV of `tools run` as a NumPy structured array with the column names as written."""
    return np.genfromtxt(path, delimiter=",", names=True, deletechars="")


def variant_of(ssp: Path) -> Path:
    """The OMSimulator variant `tools build` packages beside `ssp`: the same system without the
    components' annotations, so single-rate (the controller at the base step)."""
    return existing(ssp.with_name(f"{ssp.stem}_omsimulator.ssp"))


def rust_final(tools_exe: Path, ssp: Path, out: Path) -> dict[str, float]:
    """Our Rust master (`tools run`) on `ssp` to the mission's end: time and COMPARED of the
    last row."""
    done = run_cli(tools_exe, ssp, "--stop-time", MISSION_STOP_S, "--record-interval", 1, "--out", out)
    assert done.returncode == 0, done.stderr
    last = read_csv(out)[-1]
    return {name: float(last[name]) for name in ("time", *COMPARED)}


def fmpy_master_final(ssp: Path, **coupling) -> dict[str, float]:
    """Our fmpy master on `ssp` to the mission's end, with the ``time_grid`` / ``initial_inputs``
    of `coupling` (python/airship_cosim): time and COMPARED of the last row."""
    last = simulate_ssp(ssp, stop_time=MISSION_STOP_S, record_interval=1, outputs=list(COMPARED), **coupling)[-1]
    return {name: float(last[name]) for name in ("time", *COMPARED)}


def with_ssv_value(ssp: Path, ssv: str, parameter: str, value: str, out: Path) -> Path:
    """A copy of the package `ssp` with one Real .ssv value changed."""
    folder = out.with_suffix("")
    with zipfile.ZipFile(ssp) as archive:
        archive.extractall(folder)
    path = folder / ssv
    text = path.read_text()
    old = f'<ssv:Parameter name="{parameter}"><ssv:Real value="'
    assert text.count(old) == 1, parameter
    start = text.index(old) + len(old)
    path.write_text(text[:start] + value + text[text.index('"', start):])
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as archive:
        for file in sorted(folder.rglob("*")):
            if file.is_file():
                archive.write(file, file.relative_to(folder).as_posix())
    shutil.rmtree(folder)
    return out
