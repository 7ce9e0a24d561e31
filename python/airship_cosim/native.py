"""The native engine: our Rust master (the library crate ``airship-cosim``, ``cosim/``) in this
process through the extension module ``airship_cosim._native``. Same results, bit for bit, as
``tools run`` and as the fmpy engine (``master.py``), at the Rust master's speed; the GIL is
released while a mission flies. The acceptance metrics and the dispersion's cases are the
Rust definitions, not rewritten here."""

from __future__ import annotations

import numpy as np

from . import _native
from .master import MasterError
from .ssp import SspError

_DTYPE = {"Real": np.float64, "Integer": np.int32, "Boolean": np.bool_}

#: The columns the acceptance is computed from.
ACCEPTANCE_COLUMNS: tuple[str, ...] = tuple(_native.ACCEPTANCE_COLUMNS)
#: The dispersed parameters (``component.variable``) of the dispersion study.
DISPERSED: tuple[str, ...] = tuple(_native.DISPERSED)
#: The dispersion study's default seed.
DEFAULT_SEED: int = _native.DEFAULT_SEED


def _translated(error: Exception) -> Exception:
    """The package's exception for an error of the extension module (same message)."""
    if isinstance(error, _native.SspError):
        return SspError(str(error))
    return MasterError(str(error))


def _override(name: str, value) -> str:
    """``component.variable=value`` as the Rust master reads it; a float as its shortest
    round-trip text, so the value arrives bit for bit."""
    if isinstance(value, (bool, np.bool_)):
        text = "true" if value else "false"
    elif isinstance(value, (float, np.floating)):
        text = repr(float(value))
    else:
        text = str(value)
    return f"{name}={text}"


class System:
    """An opened system (``.ssp`` zip, unpacked folder or ``.ssd``) with its FMUs loaded; one
    ``System`` serves any number of runs, from any number of threads.

    fmus: ``{component: FMU file}`` replacing components' FMUs (a controller swap).

    ``close()`` (or leaving a ``with System(...) as system:`` block) frees the FMUs and the
    unpacked files at once; otherwise they go when the object is collected."""

    def __init__(self, ssp_path, fmus=None):
        replacements = [(name, str(path)) for name, path in (fmus or {}).items()]
        try:
            self._system = _native.System(str(ssp_path), replacements)
        except (_native.MasterError, _native.SspError) as error:
            raise _translated(error) from None

    def close(self):
        self._system.close()

    def __enter__(self):
        return self

    def __exit__(self, *_exception):
        self.close()

    @property
    def components(self) -> list[str]:
        return self._system.components()

    def simulate(self, parameters=None, stop_time=None, record_interval=0.1, outputs=None):
        """One run: a structured array with ``time`` and one field per recorded
        ``component.variable`` (float64, int32 or bool), as ``simulate_ssp``. A component that
        fails raises ``MasterError`` with the rows up to the failure in ``error.partial``."""
        overrides = [_override(name, value) for name, value in (parameters or {}).items()]
        try:
            names, kinds, records, failure = self._system.run(
                overrides, stop_time, float(record_interval), None if outputs is None else list(outputs))
        except (_native.MasterError, _native.SspError) as error:
            raise _translated(error) from None
        # The records are written in Rust in this dtype's packed layout; the array is a
        # (writable) view of them, no value is copied again.
        result = np.frombuffer(records, dtype=[("time", np.float64)] + [(n, _DTYPE[k]) for n, k in zip(names, kinds)])
        if failure is not None:
            error = MasterError(failure)
            error.partial = result
            raise error
        return result

    def nominal(self, name: str) -> float:
        """The value the nominal run gives the parameter ``component.variable``."""
        try:
            return self._system.nominal(name)
        except _native.MasterError as error:
            raise _translated(error) from None

    def dispersion_overrides(self, k: int, seed: int = DEFAULT_SEED) -> list[str]:
        """Dispersion case ``k`` of ``seed`` as drawn, as ``tools study dispersion`` flies it:
        its ``component.variable=value`` overrides as the Rust code writes them."""
        return self._system.dispersion_parameters(k, seed)

    def dispersion_parameters(self, k: int, seed: int = DEFAULT_SEED) -> dict[str, float]:
        """The same as ``{component.variable: value}`` for :data:`DISPERSED`."""
        return {name: float(value) for name, value in (o.split("=", 1) for o in self.dispersion_overrides(k, seed))}


def dispersion_factors(k: int, seed: int = DEFAULT_SEED) -> tuple[float, float, float]:
    """The three factors (structural mass, pitch inertia, aerodynamic area) of case ``k``."""
    return tuple(_native.dispersion_factors(k, seed))


def _recorded(result, finished):
    names = [n for n in result.dtype.names if n != "time"]
    try:
        time = np.ascontiguousarray(result["time"], dtype=np.float64).tobytes()
        values = [np.ascontiguousarray(result[n], dtype=np.float64).tobytes() for n in names]
    except (TypeError, ValueError, IndexError) as error:
        raise MasterError(f"expected a structured array with a 'time' field: {error}") from None
    return names, time, values, bool(finished)


def judge(result, finished: bool = True) -> dict:
    """The Table 5 acceptance (``cosim/src/metrics.rs``) of a run's structured array (either
    engine's; it needs :data:`ACCEPTANCE_COLUMNS`). ``finished``: the run reached its stop time
    (False for an ``error.partial``). Returns the metrics as a dict, ``pass`` among them."""
    try:
        return _native.judge(*_recorded(result, finished))
    except _native.MasterError as error:
        raise _translated(error) from None


def judge_equilibrium(result, finished: bool = True) -> dict:
    """The equilibrium check (SPEC 12) of a run flown to 2400 s."""
    try:
        return _native.judge_equilibrium(*_recorded(result, finished))
    except _native.MasterError as error:
        raise _translated(error) from None
