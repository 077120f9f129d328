"""The result tools are the scripts of scripts/, loaded once as modules of the package."""
import os
import subprocess
import sys

import rubsim
from conftest import SOURCE_DIR, example


def test_tool_modules_are_the_scripts():
    import rubsim.campbell
    import rubsim.compare
    import rubsim.plot
    import rubsim.regime_map
    scripts = os.path.join(SOURCE_DIR, "scripts")
    assert os.path.samefile(sys.modules["plot"].__file__, os.path.join(scripts, "plot.py"))
    # one implementation: the package, compare.py and the results reader share plot.py's code
    assert rubsim.plot.Series is sys.modules["plot"].Series
    assert rubsim.compare.PlotError is rubsim.plot.PlotError is rubsim.ResultsError
    assert rubsim.campbell.read_campbell is sys.modules["plot_campbell"].read_campbell
    assert callable(rubsim.regime_map.main)


def test_python_m_rubsim_plot(tmp_path):
    out = tmp_path / "ball.h5"
    rubsim.simulate(rubsim.scenario(example("bouncing_ball.yaml"), t_end=0.3), output=str(out))
    png = tmp_path / "solver.png"
    r = subprocess.run([sys.executable, "-m", "rubsim", "plot", str(out), "--what", "solver",
                        "-o", str(png)], capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    assert png.stat().st_size > 0
    r = subprocess.run([sys.executable, "-m", "rubsim", "plot", str(tmp_path / "none.h5"),
                        "--what", "force", "-o", str(png)], capture_output=True, text=True,
                       check=False)
    assert r.returncode == 1 and "none.h5: no such file" in r.stderr
