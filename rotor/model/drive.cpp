#include "rotor/model/drive.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "base/format.h"
#include "elements/signal_force.h"
#include "engine/control.h"
#include "engine/data.h"
#include "engine/element.h"

namespace rubsim::rotor {

namespace {

/// Torsion DOF (global u index) of a frame that follows a body's rotation about z.
int torsion_dof(const Model& model, int frame) {
  const Frame& f = model.frames[static_cast<size_t>(frame)];
  const Body& b = model.bodies[static_cast<size_t>(f.body)];
  return b.u_offset + f.rotation_dof[2];
}

struct SpeedPidState : ControllerState {
  PidState pid;
  double speed = 0.0, error = 0.0, torque = 0.0;
};

/// (D3) speed PID on the motor torque, y[0] = phi_M' (deviation from the speed profile).
class SpeedPid : public Controller {
 public:
  SpeedPid(std::string name, PidGains gains) : name_(std::move(name)), gains_(gains) {}
  std::string name() const override { return name_; }
  std::unique_ptr<ControllerState> make_state() const override { return std::make_unique<SpeedPidState>(); }
  void sample(double, const double* y, int, double* u, int, ControllerState& s) const override {
    auto& st = static_cast<SpeedPidState&>(s);
    st.speed = y[0];
    st.error = -y[0];  // reference: the speed profile itself, deviation 0
    st.torque = pid_update(gains_, 0.0, y[0], st.pid);
    u[0] = st.torque;
  }
  std::vector<std::string> output_labels() const override {
    return {"speed deviation Omega_M - Omega [rad/s]", "error [rad/s]", "motor torque M_M [N m]"};
  }
  void output(const ControllerState& s, double* v) const override {
    const auto& st = static_cast<const SpeedPidState&>(s);
    v[0] = st.speed;
    v[1] = st.error;
    v[2] = st.torque;
  }

 private:
  std::string name_;
  PidGains gains_;
};

}  // namespace

TorsionalCoupling::TorsionalCoupling(std::string name, int frame_motor, int frame_shaft, double c_K,
                                     double d_K)
    : name_(std::move(name)), frame_motor_(frame_motor), frame_shaft_(frame_shaft), c_K_(c_K), d_K_(d_K) {}

void TorsionalCoupling::twist(const Model& model, const Data& data, double& angle, double& rate) const {
  const Frame& fa = model.frames[static_cast<size_t>(frame_motor_)];
  const Frame& fb = model.frames[static_cast<size_t>(frame_shaft_)];
  const Body& ba = model.bodies[static_cast<size_t>(fa.body)];
  const Body& bb = model.bodies[static_cast<size_t>(fb.body)];
  angle = data.q(ba.q_offset + fa.rotation_dof[2]) - data.q(bb.q_offset + fb.rotation_dof[2]);
  rate = data.u(torsion_dof(model, frame_motor_)) - data.u(torsion_dof(model, frame_shaft_));
}

void TorsionalCoupling::validate(const Model& model) const {
  const std::string who = "torsional coupling '" + name_ + "'";
  for (int f : {frame_motor_, frame_shaft_}) {
    if (f < 0 || f >= static_cast<int>(model.frames.size()))
      throw ModelError(who + ": frame index " + std::to_string(f) + " does not name a frame");
    const Frame& fr = model.frames[static_cast<size_t>(f)];
    if (fr.body < 0 || model.bodies[static_cast<size_t>(fr.body)].kind != BodyKind::kLinear ||
        fr.rotation_dof[2] < 0)
      throw ModelError(who + ": frame '" + fr.name + "' must follow a linear body's torsion DOF");
  }
}

std::vector<std::string> TorsionalCoupling::output_labels() const {
  return {"coupling torque M_K = M_R [N m]", "twist phi_M - phi_R [rad]", "twist rate [rad/s]"};
}

void TorsionalCoupling::output(const Model& model, const Data& data, double* values) const {
  double angle = 0.0, rate = 0.0;
  twist(model, data, angle, rate);
  values[0] = c_K_ * angle + d_K_ * rate;
  values[1] = angle;
  values[2] = rate;
}

LinearRotor with_drive(const LinearRotor& linear, const DriveParameters& p) {
  const std::string who = "drive at node " + std::to_string(p.node);
  auto positive = [&](double x, const char* what, bool strict) {
    if (!std::isfinite(x) || (strict ? !(x > 0.0) : !(x >= 0.0)))
      throw std::invalid_argument(who + ": " + what + " must be " + (strict ? "> 0" : ">= 0") +
                                  ", got " + num(x));
  };
  positive(p.J_M, "motor inertia J_M [kg m^2]", true);
  positive(p.c_K, "coupling stiffness c_K [N m/rad]", false);
  positive(p.d_K, "coupling damping d_K [N m s/rad]", false);
  if (p.node < 0 || p.node >= linear.n_nodes)
    throw std::invalid_argument(who + ": node out of range (0.." + std::to_string(linear.n_nodes - 1) + ")");
  const int phi = linear.coordinate_of[static_cast<size_t>(dof_index(p.node, NodeDof::kPhi))];
  if (phi < 0)
    throw std::invalid_argument(who + ": the node's torsion is not a physical coordinate (fixed, or "
                                "interior of a reduced model: make it a boundary node)");
  const int n = linear.n_x(), m = n + 1;
  auto grow = [&](const Eigen::SparseMatrix<double>& X) {
    Eigen::SparseMatrix<double> Y = X;
    Y.conservativeResize(m, m);
    return Y;
  };
  auto coupling = [&](double c) {
    std::vector<Eigen::Triplet<double>> t{{phi, phi, c}, {n, n, c}, {phi, n, -c}, {n, phi, -c}};
    Eigen::SparseMatrix<double> C(m, m);
    C.setFromTriplets(t.begin(), t.end());
    return C;
  };
  LinearRotor r = linear;
  RotorMatrices& x = r.matrices;
  x.M = grow(x.M);
  x.M.coeffRef(n, n) += p.J_M;
  x.K = grow(x.K) + coupling(p.c_K);
  x.D = grow(x.D) + coupling(p.d_K);
  x.G = grow(x.G);
  x.K_c = grow(x.K_c);
  x.N_B = grow(x.N_B);
  for (Eigen::SparseMatrix<double>* X : {&x.M, &x.K, &x.D, &x.G, &x.K_c, &x.N_B}) X->makeCompressed();
  r.T.conservativeResize(r.T.rows(), m);
  r.kind.push_back(CoordinateKind::kPhysical);
  r.omega.conservativeResize(m);
  r.omega(n) = 0.0;
  return r;
}

DriveHandle add_drive(ModelBuilder& b, const RotorHandle& rotor, const std::string& name,
                      const DriveParameters& p) {
  const std::string who = "drive '" + name + "'";
  try {
    validate(p.pid, who.c_str());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + ": speed PID: " + e.what());
  }
  const LinearRotor& x = rotor.linear;
  const int n = x.n_x() - 1;
  // The motor coordinate of with_drive: the last one, moved by no physical DOF.
  bool is_motor = n >= 0 && x.T.col(n).nonZeros() == 0;
  for (int c : x.coordinate_of) is_motor = is_motor && c != n;
  if (!is_motor)
    throw std::invalid_argument(who + ": rotor '" + rotor.name +
                                "' has no motor coordinate: add it with with_drive() coordinates");
  DriveHandle d;
  d.motor_coordinate = n;
  d.shaft_frame = node_frame(rotor, p.node);
  d.motor_frame = b.add_node_frame(name + "/motor", rotor.body, Eigen::Vector3d::Zero(),
                                   {{-1, -1, -1}}, {{-1, -1, n}});
  d.coupling = b.force_element_count();
  b.add_force_element(std::make_shared<TorsionalCoupling>(name + "/coupling", d.motor_frame,
                                                          d.shaft_frame, p.c_K, p.d_K));
  d.torque_signal = b.add_signal(name + "/motor torque [N m]", 0.0);
  b.add_force_element(std::make_shared<SignalForce>(name + "/motor torque", d.motor_frame,
                                                    std::array<int, 3>{{-1, -1, -1}}, d.torque_signal));
  Sensor s;
  s.name = name + "/speed";
  s.kind = SensorKind::kAngularVelocity;
  s.frame = d.motor_frame;
  s.axis = 2;
  d.speed_sensor = b.add_sensor(s);
  if (p.controlled)
    d.controller = b.add_controller(std::make_shared<SpeedPid>(name + "/speed control", p.pid),
                                    p.pid.T_c, {d.speed_sensor}, {d.torque_signal});
  return d;
}

}  // namespace rubsim::rotor
