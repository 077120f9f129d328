// Oracles of the contact geometry kernels (contacts/geometry.h): gaps against their closed forms,
// normals against central differences of the gap (n = grad_1 g_N, -n = grad_2 g_N), the contact
// points against p1 - p2 = g_N n and their contours, the tangents orthonormal to n, and the
// coincident-centre fallback. Seeded random configurations.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <random>

#include "contacts/geometry.h"
#include "tests/support/tolerances.h"

using namespace rubsim;

namespace {

using Vec = Eigen::Vector3d;

Vec random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Vec(u(rng), u(rng), u(rng));
}

Vec random_unit(std::mt19937& rng) {
  Vec v = random_vector(rng, 1.0);
  while (v.norm() < 0.1) v = random_vector(rng, 1.0);
  return v.normalized();
}

/// Central-difference gradient of f at x, step h [m] (tolerances.h: kGeometryFd).
Vec gradient(const std::function<double(const Vec&)>& f, const Vec& x, double h = 1e-7) {
  Vec g;
  for (int k = 0; k < 3; ++k) {
    const Vec e = h * Vec::Unit(k);
    g(k) = (f(x + e) - f(x - e)) / (2.0 * h);
  }
  return g;
}

constexpr int kSamples = 200;

}  // namespace

TEST_CASE("geometry (K1): sphere-plane gap, normal and points against the closed form and the "
          "gap's gradient", "[contacts][geometry]") {
  std::mt19937 rng(11);
  for (int s = 0; s < kSamples; ++s) {
    const Vec p = random_vector(rng, 1.0), r_P = random_vector(rng, 1.0), n_P = random_unit(rng);
    const double R = s % 4 == 0 ? 0.0 : 0.3 * std::abs(random_vector(rng, 1.0).x());
    const ContactGeometry geo = sphere_plane(p, R, r_P, n_P);
    // Distance of the centre from the plane minus the radius.
    const double distance = (p - r_P).dot(n_P);
    CHECK(geo.g_N == Approx(distance - R).margin(tol::kProx));
    CHECK(geo.n.isApprox(n_P, tol::kProx));
    // n = grad_p g_N, -n = grad_{r_P} g_N
    const Vec grad_p = gradient([&](const Vec& x) { return sphere_plane_gap(x, R, r_P, n_P); }, p);
    const Vec grad_r = gradient([&](const Vec& x) { return sphere_plane_gap(p, R, x, n_P); }, r_P);
    CHECK((grad_p - geo.n).norm() <= tol::kGeometryFd);
    CHECK((grad_r + geo.n).norm() <= tol::kGeometryFd);
    // p1 on the sphere, p2 on the plane, p1 - p2 = g_N n
    CHECK((geo.p1 - p).norm() == Approx(R).margin(tol::kProx));
    CHECK(std::abs((geo.p2 - r_P).dot(n_P)) <= tol::kProx);
    CHECK((geo.p1 - geo.p2 - geo.g_N * geo.n).norm() <= tol::kProx);
    // The gap-only kernel gives the same number.
    CHECK(sphere_plane_gap(p, R, r_P, n_P) == geo.g_N);
  }
}

TEST_CASE("geometry (K2): circle-in-circle gap, normal and points against the closed form and "
          "the gap's gradient", "[contacts][geometry]") {
  std::mt19937 rng(12);
  for (int s = 0; s < kSamples; ++s) {
    const Vec a = random_unit(rng);
    const Vec c_r = random_vector(rng, 1.0);
    const double R_r = 0.05, R_d = 0.04;
    // Disk centre: an in-plane offset of 0..15 mm (inside and outside the 10 mm clearance) plus
    // an axial offset, which the gap ignores.
    Vec d_plane = random_vector(rng, 1.0);
    d_plane -= a.dot(d_plane) * a;
    d_plane = d_plane.normalized() * (0.001 + 0.014 * (s % 15) / 14.0);
    const double axial = 0.02 * random_vector(rng, 1.0).x();
    const Vec c_d = c_r + d_plane + axial * a;
    const ContactGeometry geo = circle_in_circle(c_d, R_d, c_r, R_r, a, random_unit(rng));
    CHECK(geo.g_N == Approx(R_r - R_d - d_plane.norm()).margin(tol::kProx));
    CHECK((geo.n + d_plane.normalized()).norm() <= tol::kProx);  // from the wall to the centre
    CHECK(std::abs(geo.n.dot(a)) <= tol::kProx);
    const Vec grad_d =
        gradient([&](const Vec& x) { return circle_in_circle_gap(x, R_d, c_r, R_r, a); }, c_d);
    const Vec grad_r =
        gradient([&](const Vec& x) { return circle_in_circle_gap(c_d, R_d, x, R_r, a); }, c_r);
    CHECK((grad_d - geo.n).norm() <= tol::kGeometryFd);
    CHECK((grad_r + geo.n).norm() <= tol::kGeometryFd);
    // p1 on the disk rim, p2 on the ring (in the disk's axial plane), p1 - p2 = g_N n
    CHECK((geo.p1 - c_d).norm() == Approx(R_d).margin(tol::kProx));
    CHECK(std::abs((geo.p1 - c_d).dot(a)) <= tol::kProx);
    const Vec ring_arm = geo.p2 - c_r;
    CHECK((ring_arm - a.dot(ring_arm) * a).norm() == Approx(R_r).margin(tol::kProx));
    CHECK(a.dot(ring_arm) == Approx(axial).margin(tol::kProx));
    CHECK((geo.p1 - geo.p2 - geo.g_N * geo.n).norm() <= tol::kProx);
    CHECK(circle_in_circle_gap(c_d, R_d, c_r, R_r, a) == geo.g_N);
  }
}

TEST_CASE("geometry (K2): coincident centres take the default direction, projected to the ring's "
          "plane, the limit of the normal from that side", "[contacts][geometry]") {
  std::mt19937 rng(13);
  for (int s = 0; s < 50; ++s) {
    const Vec a = random_unit(rng), c_r = random_vector(rng, 1.0);
    const Vec n_default = random_unit(rng);
    Vec expected_out = n_default - a.dot(n_default) * a;
    if (expected_out.norm() < 0.1) continue;
    expected_out.normalize();
    const double R_r = 0.05, R_d = 0.04;
    const Vec axial = 0.01 * a;
    const ContactGeometry geo = circle_in_circle(c_r + axial, R_d, c_r, R_r, a, n_default);
    CHECK(geo.g_N == Approx(R_r - R_d).margin(tol::kProx));
    CHECK((geo.n + expected_out).norm() <= tol::kProx);
    CHECK((geo.p1 - geo.p2 - geo.g_N * geo.n).norm() <= tol::kProx);
    // A disk 1 um off the centre along the default direction has the same normal (up to the
    // cancellation in c_d - c_r).
    const ContactGeometry near =
        circle_in_circle(c_r + axial + 1e-6 * expected_out, R_d, c_r, R_r, a, -n_default);
    CHECK((near.n - geo.n).norm() <= tol::kGeometryCancellation);
    CHECK(near.g_N == Approx(R_r - R_d - 1e-6).margin(tol::kProx));
  }
}

TEST_CASE("geometry (K4): sphere-sphere gap, normal and points against the closed form and the "
          "gap's gradient, coincident centres take the default normal", "[contacts][geometry]") {
  std::mt19937 rng(14);
  for (int s = 0; s < kSamples; ++s) {
    const Vec c1 = random_vector(rng, 1.0), c2 = random_vector(rng, 1.0);
    const double R1 = 0.1 + 0.1 * (s % 3), R2 = 0.05 + 0.2 * (s % 5) / 4.0;
    const ContactGeometry geo = sphere_sphere(c1, R1, c2, R2, random_unit(rng));
    CHECK(geo.g_N == Approx((c1 - c2).norm() - R1 - R2).margin(tol::kProx));
    CHECK((geo.n - (c1 - c2).normalized()).norm() <= tol::kProx);
    const Vec grad_1 = gradient([&](const Vec& x) { return sphere_sphere_gap(x, R1, c2, R2); }, c1);
    const Vec grad_2 = gradient([&](const Vec& x) { return sphere_sphere_gap(c1, R1, x, R2); }, c2);
    CHECK((grad_1 - geo.n).norm() <= tol::kGeometryFd);
    CHECK((grad_2 + geo.n).norm() <= tol::kGeometryFd);
    CHECK((geo.p1 - c1).norm() == Approx(R1).margin(tol::kProx));
    CHECK((geo.p2 - c2).norm() == Approx(R2).margin(tol::kProx));
    CHECK((geo.p1 - geo.p2 - geo.g_N * geo.n).norm() <= tol::kProx);
    CHECK(sphere_sphere_gap(c1, R1, c2, R2) == geo.g_N);
  }
  const Vec c = random_vector(rng, 1.0), n_default(0.0, 3.0, 4.0);
  const ContactGeometry geo = sphere_sphere(c, 0.1, c, 0.2, n_default);
  CHECK(geo.g_N == Approx(-0.3).margin(tol::kProx));
  CHECK((geo.n - Vec(0.0, 0.6, 0.8)).norm() <= tol::kProx);
  CHECK((geo.p1 - geo.p2 - geo.g_N * geo.n).norm() <= tol::kProx);
}

TEST_CASE("geometry (K3): planar and spatial tangents are unit, orthogonal to n and right-handed",
          "[contacts][geometry]") {
  std::mt19937 rng(15);
  for (int s = 0; s < kSamples + 6; ++s) {
    ContactGeometry geo;
    // The six axis directions first (the least-aligned axis is then a tie), then random ones.
    geo.n = s < 6 ? Vec((s < 3 ? 1.0 : -1.0) * Vec::Unit(s % 3)) : random_unit(rng);
    spatial_tangents(geo);
    CHECK(geo.t1.norm() == Approx(1.0).margin(tol::kProx));
    CHECK(geo.t2.norm() == Approx(1.0).margin(tol::kProx));
    CHECK(std::abs(geo.t1.dot(geo.n)) <= tol::kProx);
    CHECK(std::abs(geo.t2.dot(geo.n)) <= tol::kProx);
    CHECK(std::abs(geo.t1.dot(geo.t2)) <= tol::kProx);
    CHECK((geo.t1.cross(geo.t2) - geo.n).norm() <= tol::kProx);  // (t1, t2, n) right-handed
    // Planar: the plane of motion's normal a, n in that plane.
    const Vec a = random_unit(rng);
    ContactGeometry planar;
    planar.n = (geo.n - a.dot(geo.n) * a).normalized();
    planar_tangents(a, planar);
    CHECK(planar.t1.norm() == Approx(1.0).margin(tol::kProx));
    CHECK(std::abs(planar.t1.dot(planar.n)) <= tol::kProx);
    CHECK(std::abs(planar.t1.dot(a)) <= tol::kProx);
    CHECK((planar.t1 - a.cross(planar.n)).norm() <= tol::kProx);
    CHECK(planar.t2 == a);
  }
}
