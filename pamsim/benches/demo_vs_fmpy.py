#!/usr/bin/env python3
"""Wall and CPU time of one .ssp run by pamsim (Jacobi) and by FMPy's simulate_ssp; prints the ratios.

    python3 pamsim/benches/demo_vs_fmpy.py dist/rehab-ilc.ssp [--stop-time T --step H] [--pamsim PATH] [--repeat N]

Stop time and step default to the SSD's DefaultExperiment (and pamsim's step annotation). Each tool
runs the same system --repeat times (default 3), alternately; the median and the best are shown.
pamsim is timed as a process (start, extraction, run, CSV of every step streamed) and by its own
in-process run time (the "N steps in X s" line: the run with its CSV); FMPy's simulate_ssp in-process
(extraction, run, results in memory), given the parameters of resources/parameters.ssv as
parameter_set. CPU time (user + system: pamsim's from the child's rusage, FMPy's from
time.process_time) is shown too: on a machine shared with other work it is the steadier number.
"""
import argparse
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time
import zipfile

from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssv

parser = argparse.ArgumentParser()
parser.add_argument("ssp")
parser.add_argument("--stop-time", type=float)
parser.add_argument("--step", type=float)
parser.add_argument("--pamsim", default="target/release/pamsim")
parser.add_argument("--repeat", type=int, default=3)
args = parser.parse_args()

with zipfile.ZipFile(args.ssp) as archive:
    ssd = archive.read("SystemStructure.ssd").decode()
    has_parameters = "resources/parameters.ssv" in archive.namelist()
stop = args.stop_time or float(re.search(r'stopTime="([^"]+)"', ssd).group(1))
step = args.step or float(re.search(r'stepSize="([^"]+)"', ssd).group(1))
parameters = read_ssv(args.ssp, resource="resources/parameters.ssv") if has_parameters else None

pamsim_process, pamsim_run, fmpy = [], [], []
pamsim_cpu, fmpy_cpu = [], []


def children_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime

steps = None
with tempfile.TemporaryDirectory() as tmp:
    for _ in range(args.repeat):
        began, cpu = time.perf_counter(), children_cpu()
        done = subprocess.run([args.pamsim, "run", args.ssp, "--stop-time", repr(stop), "--step", repr(step),
                               "--out", f"{tmp}/pamsim.csv", "--no-progress"], check=True, capture_output=True, text=True)
        pamsim_process.append(time.perf_counter() - began)
        pamsim_cpu.append(children_cpu() - cpu)
        found = re.search(r"(\d+) steps in ([0-9.]+) s", done.stdout)
        steps, seconds = int(found.group(1)), float(found.group(2))
        pamsim_run.append(seconds)

        began, cpu = time.perf_counter(), time.process_time()
        result = simulate_ssp(args.ssp, stop_time=stop, step_size=step, parameter_set=parameters)
        fmpy.append(time.perf_counter() - began)
        fmpy_cpu.append(time.process_time() - cpu)
        fmpy_rows = len(result)


def show(label, values):
    print(f"{label:<44} median {statistics.median(values):8.3f} s   best {min(values):8.3f} s")


print(f"{args.ssp}: stop {stop} s, step {step} s; pamsim {steps} steps, FMPy {fmpy_rows} rows; {args.repeat} runs each")
show("pamsim run (process, incl. extraction + CSV)", pamsim_process)
show("pamsim run (its own run time, CSV streamed)", pamsim_run)
show("FMPy simulate_ssp (in-process)", fmpy)
show("pamsim process, CPU time", pamsim_cpu)
show("FMPy simulate_ssp, CPU time", fmpy_cpu)
print(f"ratio FMPy / pamsim process = {statistics.median(fmpy) / statistics.median(pamsim_process):.1f}"
      f"  (FMPy / pamsim run time = {statistics.median(fmpy) / statistics.median(pamsim_run):.1f})")
print(f"ratio of CPU times FMPy / pamsim process = {statistics.median(fmpy_cpu) / statistics.median(pamsim_cpu):.1f}")
sys.exit(0)
