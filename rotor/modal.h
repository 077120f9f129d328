// Linear analysis of an assembled rotor (shaft.h): standing modes, modal reduction, Campbell
// diagram with whirl labels, synchronous critical speeds, steady harmonic (unbalance) response.
//
//   (A1) standing rotor, per group (x-z plane (u_x, beta_y), y-z plane (u_y, beta_x), torsion
//        phi) [T 2.36, 2.37]:  K_g x = omega^2 M_g x,  x^T M_g x = 1
//        (cross-coupling bearing terms k_xy, k_yx couple the planes and are left out here;
//        campbell() at Omega = 0 keeps them). Solved twice, each mode taken from the form that
//        resolves it (a shaft of negligible mass on stiff supports spans 1e8 in omega):
//   (A1a) shifted inverse form  M_g x = mu (K_g + c M_g) x,  omega^2 = 1 / mu - c,  c the
//        lowest elastic omega^2 (first estimate min_i K_ii / M_ii >= omega_1^2, Rayleigh):
//        relative error of omega^2 ~ eps (omega^2 + c)^2 / (c omega^2), best for the low modes;
//   (A1b) direct form  K_g x = omega^2 M_g x: absolute error ~ eps omega_max^2, best for the
//        high modes; a mode comes from (A1a) when omega^2 < sqrt(c omega_max^2), else (A1b).
//        omega^2 < 1e-12 c is a rigid-body mode, reported as omega = 0.
//   (A2) modal reduction [T 2.38-2.52]: q = T q_r, T = [X_Bx  X_By  X_T] (f_B modes of each plane,
//        f_T torsion modes, mass-normalised), reduced X_r = T^T X T for X in {M, K, D, G, K_c, N_B}
//        (M_r = E [T 2.41], K_r = diag(omega^2) [T 2.49, 2.50] up to cross-coupled bearings);
//        forces at physical nodes enter as T^T f, displacements leave as T q_r [T 2.51, 2.52]
//   (A3) Campbell diagram: eigenvalues s of Q(s) = M s^2 + (D + Omega G) s + (K + Omega K_c),
//        Q(s) x = 0, on the free DOFs in nodal coordinates (or the reduced coordinates).
//        Scaled by the reference frequency c [rad/s] (the lowest elastic standing frequency):
//        s = c s^, M^ = c^2 M, C^ = c (D + Omega G), K^ = K + Omega K_c, and solved by
//        shift-invert of the first-order form at the real shift sigma^ = 1:
//          (A3a)  mu z = (A^ - sigma^ E)^-1 z,  s = c (sigma^ + 1 / mu),  z = (x, s^ x),
//                 (A^ - sigma^ E)^-1 = [-X, -Y; E - sigma^ X, -sigma^ Y],
//                 X = Q^(sigma^)^-1 (C^ + sigma^ M^),  Y = Q^(sigma^)^-1 M^
//        (Q^(1) = M^ + C^ + K^ has a positive definite symmetric part for PSD K, so it is never
//        singular). The low modes are the largest |mu| and are resolved relative to c whatever the
//        highest frequency (massless nodes on stiff supports: 1e11 rad/s).
//        damped frequency omega = Im s > 0, damping ratio zeta = -Re s / |s|, modes ordered by
//        |s|. Filters, relative to c: |s^| below 100 sqrt(eps max(1, ||B||_inf)) (~1.5e-6: the
//        spread of a rigid-body Jordan block at s = 0) is a rigid-body eigenvalue; |mu| below
//        1e-12 (|s| > 1e12 c) is not resolved; both are counted and reported
//        (CampbellDiagram::notes, ::warnings), never silently dropped
//   (A4) whirl of a mode x (time dependence e^{i omega t}, omega > 0) from the orbit of the node
//        translations X = x_ux, Y = x_uy: z = u_x + i u_y = (X + iY)/2 e^{i omega t}
//        + conj(X - iY)/2 e^{-i omega t}; forward (with the spin, +z) when
//        sum |X + iY|^2 > sum |X - iY|^2, backward otherwise
//   (A5) tracking across speeds by the kinetic-energy modal assurance criterion
//        MAC(a, b) = |a^H M b|^2 / ((a^H M a) (b^H M b)) of the coordinate vectors (for a
//        degenerate pair at the previous speed, e.g. Omega = 0: the energy fraction of b in the
//        pair's M-orthonormal subspace), greedy by decreasing MAC. A step between two speeds is
//        accepted when every track's MAC >= 0.9, the next candidate's MAC is lower by >= 0.5 and
//        |s| changed by less than half; otherwise the interval is bisected (down to 1e-4 of the
//        step, else a warning), so tracks follow the modes through crossings and veerings on any
//        grid; the values are reported at the given speeds only
//   (A6) order-k critical speeds: roots of f(Omega) = omega_j(Omega) - k Omega on each track,
//        bracketed between evaluated speeds and found by the Illinois (modified regula falsi)
//        iteration, each evaluation a new eigensolution continued by (A5) from the bracket end;
//        converged to |dOmega| <= 1e-10 Omega
//   (A7) steady harmonic response to f = Re(F e^{i w t}) at spin speed Omega:
//        (K + Omega K_c - w^2 M + i w (D + Omega G)) Q = F,  q(t) = Re(Q e^{i w t});
//        unbalance: w = Omega, F = unbalance_phasor [T 2.51]
//
// Boundary conditions: every function takes `fixed_dofs` (global DOF indices held at zero, e.g.
// pinned_dofs(node), clamped_dofs(node)); they are removed from the problem and come back as
// zeros in mode shapes and responses. Units: frequencies and speeds in rad/s.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rotor/shaft.h"

namespace rubsim::rotor {

/// Group a standing mode belongs to.
enum class ModeKind { kBendingX, kBendingY, kTorsion };

/// One standing mode (A1).
struct Mode {
  double omega = 0.0;  ///< natural frequency [rad/s] (0 for rigid-body modes)
  ModeKind kind = ModeKind::kBendingX;
  Eigen::VectorXd shape;  ///< size n_dofs, mass-normalised: shape^T M shape = 1
};

/// (A1) all standing modes of the undamped, non-rotating rotor, ascending in omega (x before y
/// before torsion at equal omega). Throws std::invalid_argument for a fixed DOF out of range and
/// std::runtime_error if M restricted to the free DOFs is not positive definite.
std::vector<Mode> standing_modes(const Rotor& rotor, const std::vector<int>& fixed_dofs = {});

/// Frequencies [rad/s] of the modes of one kind, ascending.
std::vector<double> frequencies(const std::vector<Mode>& modes, ModeKind kind);

/// (A2) a modally reduced rotor.
struct ReducedRotor {
  Eigen::MatrixXd T;           ///< n_dofs x n_r, q = T q_r; columns: n_bending x-plane modes,
                               ///< n_bending y-plane modes, n_torsion torsion modes
  RotorMatrices matrices;      ///< n_r x n_r: T^T X T (small entries below 1e-13 max|X_r| pruned)
  Eigen::VectorXd omega;       ///< standing frequency of each column [rad/s]
  std::vector<ModeKind> kind;  ///< group of each column
  int n_nodes = 0;             ///< of the full rotor, to read physical DOFs out of T
};

/// (A2) reduction to the lowest n_bending modes of each bending plane and the lowest n_torsion
/// torsion modes. Throws std::invalid_argument if a group has fewer modes than asked for.
ReducedRotor reduce_modal(const Rotor& rotor, int n_bending, int n_torsion,
                          const std::vector<int>& fixed_dofs = {});

/// Whirl sense of a mode relative to the spin (A4).
enum class Whirl { kForward, kBackward, kNone };  ///< kNone: planar, standing or torsional

struct CampbellOptions {
  int n_modes = 6;          ///< tracks: the n_modes lowest |s| at the first speed
  double omega_min = 1e-3;  ///< [rad/s] eigenvalues with Im s below are not tracked (overdamped);
                            ///< rigid-body modes (|s| below the (A3) floor) never are
  int whirl_node = -1;      ///< node whose orbit decides the whirl; -1: all nodes together
  double whirl_margin = 0.05;  ///< |p_f - p_b| / (p_f + p_b) below this: Whirl::kNone
  std::vector<double> critical_orders = {1.0};  ///< orders k of the critical speeds (A6), > 0
  int max_refinement = 14;  ///< (A5) bisection depth per grid interval (2^-14 of the step)
};

/// One tracked mode over the speeds of the diagram.
struct CampbellTrack {
  std::vector<double> omega;   ///< damped frequency Im s per speed [rad/s] (NaN: lost)
  std::vector<double> zeta;    ///< damping ratio -Re s / |s| per speed (< 0: unstable)
  std::vector<Whirl> whirl;    ///< whirl per speed
  Whirl label = Whirl::kNone;  ///< most frequent whirl other than kNone over the speeds
  bool torsional = false;      ///< most of the kinetic energy in the phi DOFs
};

/// A crossing of a track with the line omega = order * Omega (A6).
struct CriticalSpeed {
  int track = -1;              ///< index into CampbellDiagram::tracks
  double Omega = 0.0;          ///< spin speed [rad/s], root of omega_track(Omega) = order Omega
  double order = 1.0;          ///< k [-]
  Whirl whirl = Whirl::kNone;  ///< whirl of the mode at the root (the track's label if kNone)
  bool torsional = false;
};

struct CampbellDiagram {
  std::vector<double> speeds;           ///< spin speeds Omega [rad/s]
  std::vector<CampbellTrack> tracks;    ///< ordered by |s| at the first speed
  double omega_ref = 0.0;               ///< c of (A3) [rad/s]
  std::vector<double> refined;          ///< speeds added by (A5) bisection [rad/s], ascending
  std::vector<double> critical_orders;  ///< the orders of `critical` (CampbellOptions)
  std::vector<CriticalSpeed> critical;  ///< (A6) for every order, ordered by order, then Omega
  std::vector<std::string> notes;       ///< expected removals (the rigid-body eigenvalues)
  std::vector<std::string> warnings;    ///< unexpected removals, unresolved eigenvalues,
                                        ///< ambiguous tracking
};

/// (A3-A6) Campbell diagram of the full rotor, with the critical speeds. Throws
/// std::invalid_argument for empty or non-finite speeds, a bad option or fixed DOF;
/// std::runtime_error if M is not positive definite.
CampbellDiagram campbell(const Rotor& rotor, const std::vector<double>& speeds,
                         const CampbellOptions& options = {},
                         const std::vector<int>& fixed_dofs = {});
/// (A3-A5) Campbell diagram of a reduced rotor (whirl and MAC from the physical T q_r).
CampbellDiagram campbell(const ReducedRotor& reduced, const std::vector<double>& speeds,
                         const CampbellOptions& options = {});

/// (A6) the crossings of order `order` root-found by campbell(), ordered by Omega. Throws
/// std::invalid_argument if `order` was not in CampbellOptions::critical_orders.
std::vector<CriticalSpeed> critical_speeds(const CampbellDiagram& diagram, double order = 1.0);

/// (A7) complex amplitude Q [m, rad] of the steady response to Re(F e^{i w t}) at spin speed
/// Omega [rad/s], excitation frequency w [rad/s]; sparse LU. Throws std::runtime_error if the
/// dynamic stiffness is singular (undamped resonance, free rigid-body DOF at w = 0).
Eigen::VectorXcd harmonic_response(const RotorMatrices& matrices, double Omega, double w,
                                   const Eigen::VectorXcd& F,
                                   const std::vector<int>& fixed_dofs = {});

/// (A7) steady unbalance response at constant speed Omega: harmonic_response with w = Omega and
/// F = unbalance_phasor(rotor, Omega).
Eigen::VectorXcd unbalance_response(const Rotor& rotor, double Omega,
                                    const std::vector<int>& fixed_dofs = {});

}  // namespace rubsim::rotor
