#include "rotor/model/rotor_element.h"

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "engine/data.h"

namespace rubsim::rotor {
namespace {

[[noreturn]] void fail(const std::string& rotor, const std::string& what) {
  throw std::invalid_argument("rotor '" + rotor + "': " + what);
}

// Body-local coordinates and weights of physical DOF `dof`: the row of T.
std::vector<std::pair<int, double>> row_of(const LinearRotor& linear, int dof) {
  std::vector<std::pair<int, double>> w;
  for (int k = 0; k < linear.T.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(linear.T, k); it; ++it)
      if (it.row() == dof && it.value() != 0.0) w.emplace_back(k, it.value());
  return w;
}

void check_node(const RotorHandle& rotor, int node) {
  if (node < 0 || node >= rotor.linear.n_nodes) {
    std::ostringstream s;
    s << "node " << node << " does not exist (nodes 0.." << rotor.linear.n_nodes - 1 << ")";
    fail(rotor.name, s.str());
  }
}

RotorSpinForce::Term make_term(const RotorHandle& rotor, int node, bool unbalance, double amplitude,
                               double phase, double order) {
  RotorSpinForce::Term term;
  term.unbalance = unbalance;
  term.amplitude = amplitude;
  term.phase = phase;
  term.order = order;
  term.wx = row_of(rotor.linear, dof_index(node, NodeDof::kUx));
  term.wy = row_of(rotor.linear, dof_index(node, NodeDof::kUy));
  return term;
}

}  // namespace

RotorSpinForce::RotorSpinForce(std::string name, int body, std::vector<Term> terms,
                               TimeFunction shape)
    : name_(std::move(name)), body_(body), terms_(std::move(terms)), shape_(std::move(shape)) {}

namespace {

// (U1, U2) or (U3) of one term at shape value s, speed Omega, acceleration Omega_dot, angle gamma.
Eigen::Vector2d term_force(const RotorSpinForce::Term& term, double s, double Omega,
                           double Omega_dot, double gamma) {
  if (term.unbalance) {
    const double Phi = gamma + term.phase;
    const double c = std::cos(Phi), sn = std::sin(Phi), a = s * term.amplitude;
    return {a * (Omega * Omega * c + Omega_dot * sn),   // (U1)
            a * (Omega * Omega * sn - Omega_dot * c)};  // (U2)
  }
  const double Phi = term.order * gamma + term.phase;  // (U3)
  return {s * term.amplitude * std::cos(Phi), s * term.amplitude * std::sin(Phi)};
}

}  // namespace

Eigen::Vector2d RotorSpinForce::force(const Model& model, std::size_t k, double t) const {
  const Body& body = model.bodies[static_cast<std::size_t>(body_)];
  if (!body.spins) return term_force(terms_[k], shape_(t), 0.0, 0.0, 0.0);
  return term_force(terms_[k], shape_(t), body.spin(t), body.spin.derivative(t),
                    body.spin.integral(t));
}

void RotorSpinForce::add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const {
  const Body& body = model.bodies[static_cast<std::size_t>(body_)];
  const double t = data.t_eval;
  const double s = shape_(t);
  if (s == 0.0) return;
  const double Omega = body.spins ? body.spin(t) : 0.0;
  const double Omega_dot = body.spins ? body.spin.derivative(t) : 0.0;
  const double gamma = body.spins ? body.spin.integral(t) : 0.0;  // spin angle [T 2.51]
  for (const Term& term : terms_) {
    const Eigen::Vector2d f = term_force(term, s, Omega, Omega_dot, gamma);
    for (const auto& [i, w] : term.wx) h(body.u_offset + i) += w * f.x();
    for (const auto& [i, w] : term.wy) h(body.u_offset + i) += w * f.y();
  }
}

RotorHandle add_rotor(ModelBuilder& b, const std::string& name, const Rotor& rotor,
                      const TimeFunction& Omega, const RotorElementOptions& options) {
  LinearRotor linear;
  try {
    linear = constrained_rotor(rotor, options.fixed_dofs);
  } catch (const std::invalid_argument& e) {
    fail(name, e.what());
  }
  RotorElementOptions rest = options;
  rest.fixed_dofs.clear();
  return add_rotor(b, name, rotor, linear, Omega, rest);
}

RotorHandle add_rotor(ModelBuilder& b, const std::string& name, const Rotor& rotor,
                      const LinearRotor& linear, const TimeFunction& Omega,
                      const RotorElementOptions& options) {
  if (!options.fixed_dofs.empty())
    fail(name, "fixed DOFs belong to the coordinates (constrained_rotor, craig_bampton options)");
  if (linear.n_dofs != rotor.n_dofs || linear.n_nodes != rotor.n_nodes)
    fail(name, "coordinates were built for another rotor (" + std::to_string(linear.n_dofs) +
                   " DOFs, the rotor has " + std::to_string(rotor.n_dofs) + ")");
  for (const Eigen::VectorXd* v : {&options.q0, &options.u0})
    if (v->size() != 0 && v->size() != rotor.n_dofs)
      fail(name, "initial state needs " + std::to_string(rotor.n_dofs) + " entries, got " +
                     std::to_string(v->size()));
  if (!options.gravity.allFinite()) fail(name, "gravity must be finite");

  RotorHandle h;
  h.name = name;
  h.linear = linear;
  const int n_x = linear.n_x();
  const Eigen::VectorXd x0 =
      options.q0.size() ? to_coordinates(rotor, linear, options.q0) : Eigen::VectorXd::Zero(n_x);
  const Eigen::VectorXd v0 =
      options.u0.size() ? to_coordinates(rotor, linear, options.u0) : Eigen::VectorXd::Zero(n_x);
  // Constant gravity load T^T M g on the node translations.
  Eigen::VectorXd g_nodes = Eigen::VectorXd::Zero(rotor.n_dofs);
  for (int n = 0; n < rotor.n_nodes; ++n) {
    g_nodes(dof_index(n, NodeDof::kUx)) = options.gravity.x();
    g_nodes(dof_index(n, NodeDof::kUy)) = options.gravity.y();
  }
  const Eigen::VectorXd f = linear.T.transpose() * (rotor.matrices.M * g_nodes);

  const RotorMatrices& m = linear.matrices;
  h.body = b.add_linear_body(name, m.M, m.D, m.K, f, x0, v0);
  b.set_spin(h.body, Omega, m.G, m.K_c, m.N_B);

  // Node frames on the physical nodes.
  h.node_frame.assign(static_cast<std::size_t>(rotor.n_nodes), -1);
  std::vector<bool> wanted(static_cast<std::size_t>(rotor.n_nodes), options.frame_nodes.empty());
  for (int n : options.frame_nodes) {
    if (n < 0 || n >= rotor.n_nodes || !linear.node_is_physical(n))
      fail(name, "frame node " + std::to_string(n) +
                     " is not a physical node of the coordinates (nodes 0.." +
                     std::to_string(rotor.n_nodes - 1) + ")");
    wanted[static_cast<std::size_t>(n)] = true;
  }
  auto coordinate = [&](int node, NodeDof d) {
    return linear.coordinate_of[static_cast<std::size_t>(dof_index(node, d))];
  };
  for (int n = 0; n < rotor.n_nodes; ++n) {
    if (!wanted[static_cast<std::size_t>(n)] || !linear.node_is_physical(n)) continue;
    const std::array<int, 3> translation{
        {coordinate(n, NodeDof::kUx), coordinate(n, NodeDof::kUy), -1}};
    const std::array<int, 3> rotation{{coordinate(n, NodeDof::kBetaX),
                                       coordinate(n, NodeDof::kBetaY),
                                       coordinate(n, NodeDof::kPhi)}};
    h.node_frame[static_cast<std::size_t>(n)] =
        b.add_node_frame(name + "/node" + std::to_string(n), h.body,
                         Eigen::Vector3d(0.0, 0.0, rotor.z[static_cast<std::size_t>(n)]),
                         translation, rotation, true);
  }

  // (U1, U2) of the disks.
  if (options.disk_unbalance) {
    std::vector<RotorSpinForce::Term> terms;
    for (const Disk& d : rotor.definition.disks)
      if (d.m * d.eccentricity > 0.0)
        terms.push_back(make_term(h, d.node, true, d.m * d.eccentricity, d.phase, 1.0));
    if (!terms.empty())
      b.add_force_element(std::make_shared<RotorSpinForce>(
          name + "/unbalance", h.body, std::move(terms), options.unbalance_shape));
  }
  return h;
}

int node_frame(const RotorHandle& rotor, int node) {
  check_node(rotor, node);
  const int f = rotor.node_frame[static_cast<std::size_t>(node)];
  if (f < 0)
    fail(rotor.name, "node " + std::to_string(node) +
                         " has no frame (not a physical node of the coordinates: make it a "
                         "boundary node of the reduction)");
  return f;
}

void add_unbalance(ModelBuilder& b, const RotorHandle& rotor, const std::string& name, int node,
                   double m_e, double phase, const TimeFunction& shape) {
  check_node(rotor, node);
  if (!(m_e >= 0.0) || !std::isfinite(m_e) || !std::isfinite(phase))
    fail(rotor.name, "unbalance '" + name + "': m e must be >= 0 kg m and the phase finite");
  b.add_force_element(std::make_shared<RotorSpinForce>(
      name, rotor.body,
      std::vector<RotorSpinForce::Term>{make_term(rotor, node, true, m_e, phase, 1.0)}, shape));
}

void add_synchronous_load(ModelBuilder& b, const RotorHandle& rotor, const std::string& name,
                          int node, double F, double phase, double order,
                          const TimeFunction& shape) {
  check_node(rotor, node);
  if (!(F >= 0.0) || !std::isfinite(F) || !std::isfinite(phase) || !std::isfinite(order))
    fail(rotor.name, "synchronous load '" + name + "': F must be >= 0 N, phase and order finite");
  b.add_force_element(std::make_shared<RotorSpinForce>(
      name, rotor.body,
      std::vector<RotorSpinForce::Term>{make_term(rotor, node, false, F, phase, order)}, shape));
}

Eigen::VectorXd rotor_displacements(const Model& model, const Data& data,
                                    const RotorHandle& rotor) {
  const Body& body = model.bodies[static_cast<std::size_t>(rotor.body)];
  return rotor.linear.T * data.q.segment(body.q_offset, body.nq);
}

double rotor_dof(const Model& model, const Data& data, const RotorHandle& rotor, int dof) {
  if (dof < 0 || dof >= rotor.linear.n_dofs)
    fail(rotor.name, "DOF " + std::to_string(dof) + " does not exist");
  const Body& body = model.bodies[static_cast<std::size_t>(rotor.body)];
  const int c = rotor.linear.coordinate_of[static_cast<std::size_t>(dof)];
  if (c >= 0) return data.q(body.q_offset + c);
  double v = 0.0;
  for (const auto& [k, w] : row_of(rotor.linear, dof)) v += w * data.q(body.q_offset + k);
  return v;
}

}  // namespace rubsim::rotor
