"""Loads the result tools of scripts/ (plot.py, compare.py, plot_campbell.py,
plot_regime_map.py) as modules: they stay the one implementation, rubsim.plot, rubsim.compare,
rubsim.campbell and rubsim.regime_map re-export them. They import each other by their plain
names, so their folder (the source tree's scripts/ in a build tree, share/rubsim/scripts when
installed; rubsim._paths) goes on sys.path."""
import importlib
import os
import sys

from . import _paths


def load(name):
    """The module scripts/<name>.py."""
    folder = os.environ.get("RUBSIM_SCRIPTS_DIR") or _paths.SCRIPTS_DIR
    path = os.path.join(folder, name + ".py")
    if not os.path.isfile(path):
        raise ImportError("rubsim: %s not found (RUBSIM_SCRIPTS_DIR or the installed "
                          "share/rubsim/scripts)" % path)
    loaded = sys.modules.get(name)
    if loaded is not None:
        if os.path.abspath(getattr(loaded, "__file__", "") or "") != os.path.abspath(path):
            raise ImportError("rubsim: a module '%s' from %s is imported already, not %s"
                              % (name, getattr(loaded, "__file__", "?"), path))
        return loaded
    if folder not in sys.path:
        sys.path.insert(0, folder)
    return importlib.import_module(name)


def export(module, namespace):
    """Copies the public names of `module` into `namespace` (a module's globals())."""
    for key, value in vars(module).items():
        if not key.startswith("__"):
            namespace.setdefault(key, value)
