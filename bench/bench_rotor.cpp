// Steps per second of a rotor rubbing in a ring (issue 3's benchmark): uniform shafts of 10, 100
// and 1000 elements (5 DOF per node, a spinning linear body factorised once by UMFPACK) with one
// frictional circle-in-circle contact in permanent rub, and the 12 mm rig rotor, full FE and
// Craig-Bampton reduced, in the same rub.
// Run: build/bench/bench_rotor --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <Eigen/SparseLU>

#include "elements/contact_elements.h"
#include "elements/elements.h"
#include "engine/data.h"
#include "engine/step.h"
#include "rotor/model/rig_models.h"
#include "rotor/model/rotor_element.h"

using namespace rubsim;
namespace rr = rubsim::rotor;

namespace {

constexpr double kClearance = 0.3e-3;

// Radial force that would deflect `node` by three clearances without the ring.
double push_force(const rr::Rotor& rotor, int node) {
  Eigen::SparseMatrix<double> K = rotor.matrices.K;
  K.makeCompressed();
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(K);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(rotor.n_dofs);
  f(rr::dof_index(node, rr::NodeDof::kUx)) = 1.0;
  return 3.0 * kClearance / lu.solve(f)(rr::dof_index(node, rr::NodeDof::kUx));
}

// The rotor in the given coordinates at 500 rpm, disk of radius R at `node` pushed into a fixed
// ring (mu = 0.2): permanent rub after a few ms.
// all_frames = false: only the disk node gets a frame (RotorElementOptions::frame_nodes).
Model rub_model(const rr::Rotor& rotor, const rr::LinearRotor& coordinates, int node, double R,
                bool all_frames = true) {
  ModelBuilder b;
  b.options().dt = 1e-4;
  b.options().output_interval = 0.0;
  rr::RotorElementOptions eo;
  if (!all_frames) eo.frame_nodes = {node};
  const rr::RotorHandle h =
      rr::add_rotor(b, "rotor", rotor, coordinates, rr::constant_speed(rr::rpm(500.0)), eo);
  const int disk = rr::node_frame(h, node);
  const int ring =
      b.add_frame("ring", -1, Eigen::Vector3d(0, 0, rotor.z[static_cast<size_t>(node)]));
  add_ring_contact(b, "rub", disk, ring, R, R + kClearance, FrictionKind::kPlanar, 0.2, 0.0);
  add_force(b, "push", disk, Eigen::Vector3d(push_force(rotor, node), 0, 0));
  return b.build();
}

// Uniform steel shaft, 1 m x 20 mm, n elements, bearings at the ends, drive coupling at node 0,
// a 80 mm disk at the middle node.
rr::Rotor uniform_shaft(int n) {
  rr::RotorDefinition def;
  rr::ShaftSection s;
  s.length = 1.0;
  s.outer_diameter = 0.02;
  s.eta = 1e-5;
  s.n_elements = n;
  def.sections = {s};
  def.disks = {rr::disk_from_geometry(n / 2, 0.08, 0.02, 0.03, 7850.0)};
  rr::Bearing drive = rr::isotropic_bearing(0, 1e7, 200.0);
  drive.k_phi = 5000.0;
  drive.d_phi = 2.0;
  def.bearings = {drive, rr::isotropic_bearing(n, 1e7, 200.0)};
  return rr::build_rotor(def);
}

void run_steps(benchmark::State& state, const Model& model, int warmup) {
  Data data = make_data(model);
  for (int k = 0; k < warmup; ++k) step(model, data);
  long steps = 0;
  for (auto _ : state) {
    step(model, data);
    ++steps;
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["dofs"] = model.nu;
  state.counters["active"] = data.step_stats.active_contacts;
  state.counters["factorisations"] = static_cast<double>(data.run_stats.factorisations);
}

// range(0) elements; range(1) = 1: a frame on every node (the default), 0: only the disk's.
void BM_ShaftRub(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const rr::Rotor rotor = uniform_shaft(n);
  const Model model =
      rub_model(rotor, rr::constrained_rotor(rotor), n / 2, 0.04, state.range(1) != 0);
  run_steps(state, model, 500);
}
BENCHMARK(BM_ShaftRub)
    ->Args({10, 1})
    ->Args({100, 1})
    ->Args({1000, 1})
    ->Args({1000, 0})
    ->Unit(benchmark::kMicrosecond);

// 12 mm rig (rig scenario rotor with its drive coupling), full FE or Craig-Bampton with the
// magnetic and auxiliary disks as boundary nodes and range(0) modes per plane.
void BM_Rig12Rub(benchmark::State& state) {
  const int n_bending = static_cast<int>(state.range(0));
  rr::RigModelOptions o;
  o.ring = false;
  const rr::RigModel rig = rr::rig12_model(o);
  const int aux = rig.nodes.auxiliary_bearing_disk;
  rr::CraigBamptonOptions cb;
  cb.boundary_nodes = {rig.nodes.magnetic_bearing_disk, aux};
  cb.n_bending = n_bending;
  cb.n_torsion = 2;
  const rr::LinearRotor coordinates =
      n_bending > 0 ? rr::craig_bampton(rig.rotor, cb) : rr::constrained_rotor(rig.rotor);
  const Model model = rub_model(rig.rotor, coordinates, aux, rig.disk_radius);
  run_steps(state, model, 500);
}
BENCHMARK(BM_Rig12Rub)->Arg(0)->Arg(10)->Arg(6)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
