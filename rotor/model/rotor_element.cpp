#include "rotor/model/rotor_element.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "engine/data.h"
#include "base/format.h"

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

  RotorHandle h;
  h.name = name;
  h.linear = linear;
  const int n_x = linear.n_x();
  const Eigen::VectorXd x0 =
      options.q0.size() ? to_coordinates(rotor, linear, options.q0) : Eigen::VectorXd::Zero(n_x);
  const Eigen::VectorXd v0 =
      options.u0.size() ? to_coordinates(rotor, linear, options.u0) : Eigen::VectorXd::Zero(n_x);
  const RotorMatrices& m = linear.matrices;
  h.body = b.add_linear_body(name, m.M, m.D, m.K, Eigen::VectorXd::Zero(n_x), x0, v0);
  b.set_spin(h.body, Omega, m.G, m.K_c, m.N_B);

  // (R3) gravity (Options::gravity, set before the rotor is added) as the consistent load
  // T^T M R g of the rigid translations R of the nodes in x and y. The beam has no axial DOF:
  // gravity along the shaft axis is refused rather than dropped.
  const Eigen::Vector3d& gravity = b.options().gravity;
  if (gravity.z() != 0.0)
    fail(name, "gravity has " + num(gravity.z()) +
                   " m/s^2 along the shaft axis z, which the rotor model cannot carry (its beam "
                   "elements have no axial DOF); give options.gravity in the x-y plane, e.g. "
                   "[0, -9.81, 0] for a horizontal shaft");
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(rotor.n_dofs, 3);
  for (int n = 0; n < rotor.n_nodes; ++n) {
    R(dof_index(n, NodeDof::kUx), 0) = 1.0;
    R(dof_index(n, NodeDof::kUy), 1) = 1.0;
  }
  b.set_linear_gravity(h.body, linear.T.transpose() * (rotor.matrices.M * R));

  // Output columns: physical coordinates by node and direction, modal ones by their mode.
  {
    static const char* const kQ[5] = {"u_x [m]", "u_y [m]", "beta_x [rad]", "beta_y [rad]",
                                      "theta_z [rad]"};
    static const char* const kU[5] = {"v_x [m/s]", "v_y [m/s]", "omega_x [rad/s]",
                                      "omega_y [rad/s]", "omega_z [rad/s]"};
    std::vector<std::string> q_labels(static_cast<std::size_t>(n_x)), u_labels(q_labels.size());
    for (int i = 0; i < rotor.n_dofs; ++i) {
      const int k = linear.coordinate_of[static_cast<std::size_t>(i)];
      if (k < 0) continue;
      const std::string node = "node" + std::to_string(i / kNodeDofs) + " ";
      q_labels[static_cast<std::size_t>(k)] = node + kQ[i % kNodeDofs];
      u_labels[static_cast<std::size_t>(k)] = node + kU[i % kNodeDofs];
    }
    int modes[4] = {0, 0, 0, 0};
    for (int k = 0; k < n_x; ++k) {
      if (!q_labels[static_cast<std::size_t>(k)].empty()) continue;
      const CoordinateKind kind = linear.kind[static_cast<std::size_t>(k)];
      const char* what = kind == CoordinateKind::kBendingX   ? "bending x"
                         : kind == CoordinateKind::kBendingY ? "bending y"
                                                             : "torsion";
      const std::string mode = std::string("mode ") + what + " " +
                               std::to_string(++modes[static_cast<int>(kind)]) + " (" +
                               num(linear.omega(k) / (2.0 * M_PI)) + " Hz) ";
      q_labels[static_cast<std::size_t>(k)] = mode + "eta [-]";
      u_labels[static_cast<std::size_t>(k)] = mode + "eta' [1/s]";
    }
    b.set_linear_labels(h.body, q_labels, u_labels);
  }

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

  // Physical displacements of the disk nodes a reduced model does not keep (observers/<name>/nodes).
  {
    std::vector<RotorNodesObserver::Node> nodes;
    for (const Disk& d : rotor.definition.disks) {
      if (linear.node_is_physical(d.node)) continue;
      bool listed = false;
      for (const auto& n : nodes) listed = listed || n.node == d.node;
      if (listed) continue;
      nodes.push_back({d.node, row_of(linear, dof_index(d.node, NodeDof::kUx)),
                       row_of(linear, dof_index(d.node, NodeDof::kUy))});
    }
    std::sort(nodes.begin(), nodes.end(), [](const auto& a, const auto& c) { return a.node < c.node; });
    if (!nodes.empty())
      b.add_observer(std::make_shared<RotorNodesObserver>(name, h.body, std::move(nodes)));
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

std::vector<ObserverSeries> RotorNodesObserver::series(const Model& model) const {
  (void)model;
  ObserverSeries s;
  s.group = "observers/" + rotor_ + "/nodes";
  s.description = "rotor '" + rotor_ + "': physical displacements of the nodes the reduced "
                  "coordinates do not keep (q = T x)";
  for (const Node& n : nodes_) {
    s.labels.push_back("node" + std::to_string(n.node) + " u_x [m]");
    s.labels.push_back("node" + std::to_string(n.node) + " u_y [m]");
  }
  return {s};
}

namespace {
/// The row buffer of a RotorNodesObserver (sized once).
struct NodesRow final : ObserverState {
  std::vector<double> values;
};
}  // namespace

std::unique_ptr<ObserverState> RotorNodesObserver::make_state(const Model& model) const {
  (void)model;
  auto state = std::make_unique<NodesRow>();
  state->values.assign(1 + 2 * nodes_.size(), 0.0);
  return state;
}

void RotorNodesObserver::observe(const Model& model, const Data& data, ObserverState& state,
                                 ObserverRows& rows) const {
  std::vector<double>& v = static_cast<NodesRow&>(state).values;
  const int offset = model.bodies[static_cast<std::size_t>(body_)].q_offset;
  v[0] = data.t;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    double x = 0.0, y = 0.0;
    for (const auto& [k, w] : nodes_[i].wx) x += w * data.q(offset + k);
    for (const auto& [k, w] : nodes_[i].wy) y += w * data.q(offset + k);
    v[1 + 2 * i] = x;
    v[2 + 2 * i] = y;
  }
  rows.append(0, v.data(), static_cast<int>(v.size()));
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
