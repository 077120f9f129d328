// Small ContactProblems for the solver tests: block layouts of every kind, random SPD Delassus
// matrices and problems with a manufactured solution (prox and Newton tests share them).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <random>
#include <utility>
#include <vector>

#include "contacts/contact_problem.h"

namespace rubsim::test {

inline ContactBlock make_block(BlockKind kind, int offset, int size, double mu = 0.0) {
  ContactBlock block;
  block.kind = kind;
  block.offset = offset;
  block.size = size;
  block.mu = mu;
  return block;
}

/// The problem {G, b, blocks}, validated.
inline ContactProblem make_problem(const Eigen::MatrixXd& G, const Eigen::VectorXd& b,
                                   std::vector<ContactBlock> blocks) {
  ContactProblem problem;
  problem.G = G.sparseView();
  problem.G.makeCompressed();
  problem.b = b;
  problem.blocks = std::move(blocks);
  validate(problem);
  return problem;
}

/// Random symmetric positive-definite m x m matrix: coupling A A^T / m + I (diagonally dominant
/// enough for Jacobi at small coupling).
inline Eigen::MatrixXd random_spd(std::mt19937& rng, int m, double coupling) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd A(m, m);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) A(i, j) = u(rng);
  }
  return coupling * A * A.transpose() / m + Eigen::MatrixXd::Identity(m, m);
}

/// Blocks of every kind: one bilateral pair, two unilateral rows, one planar and `spatial`
/// spatial friction contacts (mu 0.3..0.5); the row count into m_out.
inline std::vector<ContactBlock> mixed_blocks(int spatial, int* m_out) {
  std::vector<ContactBlock> blocks;
  int m = 0;
  blocks.push_back(make_block(BlockKind::kBilateral, m, 2));
  m += 2;
  blocks.push_back(make_block(BlockKind::kUnilateral, m, 1));
  m += 1;
  blocks.push_back(make_block(BlockKind::kUnilateral, m, 1));
  m += 1;
  blocks.push_back(make_block(BlockKind::kFriction2D, m, 2, 0.4));
  m += 2;
  for (int k = 0; k < spatial; ++k) {
    blocks.push_back(make_block(BlockKind::kFriction3D, m, 3, 0.3 + 0.1 * (k % 3)));
    m += 3;
  }
  *m_out = m;
  return blocks;
}

/// A mixed problem with a manufactured solution: per block a chosen state (joint, closed, open,
/// sticking, sliding) gives La* and y* that satisfy (P2)-(P4), then b = y* - G La*.
struct Manufactured {
  ContactProblem problem;
  Eigen::VectorXd La;
};

/// coupling scales the coupling between all rows; intra adds coupling inside each block only
/// (a contact whose normal and tangential motions are strongly linked).
inline Manufactured manufactured_problem(std::mt19937& rng, int spatial, double coupling,
                                         double intra = 0.0) {
  std::uniform_real_distribution<double> u(0.2, 1.0);
  int m = 0;
  std::vector<ContactBlock> blocks = mixed_blocks(spatial, &m);
  Eigen::VectorXd La = Eigen::VectorXd::Zero(m);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m);
  int state = 0;
  for (const ContactBlock& block : blocks) {
    const int o = block.offset;
    switch (block.kind) {
      case BlockKind::kBilateral:
        La.segment(o, block.size).setConstant(-0.7);
        break;
      case BlockKind::kUnilateral:
        if (state++ % 2 == 0) {
          La[o] = u(rng);  // closed
        } else {
          y[o] = u(rng);  // open
        }
        break;
      case BlockKind::kFriction2D:
        La[o] = u(rng);  // sliding to the left
        La[o + 1] = block.mu * La[o];
        y[o + 1] = -u(rng);
        break;
      case BlockKind::kFriction3D: {
        const int which = state++ % 3;
        if (which == 0) {  // sticking, strictly inside the disk
          La[o] = u(rng);
          La[o + 1] = 0.3 * block.mu * La[o];
          La[o + 2] = -0.4 * block.mu * La[o];
        } else if (which == 1) {  // sliding
          La[o] = u(rng);
          const Eigen::Vector2d d = Eigen::Vector2d(u(rng), -u(rng)).normalized();
          La.segment<2>(o + 1) = -block.mu * La[o] * d;
          y.segment<2>(o + 1) = u(rng) * d;
        } else {  // open, the tangential velocity is free
          y[o] = u(rng);
          y[o + 1] = u(rng);
          y[o + 2] = -u(rng);
        }
        break;
      }
    }
  }
  Eigen::MatrixXd G = random_spd(rng, m, coupling);
  if (intra != 0.0) {
    for (const ContactBlock& block : blocks)
      G.block(block.offset, block.offset, block.size, block.size) +=
          intra *
          (random_spd(rng, block.size, 1.0) - Eigen::MatrixXd::Identity(block.size, block.size));
  }
  return {make_problem(G, y - G * La, blocks), La};
}

}  // namespace rubsim::test
