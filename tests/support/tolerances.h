// Every test tolerance in one place, each with how it was calibrated.
#pragma once

namespace rubsim::tol {

// ---- contacts kernels (prox operators, solvers, fclib) ----------------------------------------
/// Round-off of one projection in double precision: a few ulps of values of order 1..100.
constexpr double kProx = 1e-12;
/// Brute-force projections (720-node angle grid refined by golden-section search, and for the
/// cone a nested golden-section search on the normal part), |x| <= 10: measured distance
/// differences up to 1.5e-12 (disk) and 1.0e-12 (cone); 1e-9 keeps a factor of about 700.
constexpr double kBruteForce = 1e-9;
/// Solutions of the small closed-form and manufactured problems, solver tolerances 1e-13:
/// measured deviations up to 1.5e-14 N s for La of order 1; 1e-12 keeps a factor 60.
constexpr double kAnalytic = 1e-12;
/// Gauss-Seidel against Jacobi (and plain against local sweeps) on the same random problem,
/// each converged to tol 1e-13: measured differences up to 9.1e-14 N s; 1e-11.
constexpr double kSolverAgreement = 1e-11;
/// Condensation W = H^T M^-1 H, q = H^T M^-1 f + w against Siconos' stored local form, relative
/// to max |W| (max |q|): measured up to 2.5e-16 (W) and 6.7e-16 (q) over the five global files,
/// i.e. round-off of the LU solve; 1e-12 allows another LU ordering on ill-conditioned M.
constexpr double kCondensation = 1e-12;
/// The accuracy the fclib replays must reach, the Siconos measure (Q6) [-]: issue 7's target.
constexpr double kFclibError = 1e-8;

// ---- contacts: geometry kernels (contacts/geometry.h), test_geometry.cpp ---------------------
/// Normals against central differences (h = 1e-6 m) of the gap at positions and radii of order
/// 0.001..1 m: truncation h^2 |g'''| / 6 <= h^2 / (6 |d|^2) (|d| >= 1 mm in (K2)) and round-off
/// eps |x| / h, both ~2e-9 at h = 1e-7 m. Measured <= 3.3e-9; 1e-7, while a wrong sign or a
/// missing projection is an error of order 1.
constexpr double kGeometryFd = 1e-7;
/// The normal of a disk 1 um off the ring centre against the coincident-centre fallback: the
/// cancellation in c_d - c_r of centres |c| <= 1.8 m, eps |c| / 1e-6 m = 4e-10. Measured ~1e-10;
/// 1e-8.
constexpr double kGeometryCancellation = 1e-8;

// ---- contacts: regularised Hunt-Crossley contact (elements/regularised.h) -------------------
/// The law (H2), (H4) and the wrenches (H5) against their closed forms: round-off of a few
/// products of order 1 (measured 0 at printed precision); 1e-12.
constexpr double kRegularisedLaw = 1e-12;
/// Undamped ball drop (c_c = 1e9 N/m^1.5, 1 m/s), midpoint scheme at dt = 1e-6 s (about 800
/// steps in contact): |v_out / v_in - 1| measured 5.5e-9; 1e-7. (The theta scheme gained 3.5e-3
/// here while it evaluated h at q_k; at the predicted positions, decision 0004, it too gives
/// 1 - 5.5e-9.)
constexpr double kRegularisedElastic = 1e-7;
/// Hunt & Crossley's alpha = (1 - e) / v_in against the measured restitution (ball drop, midpoint,
/// dt = 1e-6 s): measured e_eff = 0.9090 for e = 0.9 and 0.7680 for e = 0.7 (and 0.6630 for 0.5,
/// 0.5813 for 0.3: the relation is a first-order one in 1 - e); bounds 0.012 and 0.08.
constexpr double kHuntCrossleyRestitution09 = 0.012;
constexpr double kHuntCrossleyRestitution07 = 0.08;
/// The same restitution at v_in = 0.2 m/s, c_c = 1e10 N/m^1.5 (a scaling invariant): measured
/// differences <= 1.4e-7 (time discretisation); 1e-6.
constexpr double kHuntCrossleyScaling = 1e-6;
/// Resting ball after 0.2 s (damping ratio ~0.2 at the static point): penetration against
/// (m g / c_c)^(2/3) measured 6.3e-12 relative, force against m g 0; 1e-9.
constexpr double kRegularisedStatic = 1e-9;
/// Sliding block: speed against v0 - mu g t while sliding (constant force, exact up to the
/// round-off of 3e4 additions; measured 0) [m/s].
constexpr double kRegularisedSlideSpeed = 1e-10;
/// Its stop distance against (v0^2 + v_eps^2) / (2 mu g), relative: measured 2.9e-8 (the v_eps^2
/// term is 1e-6 of it and is resolved); 2e-7.
constexpr double kRegularisedSlideDistance = 2e-7;
/// Disk pressed into the ring: set-valued N and |F_T| against F / sqrt(1 + mu^2), mu N, started
/// at the equilibrium angle: measured 2.2e-16 relative (one contact, exact block solve); 1e-9.
constexpr double kRingPressSetValued = 1e-9;
/// The same for the regularised contact, time mean over 0.05 s after settling: measured 1.4e-4
/// (N, |F_T|) and 7e-5 (penetration against (N / c_c)^(2/3)) relative, the remainder of the
/// undamped tangential sway the start excites; 1e-3.
constexpr double kRingPressRegularised = 1e-3;

// ---- contacts: semi-smooth Newton solver (contacts/newton_solver.h) --------------------------
/// Tolerance of the tight Newton solves, on fclib_error (Q6) and law_residual at once: near the
/// solution Newton converges in a few steps (measured 3 to 4 iterations on the random and
/// manufactured problems, |La - La*|_inf <= 8.1e-15 N s), so round-off is the limit.
constexpr double kNewtonTight = 1e-14;
/// The assembled Jacobian (N4) against central differences of Phi (N3), h = 1e-6, entries of
/// order 1 (truncation h^2 |Phi'''| / 6 on the curved sliding pieces, round-off eps / h):
/// measured <= 2.4e-10 over 10 random points; 1e-8, while a wrong entry is of order 0.1.
constexpr double kNewtonJacobianFd = 1e-8;
/// Newton (kNewtonTight) against Gauss-Seidel (tol 1e-14 on the change and the residual) on the
/// same random SPD problem, |La_newton - La_gs|_inf [N s]: measured <= 8.8e-15; 1e-12.
constexpr double kNewtonAgreement = 1e-12;

// ---- engine ------------------------------------------------------------------------------------
/// Dense vs sparse Delassus: same factor, different summation order; 2000 steps of the kitchen-sink
/// model differ at round-off level (measured ~1e-13), amplified by impacts.
constexpr double kDelassusPaths = 1e-9;
/// Gauss-Seidel vs Jacobi at solver tolerance 1e-13 after 1000 steps (measured ~1e-10).
constexpr double kStepSolverAgreement = 1e-7;
/// Smallest observed convergence order of the three integrators on the constrained pendulum
/// (first-order schemes, measured >= 0.9).
constexpr double kMinOrder = 0.8;
/// Distance to the fine reference at dt = 1e-3 s (state (phi, omega), measured <= 2e-3).
constexpr double kIntegratorAgreement = 1e-2;
/// Relative energy growth bound of the stiff chain at omega_max dt ~ 63 (theta = 0.5: exact
/// conservation of the quadratic energy up to round-off).
constexpr double kLinearEnergy = 1e-9;

// ---- engine: oracles of the rows, the factor and the output (test_rows, test_factor, ...) ------
/// Rows gd = W u + w against central differences (h = 1e-6) of g and of the material points'
/// tangential displacement, state and velocities of order 1, lever arms <= 0.5 m: truncation
/// h^2 |g'''| / 6 and round-off eps / h ~ 2e-10. Measured <= 1.2e-9 (40 states, 56 rows); 1e-7, while a wrong lever arm
/// or sign is an error of order 0.01 and more.
constexpr double kRowsFd = 1e-7;
/// Fixed joints holding a loaded body: the reaction La / dt against the applied force and moment,
/// relative: one body, exact block solve at prox tolerance 1e-14; measured equal at the 10 digits printed; 1e-9.
constexpr double kFixedJointReaction = 1e-9;

/// SparseFactor (CHOLMOD with the own sweeps, UMFPACK without iterative refinement) against a
/// dense LLT / partial-pivoting LU of the same diagonally dominant matrix (condition number
/// below ~10), relative to |x|, and the residual |A x - b| / |b|: round-off, measured <= 3.7e-16;
/// 1e-12, while a wrong permutation or a skipped factor entry is an error of order 0.1.
constexpr double kSparseFactor = 1e-12;

/// The output columns against the same quantities recomputed in the test (closed-form link
/// kinematics, sums over the steps), relative to 1 + |value|: round-off of a few products of
/// order 1 (the file stores doubles); measured <= 7.4e-17; 1e-12, while a wrong column, a stale
/// frame or an interval off by a step is an error of order 1e-3 and more.
constexpr double kOutputRecomputed = 1e-12;

// ---- engine: explicit forces at the predicted positions (S1a), test_explicit_forces.cpp ------
/// One step of the rigid oscillator against its closed-form matrix and determinant (entries of
/// order 1, a few products): measured 3.5e-18 (entries) and 1.1e-16 (det); 1e-12.
constexpr double kStepMatrix = 1e-12;
/// Energy of the kPredicted oscillator against the modified-energy bound (a/4) / (1 - a/4),
/// relative to the bound (max) or to E0 (min): round-off over 1e5 steps, measured 2.0e-12 above
/// the bound and 1.5e-14 below E0; 1e-9.
constexpr double kModifiedEnergyRoundoff = 1e-9;
/// The bound is attained: 1e5 steps sample the phase densely (periods of 31 and 126 steps), the
/// largest deviation is within this fraction of the bound: measured 2.1e-9; 1e-6.
constexpr double kModifiedEnergySampling = 1e-6;
/// kBeginOfStep: per-step energy gain from ln(E_n / E0) / n over e^12 of growth against
/// (omega dt)^2 / 2 (the energy's oscillation within a period, O(a), is a small part of 12):
/// measured -0.20 % (omega dt = 0.2) and +0.09 % (0.05); 2 %.
constexpr double kEnergyGainRate = 2e-2;
/// Energy bounded, not drifting: the largest relative deviation over the last tenth of 1e5 steps
/// may exceed the first tenth's by this fraction (an oscillation of the modified energy samples
/// nearly the same extremes; a drift of (omega dt)^2 per step would multiply it): two bodies on a
/// spring, measured last / first = 0.98; 0.1.
constexpr double kNoEnergyDrift = 0.1;
/// Theta (1/2, predicted) against Moreau midpoint on unconstrained planar bodies, 1000 steps,
/// state of order 1: the same step up to the order of the additions, measured 1.4e-14; 1e-12.
constexpr double kSchemeEquivalence = 1e-12;
/// Spatial body turned by an offset spring (omega_max dt = 0.071, 1e5 steps): largest energy loss
/// relative to E0. Measured 1.0e-3: the modified energy's oscillation (7.7e-4, as Moreau midpoint
/// keeps it for ever) plus a slow loss of O(dt^2) per unit time from the single exponential map of
/// (S8) (scratch run: 2.6e-3 after 1e6 steps; 6x less at dt / 2); 2e-3. It never gains.
constexpr double kSpatialSpringLoss = 2e-3;
/// Linear and angular momentum of two free bodies on a spring: round-off of 1e5 steps relative
/// to |P0|, |L0|: measured 2.4e-14 and 9.8e-13; 1e-11.
constexpr double kMomentumRoundoff = 1e-11;
/// The kPredicted oscillator against its exact discrete solution x0 cos(n phi), relative to x0:
/// round-off of phi over up to 2000 steps, measured 1.0e-12; 1e-10.
constexpr double kDiscreteHarmonic = 1e-10;
/// Observed order log2(e_dt / e_dt/2) of the kPredicted oscillator against 2 (Stoermer-Verlet,
/// dt = 4e-3 .. 1e-3 s at omega = 10 rad/s): measured 2.0005 and 2.0001; 0.05.
constexpr double kSecondOrder = 0.05;
/// Ball resting on the plane, pulled by the spring: la_N against m g + k d, relative: one contact,
/// exact block solve, measured 0; 1e-6 (solver tolerance level).
constexpr double kSpringContactForce = 1e-6;
/// Its velocity-level law on the active set: gd_N+ >= -tol and |La_N gd_N+| / (m |gd_N+| + La_N)
/// [m/s]: measured 0 (one contact, exact); 1e-8 (solver tolerance level).
constexpr double kSpringContactVelocity = 1e-8;

// ---- physics -----------------------------------------------------------------------------------
/// Apex height of the bouncing ball at dt = 1e-4 s: impacts resolved to one step, height error
/// of order v dt = 4.4e-4 m.
constexpr double kBallApex = 2e-3;
/// Impact times: within this many steps per bounce of the analytic sequence.
constexpr double kBallImpactSteps = 3.0;
/// Energy may not grow beyond round-off of ~10 J quantities [J].
constexpr double kEnergyRoundoff = 1e-9;
/// Resting ball (e = 0, dt = 1e-3 s): penetration bounded by g dt^2 (1e-5 m) [m].
constexpr double kRestPenetration = 2e-5;
/// Ball column contact forces against (n - i) m g: solver tolerance 1e-10 on La relative to
/// 1 + |La| (La ~ 5e-3 N s), measured relative error ~1e-9.
constexpr double kColumnForce = 1e-6;
/// Sticking block: displacement after 2 s [m] and speed [m/s] (solver tolerance level).
constexpr double kStickDrift = 1e-8;
constexpr double kStickSpeed = 1e-8;
/// Sliding distance relative error at dt = 1e-3 s (theta = 0.5 is exact for constant a).
constexpr double kSlideDistance = 1e-6;
/// Slip velocity while rolling [m/s]: solver tolerance level.
constexpr double kRollingSlip = 1e-7;
/// Spin decay of the sliding disk: the normal force includes the centripetal and the tangential
/// gravity terms of the rocking disk, ~1e-3 here.
constexpr double kSlipDecay = 0.02;
/// Full annular rub: radial position error and penetration after the transient [m]; one (S9)
/// projection per step leaves the second-order remainder ~((Omega dt)^2 c)^2 / c, i.e. round-off.
constexpr double kRingRadialDrift = 1e-10;
/// Normal force against the steady-state solution, relative: O(dt) phase error of the load
/// evaluated at t + theta dt; measured 1.2e-4.
constexpr double kRingNormalForce = 1e-3;
/// Joint drift with the position correction over 1e5 steps [m] (one projection per step: the
/// residual is second order in the step's violation, ~(omega dt)^4 L).
constexpr double kJointDrift = 1e-8;
/// Pendulum at theta = 0.5, dt = 1e-3 s, 100 s: relative energy drift (measured 7.1 %).
constexpr double kPendulumEnergyDrift = 0.1;
/// Ratio of the pendulum's energy loss at dt and dt/2 against 2 (first order); the second-order
/// remainder at omega dt ~ 3e-3 is below 1 % (measured ratio 2.00x).
constexpr double kFirstOrderRatio = 0.05;
/// Slider-crank at omega = 20 rad/s, dt = 1e-4 s, 10 s: first-order loss of the kinetic energy
/// (measured ~35 %, i.e. (omega dt)^2-type projection losses per step); bound 50 %.
constexpr double kCrankEnergyLoss = 0.5;
/// Free spatial body over 2 s at dt = 1e-4 s: angular momentum and energy, relative.
constexpr double kFreeBodyMomentum = 1e-3;
constexpr double kFreeBodyEnergy = 1e-3;
/// Final rolling speed of the sphere relative to 5/7 v0 (exact for the discrete scheme up to
/// the last sliding step: v dt / t_roll).
constexpr double kRollingSpeed = 1e-3;

// ---- examples (tests/app/test_examples.cpp): examples/README.md's figures -------------------
/// pendulum.yaml's period (mean of the upward zero crossings over 5 s, rows every 10 ms,
/// interpolated) against the physical pendulum's series to phi0^4 at phi0: the series' remainder
/// (4e-6) and the theta scheme's (omega dt)^2 / 12 (1e-6) are small; the viscous joint lowers the
/// amplitude by 2.5 % over the 5 s, which shortens the mean period by ~phi0 dphi / 8 = 4e-4;
/// measured 2.4e-4; 1e-3.
constexpr double kExamplePendulumPeriod = 1e-3;
/// spinning_top.yaml's mean precession rate over 1.5 s against the slow-precession estimate
/// m g L / (I_z omega): the next order of the fast-top expansion is I_1 m g L / (I_z omega)^2
/// ~ 3 % (I_1 about the tip); measured 2.7 % (2.100 against 2.044 rad/s); 5 %.
constexpr double kExamplePrecession = 0.05;
/// chain_of_balls.yaml: the balls' final speeds against Newton's cradle (1 m/s for the last, 0
/// for the others) [m/s]: the impacts happen one after the other (1 mm gaps), and an elastic
/// impact of two equal masses exchanges their velocities exactly: measured 0; 1e-9.
constexpr double kExampleCradle = 1e-9;

// ---- rotor -------------------------------------------------------------------------------------
/// Symmetry of M, K, D and skew symmetry of G, K_c, N_B, relative to the Frobenius norm: exact by
/// construction (measured 0); 1e-14 allows a few ulps if the assembly order changes.
constexpr double kRotorElementSymmetry = 1e-14;
/// |K t| / (|K| |t|) for rigid motions t, and the zero-eigenvalue test of K_e: measured <= 2e-17;
/// 1e-12 is far below the smallest elastic eigenvalue ratio of the test elements (~1e-6).
constexpr double kRotorElementNullSpace = 1e-12;
/// Element matrices against 5-point Gauss quadrature of the shape functions (exact for the
/// degree <= 6 integrands), relative: measured <= 2e-16; 1e-13 for round-off of other lengths.
constexpr double kRotorElementQuadrature = 1e-13;
/// Rigid-body mass, rotary and polar inertia of the assembled shaft, relative: measured 0 at the
/// 10 digits Catch prints (sums of ~100 terms); 1e-12.
constexpr double kRotorAssembly = 1e-12;
/// Unbalance force against -m a_cm by central differences with h = 1e-5 s: truncation
/// h^2 Omega^2 / 12 ~ 2e-7; measured <= 5e-7; 1e-5.
constexpr double kRotorFiniteDifference = 1e-5;
/// Quantities equal by symmetry (x and y planes of an isotropic beam, the forward circular
/// unbalance orbit), relative: measured 0 at printed precision; 1e-10.
constexpr double kRotorRoundOff = 1e-10;
/// Beam and torsion frequencies against the analytic values with 16..64 elements: the 0.1 % the
/// validation asks for; measured <= 4.0e-4 (torsion mode 2 with 64 linear elements, error
/// (k h)^2 / 24), bending <= 2e-5.
constexpr double kRotorBeamFrequency = 1e-3;
/// Observed convergence order log2(e_h / e_h/2) against the theory (4 for Hermite bending with
/// consistent mass, 2 for linear torsion): measured 4.04 and 2.0005; 0.3 rejects the wrong order.
constexpr double kRotorConvergenceOrder = 0.3;
/// Lumped-mass analytic results (Jeffcott, overhung disk, internal-damping roots) for shafts of
/// density 1e-3 kg/m^3 (shaft mass ~1e-8 of the disk): measured <= 2.2e-7 (eigensolver round-off
/// in the first-order form); 1e-6.
constexpr double kRotorMasslessShaft = 1e-6;
/// Round-off of the shift-invert eigensolution (rotor/modal.h (A1a), (A3a)) of a heavy disk on a
/// shaft of negligible mass on 1e13 N/m supports (spectrum spread 1e8), relative, on top of the
/// physical bound of the shaft's mass: a million times eps, far below every effect tested;
/// measured: the deviations from the closed forms scale with the density to 3 digits from 1e-3
/// to 1e-6 of steel (5.9e-6 to 5.9e-9, all of it the shaft's mass), damping ratios <= 3.3e-15.
constexpr double kRotorMasslessRoundOff = 1e-9;
/// Critical speeds root-found (A6) to |dOmega| <= 1e-10 Omega from two different speed grids:
/// 100 times the iteration's stop; measured <= 4.1e-13.
constexpr double kRotorCriticalRoot = 1e-8;
/// Spinning pinned-pinned Rayleigh shaft, 48 elements, against the exact whirl frequencies: the
/// 1e-5 of the validation; measured 1.8e-8.
constexpr double kRotorRayleighShaft = 1e-5;
/// Campbell synchronous critical speed (41 speeds, linear interpolation) against the peak of the
/// unbalance response (golden section to 1e-6, damping ratio ~0.5 % shifts the peak by ~zeta^2):
/// measured 7.6e-6; 1e-4.
constexpr double kRotorCriticalSpeed = 1e-4;
/// Reduction with all modes (a similarity transformation) against the full model, and the
/// reduced M = E, K = diag(omega^2): measured <= 8e-13; 1e-9.
constexpr double kRotorReductionExact = 1e-9;
/// Reduction to 4 bending modes per plane + 1 torsion: the two lowest bending modes at up to
/// 800 rad/s and a forced response below the cut-off, relative to the full model: measured
/// <= 5.1e-4 (gyroscopic and damping coupling to the truncated modes, a physical error of the
/// reduction, not round-off); 1e-3.
constexpr double kRotorReductionTruncated = 1e-3;
/// Rig rotors against the measured standing frequencies [T Tables 3.1, 3.2] ("approx." values):
/// the aim of issue 3, 3 %. After calibrating 4 parameters on the 5 frequencies (mounting k and
/// k_tilt, the 12 mm rig's big-disk offset beyond C and diameter; least squares on log f,
/// rotor/tools/rig_frequency_fit.cpp, docs/rig-parameters.md) the largest error is 1.7 % (40 mm
/// shaft, 1st mode), the rms 0.85 %; with the mounting alone it was 5.5 % (12 mm, 3rd mode).
constexpr double kRotorRigFrequency = 0.03;
/// Rig frequencies at 20 mm and 5 mm elements: measured <= 2.4e-7; 1e-4.
constexpr double kRotorRigMesh = 1e-4;
/// Friswell et al., Dynamics of Rotating Machines, Example 5.9.1 (6 elements, the book's own
/// model) against the book's 5- to 6-digit frequencies (bending at rest and at 4000 rpm, torsion):
/// the brief's 1e-3; measured <= 3.3e-6 (torsion 650.408 vs 650.41), i.e. the book's rounding.
constexpr double kRotorTextbook = 1e-3;

// ---- rotor element (rotor/model/rotor_element.h, linear_rotor.h, rig_models.h) ---------------------
/// Dense generalised eigensolver: |lambda_reduced - lambda_full| / lambda_max for a similarity
/// transformation (Craig-Bampton with every interior mode): round-off eps ||K|| / ||M||, measured
/// 1.5e-16 (the 6e-10 relative error of the lowest omega is this absolute round-off); 1e-12.
constexpr double kRotorEigenRoundOff = 1e-12;
/// Jeffcott steady unbalance amplitude from the time simulation (dt = 1e-4 s, theta = 0.5, fit
/// over 0.2 s after 0.4 s, zeta = 0.1) against m e w^2 / |k - m w^2 + i d w|, relative: measured
/// 3.4e-5 at 0.5 w_n and 2.9e-4 at 2 w_n, the trapezoidal rule's (w dt)^2 / 12 = 2.5e-4; 1e-3.
constexpr double kRotorJeffcottAmplitude = 1e-3;
/// Its phase against -atan2(d w, k - m w^2) [rad]: measured 3.0e-6 and 5.6e-5; 5e-4.
constexpr double kRotorJeffcottPhase = 5e-4;
/// 40-element shaft, every mode excited, 5000 steps at 500 rpm and omega_max dt = 222: relative
/// growth of the energy above its initial value: measured 0 (theta = 0.5 keeps the quadratic
/// energy, the gyroscopic terms do no work, the damping removes energy); 1e-9 for round-off.
constexpr double kRotorStiffEnergy = 1e-9;
/// Free vibration frequency from zero crossings over 1 s against the first standing
/// eigenfrequency (12 mm rig, 24.0 Hz, dt = 1e-4 s): measured 2.2e-4 (the higher modes in the
/// static initial line shift the crossings; the trapezoidal error is (w dt)^2 / 12 = 2e-5); 1e-3.
constexpr double kRotorFreeVibration = 1e-3;
/// Craig-Bampton (boundary: magnetic and auxiliary disks, 4 + 4 + 2 modes, cut-off 1250 Hz)
/// against the full 12 mm rig: the four bending frequencies below half the cut-off, measured
/// <= 9.4e-5 (378 Hz mode), and the unbalance response at 500 rpm, 8.1e-7; 1e-3.
constexpr double kRotorCraigBamptonFrequency = 1e-3;
/// Craig-Bampton (boundary: magnetic and auxiliary disks, 12 + 12 + 2 modes) against the full
/// 12 mm rig, impact of the disk on the ring and 50 ms of whirl around it: impulse of the first
/// impact, measured 4.5e-4 (6 modes: 1.3e-2; 8 and 10 modes: 9.7e-4, the 11th and 12th
/// fixed-interface modes of the calibrated rig matter); 1e-3.
constexpr double kRotorCraigBamptonImpulse = 1e-3;
/// ... and the largest orbit difference relative to the largest orbit radius: measured 5.1e-3
/// (6 modes: 5.0e-2, 10 modes: 2.9e-2, 14 and 20 modes: 3.3e-3, 4.1e-3: the truncated modes
/// shift the whirl phase); 1e-2.
constexpr double kRotorCraigBamptonOrbit = 1e-2;
/// Rubbing disk: |La_T| = mu La_N while slipping, relative to La_N: measured 0 (the projection
/// onto the friction interval is exact when sliding); 1e-6 for other solver paths.
constexpr double kRotorRubSlip = 1e-6;
/// Mean torsion of the rubbing disk over 0.8 s against -sign(Omega) mu N R C_phi with the mean
/// normal force: measured 7.9e-3 (the lightly damped 41 Hz torsion mode leaves end-of-window
/// terms J (u_end - u_start) / (T M) of up to ~1e-2); 3e-2.
constexpr double kRotorRubTorsion = 3e-2;

// ---- rotor: rub-state classification (rotor/rub_state.h) --------------------------------------
/// Synthetic orbits: whirl ratios, fractions and means are sums of a few hundred exact angle
/// steps (measured at round-off, < 1e-14); 1e-12.
constexpr double kRubStateExact = 1e-12;
/// Full annular rub of a simulation (disk driven by a rotating load): whirl ratio against 1, the
/// brief's 0.01; measured <= 5.2e-4 from the third revolution on (the start's transient decays).
constexpr double kRubStateSynchronous = 0.01;
/// Its mean normal force per revolution against the steady-state root at the orbit radius,
/// relative: measured 1.2e-4 set-valued (dt = 1e-4 s, the load's O(dt) phase, as in
/// test_ring.cpp) and 2.0e-4 regularised (dt = 1e-5 s, midpoint: see kRubStateRollingRegularised);
/// 1e-3.
constexpr double kRubStateFullRubForce = 1e-3;
/// Rolling backward whirl, set-valued (dt = 1e-5 s, whirl 1000 rad/s): whirl ratio against
/// -R_d / c and N against (m omega_w^2 - k) c, relative: measured 8.3e-6 and 4.5e-5; 5e-4.
constexpr double kRubStateRolling = 5e-4;
/// Rolling backward whirl, regularised (dt = 2e-6 s): ratio against -R_d / e at the orbit radius
/// e = c + delta measured 1.6e-7; N measured 1.06e-3 low: the midpoint scheme reads the damping
/// term's delta' at (q_mid, u_k), a spurious opening rate v omega_w dt / 2 on the curved orbit,
/// which lowers the force by (3/4) alpha v omega_w dt = 1.03e-3 (halves with dt: 5.2e-4 at
/// dt = 1e-6 s); 3e-3.
constexpr double kRubStateRollingRegularised = 3e-3;

}  // namespace rubsim::tol
