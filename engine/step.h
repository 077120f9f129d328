// One time step and the run loop.
#pragma once

#include <functional>

#include "engine/data.h"
#include "engine/element.h"
#include "engine/model.h"

namespace rubsim {

/// Advances data by one step of model.options.dt (the pipeline of design section 3).
/// No heap allocation after the first step. Throws SolverError under the kStop policy.
void step(const Model& model, Data& data);

}  // namespace rubsim
