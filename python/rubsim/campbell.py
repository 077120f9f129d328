"""rubsim.campbell: the Campbell diagram of a `rubsim modal` output (scripts/plot_campbell.py).

The functions of scripts/plot_campbell.py, loaded by rubsim._scripts (one implementation, not a copy):
every public name of the script is here, and main(argv) is its command line:

    python3 -m rubsim.campbell --help
"""
import sys

from . import _scripts

_scripts.export(_scripts.load("plot_campbell"), globals())

if __name__ == "__main__":
    sys.exit(main())  # noqa: F821 (exported from the script)
