#include "tests/controller/bearing_plant.h"

#include <Eigen/SparseCore>
#include <stdexcept>

#include "elements/cascade.h"
#include "engine/data.h"
#include "engine/model_builder.h"

namespace rubsim::test {

void IdealActuators::add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const {
  const int off = model.bodies[static_cast<size_t>(body_)].u_offset;
  for (int j = 0; j < 2; ++j) h(off + j) += k_i_ * data.signals(signals_[static_cast<size_t>(j)]);
}

void IdealActuators::output(const Model&, const Data& data, double* values) const {
  for (int j = 0; j < 2; ++j) values[j] = k_i_ * data.signals(signals_[static_cast<size_t>(j)]);
}

void RingLoad::add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const {
  const int off = model.bodies[static_cast<size_t>(body_)].u_offset;
  h.segment<2>(off) += J_.transpose() * F_(data.t_eval);
}

void RingLoad::output(const Model&, const Data& data, double* values) const {
  const Eigen::Vector2d F = F_(data.t);
  values[0] = F(0);
  values[1] = F(1);
}

namespace {

Eigen::SparseMatrix<double> sparse(const Eigen::Matrix2d& A) { return A.sparseView(0.0, 0.0); }

}  // namespace

BearingPlant make_bearing_plant(const BearingPlantOptions& o,
                                std::shared_ptr<const Controller> controller) {
  ModelBuilder b;
  b.options().dt = o.dt;
  b.options().t_end = o.t_end;
  b.options().output_interval = o.output_interval;
  b.set_description(o.description);
  BearingPlant p;
  const control::BearingModel& m = o.plant;
  p.linkage = b.add_linear_body("linkage", sparse(m.M), sparse(m.D), sparse(m.C),
                                Eigen::VectorXd::Zero(2), o.q0, Eigen::VectorXd::Zero(2));
  const int f60 =
      b.add_node_frame("x60", p.linkage, Eigen::Vector3d::Zero(), {{0, -1, -1}}, {{-1, -1, -1}});
  const int f61 =
      b.add_node_frame("x61", p.linkage, Eigen::Vector3d::Zero(), {{1, -1, -1}}, {{-1, -1, -1}});
  const int s60 = b.add_signal("i60"), s61 = b.add_signal("i61");
  p.actuators = b.force_element_count();
  b.add_force_element(std::make_shared<IdealActuators>(p.linkage, m.k_i_lin, s60, s61));
  if (o.ring_load) {
    p.ring_load = b.force_element_count();
    b.add_force_element(std::make_shared<RingLoad>(p.linkage, m.J, o.ring_load));
  }

  std::uint64_t seed = 11;
  auto probe = [&](const std::string& name, double noise, double latency = 0.0) {
    Sensor s;
    s.name = name;
    s.noise_std = noise;
    s.latency = latency;
    s.seed = seed++;
    return s;
  };
  std::vector<int> sensors(control::CascadeInput::kCount, -1);
  using In = control::CascadeInput;
  // Rotor centre.
  if (o.jeffcott) {
    const JeffcottRotor& r = o.rotor;
    Eigen::SparseMatrix<double> Mr(2, 2), Dr(2, 2), Kr(2, 2);
    for (int j = 0; j < 2; ++j) {
      Mr.insert(j, j) = r.m;
      Dr.insert(j, j) = r.d;
      Kr.insert(j, j) = r.k;
    }
    p.rotor = b.add_linear_body("rotor", Mr, Dr, Kr, Eigen::VectorXd::Zero(2),
                                Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2));
    const int disk =
        b.add_node_frame("disk", p.rotor, Eigen::Vector3d::Zero(), {{0, 1, -1}}, {{-1, -1, -1}});
    const int ring =
        b.add_node_frame("ring", p.linkage, Eigen::Vector3d::Zero(), {{0, 1, -1}}, {{-1, -1, -1}});
    ExternalLoad unbalance;
    unbalance.name = "unbalance";
    unbalance.frame = disk;
    unbalance.F0 = Eigen::Vector3d(r.F_u, 0.0, 0.0);
    unbalance.shape.kind = TimeFunctionKind::kTable;
    unbalance.shape.table_t = {r.t_on, r.t_on + r.T_ramp, r.t_off, r.t_off + r.T_ramp};
    unbalance.shape.table_f = {0.0, 1.0, 1.0, 0.0};
    unbalance.rotating = true;
    unbalance.Omega_F = o.Omega;
    b.add_load(unbalance);
    Contact c;
    c.name = "rub";
    c.kind = ContactKind::kCircleInCircle;
    c.frame1 = disk;
    c.frame2 = ring;
    c.radius1 = r.R_disk;
    c.radius2 = r.R_disk + r.delta0;
    p.contact = b.add_contact(c);
    for (int a = 0; a < 2; ++a) {
      Sensor s = probe(a == 0 ? "rotor y" : "rotor z", o.noise_q, o.latency);
      s.kind = SensorKind::kPosition;
      s.frame = disk;
      s.axis = a;
      sensors[static_cast<size_t>(In::kRotorY + a)] = b.add_sensor(s);
    }
  } else {
    for (int a = 0; a < 2; ++a) {
      Sensor s = probe(a == 0 ? "rotor y" : "rotor z", o.noise_q, o.latency);
      s.kind = SensorKind::kCustom;
      const auto orbit = o.rotor_orbit;
      s.custom = [orbit, a](const Model&, const Data& d) { return orbit ? orbit(d.t)(a) : 0.0; };
      sensors[static_cast<size_t>(In::kRotorY + a)] = b.add_sensor(s);
    }
  }
  // Ring centre r_M = J q.
  if (o.jeffcott && !m.J.isIdentity())
    throw std::invalid_argument(
        "bearing plant: a Jeffcott rotor needs J = I (the ring is a node frame at q)");
  for (int a = 0; a < 2; ++a) {
    Sensor s = probe(a == 0 ? "ring y" : "ring z", o.noise_q, o.latency);
    s.kind = SensorKind::kCustom;
    const Eigen::Matrix2d J = m.J;
    const int body = p.linkage;
    s.custom = [J, a, body](const Model& model, const Data& d) {
      const int off = model.bodies[static_cast<size_t>(body)].q_offset;
      return J(a, 0) * d.q(off) + J(a, 1) * d.q(off + 1);
    };
    sensors[static_cast<size_t>(In::kRingY + a)] = b.add_sensor(s);
  }
  // Actuator displacements and load washers.
  for (int j = 0; j < 2; ++j) {
    Sensor x = probe(j == 0 ? "x60" : "x61", o.noise_q, o.latency);
    x.kind = SensorKind::kPosition;
    x.frame = j == 0 ? f60 : f61;
    x.axis = 0;
    sensors[static_cast<size_t>(In::kX60 + j)] = b.add_sensor(x);
    Sensor F = probe(j == 0 ? "F60" : "F61", o.noise_F);
    F.kind = SensorKind::kElementOutput;
    F.element = p.actuators;
    F.column = j;
    sensors[static_cast<size_t>(In::kF60 + j)] = b.add_sensor(F);
  }
  Sensor w = probe("shaft speed", 0.0);
  w.kind = SensorKind::kCustom;
  const double Omega = o.Omega;
  w.custom = [Omega](const Model&, const Data&) { return Omega; };
  sensors[static_cast<size_t>(In::kShaftSpeed)] = b.add_sensor(w);

  b.add_controller(std::move(controller), o.T_c, sensors, {s60, s61}, o.delay);
  p.model = b.build();
  return p;
}

control::BearingModel asymmetric_bearing_model() {
  control::BearingModel m;
  m.M << 1.0, 0.2, 0.2, 5.0;       // [kg]: actuator 61 carries the ring
  m.D << 20.0, 4.0, 4.0, 60.0;     // [N s/m]: joint friction
  m.C << 3e4, 4e3, 4e3, 6e4;       // [N/m]: membranes
  m.J << -0.75, 0.68, 0.66, 0.72;  // [-]: x61 moves the ring along about (1, 1), x60 across
  m.k_i_lin = 190.0;
  m.i_max = 5.0;
  m.stroke = 1e-3;
  return m;
}

}  // namespace rubsim::test
