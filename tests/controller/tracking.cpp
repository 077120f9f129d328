#include "tests/controller/tracking.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "engine/data.h"
#include "engine/output.h"
#include "engine/step.h"

namespace rubsim::test {

control::RingTarget tracking_circle(double t) {
  // (TR1) and its first two derivatives
  const double w = kCircleOmega, R = kCircleRadius;
  const Eigen::Vector2d e(std::cos(w * t), std::sin(w * t)), e_t(-e(1), e(0));
  return control::RingTarget{R * e, R * w * e_t, -R * w * w * e};
}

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
  const control::BearingModel& m = run.model;
  control::CascadeOptions o;
  o.model = m;
  o.law = run.law;
  o.prescribed_target = tracking_circle;
  if (run.tweak) run.tweak(o);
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
  Data data = make_data(plant.model);
  std::unique_ptr<Output> output;
  if (!run.output_path.empty()) {
    output = std::make_unique<Output>(plant.model, run.output_path);
    output->write(plant.model, data);
  }
  TrackingStats r;
  long samples = 0, n = 0;
  const long steps = std::lround(run.t_end / run.dt);
  for (long s = 0; s < steps; ++s) {
    step(plant.model, data);
    if (output && (s + 1) % plant.model.output_every == 0) output->write(plant.model, data);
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
    r.F_peak = r.F_peak.cwiseMax((m.k_i_lin * st.i).cwiseAbs());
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
