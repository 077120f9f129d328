// Scenario files: a YAML description of a model and its options, read into a Model through
// ModelBuilder (design section 2: "built by a builder or by the scenario reader").
//
// The format, every key with its type, unit and default, and the error-message conventions are in
// docs/scenario-format.md; examples/ holds one small scenario per feature.
//
// Reading order (it fixes the frame indices of the model):
//   1. options (then the command-line overrides, then the options are validated)
//   2. bodies, each with its own frame of the same name at its centre of mass
//   3. the frame `ground` (world origin, world orientation), always present
//   4. frames, springs, loads, joints, contacts, in file order
// Every error is one line, "<file>:<line>:<column>: <section>[<i>] '<name>': <key> [<unit>]:
// <what>", with the position (1-based) of the offending key or value as yaml-cpp marks it.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "engine/model.h"

namespace rubsim {

/// Thrown for a scenario that cannot be read or built. what() is a single line that names the file
/// and, where known, the line and column, the element and the key with its unit.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Option values that replace those of the file (the `rubsim run` flags), applied before the
/// options are validated, so that e.g. a --dt that does not divide the output interval is refused.
struct ScenarioOverrides {
  std::optional<double> t_end;  ///< end time [s]
  std::optional<double> dt;     ///< step [s]
};

/// Reads and builds the scenario file `path`. The file's text is stored as the model description
/// (it lands in the HDF5 root attribute `rubsim model`). Throws ScenarioError for a missing or
/// unreadable file, a YAML syntax error, a schema error (unknown, missing or repeated key, wrong
/// type, unknown frame or choice) and for every ModelError of ModelBuilder::build (prefixed with
/// the file and the element's position).
Model read_scenario(const std::string& path, const ScenarioOverrides& overrides = {});

/// As read_scenario, from the text of a scenario; `source` names it in messages (a file name).
Model parse_scenario(const std::string& text, const std::string& source,
                     const ScenarioOverrides& overrides = {});

/// The default output file of a scenario: its file name with the extension replaced by `.h5`,
/// in the current directory ("examples/bouncing_ball.yaml" -> "bouncing_ball.h5").
std::string default_output_path(const std::string& scenario_path);

}  // namespace rubsim
