#include "elements/regularised.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "base/format.h"
#include "contacts/geometry.h"
#include "engine/element.h"

namespace rubsim {

namespace {


[[noreturn]] void fail(const std::string& what) { throw ModelError(what); }

std::string who(const HuntCrossleyParameters& p) {
  return std::string("Hunt-Crossley ") + to_string(p.kind) + " contact '" + p.name + "'";
}

// The geometry of the set-valued contact of the same kind (engine/kinematics.cpp): the same
// kernels with the same frame axes, so both laws see one gap and one normal.
ContactGeometry geometry(const HuntCrossleyParameters& p, const FrameState& F1,
                         const FrameState& F2) {
  switch (p.kind) {
    case ContactKind::kSpherePlane:
      return sphere_plane(F1.r, p.radius1, F2.r, F2.R * p.normal);  // (K1)
    case ContactKind::kCircleInCircle:
      return circle_in_circle(F1.r, p.radius1, F2.r, p.radius2, F2.R.col(2), F2.R.col(0));  // (K2)
    case ContactKind::kSphereSphere:
      break;
  }
  return sphere_sphere(F1.r, p.radius1, F2.r, p.radius2, F2.R.col(1));  // (K4)
}

// Velocity of the material point p of the frame's body.
Eigen::Vector3d point_velocity(const FrameState& F, const Eigen::Vector3d& p) {
  return F.v + F.omega.cross(p - F.r);
}

}  // namespace

void hunt_crossley_law(double c_c, double alpha, double mu, double v_eps, double g_N, double gd_N,
                       const Eigen::Vector3d& gd_T, HuntCrossleyState& state) {
  state.g_N = g_N;
  state.delta = g_N < 0.0 ? -g_N : 0.0;  // (H1)
  state.delta_dot = -gd_N;               // (H1)
  state.gd_T = gd_T;
  state.closed = state.delta > 0.0;
  state.F_N = 0.0;
  state.F_T.setZero();
  if (!state.closed) return;
  const double elastic = c_c * state.delta * std::sqrt(state.delta);           // [T 2.72]
  state.F_N = std::max(0.0, elastic * (1.0 + 1.5 * alpha * state.delta_dot));  // (H2) [T 2.74]
  const double slip = gd_T.norm();
  if (mu > 0.0 && slip > 0.0) {
    // (H4) sat(|gd_T| / v_eps) gd_T / |gd_T|: linear below v_eps, unit direction above [T 2.76]
    const double scale = slip > v_eps ? 1.0 / slip : 1.0 / v_eps;
    state.F_T = (-mu * state.F_N * scale) * gd_T;
  }
}

HuntCrossleyContact::HuntCrossleyContact(HuntCrossleyParameters parameters)
    : p_(std::move(parameters)) {
  if (p_.name.empty()) fail("Hunt-Crossley contact: empty name");
  const std::string w = who(p_);
  if (p_.frame1 < 0)
    fail(w + ": frame1 index " + std::to_string(p_.frame1) + " does not name a frame");
  if (p_.frame2 < 0)
    fail(w + ": frame2 index " + std::to_string(p_.frame2) + " does not name a frame");
  if (p_.frame1 == p_.frame2) fail(w + ": frame1 and frame2 are the same frame");
  if (!(p_.radius1 >= 0.0) || !std::isfinite(p_.radius1))
    fail(w + ": radius1 must be >= 0 m, got " + num(p_.radius1) + " m");
  switch (p_.kind) {
    case ContactKind::kSpherePlane:
      if (!(p_.normal.norm() > 0.0) || !p_.normal.allFinite())
        fail(w + ": plane normal must be non-zero and finite");
      p_.normal.normalize();
      break;
    case ContactKind::kCircleInCircle:
      if (!(p_.radius1 > 0.0))
        fail(w + ": disk radius1 must be > 0 m, got " + num(p_.radius1) + " m");
      if (!(p_.radius2 > p_.radius1) || !std::isfinite(p_.radius2))
        fail(w + ": ring radius2 = " + num(p_.radius2) +
             " m must exceed disk radius1 = " + num(p_.radius1) + " m (clearance must be > 0)");
      break;
    case ContactKind::kSphereSphere:
      if (!(p_.radius2 >= 0.0) || !std::isfinite(p_.radius2))
        fail(w + ": radius2 must be >= 0 m, got " + num(p_.radius2) + " m");
      break;
  }
  if (!(p_.c_c > 0.0) || !std::isfinite(p_.c_c))
    fail(w + ": contact stiffness c_c must be > 0 N/m^1.5, got " + num(p_.c_c) + " N/m^1.5");
  if (!(p_.alpha >= 0.0) || !std::isfinite(p_.alpha))
    fail(w + ": damping alpha must be >= 0 s/m, got " + num(p_.alpha) + " s/m");
  if (!(p_.mu >= 0.0) || !std::isfinite(p_.mu))
    fail(w + ": friction coefficient mu must be >= 0, got " + num(p_.mu));
  if (!(p_.v_eps > 0.0) || !std::isfinite(p_.v_eps))
    fail(w + ": sat width v_eps must be > 0 m/s, got " + num(p_.v_eps) + " m/s");
  // (H6) the contour's size: the disk or sphere radius (the larger of two spheres)
  penetration_limit_ =
      p_.kind == ContactKind::kSphereSphere ? std::max(p_.radius1, p_.radius2) : p_.radius1;
  if (!(penetration_limit_ > 0.0)) penetration_limit_ = std::numeric_limits<double>::infinity();
}

// (H6) A contour pressed deeper than its own size (the disk's or the larger sphere's radius; no
// limit for a point contact) is no contact any more but a run that has blown up: the explicit
// force too stiff for dt (omega_c dt << 1 fails), or a law without a bound on the whirl it
// drives. Stops the run instead of letting it go on to 1e200 (only on the failure path:
// allocates).
void HuntCrossleyContact::fail_penetration(const Model& model, const Data& data,
                                           const HuntCrossleyState& s) const {
  throw SolverError(who(p_) + ": penetration " + num(s.delta) + " m at t = " + num(data.t) +
                    " s exceeds " + num(penetration_limit_) +
                    " m (the contour's size), F_N = " + num(s.F_N) +
                    " N: the run has blown up. Either the explicit Hunt-Crossley force is too "
                    "stiff for the step (it needs omega_c dt << 1, omega_c^2 = 1.5 c_c "
                    "delta^(1/2) / m; dt = " +
                    num(model.options.dt) + " s, c_c = " + num(p_.c_c) +
                    " N/m^1.5: a smaller dt or c_c, or the set-valued law), or the motion it "
                    "drives has no bound" +
                    (p_.slip == FrictionSlip::kSpin
                         ? " (the rotation-only slip (H3a) drives a whirl that no rolling limits)"
                         : ""));
}

std::vector<std::string> HuntCrossleyContact::output_labels() const {
  return {"g_N [m]", "delta' (penetration rate) [m/s]", "F_N (Hunt-Crossley force) [N]",
          "|F_T| (smoothed Coulomb force) [N]", "closed [-]"};
}

void HuntCrossleyContact::output(const Model& model, const Data& data, double* values) const {
  const HuntCrossleyState s = state(model, data);
  values[0] = s.g_N;
  values[1] = s.delta_dot;
  values[2] = s.F_N;
  values[3] = s.F_T.norm();
  values[4] = s.closed ? 1.0 : 0.0;
}

void HuntCrossleyContact::check_frames(const Model& model) const {
  const int n = static_cast<int>(model.frames.size());
  if (p_.frame1 >= n || p_.frame2 >= n) {
    fail(who(p_) + ": frame index " + std::to_string(std::max(p_.frame1, p_.frame2)) +
         " does not name a frame of the model (" + std::to_string(n) + " frames)");
  }
  if (model.frames[static_cast<size_t>(p_.frame1)].body ==
      model.frames[static_cast<size_t>(p_.frame2)].body)
    fail(who(p_) + ": both contours are on the same body");
}

HuntCrossleyState HuntCrossleyContact::state(const Model& model, const Data& data) const {
  check_frames(model);
  const FrameState& F1 = data.frames[static_cast<size_t>(p_.frame1)];
  const FrameState& F2 = data.frames[static_cast<size_t>(p_.frame2)];
  const ContactGeometry geo = geometry(p_, F1, F2);
  const Eigen::Vector3d v_rel = point_velocity(F1, geo.p1) - point_velocity(F2, geo.p2);
  const double gd_N = geo.n.dot(v_rel);               // (H1)
  Eigen::Vector3d gd_T = v_rel - gd_N * geo.n;  // (H3)
  if (p_.slip == FrictionSlip::kSpin) {         // (H3a) [T 2.75]: the rotation only
    const Eigen::Vector3d v_spin = F1.omega.cross(geo.p1 - F1.r) - F2.omega.cross(geo.p2 - F2.r);
    gd_T = v_spin - geo.n.dot(v_spin) * geo.n;
  }
  HuntCrossleyState s;
  s.n = geo.n;
  s.p1 = geo.p1;
  s.p2 = geo.p2;
  hunt_crossley_law(p_.c_c, p_.alpha, p_.mu, p_.v_eps, geo.g_N, gd_N, gd_T, s);  // (H2), (H4)
  return s;
}

void HuntCrossleyContact::add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const {
  const HuntCrossleyState s = state(model, data);
  if (!s.closed) return;
  if (s.delta > penetration_limit_) fail_penetration(model, data, s);
  const FrameState& F1 = data.frames[static_cast<size_t>(p_.frame1)];
  const FrameState& F2 = data.frames[static_cast<size_t>(p_.frame2)];
  const Eigen::Vector3d F = s.F_N * s.n + s.F_T;  // (H5) on contour 1
  add_frame_wrench(F1, F, (s.p1 - F1.r).cross(F), h);
  add_frame_wrench(F2, -F, (s.p2 - F2.r).cross(-F), h);
}

std::shared_ptr<const HuntCrossleyContact> add_hunt_crossley_contact(
    ModelBuilder& b, const std::string& name, ContactKind kind, int frame1, int frame2,
    const Eigen::Vector2d& radii, const Eigen::Vector3d& normal, double c_c, double alpha,
    double mu, double v_eps) {
  HuntCrossleyParameters p;
  p.name = name;
  p.kind = kind;
  p.frame1 = frame1;
  p.frame2 = frame2;
  p.radius1 = radii(0);
  p.radius2 = radii(1);
  p.normal = normal;
  p.c_c = c_c;
  p.alpha = alpha;
  p.mu = mu;
  p.v_eps = v_eps;
  return add_hunt_crossley_contact(b, std::move(p));
}

std::shared_ptr<const HuntCrossleyContact> add_hunt_crossley_contact(ModelBuilder& b,
                                                                     HuntCrossleyParameters p) {
  auto element = std::make_shared<const HuntCrossleyContact>(std::move(p));
  b.add_force_element(element);
  return element;
}

const HuntCrossleyContact* find_hunt_crossley_contact(const Model& model, const std::string& name) {
  for (const auto& element : model.force_elements) {
    const auto* contact = dynamic_cast<const HuntCrossleyContact*>(element.get());
    if (contact && contact->parameters().name == name) return contact;
  }
  return nullptr;
}

HuntCrossleyState hunt_crossley_state(const Model& model, const Data& data,
                                      const std::string& name) {
  const HuntCrossleyContact* contact = find_hunt_crossley_contact(model, name);
  if (!contact) throw std::invalid_argument("no Hunt-Crossley contact '" + name + "' in the model");
  return contact->state(model, data);
}

double hunt_crossley_alpha(double e, double v_in) {
  if (!(e > 0.0 && e <= 1.0))
    throw std::invalid_argument("Hunt-Crossley alpha: restitution e must be in (0, 1], got " +
                                num(e));
  if (!(v_in > 0.0) || !std::isfinite(v_in))
    throw std::invalid_argument("Hunt-Crossley alpha: impact velocity v_in must be > 0 m/s, got " +
                                num(v_in) + " m/s");
  return (1.0 - e) / v_in;
}

}  // namespace rubsim
