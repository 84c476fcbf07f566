// `contacts` says when friction is beyond the Coulomb cone: the arm pressed onto the platform
// (solved by the direct solver, whose friction is a two-direction box) reaches |F_t| > mu N in
// some steps; the last line must appear in exactly those steps, and never under Gauss-Seidel.

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "shell/command_table.h"
#include "shell/script_runner.h"
#include "shell/session.h"

namespace ringtoss {
namespace {

bool AnyBeyondTheCone(const PhysicsWorld& world) {
  for (const ContactReport& c : world.Contacts(SceneBody::kRobot)) {
    if (c.friction_force_W.norm() > c.friction_coefficient * c.normal_force_N * (1.0 + 1e-6) + 1e-9) return true;
  }
  return false;
}

// Steps the arm pressed from joint 2 at `joint_2_deg` `steps` times; returns how many steps had
// friction beyond the cone, checking that `contacts robot` said so in exactly those.
int PressTheArm(bool direct_solver, int steps, double joint_2_deg = 27.0) {
  const shell::CommandTable table = shell::BuildCommandTable();
  std::ostringstream out;
  shell::Session session(table, out);
  shell::ExecuteLine(session, "load " RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml");
  if (!direct_solver) shell::ExecuteLine(session, "set solver direct off");
  shell::ExecuteLine(session, "set ring pose 1 0 0.03");  // out of the way
  // Link 7 down onto the platform.
  std::ostringstream set_joint;
  set_joint.precision(17);
  set_joint << "set joint iiwa_joint_2 " << joint_2_deg << " deg";
  shell::ExecuteLine(session, set_joint.str());
  int beyond = 0;
  for (int i = 0; i < steps; ++i) {
    shell::ExecuteLine(session, "step");
    out.str("");
    shell::ExecuteLine(session, "contacts robot");
    const bool said = out.str().find("friction beyond the cone:") != std::string::npos;
    const bool is = AnyBeyondTheCone(session.RequireWorld());
    EXPECT_EQ(said, is) << "step " << i + 1 << ":\n" << out.str();
    beyond += is ? 1 : 0;
  }
  return beyond;
}

TEST(ContactsCommandTest, SaysWhenTheDirectSolversFrictionLeavesTheCone) {
  // Measured: one of 600 steps from 27° had 147.9 N of friction on link 7 at mu N = 139.9 N. Whether
  // a start has such a step turns on the last digits (about half of the starts within 1e-8° of 27°
  // have one, from before and after the multibody model's change of roundoff): ten such starts.
  int beyond = 0;
  for (int k = 0; k < 10; ++k) beyond += PressTheArm(true, 600, 27.0 + k * 1e-9);
  EXPECT_GE(beyond, 1);
}

TEST(ContactsCommandTest, GaussSeidelStaysInTheCone) { EXPECT_EQ(PressTheArm(false, 600), 0); }

}  // namespace
}  // namespace ringtoss
