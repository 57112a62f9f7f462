#!/usr/bin/env python3
"""A dispersion campaign through fmpy on Dask distributed: the Rust CLI's `apogee dispersion`
for a cluster.

    python examples/dispersion_dask.py SAMPLES_CSV --out OUT_CSV [--scheduler ADDRESS | --workers N]
        [--fmu PATH] [--batch ROWS]

SAMPLES_CSV has a header of FMU parameter names (Real parameters; an optional `sample` column
numbers the rows) and one sample per line: for example the CSV `apogee dispersion` wrote (its
result columns are ignored), or a design from a Latin hypercube or a DOE tool. Every other
parameter keeps the FMU's default (the paper's rocket). Each sample is flown to ground impact.

The rows are split into batches of `--batch` rows, one Dask task per batch (a flight takes
tens of microseconds: one task per flight would be all overhead). Each worker extracts the
FMU once, keeps one fmpy instance, and flies its batches with fmi2Reset, the sample's values,
initialization and one fmi2DoStep to the impact, then once more to the apogee
(`end_at_apogee`) for the apogee's point. OUT_CSV has the columns of the Rust CLI's CSV:
`sample`, the parameters, then `h_max`, `t_apogee`, `r_impact`, `t_impact`, `g_load_max`,
`q_max`, `error` (a sample the FMU refuses has empty results and the FMU's reason), `east`,
`north` (the landing point, m from the pad), `v_impact`, `apogee_east`, `apogee_north`, in
SAMPLES_CSV's order. An FMU without the outputs `east` and `north` (one that flies in a
vertical plane) flies along north: east is 0 and north its downrange `r`, as in the CLI. The rows are written as the batches complete (each batch
once every batch before it is done), so an interrupted run keeps its completed batches. The
FMU is the same library the CLI drives, so for the same samples `h_max` agrees to rounding.

`--workers N` starts a LocalCluster of N single-threaded worker processes on this machine;
`--scheduler tcp://host:8786` uses a running cluster. On a cluster, every worker needs Python
with fmpy and dask[distributed] (`pip install fmpy "dask[distributed]"`) on Linux x86-64 (the
FMU's binary is linux64). The FMU itself needs no shared file system: this script reads the
.fmu once and broadcasts its bytes to the workers (`Client.scatter`), and each worker writes
and extracts it once into a temporary directory of its own.

Needs: fmpy, dask[distributed] (and numpy through fmpy).
"""

from __future__ import annotations

import argparse
import csv
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path
from typing import Dict, List, Sequence

REPO = Path(__file__).resolve().parents[1]
DEFAULT_FMU = REPO / "target" / "fmu" / "Rocket3DOF.fmu"
RESULTS = ["h_max", "t_apogee", "r_impact", "t_impact", "g_load_max", "q_max", "error",
           "east", "north", "v_impact", "apogee_east", "apogee_north"]
FLIGHT_LIMIT_S = 1e5  # one doStep this long: the FMU ends it at ground impact long before


def read_samples(path: Path) -> tuple[List[str], List[tuple[int, List[float]]]]:
    """The parameter columns and (sample number, values) rows of SAMPLES_CSV."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    header = [h.strip() for h in rows[0]]
    names = [h for h in header if h != "sample" and h not in RESULTS]
    at = {h: i for i, h in enumerate(header)}
    samples = []
    for k, row in enumerate(rows[1:], start=1):
        number = int(row[at["sample"]]) if "sample" in at else k
        samples.append((number, [float(row[at[n]]) for n in names]))
    return names, samples


class Worker:
    """One fmpy instance on one Dask worker, kept between batches."""

    def __init__(self, fmu_bytes: bytes, names: Sequence[str]):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        self.dir = tempfile.mkdtemp(prefix="rocket3dof-")
        fmu = os.path.join(self.dir, "Rocket3DOF.fmu")
        with open(fmu, "wb") as f:
            f.write(fmu_bytes)
        md = read_model_description(fmu)
        self.vars = {v.name: v for v in md.modelVariables}
        for n in names:
            if n not in self.vars or self.vars[n].type != "Real" or self.vars[n].causality != "parameter":
                raise ValueError(f"{n} is not a Real parameter of the FMU")
        self.messages: List[str] = []
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu, unzipdir=self.dir + "/fmu"),
                               modelIdentifier=md.coSimulation.modelIdentifier,
                               instanceName="dask")
        self.slave.instantiate(loggingOn=False, callbacks=self._callbacks())
        self.inputs = [self.vars[n].valueReference for n in names]
        self.outputs = [self.vars[n].valueReference
                        for n in ("h_max", "t_apogee", "r", "g_load_max", "q_max", "v_impact",
                                  "east", "north", "apogee_east", "apogee_north")]
        self.end_at_apogee = self.vars["end_at_apogee"].valueReference

    def _callbacks(self):
        """A logger that keeps the FMU's messages: a refused sample is reported with them."""
        from ctypes import byref
        from fmpy import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
        from fmpy.logging import addLoggerProxy

        def log(env, name, status, category, message):
            self.messages.append(message.decode("utf-8", "replace") if message else "")

        cb = fmi2CallbackFunctions()
        self._logger = fmi2CallbackLoggerTYPE(log)  # kept alive with the instance
        cb.logger = self._logger
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(cb))
        self._cb = cb
        return cb

    def fly(self, values: Sequence[float]) -> Dict[str, object]:
        from fmpy.fmi1 import FMICallException
        from fmpy.fmi2 import fmi2Discard, fmi2LastSuccessfulTime

        s = self.slave
        self.messages.clear()

        def to_the_end() -> bool:
            """One flight until the FMU ends it at ground impact: False if it does not."""
            s.reset()
            s.setBoolean([self.end_at_apogee], [False])
            s.setReal(self.inputs, list(values))
            s.setupExperiment(startTime=0.0)
            s.enterInitializationMode()
            s.exitInitializationMode()
            try:
                s.doStep(currentCommunicationPoint=0.0, communicationStepSize=FLIGHT_LIMIT_S)
                return False
            except FMICallException as e:
                if e.status != fmi2Discard:
                    raise
            return True

        try:
            if not to_the_end():
                return {"error": f"no ground impact within {FLIGHT_LIMIT_S} s of flight"}
            t_impact = s.getRealStatus(fmi2LastSuccessfulTime)
            h_max, t_apogee, r, g, q, v, east, north, apogee_east, apogee_north = \
                s.getReal(self.outputs)
            return {"h_max": h_max, "t_apogee": t_apogee, "r_impact": r, "t_impact": t_impact,
                    "g_load_max": g, "q_max": q, "error": "", "east": east, "north": north,
                    "v_impact": v, "apogee_east": apogee_east, "apogee_north": apogee_north}
        except FMICallException as e:
            reason = "; ".join(m for m in self.messages if m) or str(e)
            return {"error": reason}


def fly_batch(fmu_bytes: bytes, names: Sequence[str], batch: Sequence[tuple[int, List[float]]]):
    """A Dask task: one batch of rows on this worker's instance, made at its first batch and
    kept on the Dask worker object (a module global would be pickled with the task)."""
    from dask.distributed import get_worker

    host = get_worker()
    key = "rocket3dof:" + ",".join(names)
    worker = getattr(host, "_rocket3dof", {}).get(key)
    if worker is None:
        worker = Worker(fmu_bytes, names)
        host._rocket3dof = {**getattr(host, "_rocket3dof", {}), key: worker}
    return [(k, values, worker.fly(values)) for k, values in batch]


def number(x) -> str:
    """A number as Python's shortest round-trip repr (it reads back to the same float)."""
    return repr(x) if isinstance(x, float) else str(x)


class RowWriter:
    """OUT_CSV written as the batches complete: the header first, then each batch's rows as
    soon as it and every batch before it are done (a batch that finishes early waits in
    `pending`), flushed at once. An interrupted run keeps the rows of its completed batches,
    in the input's order, each line complete."""

    def __init__(self, path: Path, names: Sequence[str]):
        path.parent.mkdir(parents=True, exist_ok=True)
        self.file = open(path, "w", newline="")
        self.csv = csv.writer(self.file, lineterminator="\n")
        self.csv.writerow(["sample", *names, *RESULTS])
        self.file.flush()
        self.pending: Dict[int, list] = {}
        self.next = 0  # the next batch to write
        self.rows = 0
        self.failed = 0

    def batch_done(self, index: int, rows) -> None:
        self.pending[index] = rows
        while self.next in self.pending:
            for k, values, result in self.pending.pop(self.next):
                res = [result.get("error", "") if c == "error" else
                       number(result[c]) if c in result else "" for c in RESULTS]
                self.csv.writerow([k, *[number(v) for v in values], *res])
                self.rows += 1
                self.failed += bool(result.get("error"))
            self.next += 1
        self.file.flush()

    def close(self) -> None:
        self.file.close()


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("samples", type=Path, help="SAMPLES_CSV")
    ap.add_argument("--out", type=Path, required=True, help="OUT_CSV")
    where = ap.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler")
    where.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    ap.add_argument("--fmu", type=Path, default=DEFAULT_FMU)
    ap.add_argument("--batch", type=int, default=2000, help="rows per Dask task")
    args = ap.parse_args(argv)

    from dask.distributed import Client, LocalCluster, as_completed

    names, samples = read_samples(args.samples)
    fmu_bytes = args.fmu.read_bytes()
    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    out = RowWriter(args.out, names)
    started = time.perf_counter()
    try:
        fmu_future = client.scatter(fmu_bytes, broadcast=True)
        batches = [samples[i:i + args.batch] for i in range(0, len(samples), args.batch)]
        futures = client.map(fly_batch, [fmu_future] * len(batches), [names] * len(batches),
                             batches, pure=False)
        index = {f.key: i for i, f in enumerate(futures)}
        for future in as_completed(futures):
            out.batch_done(index[future.key], future.result())
    except KeyboardInterrupt:
        print(f"interrupted: {out.rows} of {len(samples)} rows written to {args.out} "
              f"(the completed batches, in order)", file=sys.stderr)
        return 130
    finally:
        out.close()
        client.close()
        if cluster is not None:
            cluster.close()
    wall = time.perf_counter() - started
    print(f"{out.rows} flights ({out.failed} failed) in {wall:.2f} s: "
          f"{out.rows / wall:.0f} flights/s; wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
