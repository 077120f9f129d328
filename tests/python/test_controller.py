"""Python controllers: sampled by the engine at their period with its zero-order hold; a PD in
Python equals the same law in C++; errors stop the run with the traceback, the file stays
valid."""
import h5py
import numpy as np
import pytest

import rubsim
from rotor_models import T_C, model

K_P, K_D = 2e4, 40.0


class PD(rubsim.Controller):
    """(PC1) with K_I = 0 in Python: u = K_P e + K_D (e - e_prev) / T_c, e = -y."""
    name = "pd"

    def __init__(self, K_P, K_D, T_c):
        self.K_P, self.K_D, self.T_c = K_P, K_D, T_c
        self.e_prev = None
        self.samples = []

    def reset(self):
        self.e_prev = None
        self.samples = []

    def sample(self, t, y):
        e = 0.0 - y
        d = np.zeros_like(e) if self.e_prev is None else (e - self.e_prev) / self.T_c
        self.e_prev = e
        self.samples.append(t)
        return self.K_P * e + self.K_D * d


def trajectory(m, steps):
    d = rubsim.Data(m)
    out = np.empty((steps, m.nq))
    for k in range(steps):
        rubsim.step(m, d)
        out[k] = d.q
    return out, d


def test_python_pd_equals_the_cpp_pid_controller():
    cpp = model(rubsim.PidController("pd", rubsim.PidGains(K_P=K_P, K_D=K_D, T_c=T_C)))
    pd = PD(K_P, K_D, T_C)
    py = model(pd)
    free = model(None)
    q_cpp, d_cpp = trajectory(cpp, 500)
    q_py, d_py = trajectory(py, 500)
    q_free, _ = trajectory(free, 500)
    assert np.abs(q_cpp - q_free).max() > 1e-7  # the controller acts
    assert np.abs(q_py - q_cpp).max() <= 1e-12 * np.abs(q_cpp).max(), \
        np.abs(q_py - q_cpp).max()
    assert np.array_equal(d_py.signals, d_cpp.signals)
    # sampled at t0 and every T_c: 500 steps of 1e-4 s reach 0.05 s, samples at 0, 2e-4, ...,
    # 0.05 s (the last one at the end of step 500)
    assert len(pd.samples) == 251
    assert np.allclose(np.diff(pd.samples), T_C)


def test_zero_order_hold_and_delay():
    class Ramp(rubsim.Controller):
        def __init__(self):
            self.k = 0

        def reset(self):
            self.k = 0

        def sample(self, t, y):
            self.k += 1
            return [float(self.k), -float(self.k)]

    held = {}
    for delay in (False, True):
        m = model(Ramp(), delay=delay)
        d = rubsim.Data(m)
        held[delay] = []
        for _ in range(12):
            rubsim.step(m, d)
            held[delay].append(d.signals[0])
    h = held[False]
    # zero-order hold: sample k's output (k) is held for T_c = 2 dt, i.e. two steps
    assert all(h[i] == h[i + 1] for i in range(1, 11, 2)) or \
        all(h[i] == h[i + 1] for i in range(0, 11, 2)), h
    assert sorted(set(h)) == list(range(int(min(h)), int(max(h)) + 1)) and max(h) >= 6
    # the delay: sample k's output reaches the signal at sample k + 1
    assert held[True] == [max(x - 1, 0) for x in h], held


class Failing(rubsim.Controller):
    def sample(self, t, y):
        if t >= 0.01:
            return self.broken(t)
        return [0.0, 0.0]

    def broken(self, t):
        return [1.0 / 0.0, 0.0]


def test_a_controller_that_raises_stops_the_run_with_its_traceback(tmp_path):
    out = tmp_path / "failed.h5"
    with pytest.raises(rubsim.ControllerError) as e:
        rubsim.simulate(model(Failing(), t_end=0.05), output=str(out))
    msg = str(e.value)
    assert "controller 'Failing'" in msg and "t = 0.01" in msg
    assert "Traceback" in msg and "ZeroDivisionError" in msg and "in broken" in msg
    assert "test_controller.py" in msg
    with h5py.File(out, "r") as f:          # the file stays valid, with the rows before
        t = f["objects/rotor/data"][:, 0]
        assert 0 < len(t) and t[-1] <= 0.01
    assert rubsim.Results(out)["objects/rotor"].t[-1] == t[-1]


def test_wrong_outputs_are_refused():
    class Three(rubsim.Controller):
        def sample(self, t, y):
            return [0.0, 0.0, 0.0]

    class Text(rubsim.Controller):
        def sample(self, t, y):
            return "no"

    class Nan(rubsim.Controller):
        def sample(self, t, y):
            return [float("nan"), 0.0]

    with pytest.raises(rubsim.ControllerError, match="returned 3 values, expected 2"):
        rubsim.simulate(model(Three(), t_end=1e-3))
    with pytest.raises(rubsim.ControllerError, match="Text"):
        rubsim.simulate(model(Text(), t_end=1e-3))
    with pytest.raises(rubsim.ControllerError, match="not finite"):
        rubsim.simulate(model(Nan(), t_end=1e-3))
    with pytest.raises(TypeError, match="sample"):
        model(object())


def test_validate_can_refuse_the_model():
    class Picky(rubsim.Controller):
        def validate(self, ny, nu, period):
            if period != 1e-3:
                raise ValueError("needs T_c = 1 ms, got %g s" % period)

    with pytest.raises(rubsim.ModelError, match="Picky.*needs T_c = 1 ms"):
        model(Picky())
