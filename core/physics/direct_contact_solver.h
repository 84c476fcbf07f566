#pragma once
// Bullet's multibody constraint solver with a direct (Dantzig pivoting) solve of small islands in
// which the robot touches something, and Bullet's projected Gauss-Seidel for everything else.
//
// Why: a 1 g ring squeezed by 40 N between ~0.1 kg fingers is so ill-conditioned for Gauss-Seidel
// that 200 iterations leave a residual of ~0.1 m/s (≈560 iterations to reach 1e-7), and every
// held step runs all of them. The direct solve is exact for a few rows whatever the mass ratio.
//
// Bullet's own btMultiBodyMLCPConstraintSolver cannot be used as it is (3.24): it solves the
// rigid-body rows and the multibody rows as two separate problems (wrong when the ring touches
// the robot and the ground at once), and its coupling terms are wrong for rows whose two sides
// are the same multibody (the finger gear), which made the grasp fail. This class builds one
// matrix over all rows with the coupling through every shared body.
//
// Falls back to Gauss-Seidel (with the world's iterations and residual threshold) when the island
// has no robot contact, more than max_direct_rows rows, rolling friction rows, or the pivoting
// fails. Friction is the two-direction box of the direct solve (|f_i| <= mu·f_n per direction, so
// |f_t| up to √2·mu·f_n), where Gauss-Seidel keeps it in the cone (cone_friction_solver.h); spinning (torsional) friction rows, which Bullet's MLCP
// leaves out, are solved with the rest (|tau| <= mu_spin·f_n).

#include <BulletDynamics/Featherstone/btMultiBodyMLCPConstraintSolver.h>
#include <BulletDynamics/MLCPSolvers/btDantzigSolver.h>

#include <memory>
#include <vector>

#include "core/physics/cone_friction_solver.h"
#include "core/physics/multibody_response.h"

namespace ringtoss {

class DirectContactSolver : public ConeFrictionSolver<btMultiBodyMLCPConstraintSolver> {
 public:
  explicit DirectContactSolver(int max_direct_rows);

  // While set, every island goes to Gauss-Seidel. For the ideal grasp: the weld and the pads'
  // contacts with the welded body are redundant rows (a singular matrix), on which the pivoting
  // returns huge opposing impulses that blew the arm up (dented ring, joint 5 past 50 rad/s).
  void set_iterative_only(bool iterative_only) { iterative_only_ = iterative_only; }

  // Steps solved directly / by Gauss-Seidel so far (islands with constraint rows).
  long long direct_solves() const { return direct_solves_; }
  long long iterative_solves() const { return iterative_solves_; }
  // Direct solutions rejected by the complementarity check (then solved by Gauss-Seidel).
  long long rejected_solves() const { return rejected_solves_; }

  // Contacts between a supported multibody (MultibodyResponse::Supports) and another body get
  // their rows from direct_contact_rows.cpp instead of Bullet's per-row tree walks; off: Bullet's.
  void set_own_rows(bool own_rows) { own_rows_ = own_rows; }
  // Test aid: every row built here is also built by Bullet, and the largest difference between
  // the two (relative to the field's size, over every field and Jacobian entry) is kept.
  void set_check_rows(bool check_rows) { check_rows_ = check_rows; }
  double max_row_difference() const { return max_row_difference_; }
  long long checked_rows() const { return checked_rows_; }

 protected:
  void convertContacts(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) override;
  void createMLCPFast(const btContactSolverInfo& info) override;
  bool solveMLCP(const btContactSolverInfo& info) override;

 private:
  // One side of a row: a multibody (jacobian and unit-impulse velocity change over its dofs) or
  // a solver body (rigid or fixed).
  struct Side {
    const btMultiBody* multibody = nullptr;
    const btScalar* jacobian = nullptr;
    const btScalar* delta_velocity = nullptr;
    int first_dof = 0;  // 6 for a fixed base: its six base entries are zero
    int dofs = 0;
    int solver_body = -1;
    btVector3 linear_jacobian{0, 0, 0}, angular_jacobian{0, 0, 0};
    btVector3 delta_linear{0, 0, 0}, delta_angular{0, 0, 0};
  };
  // A body pinched between two links of a multibody (normals opposed) along a line (a capsule or
  // a cylinder against a pad) keeps one contact point per manifold (per piece and link), its
  // deepest. Bullet's persistent manifolds sample a line contact with up to 4 points that wander
  // along it as the hand moves (17 rows instead of 9 in a held swing; 3x the instructions), and
  // their spread held the opening fingers on the inverted game's peg for 0.2 s. One point per
  // piece with the pad's torsional friction carries the same loads: antipodal points resist
  // every moment but the twist about the squeeze axis, and the spinning friction resists that.
  static void KeepOnePointPerPinchingLink(btPersistentManifold** manifolds, int count);
  // direct_contact_rows.cpp: the rows of one manifold, as Bullet 3.24 builds them.
  enum class RowKind { kNormal, kFriction, kSpinning };
  const MultibodyResponse* ResponseFor(const btMultiBody* body);
  bool OwnRowsApply(const btPersistentManifold& manifold, const btContactSolverInfo& info);
  void AddOwnRows(btPersistentManifold* manifold, const btContactSolverInfo& info);
  void SetupOwnRow(btMultiBodySolverConstraint& row, RowKind kind, const btVector3& axis, btManifoldPoint& point,
                   const btContactSolverInfo& info);
  void CheckOwnRows(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info);
  bool DirectApplies() const;
  template <typename Row>
  Side RigidSide(const Row& c, int s) const;
  void AddRigidRow(const btSolverConstraint& c);
  void AddMultibodyRow(const btMultiBodySolverConstraint& c);
  btScalar Coupling(const Side& a, const Side& b) const;
  bool SolveWithFrictionBounds(const btVectorXu& b, btVectorXu& x, int iterations);
  bool SolutionIsSound(const btVectorXu& b, const btVectorXu& x) const;

  btDantzigSolver dantzig_;
  int max_direct_rows_;
  bool direct_ = false;
  bool iterative_only_ = false;
  long long direct_solves_ = 0;
  long long iterative_solves_ = 0;
  long long rejected_solves_ = 0;
  btAlignedObjectArray<Side> sides_;  // two per row in Bullet's order: rigid rows, then multibody rows
  btMatrixXu a_;
  btVectorXu b_, b_split_, x_, x_split_, lo_, hi_;
  btAlignedObjectArray<int> friction_of_;  // the normal row bounding each friction row, or -1
  // The matrix and vectors above are in solve order: row k is Bullet's row order_[k].
  btAlignedObjectArray<int> order_, position_, permuted_friction_of_;
  btAlignedObjectArray<btScalar> scratch_;
  btVectorXu box_lo_, box_hi_;                // friction bounds fixed from a solution's normals
  btAlignedObjectArray<int> no_friction_;      // all -1: the boxed re-solve
  bool own_rows_ = true;
  bool check_rows_ = false;
  double max_row_difference_ = 0;
  long long checked_rows_ = 0;
  // Per step: the response of each multibody met so far (null: not supported).
  struct BodyResponse {
    const btMultiBody* body;
    std::unique_ptr<MultibodyResponse> response;  // kept from step to step: no allocation per step
    bool current;  // updated in this convertContacts call
    bool usable;   // supported, and its mass matrix factored
  };
  std::vector<BodyResponse> responses_;
  std::vector<btPersistentManifold*> own_manifolds_, other_manifolds_;
};

}  // namespace ringtoss
