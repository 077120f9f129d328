#!/usr/bin/python3
"""CTest python_installed_package: `cmake --install BUILD --prefix PREFIX` into a scratch
prefix, then `import rubsim` from PREFIX/SITE (and nothing of the build tree): the module, the
result tools (share/rubsim/scripts) and the `rubsim` program (bin/) are found, a scenario runs.

    installed_package.py CMAKE BUILD_DIR PREFIX SITE SCENARIO
"""
import os
import shutil
import subprocess
import sys

CHECK = r"""
import os, sys, rubsim, rubsim._paths as p
prefix = os.path.realpath(sys.argv[1])
assert os.path.realpath(rubsim.__file__).startswith(prefix), rubsim.__file__
assert os.path.realpath(p.SCRIPTS_DIR) == os.path.join(prefix, "share", "rubsim", "scripts")
assert os.path.realpath(p.PROGRAM) == os.path.join(prefix, "bin", "rubsim")
import rubsim.plot
assert os.path.realpath(sys.modules["plot"].__file__).startswith(prefix)
r = rubsim.simulate(rubsim.scenario(sys.argv[2], t_end=0.05))
assert r.summary.steps > 0
print("installed package:", rubsim.__file__)
"""


def main():
    cmake, build, prefix, site, scenario = sys.argv[1:6]
    shutil.rmtree(prefix, ignore_errors=True)
    subprocess.run([cmake, "--install", build, "--prefix", prefix], check=True,
                   stdout=subprocess.DEVNULL)
    env = dict(os.environ, PYTHONPATH=os.path.join(prefix, site))
    env.pop("RUBSIM_SCRIPTS_DIR", None)
    return subprocess.run([sys.executable, "-c", CHECK, prefix, scenario], env=env,
                          cwd=prefix).returncode


if __name__ == "__main__":
    sys.exit(main())
