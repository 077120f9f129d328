"""The exceptions of rubsim (raised by the C++ engine through rubsim._rubsim).

ScenarioError   a scenario that cannot be read or built; `file`, `line`, `column` (1-based, None
                where the message has none) parsed from the message "file:line:column: ..."
ModelError      a model that does not validate (ModelBuilder.build), naming the element
SolverError     the contact solver failed under the `stop` policy
ControllerError a Python controller or callback raised (the message holds its traceback) or
                returned outputs of the wrong number or a non-finite value; the run stops, the
                result file keeps the rows written before
"""
import re

_POSITION = re.compile(r"^(.+?):(\d+):(\d+): ")
_FILE = re.compile(r"^([^\s:]+): ")


class ScenarioError(ValueError):
    """A scenario that cannot be read or built (docs/scenario-format.md, "Error messages")."""

    def __init__(self, message):
        super().__init__(message)
        self.file, self.line, self.column = None, None, None
        m = _POSITION.match(message)
        if m:
            self.file, self.line, self.column = m.group(1), int(m.group(2)), int(m.group(3))
        else:
            m = _FILE.match(message)
            if m:
                self.file = m.group(1)


class ModelError(ValueError):
    """A model that does not validate; the message names the element and the quantity."""


class SolverError(RuntimeError):
    """The contact solver failed (policy `stop`)."""


class ControllerError(RuntimeError):
    """A Python controller or callback failed during a run; the message holds the traceback."""
