"""Issue 17, speed: 600 s of the plant with centred valves (5 V) in FMPy, Model Exchange with CVode
against Co-Simulation, the same FMU, output every 10 ms in both. Prints wall and CPU time of each
and the ratio ME / CS, for `--repeat` runs.

Run: .venv/bin/python fmu-plant/benches/fmpy_me_vs_cs.py dist/pam_arm_plant.fmu --repeat 3
(or dist/fmi3/pam_arm_plant.fmu: the FMI 3.0 plant, the same script)
"""
import argparse
import time

from fmpy import simulate_fmu


def timed(fmu, fmi_type, stop, rtol):
    extra = dict(solver="CVode", relative_tolerance=rtol) if fmi_type == "ModelExchange" else {}
    wall, cpu = time.perf_counter(), time.process_time()
    result = simulate_fmu(fmu, fmi_type=fmi_type, stop_time=stop, output_interval=0.01,
                          start_values={f"valve[{i}].u": 5.0 for i in range(1, 5)},
                          output=["joint[1].angle"], **extra)
    return time.perf_counter() - wall, time.process_time() - cpu, result["joint[1].angle"][-1]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("fmu")
    parser.add_argument("--stop", type=float, default=600.0)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--rtol", type=float, default=1e-6)
    args = parser.parse_args()
    for _ in range(args.repeat):
        cs = timed(args.fmu, "CoSimulation", args.stop, args.rtol)
        me = timed(args.fmu, "ModelExchange", args.stop, args.rtol)
        print(f"CS wall {cs[0]:6.2f} s cpu {cs[1]:6.2f} s | ME (CVode rtol {args.rtol:g}) wall {me[0]:6.2f} s "
              f"cpu {me[1]:6.2f} s | ratio wall {me[0] / cs[0]:5.2f} cpu {me[1] / cs[1]:5.2f} | "
              f"q1(end) CS {cs[2]:.9f} ME {me[2]:.9f}")


if __name__ == "__main__":
    main()
