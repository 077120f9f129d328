"""Shared fixtures of the Python tests (run by CTest with PYTHONPATH=build/python)."""
import os
import subprocess

import h5py
import numpy as np
import pytest

import rubsim
from rubsim import _paths

SOURCE_DIR = os.environ.get("RUBSIM_SOURCE_DIR",
                            os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
EXAMPLES = os.path.join(SOURCE_DIR, "examples")
PROGRAM = os.environ.get("RUBSIM_PROGRAM", _paths.PROGRAM)


def example(name):
    return os.path.join(EXAMPLES, name)


def run_program(*args, cwd=None):
    """`rubsim ARGS` (the command built beside the module); its CompletedProcess."""
    return subprocess.run([PROGRAM, *args], cwd=cwd, capture_output=True, text=True, check=False)


def datasets(path):
    """{name: (array, column labels)} of every dataset of an HDF5 file."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                labels = [x.decode() if isinstance(x, bytes) else str(x)
                          for x in obj.attrs.get("Column Label", [])]
                out[name] = (np.asarray(obj[()]), labels)
        f.visititems(visit)
    return out


def assert_same_datasets(a, b):
    da, db = datasets(a), datasets(b)
    assert sorted(da) == sorted(db), "datasets differ: %s vs %s" % (sorted(da), sorted(db))
    for name in da:
        (xa, la), (xb, lb) = da[name], db[name]
        assert la == lb, name
        assert xa.shape == xb.shape, name
        if xa.dtype.kind == "f":
            assert np.array_equal(xa, xb, equal_nan=True), "%s differs" % name
        else:
            assert np.array_equal(xa, xb), "%s differs" % name


@pytest.fixture
def ball():
    return rubsim.scenario(example("bouncing_ball.yaml"), t_end=0.5)
