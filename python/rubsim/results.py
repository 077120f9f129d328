"""Result files (docs/hdf5-layout.md) read back as numpy arrays by element and column name.

    res = rubsim.Results("run.h5")
    rub = res["links/rub"]                   # one element's table (scripts/plot.py Series)
    t, la_N = rub.t, rub["la_N"]             # columns by label: "la_N" finds
                                             # "la_N (average force over the output interval) [N]"
    rub.unit("la_N")                         # "N"
    res.elements()                           # every group with a `data` table
    res.model_text                           # the scenario stored in the file

A column is named by its full label, or by the label's first word (its symbol) followed by a
space or a bracket, as scripts/plot.py finds columns; a missing element or column raises
ResultsError naming the file, the group and the labels there are. The tables are read with
scripts/plot.py's reader (SWMR files of a running or killed run included).
"""
from . import _scripts

_plot = _scripts.load("plot")

#: raised for a missing file, element or column (scripts/plot.py PlotError)
ResultsError = _plot.PlotError


class Element:
    """One element's `data` table: rows of (time, columns...) and the column labels."""

    def __init__(self, series):
        self._s = series

    @property
    def name(self):
        """The element's group, e.g. "links/rub"."""
        return self._s.group

    @property
    def labels(self):
        """Column labels, the first "time"."""
        return list(self._s.labels)

    @property
    def data(self):
        """The table (rows, columns), float64."""
        return self._s.data

    @property
    def t(self):
        """Column 0, the time of each row [s]."""
        return self._s.t

    @property
    def description(self):
        return self._s.description

    def index(self, name):
        """Column index of `name` (label or symbol)."""
        return self._s.find(name)

    def unit(self, name):
        """Unit of a column, the text in its label's brackets ("-" when none)."""
        return self._s.unit(self._s.find(name))

    def __getitem__(self, name):
        return self._s.col(name)

    def __contains__(self, name):
        return self._s.find(name, required=False) is not None

    def __repr__(self):
        return "<rubsim.Element %s: %d rows, %s>" % (self.name, len(self.t), ", ".join(self.labels))


class Results:
    """A rubsim result file, open for reading (a context manager)."""

    def __init__(self, path):
        self.path = str(path)
        self._file = _plot.open_h5(self.path)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        self._file.close()

    def __getitem__(self, element):
        return Element(_plot.Series(self._file, element))

    def __contains__(self, element):
        g = self._file.get(element.strip("/"))
        return g is not None and hasattr(g, "keys") and "data" in g

    def column(self, element, name):
        """One column of an element as a numpy array."""
        return self[element][name]

    def elements(self):
        """The groups holding a `data` table, in file order."""
        found = []

        def visit(name, obj):
            if name.endswith("/data") and not hasattr(obj, "keys"):
                found.append(name[: -len("/data")])

        self._file.visititems(visit)
        return found

    @property
    def attrs(self):
        """The root attributes (run options, version, commit, the stored scenario)."""
        return {k: _plot.text(v) if isinstance(v, bytes) else v
                for k, v in self._file.attrs.items()}

    @property
    def model_text(self):
        """The scenario text stored in the file ("" if none)."""
        return _plot.text(self._file.attrs.get("rubsim model", ""))
