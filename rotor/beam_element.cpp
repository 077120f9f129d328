#include "rotor/beam_element.h"

namespace rubsim::rotor {
namespace {

using Matrix4 = Eigen::Matrix4d;

// Element-local indices of the x-z plane (u_x, beta_y) and the y-z plane (u_y, beta_x), in the
// Hermite order (w_a, w'_a, w_b, w'_b), and the sign S of the y plane (beta_x = -du_y/dz).
constexpr int kX[4] = {0, 3, 5, 8};
constexpr int kY[4] = {1, 2, 6, 7};
constexpr double kS[4] = {1.0, -1.0, 1.0, -1.0};
constexpr int kPhiA = 4;
constexpr int kPhiB = 9;
constexpr double kPi = 3.14159265358979323846;

// int N_w^T N_w dz over [0, L] (Hermite cubics).
Matrix4 hermite_nn(double L) {
  Matrix4 m;
  m << 156, 22 * L, 54, -13 * L,              //
      22 * L, 4 * L * L, 13 * L, -3 * L * L,  //
      54, 13 * L, 156, -22 * L,               //
      -13 * L, -3 * L * L, -22 * L, 4 * L * L;
  return m * (L / 420.0);
}

// int N_w'^T N_w' dz.
Matrix4 hermite_d1d1(double L) {
  Matrix4 m;
  m << 36, 3 * L, -36, 3 * L,            //
      3 * L, 4 * L * L, -3 * L, -L * L,  //
      -36, -3 * L, 36, -3 * L,           //
      3 * L, -L * L, -3 * L, 4 * L * L;
  return m / (30.0 * L);
}

// int N_w''^T N_w'' dz.
Matrix4 hermite_d2d2(double L) {
  Matrix4 m;
  m << 12, 6 * L, -12, 6 * L,               //
      6 * L, 4 * L * L, -6 * L, 2 * L * L,  //
      -12, -6 * L, 12, -6 * L,              //
      6 * L, 2 * L * L, -6 * L, 4 * L * L;
  return m / (L * L * L);
}

// Same 4x4 block in both bending planes (symmetric, decoupled).
ElementMatrix place_planes(const Matrix4& B) {
  ElementMatrix e = ElementMatrix::Zero();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      e(kX[i], kX[j]) += B(i, j);
      e(kY[i], kY[j]) += kS[i] * kS[j] * B(i, j);
    }
  }
  return e;
}

// Skew plane coupling [0 X; -X 0] of the thesis's (q_x, q_y), mapped to the node DOFs:
// rows x, columns y: +X S; rows y, columns x: -S X.
ElementMatrix place_skew(const Matrix4& X) {
  ElementMatrix e = ElementMatrix::Zero();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      e(kX[i], kY[j]) += X(i, j) * kS[j];
      e(kY[i], kX[j]) -= kS[i] * X(i, j);
    }
  }
  return e;
}

ElementMatrix place_torsion(double diag, double off) {
  ElementMatrix e = ElementMatrix::Zero();
  e(kPhiA, kPhiA) = diag;
  e(kPhiB, kPhiB) = diag;
  e(kPhiA, kPhiB) = off;
  e(kPhiB, kPhiA) = off;
  return e;
}

}  // namespace

CrossSection cross_section(double outer_diameter, double inner_diameter) {
  const double d2o = outer_diameter * outer_diameter;
  const double d2i = inner_diameter * inner_diameter;
  CrossSection c;
  c.A = kPi / 4.0 * (d2o - d2i);
  c.I = kPi / 64.0 * (d2o * d2o - d2i * d2i);
  c.I_p = 2.0 * c.I;
  return c;
}

ElementMatrix translational_mass_e(const BeamElementProperties& p) {
  const CrossSection c = cross_section(p.outer_diameter, p.inner_diameter);
  return place_planes(p.rho * c.A * hermite_nn(p.L));  // (E1)
}

ElementMatrix rotary_mass_e(const BeamElementProperties& p) {
  const CrossSection c = cross_section(p.outer_diameter, p.inner_diameter);
  return place_planes(p.rho * c.I * hermite_d1d1(p.L));  // (E2)
}

ElementMatrix torsion_mass_e(const BeamElementProperties& p) {
  const CrossSection c = cross_section(p.outer_diameter, p.inner_diameter);
  const double m = p.rho * c.I_p * p.L;
  return place_torsion(m / 3.0, m / 6.0);  // (E4)
}

ElementMatrix mass_e(const BeamElementProperties& p) {
  return translational_mass_e(p) + rotary_mass_e(p) + torsion_mass_e(p);
}

ElementMatrix bending_stiffness_e(const BeamElementProperties& p) {
  const CrossSection c = cross_section(p.outer_diameter, p.inner_diameter);
  return place_planes(p.E * c.I * hermite_d2d2(p.L));  // (E3)
}

ElementMatrix torsion_stiffness_e(const BeamElementProperties& p) {
  const CrossSection c = cross_section(p.outer_diameter, p.inner_diameter);
  const double k = p.G * c.I_p / p.L;
  return place_torsion(k, -k);  // (E5)
}

ElementMatrix stiffness_e(const BeamElementProperties& p) {
  return bending_stiffness_e(p) + torsion_stiffness_e(p);
}

ElementMatrix gyroscopic_e(const BeamElementProperties& p) {
  const CrossSection c = cross_section(p.outer_diameter, p.inner_diameter);
  return place_skew(p.rho * c.I_p * hermite_d1d1(p.L));  // (E6)
}

ElementMatrix internal_damping_e(const BeamElementProperties& p) {
  return p.eta * stiffness_e(p);  // (E7)
}

ElementMatrix circulatory_e(const BeamElementProperties& p) {
  const CrossSection c = cross_section(p.outer_diameter, p.inner_diameter);
  return place_skew(p.eta * p.E * c.I * hermite_d2d2(p.L));  // (E8)
}

ElementMatrix angular_acceleration_e(const BeamElementProperties& p) {
  return gyroscopic_e(p);  // (E9)
}

}  // namespace rubsim::rotor
