"""rubsim.plot: the thesis-style figures of a result file (scripts/plot.py; `rubsim plot`).

The functions of scripts/plot.py, loaded by rubsim._scripts (one implementation, not a copy):
every public name of the script is here, and main(argv) is its command line:

    python3 -m rubsim.plot --help
"""
import sys

from . import _scripts

_scripts.export(_scripts.load("plot"), globals())

if __name__ == "__main__":
    sys.exit(main())  # noqa: F821 (exported from the script)
