#!/usr/bin/python3
"""The Python tutorial (docs/python.md): build a rotor, run it, plot its orbit, control it with a
controller written in Python, run a small sweep. CTest runs it (example_python_tutorial):

    PYTHONPATH=build/python /usr/bin/python3 examples/python/tutorial.py [OUTPUT_DIR]

The code between the [doc:...] markers is the text of docs/python.md (scripts/doc_code.py).
"""
import os
import sys

# [doc:import]
import numpy as np

import rubsim
# [/doc]

out = sys.argv[1] if len(sys.argv) > 1 else "."
os.makedirs(out, exist_ok=True)


def path(name):
    return os.path.join(out, name)


# [doc:definition]
# A 20 mm steel shaft, 0.8 m long, 8 elements (nodes 0..8); three disks, the middle one with
# 50 um eccentricity; two damped bearings; 1400 rpm; a ring with 0.2 mm clearance around the
# disk at node 6; x and y position sensors at node 2.
def rotor_definition(clearance=0.2e-3):
    d = rubsim.RotorModelDefinition(name="rotor")
    d.rotor.sections = [rubsim.ShaftSection(length=0.8, outer_diameter=0.02, n_elements=8)]
    middle = rubsim.disk_from_geometry(4, 0.15, 0.02, 0.025, 7850.0)
    middle.eccentricity = 50e-6
    d.rotor.disks = [rubsim.disk_from_geometry(2, 0.10, 0.02, 0.02, 7850.0), middle,
                     rubsim.disk_from_geometry(6, 0.10, 0.02, 0.02, 7850.0)]
    drive_end = rubsim.isotropic_bearing(0, 2e7, 200.0)
    drive_end.k_phi, drive_end.d_phi = 5000.0, 2.0  # holds the torsion against the rub
    d.rotor.bearings = [drive_end, rubsim.isotropic_bearing(8, 2e7, 200.0)]
    d.speed = rubsim.constant_speed(rubsim.rpm(1400.0))
    d.unbalances = [rubsim.RotorUnbalance(name="blade loss", node=4, m_e=1e-3,
                                          shape=rubsim.TimeFunction(
                                              kind=rubsim.TimeFunctionKind.STEP, t0=0.05))]
    d.rings = [rubsim.RubRing(node=6, disk_radius=0.05, clearance=clearance,
                              law=rubsim.RubLaw(mu=0.1))]
    d.sensors = [rubsim.RotorSensor(node=2, sensor=rubsim.Sensor(
        name="node2 " + axis, kind=rubsim.SensorKind.POSITION, axis=i))
        for i, axis in enumerate("xy")]
    return d
# [/doc]


# [doc:controller]
class Damper(rubsim.Controller):
    """F = -d v per axis, v the backward difference of the measured position, |F| <= F_max."""

    def __init__(self, d, F_max, T_c):
        self.d, self.F_max, self.T_c = d, F_max, T_c
        self.reset()

    def reset(self):  # called for every new run (rubsim.Data)
        self.last = None

    def sample(self, t, y):  # y: the sensors' values (x, y) [m]; returns (F_x, F_y) [N]
        v = np.zeros(2) if self.last is None else (y - self.last) / self.T_c
        self.last = y
        return np.clip(-self.d * v, -self.F_max, self.F_max)
# [/doc]


# [doc:build]
def rotor_model(damper=None, clearance=0.2e-3, t_end=0.3):
    b = rubsim.ModelBuilder()
    b.options.dt = 1e-4
    b.options.t_end = t_end
    b.options.output_interval = 5e-4
    rotor = rubsim.add_rotor_model(b, rotor_definition(clearance))
    if damper is not None:  # two signals, the force on node 2 that applies them, the controller
        fx, fy = b.add_signal("damper F_x [N]"), b.add_signal("damper F_y [N]")
        b.add_signal_force("damper", rotor.node_frame(2), [fx, fy, -1])
        b.add_controller(damper, damper.T_c, rotor.sensors, [fx, fy])
    return b.build()
# [/doc]


# [doc:run]
model = rotor_model()
result = rubsim.simulate(model, output=path("rotor.h5"))
print(result)  # steps, solver figures, the rub state per revolution, the output file
with rubsim.Results(path("rotor.h5")) as res:
    rub = res["links/rub"]
    print("peak contact force %.1f N at t = %.3f s"
          % (rub["la_N"].max(), rub.t[np.argmax(rub["la_N"])]))
# [/doc]
assert result.summary.steps == 3000

# [doc:plot]
# The orbit of node 6 (columns 1 + 5 * 6 = 31, 32 of the rotor's q: u_x, u_y) in the ring.
rubsim.plot.main([path("rotor.h5"), "--what", "orbit,force", "--body", "rotor",
                  "--columns", "31,32", "--clearance", "2e-4", "-o", path("rotor.png")])
# [/doc]
assert os.path.getsize(path("rotor.png")) > 0

# [doc:step]
data = rubsim.Data(model)        # a fresh run; data.q, data.u, data.La are numpy views
node6 = model.find_frame("rotor/node6")
radius = []
while data.t < 0.1 - 1e-12:
    rubsim.step(model, data)
    radius.append(np.hypot(*data.frame_position(node6)[:2]))
print("max orbit radius at node 6 by 0.1 s: %.1f um" % (1e6 * max(radius)))
# [/doc]

# [doc:controlled]
damped = rubsim.simulate(rotor_model(Damper(500.0, 200.0, 2e-4)), output=path("damped.h5"))
print(damped)
# [/doc]

# [doc:sweep]
print("   d [N s/m]   peak la_N [N]   mean la_N [N]")
for d in (0.0, 200.0, 500.0, 1000.0):
    f = path("sweep_d%g.h5" % d)
    rubsim.simulate(rotor_model(Damper(d, 200.0, 2e-4)), output=f)
    la_N = rubsim.Results(f)["links/rub"]["la_N"]
    print("%12g %15.1f %15.2f" % (d, la_N.max(), la_N.mean()))
# [/doc]
