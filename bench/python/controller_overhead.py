#!/usr/bin/python3
"""The cost of a Python controller per sample (docs/benchmarks.md, "Python controllers"): the
12 mm rig of [T] (rubsim.add_rig(rig12), 500 rpm, ring, no excitation, dt = 1e-4 s) with a PD on
the magnetic-bearing disk at 5 kHz (T_c = 2e-4 s, two position sensors, a signal force), run
with simulate() without output, timed in process CPU time (time.process_time: the machine may
be shared, and the run is one thread), the law in C++ (PidController) and the same law in Python
(numpy arrays, and plain floats); beside it the controlled 12 mm rig scenario with its C++
cascade at 5 kHz (examples/rig12_500rpm_controlled.yaml) and the uncontrolled rig without a
controller. The cases run in turn, REPEATS rounds, and each case's figure is its fastest run
(the least disturbed by other processes); overhead per sample = (CPU time of the Python run - CPU
time of the C++ run) / samples.

    PYTHONPATH=build/python /usr/bin/python3 bench/python/controller_overhead.py [T_END] [REPEATS]
"""
import os
import statistics
import sys
import time

import numpy as np

import rubsim

T_C = 2e-4
K_P, K_D = 2e4, 40.0
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


class PdNumpy(rubsim.Controller):
    name = "pd"

    def reset(self):
        self.e_prev = None

    def sample(self, t, y):
        e = 0.0 - y
        d = np.zeros_like(e) if self.e_prev is None else (e - self.e_prev) / T_C
        self.e_prev = e
        return K_P * e + K_D * d


class PdFloats(rubsim.Controller):
    name = "pd"

    def reset(self):
        self.x = self.y = None

    def sample(self, t, m):
        x, y = -m[0], -m[1]
        dx = 0.0 if self.x is None else (x - self.x) / T_C
        dy = 0.0 if self.y is None else (y - self.y) / T_C
        self.x, self.y = x, y
        return (K_P * x + K_D * dx, K_P * y + K_D * dy)


def rig(controller, t_end):
    b = rubsim.ModelBuilder()
    o = rubsim.RigModelOptions(Omega=rubsim.constant_speed(rubsim.rpm(500.0)))
    o.options.t_end = t_end
    o.options.output_interval = 0.0
    r = rubsim.add_rig(b, rubsim.rig12(), o)
    if controller is not None:
        frame = r.node_frame(r.nodes.magnetic_bearing_disk)
        sensors = [b.add_sensor(rubsim.Sensor(name="mb " + a, kind=rubsim.SensorKind.POSITION,
                                              frame=frame, axis=i)) for i, a in enumerate("xy")]
        fx, fy = b.add_signal("pd F_x [N]"), b.add_signal("pd F_y [N]")
        b.add_signal_force("pd", frame, [fx, fy, -1])
        b.add_controller(controller, T_C, sensors, [fx, fy])
    return b.build()


def cpu_time(model):
    data = rubsim.Data(model)
    t0 = time.process_time()
    rubsim.simulate(model, data)
    return time.process_time() - t0


def main():
    t_end = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    samples = int(round(t_end / T_C)) + 1
    cases = [
        ("12 mm rig, no controller", lambda: rig(None, t_end)),
        ("12 mm rig + PD in C++ (PidController)", lambda: rig(
            rubsim.PidController("pd", rubsim.PidGains(K_P=K_P, K_D=K_D, T_c=T_C)), t_end)),
        ("12 mm rig + PD in Python (numpy)", lambda: rig(PdNumpy(), t_end)),
        ("12 mm rig + PD in Python (floats)", lambda: rig(PdFloats(), t_end)),
        ("controlled 12 mm rig, C++ cascade", lambda: rubsim.scenario(
            os.path.join(ROOT, "examples", "rig12_500rpm_controlled.yaml"), t_end=t_end)),
    ]
    models = {name: make() for name, make in cases}
    runs = {name: [] for name, _ in cases}
    for _ in range(repeats):
        for name, _ in cases:
            runs[name].append(cpu_time(models[name]))
    results = {name: min(t) for name, t in runs.items()}
    print("%-40s %10s %10s %8s %12s" % ("case", "CPU [s]", "median", "steps", "us per step"))
    for name, _ in cases:
        steps = int(round(t_end / models[name].options.dt))
        print("%-40s %10.3f %10.3f %8d %12.2f" % (name, results[name],
                                                   statistics.median(runs[name]), steps,
                                                   1e6 * results[name] / steps))
    cpp = results["12 mm rig + PD in C++ (PidController)"]
    for name in ("12 mm rig + PD in Python (numpy)", "12 mm rig + PD in Python (floats)"):
        print("%s: %.2f us per sample over the C++ PD (%d samples at 5 kHz)"
              % (name, 1e6 * (results[name] - cpp) / samples, samples))


if __name__ == "__main__":
    main()
