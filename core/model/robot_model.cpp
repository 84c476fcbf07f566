#include "core/model/robot_model.h"

// URDF loading through urdfdom. Order of links, joints and q: depth-first pre-order from the
// root link. Siblings come in the order urdfdom lists a link's child joints, which is sorted by
// joint name (urdfdom keeps joints in a std::map), not the order of the file. links() and
// joints() share that order: joint k's child link is link k + 1, so every joint's parent link
// comes before its child (kinematics relies on this).
//
// Before urdfdom sees the text, a small XML scanner checks that tags balance (urdfdom's own
// message for broken XML is only "Could not find the 'robot' element"), bounds the nesting depth
// (TinyXML recurses), refuses joint cycles (urdfdom leaks the links of a cyclic graph when it
// then fails to find a root), and records line numbers and the elements urdfdom ignores.

#include <urdf_parser/urdf_parser.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <console_bridge/console.h>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <mutex>
#include <sstream>
#include <unordered_map>
#include <utility>

#include <Eigen/Eigenvalues>

#include "core/errors.h"
#include "core/text/number_text.h"
#include "core/text/quote_text.h"
#include "core/text/file_read.h"

namespace ringtoss {

const char* JointTypeName(JointType type) {
  switch (type) {
    case JointType::kFixed: return "fixed";
    case JointType::kRevolute: return "revolute";
    case JointType::kContinuous: return "continuous";
    case JointType::kPrismatic: return "prismatic";
  }
  return "unknown";
}

const char* ShapeTypeName(ShapeType type) {
  switch (type) {
    case ShapeType::kBox: return "box";
    case ShapeType::kCylinder: return "cylinder";
    case ShapeType::kSphere: return "sphere";
    case ShapeType::kCapsule: return "capsule";
  }
  return "unknown";
}

namespace {

constexpr std::size_t kMaxXmlDepth = 64;     // URDF needs 4; TinyXML recurses per level
constexpr std::size_t kMaxElements = 10000;  // links or joints; urdfdom frees link chains recursively

std::string Num(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

std::string Significant(double value) {
  char buffer[32];
  const std::to_chars_result result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 6);
  return std::string(buffer, result.ptr);
}

// ---------------------------------------------------------------------------------------------
// XML scanner

// A child element of <robot>.
struct XmlElement {
  std::string_view tag;
  std::string name;  // its name attribute
  int line = 0;
  // Joints: the first <parent link> and <child link>.
  std::string parent_link;
  std::string child_link;
  bool has_parent = false;
  bool has_child = false;
};

struct XmlLinkChild {  // an element inside <link> that urdfdom does not read
  std::string link;
  std::string_view tag;
  int line = 0;
};

struct XmlScan {
  std::vector<XmlElement> elements;
  std::vector<XmlLinkChild> skipped_link_children;
};

bool IsXmlSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool IsNameChar(char c) {
  return !IsXmlSpace(c) && c != '>' && c != '/' && c != '<' && c != '=' && c != '"' && c != '\'';
}

// Decodes the predefined entities as TinyXML does (an unknown '&' stays literal). Character
// references are refused by the caller, since TinyXML decodes them according to the encoding.
std::string DecodeEntities(std::string_view raw) {
  static constexpr std::pair<std::string_view, char> kEntities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  out.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size();) {
    bool replaced = false;
    if (raw[i] == '&') {
      for (const auto& [entity, c] : kEntities) {
        if (raw.substr(i, entity.size()) == entity) {
          out += c;
          i += entity.size();
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) out += raw[i++];
  }
  return out;
}

class XmlScanner {
 public:
  XmlScanner(std::string_view text, const std::string& source) : s_(text), source_(source) {}

  XmlScan Run() {
    std::size_t i = s_.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
    bool robot_seen = false;
    bool in_robot = false;  // inside the first top-level <robot>, the one urdfdom reads
    while (true) {
      i = s_.find('<', i);
      if (i == std::string_view::npos) break;
      if (StartsWith(i, "<!--")) {
        i = SkipPast(i, i + 4, "-->", "comment");
      } else if (StartsWith(i, "<![CDATA[")) {
        i = SkipPast(i, i + 9, "]]>", "CDATA section");
      } else if (StartsWith(i, "<?")) {
        i = SkipPast(i, i + 2, "?>", "processing instruction");
      } else if (StartsWith(i, "<!")) {
        i = SkipDeclaration(i);
      } else if (StartsWith(i, "</")) {
        i = EndTag(i);
      } else {
        i = StartTag(i, robot_seen, in_robot);
      }
    }
    if (!stack_.empty()) {
      Fail(stack_.back().pos, "element <" + std::string(stack_.back().tag) + "> is never closed");
    }
    return std::move(scan_);
  }

 private:
  struct Open {
    std::string_view tag;
    std::size_t pos;
  };

  bool StartsWith(std::size_t i, std::string_view prefix) const { return s_.substr(i, prefix.size()) == prefix; }

  int LineAt(std::size_t pos) {
    if (pos < line_pos_) {
      line_pos_ = 0;
      line_ = 1;
    }
    for (; line_pos_ < pos && line_pos_ < s_.size(); ++line_pos_) {
      if (s_[line_pos_] == '\n') ++line_;
    }
    return line_;
  }

  [[noreturn]] void Fail(std::size_t pos, const std::string& message) {
    throw ModelError(source_ + ":" + std::to_string(LineAt(pos)), "invalid URDF: malformed XML: " + message);
  }

  std::size_t SkipPast(std::size_t start, std::size_t from, std::string_view end, const char* what) {
    const std::size_t e = s_.find(end, from);
    if (e == std::string_view::npos) Fail(start, std::string("unterminated ") + what);
    return e + end.size();
  }

  // <!DOCTYPE ...> and the like, with an optional [internal subset].
  std::size_t SkipDeclaration(std::size_t start) {
    int brackets = 0;
    for (std::size_t j = start + 2; j < s_.size(); ++j) {
      if (s_[j] == '[') {
        ++brackets;
      } else if (s_[j] == ']' && brackets > 0) {
        --brackets;
      } else if (s_[j] == '>' && brackets == 0) {
        return j + 1;
      }
    }
    Fail(start, "unterminated <! declaration");
  }

  std::size_t SkipSpace(std::size_t j) const {
    while (j < s_.size() && IsXmlSpace(s_[j])) ++j;
    return j;
  }

  std::string_view ReadName(std::size_t& j) const {
    const std::size_t begin = j;
    while (j < s_.size() && IsNameChar(s_[j])) ++j;
    return s_.substr(begin, j - begin);
  }

  std::size_t EndTag(std::size_t start) {
    std::size_t j = start + 2;
    const std::string_view tag = ReadName(j);
    j = SkipSpace(j);
    if (tag.empty() || j >= s_.size() || s_[j] != '>') Fail(start, "malformed end tag");
    if (stack_.empty()) Fail(start, "unexpected end tag </" + std::string(tag) + ">");
    if (stack_.back().tag != tag) {
      Fail(start, "end tag </" + std::string(tag) + "> does not match <" + std::string(stack_.back().tag) +
                      "> (line " + std::to_string(LineAt(stack_.back().pos)) + ")");
    }
    stack_.pop_back();
    return j + 1;
  }

  std::size_t StartTag(std::size_t start, bool& robot_seen, bool& in_robot) {
    std::size_t j = start + 1;
    const std::string_view tag = ReadName(j);
    if (tag.empty()) Fail(start, "malformed tag");
    std::string_view name_attr;
    std::string_view link_attr;
    bool has_name = false;
    bool has_link = false;
    bool self_closing = false;
    while (true) {
      j = SkipSpace(j);
      if (j >= s_.size()) Fail(start, "unterminated tag <" + std::string(tag) + ">");
      if (s_[j] == '>') {
        ++j;
        break;
      }
      if (s_[j] == '/') {
        if (j + 1 < s_.size() && s_[j + 1] == '>') {
          self_closing = true;
          j += 2;
          break;
        }
        Fail(j, "malformed tag <" + std::string(tag) + ">");
      }
      const std::string_view attr = ReadName(j);
      if (attr.empty()) Fail(j, "malformed attribute in <" + std::string(tag) + ">");
      j = SkipSpace(j);
      if (j >= s_.size() || s_[j] != '=') {
        Fail(j, "attribute " + std::string(attr) + " in <" + std::string(tag) + "> has no value");
      }
      j = SkipSpace(j + 1);
      if (j >= s_.size() || (s_[j] != '"' && s_[j] != '\'')) {
        Fail(j, "value of attribute " + std::string(attr) + " in <" + std::string(tag) + "> is not quoted");
      }
      const std::size_t close = s_.find(s_[j], j + 1);
      if (close == std::string_view::npos) Fail(j, "unterminated value of attribute " + std::string(attr));
      const std::string_view value = s_.substr(j + 1, close - j - 1);
      j = close + 1;
      if (attr == "name" && !has_name) {
        name_attr = value;
        has_name = true;
      } else if (attr == "link" && !has_link) {
        link_attr = value;
        has_link = true;
      }
    }

    const std::size_t depth = stack_.size();
    if (depth == 0) {
      in_robot = !robot_seen && tag == "robot";
      robot_seen = robot_seen || tag == "robot";
    } else if (in_robot && depth == 1) {
      XmlElement element;
      element.tag = tag;
      element.name = Attribute(name_attr, start);
      element.line = LineAt(start);
      scan_.elements.push_back(std::move(element));
    } else if (in_robot && depth == 2 && !scan_.elements.empty()) {
      XmlElement& parent = scan_.elements.back();
      if (parent.tag == "joint" && has_link) {
        if (tag == "parent" && !parent.has_parent) {
          parent.parent_link = Attribute(link_attr, start);
          parent.has_parent = true;
        } else if (tag == "child" && !parent.has_child) {
          parent.child_link = Attribute(link_attr, start);
          parent.has_child = true;
        }
      } else if (parent.tag == "link" && tag != "inertial" && tag != "visual" && tag != "collision") {
        scan_.skipped_link_children.push_back({parent.name, tag, LineAt(start)});
      }
    }
    if (!self_closing) {
      stack_.push_back({tag, start});
      if (stack_.size() > kMaxXmlDepth) {
        Fail(start, "elements nested more than " + std::to_string(kMaxXmlDepth) + " deep");
      }
    }
    return j;
  }

  std::string Attribute(std::string_view raw, std::size_t pos) {
    if (raw.find("&#") != std::string_view::npos) {
      throw ModelError(source_ + ":" + std::to_string(LineAt(pos)),
                       "invalid URDF: character references (&#...;) in names are not supported");
    }
    return DecodeEntities(raw);
  }

  std::string_view s_;
  const std::string& source_;
  std::vector<Open> stack_;
  XmlScan scan_;
  std::size_t line_pos_ = 0;
  int line_ = 1;
};

// Refuses cycles among joints (parent -> child link names), iteratively.
void CheckNoJointCycle(const XmlScan& scan, const std::string& source) {
  std::unordered_map<std::string, std::vector<const XmlElement*>> children;  // link -> joints
  for (const XmlElement& e : scan.elements) {
    if (e.tag == "joint" && e.has_parent && e.has_child) children[e.parent_link].push_back(&e);
  }
  enum class Mark { kNew, kActive, kDone };
  std::unordered_map<std::string, Mark> mark;
  for (const auto& [start_link, unused] : children) {
    (void)unused;
    if (mark[start_link] != Mark::kNew) continue;
    // Stack of (link, next child index).
    std::vector<std::pair<std::string, std::size_t>> stack{{start_link, 0}};
    mark[start_link] = Mark::kActive;
    while (!stack.empty()) {
      auto& [link, next] = stack.back();
      const auto it = children.find(link);
      if (it == children.end() || next >= it->second.size()) {
        mark[link] = Mark::kDone;
        stack.pop_back();
        continue;
      }
      const XmlElement* joint = it->second[next++];
      Mark& child_mark = mark[joint->child_link];
      if (child_mark == Mark::kActive) {
        throw ModelError(source + ":" + std::to_string(joint->line),
                         "invalid URDF: joint '" + joint->name + "' closes a cycle through link '" +
                             joint->child_link + "'; a URDF must be a tree");
      }
      if (child_mark == Mark::kNew) {
        child_mark = Mark::kActive;
        stack.emplace_back(joint->child_link, 0);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// urdfdom

// Collects console_bridge messages instead of letting them reach stderr.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (sink_ != nullptr && level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      try {
        sink_->push_back(text);
      } catch (...) {  // out of memory: drop the message
      }
    }
  }
  std::vector<std::string>* sink_ = nullptr;
};

// Runs urdfdom with console_bridge captured. One parse at a time: console_bridge's handler is global.
urdf::ModelInterfaceSharedPtr ParseWithUrdfdom(const std::string& xml, std::vector<std::string>& errors) {
  static std::mutex mutex;
  static CaptureHandler capture;  // static: console_bridge keeps a pointer to it as the "previous" handler
  std::lock_guard<std::mutex> lock(mutex);
  console_bridge::OutputHandler* const previous = console_bridge::getOutputHandler();
  capture.sink_ = &errors;
  console_bridge::useOutputHandler(&capture);
  struct Restore {
    console_bridge::OutputHandler* previous;
    ~Restore() {
      console_bridge::useOutputHandler(previous);
      capture.sink_ = nullptr;
    }
  } restore{previous};
  return urdf::parseURDF(xml);
}

bool AllFinite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

// Turns urdfdom's model into a RobotModel; the friend of RobotModel.
class RobotModelBuilder {
 public:
  RobotModelBuilder(std::string_view xml, const std::string& source) : xml_(xml), source_(source) {}

  RobotModel Build() {
    XmlScan scan = XmlScanner(xml_, source_).Run();
    CountElements(scan);
    CheckNoJointCycle(scan, source_);
    for (const XmlElement& e : scan.elements) {
      if (e.tag == "link") link_lines_.emplace(e.name, e.line);
      if (e.tag == "joint") joint_lines_.emplace(e.name, e.line);
    }

    std::vector<std::string> errors;
    urdf::ModelInterfaceSharedPtr urdf_model;
    try {
      urdf_model = ParseWithUrdfdom(std::string(xml_), errors);
    } catch (const std::exception& e) {
      errors.push_back(e.what());
    } catch (...) {
      errors.push_back("unknown urdfdom failure");
    }
    std::string reason;
    for (const std::string& error : errors) reason += (reason.empty() ? "" : "; ") + error;
    if (!urdf_model) {
      if (reason.empty()) reason = "urdfdom rejected it without a message";
      throw ModelError(source_, "invalid URDF: " + reason);
    }
    // urdfdom returns a link it could not read (a NaN or missing mass, an unparsable inertia or
    // geometry) with what it read so far: mass 0, no visuals, no collisions. Refuse it instead.
    if (!errors.empty()) FailUnreadLink(reason, errors);
    // Links own their children: unlink them before urdfdom's model is freed, so that a long chain
    // is not destroyed recursively.
    struct Unlink {
      urdf::ModelInterface& model;
      ~Unlink() {
        for (auto& [name, link] : model.links_) {
          if (link) link->child_links.clear();
        }
      }
    } unlink{*urdf_model};

    model_.name_ = urdf_model->getName();
    AddSkippedNotes(scan);
    BuildTree(*urdf_model);
    ResolveMimics();
    model_.multibody_ = MultibodyModel::FromRobot(model_);
    return std::move(model_);
  }

 private:
  std::string LinkWhere(const std::string& link) const { return Where(link_lines_, link); }
  std::string JointWhere(const std::string& joint) const { return Where(joint_lines_, joint); }
  std::string Where(const std::unordered_map<std::string, int>& lines, const std::string& name) const {
    const auto it = lines.find(name);
    return it == lines.end() ? source_ : source_ + ":" + std::to_string(it->second);
  }
  [[noreturn]] void FailLink(const std::string& link, const std::string& message) const {
    throw ModelError(LinkWhere(link), "invalid URDF: link '" + link + "' " + message);
  }
  [[noreturn]] void FailJoint(const std::string& joint, const std::string& message) const {
    throw ModelError(JointWhere(joint), "invalid URDF: joint '" + joint + "' " + message);
  }
  // urdfdom names the link as "... for Link [NAME]".
  [[noreturn]] void FailUnreadLink(const std::string& reason, const std::vector<std::string>& errors) const {
    constexpr std::string_view kMarker = "for Link [";
    for (const std::string& error : errors) {
      const std::size_t at = error.find(kMarker);
      const std::size_t end = at == std::string::npos ? at : error.find(']', at + kMarker.size());
      if (end != std::string::npos) {
        const std::string link = error.substr(at + kMarker.size(), end - at - kMarker.size());
        FailLink(link, "could not be read (urdfdom: " + reason + ")");
      }
    }
    throw ModelError(source_, "invalid URDF: " + reason);
  }

  void CountElements(const XmlScan& scan) const {
    std::size_t links = 0;
    std::size_t joints = 0;
    for (const XmlElement& e : scan.elements) {
      links += e.tag == "link";
      joints += e.tag == "joint";
    }
    if (links > kMaxElements || joints > kMaxElements) {
      throw ModelError(source_, "invalid URDF: more than " + std::to_string(kMaxElements) + " links or joints");
    }
  }

  // Top-level elements urdfdom does not read (it reads <link>, <joint> and <material>), one
  // note per kind, and elements inside links it does not read.
  void AddSkippedNotes(const XmlScan& scan) {
    std::vector<std::pair<std::string_view, std::pair<int, int>>> kinds;  // tag -> (count, first line)
    for (const XmlElement& e : scan.elements) {
      if (e.tag == "link" || e.tag == "joint" || e.tag == "material") continue;
      auto it = kinds.begin();
      while (it != kinds.end() && it->first != e.tag) ++it;
      if (it == kinds.end()) {
        kinds.push_back({e.tag, {1, e.line}});
      } else {
        ++it->second.first;
      }
    }
    for (const auto& [tag, count_line] : kinds) {
      const auto [count, line] = count_line;
      model_.notes_.push_back(count == 1 ? "skipped top-level <" + std::string(tag) + "> element (line " +
                                               std::to_string(line) + ")"
                                         : "skipped " + std::to_string(count) + " top-level <" + std::string(tag) +
                                               "> elements (first at line " + std::to_string(line) + ")");
    }
    for (const XmlLinkChild& child : scan.skipped_link_children) {
      model_.notes_.push_back("link " + child.link + ": skipped <" + std::string(child.tag) + "> (line " +
                              std::to_string(child.line) + ")");
    }
  }

  Eigen::Isometry3d Pose(const urdf::Pose& pose, const std::string& what, bool is_joint,
                         const std::string& name) const {
    const urdf::Vector3& p = pose.position;
    const urdf::Rotation& r = pose.rotation;
    Eigen::Quaterniond quaternion(r.w, r.x, r.y, r.z);
    const double norm = quaternion.norm();
    if (!AllFinite({p.x, p.y, p.z, r.x, r.y, r.z, r.w}) || !std::isfinite(norm) || norm < 1e-9) {
      if (is_joint) FailJoint(name, what + " is not finite");
      FailLink(name, what + " is not finite");
    }
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond(quaternion.coeffs() / norm).toRotationMatrix();
    X.translation() = Eigen::Vector3d(p.x, p.y, p.z);
    return X;
  }

  void BuildTree(const urdf::ModelInterface& urdf_model) {
    const urdf::LinkConstSharedPtr root = urdf_model.getRoot();
    if (!root) throw ModelError(source_, "invalid URDF: no root link");

    // Pre-order depth-first walk, iterative (fuzzed input may be deep).
    struct Pending {
      const urdf::Link* link;
      const urdf::Joint* joint;  // the joint that leads to it; null for the root
      int parent_link;
    };
    std::vector<Pending> stack{{root.get(), nullptr, -1}};
    std::unordered_map<const urdf::Link*, int> index_of;  // visited links
    while (!stack.empty()) {
      const Pending pending = stack.back();
      stack.pop_back();
      const urdf::Link& urdf_link = *pending.link;
      if (urdf_link.name.empty()) throw ModelError(source_, "invalid URDF: a link has an empty name");
      const int link_index = static_cast<int>(model_.links_.size());
      if (!index_of.emplace(&urdf_link, link_index).second) {
        FailLink(urdf_link.name, "is the child of more than one joint");
      }
      Link link = MakeLink(urdf_link);
      if (pending.joint != nullptr) {
        const int joint_index = static_cast<int>(model_.joints_.size());
        Joint joint = MakeJoint(*pending.joint);
        joint.parent_link = pending.parent_link;
        joint.child_link = link_index;
        if (joint.type != JointType::kFixed) {
          joint.q_index = static_cast<int>(model_.movable_joints_.size());
          model_.movable_joints_.push_back(joint_index);
        }
        link.parent_joint = joint_index;
        model_.links_[pending.parent_link].child_joints.push_back(joint_index);
        model_.joints_.push_back(std::move(joint));
      }
      model_.links_.push_back(std::move(link));

      // Children go on the stack in reverse so that the first child joint is walked first.
      const auto& child_joints = urdf_link.child_joints;
      for (auto it = child_joints.rbegin(); it != child_joints.rend(); ++it) {
        const urdf::Joint* child_joint = it->get();
        if (child_joint == nullptr) continue;
        const auto child = urdf_model.links_.find(child_joint->child_link_name);
        if (child == urdf_model.links_.end() || !child->second) {
          FailJoint(child_joint->name, "has an unknown child link");
        }
        stack.push_back({child->second.get(), child_joint, link_index});
      }
    }
    model_.root_link_ = 0;

    for (const auto& [name, link] : urdf_model.links_) {
      if (link && !index_of.count(link.get())) FailLink(name, "is not connected to the root link");
    }
    if (model_.joints_.size() != urdf_model.joints_.size()) {
      throw ModelError(source_, "invalid URDF: some joints are not part of the tree");
    }
  }

  // Leaders by name, now that every joint has its index. A leader must be a movable joint that
  // mimics nothing itself, so one pass over q (ApplyMimic) sets every follower.
  void ResolveMimics() {
    for (const PendingMimic& pending : pending_mimics_) {
      Joint& joint = model_.joints_[pending.joint];
      const std::string mimics = "mimics '" + pending.leader + "'";
      if (joint.type == JointType::kFixed) FailJoint(joint.name, "is fixed but has a <mimic>");
      if (!AllFinite({pending.multiplier, pending.offset})) {
        FailJoint(joint.name, "<mimic> multiplier and offset must be finite (got " + Num(pending.multiplier) +
                                  ", " + Num(pending.offset) + ")");
      }
      const std::optional<int> leader = model_.FindJoint(pending.leader);
      if (!leader) FailJoint(joint.name, mimics + ", which is not a joint of the robot");
      if (*leader == pending.joint) FailJoint(joint.name, "mimics itself");
      const Joint& leader_joint = model_.joints_[*leader];
      if (leader_joint.q_index < 0) FailJoint(joint.name, mimics + ", which is fixed");
      joint.mimic = Mimic{*leader, leader_joint.q_index, pending.multiplier, pending.offset};
    }
    for (const Joint& joint : model_.joints_) {
      if (!joint.mimic) continue;
      const Joint& leader = model_.joints_[joint.mimic->leader_joint];
      if (leader.mimic) {
        FailJoint(joint.name, "mimics '" + leader.name + "', which itself mimics '" +
                                  model_.joints_[leader.mimic->leader_joint].name +
                                  "'; a leader must move independently");
      }
      model_.has_mimic_joints_ = true;
    }
  }

  // Principal moments positive (positive definite) and each at most the sum of the other two
  // (a real body's), so that Bullet and the dynamics get a body that can exist. Mass 0 (a
  // massless frame) takes no inertia.
  void CheckInertia(const std::string& link, double mass_kg, const Eigen::Matrix3d& I) const {
    const auto values = [&] {
      return "(ixx " + ShortestText(I(0, 0)) + ", iyy " + ShortestText(I(1, 1)) + ", izz " + ShortestText(I(2, 2)) +
             ", ixy " + ShortestText(I(0, 1)) + ", ixz " + ShortestText(I(0, 2)) + ", iyz " + ShortestText(I(1, 2)) +
             " kg·m²)";
    };
    if (mass_kg == 0.0) {
      if (!I.isZero(0.0)) FailLink(link, "has mass 0 but a nonzero inertia " + values());
      return;
    }
    const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
    const auto principal = [&] {
      // Six digits: the eigen solver's last bits are noise (0.029999999999999995 for 0.03).
      return "principal moments " + Significant(moments(0)) + ", " + Significant(moments(1)) + ", " +
             Significant(moments(2)) + " kg·m²";
    };
    if (!(moments(0) > 0.0)) FailLink(link, "inertia is not positive definite: " + principal() + " " + values());
    // Rounding: published values on a thin rod's boundary (0.01 + 0.1 = 0.11) must pass.
    constexpr double kRelativeTolerance = 1e-9;
    if (moments(0) + moments(1) < moments(2) * (1.0 - kRelativeTolerance)) {
      FailLink(link, "inertia breaks the triangle inequality: " + principal() + " (the two smaller must add up to "
                     "at least the largest) " + values());
    }
  }

  // A primitive (box, cylinder, sphere) at `origin`; nullopt for another type. `what` names the
  // element in errors ("collision", "visual").
  std::optional<CollisionShape> MakeShape(const urdf::Geometry& geometry, const urdf::Pose& origin,
                                          const std::string& what, const std::string& link_name) const {
    CollisionShape shape;
    switch (geometry.type) {
      case urdf::Geometry::BOX: {
        const urdf::Vector3& dim = static_cast<const urdf::Box&>(geometry).dim;
        shape.type = ShapeType::kBox;
        shape.box_size_m = Eigen::Vector3d(dim.x, dim.y, dim.z);
        if (!shape.box_size_m.allFinite() || !(shape.box_size_m.minCoeff() > 0.0)) {
          FailLink(link_name, what + " box size must be positive and finite");
        }
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
        shape.type = ShapeType::kCylinder;
        shape.radius_m = cylinder.radius;
        shape.length_m = cylinder.length;
        if (!AllFinite({cylinder.radius, cylinder.length}) || !(cylinder.radius > 0.0) || !(cylinder.length > 0.0)) {
          FailLink(link_name, what + " cylinder radius and length must be positive and finite");
        }
        break;
      }
      case urdf::Geometry::SPHERE: {
        shape.type = ShapeType::kSphere;
        shape.radius_m = static_cast<const urdf::Sphere&>(geometry).radius;
        if (!std::isfinite(shape.radius_m) || !(shape.radius_m > 0.0)) {
          FailLink(link_name, what + " sphere radius must be positive and finite");
        }
        break;
      }
      default:
        return std::nullopt;
    }
    shape.X_LS = Pose(origin, what + " origin", false, link_name);
    return shape;
  }

  // Drake's idiom for a contact point: <sphere radius="0"/>. Nothing to collide or draw here.
  static bool IsPointSphere(const urdf::Geometry& geometry) {
    return geometry.type == urdf::Geometry::SPHERE && static_cast<const urdf::Sphere&>(geometry).radius == 0.0;
  }

  Link MakeLink(const urdf::Link& urdf_link) {
    Link link;
    link.name = urdf_link.name;
    if (urdf_link.inertial) {
      const urdf::Inertial& in = *urdf_link.inertial;
      Inertial inertial;
      if (!std::isfinite(in.mass) || in.mass < 0.0) FailLink(link.name, "mass must be finite and >= 0 (got " + Num(in.mass) + ")");
      inertial.mass_kg = in.mass;
      inertial.X_LCm = Pose(in.origin, "inertial origin", false, link.name);
      if (!AllFinite({in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz})) FailLink(link.name, "inertia is not finite");
      inertial.I_Cm_kgm2 << in.ixx, in.ixy, in.ixz,  //
          in.ixy, in.iyy, in.iyz,                    //
          in.ixz, in.iyz, in.izz;
      CheckInertia(link.name, inertial.mass_kg, inertial.I_Cm_kgm2);
      link.inertial = inertial;
    }
    for (const urdf::CollisionSharedPtr& collision : urdf_link.collision_array) {
      if (!collision || !collision->geometry) {
        model_.notes_.push_back("link " + link.name + ": collision without geometry skipped");
        continue;
      }
      const urdf::Geometry& geometry = *collision->geometry;
      if (geometry.type == urdf::Geometry::MESH) {
        model_.notes_.push_back("link " + link.name + ": mesh collision skipped (" +
                                static_cast<const urdf::Mesh&>(geometry).filename + ")");
        continue;
      }
      if (IsPointSphere(geometry)) {
        model_.notes_.push_back("link " + link.name + ": collision sphere of radius 0 (a contact point) skipped");
        continue;
      }
      std::optional<CollisionShape> shape = MakeShape(geometry, collision->origin, "collision", link.name);
      if (!shape) {
        model_.notes_.push_back("link " + link.name + ": collision of unknown type skipped");
        continue;
      }
      link.collisions.push_back(*shape);
    }
    // Visuals: primitives as they are; a mesh is kept by name only (a drawer shows the link's
    // collision shapes instead, and says so).
    for (const urdf::VisualSharedPtr& visual : urdf_link.visual_array) {
      if (!visual || !visual->geometry) continue;
      const urdf::Geometry& geometry = *visual->geometry;
      if (geometry.type == urdf::Geometry::MESH) {
        link.mesh_visuals.push_back(static_cast<const urdf::Mesh&>(geometry).filename);
        continue;
      }
      if (IsPointSphere(geometry)) {
        model_.notes_.push_back("link " + link.name + ": visual sphere of radius 0 skipped");
        continue;
      }
      std::optional<CollisionShape> shape = MakeShape(geometry, visual->origin, "visual", link.name);
      if (!shape) continue;
      VisualShape drawn;
      drawn.shape = *shape;
      if (visual->material) {
        const urdf::Color& c = visual->material->color;
        const Eigen::Vector4d rgba(c.r, c.g, c.b, c.a);
        // urdfdom leaves a material without <color> at 0 0 0 0: keep the default then.
        if (rgba.allFinite() && rgba.minCoeff() >= 0.0 && rgba.maxCoeff() <= 1.0 && rgba(3) > 0.0) {
          drawn.rgba = rgba;
          drawn.has_color = true;
        }
      }
      link.visuals.push_back(drawn);
    }
    return link;
  }

  Joint MakeJoint(const urdf::Joint& urdf_joint) {
    Joint joint;
    joint.name = urdf_joint.name;
    if (joint.name.empty()) throw ModelError(source_, "invalid URDF: a joint has an empty name");
    switch (urdf_joint.type) {
      case urdf::Joint::FIXED: joint.type = JointType::kFixed; break;
      case urdf::Joint::REVOLUTE: joint.type = JointType::kRevolute; break;
      case urdf::Joint::CONTINUOUS: joint.type = JointType::kContinuous; break;
      case urdf::Joint::PRISMATIC: joint.type = JointType::kPrismatic; break;
      case urdf::Joint::FLOATING:
      case urdf::Joint::PLANAR:
        FailJoint(joint.name, std::string("is ") + (urdf_joint.type == urdf::Joint::FLOATING ? "floating" : "planar") +
                                  "; only fixed, revolute, continuous and prismatic joints are supported");
      default:
        FailJoint(joint.name, "has an unknown type");
    }
    joint.X_PJ = Pose(urdf_joint.parent_to_joint_origin_transform, "origin", true, joint.name);
    if (urdf_joint.mimic) {
      pending_mimics_.push_back({static_cast<int>(model_.joints_.size()), urdf_joint.mimic->joint_name,
                                 urdf_joint.mimic->multiplier, urdf_joint.mimic->offset});
    }
    if (joint.type == JointType::kFixed) return joint;  // no axis, no limits

    const Eigen::Vector3d axis(urdf_joint.axis.x, urdf_joint.axis.y, urdf_joint.axis.z);
    const double norm = axis.norm();
    if (!std::isfinite(norm)) FailJoint(joint.name, "axis is not finite");
    if (norm < 1e-12) FailJoint(joint.name, "has a zero axis");
    joint.axis_J = axis / norm;

    if (urdf_joint.limits) {
      const urdf::JointLimits& limits = *urdf_joint.limits;
      if (std::isnan(limits.velocity) || limits.velocity < 0.0) {
        FailJoint(joint.name, "velocity limit must be >= 0 (got " + Num(limits.velocity) + ")");
      }
      if (std::isnan(limits.effort) || limits.effort < 0.0) {
        FailJoint(joint.name, "effort limit must be >= 0 (got " + Num(limits.effort) + ")");
      }
      joint.limits.velocity = limits.velocity;
      joint.limits.effort = limits.effort;
      if (joint.type != JointType::kContinuous) {
        if (!AllFinite({limits.lower, limits.upper})) FailJoint(joint.name, "position limits must be finite");
        if (limits.lower > limits.upper) {
          FailJoint(joint.name, "lower limit " + Num(limits.lower) + " is above upper limit " + Num(limits.upper));
        }
        joint.limits.lower = limits.lower;
        joint.limits.upper = limits.upper;
      }
    } else if (joint.type != JointType::kContinuous) {
      FailJoint(joint.name, std::string("is ") + JointTypeName(joint.type) + " but has no <limit>");
    }
    return joint;
  }

  std::string_view xml_;
  const std::string& source_;
  std::unordered_map<std::string, int> link_lines_;
  std::unordered_map<std::string, int> joint_lines_;
  struct PendingMimic {
    int joint;  // index into joints_
    std::string leader;
    double multiplier;
    double offset;
  };
  std::vector<PendingMimic> pending_mimics_;
  RobotModel model_;
};

RobotModel RobotModel::FromUrdfString(std::string_view urdf_xml, const std::string& source_name) {
  try {
    return RobotModelBuilder(urdf_xml, source_name).Build();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {  // bad_alloc and the like
    throw ModelError(source_name, std::string("invalid URDF: ") + e.what());
  }
}

RobotModel RobotModel::FromUrdfFile(const std::filesystem::path& urdf_path) {
  std::string text;
  try {
    text = ReadFileText(urdf_path, kMaxSceneFileBytes, "URDF file");
  } catch (const InputError& e) {
    throw ModelError(e.where(), e.message());
  }
  return FromUrdfString(text, urdf_path.string());
}

std::vector<std::string> RobotModel::position_names() const {
  std::vector<std::string> names;
  names.reserve(movable_joints_.size());
  for (int j : movable_joints_) names.push_back(joints_[j].name);
  return names;
}

std::optional<int> RobotModel::FindLink(std::string_view name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<int> RobotModel::FindJoint(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

namespace {

template <typename Items>
std::string NameList(const Items& items) {
  constexpr std::size_t kMaxNames = 40;
  std::string list;
  for (std::size_t i = 0; i < items.size() && i < kMaxNames; ++i) list += (i == 0 ? "" : ", ") + items[i].name;
  if (items.size() > kMaxNames) list += ", ...";
  return list.empty() ? "none" : list;
}

}  // namespace

int RobotModel::GetLinkIndex(std::string_view name) const {
  if (const auto index = FindLink(name)) return *index;
  throw InputError("unknown link " + QuotedWord(name) + " (links: " + NameList(links_) + ")");
}

int RobotModel::GetJointIndex(std::string_view name) const {
  if (const auto index = FindJoint(name)) return *index;
  throw InputError("unknown joint " + QuotedWord(name) + " (joints: " + NameList(joints_) + ")");
}

namespace {

template <typename Get>
Eigen::VectorXd PerPosition(const std::vector<Joint>& joints, const std::vector<int>& movable, Get get) {
  Eigen::VectorXd values(static_cast<Eigen::Index>(movable.size()));
  for (std::size_t i = 0; i < movable.size(); ++i) values(static_cast<Eigen::Index>(i)) = get(joints[movable[i]].limits);
  return values;
}

}  // namespace

Eigen::VectorXd RobotModel::lower_limits() const {
  return PerPosition(joints_, movable_joints_, [](const JointLimits& l) { return l.lower; });
}
Eigen::VectorXd RobotModel::upper_limits() const {
  return PerPosition(joints_, movable_joints_, [](const JointLimits& l) { return l.upper; });
}
Eigen::VectorXd RobotModel::velocity_limits() const {
  return PerPosition(joints_, movable_joints_, [](const JointLimits& l) { return l.velocity; });
}
Eigen::VectorXd RobotModel::effort_limits() const {
  return PerPosition(joints_, movable_joints_, [](const JointLimits& l) { return l.effort; });
}
Eigen::VectorXd RobotModel::acceleration_limits() const {
  return PerPosition(joints_, movable_joints_, [](const JointLimits& l) { return l.acceleration; });
}
Eigen::VectorXd RobotModel::nominal_positions() const {
  return PerPosition(joints_, movable_joints_, [](const JointLimits& l) {
    return std::isfinite(l.lower) && std::isfinite(l.upper) ? 0.5 * (l.lower + l.upper) : 0.0;
  });
}

void RobotModel::ApplyMimic(Eigen::VectorXd& q) const {
  if (!has_mimic_joints_) return;
  for (const int j : movable_joints_) {
    if (joints_[j].mimic) q(joints_[j].q_index) = JointPosition(joints_[j], q);
  }
}

void RobotModel::ApplyMimicToRates(Eigen::VectorXd& qd) const {
  if (!has_mimic_joints_) return;
  for (const int j : movable_joints_) {
    if (joints_[j].mimic) qd(joints_[j].q_index) = JointRate(joints_[j], qd);
  }
}

void RobotModel::SetAccelerationLimit(std::string_view joint_name, double acceleration_limit) {
  Joint& joint = joints_[GetJointIndex(joint_name)];
  if (joint.q_index < 0) throw InputError("joint " + joint.name + " is fixed; it has no acceleration limit");
  if (!(acceleration_limit > 0.0)) {
    throw InputError("acceleration limit of joint " + joint.name + " must be > 0 (got " + Num(acceleration_limit) + ")");
  }
  joint.limits.acceleration = acceleration_limit;
}

}  // namespace ringtoss
