#pragma once
// The default robot's URDF without its two fingers, for comparisons with KDL chains (which skip
// side branches): the KDL test and the inverse-dynamics benchmark use the same model.

#include <fstream>
#include <sstream>
#include <string>

namespace ringtoss::test {

inline std::string ReadFile(const char* path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The URDF without the finger joints and links (four consecutive elements, left joint first);
// empty when they are not found in that order.
inline std::string ArmOnlyUrdf(const std::string& urdf) {
  const std::size_t begin = urdf.find("<joint name=\"wsg_finger_left_joint\"");
  const std::size_t right_link = urdf.find("<link name=\"wsg_finger_right\">");
  if (begin == std::string::npos || right_link == std::string::npos || right_link < begin) return "";
  const std::string close = "</link>";
  const std::size_t end = urdf.find(close, right_link);
  if (end == std::string::npos) return "";
  return urdf.substr(0, begin) + urdf.substr(end + close.size());
}

}  // namespace ringtoss::test
