"""Studies on Dask: the dispersion study's cases sent in chunks to a ``dask.distributed``
client (a ``LocalCluster`` by default, or any scheduler), each chunk flown by the native engine
on the worker, the rows streamed to Parquet as chunks land.

Case k of a seed is the Rust definition (``cosim/src/dispersion.rs``, as ``tools study
dispersion`` draws it) and its metrics are the Rust acceptance (``judge``), so the rows equal
``tools study``'s ``cases.csv`` (as drawn) value for value. Every chunk is a task with a key of
its own; Dask reruns a task whose worker died, and the writer takes each chunk once, so no case
is lost or counted twice whatever happens to the workers.

    from airship_cosim.study import dispersion
    summary = dispersion("out/ssp/cargo_airship_vpa.ssp", runs=200, out="out/pystudy/dispersion.parquet")
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .master import MasterError
from . import _native
from .native import ACCEPTANCE_COLUMNS, DEFAULT_SEED, System, dispersion_factors, judge

#: Kept beyond the acceptance columns: its first sample is the start's static heaviness.
HEAVINESS = "airship.static_heaviness"
CONTROLLER = "controller_vpa"
#: Seconds between recorded rows: the paper's 10 Hz log, as `tools study`.
RECORD_INTERVAL_S = 0.1

#: The row of a case, in `tools study dispersion`'s cases.csv order (without its `command`).
COLUMNS = (
    ("case", "string"), ("controller", "string"), ("parameters", "string"), ("seed", "uint64"), ("stream", "uint64"),
    ("pass", "bool_"), ("altitude_error_m", "float64"), ("pitch_rms_deg", "float64"),
    ("pitch_rms_last_300s_deg", "float64"), ("pitch_rms_phase4_deg", "float64"), ("saturation_fraction", "float64"),
    ("residual_p95", "float64"), ("residual_max", "float64"), ("residual_max_time_s", "float64"),
    ("climb_start_s", "float64"), ("settling_after_climb_s", "float64"), ("terminal_pitch_deg", "float64"),
    ("terminal_altitude_m", "float64"), ("max_abs_pitch_deg", "float64"), ("max_abs_altitude_m", "float64"),
    ("final_ballast_kg", "float64"), ("failures", "string"), ("structural_mass_factor", "float64"),
    ("pitch_inertia_factor", "float64"), ("aero_area_factor", "float64"), ("start_heaviness_kg", "float64"),
)
#: Beyond cases.csv's columns: the run flew to its stop time (no component stopped it).
EXTRA_COLUMNS = (("finished", "bool_"),)

def fly_case(system: System, k: int, seed: int) -> dict:
    """Dispersion case k of `seed` as drawn, flown and reduced to its cases.csv row."""
    texts = system.dispersion_overrides(k, seed)
    parameters = {name: float(value) for name, value in (t.split("=", 1) for t in texts)}
    failure = None
    try:
        flown = system.simulate(parameters, record_interval=RECORD_INTERVAL_S,
                                outputs=[*ACCEPTANCE_COLUMNS, HEAVINESS])
    except MasterError as error:  # a component failed: judged on the rows up to it
        flown = getattr(error, "partial", None)
        if flown is None:
            raise
        failure = str(error)
    a = judge(flown, finished=failure is None)
    pitch = flown["airship.pitch"]
    factors = dispersion_factors(k, seed)
    row = {
        "case": f"dispersion_{k:04d}", "controller": CONTROLLER, "parameters": " ".join(texts),
        "seed": seed, "stream": k, "pass": a["pass"],
        "terminal_pitch_deg": math.degrees(pitch[-1]) if len(pitch) else math.nan,
        "terminal_altitude_m": a["final_altitude_m"],
        "failures": "; ".join([*a["failures"], *([failure] if failure else [])]),
        "structural_mass_factor": factors[0], "pitch_inertia_factor": factors[1], "aero_area_factor": factors[2],
        "start_heaviness_kg": float(flown[HEAVINESS][0]) if len(flown) else math.nan,
        "finished": failure is None,
    }
    for name, kind in COLUMNS:
        if name not in row:
            value = a[name]
            row[name] = math.nan if value is None and kind == "float64" else value
    return row


def fly_chunk(ssp: str, seed: int, ks: list[int]) -> list[dict]:
    """A Dask task: the rows of cases `ks`, flown one after another on this worker. The system
    is opened for the chunk (about 0.14 s, against 0.3 s a case) and closed with it, so a
    worker keeps no unpacked files between tasks."""
    with System(ssp) as system:
        return [fly_case(system, k, seed) for k in ks]


def _schema():
    import pyarrow as pa

    return pa.schema([(name, getattr(pa, kind)()) for name, kind in COLUMNS + EXTRA_COLUMNS])


class _Progress:
    """A one-line progress bar on stderr (when it is a terminal, or when asked)."""

    def __init__(self, total: int, label: str, shown: bool | None = None):
        self.total, self.label, self.done, self.start = total, label, 0, time.monotonic()
        self.shown = sys.stderr.isatty() if shown is None else shown

    def advance(self, n: int):
        self.done += n
        if self.shown:
            width = 32
            full = width * self.done // max(self.total, 1)
            elapsed = time.monotonic() - self.start
            rate = self.done / elapsed if elapsed > 0 else 0.0
            sys.stderr.write(f"\r{self.label:>16} [{'=' * full}{' ' * (width - full)}] {self.done}/{self.total} cases "
                             f"{elapsed:6.1f} s ({rate:.1f} cases/s)")
            if self.done >= self.total:
                sys.stderr.write("\n")
            sys.stderr.flush()


@dataclass
class Summary:
    """What a study gives back besides its Parquet file: `statistics` is the Rust summary of
    the cases in case order (`tools study dispersion`'s results.json `large.statistics` and
    `wilson_95`, from `cosim/src/dispersion.rs`)."""
    runs: int
    passes: int
    path: Path
    wall_s: float
    chunks_rerun: int
    statistics: dict

    @property
    def pass_rate(self) -> float:
        return self.passes / self.runs if self.runs else math.nan

    @property
    def cases_per_s(self) -> float:
        return self.runs / self.wall_s


def dispersion(ssp, runs: int, out, seed: int = DEFAULT_SEED, first: int = 0, chunk: int = 16, client=None,
               workers: int = 2, progress: bool | None = None, on_chunk=None) -> Summary:
    """Flies dispersion cases first .. first + runs - 1 of `seed` (as drawn, the
    variable-property-aware system `ssp`) on a Dask client (default: a LocalCluster of
    `workers` single-threaded worker processes, closed at the end) in chunks of `chunk` cases,
    and writes one row per case to the Parquet file `out`, chunk by chunk as they land (memory
    stays flat at any N; the rows are in landing order, `stream` is the case index).
    `on_chunk(done_chunks)` is called after each chunk is written (tests use it)."""
    import pyarrow as pa
    import pyarrow.parquet as pq
    from distributed import Client, LocalCluster, as_completed

    ssp = str(Path(ssp).resolve())
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    owned = client is None
    cluster = None
    if owned:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    started = time.perf_counter()
    try:
        chunks = {}
        for start in range(first, first + runs, chunk):
            ks = list(range(start, min(start + chunk, first + runs)))
            key = f"dispersion-{seed}-{ks[0]}-{ks[-1]}"
            chunks[key] = client.submit(fly_chunk, ssp, seed, ks, key=key, pure=False, retries=2)
        bar = _Progress(runs, "dispersion", progress)
        written, passes, reruns = set(), 0, 0
        schema = _schema()
        with pq.ParquetWriter(out, schema) as writer:
            for future in as_completed(list(chunks.values())):
                if future.key in written:  # a chunk is taken once, however often it lands
                    reruns += 1
                    continue
                rows = future.result()
                writer.write_table(pa.Table.from_pylist(rows, schema=schema))
                written.add(future.key)
                passes += sum(r["pass"] for r in rows)
                bar.advance(len(rows))
                if on_chunk is not None:
                    on_chunk(len(written))
        missing = set(chunks) - written
        if missing:
            raise RuntimeError(f"chunks never landed: {sorted(missing)}")
    finally:
        if owned:
            client.close()
            cluster.close()
    wall_s = time.perf_counter() - started
    return Summary(runs=runs, passes=passes, path=out, wall_s=wall_s, chunks_rerun=reruns, statistics=summarize(out))


def summarize(path) -> dict:
    """The running summary of a study's rows, in case order, by the Rust definition."""
    rows = read(path, ["stream", "pass", "finished", "terminal_altitude_m", "terminal_pitch_deg"])
    as_bytes = lambda name: np.ascontiguousarray(rows[name], dtype=np.float64).tobytes()  # noqa: E731
    return _native.dispersion_summary([bool(p) for p in rows["pass"]], [bool(f) for f in rows["finished"]],
                                      as_bytes("terminal_altitude_m"), as_bytes("terminal_pitch_deg"))


def read(path, columns=None) -> dict[str, np.ndarray]:
    """The rows of a study's Parquet file in case order, as NumPy arrays by column (`columns`,
    default all of them)."""
    import pyarrow.parquet as pq

    table = pq.read_table(path, columns=columns).sort_by("stream")
    return {name: table.column(name).to_numpy(zero_copy_only=False) for name in table.column_names}
