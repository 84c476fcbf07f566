#include "mjcf_scene.h"

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>

#include "core/errors.h"
#include "core/physics/ring_shape.h"

namespace ringtoss::bench {
namespace {

constexpr double kTouchDistance_m = 1e-4;  // as PhysicsWorld::Touches

std::string Num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string Vec(const Eigen::Vector3d& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }

// MuJoCo quaternions are w x y z.
std::string Quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " + Num(q.z());
}

std::string PoseAttributes(const Eigen::Isometry3d& X) {
  return "pos=\"" + Vec(X.translation()) + "\" quat=\"" + Quat(X.rotation()) + "\"";
}

std::string Friction(double mu) { return "friction=\"" + Num(mu) + " 0 0\""; }

void EmitGeoms(const Link& link, const std::string& indent, std::ostringstream& out) {
  int i = 0;
  for (const CollisionShape& shape : link.collisions) {
    out << indent << "<geom name=\"" << link.name << "_collision_" << i++ << "\" class=\"robot\" "
        << PoseAttributes(shape.X_LS) << " ";
    switch (shape.type) {
      case ShapeType::kBox: out << "type=\"box\" size=\"" << Vec(shape.box_size_m / 2) << "\""; break;
      case ShapeType::kCylinder:
        out << "type=\"cylinder\" size=\"" << Num(shape.radius_m) << " " << Num(shape.length_m / 2) << "\"";
        break;
      case ShapeType::kSphere: out << "type=\"sphere\" size=\"" << Num(shape.radius_m) << "\""; break;
      case ShapeType::kCapsule:
        out << "type=\"capsule\" size=\"" << Num(shape.radius_m) << " " << Num(shape.length_m / 2) << "\"";
        break;
    }
    out << "/>\n";
  }
}

void EmitInertial(const Link& link, const std::string& indent, std::ostringstream& out) {
  if (!link.inertial || link.inertial->mass_kg <= 0) return;
  const Inertial& in = *link.inertial;
  // MuJoCo takes fullinertia without an orientation: the inertia about Cm in the link's axes.
  const Eigen::Matrix3d R = in.X_LCm.rotation();
  const Eigen::Matrix3d I = R * in.I_Cm_kgm2 * R.transpose();
  out << indent << "<inertial pos=\"" << Vec(in.X_LCm.translation()) << "\" mass=\"" << Num(in.mass_kg)
      << "\" fullinertia=\"" << Num(I(0, 0)) << " " << Num(I(1, 1)) << " " << Num(I(2, 2)) << " " << Num(I(0, 1)) << " "
      << Num(I(0, 2)) << " " << Num(I(1, 2)) << "\"/>\n";
}

// The link's body (at X_PB in its parent body), with its joint, inertial, geoms and children.
void EmitBody(const RobotModel& robot, int l, const Eigen::Isometry3d& X_PB, const std::string& indent,
              std::ostringstream& out) {
  const Link& link = robot.links()[l];
  out << indent << "<body name=\"" << link.name << "\" " << PoseAttributes(X_PB) << ">\n";
  const std::string inner = indent + "  ";
  if (link.parent_joint >= 0) {
    const Joint& joint = robot.joints()[link.parent_joint];
    if (joint.type != JointType::kFixed) {
      out << inner << "<joint name=\"" << joint.name << "\" type=\""
          << (joint.type == JointType::kPrismatic ? "slide" : "hinge") << "\" axis=\"" << Vec(joint.axis_J) << "\"";
      if (joint.type != JointType::kContinuous) {
        out << " limited=\"true\" range=\"" << Num(joint.limits.lower) << " " << Num(joint.limits.upper) << "\"";
      }
      out << "/>\n";
    }
  }
  EmitInertial(link, inner, out);
  EmitGeoms(link, inner, out);
  for (const int j : link.child_joints) {
    const Joint& joint = robot.joints()[j];
    EmitBody(robot, joint.child_link, joint.X_PJ, inner, out);
  }
  out << indent << "</body>\n";
}

}  // namespace

std::string BuildMjcf(const Scene& scene, const RobotModel& robot, int ring_segments) {
  if (scene.ring.profile != RingProfile::kRound) {
    throw InputError("the MuJoCo scene supports the round ring only (flat and dented are convex hulls)");
  }
  const double h = scene.simulation.time_step_s;
  std::ostringstream out;
  out << "<mujoco model=\"ringtoss_" << robot.name() << "\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      << "  <option timestep=\"" << Num(h) << "\" gravity=\"" << Vec(scene.gravity_W)
      << "\" integrator=\"Euler\" cone=\"elliptic\" impratio=\"10\"/>\n"
      << "  <size njmax=\"2000\" nconmax=\"500\"/>\n"
      << "  <default>\n"
      // solref (2h, 1): see the header. The robot collides with the rest but not with itself.
      << "    <geom solref=\"" << Num(2 * h) << " 1\" solimp=\"0.95 0.99 0.001\" contype=\"1\" conaffinity=\"3\" "
      << "condim=\"3\"/>\n"
      << "    <equality solref=\"" << Num(2 * h) << " 1\"/>\n"
      << "    <default class=\"robot\">\n"
      << "      <geom contype=\"2\" conaffinity=\"1\" " << Friction(1.0) << "/>\n"
      << "    </default>\n"
      << "  </default>\n"
      << "  <worldbody>\n";
  if (scene.ground.enabled) {
    out << "    <geom name=\"floor\" type=\"plane\" size=\"20 20 0.1\" pos=\"0 0 " << Num(scene.ground.height_m)
        << "\" " << Friction(scene.ground.friction) << "/>\n";
  }
  out << "    <geom name=\"platform\" type=\"box\" " << PoseAttributes(scene.platform.X_WBox) << " size=\""
      << Vec(scene.platform.size_m / 2) << "\" " << Friction(scene.platform.friction) << "/>\n";
  out << "    <geom name=\"peg\" type=\"cylinder\" " << PoseAttributes(scene.peg.X_WCylinder) << " size=\""
      << Num(scene.peg.radius_m) << " " << Num(scene.peg.length_m / 2) << "\" " << Friction(scene.peg.friction)
      << "/>\n";

  EmitBody(robot, robot.root_link(), scene.robot.X_WBase, "    ", out);

  // The ring: the capsules of our Bullet shape, as segments (fromto) in the ring frame.
  RingShapeOptions options;
  options.segments = ring_segments;
  const RingCollisionShape shape = BuildRingCollisionShape(scene.ring, options);
  const RingMassProperties mass = ComputeRingMassProperties(scene.ring, options);
  out << "    <body name=\"ring\" " << PoseAttributes(scene.ring.X_WRing) << ">\n"
      << "      <freejoint name=\"ring_free\"/>\n"
      << "      <inertial pos=\"" << Vec(mass.p_RCm_m) << "\" mass=\"" << Num(mass.mass_kg) << "\" diaginertia=\""
      << Vec(mass.I_principal_kgm2) << "\"/>\n";
  for (int i = 0; i < shape.compound->getNumChildShapes(); ++i) {
    const auto* capsule = dynamic_cast<const btCapsuleShape*>(shape.compound->getChildShape(i));
    if (!capsule) throw InputError("ring piece " + std::to_string(i) + " is not a capsule");
    const btTransform& X_RPiece = shape.compound->getChildTransform(i);
    btVector3 half(0, 0, 0);
    half[capsule->getUpAxis()] = capsule->getHalfHeight();
    const btVector3 a = X_RPiece * half;
    const btVector3 b = X_RPiece * (-half);
    out << "      <geom name=\"ring_" << i << "\" type=\"capsule\" size=\"" << Num(capsule->getRadius())
        << "\" fromto=\"" << Num(a.x()) << " " << Num(a.y()) << " " << Num(a.z()) << " " << Num(b.x()) << " "
        << Num(b.y()) << " " << Num(b.z()) << "\" " << Friction(scene.ring.friction) << "/>\n";
  }
  out << "    </body>\n"
      << "  </worldbody>\n";

  // The fingers: the two prismatic joints, kept equal (each q is that finger's distance from the centre).
  std::vector<std::string> fingers;
  for (const int j : robot.movable_joints()) {
    if (robot.joints()[j].type == JointType::kPrismatic) fingers.push_back(robot.joints()[j].name);
  }
  if (fingers.size() == 2) {
    out << "  <equality>\n"
        << "    <joint name=\"finger_symmetry\" joint1=\"" << fingers[0] << "\" joint2=\"" << fingers[1]
        << "\" polycoef=\"0 1 0 0 0\"/>\n"
        << "  </equality>\n";
  }
  out << "</mujoco>\n";
  return out.str();
}

MujocoWorld::MujocoWorld(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q,
                         const PhysicsSettings& settings, double closed_gap_m)
    : scene_(scene), robot_(robot), settings_(settings), closed_gap_m_(closed_gap_m) {
  xml_ = BuildMjcf(scene_, robot, settings.ring_segments);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kFile = "ringtoss_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kFile, static_cast<int>(xml_.size())) != 0) {
    throw InputError("MuJoCo: cannot make the in-memory scene file");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), kFile)], xml_.data(), xml_.size());
  char error[1000] = "";
  model_ = mj_loadXML(kFile, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!model_) throw InputError(std::string("MuJoCo rejected the generated MJCF: ") + error);
  data_ = mj_makeData(model_);

  const int n = robot.num_positions();
  for (int k = 0; k < n; ++k) {
    const Joint& joint = robot.joints()[robot.movable_joints()[k]];
    const int id = mj_name2id(model_, mjOBJ_JOINT, joint.name.c_str());
    if (id < 0) throw InputError("MuJoCo model lacks joint " + joint.name);
    qpos_adr_.push_back(model_->jnt_qposadr[id]);
    dof_adr_.push_back(model_->jnt_dofadr[id]);
    const bool finger = joint.type == JointType::kPrismatic;
    arm_joint_.push_back(!finger);
    if (finger) (finger_left_ < 0 ? finger_left_ : finger_right_) = k;
  }
  if (finger_left_ >= 0) {
    max_width_m_ =
        closed_gap_m_ + 2 * std::min(robot.upper_limits()(finger_left_), robot.upper_limits()(finger_right_));
  }
  ring_body_ = mj_name2id(model_, mjOBJ_BODY, "ring");
  const int ring_joint = mj_name2id(model_, mjOBJ_JOINT, "ring_free");
  ring_qpos_ = model_->jnt_qposadr[ring_joint];
  ring_dof_ = model_->jnt_dofadr[ring_joint];
  peg_geom_ = mj_name2id(model_, mjOBJ_GEOM, "peg");
  platform_geom_ = mj_name2id(model_, mjOBJ_GEOM, "platform");
  floor_geom_ = mj_name2id(model_, mjOBJ_GEOM, "floor");
  qdd_cmd_ = Eigen::VectorXd::Zero(model_->nv);
  m_qdd_ = Eigen::VectorXd::Zero(model_->nv);
  Reset(q);
}

MujocoWorld::~MujocoWorld() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

void MujocoWorld::Reset(const Eigen::VectorXd& q) {
  mj_resetData(model_, data_);
  for (int k = 0; k < q.size(); ++k) data_->qpos[qpos_adr_[k]] = q(k);
  BodyState ring;
  ring.X_WB = scene_.ring.X_WRing;
  SetRingState(ring);
  hold_q_ = q;
  trajectory_.reset();
  if (finger_left_ >= 0) {
    finger_reference_q_ = 0.5 * (q(finger_left_) + q(finger_right_));
    gripper_command_width_m_ = gripper_width_m();
  }
  gripper_force_N_ = 0.0;
  mj_forward(model_, data_);
}

Eigen::VectorXd MujocoWorld::q() const {
  Eigen::VectorXd out(static_cast<Eigen::Index>(qpos_adr_.size()));
  for (std::size_t k = 0; k < qpos_adr_.size(); ++k) out(static_cast<Eigen::Index>(k)) = data_->qpos[qpos_adr_[k]];
  return out;
}

Eigen::VectorXd MujocoWorld::qd() const {
  Eigen::VectorXd out(static_cast<Eigen::Index>(dof_adr_.size()));
  for (std::size_t k = 0; k < dof_adr_.size(); ++k) out(static_cast<Eigen::Index>(k)) = data_->qvel[dof_adr_[k]];
  return out;
}

Eigen::VectorXd MujocoWorld::arm_reference_q() const {
  Eigen::VectorXd q_ref = hold_q_;
  if (trajectory_) {
    const JointSample sample = trajectory_->Sample(data_->time - trajectory_start_s_);
    const auto& indices = trajectory_->q_indices();
    for (std::size_t j = 0; j < indices.size(); ++j) q_ref(indices[j]) = sample.q(static_cast<Eigen::Index>(j));
  }
  return q_ref;
}

void MujocoWorld::FollowTrajectory(JointTrajectory trajectory) {
  trajectory_start_s_ = data_->time - trajectory.start_time_s();
  trajectory_column_.assign(qpos_adr_.size(), -1);
  for (std::size_t j = 0; j < trajectory.q_indices().size(); ++j) {
    trajectory_column_[trajectory.q_indices()[j]] = static_cast<int>(j);
  }
  trajectory_ = std::move(trajectory);
}

Eigen::Isometry3d MujocoWorld::LinkPose(const std::string& link) const {
  const int id = mj_name2id(model_, mjOBJ_BODY, link.c_str());
  if (id < 0) throw InputError("MuJoCo model lacks body " + link);
  mj_kinematics(model_, data_);  // after mj_step the stored poses are those before the integration
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const mjtNum* p = data_->xpos + 3 * id;
  const mjtNum* w = data_->xquat + 4 * id;
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  X.linear() = Eigen::Quaterniond(w[0], w[1], w[2], w[3]).normalized().toRotationMatrix();
  return X;
}

MujocoWorld::RobotDynamics MujocoWorld::ComputeRobotDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const int n = static_cast<int>(qpos_adr_.size());
  for (int k = 0; k < n; ++k) {
    data_->qpos[qpos_adr_[k]] = q(k);
    data_->qvel[dof_adr_[k]] = qd(k);
  }
  mj_forward(model_, data_);
  std::vector<mjtNum> full(static_cast<std::size_t>(model_->nv) * model_->nv);
  mj_fullM(model_, full.data(), data_->qM);
  RobotDynamics out;
  out.M.resize(n, n);
  out.bias.resize(n);
  for (int i = 0; i < n; ++i) {
    out.bias(i) = data_->qfrc_bias[dof_adr_[i]];
    for (int j = 0; j < n; ++j) out.M(i, j) = full[static_cast<std::size_t>(dof_adr_[i]) * model_->nv + dof_adr_[j]];
  }
  return out;
}

double MujocoWorld::gripper_width_m() const {
  if (finger_left_ < 0) return 0.0;
  return closed_gap_m_ + data_->qpos[qpos_adr_[finger_left_]] + data_->qpos[qpos_adr_[finger_right_]];
}

BodyState MujocoWorld::ring_state() const {
  const mjtNum* p = data_->qpos + ring_qpos_;
  const mjtNum* v = data_->qvel + ring_dof_;
  BodyState state;
  state.X_WB.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  state.X_WB.linear() = Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized().toRotationMatrix();
  state.v_WB = Eigen::Vector3d(v[0], v[1], v[2]);                           // of the body origin, in W
  state.w_WB = state.X_WB.linear() * Eigen::Vector3d(v[3], v[4], v[5]);  // MuJoCo: in the body frame
  return state;
}

void MujocoWorld::SetRingState(const BodyState& state) {
  mjtNum* p = data_->qpos + ring_qpos_;
  mjtNum* v = data_->qvel + ring_dof_;
  const Eigen::Quaterniond quat(state.X_WB.rotation());
  const Eigen::Vector3d t = state.X_WB.translation();
  const Eigen::Vector3d w_R = state.X_WB.rotation().transpose() * state.w_WB;
  const double values_p[7] = {t.x(), t.y(), t.z(), quat.w(), quat.x(), quat.y(), quat.z()};
  const double values_v[6] = {state.v_WB.x(), state.v_WB.y(), state.v_WB.z(), w_R.x(), w_R.y(), w_R.z()};
  std::copy(values_p, values_p + 7, p);
  std::copy(values_v, values_v + 6, v);
  for (int i = 0; i < 6; ++i) data_->qacc_warmstart[ring_dof_ + i] = 0.0;
}

std::optional<SceneBody> MujocoWorld::BodyOfGeom(int geom) const {
  if (model_->geom_bodyid[geom] == ring_body_) return SceneBody::kRing;
  if (geom == peg_geom_) return SceneBody::kPeg;
  if (geom == platform_geom_) return SceneBody::kPlatform;
  if (geom == floor_geom_) return SceneBody::kGround;
  if (model_->geom_bodyid[geom] != 0) return SceneBody::kRobot;
  return std::nullopt;
}

int MujocoWorld::ring_contacts() const {
  int count = 0;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if (c.dist <= kTouchDistance_m &&
        (BodyOfGeom(c.geom1) == SceneBody::kRing || BodyOfGeom(c.geom2) == SceneBody::kRing)) {
      ++count;
    }
  }
  return count;
}

std::string MujocoWorld::Warnings() const {
  static const char* const kNames[] = {"inertia",        "contact overflow", "constraint overflow",
                                       "vgeom overflow", "bad qpos",         "bad qvel",
                                       "bad qacc",       "bad ctrl"};
  static_assert(sizeof kNames / sizeof kNames[0] == mjNWARNING);
  std::string out;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (data_->warning[i].number == 0) continue;
    out += (out.empty() ? "" : ", ") + std::string(kNames[i]) + " x" + std::to_string(data_->warning[i].number);
  }
  return out;
}

bool MujocoWorld::RingTouches(SceneBody body) const {
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if (c.dist > kTouchDistance_m) continue;
    const auto a = BodyOfGeom(c.geom1);
    const auto b = BodyOfGeom(c.geom2);
    if ((a == SceneBody::kRing && b == body) || (b == SceneBody::kRing && a == body)) return true;
  }
  return false;
}

void MujocoWorld::Step(int steps) {
  const int n = static_cast<int>(qpos_adr_.size());
  const double h = scene_.simulation.time_step_s;
  const double kp = settings_.control_frequency_rad_s * settings_.control_frequency_rad_s;
  const double kd = 2.0 * settings_.control_damping_ratio * settings_.control_frequency_rad_s;
  const double force_limit_N = scene_.robot.gripper_force_limit_N;
  for (int i = 0; i < steps; ++i) {
    mj_step1(model_, data_);  // positions, velocities, M and the bias forces c(q, q̇) of this state

    // The reference at the start of this step (PhysicsWorld::Step's order and holds).
    double t_traj = 0.0;
    std::optional<JointSample> sample;
    if (trajectory_) {
      t_traj = data_->time - trajectory_start_s_;
      sample = trajectory_->Sample(t_traj);
      if (finger_left_ >= 0 && trajectory_->has_gripper_commands()) {
        const double width_m = trajectory_->GripperWidthAt_m(t_traj);
        if (std::isfinite(width_m)) gripper_command_width_m_ = std::clamp(width_m, closed_gap_m_, max_width_m_);
      }
    }
    qdd_cmd_.setZero();
    for (int k = 0; k < n; ++k) {
      if (!arm_joint_[k]) continue;
      double q_ref = hold_q_(k), qd_ref = 0.0, qdd_ref = 0.0;
      if (sample && trajectory_column_[k] >= 0) {
        const Eigen::Index j = trajectory_column_[k];
        q_ref = sample->q(j);
        qd_ref = sample->qd(j);
        qdd_ref = sample->qdd(j);
      }
      const int dof = dof_adr_[k];
      qdd_cmd_(dof) = qdd_ref + kp * (q_ref - data_->qpos[qpos_adr_[k]]) + kd * (qd_ref - data_->qvel[dof]);
    }
    if (trajectory_ && t_traj >= trajectory_->end_time_s()) {
      hold_q_ = arm_reference_q();
      trajectory_.reset();
    }
    mj_mulM(model_, data_, m_qdd_.data(), qdd_cmd_.data());
    for (int k = 0; k < n; ++k) {
      const int dof = dof_adr_[k];
      double tau = m_qdd_(dof) + data_->qfrc_bias[dof];
      if (arm_joint_[k]) {
        const double effort = robot_.joints()[robot_.movable_joints()[k]].limits.effort;
        tau = std::clamp(tau, -effort, effort);
      }
      data_->qfrc_applied[dof] = tau;
    }
    if (finger_left_ >= 0) {
      const double q_cmd = 0.5 * (gripper_command_width_m_ - closed_gap_m_);
      const double max_move = scene_.simulation.gripper_speed_mps * h;
      finger_reference_q_ += std::clamp(q_cmd - finger_reference_q_, -max_move, max_move);
      double closing_N = 0.0;
      for (const int k : {finger_left_, finger_right_}) {
        const int dof = dof_adr_[k];
        const double force = data_->qfrc_applied[dof] +
                             kFingerStiffness_N_per_m * (finger_reference_q_ - data_->qpos[qpos_adr_[k]]) -
                             kFingerDamping_Ns_per_m * data_->qvel[dof];
        data_->qfrc_applied[dof] = std::clamp(force, -force_limit_N, force_limit_N);
        closing_N -= 0.5 * data_->qfrc_applied[dof];
      }
      gripper_force_N_ = closing_N;
    }
    mj_step2(model_, data_);
  }
}

}  // namespace ringtoss::bench
