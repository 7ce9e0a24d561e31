"""Run the cargo-airship SSP systems from Python: ``simulate_ssp`` flies a system with our Rust
master in this process (``engine="native"``, the default) or with the pure-Python fmpy master
(``engine="fmpy"``), which repeats the Rust master's multi-rate fixed-step algorithm (libcosim
0.11's order) call for call. ``judge`` gives the acceptance metrics of a run from the Rust
definitions; ``System`` keeps a system open for many runs (dispersion cases among them)."""

from .master import MasterError, simulate_ssp
from .native import (
    ACCEPTANCE_COLUMNS,
    DEFAULT_SEED,
    DISPERSED,
    System,
    dispersion_factors,
    judge,
    judge_equilibrium,
)
from .ssp import SspError, read_ssd

__all__ = [
    "ACCEPTANCE_COLUMNS",
    "DEFAULT_SEED",
    "DISPERSED",
    "MasterError",
    "SspError",
    "System",
    "dispersion_factors",
    "judge",
    "judge_equilibrium",
    "read_ssd",
    "simulate_ssp",
]
