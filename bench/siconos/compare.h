// Figures the peer cross-check compares between two Trajectories (peer_cases.h): the impact
// sequence, the stop time, the steady contact force and the rub regime.
#pragma once

#include <vector>

#include "bench/siconos/peer_cases.h"
#include "rotor/rub_state.h"

namespace rubsim::peer {

/// Sample indices k (= step numbers) at which a contact episode starts: La_N(k) > threshold
/// after a sample with La_N <= threshold [N s].
std::vector<long> impact_steps(const Trajectory& tr, double threshold = 1e-12);

/// First sample k from which the speed |(vx, vy)| stays below v_tol [m/s] to the end; -1 if the
/// body never comes to rest.
long stop_step(const Trajectory& tr, double v_tol);

/// Mean of la_N = La_N / dt over the samples with t > t_from [N] (the samples must be recorded).
double mean_force(const Trajectory& tr, double t_from);

/// Largest |a_k - b_k| over the common samples.
double max_difference(const std::vector<double>& a, const std::vector<double>& b);

/// Rub-state classification (rotor/rub_state.h, RS1-RS10) of a Jeffcott trajectory: centre
/// (x, y), spin angle Omega t, contact where La_N > 0, la_N = La_N / dt, clearance delta.
rotor::RubClassification classify(const Trajectory& tr, const JeffcottCase& s);

}  // namespace rubsim::peer
