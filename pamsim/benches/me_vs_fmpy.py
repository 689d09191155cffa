#!/usr/bin/env python3
"""Model Exchange runs of the BouncingBall and VanDerPol test doubles (pamsim/tests/c/me_fmu.c):
pamsim (`--mode me`, its own solvers) against FMPy's simulate_fmu(fmi_type='ModelExchange') (CVode),
same relative tolerance, same output grid (0.01 s). Prints the best and median of --repeat runs.

    .venv/bin/python pamsim/benches/me_vs_fmpy.py [--pamsim target/release/pamsim] [--repeat 5]

pamsim is timed as a process (start, extraction, run, CSV) and by its own "N steps in X s" line
(the run with its CSV); FMPy in-process (extraction, run, results in memory). CPU time too
(pamsim's from the child's rusage, FMPy's from time.process_time): the steadier number on a
shared machine.
"""
import argparse
import pathlib
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time
import zipfile

from fmpy import simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
parser = argparse.ArgumentParser()
parser.add_argument("--pamsim", default=str(ROOT / "target" / "release" / "pamsim"))
parser.add_argument("--repeat", type=int, default=5)
args = parser.parse_args()

CASES = [
    # model, stop, parameters, pamsim solver, tolerance
    ("bouncingball", 3.0, {}, "dopri5", 1e-6),
    ("vanderpol", 20.0, {}, "dopri5", 1e-6),
    ("vanderpol", 20.0, {"mu": 1000.0}, "rosenbrock", 1e-6),
]


def build(model, out):
    library = out / f"{model}.so"
    subprocess.run(["cc", "-shared", "-fPIC", "-O2", f"-DMODEL_{model.upper()}", "-I", str(ROOT / "fmi-import" / "c"),
                    str(ROOT / "pamsim" / "tests" / "c" / "me_fmu.c"), "-o", str(library)], check=True)
    fmu = out / f"{model}.fmu"
    with zipfile.ZipFile(fmu, "w") as archive:
        archive.write(ROOT / "pamsim" / "tests" / "c" / f"{model}.xml", "modelDescription.xml")
        archive.write(library, f"binaries/linux64/{model}.so")
    return fmu


def time_pamsim(fmu, stop, parameters, solver, tolerance, out):
    command = [args.pamsim, "run", str(fmu), "--mode", "me", "--solver", solver, "--tolerance", str(tolerance),
               "--stop-time", str(stop), "--step", "0.01", "--out", str(out), "--no-progress"]
    for name, value in parameters.items():
        command += ["--param", f"{fmu.stem}.{name}={value}"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    result = subprocess.run(command, capture_output=True, text=True, check=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    run = float(re.search(r"steps in ([0-9.]+) s", result.stderr + result.stdout).group(1))
    return wall, cpu, run


def time_fmpy(fmu, stop, parameters, tolerance):
    start, cpu = time.perf_counter(), time.process_time()
    simulate_fmu(str(fmu), fmi_type="ModelExchange", solver="CVode", relative_tolerance=tolerance,
                 output_interval=0.01, stop_time=stop, start_values=parameters)
    return time.perf_counter() - start, time.process_time() - cpu


def show(label, values):
    return f"{label} best {min(values) * 1e3:7.1f} ms, median {statistics.median(values) * 1e3:7.1f} ms"


with tempfile.TemporaryDirectory() as folder:
    folder = pathlib.Path(folder)
    for model, stop, parameters, solver, tolerance in CASES:
        fmu = build(model, folder)
        ours, theirs = [], []
        for _ in range(args.repeat):
            ours.append(time_pamsim(fmu, stop, parameters, solver, tolerance, folder / "out.csv"))
            theirs.append(time_fmpy(fmu, stop, parameters, tolerance))
        name = f"{model} {parameters or ''} ({solver}, rtol {tolerance:g})"
        print(name)
        print("  pamsim process wall", show("", [w for w, _, _ in ours]), "| cpu", show("", [c for _, c, _ in ours]),
              "| run", show("", [r for _, _, r in ours]))
        print("  FMPy CVode     wall", show("", [w for w, _ in theirs]), "| cpu", show("", [c for _, c in theirs]))
        ratio = min(c for _, c, _ in ours) / min(c for _, c in theirs)
        print(f"  best CPU time pamsim / FMPy: {ratio:.2f}")
sys.exit(0)
