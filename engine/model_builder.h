// ModelBuilder: the C++ API that assembles a Model. build() lays out the DOFs and constraint rows
// and validates every element once; errors name the element and the quantity.
#pragma once

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "engine/model.h"

namespace rubsim {

/// Thrown for an inadmissible model or option; what() names the element and the quantity.
class ModelError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class ModelBuilder {
 public:
  /// Planar rigid body, q = (x, y, phi), u = (vx, vy, omega); J about the COM [kg m^2].
  /// Also creates a frame of the same name at the COM. Returns the body index.
  int add_planar_body(const std::string& name, double m, double J, const Eigen::Vector3d& q0,
                      const Eigen::Vector3d& u0 = Eigen::Vector3d::Zero());
  /// Spatial rigid body with inertia I (body frame, about the COM), initial pose (r0, R0) and
  /// velocities v0 (world) and omega0 (body frame). Also creates a frame of the same name.
  int add_spatial_body(const std::string& name, double m, const Eigen::Matrix3d& I,
                       const Eigen::Vector3d& r0,
                       const Eigen::Quaterniond& R0 = Eigen::Quaterniond::Identity(),
                       const Eigen::Vector3d& v0 = Eigen::Vector3d::Zero(),
                       const Eigen::Vector3d& omega0 = Eigen::Vector3d::Zero());
  /// Linear flexible body M u' = f - D u - K q with n = M.rows() DOFs.
  int add_linear_body(const std::string& name, const Eigen::SparseMatrix<double>& M,
                      const Eigen::SparseMatrix<double>& D, const Eigen::SparseMatrix<double>& K,
                      const Eigen::VectorXd& f, const Eigen::VectorXd& q0,
                      const Eigen::VectorXd& u0);
  /// Prescribed spin Omega(t) [rad/s] of a linear body with its speed-proportional matrices
  /// (gyroscopic G, circulatory K_c, angular-acceleration N_B; empty matrices count as zero).
  void set_spin(int body, const TimeFunction& Omega, const Eigen::SparseMatrix<double>& G,
                const Eigen::SparseMatrix<double>& K_c, const Eigen::SparseMatrix<double>& N_B);
  /// Frame on body `body` (-1: ground) at r with orientation R in the body frame.
  int add_frame(const std::string& name, int body, const Eigen::Vector3d& r,
                const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity());
  /// Frame on a node of a linear body, following the given local DOFs (-1: none).
  int add_node_frame(const std::string& name, int body, const Eigen::Vector3d& r_ref,
                     const std::array<int, 3>& translation_dof,
                     const std::array<int, 3>& rotation_dof, bool spinning = false);
  int add_spring(const SpringDamper& spring);
  int add_load(const ExternalLoad& load);
  int add_joint(const Joint& joint);
  int add_contact(const Contact& contact);
  void add_force_element(std::shared_ptr<const ForceElement> element);
  /// Observer (engine/observer.h): its series are written with the other elements' rows.
  void add_observer(std::shared_ptr<const Observer> observer);
  /// Signal (engine/control.h) with its value before the first controller sample and its unit.
  int add_signal(const std::string& name, double initial = 0.0, const std::string& unit = "-");
  /// Sensor (engine/control.h); returns its index.
  int add_sensor(const Sensor& sensor);
  /// Sampled controller with period T_c [s] (an integer multiple of dt), reading the sensors in
  /// the given order and writing its outputs to the given signals; `delay`: one period of
  /// computation delay. Returns its index.
  int add_controller(std::shared_ptr<const Controller> controller, double period,
                     const std::vector<int>& sensors, const std::vector<int>& outputs,
                     bool delay = false);
  void set_gravity(const Eigen::Vector3d& g) { model_.options.gravity = g; }
  void set_body_gravity(int body, bool on);
  /// Gravity on a linear body: Body::gravity_lin (nu x 3 [kg]); the body then has gravity on.
  void set_linear_gravity(int body, const Eigen::MatrixXd& gravity_lin);
  /// Output column labels of a linear body's q and u (Body::q_labels, u_labels; nq and nu each).
  void set_linear_labels(int body, const std::vector<std::string>& q_labels,
                         const std::vector<std::string>& u_labels);
  Options& options() { return model_.options; }
  void set_description(const std::string& text) { model_.description = text; }

  int find_frame(const std::string& name) const { return model_.find_frame(name); }
  int find_body(const std::string& name) const { return model_.find_body(name); }
  int find_signal(const std::string& name) const { return model_.find_signal(name); }
  int find_sensor(const std::string& name) const { return model_.find_sensor(name); }
  /// Force elements added so far (the index of the next one).
  int force_element_count() const { return static_cast<int>(model_.force_elements.size()); }

  /// Validates and returns the model; the builder is left empty. Throws ModelError.
  Model build();

 private:
  Model model_;
};

/// Throws ModelError naming the option if the options are inadmissible.
void validate(const Options& options);

}  // namespace rubsim
