// Small file helpers shared by the tests.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace rubsim::test {

/// The whole content of a file ("" if it cannot be read).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace rubsim::test
