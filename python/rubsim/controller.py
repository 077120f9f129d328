"""Python controllers: the base class of a sampled controller written in Python.

A controller is any object with a method sample(t, measurements) -> outputs; deriving from
rubsim.Controller is optional. ModelBuilder.add_controller(controller, period, sensors, outputs,
delay=False) registers it: the engine calls sample every `period` seconds (from t0) with the
measurements of its sensors in the given order (a new float64 array, after the sensor models:
latency, noise, quantisation) and holds the returned outputs (a sequence of len(outputs)
floats) on the output signals until the next sample (zero-order hold); delay=True applies them
one period later. reset() (if present) is called for every new rubsim.Data (a fresh run), and
validate(ny, nu, period) (if present) when the model is built (raise to refuse it).
"""


class Controller:
    """Base of a Python controller: override sample(); reset() and validate() are optional."""

    #: name in the model (Model.controllers); default: the class name
    name = None

    def reset(self):
        """Called when a Data is made for the model: clear the controller's state."""

    def validate(self, ny, nu, period):
        """Called by ModelBuilder.build() with the numbers of inputs, outputs and the period."""

    def sample(self, t, measurements):
        """One sample at time t [s]: measurements (ny,) -> outputs (nu values)."""
        raise NotImplementedError("%s.sample(t, measurements) is not written"
                                  % type(self).__name__)
