// rig_frequency_fit: calibration of the two rig rotors (rotor/rigs.h) on the measured standing
// bending frequencies [T Tables 3.1, 3.2]; reproduces the search of docs/rig-parameters.md
// ("Frequency calibration").
//
//   (F1) r_i(p) = ln(f_i(p) / f_i^meas),  i = 1..5: 40 mm modes 1, 2 (110, 367 Hz) and
//        12 mm modes 1, 2, 3 (24, 97, 231 Hz)
//   (F2) p* = argmin_p sum_i r_i(p)^2,  lo <= p <= hi            (least squares on log f)
//   (F3) rms = sqrt(sum_i r_i(p*)^2 / 5),  max = max_i |f_i / f_i^meas - 1|
//
// p are a few of the quantities [T] does not give (kParameters: name, plausible range, reason).
// Every candidate model starts from the previous calibration (mounting only: k = 3.4e7 N/m,
// k_tilt = 600 N m/rad, big disks at C, 12 mm big disk 150 mm) and frees a set of parameters.
// (F2) is solved by Levenberg-Marquardt on transformed parameters (logarithm for stiffnesses and
// diameters, linear for lengths), forward differences, each step projected on the box.
//
// Output: (1) the candidate models with their best fits; (2) the six assignments of the three
// disks to A, B, C under the chosen model (M10); (3) the rms over a grid of (delta_big12,
// D_big12) with k and k_tilt fitted at each point; (4) the presets rig_40mm_shaft(),
// rig_12mm_shaft(); (5) the 40 mm rotor's 3x critical speeds against [T 3.1.2].
//
//   build/rotor/rig_frequency_fit          (Release: 1-2 min on 2 cores)
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rotor/modal.h"
#include "rotor/rigs.h"

namespace rr = rubsim::rotor;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kFreqs = 5;
/// [T Table 3.1] 40 mm modes 1, 2, then [T Table 3.2] 12 mm modes 1, 2, 3 [Hz].
constexpr std::array<double, kFreqs> kMeasured = {110.0, 367.0, 24.0, 97.0, 231.0};
constexpr std::array<const char*, kFreqs> kFreqName = {"40/1", "40/2", "12/1", "12/2", "12/3"};
/// E, G factor of a clamped (rigid) shaft segment; as kHubStiffening in rotor/model/rig_models.h.
constexpr double kClampStiffening = 1e3;
/// A clamped segment shorter than this [m] is left out (no element of zero length).
constexpr double kMinClampLength = 1e-4;

/// The free quantities of (F2).
enum Param : int {
  kK,            ///< translational mounting stiffness, both bearings, both rigs [N/m]
  kKTilt,        ///< moment stiffness of the mounting, both bearings, both rigs [N m/rad]
  kKTiltOpen,    ///< the open-end bearing's, when split per bearing [N m/rad]
  kKTilt40,      ///< the 40 mm rig's, when split per rig [N m/rad]
  kBigOffset,    ///< big disk's mid-plane beyond C, both rigs [m]
  kBigOffset12,  ///< the same, 12 mm rig only [m]
  kAuxOffset,    ///< auxiliary-bearing disk's mid-plane beyond B, both rigs [m]
  kDBig12,       ///< 12 mm rig's big-disk diameter [m] (J_d)
  kDBig40,       ///< 40 mm rig's big-disk diameter [m] (J_d)
  kClamp,        ///< clamped (rigid) shaft length under every disk / disk thickness [-]
  kParamCount,
};

struct ParamInfo {
  const char* name;
  double lo, hi;   ///< plausible range
  bool log_scale;  ///< fit ln p (stiffnesses, diameters) or p (lengths)
  double step;     ///< forward-difference step in the transformed parameter
  const char* reason;
};

const std::array<ParamInfo, kParamCount> kParameters = {{
    {"k [N/m]", 1e7, 1e8, true, 1e-4,
     "the 40 mm pair needs a few 1e7 (6e6 of [T]: 85 / 235 Hz, docs)"},
    {"k_tilt [N m/rad]", 10.0, 1e4, true, 1e-4,
     "ball bearing in its housing: small against the 40 mm shaft, of the 12 mm shaft's EI / L"},
    {"k_tilt,open [N m/rad]", 10.0, 1e4, true, 1e-4,
     "drive end beside the clutch, open end free: may differ"},
    {"k_tilt,40 [N m/rad]", 10.0, 1e5, true, 1e-4,
     "same housings, but the inner-race clamping grows with the shaft diameter"},
    {"delta_big [m]", -0.025, 0.025, false, 1e-4,
     "reference of C (mid-plane, face, clamping set) not in the text: +-(t/2 + set)"},
    {"delta_big12 [m]", -0.025, 0.025, false, 1e-4, "the same, on the 12 mm rig only"},
    {"delta_aux [m]", -0.025, 0.025, false, 1e-4, "the same for B"},
    {"D_big12 [m]", 0.10, 0.20, true, 1e-4, "photograph proportions; t = 36 .. 10 mm"},
    {"D_big40 [m]", 0.15, 0.30, true, 1e-4, "photograph proportions; t = 69 .. 17 mm"},
    {"clamp h [-]", 0.0, 1.5, false, 2e-2,
     "clamping set rigid over h t: 0 none, 1 the disk, 1.5 a protruding set"},
}};

using Values = std::array<double, kParamCount>;

/// Positions of the dimensions A, B, C (as in the presets) and which disk sits at which.
struct Layout {
  int magnetic = 0, auxiliary = 1, big = 2;  ///< index into {A, B, C}
};

/// The previous calibration (mounting only), from which every candidate starts.
Values previous_model() {
  Values p{};
  p[kK] = 3.4e7;
  p[kKTilt] = 600.0;
  p[kKTiltOpen] = p[kKTilt];
  p[kKTilt40] = p[kKTilt];
  p[kBigOffset] = 0.0;
  p[kBigOffset12] = 0.0;
  p[kAuxOffset] = 0.0;
  p[kDBig12] = 0.150;
  p[kDBig40] = 0.200;
  p[kClamp] = 0.0;
  return p;
}

double disk_thickness(const rr::RigDisk& d, double rho) {
  return d.m / (rho * kPi / 4.0 * (d.outer_diameter * d.outer_diameter - d.bore * d.bore));
}

/// The rig with the parameters p and the layout; `is40` picks the preset.
rr::RigData make_rig(bool is40, const Values& p, const Layout& layout) {
  rr::RigData rig = is40 ? rr::rig_40mm_shaft() : rr::rig_12mm_shaft();
  const std::array<double, 3> dims = {rig.magnetic_bearing_disk.z, rig.auxiliary_bearing_disk.z,
                                      rig.big_disk.z - (is40 ? 0.0 : rr::kBigDiskOffset12mm)};
  rig.magnetic_bearing_disk.z = dims[static_cast<std::size_t>(layout.magnetic)];
  rig.auxiliary_bearing_disk.z = dims[static_cast<std::size_t>(layout.auxiliary)] + p[kAuxOffset];
  rig.big_disk.z =
      dims[static_cast<std::size_t>(layout.big)] + p[kBigOffset] + (is40 ? 0.0 : p[kBigOffset12]);
  rig.big_disk.outer_diameter = is40 ? p[kDBig40] : p[kDBig12];
  rig.k_bearing = p[kK];
  rig.k_tilt_bearing = is40 ? p[kKTilt40] : p[kKTilt];
  return rig;
}

/// rig_definition with the open-end tilt stiffness and the clamped segments: the shaft under
/// each disk over h t (centred) rigid, E and G x kClampStiffening.
rr::RotorDefinition make_definition(const rr::RigData& rig, double k_tilt_open, double h) {
  rr::RotorDefinition def = rig_definition(rig);
  def.bearings[1].k_tilt = k_tilt_open;  // [0] drive end, [1] open end (rig_definition)
  if (!(h > 0.0)) return def;
  struct Clamp {
    double z0, z1;
  };
  std::vector<Clamp> clamps;
  std::vector<double> cuts = {0.0};
  double z = 0.0;
  for (const rr::ShaftSection& s : def.sections) cuts.push_back(z += s.length);
  for (const rr::RigDisk* d :
       {&rig.magnetic_bearing_disk, &rig.big_disk, &rig.auxiliary_bearing_disk}) {
    const double half = 0.5 * h * disk_thickness(*d, rig.rho);
    if (2 * half < kMinClampLength) continue;
    clamps.push_back({d->z - half, d->z + half});
    cuts.push_back(d->z - half);
    cuts.push_back(d->z + half);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end(),
                         [](double a, double b) { return std::abs(a - b) < 1e-9; }),
             cuts.end());
  const std::vector<double> z_old = node_positions(def.sections);
  std::vector<rr::ShaftSection> sections;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    rr::ShaftSection s = def.sections.front();  // uniform shaft
    s.length = cuts[i + 1] - cuts[i];
    const double zm = 0.5 * (cuts[i] + cuts[i + 1]);
    for (const Clamp& c : clamps)
      if (zm > c.z0 && zm < c.z1) {
        s.E *= kClampStiffening;
        s.G *= kClampStiffening;
      }
    sections.push_back(s);
  }
  const std::vector<double> z_new = node_positions(sections);
  for (rr::Disk& d : def.disks)
    d.node = rr::node_at(z_new, z_old[static_cast<std::size_t>(d.node)]);
  for (rr::Bearing& b : def.bearings)
    b.node = rr::node_at(z_new, z_old[static_cast<std::size_t>(b.node)]);
  def.sections = sections;
  return def;
}

std::vector<double> bending_hz(const rr::RotorDefinition& def) {
  std::vector<double> f =
      rr::frequencies(rr::standing_modes(rr::build_rotor(def)), rr::ModeKind::kBendingX);
  for (double& x : f) x /= 2 * kPi;
  return f;
}

/// The five frequencies [Hz] of (F1).
std::array<double, kFreqs> five(const Values& p, const Layout& layout) {
  const rr::RigData r40 = make_rig(true, p, layout), r12 = make_rig(false, p, layout);
  const std::vector<double> f40 = bending_hz(make_definition(r40, p[kKTilt40], p[kClamp]));
  const std::vector<double> f12 = bending_hz(make_definition(r12, p[kKTiltOpen], p[kClamp]));
  return {f40[0], f40[1], f12[0], f12[1], f12[2]};
}

Eigen::Matrix<double, kFreqs, 1> residual(const Values& p, const Layout& layout) {
  const std::array<double, kFreqs> f = five(p, layout);
  Eigen::Matrix<double, kFreqs, 1> r;
  for (int i = 0; i < kFreqs; ++i) r(i) = std::log(f[i] / kMeasured[i]);  // (F1)
  return r;
}

/// Ties the split tilt stiffnesses to k_tilt unless they are free.
Values tie(Values p, const std::vector<Param>& free) {
  auto is_free = [&](Param q) { return std::find(free.begin(), free.end(), q) != free.end(); };
  if (!is_free(kKTiltOpen)) p[kKTiltOpen] = p[kKTilt];
  if (!is_free(kKTilt40)) p[kKTilt40] = p[kKTilt];
  return p;
}

double to_y(Param q, double x) { return kParameters[q].log_scale ? std::log(x) : x; }
double to_x(Param q, double y) {
  const ParamInfo& in = kParameters[q];
  y = std::clamp(y, to_y(q, in.lo), to_y(q, in.hi));
  return in.log_scale ? std::exp(y) : y;
}

/// (F2) by Levenberg-Marquardt from p over the free parameters.
Values fit(Values p, const std::vector<Param>& free, const Layout& layout) {
  p = tie(p, free);
  Eigen::Matrix<double, kFreqs, 1> r = residual(p, layout);
  const int n = static_cast<int>(free.size());
  double lambda = 1e-2;
  for (int it = 0; it < 100 && n > 0; ++it) {
    Eigen::MatrixXd J(kFreqs, n);
    for (int j = 0; j < n; ++j) {
      const Param q = free[static_cast<std::size_t>(j)];
      Values w = p;
      double step = kParameters[q].step;
      if (to_y(q, p[q]) + step > to_y(q, kParameters[q].hi)) step = -step;  // stay in the box
      w[q] = to_x(q, to_y(q, p[q]) + step);
      J.col(j) = (residual(tie(w, free), layout) - r) / step;
    }
    const Eigen::MatrixXd A = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    for (int t = 0; t < 30 && !improved; ++t) {
      Eigen::MatrixXd B = A;
      B.diagonal() += lambda * A.diagonal().cwiseMax(1e-8);
      const Eigen::VectorXd d = -B.colPivHouseholderQr().solve(g);
      Values w = p;
      for (int j = 0; j < n; ++j) {
        const Param q = free[static_cast<std::size_t>(j)];
        w[q] = to_x(q, to_y(q, p[q]) + d(j));
      }
      w = tie(w, free);
      const Eigen::Matrix<double, kFreqs, 1> rw = residual(w, layout);
      if (d.allFinite() && rw.squaredNorm() < r.squaredNorm()) {
        const bool converged = r.squaredNorm() - rw.squaredNorm() < 1e-14;
        p = w;
        r = rw;
        lambda = std::max(lambda / 4, 1e-9);
        improved = true;
        if (converged) return p;
      } else {
        lambda *= 4;
      }
    }
    if (!improved) break;
  }
  return p;
}

struct Misfit {
  double rms = 0, max = 0;
};
Misfit misfit(const std::array<double, kFreqs>& f) {
  Misfit m;
  for (int i = 0; i < kFreqs; ++i) {
    m.rms += std::pow(std::log(f[i] / kMeasured[i]), 2);
    m.max = std::max(m.max, std::abs(f[i] / kMeasured[i] - 1));
  }
  m.rms = std::sqrt(m.rms / kFreqs);  // (F3)
  return m;
}

void print_fit_row(const char* name, const std::array<double, kFreqs>& f) {
  std::printf("%-44s", name);
  for (int i = 0; i < kFreqs; ++i)
    std::printf(" %7.2f (%+4.1f%%)", f[i], 100 * (f[i] / kMeasured[i] - 1));
  const Misfit m = misfit(f);
  std::printf("  rms %4.2f%%  max %4.1f%%\n", 100 * m.rms, 100 * m.max);
}

std::string format_values(const Values& p, const std::vector<Param>& free) {
  std::string s;
  char buf[96];
  for (Param q : free) {
    const double x = p[q];
    if (q == kBigOffset || q == kBigOffset12 || q == kAuxOffset || q == kDBig12 || q == kDBig40)
      std::snprintf(buf, sizeof buf, "%s%s = %.1f mm", s.empty() ? "" : ", ", kParameters[q].name,
                    1e3 * x);
    else
      std::snprintf(buf, sizeof buf, "%s%s = %.3g", s.empty() ? "" : ", ", kParameters[q].name, x);
    s += buf;
  }
  return s;
}

struct Candidate {
  const char* name;
  std::vector<Param> free;
};

}  // namespace

int main() {
  const Layout chosen_layout;  // A magnetic, B auxiliary, C big (docs)
  std::printf("Free parameters and plausible ranges:\n");
  for (const ParamInfo& in : kParameters)
    std::printf("  %-22s %9.3g .. %-9.3g %s\n", in.name, in.lo, in.hi, in.reason);

  std::printf("\n(1) Candidate models (measured 110 367 | 24 97 231 Hz):\n%-44s", "");
  for (const char* n : kFreqName) std::printf(" %16s", n);
  std::printf("\n");
  const std::vector<Candidate> candidates = {
      {"M0 mounting only: k, k_tilt (previous)", {kK, kKTilt}},
      {"M1 + J_d of the 12 mm big disk", {kK, kKTilt, kDBig12}},
      {"M2 + J_d of both big disks", {kK, kKTilt, kDBig12, kDBig40}},
      {"M3 + clamping sets rigid over h t", {kK, kKTilt, kClamp}},
      {"M4 + clamping sets + J_d (12 mm)", {kK, kKTilt, kClamp, kDBig12}},
      {"M5 + k_tilt per rig + J_d (12 mm)", {kK, kKTilt, kKTilt40, kDBig12}},
      {"M6 + k_tilt per bearing + J_d (12 mm)", {kK, kKTilt, kKTiltOpen, kDBig12}},
      {"M7 + k_tilt per bearing + clamps + J_d", {kK, kKTilt, kKTiltOpen, kClamp, kDBig12}},
      {"M8 + big disk beyond C (both rigs)", {kK, kKTilt, kBigOffset}},
      {"M9 + big disk beyond C (both) + J_d (12)", {kK, kKTilt, kBigOffset, kDBig12}},
      {"M10 + big disk beyond C (12 mm) + J_d *", {kK, kKTilt, kBigOffset12, kDBig12}},
      {"M11 + aux disk beyond B + J_d (12 mm)", {kK, kKTilt, kAuxOffset, kDBig12}},
      {"M12 M10 + clamping sets (5 for 5)", {kK, kKTilt, kBigOffset12, kDBig12, kClamp}},
  };
  for (const Candidate& c : candidates) {
    Values start = previous_model();
    if (std::find(c.free.begin(), c.free.end(), kClamp) != c.free.end()) start[kClamp] = 0.3;
    const Values p = fit(start, c.free, chosen_layout);
    print_fit_row(c.name, five(p, chosen_layout));
    std::printf("%-44s %s\n", "", format_values(p, c.free).c_str());
  }

  const std::vector<Param> chosen = {kK, kKTilt, kBigOffset12, kDBig12};
  std::printf("\n(2) Assignments of the disks to A, B, C under M10 (magnetic, auxiliary, big):\n");
  const char* dim = "ABC";
  for (const Layout& l : {Layout{0, 1, 2}, Layout{0, 2, 1}, Layout{1, 0, 2}, Layout{1, 2, 0},
                          Layout{2, 0, 1}, Layout{2, 1, 0}}) {
    const Values p = fit(previous_model(), chosen, l);
    char name[64];
    std::snprintf(name, sizeof name, "%c %c %c%s", dim[l.magnetic], dim[l.auxiliary], dim[l.big],
                  l.magnetic == 0 && l.auxiliary == 1 ? "  (chosen)" : "");
    print_fit_row(name, five(p, l));
    std::printf("%-44s %s\n", "", format_values(p, chosen).c_str());
  }

  std::printf("\n(3) rms [%%] of M10 with k, k_tilt fitted, over delta_big12 (rows), D_big12:\n");
  std::printf("%14s", "delta \\ D");
  const std::vector<double> diameters = {0.110, 0.120, 0.130, 0.140, 0.150, 0.160};
  for (double D : diameters) std::printf(" %6.0f mm", 1e3 * D);
  std::printf("\n");
  for (double delta = 0.0; delta <= 0.0301; delta += 0.005) {
    std::printf("%11.0f mm", 1e3 * delta);
    for (double D : diameters) {
      Values start = previous_model();
      start[kBigOffset12] = delta;
      start[kDBig12] = D;
      const Values p = fit(start, {kK, kKTilt}, chosen_layout);
      std::printf(" %9.2f", 100 * misfit(five(p, chosen_layout)).rms);
    }
    std::printf("\n");
  }

  std::printf("\n(4) Presets rig_40mm_shaft(), rig_12mm_shaft() (rounded M10):\n");
  const rr::RigData r40 = rr::rig_40mm_shaft(), r12 = rr::rig_12mm_shaft();
  const std::vector<double> f40 = bending_hz(rig_definition(r40));
  const std::vector<double> f12 = bending_hz(rig_definition(r12));
  print_fit_row("presets", {f40[0], f40[1], f12[0], f12[1], f12[2]});
  std::printf(
      "%-44s k = %.3g N/m, k_tilt = %.3g N m/rad, delta_big12 = %.1f mm, D_big12 = %.1f mm\n", "",
      r12.k_bearing, r12.k_tilt_bearing, 1e3 * rr::kBigDiskOffset12mm,
      1e3 * r12.big_disk.outer_diameter);

  std::printf(
      "\n(5) Cross-check [T 3.1.2]: the 3rd order meets the 40 mm rotor's first mode at"
      " 2230-2240 rpm;\n    3x critical speeds of the model (backward, forward):\n");
  auto criticals = [](const rr::RigData& rig) {
    std::vector<double> speeds;
    for (double n = 1900.0; n <= 2500.0; n += 2.0) speeds.push_back(rr::rpm(n));
    rr::CampbellOptions o;
    o.critical_orders = {3.0};
    const rr::CampbellDiagram d = rr::campbell(rr::build_rotor(rig_definition(rig)), speeds, o);
    std::string s;
    char buf[64];
    for (const rr::CriticalSpeed& c : rr::critical_speeds(d, 3.0)) {
      std::snprintf(buf, sizeof buf, " %.0f rpm", c.Omega * 30.0 / kPi);
      s += buf;
    }
    return s;
  };
  std::printf("%-44s%s\n", "presets (M10)", criticals(r40).c_str());
  const Values m9 = fit(previous_model(), {kK, kKTilt, kBigOffset, kDBig12}, chosen_layout);
  std::printf("%-44s%s\n", "M9 (common big-disk offset)",
              criticals(make_rig(true, m9, chosen_layout)).c_str());
  return 0;
}
