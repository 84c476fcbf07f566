#pragma once
// Fixed-precision, locale-independent number formatting, so golden files compare byte for byte.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace ringtoss::shell {

// Default number of decimals: 6 (µm for metres, µrad for radians).
inline constexpr int kDecimals = 6;

// Fixed notation; "-0.000000" prints as "0.000000"; nan/inf print as "nan", "inf", "-inf".
std::string Fixed(double value, int decimals = kDecimals);

// Fixed() of a result that may not exist (NaN: no landing, no crossing), else `none`: a result
// is never printed as nan or inf.
std::string FixedOrNone(double value, int decimals = kDecimals, const std::string& none = "none");

// Space-separated Fixed() of each entry.
std::string FixedList(const Eigen::VectorXd& values, int decimals = kDecimals);
std::string FixedList(const Eigen::Vector3d& values, int decimals = kDecimals);

// Roll-pitch-yaw of a rotation for printing: an angle that would print as -pi prints as +pi
// (the same rotation), so rounding noise in the sign cannot change the output.
Eigen::Vector3d PrintableRpy(const Eigen::Matrix3d& R);

// "xyz_m X Y Z rpy_rad R P Y": a pose on one line.
std::string PoseText(const Eigen::Isometry3d& X);

// Pads `text` on the right (left_align) or left to `width` characters.
std::string Pad(const std::string& text, std::size_t width, bool left_align = true);

double RadToDeg(double rad);
double DegToRad(double deg);

}  // namespace ringtoss::shell
