// Units, constants and the linear-algebra types every core uses.
// Internal computations are SI (m, s, J, kg). Fluences cross the API in J/cm² where the
// name says so (`_J_cm2`), because material data and the paper use that unit.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace despin {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

namespace units {
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kCm2_per_m2 = 1.0e4;           // 1 m² = 1e4 cm²
inline constexpr double kJ_cm2_per_J_m2 = 1.0e-4;      // Φ[J/cm²] = Φ[J/m²] · 1e-4
inline constexpr double kJ_m2_per_J_cm2 = 1.0e4;
inline constexpr double kDeg_per_rad = 180.0 / kPi;
inline constexpr double kRad_per_deg = kPi / 180.0;
inline constexpr double kS_per_day = 86400.0;

inline constexpr double J_cm2_to_J_m2(double phi_J_cm2) { return phi_J_cm2 * kJ_m2_per_J_cm2; }
inline constexpr double J_m2_to_J_cm2(double phi_J_m2) { return phi_J_m2 * kJ_cm2_per_J_m2; }
inline constexpr double deg_to_rad(double deg) { return deg * kRad_per_deg; }
inline constexpr double rad_to_deg(double rad) { return rad * kDeg_per_rad; }
}  // namespace units

}  // namespace despin
