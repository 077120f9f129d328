"""rubsim: non-smooth multibody simulation of rubbing rotors, from Python (docs/python.md).

    import rubsim
    model = rubsim.scenario("examples/rig12_500rpm_uncontrolled.yaml", t_end=0.2)
    result = rubsim.simulate(model, output="off.h5")
    la_N = rubsim.Results("off.h5")["links/rub"]["la_N"]

The names mirror the C++ API (docs/user-guide.md): ModelBuilder, RotorModelDefinition and its
parts, add_rotor_model, the rig presets (rig12, rig40, RigModelOptions, add_rig), Data, step,
simulate, read_scenario / parse_scenario, modal analysis; Python controllers (Controller);
result files (Results); the result tools as modules (rubsim.plot, rubsim.compare,
rubsim.campbell, rubsim.regime_map).
"""
import os

from . import errors
from ._rubsim import (  # noqa: F401 (the public C++ API)
    Bearing, CppController, Data, Disk, DriveParameters, FrictionKind, FrictionSlip,
    ModalResult, Model, ModelBuilder, Options, PidController, PidGains, RigData, RigModel,
    RigModelOptions, RigNodes, RingHandle, RingMount, RingSupport, Rotor, RotorDefinition,
    RotorElementOptions, RotorHandle, RotorModel, RotorModelDefinition, RotorReduction,
    RotorSensor, RotorUnbalance, RotatingLoad, RubContactLaw, RubLaw, RubPlane, RubRing,
    RunStats, RunSummary, Sensor, SensorKind, ShaftSection, SimulateResult,
    TimeFunction, TimeFunctionKind, __version__, add_rig, add_rotor_model, build_rotor, commit,
    constant_speed, disk_from_geometry, isotropic_bearing, parse_scenario, read_scenario,
    read_scenario_text, rig12, rig40, rpm, simulate, step)
from . import _rubsim
from .controller import Controller  # noqa: F401
from .errors import ControllerError, ModelError, ScenarioError, SolverError  # noqa: F401


def _is_path(source):
    if isinstance(source, os.PathLike):
        return True
    if not isinstance(source, str):
        raise TypeError("a scenario is a file path or YAML text (str), got %s"
                        % type(source).__name__)
    return "\n" not in source and (source.endswith((".yaml", ".yml")) or os.path.isfile(source))


def scenario(source, t_end=None, dt=None):
    """A Model from a scenario file (a path) or from YAML text (a str with a newline, or one
    that is neither a .yaml/.yml name nor an existing file). t_end [s] and dt [s] replace the
    file's options as `rubsim run --t-end --dt` do. Raises ScenarioError with file, line and
    column."""
    if _is_path(source):
        return read_scenario(os.fspath(source), t_end=t_end, dt=dt)
    return parse_scenario(source, "<text>", t_end=t_end, dt=dt)


def modal(source, speeds_rpm=None, modes=6):
    """Standing modes, Campbell diagram and critical speeds (ModalResult, numpy arrays) of a
    scenario's rotor (a path or YAML text, as scenario()) or of a RotorDefinition: the analysis
    of `rubsim modal` with its --speeds (a list of speeds [rpm]; default 0 .. 1.5 x the highest
    tracked standing frequency, 61 points) and --modes."""
    if isinstance(source, RotorDefinition):
        return _rubsim.modal_definition(source, speeds_rpm, modes)
    if _is_path(source):
        path = os.fspath(source)
        return _rubsim.modal_scenario(read_scenario_text(path), path, speeds_rpm, modes)
    return _rubsim.modal_scenario(source, "<text>", speeds_rpm, modes)


def __getattr__(name):
    """rubsim.Results / rubsim.ResultsError and the tool modules on first use (they import h5py
    and matplotlib)."""
    if name in ("Results", "Element", "ResultsError"):
        from . import results
        return getattr(results, name)
    if name in ("plot", "compare", "campbell", "regime_map", "results"):
        import importlib
        return importlib.import_module("." + name, __name__)
    raise AttributeError("module 'rubsim' has no attribute '%s'" % name)
