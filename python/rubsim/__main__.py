"""python3 -m rubsim plot|compare|campbell|regime-map ARGS: the result tools (as `rubsim plot`
and `rubsim compare`)."""
import sys

TOOLS = {"plot": "plot", "compare": "compare", "campbell": "campbell", "regime-map": "regime_map"}


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] not in TOOLS:
        print("usage: python3 -m rubsim {%s} ARGS..." % ",".join(TOOLS), file=sys.stderr)
        return 1
    import importlib
    return importlib.import_module("rubsim." + TOOLS[argv[0]]).main(argv[1:])


if __name__ == "__main__":
    sys.exit(main())
