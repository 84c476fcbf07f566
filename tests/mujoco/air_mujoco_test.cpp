// The air model against MuJoCo 2.2.2's ellipsoid fluid model (a second implementation of the same
// published equations): the ring as 16 capsule geoms with fluidshape="ellipsoid" and the same five
// coefficients, density and viscosity, a free flight from the same launch, both at the same step
// with semi-implicit Euler. MuJoCo has no buoyancy: the test applies ρVg to its body itself.
//
// What may differ, and so the tolerances: the translation integrates identically (v first, then
// p with the new v), so a ring whose rotation both integrators reproduce exactly (spinning about
// its axis and moving along it: nothing tilts it) must agree to round-off (MuJoCo's added-mass
// quadrature, 15 Gauss–Kronrod points with 8-digit weights, is 1e-7 relative): 1e-9 m after
// 0.6 s. Once the ring tilts or tumbles the rotations differ: MuJoCo integrates the gyroscopic
// term explicitly (an O(h) error in ω), our world turns it as a free rigid body
// (core/math/free_rotation.h), and the orientation gap changes the forces a little: 0.1 mm for an
// oblique spinning throw, 1 mm for a tumbling one, after 0.6 s, against centimetres of the air's
// own effect (checked too, so the comparison is not of two vacuum flights).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>

#include "core/flight/air_flight.h"
#include "core/math/pose.h"
#include "core/physics/air_wrench.h"

#ifdef RINGTOSS_WITH_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace ringtoss {
namespace {

using Eigen::Vector3d;
const Vector3d kGravity(0.0, 0.0, -9.81);
constexpr double kStep = 0.001;

#ifdef RINGTOSS_WITH_MUJOCO

// The ring in MJCF: body frame at the centre of mass, one capsule per piece. Our piece frame has
// the capsule along y; MuJoCo's capsule is along its geom z, so each geom turns −90° about x.
std::string RingMjcf(const AirSettings& air, const AirBody& body) {
  std::ostringstream xml;
  xml.precision(17);
  const EllipsoidFluidCoefficients& c = air.coefficients;
  xml << "<mujoco><option timestep=\"" << kStep << "\" gravity=\"0 0 -9.81\" density=\"" << air.density_kg_m3
      << "\" viscosity=\"" << air.viscosity_Pa_s << "\" integrator=\"Euler\"/>"
      << "<worldbody><body name=\"ring\"><freejoint/>"
      << "<inertial pos=\"0 0 0\" mass=\"" << body.mass_kg << "\" diaginertia=\"" << body.I_B_kgm2.x() << " "
      << body.I_B_kgm2.y() << " " << body.I_B_kgm2.z() << "\"/>";
  for (const AirPiece& piece : body.pieces) {
    const Eigen::Matrix3d R = piece.X_BP.linear() * Eigen::AngleAxisd(-std::numbers::pi / 2, Vector3d::UnitX());
    const Eigen::Quaterniond q(R);
    const Vector3d p = piece.X_BP.translation();
    const double r = piece.semi_axes_m.x();
    const double half = piece.semi_axes_m.y() - r;
    xml << "<geom type=\"capsule\" size=\"" << r << " " << half << "\" pos=\"" << p.x() << " " << p.y() << " "
        << p.z() << "\" quat=\"" << q.w() << " " << q.x() << " " << q.y() << " " << q.z()
        << "\" contype=\"0\" conaffinity=\"0\" fluidshape=\"ellipsoid\" fluidcoef=\"" << c.blunt_drag << " "
        << c.slender_drag << " " << c.angular_drag << " " << c.kutta_lift << " " << c.magnus_lift << "\"/>";
  }
  xml << "</body></worldbody></mujoco>";
  return xml.str();
}

struct MujocoFlight {
  explicit MujocoFlight(const std::string& xml) {
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    constexpr const char* kFile = "ring.xml";
    mj_makeEmptyFileVFS(&vfs, kFile, static_cast<int>(xml.size()));
    std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, kFile)], xml.data(), xml.size());
    char error[1000] = "";
    model = mj_loadXML(kFile, &vfs, error, sizeof error);
    mj_deleteVFS(&vfs);
    if (!model) throw std::runtime_error(std::string("MuJoCo: ") + error);
    data = mj_makeData(model);
  }
  ~MujocoFlight() {
    mj_deleteData(data);
    mj_deleteModel(model);
  }
  void Start(const FreeBodyState& s) {
    const Eigen::Quaterniond q(s.X_WB.linear());
    const Vector3d p = s.X_WB.translation();
    const Vector3d w_B = s.X_WB.linear().transpose() * s.w_WB;  // a free joint's ω is in the body frame
    const double qpos[7] = {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
    const double qvel[6] = {s.v_WB.x(), s.v_WB.y(), s.v_WB.z(), w_B.x(), w_B.y(), w_B.z()};
    std::memcpy(data->qpos, qpos, sizeof qpos);
    std::memcpy(data->qvel, qvel, sizeof qvel);
    mj_forward(model, data);
  }
  void Step(const Vector3d& buoyancy_W) {
    for (int i = 0; i < 3; ++i) data->xfrc_applied[6 + i] = buoyancy_W(i);  // body 1, at its centre of mass
    mj_step(model, data);
  }
  Vector3d Position() const { return Vector3d(data->qpos[0], data->qpos[1], data->qpos[2]); }
  mjModel* model = nullptr;
  mjData* data = nullptr;
};

struct Gap {
  double worst_m = 0.0;
  double air_effect_m = 0.0;
};

Gap CompareFlights(const FreeBodyState& start, int steps) {
  AirSettings air;
  air.enabled = true;
  RingSpec spec;
  spec.mass_kg = 0.05;
  const AirBody ring = RingAirBody(spec, RingShapeOptions{});
  MujocoFlight mujoco(RingMjcf(air, ring));
  mujoco.Start(start);
  const Vector3d buoyancy_W = -air.density_kg_m3 * ring.volume_m3 * kGravity;
  FreeBodyState ours = start;
  Gap gap;
  for (int k = 1; k <= steps; ++k) {
    ours = StepAirFlight(air, ring, ours, kGravity, kStep);
    mujoco.Step(buoyancy_W);
    gap.worst_m = std::max(gap.worst_m, (ours.X_WB.translation() - mujoco.Position()).norm());
  }
  const Vector3d vacuum = DiscreteFlightPosition(start.X_WB.translation(), start.v_WB, kGravity, kStep, steps);
  gap.air_effect_m = (ours.X_WB.translation() - vacuum).norm();
  return gap;
}

// Thrown straight up along its axis, spinning about it: nothing tilts the ring, and both
// integrators are exact for its rotation.
TEST(AirAgainstMujoco, RingAlongItsAxisAgreesToRoundOff) {
  FreeBodyState start;
  start.X_WB = MakePose(Vector3d(0.0, 0.0, 1.0), Vector3d(0.0, 0.0, 0.3));
  start.v_WB = Vector3d(0.0, 0.0, 4.0);
  start.w_WB = Vector3d(0.0, 0.0, 12.0);
  const Gap gap = CompareFlights(start, 600);
  std::printf("along the axis: %.3g m apart, air effect %.3g m\n", gap.worst_m, gap.air_effect_m);
  EXPECT_LT(gap.worst_m, 1e-9);
  EXPECT_GT(gap.air_effect_m, 0.02);
}

// A level spinning ring thrown obliquely: the Kutta and added-mass moments tilt it, so its ω
// leaves the axis and the two rotation integrators part (measured 2.5e-5 m).
TEST(AirAgainstMujoco, ObliqueSpinningRingAgreesTo0point1Millimetre) {
  FreeBodyState start;
  start.X_WB = MakePose(Vector3d(0.0, 0.0, 1.0), Vector3d(0.0, 0.0, 0.3));
  start.v_WB = Vector3d(3.0, 1.0, 1.0);
  start.w_WB = Vector3d(0.0, 0.0, 12.0);
  const Gap gap = CompareFlights(start, 600);
  std::printf("oblique, spinning: %.3g m apart, air effect %.3g m\n", gap.worst_m, gap.air_effect_m);
  EXPECT_LT(gap.worst_m, 1e-4);
  EXPECT_GT(gap.air_effect_m, 0.02);
}

TEST(AirAgainstMujoco, TiltedTumblingRingAgreesToAMillimetre) {
  FreeBodyState start;
  start.X_WB = MakePose(Vector3d(0.0, 0.0, 1.0), Vector3d(0.5, -0.3, 0.2));
  start.v_WB = Vector3d(2.5, -1.0, 2.0);
  start.w_WB = Vector3d(3.0, -2.0, 10.0);
  const Gap gap = CompareFlights(start, 600);
  std::printf("tumbling: %.3g m apart, air effect %.3g m\n", gap.worst_m, gap.air_effect_m);
  EXPECT_LT(gap.worst_m, 1e-3);
  EXPECT_GT(gap.air_effect_m, 0.02);
}

#else

TEST(AirAgainstMujoco, Skipped) { GTEST_SKIP() << "MuJoCo (libmujoco-dev) was not found at configure time"; }

#endif

}  // namespace
}  // namespace ringtoss
