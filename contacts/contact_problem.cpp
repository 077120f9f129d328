// Layout and data checks of a ContactProblem (contact_problem.h).
#include "contacts/contact_problem.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rubsim {

namespace {

/// Most rows one bilateral block may hold (a full spatial joint).
constexpr int kMaxBilateralRows = 6;

[[noreturn]] void fail_block(int index, const ContactBlock& block, const std::string& what) {
  throw std::invalid_argument("ContactProblem block " + std::to_string(index) + " (" +
                              to_string(block.kind) + ", rows " + std::to_string(block.offset) +
                              ".." + std::to_string(block.offset + block.size - 1) + "): " + what);
}

}  // namespace

int block_rows(BlockKind kind) {
  switch (kind) {
    case BlockKind::kBilateral:
      return 0;
    case BlockKind::kUnilateral:
      return 1;
    case BlockKind::kFriction2D:
      return 2;
    case BlockKind::kFriction3D:
      return 3;
  }
  return 0;
}

const char* to_string(BlockKind kind) {
  switch (kind) {
    case BlockKind::kBilateral:
      return "bilateral";
    case BlockKind::kUnilateral:
      return "unilateral";
    case BlockKind::kFriction2D:
      return "friction2d";
    case BlockKind::kFriction3D:
      return "friction3d";
  }
  return "unknown";
}

void validate_layout(const ContactProblem& problem) {
  const int m = problem.rows();
  if (problem.G.rows() != m || problem.G.cols() != m) {
    throw std::invalid_argument("ContactProblem: G must be " + std::to_string(m) + " x " +
                                std::to_string(m) + " to match b, got " +
                                std::to_string(problem.G.rows()) + " x " +
                                std::to_string(problem.G.cols()));
  }
  int next_row = 0;
  for (int i = 0; i < static_cast<int>(problem.blocks.size()); ++i) {
    const ContactBlock& block = problem.blocks[i];
    if (block.offset != next_row) {
      fail_block(i, block,
                 "offset must be " + std::to_string(next_row) +
                     " (blocks are contiguous from row 0), got " + std::to_string(block.offset));
    }
    if (block.kind == BlockKind::kBilateral) {
      if (block.size < 1 || block.size > kMaxBilateralRows) {
        fail_block(i, block, "bilateral size must be in 1..6, got " + std::to_string(block.size));
      }
    } else if (block.size != block_rows(block.kind)) {
      fail_block(i, block,
                 "size must be " + std::to_string(block_rows(block.kind)) + ", got " +
                     std::to_string(block.size));
    }
    if (block.offset + block.size > m) {
      fail_block(i, block, "rows exceed the problem size m = " + std::to_string(m));
    }
    next_row = block.offset + block.size;
  }
  if (next_row != m) {
    throw std::invalid_argument("ContactProblem: blocks cover rows 0.." +
                                std::to_string(next_row - 1) + " but b has " + std::to_string(m) +
                                " rows");
  }
}

void validate(const ContactProblem& problem) {
  validate_layout(problem);
  for (int i = 0; i < static_cast<int>(problem.blocks.size()); ++i) {
    const ContactBlock& block = problem.blocks[i];
    const bool friction =
        block.kind == BlockKind::kFriction2D || block.kind == BlockKind::kFriction3D;
    if (friction && !(std::isfinite(block.mu) && block.mu >= 0.0)) {
      fail_block(
          i, block,
          "friction coefficient mu must be finite and >= 0, got " + std::to_string(block.mu));
    }
  }
  for (int j = 0; j < problem.rows(); ++j) {
    if (!std::isfinite(problem.b[j])) {
      throw std::invalid_argument("ContactProblem: b row " + std::to_string(j) +
                                  " is not finite (" + std::to_string(problem.b[j]) + " m/s)");
    }
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(problem.G, j); it; ++it) {
      if (!std::isfinite(it.value())) {
        throw std::invalid_argument("ContactProblem: G(" + std::to_string(j) + ", " +
                                    std::to_string(it.index()) + ") is not finite (" +
                                    std::to_string(it.value()) + " 1/kg)");
      }
    }
  }
}

}  // namespace rubsim
