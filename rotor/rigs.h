// The two rotors of the test rig [T 3, appendices B, C]: the "40 mm shaft" and the "12 mm
// shaft", each a uniform steel shaft on two ball bearings (6000 N/mm mounting) carrying three
// disks: the magnetic-bearing disk, the big disk and the auxiliary-bearing (contact) disk.
// [T] gives the disk masses, the shaft diameter, the bearing mounting stiffness and four
// dimensions A < B < C < D without saying which is which; the choices made here (positions,
// disk diameters and inertias, material, damping; the bearing mounting and the 12 mm rig's
// big-disk position and diameter calibrated on the measured frequencies [T Tables 3.1, 3.2] by
// rotor/tools/rig_frequency_fit.cpp) and their reasons are in docs/rig-parameters.md.
#pragma once

#include "rotor/shaft.h"

namespace rubsim::rotor {

/// A disk of the rig, a steel cylinder whose thickness follows from its mass and diameters.
struct RigDisk {
  double z = 0.0;               ///< position along the shaft [m]
  double m = 0.0;               ///< mass [kg] [T Tables B.2, C.2]
  double outer_diameter = 0.0;  ///< [m] (chosen)
  double bore = 0.0;            ///< [m] (the shaft diameter)
};

/// Everything that defines one rig rotor. Plain data: edit a copy (e.g. move the big disk, as on
/// the rig) and build it with rig_definition.
struct RigData {
  double shaft_diameter = 0.0;      ///< [m] [T Tables B.2, C.2]
  double shaft_length = 0.0;        ///< [m]
  double z_bearing_drive = 0.0;     ///< ball bearing beside the clutch [m]
  double z_bearing_open = 0.0;      ///< ball bearing at the open end [m]
  RigDisk magnetic_bearing_disk;    ///< runs inside the magnetic bearing (excitation)
  RigDisk big_disk;                 ///< carries the unbalance masses
  RigDisk auxiliary_bearing_disk;   ///< runs inside the active auxiliary bearing (contact)
  double k_bearing = 0.0;           ///< isotropic bearing stiffness [N/m] (calibrated; [T B.2,
                                    ///< C.2] nominal: kNominalBearingStiffness)
  double d_bearing = 0.0;           ///< bearing damping [N s/m] (chosen)
  double k_tilt_bearing = 0.0;      ///< bearing moment (tilt) stiffness [N m/rad] (calibrated)
  double E = 2.1e11;                ///< [Pa]
  double G = 8.08e10;               ///< [Pa]
  double rho = 7850.0;              ///< [kg/m^3], shaft and disks
  double eta = 0.0;                 ///< Kelvin-Voigt damping time of the shaft [s] (chosen)
  double max_element_length = 0.0;  ///< [m], mesh size
};

/// Speed in rpm -> rad/s.
constexpr double rpm(double n) { return n * 3.14159265358979323846 / 30.0; }

/// The bearing mounting stiffness of [T Tables B.2, C.2], 6000 N/mm [N/m].
constexpr double kNominalBearingStiffness = 6.0e6;

/// Distance [m] of the 12 mm rig's big-disk mid-plane beyond its dimension C of [T Table C.1]
/// (calibrated on [T Table 3.2]; docs/rig-parameters.md): the drawings are not in the text, and
/// the big disk is the component that is moved on the rig [T 3]; no J_d, clamping stiffness or
/// tilt stiffness brings the 12 mm rotor's 2nd mode within 3 % without it. The 40 mm rig's big
/// disk stays at C (its two frequencies are met by the mounting alone).
constexpr double kBigDiskOffset12mm = 0.0185;

/// [T appendix B] "40 mm shaft", calibrated bearing mounting (README).
RigData rig_40mm_shaft();
/// [T appendix C] "12 mm shaft", calibrated bearing mounting (README).
RigData rig_12mm_shaft();

/// Sections split at every bearing and disk position, disks from geometry (disk_from_geometry),
/// isotropic bearings. Throws std::invalid_argument for positions outside the shaft or
/// coinciding components.
RotorDefinition rig_definition(const RigData& rig);

/// Node indices of the components of a rotor built from rig_definition(rig).
struct RigNodes {
  int bearing_drive = -1, bearing_open = -1;
  int magnetic_bearing_disk = -1, big_disk = -1, auxiliary_bearing_disk = -1;
};
RigNodes rig_nodes(const RigData& rig, const Rotor& rotor);

}  // namespace rubsim::rotor
