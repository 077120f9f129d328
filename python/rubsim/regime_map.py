"""rubsim.regime_map: regime maps of a sweep summary (scripts/plot_regime_map.py, docs/sweeps.md).

The functions of scripts/plot_regime_map.py, loaded by rubsim._scripts (one implementation, not a copy):
every public name of the script is here, and main(argv) is its command line:

    python3 -m rubsim.regime_map --help
"""
import sys

from . import _scripts

_scripts.export(_scripts.load("plot_regime_map"), globals())

if __name__ == "__main__":
    sys.exit(main())  # noqa: F821 (exported from the script)
