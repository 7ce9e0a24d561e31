"""``python -m airship_cosim study dispersion --runs N ...``: the dispersion study on Dask
(``study.py``), on a LocalCluster by default or on the scheduler given."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .native import DEFAULT_SEED


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m airship_cosim")
    commands = parser.add_subparsers(dest="command", required=True)
    study = commands.add_parser("study", help="a study's cases on Dask, rows to Parquet")
    study.add_argument("name", choices=["dispersion"], help="the study (as drawn; `tools study dispersion`'s cases.csv)")
    study.add_argument("--runs", type=int, default=2000, help="cases 0 .. runs - 1 (default 2000)")
    study.add_argument("--first", type=int, default=0, help="the first case index (default 0)")
    study.add_argument("--seed", type=int, default=DEFAULT_SEED, help=f"seed of the draws (default {DEFAULT_SEED})")
    study.add_argument("--ssp-dir", type=Path, default=Path("out/ssp"), help="folder of cargo_airship_vpa.ssp (tools build)")
    study.add_argument("--out", type=Path, default=Path("out/pystudy"), help="writes <out>/<name>.parquet")
    study.add_argument("--scheduler", help="address of a running Dask scheduler (tcp://host:port); default a LocalCluster")
    study.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    study.add_argument("--chunk", type=int, default=16, help="cases per task (default 16)")
    args = parser.parse_args(argv)

    from .study import dispersion

    ssp = args.ssp_dir / "cargo_airship_vpa.ssp"
    if not ssp.is_file():
        parser.error(f"{ssp} is missing: run `tools build` first")
    if args.runs < 1 or args.chunk < 1 or args.first < 0:
        parser.error("--runs and --chunk must be at least 1, --first at least 0")
    client = None
    if args.scheduler is not None:
        from distributed import Client

        client = Client(args.scheduler)
    out = args.out / f"{args.name}.parquet"
    summary = dispersion(ssp, args.runs, out, seed=args.seed, first=args.first, chunk=args.chunk, client=client,
                         workers=args.workers)
    low, high = summary.statistics["wilson_95"]
    altitude = summary.statistics["terminal_altitude_m"]
    print(f"{summary.runs} cases, {summary.passes} pass ({summary.pass_rate:.3f}, Wilson 95 % [{low:.3f}, {high:.3f}]), "
          f"terminal altitude mean {altitude['mean']:.2f} m over {altitude['count']} finished; "
          f"{summary.wall_s:.1f} s ({summary.cases_per_s:.2f} cases/s); rows in {summary.path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
