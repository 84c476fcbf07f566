#include "core/flight/flight.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/errors.h"

namespace ringtoss {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxSteps = 1e9;

std::string Num(double value, const char* format = "%.6g") {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

bool AllFinite(const Eigen::Vector3d& v) { return v.allFinite(); }

void ValidateFlight(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& v0_W, const Eigen::Vector3d& g_W,
                    double h_s) {
  if (!AllFinite(p0_W) || !AllFinite(v0_W) || !AllFinite(g_W)) {
    throw InputError("flight: position, velocity and gravity must be finite");
  }
  if (!std::isfinite(h_s) || h_s <= 0.0) throw InputError("flight: time step must be > 0, got " + Num(h_s));
}

}  // namespace

const char* const kOverPegDefinition =
    "The ring is over the peg when the peg's axis threads the ring's hole: the axis line meets the "
    "ring's mean plane (through the ring's centre, perpendicular to its axis) at a point less than "
    "R - r (the hole radius) from the ring's centre, and that point lies between the peg's bottom "
    "and top faces. A ring tilted from the peg axis so far that R*|cos(tilt)| <= r (tilt >= 72.5 deg "
    "for R = 0.10 m, r = 0.03 m) is not over the peg: seen along the axis its hole is closed.";

const char* const kPegInRingDefinition =
    "The peg is in the ring when its axis passes through the ring's hole: some point of the peg's "
    "axis between its two end faces lies less than R - r (the hole radius) from the ring's axis and "
    "within r (the tube radius) of the ring's mean plane, i.e. inside the hole's cylinder, as high as "
    "the tube. A peg standing or lying inside the hole, or leaning from it on the tube, is in; one "
    "lying on top of the tube or outside it is not.";

Eigen::Vector3d DiscreteFlightPosition(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& v0_W,
                                       const Eigen::Vector3d& g_W, double h_s, int steps) {
  ValidateFlight(p0_W, v0_W, g_W, h_s);
  if (steps < 0) throw InputError("flight: steps must be >= 0, got " + std::to_string(steps));
  const double n = steps;
  return p0_W + (n * h_s) * v0_W + (0.5 * h_s * h_s * n * (n + 1.0)) * g_W;
}

Eigen::Vector3d DiscreteFlightVelocity(const Eigen::Vector3d& v0_W, const Eigen::Vector3d& g_W, double h_s,
                                       int steps) {
  ValidateFlight(Eigen::Vector3d::Zero(), v0_W, g_W, h_s);
  if (steps < 0) throw InputError("flight: steps must be >= 0, got " + std::to_string(steps));
  return v0_W + (static_cast<double>(steps) * h_s) * g_W;
}

Eigen::Vector3d AnalyticFlightPosition(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& v0_W,
                                       const Eigen::Vector3d& g_W, double t_s) {
  ValidateFlight(p0_W, v0_W, g_W, 1.0);
  if (!std::isfinite(t_s)) throw InputError("flight: time must be finite");
  return p0_W + t_s * v0_W + (0.5 * t_s * t_s) * g_W;
}

std::optional<HeightCrossing> PredictDescendingCrossing(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& v0_W,
                                                        const Eigen::Vector3d& g_W, double h_s, double z_m,
                                                        double max_time_s) {
  ValidateFlight(p0_W, v0_W, g_W, h_s);
  if (!std::isfinite(z_m)) throw InputError("flight: crossing height must be finite");
  if (!std::isfinite(max_time_s) || max_time_s < 0.0) {
    throw InputError("flight: max time must be >= 0, got " + Num(max_time_s));
  }
  if (max_time_s / h_s > kMaxSteps) {
    throw InputError("flight: max time / time step must be <= 1e9, got " + Num(max_time_s / h_s));
  }
  // A crossing in step k starts at (k − 1)·h.
  const int k_max = static_cast<int>(std::floor(max_time_s / h_s)) + 1;
  auto z_at = [&](int n) { return DiscreteFlightPosition(p0_W, v0_W, g_W, h_s, n).z() - z_m; };

  // z_n − z = A n² + B n + C; a sign change between n = k − 1 and k brackets a real root.
  const double A = 0.5 * g_W.z() * h_s * h_s;
  const double B = h_s * v0_W.z() + A;
  const double C = p0_W.z() - z_m;
  std::vector<double> roots;
  if (A != 0.0) {
    const double disc = B * B - 4.0 * A * C;
    if (disc >= 0.0) {
      const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
      if (q != 0.0) {
        roots.push_back(q / A);
        roots.push_back(C / q);
      } else {
        roots.push_back(0.0);
      }
    }
  } else if (B != 0.0) {
    roots.push_back(-C / B);
  }

  int best_k = -1;
  for (double root : roots) {
    if (!std::isfinite(root) || root < -2.0 || root > k_max + 2.0) continue;
    const int base = static_cast<int>(std::floor(root)) + 1;
    for (int k = std::max(1, base - 1); k <= std::min(k_max, base + 1); ++k) {
      if (z_at(k - 1) >= 0.0 && z_at(k) < 0.0 && (best_k < 0 || k < best_k)) best_k = k;
    }
  }
  if (best_k < 0) return std::nullopt;

  const double above = z_at(best_k - 1);
  const double below = z_at(best_k);
  const double alpha = above / (above - below);
  HeightCrossing crossing;
  crossing.step = best_k;
  crossing.t_s = (best_k - 1 + alpha) * h_s;
  if (crossing.t_s > max_time_s) return std::nullopt;
  const Eigen::Vector3d p_before = DiscreteFlightPosition(p0_W, v0_W, g_W, h_s, best_k - 1);
  crossing.v_W = DiscreteFlightVelocity(v0_W, g_W, h_s, best_k);
  crossing.p_W = p_before + (alpha * h_s) * crossing.v_W;
  crossing.p_W.z() = z_m;  // exact by construction; drop the rounding
  return crossing;
}

std::optional<HeightCrossing> FindDescendingCrossing(const std::vector<TrajectorySample>& samples, double z_m) {
  if (!std::isfinite(z_m)) throw InputError("flight: crossing height must be finite");
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (!std::isfinite(samples[k].t_s) || !AllFinite(samples[k].p_W)) {
      throw InputError("flight: trajectory sample " + std::to_string(k) + " is not finite");
    }
    if (k > 0 && !(samples[k].t_s > samples[k - 1].t_s)) {
      throw InputError("flight: trajectory sample times must increase strictly (sample " + std::to_string(k) + ")");
    }
  }
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const TrajectorySample& a = samples[k - 1];
    const TrajectorySample& b = samples[k];
    if (a.p_W.z() >= z_m && b.p_W.z() < z_m) {
      const double alpha = (a.p_W.z() - z_m) / (a.p_W.z() - b.p_W.z());
      const double dt = b.t_s - a.t_s;
      HeightCrossing crossing;
      crossing.step = static_cast<int>(k);
      crossing.t_s = a.t_s + alpha * dt;
      crossing.p_W = a.p_W + alpha * (b.p_W - a.p_W);
      crossing.p_W.z() = z_m;
      crossing.v_W = (b.p_W - a.p_W) / dt;
      return crossing;
    }
  }
  return std::nullopt;
}

PegEncirclement EvaluateRingOverPeg(const Eigen::Isometry3d& X_WRing, const RingSpec& ring, const CylinderSpec& peg) {
  const double R = ring.major_radius_m;
  const double r = ring.minor_radius_m;
  if (!std::isfinite(R) || !std::isfinite(r) || r <= 0.0 || r >= R) {
    throw InputError("over-peg test: ring radii must be finite with 0 < minor < major");
  }
  if (!std::isfinite(peg.length_m) || peg.length_m <= 0.0) {
    throw InputError("over-peg test: peg length must be > 0");
  }
  if (!X_WRing.matrix().allFinite() || !peg.X_WCylinder.matrix().allFinite()) {
    throw InputError("over-peg test: poses must be finite");
  }
  const Eigen::Vector3d p_WRing = X_WRing.translation();
  const Eigen::Vector3d n_W = X_WRing.linear().col(2).normalized();  // ring axis
  const Eigen::Vector3d p_WPeg = peg.X_WCylinder.translation();
  const Eigen::Vector3d a_W = peg.X_WCylinder.linear().col(2).normalized();  // peg axis
  const double hole_m = R - r;
  const double cos_tilt = n_W.dot(a_W);
  const double tilt_deg = std::acos(std::min(1.0, std::abs(cos_tilt))) * 180.0 / kPi;

  PegEncirclement result;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (R * std::abs(cos_tilt) <= r) {
    // Also covers a plane parallel to the axis, where the crossing point does not exist.
    result.axis_offset_m = nan;
    result.height_along_peg_m = nan;
    if (std::abs(cos_tilt) > 1e-12) {
      const double s = n_W.dot(p_WRing - p_WPeg) / cos_tilt;
      result.axis_offset_m = (p_WPeg + s * a_W - p_WRing).norm();
      result.height_along_peg_m = s + 0.5 * peg.length_m;
    }
    result.reason = "not over the peg: ring plane nearly parallel to the peg axis (tilt " + Num(tilt_deg, "%.1f") +
                    " deg >= " + Num(std::acos(r / R) * 180.0 / kPi, "%.1f") + " deg: hole closed along the axis)";
    return result;
  }
  // Axial coordinate (from the peg centre) where the axis meets the ring's mean plane.
  const double s = n_W.dot(p_WRing - p_WPeg) / cos_tilt;
  const Eigen::Vector3d q_W = p_WPeg + s * a_W;
  result.axis_offset_m = (q_W - p_WRing).norm();
  result.height_along_peg_m = s + 0.5 * peg.length_m;
  const std::string where = "peg axis meets the ring plane " + Num(result.axis_offset_m, "%.4f") +
                            " m from the ring centre (hole radius " + Num(hole_m, "%.4f") + " m), " +
                            Num(result.height_along_peg_m, "%.4f") + " m up the peg (length " +
                            Num(peg.length_m, "%.4f") + " m)";
  if (!(result.axis_offset_m < hole_m)) {
    result.reason = "not over the peg: " + where + ": outside the hole";
  } else if (result.height_along_peg_m > peg.length_m) {
    result.reason = "not over the peg: " + where + ": above the top face";
  } else if (result.height_along_peg_m < 0.0) {
    result.reason = "not over the peg: " + where + ": below the bottom face";
  } else {
    result.over_peg = true;
    result.reason = "over the peg: " + where;
  }
  return result;
}

Eigen::Vector3d PegTopCentre(const CylinderSpec& peg) {
  return peg.X_WCylinder.translation() + (0.5 * peg.length_m) * peg.X_WCylinder.linear().col(2).normalized();
}

double LandingError(const Eigen::Vector3d& p_crossing_W, const CylinderSpec& peg) {
  return (p_crossing_W - PegTopCentre(peg)).norm();
}

PegInRing EvaluatePegInRing(const Eigen::Isometry3d& X_WPeg, const CylinderSpec& peg, const Eigen::Isometry3d& X_WRing,
                            const RingSpec& ring) {
  const double R = ring.major_radius_m;
  const double r = ring.minor_radius_m;
  if (!std::isfinite(R) || !std::isfinite(r) || r <= 0.0 || r >= R) {
    throw InputError("in-ring test: ring radii must be finite with 0 < minor < major");
  }
  if (!std::isfinite(peg.length_m) || peg.length_m <= 0.0) throw InputError("in-ring test: peg length must be > 0");
  if (!X_WPeg.matrix().allFinite() || !X_WRing.matrix().allFinite()) throw InputError("in-ring test: poses must be finite");
  // The peg's axis in the ring's frame: p(s) = c + s a, |s| <= L/2; height z(s), offset from the
  // ring's axis |(x, y)(s)|.
  const Eigen::Isometry3d X_RingPeg = X_WRing.inverse() * X_WPeg;
  const Eigen::Vector3d c = X_RingPeg.translation();
  const Eigen::Vector3d a = X_RingPeg.linear().col(2).normalized();
  const double half_length = 0.5 * peg.length_m;
  const double hole_m = R - r;
  // The part of the axis inside the slab |z| <= r.
  double s_lo = -half_length, s_hi = half_length;
  if (std::abs(a.z()) > 1e-12) {
    const double s1 = (-r - c.z()) / a.z();
    const double s2 = (r - c.z()) / a.z();
    s_lo = std::max(s_lo, std::min(s1, s2));
    s_hi = std::min(s_hi, std::max(s1, s2));
  } else if (std::abs(c.z()) > r) {
    s_hi = s_lo - 1.0;  // parallel to the plane, outside the slab
  }
  PegInRing result;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (s_lo > s_hi) {
    result.hole_offset_m = nan;
    result.height_m = nan;
    // The axis point nearest the ring's mean plane, to say where the peg is.
    const double s = std::abs(a.z()) > 1e-12 ? std::clamp(-c.z() / a.z(), -half_length, half_length) : 0.0;
    const Eigen::Vector3d p = c + s * a;
    result.reason = "not in the ring: the peg's axis stays " + Num(std::abs(p.z()) - r, "%.4f") +
                    " m clear of the tube's slab (its nearest point " + Num(p.z(), "%.4f") +
                    " m from the ring's mean plane, " + Num(p.head<2>().norm(), "%.4f") +
                    " m from the ring's axis; tube radius " + Num(r, "%.4f") + " m)";
    return result;
  }
  // Least offset over [s_lo, s_hi]: |(x, y)(s)|² is a quadratic in s, minimal at s* (clamped).
  const Eigen::Vector2d c_xy = c.head<2>();
  const Eigen::Vector2d a_xy = a.head<2>();
  const double s_star = a_xy.squaredNorm() > 1e-24 ? -c_xy.dot(a_xy) / a_xy.squaredNorm() : s_lo;
  const double s = std::clamp(s_star, s_lo, s_hi);
  const Eigen::Vector3d p = c + s * a;
  result.hole_offset_m = p.head<2>().norm();
  result.height_m = p.z();
  const std::string where = "the peg's axis comes " + Num(result.hole_offset_m, "%.4f") +
                            " m from the ring's axis (hole radius " + Num(hole_m, "%.4f") + " m) at " +
                            Num(result.height_m, "%.4f") + " m from the ring's mean plane (tube radius " +
                            Num(r, "%.4f") + " m)";
  result.in_ring = result.hole_offset_m < hole_m;
  result.reason = (result.in_ring ? "in the ring: " : "not in the ring: ") + where +
                  (result.in_ring ? "" : ": outside the hole");
  return result;
}

Eigen::Vector3d RingTopCentre(const RingSpec& ring, const Eigen::Vector3d& g_W) {
  Eigen::Vector3d n_W = ring.X_WRing.linear().col(2).normalized();
  if (n_W.dot(g_W) > 0.0) n_W = -n_W;
  return ring.X_WRing.translation() + ring.minor_radius_m * n_W;
}

Eigen::Vector3d ThrowGoal(const Scene& scene) {
  return scene.game == Game::kPegIntoRing ? RingTopCentre(scene.ring, scene.gravity_W) : PegTopCentre(scene.peg);
}

}  // namespace ringtoss
