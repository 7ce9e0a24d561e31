"""The fmpy co-simulation master: the Rust master's algorithm (``cosim/src/master``, libcosim
0.11's fixed-step order) call for call, with fmpy's FMU2Slave. See docs/master.md."""

from __future__ import annotations

import itertools
import math
import tempfile
import zipfile
from ctypes import byref
from pathlib import Path

import numpy as np
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

from .ssp import SspError, _boolean, read_ssd

# The kinds the master moves between slaves (Enumeration is read and written as Integer).
_KIND = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer", "Boolean": "Boolean"}
_DTYPE = {"Real": np.float64, "Integer": np.int32, "Boolean": np.bool_}


class MasterError(Exception):
    """A run that could not be set up, or a slave call that failed (the message names the
    component, the time and the FMU's logged messages)."""


# fmpy's native logger proxy (it formats the printf-style message) forwards the messages of
# every instance to the Python logger of the *latest* addLoggerProxy call. So all slaves share
# one Python logger, which routes each message by the componentEnvironment its slave passed
# to fmi2Instantiate.
_log_sinks: dict[int, "_Slave"] = {}
_environments = itertools.count(1)


def _route_message(environment, _instance, status, category, message):
    slave = _log_sinks.get(environment)
    if slave is not None:
        slave.messages.append(f"[{slave.name}] status {status} {category.decode()}: {message.decode()}")


_LOGGER = fmi2CallbackLoggerTYPE(_route_message)


def _nanoseconds(seconds: float) -> int:
    """Truncating, as libcosim's ``to_duration`` and the Rust master."""
    return int(seconds * 1e9)


class _Slave:
    """One component's FMU instance with its value-reference lists and value slots."""

    def __init__(self, name: str, unzipped: str, model_description, multiplier: int):
        self.name = name
        self.md = model_description
        self.variables = {v.name: v for v in model_description.modelVariables}
        self.multiplier = multiplier
        self.outputs = {"Real": [], "Integer": [], "Boolean": []}  # value references
        self.inputs = {"Real": [], "Integer": [], "Boolean": []}
        self.assignments = []  # (type, vr, value)
        self.messages: list[str] = []
        self.environment = next(_environments)

        # Kept as an attribute: the C callbacks must outlive the instance.
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = _LOGGER
        self._callbacks.componentEnvironment = self.environment
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self._callbacks))
        self.fmu = FMU2Slave(
            guid=model_description.guid,
            unzipDirectory=unzipped,
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.instantiated = False

    def instantiate(self, time: float):
        _log_sinks[self.environment] = self
        self.call(time, self.fmu.instantiate, False, self._callbacks, False)
        self.instantiated = True

    def release(self):
        """Frees the instance (if there is one) and stops routing its messages."""
        if self.instantiated:
            self.fmu.freeInstance()
        _log_sinks.pop(self.environment, None)

    def slot(self, table: dict, kind: str, vr: int) -> int:
        refs = table[kind]
        if vr not in refs:
            refs.append(vr)
        return refs.index(vr)

    def prepare(self):
        self.output_values = {k: [0] * len(v) for k, v in self.outputs.items()}
        self.input_values = {k: [0] * len(v) for k, v in self.inputs.items()}
        self.inputs_changed = False

    def call(self, time: float, function, *args):
        mark = len(self.messages)
        try:
            return function(*args)
        except Exception as error:
            logged = "".join(f"\n  {m}" for m in self.messages[mark:]) or " (the FMU logged no message)"
            raise MasterError(f"component '{self.name}' failed at t = {time} s: {error}{logged}") from None

    def read_outputs(self, time: float):
        get = {"Real": self.fmu.getReal, "Integer": self.fmu.getInteger, "Boolean": self.fmu.getBoolean}
        for kind, refs in self.outputs.items():
            if refs:
                self.output_values[kind] = self.call(time, get[kind], refs)

    def write_inputs(self, time: float):
        if not self.inputs_changed:
            return
        self.inputs_changed = False
        put = {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger, "Boolean": self.fmu.setBoolean}
        for kind, refs in self.inputs.items():
            if refs:
                self.call(time, put[kind], refs, self.input_values[kind])


def _typed(variable, value, what: str):
    """``value`` (a Python value or text) converted to the FMU variable's type."""
    kind = variable.type
    try:
        if kind == "Real":
            return float(value)
        if kind in ("Integer", "Enumeration"):
            if isinstance(value, float) and not value.is_integer():
                raise ValueError
            return int(value)
        if kind == "Boolean":
            return value if isinstance(value, bool) else _boolean(str(value))
        return str(value)
    except ValueError:
        raise MasterError(f"{what}: {value!r} is not a valid {kind} value") from None


def _settable(slave: _Slave, variable_name: str, what: str):
    variable = slave.variables.get(variable_name)
    if variable is None:
        raise MasterError(f"{what}: no variable of that name in FMU '{slave.md.modelName}'")
    if variable.causality not in ("parameter", "input") or variable.variability == "constant":
        raise MasterError(f"{what}: variable of causality {variable.causality} cannot be set (only parameters and inputs)")
    return variable


def _split(slaves: dict, text: str, what: str):
    component, _, variable = text.partition(".")
    if not variable:
        raise MasterError(f"{what}: expected component.variable")
    if component not in slaves:
        raise MasterError(f"{what}: no component '{component}' (components: {', '.join(slaves)})")
    return slaves[component], variable


def simulate_ssp(
    ssp_path,
    controller=None,
    parameters=None,
    stop_time=None,
    record_interval=0.1,
    outputs=None,
    fmus=None,
    time_grid="nanoseconds",
    initial_inputs="transferred",
    engine="native",
):
    """Runs an SSP system (``.ssp`` zip, unpacked folder or ``.ssd`` file) and returns a NumPy
    structured array with a ``time`` field and one field per recorded ``component.variable``.

    engine: ``"native"`` (our Rust master in this process, ``native.py``) or ``"fmpy"`` (this
        module's pure-Python master on fmpy's FMU2Slave); the two give bit-identical results.

    controller: FMU file used for the component named ``controller`` (a controller swap).
    fmus: ``{component: FMU file}`` replacing any components' FMUs.
    parameters: ``{"component.variable": value}`` applied after the .ssv bindings.
    stop_time: default the .ssd's DefaultExperiment stopTime.
    record_interval: seconds between rows, an integer multiple of the base step.
    outputs: recorded ``component.variable`` names; default every output of every component.
    time_grid: ``"nanoseconds"`` (libcosim's and the Rust master's: ``t_k = start + k h`` in
        integer nanoseconds, a step from ``t_k`` is ``t_{k+m} - t_k``) or ``"summed"``
        (``t_{k+1} = t_k + h`` in doubles and a step of ``m h``, as ecos and fmpy's own
        ``simulate_ssp`` do).
    initial_inputs: ``"transferred"`` (libcosim's initialization, docs/master.md) or ``"zero"``
        (fmpy's own ``simulate_ssp``: nothing is transferred during initialization and every
        connected input is 0, 0 or false at the first step).
    The last two exist to predict other importers with this master (docs/master.md, "Other
    importers' coupling orders"); the defaults are the algorithm of the Rust master.
    """
    if engine == "native":
        if (time_grid, initial_inputs) != ("nanoseconds", "transferred"):
            raise MasterError(f"time_grid={time_grid!r}, initial_inputs={initial_inputs!r}: other importers' "
                              "coupling orders are options of engine='fmpy' only")
        from .native import System

        replacements = dict(fmus or {})
        if controller is not None:
            replacements["controller"] = controller
        with System(ssp_path, replacements) as system:
            return system.simulate(parameters, stop_time, record_interval, outputs)
    if engine != "fmpy":
        raise MasterError(f"engine {engine!r}: expected 'native' or 'fmpy'")
    if time_grid not in ("nanoseconds", "summed"):
        raise MasterError(f"time_grid {time_grid!r}: expected 'nanoseconds' or 'summed'")
    if initial_inputs not in ("transferred", "zero"):
        raise MasterError(f"initial_inputs {initial_inputs!r}: expected 'transferred' or 'zero'")
    replacements = dict(fmus or {})
    if controller is not None:
        replacements["controller"] = controller
    with tempfile.TemporaryDirectory(prefix="airship-cosim-") as scratch:
        path = Path(ssp_path)
        if path.is_dir():
            ssd = path / "SystemStructure.ssd"
        elif path.suffix == ".ssd":
            ssd = path
        else:
            with zipfile.ZipFile(path) as archive:
                archive.extractall(Path(scratch, "ssp"))
            ssd = Path(scratch, "ssp", "SystemStructure.ssd")
        if not ssd.is_file():
            raise SspError(f"{path}: no SystemStructure.ssd in it")
        system = read_ssd(ssd)
        return _run(system, ssd.parent, Path(scratch), replacements, parameters or {}, stop_time, record_interval,
                    outputs, time_grid, initial_inputs == "transferred")


def _run(system, root: Path, scratch: Path, replacements, parameters, stop_time, record_interval, outputs,
         time_grid, transfer_initial_inputs):
    for name in replacements:
        if system.component(name) is None:
            raise MasterError(
                f"cannot replace the FMU of '{name}': no such component in {system.file} "
                f"(components: {', '.join(c.name for c in system.components)})"
            )
    if system.base_step is None:
        raise MasterError(f"{system.file}: no base step: osp:FixedStepAlgorithm baseStepSize is missing")
    base_ns = _nanoseconds(system.base_step)
    start_ns = _nanoseconds(system.start_time)
    stop = system.stop_time if stop_time is None else stop_time
    if stop is None or not stop > system.start_time:
        raise MasterError(f"stop time {stop} is not after the start time {system.start_time}")
    steps = max(1, math.floor((_nanoseconds(stop) - start_ns) / base_ns - 0.01) + 1)
    record_ns = _nanoseconds(record_interval)
    if record_ns < base_ns or record_ns % base_ns:
        raise MasterError(f"record interval {record_interval} s is not an integer multiple of the base step {system.base_step} s")
    record_every = record_ns // base_ns

    if time_grid == "nanoseconds":
        def time(k: int) -> float:
            return (start_ns + k * base_ns) / 1e9

        def step_size(k: int, multiplier: int) -> float:
            return time(k + multiplier) - time(k)
    else:
        summed = list(itertools.accumulate(itertools.repeat(base_ns / 1e9, steps), initial=system.start_time))
        time = summed.__getitem__

        def step_size(_k: int, multiplier: int) -> float:
            return multiplier * (base_ns / 1e9)

    # Each FMU file is unpacked once and shared by its instances.
    unpacked = {}
    slaves = {}
    for component in system.components:
        fmu = Path(replacements.get(component.name, root / component.source))
        if not fmu.exists():
            raise SspError(f"{component.where}: component '{component.name}': FMU '{component.source}' is missing from the package")
        if fmu not in unpacked:
            folder = str(fmu) if fmu.is_dir() else extract(str(fmu), str(scratch / f"fmu{len(unpacked)}"))
            unpacked[fmu] = (folder, read_model_description(folder))
        folder, md = unpacked[fmu]
        multiplier = 1
        if component.step_size_hint is not None:
            hint_ns = _nanoseconds(component.step_size_hint)
            if hint_ns < base_ns or hint_ns % base_ns:
                raise MasterError(
                    f"component '{component.name}': step size hint {component.step_size_hint} s is not an "
                    f"integer multiple of the base step {system.base_step} s"
                )
            multiplier = hint_ns // base_ns
        slave = _Slave(component.name, folder, md, multiplier)
        for parameter in component.parameters:
            what = f"{parameter.where}: component '{component.name}': parameter '{parameter.name}'"
            variable = _settable(slave, parameter.name, what)
            if _KIND.get(variable.type, variable.type) != _KIND.get(parameter.type, parameter.type):
                raise MasterError(f"{what}: the FMU's variable is {variable.type}, the value is {parameter.type}")
            slave.assignments.append((variable.type, variable.valueReference, parameter.value))
        slaves[component.name] = slave

    for text, value in parameters.items():
        what = f"parameter override '{text}={value}'"
        slave, name = _split(slaves, text, what)
        variable = _settable(slave, name, what)
        slave.assignments.append((variable.type, variable.valueReference, _typed(variable, value, what)))

    transfers = []  # (kind, from, from slot, to, to slot, period)
    for c in system.connections:
        ends = []
        for element, connector, expected in ((c.start_element, c.start_connector, "output"), (c.end_element, c.end_connector, "input")):
            slave = slaves[element]
            variable = slave.variables.get(connector)
            declared = system.component(element).connectors[connector]
            if variable is None:
                raise SspError(f"{declared.where}: component '{element}': connector '{connector}' is not a variable of its FMU")
            if variable.causality != expected:
                raise SspError(f"{declared.where}: component '{element}': connector '{connector}' is declared "
                               f"{declared.kind} but the FMU's variable has causality {variable.causality}")
            if declared.type and declared.type != variable.type:
                raise SspError(f"{declared.where}: component '{element}': connector '{connector}' is declared "
                               f"{declared.type} but the FMU's variable is {variable.type}")
            ends.append((slave, variable))
        (source, output), (target, input_) = ends
        if output.type != input_.type or output.type not in _KIND:
            raise SspError(f"{c.where}: connection {c.start_element}.{c.start_connector} -> "
                           f"{c.end_element}.{c.end_connector}: cannot connect {output.type} -> {input_.type}")
        kind = _KIND[output.type]
        period = math.lcm(source.multiplier, target.multiplier)
        transfers.append((kind, source, source.slot(source.outputs, kind, output.valueReference),
                          target, target.slot(target.inputs, kind, input_.valueReference), period))

    if outputs is None:
        recorded = [(s, v.name) for s in slaves.values() for v in s.md.modelVariables
                    if v.causality == "output" and v.type in _KIND]
    else:
        recorded = [_split(slaves, name, f"recorded variable '{name}'") for name in outputs]
    columns, fields = [], [("time", np.float64)]
    for slave, name in recorded:
        full = f"{slave.name}.{name}"
        variable = slave.variables.get(name)
        if variable is None:
            raise MasterError(f"recorded variable '{full}': no variable of that name in FMU '{slave.md.modelName}'")
        if variable.type not in _KIND:
            raise MasterError(f"recorded variable '{full}': String variables cannot be recorded")
        if any(f[0] == full for f in fields):
            raise MasterError(f"recorded variable '{full}' is listed twice")
        kind = _KIND[variable.type]
        columns.append((slave, kind, slave.slot(slave.outputs, kind, variable.valueReference)))
        fields.append((full, _DTYPE[kind]))

    ordered = list(slaves.values())
    for slave in ordered:
        slave.prepare()
    try:
        return _simulate(ordered, transfers, columns, fields, time, step_size, steps, record_every, system.start_time,
                         stop, transfer_initial_inputs)
    finally:
        for slave in ordered:
            slave.release()


def _exchange(slaves, transfers, count: int, now: float):
    """Outputs of the components whose step ends at ``count``, then the transfers due."""
    for slave in slaves:
        if count % slave.multiplier == 0:
            slave.read_outputs(now)
    for kind, source, source_slot, target, target_slot, period in transfers:
        if count % period == 0:
            target.input_values[kind][target_slot] = source.output_values[kind][source_slot]
            target.inputs_changed = True


def _simulate(slaves, transfers, columns, fields, time, step_size, steps, record_every, start, stop,
              transfer_initial_inputs):
    for slave in slaves:
        slave.instantiate(start)
    setters = {"Real": "setReal", "Integer": "setInteger", "Enumeration": "setInteger", "Boolean": "setBoolean", "String": "setString"}
    for slave in slaves:
        slave.call(start, slave.fmu.setupExperiment, None, start, stop)
        for kind, vr, value in slave.assignments:
            slave.call(start, getattr(slave.fmu, setters[kind]), [vr], [value])
    for slave in slaves:
        slave.call(start, slave.fmu.enterInitializationMode)
    if transfer_initial_inputs:
        for _ in slaves:
            _exchange(slaves, transfers, 0, start)
            for slave in slaves:
                slave.write_inputs(start)
    for slave in slaves:
        slave.call(start, slave.fmu.exitInitializationMode)
    if transfer_initial_inputs:
        _exchange(slaves, transfers, 0, start)
    else:
        # the first step sets the zeros prepare() put in every input slot
        for slave in slaves:
            slave.read_outputs(start)
            slave.inputs_changed = True

    rows = []

    def record(t):
        rows.append((t, *(slave.output_values[kind][slot] for slave, kind, slot in columns)))

    record(start)
    try:
        for k in range(steps):
            t = time(k)
            for slave in slaves:
                if k % slave.multiplier == 0:
                    slave.write_inputs(t)
                    slave.call(t, slave.fmu.doStep, t, step_size(k, slave.multiplier))
            count = k + 1
            now = time(count)
            _exchange(slaves, transfers, count, now)
            if count % record_every == 0:
                record(now)
    except MasterError as error:
        # The rows up to the failure, as the Rust master's CSV keeps them.
        error.partial = np.array(rows, dtype=fields)
        raise
    end = time(steps)
    for slave in slaves:
        slave.call(end, slave.fmu.terminate)
    return np.array(rows, dtype=fields)
