// The peer models (C1)-(C4) of peer_cases.h built with Siconos' C++ API (kernel component):
// LagrangianLinearTIDS dynamical systems, relations written here (Siconos' mechanics component
// has disk-disk and disk-plane relations between two DSs with free spin DOFs, but none for a
// point on a rotated rigid body, nor for a disk whose rim speed R Omega is prescribed), the
// NewtonImpactFrictionNSL law, MoreauJeanOSI (theta) with TimeStepping, and a 2-D FrictionContact
// problem solved by Siconos NSGS (SICONOS_FRICTION_2D_NSGS) at Settings::tolerance.
//
// Relations (output y = (g_N, s_T), only g_N enters the index sets; the Jacobian rows are those
// of rubsim's contact kinematics, docs/theory.md section 5):
//   PointPlaneR  (C1, C2) a point p = (x, y) + Rot(phi) s_B of a planar body, or a disk of radius
//                R_s at the COM (s_B = 0), on the plane n . p = 0:
//                  g_N = n . p - R_s,  d = Rot(phi) s_B - R_s n  (contact point from the COM)
//                  W_N = (n_x, n_y, n . (e_z x d)),  W_T = (t_x, t_y, t . (e_z x d)),  t = e_z x n
//   RingR        (C3, C4) a disk centre c = (q[ux], q[uy]) of rim radius R in a ring of radius
//                R + delta, spin Omega (+ torsion q[phi] if any), rheonomous:
//                  g_N = delta - |c|,  n = -c / |c|,  t = e_z x n
//                  W_N = n on (ux, uy);  W_T = t on (ux, uy), -R on phi;  dh_T/dt = -R Omega
// Impulses: Interaction::lambda(1) [N s] (the MoreauJeanOSI works on impulses).
#include <SolverOptions.h>
#include <dlfcn.h>

#include <SiconosKernel.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "bench/siconos/peer_cases.h"
#include "bench/siconos/shaft_export.h"

#ifndef RUBSIM_SICONOS_VERSION
#define RUBSIM_SICONOS_VERSION "unknown"
#endif

namespace rubsim::peer {

namespace {

constexpr double kG = 9.81;  // [m/s^2]

// Siconos' dense algebra calls BLAS/LAPACK; Debian's OpenBLAS starts one thread per core, which
// on a loaded machine spin-waits for most of the wall time of these small problems. Both engines
// are compared on one core: set OpenBLAS to one thread when it is the BLAS in use.
void single_threaded_blas() {
  static const bool done = [] {
    using SetThreads = void (*)(int);
    if (void* f = dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))
      reinterpret_cast<SetThreads>(f)(1);
    return true;
  }();
  (void)done;
}

class PointPlaneR : public LagrangianScleronomousR {
 public:
  PointPlaneR(double sx, double sy, double R_s, double nx, double ny)
      : LagrangianScleronomousR(), sx_(sx), sy_(sy), R_s_(R_s), nx_(nx), ny_(ny) {}
  using LagrangianScleronomousR::computeh;
  using LagrangianScleronomousR::computeJachq;
  void computeh(const BlockVector& q, BlockVector&, SiconosVector& y) override {
    double px = 0.0, py = 0.0;
    point(q, px, py);
    y(0) = nx_ * px + ny_ * py - R_s_;
    y(1) = -ny_ * px + nx_ * py;
  }
  void computeJachq(const BlockVector& q, BlockVector&) override {
    const double phi = q.getValue(2), c = std::cos(phi), s = std::sin(phi);
    const double dx = c * sx_ - s * sy_ - R_s_ * nx_, dy = s * sx_ + c * sy_ - R_s_ * ny_;
    const double tx = -ny_, ty = nx_;
    (*_jachq)(0, 0) = nx_;
    (*_jachq)(0, 1) = ny_;
    (*_jachq)(0, 2) = -nx_ * dy + ny_ * dx;
    (*_jachq)(1, 0) = tx;
    (*_jachq)(1, 1) = ty;
    (*_jachq)(1, 2) = -tx * dy + ty * dx;
  }

 private:
  void point(const BlockVector& q, double& px, double& py) const {
    const double phi = q.getValue(2), c = std::cos(phi), s = std::sin(phi);
    px = q.getValue(0) + c * sx_ - s * sy_;
    py = q.getValue(1) + s * sx_ + c * sy_;
  }
  double sx_, sy_, R_s_, nx_, ny_;
};

class RingR : public LagrangianRheonomousR {
 public:
  RingR(int ux, int uy, int phi, double R, double delta, double Omega)
      : LagrangianRheonomousR(), ux_(ux), uy_(uy), phi_(phi), R_(R), delta_(delta), Omega_(Omega) {}
  using LagrangianRheonomousR::computeh;
  using LagrangianRheonomousR::computehDot;
  using LagrangianRheonomousR::computeJachq;
  void computeh(double, const BlockVector& q, BlockVector&, SiconosVector& y) override {
    y(0) = delta_ - std::hypot(q.getValue(ux_), q.getValue(uy_));
    y(1) = 0.0;
  }
  void computeJachq(double, const BlockVector& q, BlockVector&) override {
    const double x = q.getValue(ux_), y = q.getValue(uy_), r = std::hypot(x, y);
    const double nx = r > 0.0 ? -x / r : -1.0, ny = r > 0.0 ? -y / r : 0.0;
    if (!zeroed_) {  // the other entries stay 0
      _jachq->zero();
      zeroed_ = true;
    }
    (*_jachq)(0, ux_) = nx;
    (*_jachq)(0, uy_) = ny;
    (*_jachq)(1, ux_) = -ny;
    (*_jachq)(1, uy_) = nx;
    if (phi_ >= 0) (*_jachq)(1, phi_) = -R_;
  }
  void computehDot(double, const BlockVector&, BlockVector&) override {
    if (!_hDot) _hDot = std::make_shared<SiconosVector>(2);
    (*_hDot)(0) = 0.0;
    (*_hDot)(1) = -R_ * Omega_;
  }

 private:
  int ux_, uy_, phi_;
  double R_, delta_, Omega_;
  bool zeroed_ = false;
};

// (C3) the disk centre with the load rotating at Omega, and (C4) the shaft with the ramped push:
// F_ext(t) on the first two DOFs of the load, evaluated by the OSI at t_k and t_{k+1}.
class LoadedTIDS : public LagrangianLinearTIDS {
 public:
  struct Load {
    int ix = 0, iy = 1;               ///< DOFs the load acts on
    double F = 0.0;                   ///< amplitude [N]
    double Omega = 0.0, phase = 0.0;  ///< rotating: angle Omega t + phase; else along +x
    bool rotating = true;
    double ramp = 0.0;  ///< > 0: F rises linearly over [0, ramp] [s]
  };
  LoadedTIDS(SP::SiconosVector q0, SP::SiconosVector v0, SP::SiconosMatrix M, SP::SiconosMatrix K,
             SP::SiconosMatrix C, const Load& load)
      : LagrangianLinearTIDS(q0, v0, M, K, C), load_(load) {
    setFExtPtr(std::make_shared<SiconosVector>(q0->size()));
  }
  void computeFExt(double t) override {
    const double s = load_.ramp > 0.0 ? std::clamp(t / load_.ramp, 0.0, 1.0) : 1.0;
    const double a = load_.Omega * t + load_.phase;
    (*_fExt)(static_cast<unsigned>(load_.ix)) = s * load_.F * (load_.rotating ? std::cos(a) : 1.0);
    (*_fExt)(static_cast<unsigned>(load_.iy)) = s * load_.F * (load_.rotating ? std::sin(a) : 0.0);
  }

 private:
  Load load_;
};

// Steps whose friction solve reported failure (TimeStepping's check hook has no user data).
thread_local long g_failed_solves = 0;
void count_failures(int info, ::Simulation*) {
  if (info != 0) ++g_failed_solves;
}

SP::SiconosMatrix dense(const Eigen::MatrixXd& A) {
  auto S = std::make_shared<SimpleMatrix>(static_cast<unsigned>(A.rows()),
                                          static_cast<unsigned>(A.cols()));
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols(); ++j) (*S)(i, j) = A(i, j);
  return S;
}

SP::SiconosVector vec(std::initializer_list<double> v) {
  auto s = std::make_shared<SiconosVector>(static_cast<unsigned>(v.size()));
  unsigned i = 0;
  for (double x : v) (*s)(i++) = x;
  return s;
}

// One simulation: the DS, its interactions, MoreauJeanOSI + TimeStepping + FrictionContact(2).
struct Run {
  SP::LagrangianLinearTIDS ds;
  std::vector<SP::Interaction> contacts;
  SP::FrictionContact fc;
  SP::TimeStepping sim;
};

Run make_simulation(SP::LagrangianLinearTIDS ds, std::vector<SP::Interaction> contacts,
                    const Settings& s) {
  single_threaded_blas();
  Run out;
  out.ds = ds;
  out.contacts = std::move(contacts);
  // The horizon lies beyond the last step so that exactly round(t_end / dt) steps are taken.
  auto nsds = std::make_shared<NonSmoothDynamicalSystem>(0.0, s.t_end + 10.0 * s.dt);
  nsds->insertDynamicalSystem(ds);
  for (const SP::Interaction& inter : out.contacts) nsds->link(inter, ds);
  auto osi = std::make_shared<MoreauJeanOSI>(s.theta, s.gamma);
  auto td = std::make_shared<TimeDiscretisation>(0.0, s.dt);
  const bool lemke = s.siconos_solver == Settings::SiconosSolver::kLemke;
  auto fc = std::make_shared<FrictionContact>(
      2, lemke ? SICONOS_FRICTION_2D_LEMKE : SICONOS_FRICTION_2D_NSGS);
  fc->numericsSolverOptions()->dparam[SICONOS_DPARAM_TOL] = s.tolerance;
  if (!lemke) fc->numericsSolverOptions()->iparam[SICONOS_IPARAM_MAX_ITER] = s.max_iterations;
  out.fc = fc;
  out.sim = std::make_shared<TimeStepping>(nsds, td, osi, fc);
  out.sim->setCheckSolverFunction(count_failures);
  out.sim->initialize();
  return out;
}

// Runs round(t_end / dt) steps; state of interest (q[ix], q[iy]).
Trajectory run(Run& m, const Settings& s, const Record& r, int ix, int iy,
               const std::function<double(const SiconosVector&)>& gap) {
  Trajectory tr;
  tr.engine = "Siconos";
  tr.dt = s.dt;
  const long n = std::lround(s.t_end / s.dt);
  const SiconosVector& q = *m.ds->q();
  const SiconosVector& v = *m.ds->velocity();
  auto sample = [&](double t) {
    tr.t.push_back(t);
    tr.x.push_back(q(ix));
    tr.y.push_back(q(iy));
    tr.vx.push_back(v(ix));
    tr.vy.push_back(v(iy));
    double La_N = 0.0, La_T = 0.0;
    for (const SP::Interaction& inter : m.contacts) {
      const SiconosVector& La = *inter->lambda(1);
      La_N += La(0);
      La_T += La(1);
    }
    tr.La_N.push_back(La_N);
    tr.La_T.push_back(La_T);
  };
  if (r.every > 0) {
    const std::size_t size = static_cast<std::size_t>(n / r.every + 2);
    for (auto* w : {&tr.t, &tr.x, &tr.y, &tr.vx, &tr.vy, &tr.La_N, &tr.La_T}) w->reserve(size);
    sample(0.0);
  }
  double force_sum = 0.0;
  long force_count = 0;
  int* iterations = &m.fc->numericsSolverOptions()->iparam[SICONOS_IPARAM_ITER_DONE];
  g_failed_solves = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_seconds();
  for (long k = 1; k <= n; ++k) {
    *iterations = 0;  // stays 0 in steps without an active contact (no solve)
    m.sim->computeOneStep();
    tr.solver_iterations += *iterations;
    const double t = m.sim->nextTime();
    if (t > r.t_force) {
      double La_N = 0.0;
      for (const SP::Interaction& inter : m.contacts) La_N += (*inter->lambda(1))(0);
      force_sum += La_N / s.dt;
      ++force_count;
    }
    if (r.every > 0 && k % r.every == 0) sample(t);
    if (gap) tr.max_penetration = std::max(tr.max_penetration, -gap(q));
    m.sim->nextStep();
  }
  tr.cpu_seconds = process_cpu_seconds() - cpu0;
  tr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  tr.force_mean = force_count ? force_sum / static_cast<double>(force_count) : 0.0;
  tr.unconverged_steps = g_failed_solves;
  return tr;
}

template <class F>
Trajectory guarded(const char* what, F f) {
  try {
    return f();
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("Siconos ") + what + ": " + e.what());
  }
}

}  // namespace

std::string siconos_version() { return RUBSIM_SICONOS_VERSION; }

Trajectory siconos_ball(const BallCase& s, const Record& r) {
  return guarded("bouncing ball", [&] {
    auto M = std::make_shared<SimpleMatrix>(3, 3);
    (*M)(0, 0) = s.m;
    (*M)(1, 1) = s.m;
    (*M)(2, 2) = 0.4 * s.m * s.R * s.R;
    auto ds = std::make_shared<LagrangianLinearTIDS>(vec({0.0, s.h0 + s.R, 0.0}),
                                                     vec({0.0, 0.0, 0.0}), M);
    ds->setFExtPtr(vec({0.0, -s.m * kG, 0.0}));
    auto law = std::make_shared<NewtonImpactFrictionNSL>(s.e, 0.0, 0.0, 2);
    auto inter =
        std::make_shared<Interaction>(law, std::make_shared<PointPlaneR>(0.0, 0.0, s.R, 0.0, 1.0));
    Run m = make_simulation(ds, {inter}, s.settings);
    return run(m, s.settings, r, 0, 1, [&](const SiconosVector& q) { return q(1) - s.R; });
  });
}

Trajectory siconos_block(const BlockCase& s, const Record& r) {
  return guarded("block", [&] {
    const double nx = std::sin(s.alpha), ny = std::cos(s.alpha);
    const double dx = std::cos(s.alpha), dy = -std::sin(s.alpha);  // down the slope
    auto M = std::make_shared<SimpleMatrix>(3, 3);
    (*M)(0, 0) = s.m;
    (*M)(1, 1) = s.m;
    (*M)(2, 2) = s.m * (4 * s.a * s.a + 4 * s.c * s.c) / 12.0;
    auto ds = std::make_shared<LagrangianLinearTIDS>(vec({s.c * nx, s.c * ny, -s.alpha}),
                                                     vec({s.v0 * dx, s.v0 * dy, 0.0}), M);
    ds->setFExtPtr(vec({0.0, -s.m * kG, 0.0}));
    std::vector<SP::Interaction> corners;
    for (double side : {-1.0, 1.0}) {
      auto law = std::make_shared<NewtonImpactFrictionNSL>(0.0, 0.0, s.mu, 2);
      corners.push_back(std::make_shared<Interaction>(
          law, std::make_shared<PointPlaneR>(side * s.a, -s.c, 0.0, nx, ny)));
    }
    Run m = make_simulation(ds, corners, s.settings);
    return run(m, s.settings, r, 0, 1, [&](const SiconosVector& q) {
      double g = 1e300;
      for (double side : {-1.0, 1.0}) {
        const double c = std::cos(q(2)), sn = std::sin(q(2));
        const double px = q(0) + c * side * s.a + sn * s.c, py = q(1) + sn * side * s.a - c * s.c;
        g = std::min(g, nx * px + ny * py);
      }
      return g;
    });
  });
}

Trajectory siconos_jeffcott(const JeffcottCase& s, const Record& r) {
  return guarded("Jeffcott rotor", [&] {
    Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
    LoadedTIDS::Load load;
    load.F = s.F;
    load.Omega = s.Omega;
    load.phase = s.phase;
    auto ds = std::make_shared<LoadedTIDS>(vec({s.x0, s.y0}), vec({s.vx0, s.vy0}), dense(s.m * I),
                                           dense(s.k * I), dense(s.c * I), load);
    auto law = std::make_shared<NewtonImpactFrictionNSL>(0.0, 0.0, s.mu, 2);
    auto inter = std::make_shared<Interaction>(
        law, std::make_shared<RingR>(0, 1, -1, s.R, s.delta, s.Omega));
    Run m = make_simulation(ds, {inter}, s.settings);
    return run(m, s.settings, r, 0, 1,
               [&](const SiconosVector& q) { return s.delta - std::hypot(q(0), q(1)); });
  });
}

Trajectory siconos_shaft(const ShaftCase& s, const Record& r) {
  const ShaftMatrices sm = shaft_matrices(s);
  return guarded("FE shaft", [&] {
    const unsigned n = static_cast<unsigned>(sm.M.rows());
    auto q0 = std::make_shared<SiconosVector>(n);
    auto v0 = std::make_shared<SiconosVector>(n);
    LoadedTIDS::Load push;
    push.ix = sm.ux;
    push.iy = sm.uy;
    push.F = sm.push;
    push.rotating = false;
    push.ramp = s.push_ramp;
    auto ds = std::make_shared<LoadedTIDS>(q0, v0, dense(sm.M), dense(sm.K), dense(sm.C), push);
    auto law = std::make_shared<NewtonImpactFrictionNSL>(0.0, 0.0, s.mu, 2);
    auto inter = std::make_shared<Interaction>(
        law, std::make_shared<RingR>(sm.ux, sm.uy, sm.phi, s.R, s.delta, s.Omega));
    Run m = make_simulation(ds, {inter}, s.settings);
    return run(m, s.settings, r, sm.ux, sm.uy, [&](const SiconosVector& q) {
      return s.delta - std::hypot(q(static_cast<unsigned>(sm.ux)), q(static_cast<unsigned>(sm.uy)));
    });
  });
}

}  // namespace rubsim::peer
