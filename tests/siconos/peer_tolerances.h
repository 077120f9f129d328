// Tolerances of the Siconos peer cross-check (issue 6), each with how it was set and what was
// measured (Siconos 4.4.0 Debian package, rubsim at the tree of the check; docs/validation.md,
// "Peer cross-check: Siconos"). Kept beside the test, like the other per-folder tolerance headers.
#pragma once

namespace rubsim::tol {

/// Impact step of each resolved bounce, rubsim against Siconos [steps]: the issue's "within one
/// step". Measured 0 for e = 0.8 (all 6 impacts in 3 s) and at most 1 for e = 0.5 (the first 4).
constexpr long kPeerImpactSteps = 1;
/// A bounce counts as resolved when it lasts at least this many steps in rubsim's run [steps].
/// Shorter bounces are the start of the Zeno cascade (e = 0.5: 57 steps and less, apex below
/// 4 mm), where the engines' different activation tests (rubsim: free velocity, g_tol = 1e-8 m,
/// position correction (S9); Siconos: velocity at the step start, no projection) shift the impact
/// by up to 3 steps (measured).
constexpr long kPeerResolvedBounce = 100;
/// Stop step of the sliding block and of the block sticking on the incline, rubsim against
/// Siconos and against t_stop / dt [steps]: the "within one step". Measured 0 against
/// each other (816 and 717 for both) and 0.5 and 0.3 steps against the analytic stop time.
constexpr long kPeerStopSteps = 1;
/// Speed below which a block is at rest [m/s]: far above both solvers' 1e-8 tolerance and far
/// below the speed change of one step, mu g dt = 2.5e-3 m/s.
constexpr double kPeerRestSpeed = 1e-6;
/// Sliding block on the incline above tan(alpha) = mu: distance after 1 s, rubsim against
/// Siconos, relative. Measured 6.3e-6 (Siconos evaluates the constant forces as rubsim does;
/// the difference is Siconos' slightly later first activation of the corners); 1e-4.
constexpr double kPeerSlipDistance = 1e-4;
/// Steady contact force (mean la_N over the last revolutions), rubsim against Siconos, relative:
/// the 0.5 %. Measured 2.6e-4 (forward rub), 8.0e-5 (backward whirl), 2.6e-4 (40-element
/// shaft).
constexpr double kPeerForce = 5e-3;

}  // namespace rubsim::tol
