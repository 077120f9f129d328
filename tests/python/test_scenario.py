"""Scenarios from Python: the same datasets as `rubsim run`, errors with file:line:column."""
import os

import numpy as np
import pytest

import rubsim
from conftest import assert_same_datasets, example, run_program


@pytest.mark.parametrize("name, t_end", [("bouncing_ball.yaml", 0.5),
                                         ("disk_in_ring.yaml", 0.3),
                                         ("rig12_500rpm_uncontrolled.yaml", 0.03)])
def test_python_and_command_write_the_same_datasets(tmp_path, name, t_end):
    cmd = tmp_path / "cmd.h5"
    r = run_program("run", example(name), "-o", str(cmd), "--t-end", str(t_end), "--quiet")
    assert r.returncode == 0, r.stderr
    py = tmp_path / "py.h5"
    result = rubsim.simulate(rubsim.scenario(example(name), t_end=t_end), output=str(py))
    assert result.output == str(py)
    assert result.summary.steps > 0
    assert_same_datasets(cmd, py)


def test_rotor_rub_run_has_its_rub_state(tmp_path):
    # disk_in_ring has a rotor-ring contact: the rub-state analysis of `rubsim run` runs too
    out = tmp_path / "ring.h5"
    result = rubsim.simulate(rubsim.scenario(example("disk_in_ring.yaml"), t_end=0.3),
                             output=str(out))
    assert "rub state" in str(result)
    with rubsim.Results(out) as res:
        assert "observers/rub_state" in res
        assert res["observers/rotor_phase"].unit("la_N") == "N"


def test_text_and_file_give_the_same_model():
    path = example("pendulum.yaml")
    a = rubsim.scenario(path)
    with open(path) as f:
        b = rubsim.scenario(f.read())
    assert (a.nq, a.nu, a.n_rows, a.frames) == (b.nq, b.nu, b.n_rows, b.frames)
    da, db = rubsim.Data(a), rubsim.Data(b)
    for _ in range(50):
        rubsim.step(a, da)
        rubsim.step(b, db)
    assert np.array_equal(da.q, db.q)


def test_overrides_replace_the_options():
    m = rubsim.scenario(example("bouncing_ball.yaml"), t_end=0.25, dt=5e-5)
    assert m.options.t_end == 0.25 and m.options.dt == 5e-5


BAD = """options:
  dt: 1.0e-4
  t_end: 1.0
bodies:
  - name: ball
    type: planar
    mass: {mass}
    inertia: 0.004
"""


def test_bad_scenario_text_raises_with_line_and_column():
    # a value of the wrong type: placed at the value
    with pytest.raises(rubsim.ScenarioError) as e:
        rubsim.parse_scenario(BAD.format(mass="heavy"), "bad.yaml")
    assert (e.value.file, e.value.line, e.value.column) == ("bad.yaml", 7, 11), str(e.value)
    assert "mass [kg]: expected a number, got 'heavy'" in str(e.value)
    assert isinstance(e.value, ValueError)
    # a value the model refuses: placed at the body, naming it and the quantity
    with pytest.raises(rubsim.ScenarioError) as e:
        rubsim.parse_scenario(BAD.format(mass=-1.0), "bad.yaml")
    assert (e.value.line, e.value.column) == (5, 5), str(e.value)
    assert "planar body 'ball': mass must be > 0 kg, got -1 kg" in str(e.value)


def test_yaml_syntax_error_and_missing_file():
    with pytest.raises(rubsim.ScenarioError) as e:
        rubsim.scenario("options: {dt: [1,\n")
    assert e.value.line is not None
    with pytest.raises(rubsim.ScenarioError) as e:
        rubsim.read_scenario("/nonexistent/x.yaml")
    assert "/nonexistent/x.yaml" in str(e.value)


def test_wrong_argument_types():
    m = rubsim.scenario(example("bouncing_ball.yaml"))
    with pytest.raises(TypeError):
        rubsim.scenario(42)
    with pytest.raises(TypeError):
        rubsim.simulate("bouncing_ball.yaml")
    with pytest.raises(TypeError):
        rubsim.step(m, m)
    with pytest.raises(TypeError):
        rubsim.simulate(m, progress=3)
    with pytest.raises(TypeError):
        rubsim.Sensor(frame="ball")
    with pytest.raises(AttributeError):
        rubsim.Sensor(fram=1)
    other = rubsim.scenario(example("pendulum.yaml"))
    with pytest.raises(ValueError, match="another model"):
        rubsim.step(m, rubsim.Data(other))


def test_model_error_names_the_element():
    from rotor_models import T_C, definition
    b = rubsim.ModelBuilder()
    rotor = rubsim.add_rotor_model(b, definition())
    b.add_controller(rubsim.PidController("pid", rubsim.PidGains(K_P=1.0, T_c=T_C)), T_C,
                     rotor.sensors, [b.add_signal("F")])
    with pytest.raises(rubsim.ModelError,
                       match="PID controller 'pid': needs one output per measurement"):
        b.build()


def test_results_by_element_and_column(tmp_path):
    out = tmp_path / "ball.h5"
    rubsim.simulate(rubsim.scenario(example("bouncing_ball.yaml"), t_end=0.5), output=str(out))
    res = rubsim.Results(out)
    link = [e for e in res.elements() if e.startswith("links/")][0]
    g = res[link]
    assert g.labels[0] == "time"
    assert g.unit("la_N") == "N" and g.unit("La_N") == "N s"
    assert np.allclose(g.t[1:] - g.t[:-1], 1e-3)
    assert g["la_N"].shape == g.t.shape
    with pytest.raises(rubsim.ResultsError, match="no column 'nonsense'"):
        g["nonsense"]
    with pytest.raises(rubsim.ResultsError, match="no group"):
        res["links/none"]
    assert "bodies" in res.model_text
    res.close()
    assert os.path.exists(out)
