#include "rotor/model/rub_observer.h"

#include <stdexcept>

#include "engine/data.h"
#include "engine/model.h"

namespace rubsim::rotor {

std::vector<std::string> rub_state_labels() {
  return {"t_end [s]",           "state [-]",           "contact fraction [-]",
          "impacts [-]",         "whirl ratio [-]",     "peak force la_N [N]",
          "mean force la_N [N]", "max orbit radius [m]"};
}

std::vector<std::string> rotor_phase_labels() {
  return {"x [m]",       "y [m]",
          "psi [rad]",   "psi unwrapped [rad]",
          "gamma [rad]", "la_N (contact force) [N]",
          "contact [-]"};
}

std::vector<ObserverSeries> rub_state_series(double delta0) {
  std::vector<std::string> names;
  for (int k = 0; k < kRubStateCount; ++k) names.push_back(to_string(static_cast<RubState>(k)));
  ObserverSeries phase{"observers/rotor_phase",
                       "rotor centre relative to the ring centre and its phase angle psi "
                       "[T Fig. 2.22 b], spin angle gamma, rub contact force",
                       rotor_phase_labels(),
                       {},
                       {}};
  ObserverSeries state{"observers/rub_state",
                       "rub state per revolution (rotor/rub_state.h RS1-RS10): state codes in "
                       "`State Names`",
                       rub_state_labels(),
                       {{"clearance [m]", delta0}},
                       {{"State Names", names}}};
  return {std::move(state), std::move(phase)};
}

std::array<double, 9> rub_state_row(const RevolutionStats& r) {
  return {r.t_begin,          r.t_end,           static_cast<double>(r.state),
          r.contact_fraction, static_cast<double>(r.impacts),
          r.whirl_ratio,      r.peak_force,      r.mean_force,
          r.max_radius};
}

std::vector<ObserverSeries> RubStateObserver::series(const Model& model) const {
  RubRecipe recipe;
  if (!find_rub_recipe(model, recipe)) return {};
  return rub_state_series(recipe.delta0);
}

std::unique_ptr<ObserverState> RubStateObserver::make_state(const Model& model) const {
  auto s = std::make_unique<State>();
  if (!find_rub_recipe(model, s->recipe)) return nullptr;
  try {
    s->classifier.emplace(s->recipe.delta0);
  } catch (const std::invalid_argument& e) {
    s->error = e.what();  // reported in the run summary, as every classification error
  }
  return s;
}

void RubStateObserver::observe(const Model& model, const Data& data, ObserverState& state,
                               ObserverRows& rows) const {
  State& s = static_cast<State&>(state);
  ++s.samples;
  if (!s.error.empty()) return;
  const RubSample sample = rub_sample(model, data, s.recipe);
  try {
    s.classifier->push(sample.t, sample.x, sample.y, sample.gamma, sample.contact, sample.la_N);
  } catch (const std::invalid_argument& e) {
    s.error = e.what();
    return;
  }
  // (RS4) the revolutions closed by this sample (series 0), then the sample's phase (series 1).
  const std::vector<RevolutionStats>& revolutions = s.classifier->revolutions();
  for (; s.revolutions_written < revolutions.size(); ++s.revolutions_written) {
    const std::array<double, 9> row = rub_state_row(revolutions[s.revolutions_written]);
    rows.append(0, row.data(), 9);
  }
  const double row[8] = {sample.t,
                         sample.x,
                         sample.y,
                         s.classifier->phase(),
                         s.classifier->phase_unwrapped(),
                         s.classifier->gamma(),
                         sample.la_N,
                         sample.contact ? 1.0 : 0.0};
  rows.append(1, row, 8);
}

const RubStateObserver::State* find_rub_state(const Model& model, const Data& data) {
  for (size_t o = 0; o < model.observers.size() && o < data.observers.size(); ++o)
    if (dynamic_cast<const RubStateObserver*>(model.observers[o].get()) != nullptr)
      return static_cast<const RubStateObserver::State*>(data.observers[o].get());
  return nullptr;
}

}  // namespace rubsim::rotor
