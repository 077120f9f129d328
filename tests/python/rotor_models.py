"""A small rotor built through the rotor-model definition, with two position sensors and a
signal force at node 2 for a controller (the rotor of examples/custom_rotor.cpp)."""
import rubsim

T_C = 2e-4  # 5 kHz


def definition():
    d = rubsim.RotorModelDefinition(name="rotor")
    d.rotor.sections = [rubsim.ShaftSection(length=0.8, outer_diameter=0.02, n_elements=8)]
    middle = rubsim.disk_from_geometry(4, 0.15, 0.02, 0.025, 7850.0)
    middle.eccentricity = 50e-6
    d.rotor.disks = [rubsim.disk_from_geometry(2, 0.10, 0.02, 0.02, 7850.0), middle,
                     rubsim.disk_from_geometry(6, 0.10, 0.02, 0.02, 7850.0)]
    drive_end = rubsim.isotropic_bearing(0, 2e7, 200.0)
    drive_end.k_phi, drive_end.d_phi = 5000.0, 2.0
    d.rotor.bearings = [drive_end, rubsim.isotropic_bearing(8, 2e7, 200.0)]
    d.speed = rubsim.constant_speed(rubsim.rpm(1400.0))
    d.rings = [rubsim.RubRing(node=6, disk_radius=0.05, clearance=0.2e-3,
                              law=rubsim.RubLaw(mu=0.1))]
    d.sensors = [rubsim.RotorSensor(node=2, sensor=rubsim.Sensor(
        name="node2 %s" % axis, kind=rubsim.SensorKind.POSITION, axis=i))
        for i, axis in enumerate("xy")]
    return d


def model(controller, t_end=0.05, delay=False, definition_=None):
    """The rotor with `controller` at 5 kHz on the node-2 force (None: no controller)."""
    b = rubsim.ModelBuilder()
    b.options.dt = 1e-4
    b.options.t_end = t_end
    b.options.output_interval = 5e-4
    rotor = rubsim.add_rotor_model(b, definition_ or definition())
    if controller is not None:
        fx, fy = b.add_signal("F_x [N]"), b.add_signal("F_y [N]")
        b.add_signal_force("damper", rotor.node_frame(2), [fx, fy, -1])
        b.add_controller(controller, T_C, rotor.sensors, [fx, fy], delay=delay)
    return b.build()
