#pragma once
// The air on Bullet's bodies: the ring's and the peg's AirBody (their pieces as the collision
// shapes place them) and the hook that applies the air's wrench to a btRigidBody for one step.
//
// The hook, for PhysicsWorld::Step: call ApplyAirWrench(thrown body, ...) every step while the
// body flies free, before the world's free turn (StartFreeTurn sets ω to the step's end value)
// and before stepSimulation. Bullet's solver adds F·h/m to v (with gravity's impulse) and
// I_W⁻¹·τ·h to ω; the free turn then takes I_W·Δω = τ·h as a change of the angular momentum, and
// stepSimulation clears the forces after the step. core/flight/air_flight.h predicts exactly that.

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <Eigen/Core>

#include "core/flight/air_model.h"
#include "core/physics/ring_shape.h"
#include "core/scene/scene.h"

namespace ringtoss {

// The ring as the air sees it, in its body frame at the centre of mass: mass, the ideal solid's
// volume and principal inertia (ComputeRingMassProperties), and one ellipsoid per collision piece.
// round: the capsule of radius r and half-length a (half the chord) along the piece's y becomes
// the ellipsoid (r, a + r, r), as MuJoCo makes a capsule's; flat/dented: a convex hull piece
// becomes the ellipsoid of its bounding box's half extents (an approximation, docs/air.md).
AirBody RingAirBody(const RingSpec& ring, const RingShapeOptions& options);

// The peg (game peg_into_ring): a uniform solid cylinder, one ellipsoid (r, r, L/2) (MuJoCo's
// for a cylinder). Throws InputError unless mass, radius and length are > 0.
AirBody PegAirBody(const CylinderSpec& peg);

// Computes the wrench from the body's state (its centre-of-mass transform and velocities) and
// adds it with applyCentralForce / applyTorque. Returns the wrench applied.
AirWrench ApplyAirWrench(btRigidBody& body, const AirSettings& air, const AirBody& air_body, const Eigen::Vector3d& g_W);

}  // namespace ringtoss
