// Tiny rotor models for the rotor tests, each with the analytic quantities the tests compare to.
#pragma once

#include <vector>

#include "rotor/shaft.h"

namespace rubsim::test {

constexpr double kPi = 3.14159265358979323846;

/// Density of a "massless" shaft [kg/m^3]: the shaft mass is ~1e-8 of the disk mass, so
/// analytic lumped-mass results hold to ~1e-8 while M stays positive definite.
constexpr double kMasslessRho = 1e-3;

/// Uniform solid steel beam, n equal elements, no disks or bearings.
inline rotor::RotorDefinition uniform_beam(double L, double d, int n) {
  rotor::RotorDefinition def;
  rotor::ShaftSection s;
  s.length = L;
  s.outer_diameter = d;
  s.n_elements = n;
  def.sections = {s};
  return def;
}

/// Jeffcott rotor: massless shaft clamped at both ends (L = 0.6 m, d = 12 mm, steel E), a disk
/// of m = 2.5 kg at midspan with eccentricity e, an external damper d_ext [N s/m] at the disk
/// and internal damping eta [s] in the shaft. fixed() clamps the ends and holds the torsion, so
/// that only the disk node moves: its translation has stiffness k = 192 E I / L^3 and, by
/// symmetry, is not coupled to its tilt. Two elements (no massless interior nodes, whose
/// spurious frequencies would spoil the round-off of the eigensolvers).
struct Jeffcott {
  double L = 0.6, d = 0.012, E = 2.1e11, m = 2.5, e = 1e-4, d_ext = 0.0, eta = 0.0;
  int n_half = 1;  ///< elements per half
  double k() const {
    const double I = kPi * d * d * d * d / 64.0;
    return 192.0 * E * I / (L * L * L);
  }
  rotor::RotorDefinition definition() const {
    rotor::RotorDefinition def;
    rotor::ShaftSection s;
    s.length = L;
    s.outer_diameter = d;
    s.E = E;
    s.rho = kMasslessRho;
    s.eta = eta;
    s.n_elements = 2 * n_half;
    def.sections = {s};
    rotor::Disk disk;
    disk.node = n_half;
    disk.m = m;
    disk.J_p = 2e-3;
    disk.J_d = 1e-3;
    disk.eccentricity = e;
    def.disks = {disk};
    if (d_ext > 0.0) def.bearings = {rotor::isotropic_bearing(n_half, 0.0, d_ext)};
    return def;
  }
  std::vector<int> fixed() const {
    std::vector<int> f = rotor::clamped_dofs(0), g = rotor::clamped_dofs(2 * n_half);
    f.insert(f.end(), g.begin(), g.end());
    for (int node = 0; node <= 2 * n_half; ++node) {
      f.push_back(rotor::dof_index(node, rotor::NodeDof::kPhi));
    }
    return f;
  }
};

/// Disk on the free end of a massless cantilever (L = 0.3 m, d = 20 mm, steel, one element),
/// disk 200 mm x 30 mm steel. fixed() clamps z = 0 and holds the torsion. The tip stiffness in
/// (u_x, beta_y) is E I / L^3 [12, -6 L; -6 L, 4 L^2].
struct Overhung {
  double L = 0.3, d = 0.02, E = 2.1e11;
  double m = 0.0, J_p = 0.0, J_d = 0.0;
  double e = 1e-5, d_ext = 0.0;
  int n = 1;
  Overhung() {
    const rotor::Disk disk = rotor::disk_from_geometry(0, 0.2, 0.0, 0.03, 7850.0);
    m = disk.m;
    J_p = disk.J_p;
    J_d = disk.J_d;
  }
  double EI() const { return E * kPi * d * d * d * d / 64.0; }
  rotor::RotorDefinition definition() const {
    rotor::RotorDefinition def;
    rotor::ShaftSection s;
    s.length = L;
    s.outer_diameter = d;
    s.E = E;
    s.rho = kMasslessRho;
    s.n_elements = n;
    def.sections = {s};
    rotor::Disk disk;
    disk.node = n;
    disk.m = m;
    disk.J_p = J_p;
    disk.J_d = J_d;
    disk.eccentricity = e;
    def.disks = {disk};
    if (d_ext > 0.0) def.bearings = {rotor::isotropic_bearing(n, 0.0, d_ext)};
    return def;
  }
  std::vector<int> fixed() const {
    std::vector<int> f = rotor::clamped_dofs(0);
    for (int node = 0; node <= n; ++node) f.push_back(rotor::dof_index(node, rotor::NodeDof::kPhi));
    return f;
  }
};

}  // namespace rubsim::test
