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

// (E11) Timoshenko bending stiffness block per unit E I.
Matrix4 timoshenko_k(double L, double Phi) {
  Matrix4 m;
  m << 12, 6 * L, -12, 6 * L,                               //
      6 * L, (4 + Phi) * L * L, -6 * L, (2 - Phi) * L * L,  //
      -12, -6 * L, 12, -6 * L,                              //
      6 * L, (2 - Phi) * L * L, -6 * L, (4 + Phi) * L * L;
  return m / ((1 + Phi) * L * L * L);
}

// (E12) Timoshenko translational mass block per unit rho A.
Matrix4 timoshenko_mt(double L, double Phi) {
  const double P2 = Phi * Phi;
  const double m1 = 312 + 588 * Phi + 280 * P2, m2 = 44 + 77 * Phi + 35 * P2;
  const double m3 = 108 + 252 * Phi + 140 * P2, m4 = 26 + 63 * Phi + 35 * P2;
  const double m5 = 8 + 14 * Phi + 7 * P2, m6 = 6 + 14 * Phi + 7 * P2;
  Matrix4 m;
  m << m1, m2 * L, m3, -m4 * L,                 //
      m2 * L, m5 * L * L, m4 * L, -m6 * L * L,  //
      m3, m4 * L, m1, -m2 * L,                  //
      -m4 * L, -m6 * L * L, -m2 * L, m5 * L * L;
  return m * (L / (840.0 * (1 + Phi) * (1 + Phi)));
}

// (E13) Timoshenko rotary-inertia block per unit rho I (and (E14) per unit rho I_p).
Matrix4 timoshenko_mr(double L, double Phi) {
  const double r2 = 3 - 15 * Phi, r3 = 4 + 5 * Phi + 10 * Phi * Phi;
  const double r4 = -1 - 5 * Phi + 5 * Phi * Phi;
  Matrix4 m;
  m << 36, r2 * L, -36, r2 * L,                 //
      r2 * L, r3 * L * L, -r2 * L, r4 * L * L,  //
      -36, -r2 * L, 36, -r2 * L,                //
      r2 * L, r4 * L * L, -r2 * L, r3 * L * L;
  return m / (30.0 * L * (1 + Phi) * (1 + Phi));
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

// Per-plane bending stiffness block per unit E I: (E3) or (E11).
Matrix4 bending_block(const BeamElementProperties& p) {
  if (p.theory == BeamTheory::kTimoshenko) return timoshenko_k(p.L, shear_parameter(p));
  return hermite_d2d2(p.L);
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

double cowper_shear_coefficient(double nu, double outer_diameter, double inner_diameter) {
  const double m = inner_diameter / outer_diameter;
  const double q = (1 + m * m) * (1 + m * m);
  return 6 * (1 + nu) * q / ((7 + 6 * nu) * q + (20 + 12 * nu) * m * m);  // (E15)
}

double shear_coefficient(const BeamElementProperties& p) {
  if (p.kappa > 0.0) return p.kappa;
  return cowper_shear_coefficient(p.E / (2.0 * p.G) - 1.0, p.outer_diameter, p.inner_diameter);
}

double shear_parameter(const BeamElementProperties& p) {
  if (p.theory != BeamTheory::kTimoshenko) return 0.0;
  const CrossSection c = cross_section(p.outer_diameter, p.inner_diameter);
  return 12.0 * p.E * c.I / (shear_coefficient(p) * p.G * c.A * p.L * p.L);  // (E10)
}

ElementMatrix translational_mass_e(const BeamElementProperties& p) {
  const CrossSection c = cross_section(p.outer_diameter, p.inner_diameter);
  if (p.theory == BeamTheory::kTimoshenko) {
    return place_planes(p.rho * c.A * timoshenko_mt(p.L, shear_parameter(p)));  // (E12)
  }
  return place_planes(p.rho * c.A * hermite_nn(p.L));  // (E1)
}

ElementMatrix rotary_mass_e(const BeamElementProperties& p) {
  const CrossSection c = cross_section(p.outer_diameter, p.inner_diameter);
  switch (p.theory) {
    case BeamTheory::kEulerBernoulli:
      return ElementMatrix::Zero();
    case BeamTheory::kTimoshenko:
      return place_planes(p.rho * c.I * timoshenko_mr(p.L, shear_parameter(p)));  // (E13)
    case BeamTheory::kRayleigh:
      break;
  }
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
  return place_planes(p.E * c.I * bending_block(p));  // (E3), (E11)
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
  if (p.theory == BeamTheory::kTimoshenko) {
    return place_skew(p.rho * c.I_p * timoshenko_mr(p.L, shear_parameter(p)));  // (E14)
  }
  return place_skew(p.rho * c.I_p * hermite_d1d1(p.L));  // (E6)
}

ElementMatrix internal_damping_e(const BeamElementProperties& p) {
  return p.eta * stiffness_e(p);  // (E7)
}

ElementMatrix circulatory_e(const BeamElementProperties& p) {
  const CrossSection c = cross_section(p.outer_diameter, p.inner_diameter);
  return place_skew(p.eta * p.E * c.I * bending_block(p));  // (E8), (E14)
}

ElementMatrix angular_acceleration_e(const BeamElementProperties& p) {
  return gyroscopic_e(p);  // (E9)
}

}  // namespace rubsim::rotor
