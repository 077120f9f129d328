// Tolerances of the actuator and active-bearing tests (test_actuator.cpp, test_active_bearing.cpp),
// each with how it was calibrated (Release build, default parameters of elements/actuator.h and
// elements/active_bearing.h, dt = 1e-4 s). They sit beside these tests because
// tests/support/tolerances.h belongs to another work package; they are meant to move there.
#pragma once

namespace rubsim::tol {

// ---- actuator (elements/actuator.h) ------------------------------------------------------------
/// The force law (AB1)-(AB3) against the nodal solution of its magnetic circuit, k_i(0, 0) against
/// 190 N/A, F(5 A, 0) against 950 N, odd symmetry: round-off of a few products (measured 0 at
/// Catch's precision); 1e-12 relative.
constexpr double kActuatorRoundOff = 1e-12;
/// The fitted current map (AB5, AB6) [T 2.79] over |F| <= 950 N, |x| <= 1 mm: force error
/// |F(i_map, x) - F| measured 8.08 N on the 41 x 41 fitting grid (at the corners |x| = 1 mm,
/// |F| = 950 N, where the exact inverse has an F^3 x^2 term the 12-term surface lacks) and
/// 7.56 N on 2000 seeded random points; without the compensation it is 297 N. 12 N (1.3 % of
/// the peak force) keeps a factor 1.5.
constexpr double kCurrentMapForce = 12.0;
/// Its current error against the exact inverse: measured 0.047 A (grid) and 0.035 A (random);
/// 0.06 A.
constexpr double kCurrentMapCurrent = 0.06;

// ---- linkage kinematics (AB9, AB10) ------------------------------------------------------------
/// forward(inverse(r)) - r and inverse(forward(x)) - x over the 1 mm range: the brief's 1e-9 m;
/// measured 2.2e-16 m (closed forms).
constexpr double kKinematicsRoundTrip = 1e-9;
/// The engine's joint rows at the closed-form poses, and the engine's x and r_M against the
/// closed form: measured 1.0e-16 m; 1e-12 m.
constexpr double kKinematicsJointClosure = 1e-12;

// ---- linearised model (AB11) --------------------------------------------------------------------
/// M_AB from the engine's joint rows against the closed-form kinematics (central differences,
/// h = 1e-7 m), J against differences of the forward kinematics, C_AB against diag(c60, c61),
/// symmetry: measured 2.0e-9 (M), 1.4e-9 (J), 7e-10 (C off-diagonal, relative to c60); 1e-7.
constexpr double kLinearisedFd = 1e-7;

// ---- simulations of the engine's linkage --------------------------------------------------------
/// Largest |u| at the end of a 0.5 s settling run (heavy joint friction): measured 9.7e-10; 1e-8.
constexpr double kRestSpeed = 1e-8;
/// Joint violation max |g_B| with the position correction (S9), smooth motion: measured 1.0e-10 m
/// (energy run), 8.5e-11 m (free vibration); 1e-9 m.
constexpr double kLinkageJointDrift = 1e-9;
/// ... while the armatures hit their stops at up to ~0.1 m/s: measured 4.6e-9 m; 2e-8 m.
constexpr double kLinkageJointDriftImpact = 2e-8;
/// J from static equilibria of the simulated linkage under +-0.05 A (central differences,
/// x ~ 60 um) against bearing_model's J: measured 1.7e-8 relative; 1e-6.
constexpr double kJacobianSimulated = 1e-6;
/// Static ring displacement at i = (0.1, -0.07) A (x ~ 0.1 mm) against J C^-1 F_act with the
/// measured actuator forces: measured 2.0e-4 relative (the kinematics' curvature, x / b0 ~ 4e-4);
/// 2e-3.
constexpr double kStaticLinear = 2e-3;
/// ... against J (C - k_x(0, 0) I)^-1 k_i,lin i (the actuator linearised too): measured 1.27e-3
/// relative (k_x and k_i grow with x^2 / (x0^2 (1 + 2 R_PM / (k2 x0))), about 2.5e-4 here, plus
/// the curvature); 5e-3.
constexpr double kStaticLinearActuator = 5e-3;
/// Free-vibration frequency (zero crossings over 0.3 s) against sqrt(eig(M^-1 C)), membranes only:
/// the brief's 2 %; measured 1.4e-4 (theta = 0.5) and 5.2e-5 (midpoint).
constexpr double kFreeVibrationFrequency = 0.02;
/// Amplitude of the other mode when started on one mode shape of (M_AB, C_AB): measured 9.4e-5;
/// 1e-3 (a wrong off-diagonal of M_AB of 1 % gives ~1e-2).
constexpr double kModeShapeLeak = 1e-3;
/// Decay rate from the peaks of the modal coordinate (midpoint, 0.4 s) against -Re(lambda) of
/// (M_AB, D_AB, C_AB): measured 2.0e-2 (48 Hz mode: non-proportional damping lets the start on
/// the undamped mode shape feed the other mode) and 9.2e-4 (56 Hz); 5e-2.
constexpr double kFreeVibrationDecay = 5e-2;
/// Energy of the frictionless linkage at zero current over 1 s (kinetic + membranes + actuator
/// potential (AB7)), Moreau midpoint: measured 1.28e-4 relative; 1e-3.
constexpr double kLinkageEnergy = 1e-3;
/// Overshoot of an armature beyond its stop (gap-stabilised Signorini): measured 3.4e-10 m; 1e-8 m.
constexpr double kStopPenetration = 1e-8;

}  // namespace rubsim::tol
