#include "rotor/shaft.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rubsim::rotor {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Triplets = std::vector<Eigen::Triplet<double>>;

[[noreturn]] void fail(const std::string& who, const std::string& what, double got,
                       const char* unit) {
  std::ostringstream s;
  s << who << ": " << what << ", got " << got << (unit[0] != '\0' ? " " : "") << unit;
  throw std::invalid_argument(s.str());
}

void require_positive(const std::string& who, const char* name, double v, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v)) fail(who, std::string(name) + " must be > 0", v, unit);
}

void require_nonnegative(const std::string& who, const char* name, double v, const char* unit) {
  if (!(v >= 0.0) || !std::isfinite(v)) fail(who, std::string(name) + " must be >= 0", v, unit);
}

void require_finite(const std::string& who, const char* name, double v, const char* unit) {
  if (!std::isfinite(v)) fail(who, std::string(name) + " must be finite", v, unit);
}

std::string indexed(const char* kind, std::size_t i) {
  return std::string(kind) + " " + std::to_string(i);
}

void validate_section(const ShaftSection& s, std::size_t i) {
  const std::string who = indexed("shaft section", i);
  require_positive(who, "length", s.length, "m");
  require_positive(who, "outer diameter", s.outer_diameter, "m");
  require_nonnegative(who, "inner diameter", s.inner_diameter, "m");
  if (!(s.inner_diameter < s.outer_diameter)) {
    std::ostringstream what;
    what << "inner diameter must be < outer diameter " << s.outer_diameter << " m";
    fail(who, what.str(), s.inner_diameter, "m");
  }
  require_positive(who, "Young's modulus E", s.E, "Pa");
  require_positive(who, "shear modulus G", s.G, "Pa");
  require_positive(who, "density rho", s.rho, "kg/m^3");
  require_nonnegative(who, "damping time eta", s.eta, "s");
  require_nonnegative(who, "shear coefficient", s.shear_coefficient, "");
  if (s.shear_coefficient > 1.0)
    fail(who, "shear coefficient must be <= 1", s.shear_coefficient, "");
  if (s.shear_coefficient > 0.0 && s.beam != BeamTheory::kTimoshenko)
    fail(who, "a shear coefficient needs the Timoshenko beam theory", s.shear_coefficient, "");
  if (s.beam == BeamTheory::kTimoshenko && s.shear_coefficient == 0.0) {
    const double nu = s.E / (2.0 * s.G) - 1.0;
    if (!(nu > -1.0 && nu <= 0.5)) {
      fail(who,
           "Cowper's shear coefficient needs Poisson's ratio E / (2 G) - 1 in (-1, 0.5] (or give "
           "the shear coefficient)",
           nu, "");
    }
  }
  if (s.n_elements < 0) fail(who, "element count must be >= 0", s.n_elements, "");
  require_nonnegative(who, "max element length", s.max_element_length, "m");
}

int element_count(const ShaftSection& s) {
  if (s.n_elements > 0) return s.n_elements;
  if (s.max_element_length > 0.0) {
    // Tiny tolerance so that L = n * max_length gives n elements, not n + 1.
    return std::max(1, static_cast<int>(std::ceil(s.length / s.max_element_length - 1e-9)));
  }
  return 1;
}

void require_node(const std::string& who, int node, int n_nodes) {
  if (node < 0 || node >= n_nodes) {
    std::ostringstream s;
    s << who << ": node " << node << " does not exist (the shaft has nodes 0.." << n_nodes - 1
      << ")";
    throw std::invalid_argument(s.str());
  }
}

void validate_disk(const Disk& d, std::size_t i, int n_nodes) {
  const std::string who = indexed("disk", i);
  require_node(who, d.node, n_nodes);
  require_nonnegative(who, "mass m", d.m, "kg");
  require_nonnegative(who, "polar inertia J_p", d.J_p, "kg m^2");
  require_nonnegative(who, "diametral inertia J_d", d.J_d, "kg m^2");
  require_nonnegative(who, "eccentricity", d.eccentricity, "m");
  require_finite(who, "phase", d.phase, "rad");
}

void validate_bearing(const Bearing& b, std::size_t i, int n_nodes) {
  const std::string who = indexed("bearing", i);
  require_node(who, b.node, n_nodes);
  require_nonnegative(who, "k_xx", b.k_xx, "N/m");
  require_nonnegative(who, "k_yy", b.k_yy, "N/m");
  require_finite(who, "k_xy", b.k_xy, "N/m");
  require_finite(who, "k_yx", b.k_yx, "N/m");
  require_nonnegative(who, "d_xx", b.d_xx, "N s/m");
  require_nonnegative(who, "d_yy", b.d_yy, "N s/m");
  require_finite(who, "d_xy", b.d_xy, "N s/m");
  require_finite(who, "d_yx", b.d_yx, "N s/m");
  require_nonnegative(who, "k_tilt", b.k_tilt, "N m/rad");
  require_nonnegative(who, "d_tilt", b.d_tilt, "N m s/rad");
  require_nonnegative(who, "k_phi", b.k_phi, "N m/rad");
  require_nonnegative(who, "d_phi", b.d_phi, "N m s/rad");
}

void add_element(Triplets& t, const ElementMatrix& e, int first_dof) {
  for (int j = 0; j < kElementDofs; ++j) {
    for (int i = 0; i < kElementDofs; ++i) {
      if (e(i, j) != 0.0) t.emplace_back(first_dof + i, first_dof + j, e(i, j));
    }
  }
}

void add(Triplets& t, int i, int j, double v) {
  if (v != 0.0) t.emplace_back(i, j, v);
}

Eigen::SparseMatrix<double> to_sparse(int n, const Triplets& t) {
  Eigen::SparseMatrix<double> m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

}  // namespace

Disk disk_from_geometry(int node, double outer_diameter, double bore, double thickness,
                        double rho) {
  const std::string who = "disk_from_geometry";
  require_positive(who, "outer diameter", outer_diameter, "m");
  require_nonnegative(who, "bore", bore, "m");
  if (!(bore < outer_diameter)) fail(who, "bore must be < outer diameter", bore, "m");
  require_positive(who, "thickness", thickness, "m");
  require_positive(who, "density rho", rho, "kg/m^3");
  Disk d;
  d.node = node;
  d.m = rho * kPi * (outer_diameter * outer_diameter - bore * bore) * thickness / 4.0;
  d.J_p = d.m * (outer_diameter * outer_diameter + bore * bore) / 8.0;
  d.J_d = d.J_p / 2.0 + d.m * thickness * thickness / 12.0;
  return d;
}

Bearing isotropic_bearing(int node, double k, double d) {
  Bearing b;
  b.node = node;
  b.k_xx = b.k_yy = k;
  b.d_xx = b.d_yy = d;
  return b;
}

std::vector<double> node_positions(const std::vector<ShaftSection>& sections) {
  if (sections.empty()) throw std::invalid_argument("shaft: needs at least one section");
  std::vector<double> z{0.0};
  double z0 = 0.0;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    validate_section(sections[i], i);
    const int n = element_count(sections[i]);
    for (int k = 1; k <= n; ++k) z.push_back(z0 + sections[i].length * k / n);
    z0 += sections[i].length;
  }
  return z;
}

int node_at(const std::vector<double>& z_nodes, double z, double tol) {
  for (std::size_t i = 0; i < z_nodes.size(); ++i) {
    if (std::abs(z_nodes[i] - z) <= tol) return static_cast<int>(i);
  }
  std::ostringstream s;
  s << "node_at: no node at z = " << z << " m (within " << tol << " m)";
  throw std::invalid_argument(s.str());
}

Rotor build_rotor(const RotorDefinition& definition) {
  Rotor r;
  r.definition = definition;
  r.z = node_positions(definition.sections);
  r.n_nodes = static_cast<int>(r.z.size());
  r.n_dofs = kNodeDofs * r.n_nodes;
  for (std::size_t i = 0; i < definition.disks.size(); ++i) {
    validate_disk(definition.disks[i], i, r.n_nodes);
  }
  for (std::size_t i = 0; i < definition.bearings.size(); ++i) {
    validate_bearing(definition.bearings[i], i, r.n_nodes);
  }

  // Elements of each section.
  for (std::size_t s = 0; s < definition.sections.size(); ++s) {
    const ShaftSection& sec = definition.sections[s];
    const int n = element_count(sec);
    r.section_first_node.push_back(static_cast<int>(r.elements.size()));
    for (int k = 0; k < n; ++k) {
      BeamElementProperties p;
      p.L = sec.length / n;
      p.outer_diameter = sec.outer_diameter;
      p.inner_diameter = sec.inner_diameter;
      p.E = sec.E;
      p.G = sec.G;
      p.rho = sec.rho;
      p.eta = sec.eta;
      p.theory = sec.beam;
      p.kappa = sec.shear_coefficient;
      r.elements.push_back(p);
      r.element_section.push_back(static_cast<int>(s));
    }
  }

  // Shaft elements [T 2.24, 2.27, 2.28, 2.42, 2.47, 2.48].
  Triplets tM, tK, tD, tG, tKc;
  for (std::size_t e = 0; e < r.elements.size(); ++e) {
    const BeamElementProperties& p = r.elements[e];
    const int first = kNodeDofs * static_cast<int>(e);
    add_element(tM, mass_e(p), first);
    add_element(tK, stiffness_e(p), first);
    add_element(tD, internal_damping_e(p), first);
    add_element(tG, gyroscopic_e(p), first);
    add_element(tKc, circulatory_e(p), first);
  }

  // Rigid disks: mass, inertia, gyroscopic coupling of the tilts.
  for (const Disk& d : definition.disks) {
    const int ux = dof_index(d.node, NodeDof::kUx), uy = dof_index(d.node, NodeDof::kUy);
    const int bx = dof_index(d.node, NodeDof::kBetaX), by = dof_index(d.node, NodeDof::kBetaY);
    const int ph = dof_index(d.node, NodeDof::kPhi);
    add(tM, ux, ux, d.m);
    add(tM, uy, uy, d.m);
    add(tM, bx, bx, d.J_d);
    add(tM, by, by, d.J_d);
    add(tM, ph, ph, d.J_p);
    add(tG, bx, by, d.J_p);
    add(tG, by, bx, -d.J_p);
  }

  // Bearings (B1) [T 2.31, 2.32].
  for (const Bearing& b : definition.bearings) {
    const int ux = dof_index(b.node, NodeDof::kUx), uy = dof_index(b.node, NodeDof::kUy);
    const int bx = dof_index(b.node, NodeDof::kBetaX), by = dof_index(b.node, NodeDof::kBetaY);
    const int ph = dof_index(b.node, NodeDof::kPhi);
    add(tK, ux, ux, b.k_xx);
    add(tK, ux, uy, b.k_xy);
    add(tK, uy, ux, b.k_yx);
    add(tK, uy, uy, b.k_yy);
    add(tD, ux, ux, b.d_xx);
    add(tD, ux, uy, b.d_xy);
    add(tD, uy, ux, b.d_yx);
    add(tD, uy, uy, b.d_yy);
    add(tK, bx, bx, b.k_tilt);
    add(tK, by, by, b.k_tilt);
    add(tD, bx, bx, b.d_tilt);
    add(tD, by, by, b.d_tilt);
    add(tK, ph, ph, b.k_phi);
    add(tD, ph, ph, b.d_phi);
  }

  r.matrices.M = to_sparse(r.n_dofs, tM);
  r.matrices.K = to_sparse(r.n_dofs, tK);
  r.matrices.D = to_sparse(r.n_dofs, tD);
  r.matrices.G = to_sparse(r.n_dofs, tG);
  r.matrices.K_c = to_sparse(r.n_dofs, tKc);
  r.matrices.N_B = r.matrices.G;  // [T 2.47]: same integral as G, times Omega_dot
  return r;
}

Eigen::VectorXd unbalance_force(const Rotor& rotor, double gamma, double Omega, double Omega_dot) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(rotor.n_dofs);
  for (const Disk& d : rotor.definition.disks) {
    const double me = d.m * d.eccentricity;
    const double Phi = gamma + d.phase;
    const double c = std::cos(Phi), s = std::sin(Phi);
    f(dof_index(d.node, NodeDof::kUx)) += me * (Omega * Omega * c + Omega_dot * s);  // (U1)
    f(dof_index(d.node, NodeDof::kUy)) += me * (Omega * Omega * s - Omega_dot * c);  // (U2)
  }
  return f;
}

Eigen::VectorXcd unbalance_phasor(const Rotor& rotor, double Omega) {
  const std::complex<double> i(0.0, 1.0);
  Eigen::VectorXcd F = Eigen::VectorXcd::Zero(rotor.n_dofs);
  for (const Disk& d : rotor.definition.disks) {
    const std::complex<double> a = d.m * d.eccentricity * Omega * Omega * std::exp(i * d.phase);
    F(dof_index(d.node, NodeDof::kUx)) += a;
    F(dof_index(d.node, NodeDof::kUy)) += -i * a;
  }
  return F;
}

std::vector<int> pinned_dofs(int node) {
  return {dof_index(node, NodeDof::kUx), dof_index(node, NodeDof::kUy)};
}

std::vector<int> clamped_dofs(int node) {
  return {dof_index(node, NodeDof::kUx), dof_index(node, NodeDof::kUy),
          dof_index(node, NodeDof::kBetaX), dof_index(node, NodeDof::kBetaY)};
}

}  // namespace rubsim::rotor
