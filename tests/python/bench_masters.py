"""Wall time of the same printer run in three masters, side by side.

    .venv/bin/python tests/python/bench_masters.py [--stop 60] [--repeat 3]

The run: the shipped printer system (target/fmu/printer.ssp) with the spiral at 0.3 m/s, the
seeded turbulence, H-infinity off, 5 ms, 60 s (12 000 steps), written as ParameterBindings into
one SystemStructure.ssd that every master reads. Each master records every output at every
communication point (the orchestrator to results.csv, libcosim in its time-series observer,
the fmpy loop into a numpy array). The three results are checked against each other first, as
test_printer_crosscheck.py does, so the table compares runs that computed the same thing.

Columns: "load" is the time before the first step where it can be separated (libcosim: reading
the SSD, unzipping, dlopen, instantiation; fmpy: unzip, dlopen, instantiation; the orchestrator
does not report it); "run" is initialization and stepping (the orchestrator's own figure from
summary.md, libcosim's simulate_until, the fmpy loop); "total" is the whole thing (for the
orchestrator the process, including the CSV, summary and PNG plots; for libcosim including
reading the samples out through libcosimpy). Best of --repeat runs (by total).
Not a test: nothing is asserted about times. Figures vary by about 30 % with the load of the
shared machine.
"""

import argparse
import pathlib
import re
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import printer_tools as pt  # noqa: E402


def orchestrator(ssd, out, stop):
    res, total = pt.run_orchestrator(ssd, out, stop, algorithm="jacobi")
    summary = (pathlib.Path(out) / "summary.md").read_text()
    run = float(re.search(r"\| wall time \| ([0-9.]+) s \|", summary).group(1))
    return res, None, run, total


def libcosim(ssd, stop):
    t0 = time.perf_counter()
    res, t = pt.run_libcosim(ssd, stop)
    total = time.perf_counter() - t0  # includes reading the samples out through libcosimpy
    return res, t["load"], t["run"], total


def fmpy_loop(ssd, stop):
    t0 = time.perf_counter()
    res, run = pt.run_fmpy_master(ssd, stop)
    total = time.perf_counter() - t0
    return res, total - run, run, total


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=60.0)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    work = pathlib.Path(tempfile.mkdtemp(prefix="bench-masters-"))
    ssd = pt.write_system(work / "system")
    steps = round(args.stop / pt.H)

    best = {}
    results = {}
    for r in range(args.repeat):
        for name, f in (("orchestrator (jacobi)", lambda: orchestrator(ssd, work / f"orch{r}", args.stop)),
                        ("libcosim 0.0.6 (libcosimpy)", lambda: libcosim(ssd, args.stop)),
                        ("fmpy 0.3.32 FMU2Slave loop (jacobi)", lambda: fmpy_loop(ssd, args.stop))):
            res, load, run, total = f()
            results[name] = res
            if name not in best or total < best[name][2]:
                best[name] = (load, run, total)

    # Same results first (tolerance and its reasons: test_printer_crosscheck.py).
    orch = results["orchestrator (jacobi)"]
    for name, res in results.items():
        cols = pt.common_columns(orch, res)
        d = max(float(np.max(np.abs(res[c] - orch[c]))) for c in cols)
        print(f"{name}: {len(cols)} outputs x {len(orch['time'])} points, max |diff| vs orchestrator {d:.2e}")
    print()

    base = best["orchestrator (jacobi)"]
    print(f"{args.stop:g} s of the spiral at 0.3 m/s, {steps} steps of 5 ms, best of {args.repeat}")
    print(f"| master | load (s) | run (s) | total (s) | run / orchestrator | total / orchestrator | real-time factor |")
    print("|---|---|---|---|---|---|---|")
    for name, (load, run, total) in best.items():
        print(f"| {name} | {'-' if load is None else f'{load:.3f}'} | {run:.3f} | {total:.3f} | "
              f"{run / base[1]:.2f} | {total / base[2]:.2f} | {args.stop / run:.0f} |")


if __name__ == "__main__":
    main()
