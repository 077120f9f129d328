#include "engine/model_builder.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <set>

#include "base/format.h"

namespace rubsim {

namespace {

[[noreturn]] void fail(const std::string& what) { throw ModelError(what); }

bool finite(const Eigen::MatrixXd& x) { return x.allFinite(); }

void check_frame(const Model& model, int frame, const std::string& owner, const char* which) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size()))
    fail(owner + ": " + which + " index " + std::to_string(frame) + " does not name a frame");
}

int body_of(const Model& model, int frame) { return model.frames[static_cast<size_t>(frame)].body; }

// Model::rigid_position_forces: does the prediction (S1a) change h? Springs and viscous prismatic
// joints with a frame on a rigid body, loads at a frame off a rigid body's COM (the moment arm
// turns) or with a torque on a spatial body (applied through R), and every user force element
// when there is a rigid body (the engine cannot see what it reads). Gravity, the gyroscopic term
// and viscous revolute joints (relative omega) do not depend on positions.
bool has_rigid_position_forces(const Model& model) {
  auto kind_at = [&](int frame) {
    const int b = body_of(model, frame);
    return b < 0 ? BodyKind::kLinear : model.bodies[static_cast<size_t>(b)].kind;
  };
  auto rigid = [&](int frame) { return kind_at(frame) != BodyKind::kLinear; };
  for (const SpringDamper& s : model.springs)
    if (rigid(s.frame1) || rigid(s.frame2)) return true;
  for (const Joint& j : model.joints) {
    const bool turning_axis = j.kind != JointKind::kRevolutePlanar;  // prismatic: axis of frame 1
    if (j.d_viscous > 0.0 && turning_axis && (rigid(j.frame1) || rigid(j.frame2))) return true;
  }
  for (const ExternalLoad& l : model.loads) {
    const bool off_com = model.frames[static_cast<size_t>(l.frame)].r != Eigen::Vector3d::Zero();
    const bool torque = kind_at(l.frame) == BodyKind::kSpatial && l.M0 != Eigen::Vector3d::Zero();
    if (rigid(l.frame) && (off_com || torque)) return true;
  }
  for (const Body& b : model.bodies)
    if (b.kind != BodyKind::kLinear && !model.force_elements.empty()) return true;
  return false;
}

/// Model::step_frames: the frames on bodies that some element reads, or all frames on bodies
/// when a force element does not say which it reads or a custom sensor may read any.
std::vector<int> frames_read_by_step(const Model& model) {
  std::set<int> read;
  bool all = false;
  for (const Joint& j : model.joints) read.insert({j.frame1, j.frame2});
  for (const Contact& c : model.contacts) read.insert({c.frame1, c.frame2});
  for (const SpringDamper& s : model.springs) read.insert({s.frame1, s.frame2});
  for (const ExternalLoad& l : model.loads) read.insert(l.frame);
  for (const Sensor& s : model.sensors) {
    if (s.kind == SensorKind::kCustom) all = true;
    for (int f : {s.frame, s.relative_to})
      if (f >= 0) read.insert(f);
  }
  std::vector<int> frames;
  for (const auto& element : model.force_elements) {
    frames.clear();
    if (!element->frames_read(frames)) all = true;
    for (int f : frames) {
      if (f < 0 || f >= static_cast<int>(model.frames.size()))
        fail("force element '" + element->name() + "': reads frame " + std::to_string(f) +
             ", out of range");
      read.insert(f);
    }
  }
  std::vector<int> step_frames;
  for (int f = 0; f < static_cast<int>(model.frames.size()); ++f)
    if (model.frames[static_cast<size_t>(f)].body >= 0 && (all || read.count(f) > 0))
      step_frames.push_back(f);
  return step_frames;
}

/// (S10) signals, sensors and controllers: indices, periods and latencies on the step grid.
template <class Unique>
void validate_control(Model& model, Unique& unique) {
  const double dt = model.options.dt;
  // n = x / dt must be a whole number >= min_steps.
  auto steps_of = [dt](double x, int min_steps, int& n) {
    const double r = x / dt;
    n = static_cast<int>(std::lround(r));
    return std::isfinite(r) && std::abs(r - n) <= 1e-6 * std::max(1.0, r) && n >= min_steps;
  };
  for (const Signal& s : model.signals) {
    unique("signal", s.name);
    if (!std::isfinite(s.initial)) fail("signal '" + s.name + "': initial value must be finite");
  }
  const int n_signals = static_cast<int>(model.signals.size());
  for (Sensor& s : model.sensors) {
    const std::string who = "sensor '" + s.name + "'";
    unique("sensor", s.name);
    switch (s.kind) {
      case SensorKind::kPosition:
      case SensorKind::kVelocity:
      case SensorKind::kAngularVelocity:
        check_frame(model, s.frame, who, "frame");
        if (s.relative_to != -1) check_frame(model, s.relative_to, who, "relative_to frame");
        if (s.axis < 0 || s.axis > 2) fail(who + ": axis must be 0, 1 or 2, got " + std::to_string(s.axis));
        break;
      case SensorKind::kAngle: {
        check_frame(model, s.frame, who, "frame");
        const int body = body_of(model, s.frame);
        if (body >= 0 && model.bodies[static_cast<size_t>(body)].kind == BodyKind::kSpatial)
          fail(who + ": angle sensors need a planar body or a node frame, '" +
               model.bodies[static_cast<size_t>(body)].name + "' is spatial");
        break;
      }
      case SensorKind::kContactForce:
        if (s.contact < 0 || s.contact >= static_cast<int>(model.contacts.size()))
          fail(who + ": contact index " + std::to_string(s.contact) + " does not name a contact");
        if (s.component < 0 || s.component >= model.contact_rows[static_cast<size_t>(s.contact)])
          fail(who + ": component " + std::to_string(s.component) + " out of range for contact '" +
               model.contacts[static_cast<size_t>(s.contact)].name + "'");
        break;
      case SensorKind::kElementOutput: {
        if (s.element < 0 || s.element >= static_cast<int>(model.force_elements.size()))
          fail(who + ": force element index " + std::to_string(s.element) + " out of range");
        const auto& e = model.force_elements[static_cast<size_t>(s.element)];
        const int n = static_cast<int>(e->output_labels().size());
        if (s.column < 0 || s.column >= n)
          fail(who + ": column " + std::to_string(s.column) + " out of range, force element '" +
               e->name() + "' has " + std::to_string(n) + " output columns");
        break;
      }
      case SensorKind::kSignal:
        if (s.signal < 0 || s.signal >= n_signals)
          fail(who + ": signal index " + std::to_string(s.signal) + " does not name a signal");
        break;
      case SensorKind::kCustom:
        if (!s.custom) fail(who + ": custom sensor without a function");
        break;
    }
    if (!(s.noise_std >= 0.0) || !std::isfinite(s.noise_std))
      fail(who + ": noise standard deviation must be >= 0, got " + num(s.noise_std));
    if (!(s.quantum >= 0.0) || !std::isfinite(s.quantum))
      fail(who + ": quantum must be >= 0, got " + num(s.quantum));
    if (!(s.latency >= 0.0) || !steps_of(s.latency, 0, s.latency_steps))
      fail(who + ": latency " + num(s.latency) + " s is not a non-negative integer multiple of the step dt = " +
           num(dt) + " s");
  }
  std::vector<int> writer(model.signals.size(), -1);
  for (size_t c = 0; c < model.controllers.size(); ++c) {
    ControllerSlot& slot = model.controllers[c];
    const std::string who = "controller '" + slot.controller->name() + "'";
    unique("controller", slot.controller->name());
    if (!(slot.period > 0.0) || !steps_of(slot.period, 1, slot.every))
      fail(who + ": sample period T_c = " + num(slot.period) +
           " s is not an integer multiple of the step dt = " + num(dt) + " s");
    for (int s : slot.sensors)
      if (s < 0 || s >= static_cast<int>(model.sensors.size()))
        fail(who + ": sensor index " + std::to_string(s) + " does not name a sensor");
    for (int s : slot.outputs) {
      if (s < 0 || s >= n_signals)
        fail(who + ": output signal index " + std::to_string(s) + " does not name a signal");
      int& w = writer[static_cast<size_t>(s)];
      if (w >= 0)
        fail(who + ": signal '" + model.signals[static_cast<size_t>(s)].name +
             "' is already written by controller '" +
             model.controllers[static_cast<size_t>(w)].controller->name() + "'");
      w = static_cast<int>(c);
    }
    slot.controller->validate(model, static_cast<int>(slot.sensors.size()),
                              static_cast<int>(slot.outputs.size()), slot.period);
  }
}

}  // namespace

int joint_row_count(JointKind kind) {
  switch (kind) {
    case JointKind::kRevolutePlanar: return 2;
    case JointKind::kPrismaticPlanar: return 2;
    case JointKind::kFixedPlanar: return 3;
    case JointKind::kSpherical: return 3;
    case JointKind::kFixedSpatial: return 6;
  }
  return 0;
}

int friction_row_count(FrictionKind kind) {
  switch (kind) {
    case FrictionKind::kNone: return 0;
    case FrictionKind::kPlanar: return 1;
    case FrictionKind::kSpatial: return 2;
  }
  return 0;
}

int Model::find_body(const std::string& name) const {
  for (size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

int Model::find_frame(const std::string& name) const {
  for (size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == name) return static_cast<int>(i);
  return -1;
}

int Model::find_signal(const std::string& name) const {
  for (size_t i = 0; i < signals.size(); ++i)
    if (signals[i].name == name) return static_cast<int>(i);
  return -1;
}

int Model::find_sensor(const std::string& name) const {
  for (size_t i = 0; i < sensors.size(); ++i)
    if (sensors[i].name == name) return static_cast<int>(i);
  return -1;
}

int ModelBuilder::add_planar_body(const std::string& name, double m, double J,
                                  const Eigen::Vector3d& q0, const Eigen::Vector3d& u0) {
  Body b;
  b.name = name;
  b.kind = BodyKind::kPlanar;
  b.m = m;
  b.I(2, 2) = J;
  b.q0 = q0;
  b.u0 = u0;
  model_.bodies.push_back(b);
  const int index = static_cast<int>(model_.bodies.size()) - 1;
  add_frame(name, index, Eigen::Vector3d::Zero());
  return index;
}

int ModelBuilder::add_spatial_body(const std::string& name, double m, const Eigen::Matrix3d& I,
                                   const Eigen::Vector3d& r0, const Eigen::Quaterniond& R0,
                                   const Eigen::Vector3d& v0, const Eigen::Vector3d& omega0) {
  Body b;
  b.name = name;
  b.kind = BodyKind::kSpatial;
  b.m = m;
  b.I = I;
  b.q0.resize(7);
  b.q0 << r0, R0.w(), R0.x(), R0.y(), R0.z();
  b.u0.resize(6);
  b.u0 << v0, omega0;
  model_.bodies.push_back(b);
  const int index = static_cast<int>(model_.bodies.size()) - 1;
  add_frame(name, index, Eigen::Vector3d::Zero());
  return index;
}

int ModelBuilder::add_linear_body(const std::string& name, const Eigen::SparseMatrix<double>& M,
                                  const Eigen::SparseMatrix<double>& D,
                                  const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& f,
                                  const Eigen::VectorXd& q0, const Eigen::VectorXd& u0) {
  Body b;
  b.name = name;
  b.kind = BodyKind::kLinear;
  b.M_lin = M;
  b.D_lin = D;
  b.K_lin = K;
  b.f_lin = f;
  b.q0 = q0;
  b.u0 = u0;
  b.gravity = false;
  model_.bodies.push_back(std::move(b));
  return static_cast<int>(model_.bodies.size()) - 1;
}

int ModelBuilder::add_frame(const std::string& name, int body, const Eigen::Vector3d& r,
                            const Eigen::Matrix3d& R) {
  Frame f;
  f.name = name;
  f.body = body;
  f.r = r;
  f.R = R;
  model_.frames.push_back(f);
  return static_cast<int>(model_.frames.size()) - 1;
}

int ModelBuilder::add_node_frame(const std::string& name, int body, const Eigen::Vector3d& r_ref,
                                 const std::array<int, 3>& translation_dof,
                                 const std::array<int, 3>& rotation_dof, bool spinning) {
  Frame f;
  f.spinning = spinning;
  f.name = name;
  f.body = body;
  f.r = r_ref;
  f.translation_dof = translation_dof;
  f.rotation_dof = rotation_dof;
  model_.frames.push_back(f);
  return static_cast<int>(model_.frames.size()) - 1;
}

void ModelBuilder::set_spin(int body, const TimeFunction& Omega, const Eigen::SparseMatrix<double>& G,
                            const Eigen::SparseMatrix<double>& K_c,
                            const Eigen::SparseMatrix<double>& N_B) {
  if (body < 0 || body >= static_cast<int>(model_.bodies.size()))
    fail("set_spin: no body " + std::to_string(body));
  Body& b = model_.bodies[static_cast<size_t>(body)];
  b.spins = true;
  b.spin = Omega;
  b.gyro_lin = G;
  b.Kc_lin = K_c;
  b.NB_lin = N_B;
}

int ModelBuilder::add_spring(const SpringDamper& spring) {
  model_.springs.push_back(spring);
  return static_cast<int>(model_.springs.size()) - 1;
}
int ModelBuilder::add_load(const ExternalLoad& load) {
  model_.loads.push_back(load);
  return static_cast<int>(model_.loads.size()) - 1;
}
int ModelBuilder::add_joint(const Joint& joint) {
  model_.joints.push_back(joint);
  return static_cast<int>(model_.joints.size()) - 1;
}
int ModelBuilder::add_contact(const Contact& contact) {
  model_.contacts.push_back(contact);
  return static_cast<int>(model_.contacts.size()) - 1;
}
void ModelBuilder::add_force_element(std::shared_ptr<const ForceElement> element) {
  if (!element) fail("force element: null pointer");
  model_.force_elements.push_back(std::move(element));
}
void ModelBuilder::add_observer(std::shared_ptr<const Observer> observer) {
  if (!observer) fail("observer: null pointer");
  model_.observers.push_back(std::move(observer));
}
int ModelBuilder::add_signal(const std::string& name, double initial, const std::string& unit) {
  model_.signals.push_back(Signal{name, initial, unit});
  return static_cast<int>(model_.signals.size()) - 1;
}
int ModelBuilder::add_sensor(const Sensor& sensor) {
  model_.sensors.push_back(sensor);
  return static_cast<int>(model_.sensors.size()) - 1;
}
int ModelBuilder::add_controller(std::shared_ptr<const Controller> controller, double period,
                                 const std::vector<int>& sensors, const std::vector<int>& outputs,
                                 bool delay) {
  if (!controller) fail("controller: null pointer");
  ControllerSlot slot;
  slot.controller = std::move(controller);
  slot.period = period;
  slot.sensors = sensors;
  slot.outputs = outputs;
  slot.delay = delay;
  model_.controllers.push_back(std::move(slot));
  return static_cast<int>(model_.controllers.size()) - 1;
}
void ModelBuilder::set_linear_gravity(int body, const Eigen::MatrixXd& gravity_lin) {
  if (body < 0 || body >= static_cast<int>(model_.bodies.size()))
    fail("set_linear_gravity: no body " + std::to_string(body));
  Body& b = model_.bodies[static_cast<size_t>(body)];
  if (b.kind != BodyKind::kLinear)
    fail("body '" + b.name + "': set_linear_gravity: not a linear body");
  if (gravity_lin.rows() != b.M_lin.rows() || gravity_lin.cols() != 3)
    fail("body '" + b.name + "': gravity force matrix must be " + std::to_string(b.M_lin.rows()) +
         " x 3, got " + std::to_string(gravity_lin.rows()) + " x " +
         std::to_string(gravity_lin.cols()));
  b.gravity_lin = gravity_lin;
  b.gravity = true;
}
void ModelBuilder::set_linear_labels(int body, const std::vector<std::string>& q_labels,
                                     const std::vector<std::string>& u_labels) {
  if (body < 0 || body >= static_cast<int>(model_.bodies.size()))
    fail("set_linear_labels: no body " + std::to_string(body));
  Body& b = model_.bodies[static_cast<size_t>(body)];
  const auto n = static_cast<size_t>(b.M_lin.rows());
  if (b.kind != BodyKind::kLinear || q_labels.size() != n || u_labels.size() != n)
    fail("body '" + b.name + "': output labels: need " + std::to_string(n) +
         " q and u labels of a linear body, got " + std::to_string(q_labels.size()) + " and " +
         std::to_string(u_labels.size()));
  b.q_labels = q_labels;
  b.u_labels = u_labels;
}
void ModelBuilder::set_body_gravity(int body, bool on) {
  if (body < 0 || body >= static_cast<int>(model_.bodies.size()))
    fail("set_body_gravity: no body " + std::to_string(body));
  model_.bodies[static_cast<size_t>(body)].gravity = on;
}

void validate(const Options& o) {
  auto opt = [](const std::string& what) { fail("options: " + what); };
  if (!(o.dt > 0.0) || !std::isfinite(o.dt)) opt("step dt must be > 0 s, got " + num(o.dt) + " s");
  if (!(o.t_end > o.t0) || !std::isfinite(o.t_end))
    opt("t_end must be > t0 = " + num(o.t0) + " s, got " + num(o.t_end) + " s");
  if (o.integrator == IntegratorKind::kMoreauJeanTheta && !(o.theta >= 0.5 && o.theta <= 1.0))
    opt("theta must be in [0.5, 1], got " + num(o.theta));
  if (o.explicit_forces_at != ExplicitForcesAt::kPredicted &&
      o.explicit_forces_at != ExplicitForcesAt::kBeginOfStep)
    opt("explicit_forces_at must be predicted or begin-of-step, got the value " +
        std::to_string(static_cast<int>(o.explicit_forces_at)));
  if (!(o.gamma >= 0.0 && o.gamma <= 1.0)) opt("gamma must be in [0, 1], got " + num(o.gamma));
  if (!(o.g_tol >= 0.0) || !std::isfinite(o.g_tol))
    opt("activation tolerance g_tol must be >= 0 m, got " + num(o.g_tol) + " m");
  if (!(o.gap_stabilisation >= 0.0 && o.gap_stabilisation <= 1.0))
    opt("gap_stabilisation must be in [0, 1], got " + num(o.gap_stabilisation));
  if (!(o.output_interval >= 0.0)) opt("output interval must be >= 0 s");
  if (o.output_interval > 0.0) {
    const double n = o.output_interval / o.dt;
    if (std::abs(n - std::round(n)) > 1e-6 * n || std::round(n) < 1.0)
      opt("output interval " + num(o.output_interval) + " s is not an integer multiple of the step " +
          num(o.dt) + " s");
    if (o.output_interval > o.t_end - o.t0)
      opt("output interval " + num(o.output_interval) + " s is longer than the run (t_end - t0 = " +
          num(o.t_end - o.t0) + " s): it would write the initial row only; 0 writes none");
  }
  if (o.max_dumps < 0) opt("max_dumps must be >= 0, got " + std::to_string(o.max_dumps));
  if (!(o.flush_interval > 0.0)) opt("flush interval must be > 0 s, got " + num(o.flush_interval));
  if (!o.gravity.allFinite()) opt("gravity must be finite");
  try {
    validate(o.prox);
  } catch (const std::invalid_argument& e) {
    opt(std::string("solver: ") + e.what());
  }
}

Model ModelBuilder::build() {
  Model model = std::move(model_);
  model_ = Model();
  std::set<std::string> names;
  auto unique = [&](const std::string& kind, const std::string& name) {
    if (name.empty()) fail(kind + ": empty name");
    if (!names.insert(kind + "/" + name).second) fail(kind + " '" + name + "': name used twice");
  };

  // Bodies: parameters and DOF layout.
  int nq = 0, nu = 0;
  for (Body& b : model.bodies) {
    const std::string who = std::string(to_string(b.kind)) + " body '" + b.name + "'";
    unique("body", b.name);
    if (b.kind != BodyKind::kLinear) {
      if (!(b.m > 0.0) || !std::isfinite(b.m)) fail(who + ": mass must be > 0 kg, got " + num(b.m) + " kg");
      if (!finite(b.I)) fail(who + ": inertia must be finite");
    }
    switch (b.kind) {
      case BodyKind::kPlanar:
        b.nq = b.nu = 3;
        if (!(b.I(2, 2) > 0.0))
          fail(who + ": moment of inertia must be > 0 kg m^2, got " + num(b.I(2, 2)) + " kg m^2");
        break;
      case BodyKind::kSpatial: {
        b.nq = 7;
        b.nu = 6;
        if ((b.I - b.I.transpose()).norm() > 1e-12 * b.I.norm()) fail(who + ": inertia must be symmetric");
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(b.I);
        if (!(eig.eigenvalues().minCoeff() > 0.0))
          fail(who + ": inertia must be positive definite, smallest principal moment " +
               num(eig.eigenvalues().minCoeff()) + " kg m^2");
        const double qn = b.q0.segment<4>(3).norm();
        if (!(qn > 0.5)) fail(who + ": initial orientation quaternion must be a unit quaternion");
        b.q0.segment<4>(3) /= qn;
        break;
      }
      case BodyKind::kLinear: {
        const int n = static_cast<int>(b.M_lin.rows());
        b.nq = b.nu = n;
        if (n == 0 || b.M_lin.cols() != n) fail(who + ": mass matrix must be square and non-empty");
        if (b.D_lin.rows() != n || b.D_lin.cols() != n)
          fail(who + ": damping matrix must be " + std::to_string(n) + " x " + std::to_string(n));
        if (b.K_lin.rows() != n || b.K_lin.cols() != n)
          fail(who + ": stiffness matrix must be " + std::to_string(n) + " x " + std::to_string(n));
        if (b.f_lin.size() == 0) b.f_lin = Eigen::VectorXd::Zero(n);
        for (Eigen::SparseMatrix<double>* X : {&b.gyro_lin, &b.Kc_lin, &b.NB_lin}) {
          if (X->size() == 0) X->resize(n, n);
          if (X->rows() != n || X->cols() != n)
            fail(who + ": speed-proportional matrices must be " + std::to_string(n) + " x " + std::to_string(n));
        }
        if (b.spins) validate(b.spin, who + ": spin");
        if (b.f_lin.size() != n) fail(who + ": force vector must have " + std::to_string(n) + " entries");
        break;
      }
    }
    if (b.kind != BodyKind::kLinear && b.spins) fail(who + ": only linear bodies take a prescribed spin");
    if (b.q0.size() != b.nq) fail(who + ": initial position needs " + std::to_string(b.nq) + " entries");
    if (b.u0.size() != b.nu) fail(who + ": initial velocity needs " + std::to_string(b.nu) + " entries");
    if (!b.q0.allFinite() || !b.u0.allFinite()) fail(who + ": initial state must be finite");
    b.q_offset = nq;
    b.u_offset = nu;
    nq += b.nq;
    nu += b.nu;
  }
  model.nq = nq;
  model.nu = nu;
  if (nu == 0) fail("model: no bodies");

  for (const Frame& f : model.frames) {
    const std::string who = "frame '" + f.name + "'";
    unique("frame", f.name);
    if (f.body < -1 || f.body >= static_cast<int>(model.bodies.size()))
      fail(who + ": body index " + std::to_string(f.body) + " out of range");
    if (!f.r.allFinite() || !f.R.allFinite()) fail(who + ": position and orientation must be finite");
    if ((f.R.transpose() * f.R - Eigen::Matrix3d::Identity()).norm() > 1e-9)
      fail(who + ": orientation must be a rotation matrix");
    if (f.body >= 0) {
      const Body& b = model.bodies[static_cast<size_t>(f.body)];
      if (f.spinning && !b.spins) fail(who + ": marked spinning but body '" + b.name + "' has no spin");
      for (int k = 0; k < 3; ++k) {
        for (int dof : {f.translation_dof[k], f.rotation_dof[k]}) {
          if (dof != -1 && b.kind != BodyKind::kLinear)
            fail(who + ": node DOFs are only for linear bodies");
          if (dof < -1 || dof >= b.nu)
            fail(who + ": node DOF " + std::to_string(dof) + " out of range for body '" + b.name + "'");
        }
      }
    }
  }

  for (const SpringDamper& s : model.springs) {
    const std::string who = "spring-damper '" + s.name + "'";
    unique("spring", s.name);
    check_frame(model, s.frame1, who, "frame1");
    check_frame(model, s.frame2, who, "frame2");
    if (s.frame1 == s.frame2) fail(who + ": frame1 and frame2 must differ");
    if (!(s.k >= 0.0) || !std::isfinite(s.k)) fail(who + ": stiffness must be >= 0 N/m, got " + num(s.k) + " N/m");
    if (!(s.d >= 0.0) || !std::isfinite(s.d)) fail(who + ": damping must be >= 0 N s/m, got " + num(s.d) + " N s/m");
    if (!(s.l0 >= 0.0)) fail(who + ": unstretched length must be >= 0 m, got " + num(s.l0) + " m");
  }

  for (const ExternalLoad& l : model.loads) {
    const std::string who = "load '" + l.name + "'";
    unique("load", l.name);
    check_frame(model, l.frame, who, "frame");
    if (!l.F0.allFinite() || !l.M0.allFinite()) fail(who + ": force and torque must be finite");
    if (!std::isfinite(l.Omega_F) || !std::isfinite(l.phase_F)) fail(who + ": rotation must be finite");
    validate(l.shape, who);
  }

  int m = 0;
  for (const Joint& j : model.joints) {
    const std::string who = std::string(to_string(j.kind)) + " joint '" + j.name + "'";
    unique("joint", j.name);
    check_frame(model, j.frame1, who, "frame1");
    check_frame(model, j.frame2, who, "frame2");
    if (body_of(model, j.frame1) == body_of(model, j.frame2))
      fail(who + ": frame1 and frame2 are on the same body");
    if (!(j.d_viscous >= 0.0)) fail(who + ": viscous friction must be >= 0, got " + num(j.d_viscous));
    model.joint_row.push_back(m);
    model.joint_rows.push_back(joint_row_count(j.kind));
    m += joint_row_count(j.kind);
  }

  for (Contact& c : model.contacts) {
    const std::string who = std::string(to_string(c.kind)) + " contact '" + c.name + "'";
    unique("contact", c.name);
    check_frame(model, c.frame1, who, "frame1");
    check_frame(model, c.frame2, who, "frame2");
    if (body_of(model, c.frame1) == body_of(model, c.frame2))
      fail(who + ": both contours are on the same body");
    if (!(c.radius1 >= 0.0) || !std::isfinite(c.radius1))
      fail(who + ": radius1 must be >= 0 m, got " + num(c.radius1) + " m");
    if (c.kind == ContactKind::kSphereSphere && !(c.radius2 >= 0.0))
      fail(who + ": radius2 must be >= 0 m, got " + num(c.radius2) + " m");
    if (c.kind == ContactKind::kCircleInCircle && !(c.radius2 > c.radius1))
      fail(who + ": ring radius2 = " + num(c.radius2) + " m must exceed disk radius1 = " +
           num(c.radius1) + " m (clearance must be > 0)");
    if (c.kind == ContactKind::kSpherePlane) {
      if (!(c.normal.norm() > 0.0) || !c.normal.allFinite()) fail(who + ": plane normal must be non-zero");
      c.normal.normalize();
    }
    if (!(c.mu >= 0.0) || !std::isfinite(c.mu)) fail(who + ": friction coefficient mu must be >= 0, got " + num(c.mu));
    if (!(c.e >= 0.0 && c.e <= 1.0)) fail(who + ": restitution e must be in [0, 1], got " + num(c.e));
    model.contact_row.push_back(m);
    model.contact_rows.push_back(1 + friction_row_count(c.friction));
    m += 1 + friction_row_count(c.friction);
  }
  model.n_rows = m;

  validate(model.options);
  for (const auto& element : model.force_elements) element->validate(model);
  validate_control(model, unique);
  const Options& o = model.options;
  model.output_every =
      o.output_interval > 0.0 ? static_cast<int>(std::lround(o.output_interval / o.dt)) : 0;
  model.rigid_position_forces = has_rigid_position_forces(model);
  std::set<int> row_frames;
  for (const Joint& j : model.joints) row_frames.insert({j.frame1, j.frame2});
  for (const Contact& c : model.contacts) row_frames.insert({c.frame1, c.frame2});
  for (int f : row_frames) {
    const int b = body_of(model, f);
    if (b >= 0 && model.bodies[static_cast<size_t>(b)].kind != BodyKind::kLinear)
      model.rigid_row_frames.push_back(f);
  }
  model.step_frames = frames_read_by_step(model);
  return model;
}

const char* to_string(BodyKind kind) {
  switch (kind) {
    case BodyKind::kPlanar: return "planar";
    case BodyKind::kSpatial: return "spatial";
    case BodyKind::kLinear: return "linear";
  }
  return "?";
}
const char* to_string(JointKind kind) {
  switch (kind) {
    case JointKind::kRevolutePlanar: return "revolute";
    case JointKind::kPrismaticPlanar: return "prismatic";
    case JointKind::kFixedPlanar: return "fixed planar";
    case JointKind::kSpherical: return "spherical";
    case JointKind::kFixedSpatial: return "fixed";
  }
  return "?";
}
const char* to_string(ContactKind kind) {
  switch (kind) {
    case ContactKind::kSpherePlane: return "sphere-plane";
    case ContactKind::kCircleInCircle: return "circle-in-circle";
    case ContactKind::kSphereSphere: return "sphere-sphere";
  }
  return "?";
}
const char* to_string(ExplicitForcesAt at) {
  switch (at) {
    case ExplicitForcesAt::kPredicted: return "predicted";
    case ExplicitForcesAt::kBeginOfStep: return "begin-of-step";
  }
  return "?";
}
const char* to_string(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::kMoreauJeanTheta: return "moreau-jean-theta";
    case IntegratorKind::kMoreauMidpoint: return "moreau-midpoint";
    case IntegratorKind::kHalfExplicit: return "half-explicit";
  }
  return "?";
}

}  // namespace rubsim
