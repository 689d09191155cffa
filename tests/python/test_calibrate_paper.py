"""The paper-calibrated arm (issue 11 items 6-7): `scripts/calibrate-paper --quick` runs the fit of
examples/calibrate/paper-arm.toml at CI size and writes a parameter set and an SSP that pamsim runs;
the config fits only the trajectory-1 no-load rows of the paper (Table 4 real arm, Table 10 no load),
none of the held-out rows of docs/results.md section 9.
"""
import csv
import os
import subprocess
import tomllib
import xml.etree.ElementTree as ET

from conftest import ROOT, fmu_path
from test_pamsim_fmpy import pamsim_binary

CONFIG = ROOT / "examples" / "calibrate" / "paper-arm.toml"
SHIPPED = ROOT / "examples" / "calibrate" / "paper-arm.ssv"
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"


def paper_values(*experiments):
    with open(ROOT / "docs" / "paper" / "paper-results.csv", newline="") as f:
        return {float(r["value"]) for r in csv.DictReader(f) if r["experiment"] in experiments and r["unit"] in ("deg", "m", "")}


def test_config_fits_only_the_no_load_trajectory1_rows():
    config = tomllib.loads(CONFIG.read_text())
    targets = [t["target"] for e in config["experiments"] for t in e["targets"]]
    fitted = paper_values("traj1_noload", "pid_single_axis")
    held_out = paper_values("traj1_load", "traj2_noload", "traj1_endpoint") - fitted
    assert len(targets) == 14
    for t in targets:
        assert any(abs(t - v) <= 1e-3 * abs(v) for v in fitted), f"target {t} is not a fitted row of the paper"
        assert not any(abs(t - v) <= 1e-9 for v in held_out), f"target {t} is a held-out row"
    # Table 9 as printed: the axis-1 exception of the controller defaults is removed in every experiment.
    for e in config["experiments"]:
        assert e["parameters"]["controller.axis[1].kp"] == 0.055
        assert e["parameters"]["controller.axis[1].ki"] == 0.003
        assert e.get("algorithm") == "gauss-seidel"


def test_quick_calibration_writes_a_set_and_a_system_that_pamsim_runs(tmp_path):
    fmu_path("pam_arm_plant")
    env = dict(os.environ, PAMSIM=pamsim_binary())
    subprocess.run([str(ROOT / "scripts" / "calibrate-paper"), "--quick", "--out", str(tmp_path)], check=True,
                   env=env, timeout=120)
    names = {p.get("name") for p in ET.parse(tmp_path / "paper-arm.ssv").getroot().iter(SSV + "Parameter")}
    config = tomllib.loads(CONFIG.read_text())
    assert names == {p["name"] for p in config["parameters"]}
    with open(tmp_path / "evaluations.csv", newline="") as f:
        assert f.readline().startswith("# pamsim calibrate log, problem ")  # issue 20 finding 4
        rows = list(csv.DictReader(f))
    assert [r["phase"] for r in rows][0] == "start" and all(r["note"] == "" for r in rows if r["phase"] == "start")
    report = (tmp_path / "report.md").read_text()
    assert "Table 4 real arm, RMSE (deg)" in report and "Table 10 no load, axis 1, initial RMSE (deg)" in report
    out = subprocess.run([pamsim_binary(), "run", str(tmp_path / "rehab-ilc-paper.ssp"), "--algorithm", "gauss-seidel",
                          "--no-progress", "--stop-time", "30.05", "--out", str(tmp_path / "run.csv")],
                         capture_output=True, text=True, check=True)
    assert "rmse[1]" in out.stdout + out.stderr
    # The shipped set has the same parameters (a rerun of the full fit replaces it).
    shipped = {p.get("name") for p in ET.parse(SHIPPED).getroot().iter(SSV + "Parameter")}
    assert shipped == names
