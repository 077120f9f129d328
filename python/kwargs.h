// Keyword construction of the bound plain structs: T(**kwargs) sets the named fields, so that
// rubsim.Sensor(name="x", kind=rubsim.SensorKind.POSITION, frame=3) reads like the C++ aggregate.
#pragma once

#include <pybind11/pybind11.h>

namespace rubsim::python {

/// A default T with the fields of `kwargs` set through the bound attributes (AttributeError for
/// a name T does not have, TypeError for a wrong type).
template <class T>
T from_kwargs(const pybind11::kwargs& kwargs) {
  T value{};
  pybind11::object o = pybind11::cast(&value, pybind11::return_value_policy::reference);
  for (auto item : kwargs) {
    const std::string key = pybind11::str(item.first);
    if (!pybind11::hasattr(o, key.c_str()))
      throw pybind11::attribute_error(std::string(pybind11::str(pybind11::type::of(o).attr(
                                          "__name__"))) + " has no field '" + key + "'");
    pybind11::setattr(o, item.first, item.second);
  }
  return value;
}

/// The keyword constructor of a bound struct.
template <class T>
auto kwargs_init() {
  return pybind11::init([](const pybind11::kwargs& kwargs) { return from_kwargs<T>(kwargs); });
}

}  // namespace rubsim::python
