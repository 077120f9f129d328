// (C4) the finite-element shaft of ShaftCase exported from rubsim's assembly, exactly as rubsim
// integrates it: the linear body's matrices with the spin terms folded in at the constant speed,
//   M x'' + C x' + K x = f,   C = D + Omega G,   K = K + Omega K_c     (Omega' = 0)
// and the local DOFs of the disk node the ring contact acts on.
#pragma once

#include <Eigen/Core>

#include "bench/siconos/peer_cases.h"

namespace rubsim::peer {

struct ShaftMatrices {
  Eigen::MatrixXd M, C, K;  ///< n x n, dense [kg], [N s/m], [N/m] (generalised units)
  Eigen::VectorXd f;        ///< constant generalised force of the linear body (0 here) [N]
  int ux = -1, uy = -1;     ///< local DOFs of the disk centre's translation
  int phi = -1;             ///< local DOF of the disk's torsion
  double push = 0.0;        ///< the push along +x on u_x [N], reached at t = push_ramp
};

/// Builds the rubsim shaft of `s` and returns what its linear body integrates. Throws
/// std::runtime_error if the model does not have the expected layout.
ShaftMatrices shaft_matrices(const ShaftCase& s);

}  // namespace rubsim::peer
