"""The demo's closed loop with both FMUs as Model Exchange (issue 17): plant (CVode) and controller
(discrete-time, a time event every 10 ms) integrated together by a small Model Exchange master
written on FMPy's FMU2Model / FMU3Model and CVodeSolver, against the same loop in Co-Simulation
(controller, then plant, every 10 ms: the Gauss-Seidel order of scripts/demo). ILC learns alike: every
trial's RMSE (the controller's rmse[i] output at the end of each trial) is within 5 % of the
Co-Simulation run. The same master runs the FMI 3.0 FMUs (dist/fmi3/) and gives the FMI 2.0 run's
RMSEs bit for bit (same model code, same solver, same calls).

Three trials of rehabilitation trajectory 1 (90 s) keep the test short; `python
tests/python/test_closed_loop_me.py TRIALS` runs more and prints the table.
"""
import shutil
import sys

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.sundials import CVodeSolver

PERIOD = 0.01
TRIAL_S = 30.0
CONTROLLER_PARAMETERS = {"mode": 3, "trajectory": 3, "ilc.max_trials": 20}  # ILC, Table 7 trajectory 1
AXES = range(1, 5)


class Fmu:
    """One FMU instance, Model Exchange or Co-Simulation, FMI 2.0 or 3.0 (as the archive says),
    with value references by name and the calls of both standards under FMI 2.0's names."""

    def __init__(self, path, name, model_exchange):
        self.md = read_model_description(path)
        self.fmi3 = self.md.fmiVersion.startswith("3.")
        self.directory = extract(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        kinds = {(False, False): FMU2Slave, (False, True): FMU2Model,
                 (True, False): FMU3Slave, (True, True): FMU3Model}
        self.fmu = kinds[(self.fmi3, model_exchange)](
            guid=self.md.guid, unzipDirectory=self.directory,
            modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        if not self.fmi3:
            self.fmu.setupExperiment(startTime=0.0)

    def set(self, values):
        for name, value in values.items():
            vr, kind = [self.vr[name]], self.types[name]
            if not self.fmi3:
                if kind in ("Integer", "Enumeration"):
                    self.fmu.setInteger(vr, [int(value)])
                else:
                    self.fmu.setReal(vr, [float(value)])
            elif kind == "Enumeration":
                self.fmu.setInt64(vr, [int(value)])
            elif kind == "Int32":
                self.fmu.setInt32(vr, [int(value)])
            else:
                self.fmu.setFloat64(vr, [float(value)])

    def reals(self, names):
        vrs = [self.vr[n] for n in names]
        return self.fmu.getFloat64(vrs) if self.fmi3 else self.fmu.getReal(vrs)

    def initialize(self, parameters=None):
        self.set(parameters or {})
        if self.fmi3:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def discrete_update(self):
        """FMPy's tuple (needed, terminate, nominals changed, values changed, next time defined,
        next time) of fmi2NewDiscreteStates / fmi3UpdateDiscreteStates."""
        return self.fmu.updateDiscreteStates() if self.fmi3 else self.fmu.newDiscreteStates()

    def derivatives(self):
        return self.fmu.getContinuousStateDerivatives if self.fmi3 else self.fmu.getDerivatives

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.directory, ignore_errors=True)


def event_iteration(fmu):
    """The discrete update until no further one is needed; returns FMPy's tuple (needed,
    terminate, nominals changed, values changed, next time defined, next time)."""
    while True:
        info = fmu.discrete_update()
        if not info[0]:
            return info


def connect(controller, plant):
    angles = plant.reals([f"joint[{i}].angle" for i in AXES])
    controller.set({f"joint[{i}].angle": a for i, a in zip(AXES, angles)})


def drive(controller, plant):
    commands = controller.reals([f"valve[{i}].u" for i in AXES])
    plant.set({f"valve[{i}].u": u for i, u in zip(AXES, commands)})


def trial_rmse(controller):
    return controller.reals([f"rmse[{i}]" for i in AXES])


def run_loop(plant_fmu, controller_fmu, trials, model_exchange, rtol=1e-7):
    """The closed loop for `trials` trials; the RMSE of each trial as published by the controller
    at the first sample of the next trial (rows: trials, columns: axes, rad)."""
    plant = Fmu(plant_fmu, "plant", model_exchange)
    controller = Fmu(controller_fmu, "controller", model_exchange)
    plant.initialize()
    controller.initialize(CONTROLLER_PARAMETERS)
    per_trial = round(TRIAL_S / PERIOD)
    solver = None
    if model_exchange:
        event_iteration(plant)
        plant.fmu.enterContinuousTimeMode()
        md = plant.md
        solver = CVodeSolver(nx=md.numberOfContinuousStates, nz=md.numberOfEventIndicators,
                             get_x=plant.fmu.getContinuousStates, set_x=plant.fmu.setContinuousStates,
                             get_dx=plant.derivatives(), get_z=plant.fmu.getEventIndicators,
                             get_nominals=plant.fmu.getNominalsOfContinuousStates,
                             set_time=plant.fmu.setTime, input=NoInput(), startTime=0.0,
                             maxStep=PERIOD, relativeTolerance=rtol)
    rmse = []
    for k in range(trials * per_trial + 1):
        t = k * PERIOD
        connect(controller, plant)
        if model_exchange:
            # A time event of both FMUs: the controller samples, then the plant takes the commands.
            controller.fmu.setTime(t)
            if k > 0:
                controller.fmu.enterEventMode()
            event_iteration(controller)
            drive(controller, plant)
            plant.fmu.enterEventMode()
            event_iteration(plant)
            plant.fmu.enterContinuousTimeMode()
            controller.fmu.enterContinuousTimeMode()
        else:
            controller.fmu.doStep(t, PERIOD)
            drive(controller, plant)
        if k > 0 and k % per_trial == 0:
            rmse.append(trial_rmse(controller))
        if k == trials * per_trial:
            break
        if model_exchange:
            integrate(plant, solver, t, t + PERIOD)
        else:
            plant.fmu.doStep(t, PERIOD)
    plant.close()
    controller.close()
    return np.array(rmse)


class NoInput:
    """The plant's inputs are set by the master at the events; nothing to apply in between."""

    def apply(self, t):
        pass


def integrate(plant, solver, t, t_next):
    """CVode from t to t_next, with the plant's state events on the way."""
    solver.reset(t)
    while t < t_next:
        state_event, _, t = solver.step(t, t_next)
        plant.fmu.setTime(t)
        plant.fmu.completedIntegratorStep()
        if state_event:
            plant.fmu.enterEventMode()
            event_iteration(plant)
            plant.fmu.enterContinuousTimeMode()
            solver.reset(t)


def test_ilc_learns_in_model_exchange_as_in_co_simulation(plant_fmu, controller_fmu):
    trials = 3
    cs = run_loop(plant_fmu, controller_fmu, trials, model_exchange=False)
    me = run_loop(plant_fmu, controller_fmu, trials, model_exchange=True)
    assert cs.shape == me.shape == (trials, 4)
    assert np.all(cs > 0)
    relative = np.abs(me - cs) / cs
    assert relative.max() <= 0.05, f"RMSE ME vs CS per trial and axis:\n{me}\n{cs}\n{relative}"
    # ILC learns: the second trial is better than the first on every axis, in both.
    assert np.all(me[1] < me[0]) and np.all(cs[1] < cs[0])


def test_the_fmi3_fmus_close_the_loop_in_model_exchange_as_the_fmi2_ones(plant_fmu, controller_fmu):
    """FMI 3.0 Model Exchange (dist/fmi3/): plant and controller in one FMPy integration; each
    trial's RMSE equals the FMI 2.0 Model Exchange run's bit for bit and is within 5 % of FMI 3.0
    Co-Simulation."""
    import pathlib

    fmi3 = {p: str(pathlib.Path(p).parent / "fmi3" / pathlib.Path(p).name)
            for p in (plant_fmu, controller_fmu)}
    trials = 2
    me2 = run_loop(plant_fmu, controller_fmu, trials, model_exchange=True)
    me3 = run_loop(fmi3[plant_fmu], fmi3[controller_fmu], trials, model_exchange=True)
    cs3 = run_loop(fmi3[plant_fmu], fmi3[controller_fmu], trials, model_exchange=False)
    assert me3.shape == (trials, 4) and np.all(me3 > 0)
    assert np.array_equal(me3, me2), f"FMI 3.0 vs 2.0 Model Exchange RMSE:\n{me3}\n{me2}"
    assert (np.abs(me3 - cs3) / cs3).max() <= 0.05
    assert np.all(me3[1] < me3[0])


if __name__ == "__main__":
    import pathlib
    import time

    dist = pathlib.Path(__file__).resolve().parents[2] / "dist"
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    plant, ctrl = str(dist / "pam_arm_plant.fmu"), str(dist / "pam_arm_controller.fmu")
    t0 = time.perf_counter()
    cs = run_loop(plant, ctrl, n, model_exchange=False)
    t1 = time.perf_counter()
    me = run_loop(plant, ctrl, n, model_exchange=True)
    t2 = time.perf_counter()
    print(f"CS {t1 - t0:.1f} s, ME {t2 - t1:.1f} s (wall)")
    print(" trial   axis  rmse CS (deg)  rmse ME (deg)  ME/CS - 1")
    for k in range(n):
        for i in range(4):
            c, m = np.degrees(cs[k, i]), np.degrees(me[k, i])
            print(f"{k + 1:6d} {i + 1:6d} {c:14.5f} {m:14.5f} {m / c - 1:+10.2e}")
