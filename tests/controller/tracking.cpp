#include "tests/controller/tracking.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "elements/active_bearing.h"
#include "elements/actuator.h"
#include "elements/elements.h"
#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/stages.h"
#include "engine/output.h"
#include "engine/step.h"

namespace rubsim::test {

control::RingTarget tracking_circle(double t) {
  // (TR1) and its first two derivatives
  const double w = kCircleOmega, R = kCircleRadius;
  const Eigen::Vector2d e(std::cos(w * t), std::sin(w * t)), e_t(-e(1), e(0));
  return control::RingTarget{R * e, R * w * e_t, -R * w * w * e};
}

namespace {

/// The plant of kRigLinkage: the five-body linkage (its ring frame at the origin), the sensors of
/// control::CascadeInput (the rotor probes read the ring frame: the prescribed target ignores
/// them), the controller on the linkage's own model and current map, and (TR2) as a rotating
/// force on the ring frame.
struct RigPlant {
  Model model;
  control::BearingModel bearing;
  std::array<int, 2> actuator{{-1, -1}};  ///< force elements of the actuators (their force F)
};

/// (TR2) on a frame: the force F(t) in the bearing plane; output F_y, F_z (as the stand-in's
/// RingLoad, so that plot.py finds links/ring load in either plant's file).
class FrameLoad : public ForceElement {
 public:
  FrameLoad(int frame, std::function<Eigen::Vector2d(double)> F) : frame_(frame), F_(std::move(F)) {}
  std::string name() const override { return "ring load"; }
  void add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const override {
    (void)model;
    const Eigen::Vector2d F = F_(data.t);
    add_frame_wrench(data.frames[static_cast<size_t>(frame_)], Eigen::Vector3d(F.x(), F.y(), 0.0),
                     Eigen::Vector3d::Zero(), h);
  }
  bool frames_read(std::vector<int>& frames) const override {
    frames.push_back(frame_);
    return true;
  }
  std::vector<std::string> output_labels() const override { return {"F_y [N]", "F_z [N]"}; }
  void output(const Model& model, const Data& data, double* values) const override {
    (void)model;
    const Eigen::Vector2d F = F_(data.t);
    values[0] = F.x();
    values[1] = F.y();
  }

 private:
  int frame_;
  std::function<Eigen::Vector2d(double)> F_;
};

/// The actuator forces [N] at the state of `data` (for F_peak of (TR3)).
using ActuatorForces = std::function<Eigen::Vector2d(const Model&, const Data&)>;

TrackingStats track_on(const TrackingRun& run, const Model& model, const ActuatorForces& forces);

RigPlant make_rig_plant(const TrackingRun& run, control::CascadeOptions o) {
  ModelBuilder b;
  b.options().dt = run.dt;
  b.options().t_end = run.t_end;
  b.options().output_interval = run.output_path.empty() ? 0.0 : o.T_c;
  const ActiveBearingParameters p;
  const ActiveBearing ab = add_active_bearing(b, p);
  RigPlant plant;
  plant.bearing = bearing_model(p);
  o.model = plant.bearing;
  const CurrentMap map = fit_current_map(p.actuator).map;
  o.current_compensation = [map](double F, double x) { return map.compensation(F, x); };
  std::vector<int> inputs;
  auto add = [&](const std::string& name, SensorKind kind, int frame_or_element, int axis_or_column) {
    Sensor s;
    s.name = name;  // as the stand-in names them (plot.py reads "ring y", "ring z")
    s.kind = kind;
    if (kind == SensorKind::kElementOutput) {
      s.element = frame_or_element;
      s.column = axis_or_column;
    } else {
      s.frame = frame_or_element;
      s.axis = axis_or_column;
    }
    inputs.push_back(b.add_sensor(s));
  };
  add("rotor y", SensorKind::kPosition, ab.ring_frame, 0);
  add("rotor z", SensorKind::kPosition, ab.ring_frame, 1);
  add("ring y", SensorKind::kPosition, ab.ring_frame, 0);
  add("ring z", SensorKind::kPosition, ab.ring_frame, 1);
  add("x60", SensorKind::kElementOutput, ab.actuator[0], Actuator::kDisplacement);
  add("x61", SensorKind::kElementOutput, ab.actuator[1], Actuator::kDisplacement);
  add("F60", SensorKind::kElementOutput, ab.actuator[0], Actuator::kForce);
  add("F61", SensorKind::kElementOutput, ab.actuator[1], Actuator::kForce);
  add("shaft speed", SensorKind::kAngularVelocity, ab.ring_frame, 2);
  const double F_dist = run.F_dist;
  if (F_dist > 0.0)  // (TR2)
    b.add_force_element(std::make_shared<FrameLoad>(ab.ring_frame, [F_dist](double t) {
      return Eigen::Vector2d(-F_dist * tracking_circle(t).r / kCircleRadius);
    }));
  plant.actuator = ab.actuator;
  b.add_controller(std::make_shared<control::CascadeController>(o), o.T_c, inputs,
                   {ab.current[0], ab.current[1]});
  if (!run.description.empty()) b.set_description(run.description);
  plant.model = b.build();
  return plant;
}

}  // namespace

TrackingStats track(const TrackingRun& run) {
  if (!(run.t_end > 0.0))
    throw std::invalid_argument("tracking run: t_end must be > 0 s, got " +
                                std::to_string(run.t_end) + " s");
  if (!(run.window > 0.0))
    throw std::invalid_argument("tracking run: the statistics window must be > 0 s, got " +
                                std::to_string(run.window) + " s");
  if (!(run.F_dist >= 0.0))
    throw std::invalid_argument("tracking run: disturbance amplitude F_dist must be >= 0 N, got " +
                                std::to_string(run.F_dist) + " N");
  control::CascadeOptions o;
  o.model = run.model;
  o.law = run.law;
  o.prescribed_target = tracking_circle;
  if (run.tweak) run.tweak(o);
  if (run.plant == TrackingPlant::kRigLinkage) {
    const RigPlant rig = make_rig_plant(run, o);
    const std::array<int, 2> act = rig.actuator;
    return track_on(run, rig.model, [act](const Model& model, const Data& data) {
      Eigen::Vector2d F;
      double v[8];
      for (int j = 0; j < 2; ++j) {
        model.force_elements[static_cast<size_t>(act[static_cast<size_t>(j)])]->output(model, data, v);
        F(j) = v[Actuator::kForce];
      }
      return F;
    });
  }
  const control::BearingModel& m = run.model;
  auto controller = std::make_shared<control::CascadeController>(o);
  BearingPlantOptions po;
  po.plant = m;
  po.dt = run.dt;
  po.t_end = run.t_end;
  po.description = run.description;
  // A row per controller sample: the rows hold exactly the samples (TR3) is taken over.
  if (!run.output_path.empty()) po.output_interval = po.T_c;
  // (TR2)
  const double F_dist = run.F_dist;
  if (F_dist > 0.0)
    po.ring_load = [F_dist](double t) {
      return Eigen::Vector2d(-F_dist * tracking_circle(t).r / kCircleRadius);
    };
  const BearingPlant plant = make_bearing_plant(po, controller);
  const double k_i = m.k_i_lin;
  return track_on(run, plant.model, [k_i](const Model&, const Data& data) {
    const auto& st = static_cast<const control::CascadeState&>(*data.controllers[0].state);
    return Eigen::Vector2d(k_i * st.i);  // the ideal actuators' force
  });
}

namespace {

/// (TR3) of the run on a built plant whose controller 0 is the cascade.
TrackingStats track_on(const TrackingRun& run, const Model& model, const ActuatorForces& forces) {
  Data data = make_data(model);
  std::unique_ptr<Output> output;
  if (!run.output_path.empty()) {
    output = std::make_unique<Output>(model, run.output_path);
    output->write(model, data);
  }
  reset_interval(data.interval_stats);
  TrackingStats r;
  long samples = 0, n = 0;
  const long steps = std::lround(run.t_end / run.dt);
  for (long s = 0; s < steps; ++s) {
    step(model, data);
    if (output && (s + 1) % model.output_every == 0) {
      output->write(model, data);
      reset_interval(data.interval_stats);
    }
    const auto& st = static_cast<const control::CascadeState&>(*data.controllers[0].state);
    if (st.samples == samples) continue;
    samples = st.samples;
    r.i.push_back(st.i(0));
    r.i.push_back(st.i(1));
    if (data.t < run.t_end - run.window - 1e-12) continue;
    // (TR3)
    const Eigen::Vector2d e = st.q_d - st.q;
    r.rms += e.cwiseAbs2();
    r.peak = r.peak.cwiseMax(e.cwiseAbs());
    r.F_peak = r.F_peak.cwiseMax(forces(model, data).cwiseAbs());
    r.amplitude = r.amplitude.cwiseMax(st.q_d.cwiseAbs());
    r.i_peak = std::max(r.i_peak, st.i.cwiseAbs().maxCoeff());
    ++n;
  }
  if (output) output->close();
  if (n == 0)
    throw std::invalid_argument("tracking run: no controller sample in the statistics window of " +
                                std::to_string(run.window) + " s");
  r.rms = (r.rms / static_cast<double>(n)).cwiseSqrt();
  r.samples = n;
  return r;
}

}  // namespace

std::string tracking_line(const std::string& what, const TrackingStats& r) {
  char line[320];
  std::snprintf(
      line, sizeof line,
      "[tracking] %-34s rms e60 %6.2f um, e61 %6.2f um | peak e60 %6.2f um, e61 %6.2f um | peak "
      "F60 %6.1f N, F61 %6.1f N",
      what.c_str(), r.rms(0) * 1e6, r.rms(1) * 1e6, r.peak(0) * 1e6, r.peak(1) * 1e6, r.F_peak(0),
      r.F_peak(1));
  return line;
}

}  // namespace rubsim::test
