// Tolerances of the controller tests, each with how it was calibrated (the controller's share
// of tests/support/tolerances.h, kept beside its tests).
#pragma once

namespace rubsim::tol {

/// Closed-loop poles of the sampled FL loop on test::asymmetric_bearing_model, log(z) / T_c,
/// against s = -270 +- 50j [1/s], T_c = 2e-4 s. The design (C11) is exact on the double integrator
/// it assumes (checked to 1e-6 1/s); the plant's D and C, cancelled only at the sample instants,
/// move the poles by up to 6.4 1/s measured (-270.5 +- 43.6j, -269.9 +- 48.2j: the imaginary part
/// is sensitive, d b = -k1 d k1 / (4 b), near critical damping). 10 1/s (3.6 % of |s|); the
/// continuous design (C10) misses by 67 1/s (real poles -226 and -375).
constexpr double kSampledPoles = 10.0;
/// The engine's sampled loop (linear body, trapezoidal rule, dt = T_c / 10) against the exact
/// discrete recursion, relative to the initial offset: measured 2.9e-7 over 150 samples; 3e-6.
constexpr double kEngineRecursion = 3e-6;
/// "Nearly equal error on both actuators" of feedback linearisation [T Fig. 2.17] (a figure, no
/// number), as |rms_60 / rms_61 - 1|: a regression bound around the measured ratios 0.906 (test
/// bearing), 0.882 (the rig's linkage) and 1.074 (rig, (C8a), 50 N disturbance); 0.15, well
/// apart from the PID's ratio of 7.0 that [T Fig. 2.13] calls unequal.
constexpr double kEqualOnBothActuators = 0.15;

}  // namespace rubsim::tol
