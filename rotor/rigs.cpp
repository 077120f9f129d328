#include "rotor/rigs.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace rubsim::rotor {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Two components closer than this [m] are one position error.
constexpr double kMinSpacing = 1e-6;

RigData common_40mm_12mm() {
  RigData r;
  // Layout (docs/rig-parameters.md): drive-end bearing at z = 0; [T Figs. B.1, C.1] dimensions
  // measured from it: A magnetic-bearing disk, B auxiliary-bearing disk, C big disk (the only
  // dimension that differs between the configurations, and the big disk is the component [T 3]
  // says is moved to change the resonances; on the 12 mm rig its mid-plane at
  // C + kBigDiskOffset12mm), D the open-end bearing. The shaft ends at the bearings.
  r.z_bearing_drive = 0.0;
  r.z_bearing_open = 0.590;  // D
  r.shaft_length = 0.590;
  // Bearing mounting, calibrated on [T Tables 3.1, 3.2] jointly for both configurations (same
  // housings), together with the 12 mm rig's big-disk position and diameter (least squares on
  // log f, rotor/tools/rig_frequency_fit.cpp, docs/rig-parameters.md): [T Tables B.2, C.2] give
  // 6000 N/mm, with which the 40 mm rotor cannot reach its measured 110 / 367 Hz (85 / 235 Hz);
  // 3.4e7 N/m and a small moment stiffness 500 N m/rad fit all five within 1.7 %.
  r.k_bearing = 3.4e7;
  r.k_tilt_bearing = 500.0;
  r.d_bearing = 200.0;  // chosen: bearing-mode damping ratio of about 1 % (README)
  r.eta = 1.0e-5;       // chosen: steel, modal damping eta omega / 2 = 0.075 % at 24 Hz
  r.max_element_length = 0.02;
  return r;
}

}  // namespace

RigData rig_40mm_shaft() {
  RigData r = common_40mm_12mm();
  r.shaft_diameter = 0.040;
  r.magnetic_bearing_disk = {0.175, 2.6, 0.100, 0.040};   // A [T Tables B.1, B.2]
  r.auxiliary_bearing_disk = {0.280, 1.4, 0.080, 0.040};  // B
  r.big_disk = {0.430, 9.6, 0.200, 0.040};                // C
  return r;
}

RigData rig_12mm_shaft() {
  RigData r = common_40mm_12mm();
  r.shaft_diameter = 0.012;
  r.magnetic_bearing_disk = {0.175, 0.519, 0.060, 0.012};   // A [T Tables C.1, C.2]
  r.auxiliary_bearing_disk = {0.280, 0.791, 0.080, 0.012};  // B
  // C + offset and 130 mm diameter (24.3 mm thick), calibrated: the position sets the 2nd mode,
  // the diametral inertia the 3rd, in which the big disk tilts (docs/rig-parameters.md).
  r.big_disk = {0.380 + kBigDiskOffset12mm, 2.51, 0.130, 0.012};
  return r;
}

RotorDefinition rig_definition(const RigData& rig) {
  const std::pair<const char*, double> parts[] = {
      {"drive-end bearing", rig.z_bearing_drive},
      {"open-end bearing", rig.z_bearing_open},
      {"magnetic-bearing disk", rig.magnetic_bearing_disk.z},
      {"big disk", rig.big_disk.z},
      {"auxiliary-bearing disk", rig.auxiliary_bearing_disk.z}};
  if (!(rig.shaft_length > 0.0) || !std::isfinite(rig.shaft_length)) {
    std::ostringstream s;
    s << "rig: shaft length must be > 0, got " << rig.shaft_length << " m";
    throw std::invalid_argument(s.str());
  }
  std::vector<double> cuts{0.0, rig.shaft_length};
  for (const auto& [name, z] : parts) {
    if (!(z >= 0.0 && z <= rig.shaft_length)) {
      std::ostringstream s;
      s << "rig: " << name << " position must be in [0, " << rig.shaft_length << "] m, got " << z
        << " m";
      throw std::invalid_argument(s.str());
    }
    for (const auto& [other, zo] : parts) {
      if (name != other && std::abs(z - zo) < kMinSpacing) {
        std::ostringstream s;
        s << "rig: " << name << " and " << other << " are at the same position z = " << z << " m";
        throw std::invalid_argument(s.str());
      }
    }
    cuts.push_back(z);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end(),
                         [](double a, double b) { return std::abs(a - b) < kMinSpacing; }),
             cuts.end());

  RotorDefinition def;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    ShaftSection s;
    s.length = cuts[i + 1] - cuts[i];
    s.outer_diameter = rig.shaft_diameter;
    s.E = rig.E;
    s.G = rig.G;
    s.rho = rig.rho;
    s.eta = rig.eta;
    s.max_element_length = rig.max_element_length;
    def.sections.push_back(s);
  }
  const std::vector<double> z = node_positions(def.sections);
  for (const RigDisk* d :
       {&rig.magnetic_bearing_disk, &rig.big_disk, &rig.auxiliary_bearing_disk}) {
    // Thickness of a steel cylinder of the given mass and diameters.
    const double area = kPi / 4.0 * (d->outer_diameter * d->outer_diameter - d->bore * d->bore);
    const double thickness = d->m / (rig.rho * area);
    def.disks.push_back(disk_from_geometry(node_at(z, d->z, kMinSpacing), d->outer_diameter,
                                           d->bore, thickness, rig.rho));
  }
  for (double zb : {rig.z_bearing_drive, rig.z_bearing_open}) {
    Bearing b = isotropic_bearing(node_at(z, zb, kMinSpacing), rig.k_bearing, rig.d_bearing);
    b.k_tilt = rig.k_tilt_bearing;
    def.bearings.push_back(b);
  }
  return def;
}

RigNodes rig_nodes(const RigData& rig, const Rotor& rotor) {
  RigNodes n;
  n.bearing_drive = node_at(rotor.z, rig.z_bearing_drive, kMinSpacing);
  n.bearing_open = node_at(rotor.z, rig.z_bearing_open, kMinSpacing);
  n.magnetic_bearing_disk = node_at(rotor.z, rig.magnetic_bearing_disk.z, kMinSpacing);
  n.big_disk = node_at(rotor.z, rig.big_disk.z, kMinSpacing);
  n.auxiliary_bearing_disk = node_at(rotor.z, rig.auxiliary_bearing_disk.z, kMinSpacing);
  return n;
}

}  // namespace rubsim::rotor
