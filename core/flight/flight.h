#pragma once
// The ring's free flight, as Bullet integrates it, and the landing tests shared by `launch` and the
// planner. World frame W, SI units.
//
// Bullet's btDiscreteDynamicsWorld step is semi-implicit (symplectic) Euler: the velocity is
// updated first and the new velocity moves the body, v_{n+1} = v_n + g·h, p_{n+1} = p_n + v_{n+1}·h
// (verified against Bullet 3.24 with exactly representable numbers). So after n steps
//   p_n = p_0 + n·h·v_0 + g·h²·n(n+1)/2,
// displaced by g·h·t/2 (along g) from the parabola p_0 + v_0·t + g·t²/2 at t = n·h (2.45 mm after
// 0.5 s at h = 1 ms): the integrator's own offset, not an error.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/scene/scene.h"

namespace ringtoss {

// Position after `steps` steps of h_s (closed form of the recursion above). steps >= 0, h_s > 0.
Eigen::Vector3d DiscreteFlightPosition(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& v0_W,
                                       const Eigen::Vector3d& g_W, double h_s, int steps);
// Velocity after `steps` steps: v_0 + n·g·h (also the velocity the body moved with during step n).
Eigen::Vector3d DiscreteFlightVelocity(const Eigen::Vector3d& v0_W, const Eigen::Vector3d& g_W, double h_s,
                                       int steps);
// The exact parabola p_0 + v_0·t + g·t²/2.
Eigen::Vector3d AnalyticFlightPosition(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& v0_W,
                                       const Eigen::Vector3d& g_W, double t_s);

// Where a trajectory descends through a height: between samples k − 1 and k with
// z_{k−1} >= z > z_k, linearly interpolated (exact for the discrete flight, whose path between
// steps is straight). v_W is the velocity over that step, step is k.
struct HeightCrossing {
  double t_s = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  int step = 0;
};

// The first descending crossing of height z_m by the discrete flight from (p0_W, v0_W) at t = 0,
// at a time <= max_time_s; nullopt if none. Closed form (no stepping); max_time_s / h_s <= 1e9.
std::optional<HeightCrossing> PredictDescendingCrossing(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& v0_W,
                                                        const Eigen::Vector3d& g_W, double h_s, double z_m,
                                                        double max_time_s);

// A recorded point of a trajectory (the simulator records the body's position after each step).
struct TrajectorySample {
  double t_s = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
};

// The first descending crossing of z_m in samples ordered by strictly increasing time (else
// InputError); step is the index of the first sample below z_m.
std::optional<HeightCrossing> FindDescendingCrossing(const std::vector<TrajectorySample>& samples, double z_m);

// The definition of "the ring landed over the peg", quoted verbatim by the shell's help:
//   The ring is over the peg when the peg's axis threads the ring's hole: the axis line meets the
//   ring's mean plane (through the ring's centre, perpendicular to its axis) at a point less than
//   R - r (the hole radius) from the ring's centre, and that point lies between the peg's bottom
//   and top faces. A ring tilted from the peg axis so far that R*|cos(tilt)| <= r (tilt >= 72.5 deg
//   for R = 0.10 m, r = 0.03 m) is not over the peg: seen along the axis its hole is closed.
// Why the axis and R - r, not the peg's surface and R - r - peg radius: threading is what decides
// whether the ring ends up around the peg (it can then leave only over the top), it needs no
// contact tolerance, and it also classifies a ring leaning on the peg. A ring resting around the
// peg meets the stricter test too (up to contact penetration), so for resting rings both agree.
extern const char* const kOverPegDefinition;

// The ring against the peg by kOverPegDefinition. axis_offset_m: distance from the ring centre to
// where the peg axis meets the ring's mean plane; height_along_peg_m: that point's distance along
// the peg axis from the bottom face (both NaN when the ring plane is parallel to the axis).
// reason: one line saying why (or why not).
struct PegEncirclement {
  bool over_peg = false;
  double axis_offset_m = 0.0;
  double height_along_peg_m = 0.0;
  std::string reason;
};

PegEncirclement EvaluateRingOverPeg(const Eigen::Isometry3d& X_WRing, const RingSpec& ring, const CylinderSpec& peg);

// Distance from a crossing point to the centre of the peg's top face, m.
double LandingError(const Eigen::Vector3d& p_crossing_W, const CylinderSpec& peg);

// The centre of the peg's top face (the end along its +z axis).
Eigen::Vector3d PegTopCentre(const CylinderSpec& peg);

// The inverted game (scene key game: peg_into_ring), quoted verbatim by the shell's help:
//   The peg is in the ring when its axis passes through the ring's hole: some point of the peg's
//   axis between its two end faces lies less than R - r (the hole radius) from the ring's axis and
//   within r (the tube radius) of the ring's mean plane, i.e. inside the hole's cylinder, as high
//   as the tube. A peg standing or lying inside the hole, or leaning from it on the tube, is in;
//   one lying on top of the tube or outside it is not.
// Why the axis and the hole's cylinder, not the peg's surface: a peg whose axis is in the hole can
// leave it only over the tube, it needs no contact tolerance, and a 0.12 m peg can lie flat inside
// the 0.14 m hole of the default ring (a threading test alone would call that a miss).
extern const char* const kPegInRingDefinition;

// The peg against the ring by kPegInRingDefinition. hole_offset_m: the least distance from the
// ring's axis of a point of the peg's axis inside the tube's slab (|height| <= r), NaN when no
// point of the axis is in the slab; height_m: that point's height above the ring's mean plane
// (along the ring's axis). reason: one line saying why (or why not).
struct PegInRing {
  bool in_ring = false;
  double hole_offset_m = 0.0;
  double height_m = 0.0;
  std::string reason;
};

PegInRing EvaluatePegInRing(const Eigen::Isometry3d& X_WPeg, const CylinderSpec& peg, const Eigen::Isometry3d& X_WRing,
                            const RingSpec& ring);

// The centre of the ring's top: its centre raised by the tube radius along its axis, on the side
// against gravity (its +z side when g = 0). The goal of the inverted game.
Eigen::Vector3d RingTopCentre(const RingSpec& ring, const Eigen::Vector3d& g_W);

// Where the thrown object's reference point should pass, by the scene's game: the peg-top centre
// (ring_over_peg: the ring's centre) or the ring-top centre (peg_into_ring: the peg's centre of
// mass). Landing errors are distances to it, at its height.
Eigen::Vector3d ThrowGoal(const Scene& scene);

}  // namespace ringtoss
