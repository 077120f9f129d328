"""rubsim.compare: the side-by-side comparison of two runs (scripts/compare.py; `rubsim compare`).

The functions of scripts/compare.py, loaded by rubsim._scripts (one implementation, not a copy):
every public name of the script is here, and main(argv) is its command line:

    python3 -m rubsim.compare --help
"""
import sys

from . import _scripts

_scripts.export(_scripts.load("compare"), globals())

if __name__ == "__main__":
    sys.exit(main())  # noqa: F821 (exported from the script)
