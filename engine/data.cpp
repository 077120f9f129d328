#include "engine/data.h"

#include <algorithm>
#include <map>

#include "engine/stages.h"

namespace rubsim {

namespace {

BlockKind contact_block_kind(FrictionKind kind) {
  switch (kind) {
    case FrictionKind::kNone: return BlockKind::kUnilateral;
    case FrictionKind::kPlanar: return BlockKind::kFriction2D;
    case FrictionKind::kSpatial: return BlockKind::kFriction3D;
  }
  return BlockKind::kUnilateral;
}

/// Sized control state: signals at their initial values, sensor rings, controller states.
void init_control(const Model& model, Data& data) {
  data.signals.resize(static_cast<Eigen::Index>(model.signals.size()));
  for (size_t i = 0; i < model.signals.size(); ++i)
    data.signals(static_cast<Eigen::Index>(i)) = model.signals[i].initial;
  data.sensors.resize(model.sensors.size());
  for (size_t i = 0; i < model.sensors.size(); ++i) {
    SensorState& st = data.sensors[i];
    st.history.assign(static_cast<size_t>(model.sensors[i].latency_steps) + 1, 0.0);
    st.rng.seed(model.sensors[i].seed);
  }
  size_t width = 0;
  for (const auto& e : model.force_elements) width = std::max(width, e->output_labels().size());
  data.element_scratch.assign(width, 0.0);
  data.controllers.clear();
  for (const ControllerSlot& slot : model.controllers) {
    ControllerRun run;
    run.state = slot.controller->make_state();
    run.y = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(slot.sensors.size()));
    run.u.resize(static_cast<Eigen::Index>(slot.outputs.size()));
    for (size_t j = 0; j < slot.outputs.size(); ++j)
      run.u(static_cast<Eigen::Index>(j)) = model.signals[static_cast<size_t>(slot.outputs[j])].initial;
    data.controllers.push_back(std::move(run));
  }
  data.observers.clear();
  for (const auto& observer : model.observers) data.observers.push_back(observer->make_state(model));
}

}  // namespace

Data make_data(const Model& model) {
  Data data;
  const int nu = model.nu, m = model.n_rows;
  data.t = model.options.t0;
  data.t_eval = data.t;
  data.q.resize(model.nq);
  data.u.resize(nu);
  for (const Body& b : model.bodies) {
    data.q.segment(b.q_offset, b.nq) = b.q0;
    data.u.segment(b.u_offset, b.nu) = b.u0;
  }
  data.h = Eigen::VectorXd::Zero(nu);
  data.u_free = Eigen::VectorXd::Zero(nu);
  data.u_begin = data.u;
  data.q_begin = data.q;
  data.scratch_nu = Eigen::VectorXd::Zero(nu);
  data.scratch_nq = Eigen::VectorXd::Zero(model.nq);
  data.frames.resize(model.frames.size());
  data.blocks.resize(model.bodies.size());
  data.rows.resize(static_cast<size_t>(m));
  data.active.assign(model.contacts.size(), 0);
  data.gd_begin = Eigen::VectorXd::Zero(m);
  data.g_end = Eigen::VectorXd::Zero(m);
  data.La = Eigen::VectorXd::Zero(m);
  data.interval_stats.La = Eigen::VectorXd::Zero(m);
  data.interval_stats.active.assign(model.contacts.size(), 0);
  data.La_position = Eigen::VectorXd::Zero(m);
  init_control(model, data);

  // Row topology: which DOFs each row acts on follows from the frames' bodies (fixed).
  init_frames(model, data);
  evaluate_constraints(model, data);
  std::vector<std::vector<int>> touched(model.bodies.size());
  auto row_frames = [&](int r, int& f1, int& f2) {
    for (size_t j = 0; j < model.joints.size(); ++j)
      if (r >= model.joint_row[j] && r < model.joint_row[j] + model.joint_rows[j]) {
        f1 = model.joints[j].frame1;
        f2 = model.joints[j].frame2;
        return;
      }
    for (size_t c = 0; c < model.contacts.size(); ++c)
      if (r >= model.contact_row[c] && r < model.contact_row[c] + model.contact_rows[c]) {
        f1 = model.contacts[c].frame1;
        f2 = model.contacts[c].frame2;
        return;
      }
  };
  for (int r = 0; r < m; ++r) {
    ConstraintRow& row = data.rows[static_cast<size_t>(r)];
    int f1 = -1, f2 = -1;
    row_frames(r, f1, f2);
    row.body = {model.frames[static_cast<size_t>(f1)].body, model.frames[static_cast<size_t>(f2)].body};
    row.split = data.frames[static_cast<size_t>(f1)].ndof;
    for (int k = 0; k < row.ndof; ++k) {
      const int body = row.body[k < row.split ? 0 : 1];
      touched[static_cast<size_t>(body)].push_back(row.dof[k] - model.bodies[static_cast<size_t>(body)].u_offset);
    }
  }
  for (size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    BodyBlock& block = data.blocks[i];
    std::vector<int>& t = touched[i];
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    block.touched = t;
    block.C = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(t.size()), static_cast<Eigen::Index>(t.size()));
    block.rhs = Eigen::VectorXd::Zero(b.nu);
    block.sol = Eigen::VectorXd::Zero(b.nu);
  }
  for (int r = 0; r < m; ++r) {
    ConstraintRow& row = data.rows[static_cast<size_t>(r)];
    for (int k = 0; k < row.ndof; ++k) {
      const int body = row.body[k < row.split ? 0 : 1];
      const std::vector<int>& t = data.blocks[static_cast<size_t>(body)].touched;
      const int local = row.dof[k] - model.bodies[static_cast<size_t>(body)].u_offset;
      row.touched[k] = static_cast<int>(std::lower_bound(t.begin(), t.end(), local) - t.begin());
    }
  }

  // Pattern of G: rows that share a body; one entry per (pair, shared body).
  std::vector<std::vector<std::pair<int, int>>> rows_of_body(model.bodies.size());  // (row, side)
  for (int i = 0; i < m; ++i)
    for (int side = 0; side < 2; ++side) {
      const int body = data.rows[static_cast<size_t>(i)].body[side];
      if (body >= 0) rows_of_body[static_cast<size_t>(body)].emplace_back(i, side);
    }
  std::map<std::pair<int, int>, int> pair_count;
  std::vector<Eigen::Triplet<double>> pattern;
  for (size_t body = 0; body < model.bodies.size(); ++body)
    for (const auto& [i, si] : rows_of_body[body])
      for (const auto& [j, sj] : rows_of_body[body]) {
        const ConstraintRow& ri = data.rows[static_cast<size_t>(i)];
        const ConstraintRow& rj = data.rows[static_cast<size_t>(j)];
        DelassusEntry e;
        e.i = i;
        e.j = j;
        e.body = static_cast<int>(body);
        e.begin_i = si == 0 ? 0 : ri.split;
        e.end_i = si == 0 ? ri.split : ri.ndof;
        e.begin_j = sj == 0 ? 0 : rj.split;
        e.end_j = sj == 0 ? rj.split : rj.ndof;
        e.first = pair_count[{i, j}]++ == 0;
        data.delassus.push_back(e);
        if (e.first) pattern.emplace_back(i, j, 1.0);
      }
  ContactProblem& P = data.problem;
  P.G.resize(m, m);
  P.G.setFromTriplets(pattern.begin(), pattern.end());
  P.G.makeCompressed();
  for (DelassusEntry& e : data.delassus) e.nnz_index = static_cast<int>(&P.G.coeffRef(e.i, e.j) - P.G.valuePtr());
  P.b = Eigen::VectorXd::Zero(m);
  data.b_position = Eigen::VectorXd::Zero(m);
  for (size_t j = 0; j < model.joints.size(); ++j) {
    ContactBlock block;
    block.kind = BlockKind::kBilateral;
    block.offset = model.joint_row[j];
    block.size = model.joint_rows[j];
    P.blocks.push_back(block);
    data.blocks_position.push_back(block);
  }
  for (size_t c = 0; c < model.contacts.size(); ++c) {
    const Contact& contact = model.contacts[c];
    ContactBlock block;
    block.kind = contact_block_kind(contact.friction);
    block.offset = model.contact_row[c];
    block.size = model.contact_rows[c];
    block.mu = contact.mu;
    block.active = false;
    P.blocks.push_back(block);
  }
  // Position problem (S9): normal rows unilateral, tangent rows never active.
  for (size_t c = 0; c < model.contacts.size(); ++c) {
    ContactBlock normal;
    normal.kind = BlockKind::kUnilateral;
    normal.offset = model.contact_row[c];
    normal.size = 1;
    normal.active = false;
    data.blocks_position.push_back(normal);
    if (model.contact_rows[c] > 1) {
      ContactBlock tangent;
      tangent.kind = BlockKind::kBilateral;
      tangent.offset = model.contact_row[c] + 1;
      tangent.size = model.contact_rows[c] - 1;
      tangent.active = false;
      data.blocks_position.push_back(tangent);
    }
  }
  data.prox.resize(m);
  if (model.options.delassus == DelassusMethod::kDense) {
    data.W_dense = Eigen::MatrixXd::Zero(nu, m);
    data.V_dense = Eigen::MatrixXd::Zero(nu, m);
  }
  data.step_stats = StepStats();
  return data;
}

void reset_interval(IntervalStats& is) {
  is.steps = 0;
  is.max_iterations = 0;
  is.max_residual = 0.0;
  is.nonconverged = 0;
  is.max_penetration = 0.0;
  is.time = 0.0;
  is.La.setZero();
  std::fill(is.active.begin(), is.active.end(), static_cast<unsigned char>(0));
}

double average_force(const Model& model, const Data& data, int row) {
  const IntervalStats& is = data.interval_stats;
  return is.time > 0.0 ? is.La(row) / is.time : data.La(row) / model.options.dt;
}

}  // namespace rubsim
