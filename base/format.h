// Numbers in error messages: the stream's shortest form (0.3, 1e-05, 1e+300), so that every
// element's message writes a quantity the way the user wrote it, not std::to_string's 0.300000.
#pragma once

#include <sstream>
#include <string>

namespace rubsim {

inline std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace rubsim
