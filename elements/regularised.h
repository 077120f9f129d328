// Regularised contact: the Hunt-Crossley normal force with smoothed Coulomb friction of the
// thesis' first (SIMULINK) simulation [T 2.2.4], as a single-valued force element in h, on the
// same geometry kernels (contacts/geometry.h) as the set-valued contacts, so that both laws can be
// compared on the same case (design section 4: an alternative, not the default).
//
//   (H1) penetration and its rate    delta = -g_N,  delta' = -gd_N,
//        gd_N = n . (v1(p1) - v2(p2)),  v_i(p) = v_Fi + omega_Fi x (p - r_Fi)          [T 2.70]
//   (H2) Hunt-Crossley normal force  F_N = max(0, c_c delta^(3/2) (1 + 3/2 alpha delta'))
//        for delta > 0, else 0: elastic part c_c delta^n with the Hertz exponent n = 3/2 [T 2.72],
//        damping 3/2 alpha c_c delta^n delta' [T 2.73], together [T 2.74]; clamped at 0 so the
//        contact never pulls (no adhesion while it opens fast)
//   (H3) tangential relative velocity  gd_T = (I - n n^T) (v1(p1) - v2(p2))  (slip, includes
//        spin, whirl and the ring's own motion)
//  (H3a) or, with FrictionSlip::kSpin, the thesis' slip [T 2.75]: only the bodies' rotation,
//        gd_T = (I - n n^T) (omega_F1 x (p1 - r_F1) - omega_F2 x (p2 - r_F2)); for a disk of radius
//        R_d in a ring of radius R_a that is (Omega R_d - omega_AuxB R_a) t, the sign of
//        omega_rel = Omega - omega_AuxB up to the radii: the frames' translation (the whirl of the
//        rotor centre, the ring's motion) does not enter, so the friction cannot follow a rolling
//        motion to zero slip
//   (H4) smoothed Coulomb friction   F_T = -mu F_N sat(|gd_T| / v_eps) gd_T / |gd_T|,
//        sat x = sgn x for |x| > 1, x for |x| <= 1  [T 2.75-2.77]; below v_eps the force is
//        linear in the slip, F_T = -mu F_N gd_T / v_eps
//   (H5) contact force on contour 1 at p1: F = F_N n + F_T; on contour 2 at p2: -F; each applied
//        as the frame wrench (F, (p - r_F) x F), so the friction moment about the ring centre
//        (d_F / 2) |F_T| sat(...) [T 2.78] and the drive-torque demand on the rotor come out of
//        the lever arms p - r_F.
//   (H6) delta > R (the disk's or the larger sphere's radius; none for a point contact) is a
//        blown-up run, not a contact: add_h throws SolverError naming the contact, delta, F_N,
//        dt and c_c
//
// Notes on the thesis' form. [T 2.77] writes the sat on n_c omega_rel with the relative angular
// velocity omega_rel = Omega - omega_AuxB [rad/s]; here the sat acts on the slip velocity at the
// contact points, so v_eps = 1/n_c when n_c is read per unit slip velocity [s/m] (and
// v_eps ~ R_d / n_c for the thesis' angular n_c [s/rad]). The slip of (H3) also contains the whirl
// velocity of the rotor centre, which [T 2.75] neglects (FrictionSlip::kSpin, (H3a)); it lets
// the rotor roll (zero slip), which (H3a) excludes. Both drive the 12 mm rig's backward whirl.
// Hunt & Crossley relate alpha to the coefficient of restitution e at the impact velocity v_in by
// alpha = (1 - e) / v_in (with the 3/2 of (H2)); the relation holds for e near 1
// (tests/contacts/test_regularised.cpp measures the actual restitution).
//
// Time integration: the force is explicit in h and stiff; the step must resolve the contact
// oscillation, omega_c dt << 1 with omega_c^2 = (3/2) c_c delta^(1/2) / m. Moreau's midpoint scheme
// (kMoreauMidpoint) integrates the elastic part symplectically, and so does the theta scheme on
// rigid bodies (explicit forces at the predicted positions, decision 0004); evaluated at q_k (linear
// bodies, or explicit_forces_at = kBeginOfStep) it gains energy of order (omega_c dt)^2 / 4 per
// step on an undamped contact.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "engine/data.h"
#include "engine/model.h"
#include "engine/model_builder.h"

namespace rubsim {

/// The slip velocity the friction (H4) acts on.
enum class FrictionSlip {
  kContactPoints,  ///< (H3): the relative velocity of the material contact points (default)
  kSpin,           ///< (H3a): only the rotation of both contours, as [T 2.75] (omega_rel)
};

/// Parameters of a Hunt-Crossley contact (contour 1 on frame1, contour 2 on frame2). The geometry
/// follows engine/model.h's ContactKind and the set-valued contact of the same kind.
struct HuntCrossleyParameters {
  std::string name;
  ContactKind kind = ContactKind::kSpherePlane;
  int frame1 = -1, frame2 = -1;  ///< Model::frames indices
  double radius1 = 0.0;          ///< sphere / disk radius [m] (>= 0; disk of a ring contact > 0)
  double radius2 = 0.0;          ///< second sphere [m] (>= 0) or ring inner radius [m] (> radius1)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();  ///< plane normal in frame2 (sphere-plane)
  double c_c = 0.0;     ///< contact stiffness [N/m^(3/2)], > 0            (H2) [T 2.72]
  double alpha = 0.0;   ///< Hunt-Crossley damping [s/m], >= 0             (H2) [T 2.73]
  double mu = 0.0;      ///< Coulomb coefficient [-], >= 0 (0: frictionless) (H4) [T 2.75]
  double v_eps = 1e-3;  ///< slip velocity where sat saturates [m/s], > 0 (v_eps = 1/n_c) (H4)
  FrictionSlip slip = FrictionSlip::kContactPoints;  ///< (H3) or [T 2.75]'s (H3a)
};

/// The contact state at one instant, all vectors in world coordinates.
struct HuntCrossleyState {
  double g_N = 0.0;        ///< normal gap [m] (negative: penetration)
  double delta = 0.0;      ///< penetration max(0, -g_N) [m]                          (H1)
  double delta_dot = 0.0;  ///< penetration rate -gd_N [m/s]                           (H1)
  double F_N = 0.0;        ///< normal force magnitude [N], >= 0                       (H2)
  Eigen::Vector3d n = Eigen::Vector3d::Zero();     ///< unit normal, contour 2 into 1
  Eigen::Vector3d gd_T = Eigen::Vector3d::Zero();  ///< slip of 1 relative to 2 the friction acts
                                                   ///< on [m/s], (H3) or (H3a)
  Eigen::Vector3d F_T = Eigen::Vector3d::Zero();   ///< friction force on contour 1 [N]  (H4)
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();    ///< contact point on contour 1 [m]
  Eigen::Vector3d p2 = Eigen::Vector3d::Zero();    ///< contact point on contour 2 [m]
  bool closed = false;                             ///< delta > 0
};

/// (H1)-(H4) on plain inputs: the force law for a given gap g_N [m], normal relative velocity
/// gd_N [m/s] and slip gd_T [m/s] (world, tangent to the contact). Fills delta, delta_dot, F_N,
/// gd_T, F_T of `state` (leaves the geometry fields alone). No allocation.
void hunt_crossley_law(double c_c, double alpha, double mu, double v_eps, double g_N, double gd_N,
                       const Eigen::Vector3d& gd_T, HuntCrossleyState& state);

/// Hunt-Crossley contact with smoothed Coulomb friction as a ForceElement (H1)-(H5). add_h throws
/// SolverError (H6) when the penetration exceeds the contour's size (a blown-up run).
class HuntCrossleyContact : public ForceElement {
 public:
  /// Validates the parameters; throws ModelError naming the element and the quantity.
  explicit HuntCrossleyContact(HuntCrossleyParameters parameters);

  std::string name() const override { return p_.name; }
  /// Adds the wrenches (H5) of both contours to h. No allocation. Throws ModelError (naming the
  /// element) if the frame indices do not fit the model or both frames are on the same body.
  void add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const override;

  /// The contact state at data's frame states (after a step: the step's end state; after
  /// evaluate_frames: that state). No allocation. Throws as add_h.
  HuntCrossleyState state(const Model& model, const Data& data) const;

  /// Frame checks at ModelBuilder::build() (as add_h would throw later).
  void validate(const Model& model) const override { check_frames(model); }
  /// add_h and output read the two contour frames only.
  bool frames_read(std::vector<int>& frames) const override {
    frames.push_back(p_.frame1);
    frames.push_back(p_.frame2);
    return true;
  }
  /// links/<name>: g_N [m], delta' [m/s], F_N [N], |F_T| [N], closed [-].
  std::vector<std::string> output_labels() const override;
  void output(const Model& model, const Data& data, double* values) const override;

  const HuntCrossleyParameters& parameters() const { return p_; }

 private:
  void check_frames(const Model& model) const;
  [[noreturn]] void fail_penetration(const Model& model, const Data& data,
                                     const HuntCrossleyState& s) const;
  HuntCrossleyParameters p_;
  double penetration_limit_ = 0.0;  ///< (H6) [m]; infinite for a point contact
};

/// Builds a HuntCrossleyContact and adds it to the builder's force elements. `radii` =
/// (radius1, radius2) as in HuntCrossleyParameters; `normal` is used by sphere-plane only.
/// c_c [N/m^(3/2)], alpha [s/m], mu [-], v_eps [m/s]. Returns the element (it is shared with the
/// model) so that its state can be read. Throws ModelError for inadmissible parameters.
std::shared_ptr<const HuntCrossleyContact> add_hunt_crossley_contact(
    ModelBuilder& b, const std::string& name, ContactKind kind, int frame1, int frame2,
    const Eigen::Vector2d& radii, const Eigen::Vector3d& normal, double c_c, double alpha,
    double mu, double v_eps);

/// The same from a full parameter set (e.g. with FrictionSlip::kSpin).
std::shared_ptr<const HuntCrossleyContact> add_hunt_crossley_contact(ModelBuilder& b,
                                                                     HuntCrossleyParameters p);

/// The Hunt-Crossley contact named `name` among the model's force elements; nullptr if there is
/// none of that name and type.
const HuntCrossleyContact* find_hunt_crossley_contact(const Model& model, const std::string& name);

/// State of the Hunt-Crossley contact named `name` (see HuntCrossleyContact::state). Throws
/// std::invalid_argument if the model has no such contact.
HuntCrossleyState hunt_crossley_state(const Model& model, const Data& data,
                                      const std::string& name);

/// Damping alpha [s/m] that gives the restitution e at the impact velocity v_in [m/s] in Hunt &
/// Crossley's approximation, alpha = (1 - e) / v_in (accurate for e near 1). Throws
/// std::invalid_argument unless 0 < e <= 1 and v_in > 0.
double hunt_crossley_alpha(double e, double v_in);

}  // namespace rubsim
