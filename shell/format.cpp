#include "shell/format.h"

#include <charconv>
#include <cmath>
#include <numbers>

#include "core/math/pose.h"

namespace ringtoss::shell {

std::string Fixed(double value, int decimals) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed, decimals);
  if (ec != std::errc()) return "overflow";
  std::string text(buffer, end);
  // A value that rounds to zero prints without a sign.
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

std::string FixedOrNone(double value, int decimals, const std::string& none) {
  return std::isfinite(value) ? Fixed(value, decimals) : none;
}

std::string FixedList(const Eigen::VectorXd& values, int decimals) {
  std::string text;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (i) text += ' ';
    text += Fixed(values(i), decimals);
  }
  return text;
}

std::string FixedList(const Eigen::Vector3d& values, int decimals) {
  return FixedList(Eigen::VectorXd(values), decimals);
}

std::string Pad(const std::string& text, std::size_t width, bool left_align) {
  if (text.size() >= width) return text;
  const std::string fill(width - text.size(), ' ');
  return left_align ? text + fill : fill + text;
}

Eigen::Vector3d PrintableRpy(const Eigen::Matrix3d& R) {
  Eigen::Vector3d rpy = RpyFromRotation(R);
  for (int i : {0, 2}) {  // roll and yaw live in [-pi, pi]; pitch never reaches ±pi
    if (rpy(i) < -std::numbers::pi + 1e-6) rpy(i) += 2 * std::numbers::pi;  // would print as -3.141593
  }
  return rpy;
}

std::string PoseText(const Eigen::Isometry3d& X) {
  return "xyz_m " + FixedList(Eigen::Vector3d(X.translation())) + " rpy_rad " +
         FixedList(PrintableRpy(X.rotation()));
}

double RadToDeg(double rad) { return rad * 180.0 / std::numbers::pi; }
double DegToRad(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace ringtoss::shell
