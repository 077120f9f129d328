// Every test tolerance in one place, each with how it was calibrated.
#pragma once

namespace rubsim::tol {

// ---- contacts kernels (prox operators, solvers, fclib) ----------------------------------------
/// Round-off of one projection in double precision: a few ulps of values of order 1..100.
constexpr double kProx = 1e-12;

// ---- engine ------------------------------------------------------------------------------------

// ---- physics -----------------------------------------------------------------------------------

// ---- rotor -------------------------------------------------------------------------------------

}  // namespace rubsim::tol
