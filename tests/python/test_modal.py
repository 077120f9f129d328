"""rubsim.modal gives the numbers `rubsim modal` writes."""
import h5py
import numpy as np

import rubsim
from conftest import example, run_program
from rotor_models import definition


def test_modal_equals_the_command(tmp_path):
    out = tmp_path / "rig12_modal.h5"
    r = run_program("modal", example("rig12.yaml"), "-o", str(out), "--speeds", "0:6000:7",
                    "--modes", "4", "--quiet")
    assert r.returncode == 0, r.stderr
    m = rubsim.modal(example("rig12.yaml"), speeds_rpm=np.linspace(0.0, 6000.0, 7), modes=4)
    with h5py.File(out, "r") as f:
        standing = f["modal/standing/data"][()]
        campbell = f["modal/campbell/data"][()]
        critical = f["modal/critical/data"][()]
        labels = [x.decode() if isinstance(x, bytes) else x
                  for x in f["modal/campbell"].attrs["Track Label"]]
    assert np.array_equal(standing[:, 0], m.mode)
    assert np.array_equal(standing[:, 1], m.kind)
    assert np.array_equal(standing[:, 2], m.frequency)
    assert np.array_equal(standing[:, 3], m.omega)
    assert labels == m.track_labels
    assert np.array_equal(campbell[:, 0], m.speeds)
    assert np.array_equal(campbell[:, 1], m.speeds_rpm)
    n = len(m.track_labels)
    assert m.campbell_frequency.shape == (n, 7)
    for j in range(n):
        assert np.array_equal(campbell[:, 2 + 3 * j], m.campbell_frequency[j], equal_nan=True)
        assert np.array_equal(campbell[:, 3 + 3 * j], m.campbell_zeta[j], equal_nan=True)
        assert np.array_equal(campbell[:, 4 + 3 * j], m.campbell_whirl[j])
    assert len(m.critical_rpm) == len(critical)
    assert np.array_equal(critical[:, 1], m.critical_rpm)
    assert np.array_equal(critical[:, 3], m.critical_track)
    assert np.array_equal(critical[:, 4], m.critical_whirl)


def test_modal_of_a_definition_splits_forward_and_backward():
    m = rubsim.modal(definition().rotor, speeds_rpm=[0.0, 3000.0, 6000.0], modes=4)
    assert m.frequency.shape == m.kind.shape and np.all(np.diff(m.frequency[m.kind == 0]) >= 0)
    f = m.campbell_frequency
    # (A3, A4) gyroscopic split: a forward track rises and a backward track falls with speed
    fwd = [j for j, l in enumerate(m.track_labels) if l.endswith("F")]
    bwd = [j for j, l in enumerate(m.track_labels) if l.endswith("B")]
    assert fwd and bwd
    assert f[fwd[0], -1] > f[fwd[0], 0] and f[bwd[0], -1] < f[bwd[0], 0]


def test_modal_refuses_bad_settings():
    import pytest
    with pytest.raises(ValueError, match="modes"):
        rubsim.modal(example("rig12.yaml"), modes=0)
    with pytest.raises(TypeError):
        rubsim.modal(example("rig12.yaml"), speeds_rpm=[[0.0, 1.0]])
    with pytest.raises(rubsim.ScenarioError, match="rotor"):
        rubsim.modal(example("bouncing_ball.yaml"))
