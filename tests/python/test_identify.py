"""Issue 19 item 4: check, design, record, fit, closed on synthetic truths drawn at random.

For each seed a truth is drawn inside the bounds (log-uniform on the inner 80 % of each range; never
the shipped example's truth), then:

1. `pamsim design` proposes a short periodic excitation (10 s: two periods of a 5 s multisine per
   valve) at the start values, within the joints' end stops less a margin;
2. `pamsim calibrate --check` on that excitation says which parameters it identifies: the expected
   95 % half-width within 3 % of the value, so that a 5 % error
   is 3.3 standard errors away. A parameter without any effect on the measured outputs
   (the pressure sensors' noise level, whose noise is off in the model runs) must be named as not
   identifiable;
3. the designed input is recorded through the plant with the truth and the sensors' noise (the
   plant's encoder noise, 3 kPa Gaussian pressure noise added here);
4. every parameter with an effect is fitted from the datasheet start; each one `--check` called
   identifiable must come out within 5 % of its truth
   and inside its simultaneous (Bonferroni) 95 % interval; of all the marginal 95 % intervals over
   the seeds at least 80 % hold their truth (each holds it with probability 95 %).

Each seed takes a few seconds of runs (the plant under excitation costs ~35 us per 10 ms step).
"""
import csv
import math
import random
import subprocess

import pytest

from conftest import ROOT
from test_pamsim_fmpy import pamsim_binary

COMPONENT = "pam_arm_plant"
SEEDS = [7101, 7202, 7303]
DURATION = 10.0
PRESSURE_NOISE_PA = 3000.0

# name, lower, upper, start (the datasheet value); all searched in log space
CANDIDATES = [
    ("axis[2].viscous_friction", 0.1, 0.4, 0.2),
    ("axis[4].coulomb_friction", 0.05, 0.2, 0.1),
    ("muscle.dead_volume", 1e-5, 4e-5, 2e-5),
    ("valve.time_constant", 0.001, 0.004, 0.002),
    ("valve.dead_band", 0.02, 0.3, 0.05),  # disturbances, off in the datasheet set
    ("valve.hysteresis", 0.02, 0.3, 0.05),
    # no effect on the measured outputs: the model runs have sensor_noise = false
    ("sensor.pressure_noise_std", 1000.0, 6000.0, 3000.0),
]
NO_EFFECT = COMPONENT + ".sensor.pressure_noise_std"

ANGLES = [(i, 4e-4) for i in (1, 2, 3, 4)]
PRESSURES = [(1, "a"), (2, "a"), (2, "b"), (3, "a"), (3, "b"), (4, "a"), (4, "b")]

# the end stops of the plant (axis[i].angle_min / angle_max) and the margin kept from them
LIMITS = [(1, -0.0873, 0.7854, 0.05), (2, -0.1745, 1.7453, 0.05), (3, -0.1745, 0.3491, 0.03),
          (4, 0.0, 1.7453, 0.05)]


def config_text(plant, parameters, design_dir, measured):
    text = f'system = "{plant}"\n\n[optimizer]\nlhs_samples = 2\nmax_evaluations = 150\n\n'
    for name, lower, upper, start in parameters:
        text += (f'[[parameters]]\nname = "{COMPONENT}.{name}"\nlower = {lower!r}\nupper = {upper!r}\n'
                 f'start = {start!r}\nlog = true\n\n')
    inputs = ", ".join(f'"{COMPONENT}.valve[{i}].u"' for i in range(1, 5))
    text += (f'[design]\nexperiment = "designed"\ninputs = [{inputs}]\nduration = {DURATION!r}\nperiod = 5.0\n'
             f'harmonics = 4\noffset = [4.2, 5.0, 5.0, 5.0]\namplitude = 1.0\nmax_evaluations = 12\nseed = 3\n\n')
    for axis, lower, upper, margin in LIMITS:
        text += (f'[[design.limits]]\nsignal = "{COMPONENT}.joint[{axis}].angle"\nlower = {lower!r}\n'
                 f'upper = {upper!r}\nmargin = {margin!r}\n\n')
    text += (f'[[experiments]]\nname = "designed"\ninput = "{design_dir / "design-input.csv"}"\n'
             f'measured = "{measured}"\nstop_time = {DURATION!r}\nstep = 0.01\n'
             f'parameters = {{ "{COMPONENT}.sensor_noise" = false }}\n\n')
    for axis, scale in ANGLES:
        text += (f'[[experiments.signals]]\nmodel = "{COMPONENT}.joint[{axis}].angle"\n'
                 f'measured = "angle[{axis}]"\nscale = {scale!r}\n\n')
    for axis, side in PRESSURES:
        text += (f'[[experiments.signals]]\nmodel = "{COMPONENT}.muscle[{axis}].{side}.pressure"\n'
                 f'measured = "pressure[{axis}].{side}"\nscale = {PRESSURE_NOISE_PA!r}\n\n')
    return text


def draw_truth(seed):
    rng = random.Random(seed)
    truth = {}
    for name, lower, upper, _ in CANDIDATES:
        span = math.log(upper) - math.log(lower)
        truth[f"{COMPONENT}.{name}"] = math.exp(math.log(lower) + span * rng.uniform(0.1, 0.9))
    return truth


def write_ssv(path, values):
    rows = "".join(f'    <ssv:Parameter name="{n}">\n      <ssv:Real value="{v!r}"/>\n    </ssv:Parameter>\n'
                   for n, v in values.items())
    path.write_text('<?xml version="1.0" encoding="UTF-8"?>\n<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/'
                    f'SSP1/SystemStructureParameterValues" version="1.0" name="truth">\n  <ssv:Parameters>\n{rows}'
                    '  </ssv:Parameters>\n</ssv:ParameterSet>\n')


def run(*args):
    result = subprocess.run([pamsim_binary(), *map(str, args)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr + result.stdout
    return result.stdout


def record(plant, input_csv, truth_ssv, seed, out):
    """The designed input through the plant with the truth, as the sensors see it."""
    raw = out.with_suffix(".run.csv")
    run("run", plant, "--input", input_csv, "--parameter-set", truth_ssv, "--stop-time", DURATION, "--step", 0.01,
        "--no-progress", "--out", raw, "--param", f"{COMPONENT}.sensor_noise=true",
        "--param", f"{COMPONENT}.noise_seed={seed}")
    with open(raw) as f:
        rows = list(csv.reader(f))
    header = [h.strip().strip('"') for h in rows[0]]
    columns = [header.index(f"{COMPONENT}.sensor[{i}].angle") for i, _ in ANGLES]
    columns += [header.index(f"{COMPONENT}.muscle[{i}].{s}.pressure") for i, s in PRESSURES]
    rng = random.Random(seed)
    with open(out, "w") as f:
        f.write(",".join(['"time"'] + [f'"angle[{i}]"' for i, _ in ANGLES]
                         + [f'"pressure[{i}].{s}"' for i, s in PRESSURES]) + "\n")
        for row in rows[1:]:
            values = [float(row[c]) for c in columns]
            values[len(ANGLES):] = [v + PRESSURE_NOISE_PA * rng.gauss(0.0, 1.0) for v in values[len(ANGLES):]]
            f.write(",".join(repr(v) for v in [float(row[0])] + values) + "\n")


def read_rows(path, key):
    with open(path) as f:
        return {row[key]: row for row in csv.DictReader(f)}


@pytest.fixture(scope="module")
def closed_loop(tmp_path_factory, plant_fmu):
    """Per seed: (truth, --check rows at the start point, fitted rows)."""
    outcomes = []
    for seed in SEEDS:
        work = tmp_path_factory.mktemp(f"identify-{seed}")
        truth = draw_truth(seed)
        design_dir, measured = work / "design", work / "measured.csv"
        config = work / "identify.toml"
        config.write_text(config_text(plant_fmu, CANDIDATES, design_dir, measured))
        run("design", config, "--out-dir", design_dir)
        assert (design_dir / "design.png").is_file() and "limits kept" in (design_dir / "design.md").read_text()
        run("calibrate", config, "--check", "--check-tolerance", 0.03, "--out-dir", work / "check")
        with open(work / "check" / "identifiability.csv") as f:
            check = {r["name"]: r for r in csv.DictReader(f) if r["point"] == "start"}
        write_ssv(work / "truth.ssv", truth)
        record(plant_fmu, design_dir / "design-input.csv", work / "truth.ssv", seed, measured)
        # every parameter with an effect is fitted; the claim is about the identifiable ones
        fitted = [c for c in CANDIDATES if f"{COMPONENT}.{c[0]}" != NO_EFFECT]
        fit_config = work / "fit.toml"
        fit_config.write_text(config_text(plant_fmu, fitted, design_dir, measured))
        run("calibrate", fit_config, "--out-dir", work / "fit", "--no-progress")
        outcomes.append((seed, truth, check, read_rows(work / "fit" / "parameters.csv", "name")))
    return outcomes


def test_check_names_the_parameter_the_outputs_do_not_see(closed_loop):
    for seed, _, check, _ in closed_loop:
        row = check[NO_EFFECT]
        assert row["identifiable"] == "false", (seed, row)
        assert float(row["relative_standard_error"]) > 1.0, (seed, row)


def test_designed_excitation_identifies_what_check_called_identifiable(closed_loop):
    marginal = []
    for seed, truth, check, fitted in closed_loop:
        names = [n for n, r in check.items() if r["identifiable"] == "true"]
        # the design identifies the physical parameters (not only the trivially absent one)
        assert len(names) >= 3, (seed, {n: r["relative_standard_error"] for n, r in check.items()})
        assert set(names) <= set(fitted)
        for name in names:
            value, row = truth[name], fitted[name]
            assert abs(float(row["fitted"]) - value) <= 0.05 * value, (seed, name, row["fitted"], value)
            assert float(row["simultaneous95_low"]) <= value <= float(row["simultaneous95_high"]), (seed, name, row)
            marginal.append(float(row["ci95_low"]) <= value <= float(row["ci95_high"]))
    assert sum(marginal) >= 0.8 * len(marginal), marginal


def test_design_never_writes_over_a_file_it_reads(tmp_path, plant_fmu):
    """Issue 20 finding 4 for `pamsim design`: a measured file that sits in the output folder under
    an output's name is refused before anything is written (the designed experiment's own input
    file is the one file design writes on purpose)."""
    design_dir = tmp_path / "design"
    design_dir.mkdir()
    measured = design_dir / "design.md"
    measured.write_text("time,angle[1]\n0,0\n")
    config = tmp_path / "identify.toml"
    config.write_text(config_text(plant_fmu, CANDIDATES, design_dir, measured))
    result = subprocess.run([pamsim_binary(), "design", str(config), "--out-dir", str(design_dir)],
                            capture_output=True, text=True)
    assert result.returncode == 2, result.stderr + result.stdout
    assert "refusing to overwrite" in result.stderr and "design.md" in result.stderr, result.stderr
    assert measured.read_text() == "time,angle[1]\n0,0\n"
    assert not (design_dir / "design-input.csv").exists()
