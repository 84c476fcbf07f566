#include "core/flight/air_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/errors.h"
#include "core/math/gauss_legendre.h"

namespace ringtoss {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Num(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

double Pow4(double x) { return (x * x) * (x * x); }

// Gauss-Legendre on [0, 1]: the κ integrand below is smooth there, so 64 nodes are exact to
// rounding for axis ratios up to ~20 (the ring's pieces are 1.7, the peg 2).
constexpr int kNodes = 64;
struct UnitGaussRule {
  std::array<double, kNodes> x{};
  std::array<double, kNodes> w{};
};

// The rule moved from [−1, 1] to [0, 1].
UnitGaussRule MakeUnitGaussRule() {
  const GaussLegendreRule<kNodes> unit = MakeGaussLegendreRule<kNodes>();
  UnitGaussRule rule;
  for (int i = 0; i < kNodes; ++i) {
    rule.x[i] = 0.5 * (unit.x[i] + 1.0);
    rule.w[i] = 0.5 * unit.w[i];
  }
  return rule;
}

// κ_i with λ = c (1 − s²) / s², s in (0, 1]: dλ = 2c/s³ ds, and the integrand (~λ^(−5/2) for
// large λ) becomes ~s² near 0, smooth on [0, 1].
double Kappa(int i, const Eigen::Vector3d& r) {
  static const UnitGaussRule rule = MakeUnitGaussRule();
  const double c = std::cbrt(r.prod() * r.prod());
  const Eigen::Vector3d r2 = r.cwiseProduct(r);
  double sum = 0.0;
  for (int k = 0; k < kNodes; ++k) {
    const double s = rule.x[k];
    const double lambda = c * (1.0 - s * s) / (s * s);
    const double f = r.prod() / ((r2(i) + lambda) * std::sqrt((r2.x() + lambda) * (r2.y() + lambda) * (r2.z() + lambda)));
    sum += rule.w[k] * f * 2.0 * c / (s * s * s);
  }
  return sum;
}

void CheckSemiAxes(const Eigen::Vector3d& semi_axes_m) {
  if (!semi_axes_m.allFinite() || semi_axes_m.minCoeff() <= 0.0) {
    throw InputError("air: a piece's semi-axes must be finite and > 0, got (" + Num(semi_axes_m.x()) + ", " +
                     Num(semi_axes_m.y()) + ", " + Num(semi_axes_m.z()) + ") m");
  }
}

// The moment of inertia (per unit density) of the ellipsoid swept by turning about axis i.
double SweptMoment(const Eigen::Vector3d& r, int i) {
  return 8.0 / 15.0 * kPi * r(i) * Pow4(std::max(r((i + 1) % 3), r((i + 2) % 3)));
}

}  // namespace

AddedMass EllipsoidAddedMass(const Eigen::Vector3d& r) {
  CheckSemiAxes(r);
  AddedMass added;
  const double volume = 4.0 / 3.0 * kPi * r.prod();
  for (int i = 0; i < 3; ++i) added.kappa(i) = Kappa(i, r);
  const Eigen::Vector3d r2 = r.cwiseProduct(r);
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    added.mass_m3(i) = volume * added.kappa(i) / (2.0 - added.kappa(i));
    // Numerator and denominator share their sign; both vanish as r_j → r_k (no moment then).
    const double d = r2(j) - r2(k);
    const double numerator = d * d * std::abs(added.kappa(k) - added.kappa(j));
    const double denominator = std::abs(2.0 * d + (r2(j) + r2(k)) * (added.kappa(j) - added.kappa(k)));
    added.inertia_m5(i) = denominator > 0.0 ? volume / 5.0 * numerator / denominator : 0.0;
  }
  return added;
}

AirPiece MakeAirPiece(const Eigen::Isometry3d& X_BP, const Eigen::Vector3d& semi_axes_m) {
  const AddedMass added = EllipsoidAddedMass(semi_axes_m);
  if (!X_BP.matrix().allFinite()) throw InputError("air: a piece's pose must be finite");
  return AirPiece{X_BP, semi_axes_m, added.mass_m3, added.inertia_m5};
}

AirWrench EllipsoidPieceWrench(const AirSettings& air, const AirPiece& piece, const Eigen::Vector3d& v,
                               const Eigen::Vector3d& w) {
  const Eigen::Vector3d& r = piece.semi_axes_m;
  const double rho = air.density_kg_m3;
  const double mu = air.viscosity_Pa_s;
  const EllipsoidFluidCoefficients& c = air.coefficients;
  const double volume = 4.0 / 3.0 * kPi * r.prod();
  const double speed = v.norm();
  const double r_max = r.maxCoeff();
  const double r_min = r.minCoeff();
  const double r_mid = r.sum() - r_max - r_min;
  AirWrench out;

  // The projection of the ellipsoid on the plane normal to v (MuJoCo's lemma): area A_proj, and
  // the (unnormalised) normal n of the central section that projects onto it.
  const Eigen::Vector3d yz_zx_xy(r.y() * r.z(), r.z() * r.x(), r.x() * r.y());
  const Eigen::Vector3d n = yz_zx_xy.cwiseProduct(yz_zx_xy).cwiseProduct(v);
  const double n_dot_v = n.dot(v);  // Σ (r_j r_k v_i)²
  const double n_norm2 = n.squaredNorm();
  const double A_proj = n_dot_v > 0.0 ? kPi * std::sqrt(n_norm2 / n_dot_v) : 0.0;
  const double A_max = kPi * r_max * r_mid;

  // Drag: quadratic (blunt on the projected area, slender on the rest of the largest section) and
  // Stokes' linear resistance of the sphere of mean radius.
  const double r_mean = r.sum() / 3.0;
  const double drag = rho * speed * (c.blunt_drag * A_proj + c.slender_drag * (A_max - A_proj)) + 6.0 * kPi * mu * r_mean;
  out.force_W_N -= drag * v;

  // Kutta lift: circulation C_K ρ A_proj (v̂·n̂)(n̂ × v), force Γ × v.
  if (speed > 0.0 && n_norm2 > 0.0) {
    const Eigen::Vector3d circulation = (c.kutta_lift * rho * A_proj * n_dot_v / (speed * n_norm2)) * n.cross(v);
    out.force_W_N += circulation.cross(v);
  }
  // Magnus lift.
  out.force_W_N += (c.magnus_lift * rho * volume) * w.cross(v);

  // Angular drag: quadratic on the swept moments (angular on each axis's own, slender on the rest
  // up to the largest), and Stokes' rotational resistance of the mean sphere.
  const double I_max = 8.0 / 15.0 * kPi * r_mid * Pow4(r_max);
  Eigen::Vector3d moment;
  for (int i = 0; i < 3; ++i) {
    const double I_i = SweptMoment(r, i);
    moment(i) = w(i) * (c.angular_drag * I_i + c.slender_drag * (I_max - I_i));
  }
  out.torque_W_Nm -= (rho * moment.norm() + 8.0 * kPi * mu * r_mean * r_mean * r_mean) * w;

  // Added mass at constant velocity: the fluid's momenta p = ρ m_A∘v, l = ρ I_A∘ω give
  // f = p × ω and τ = p × v + l × ω (the acceleration terms are left out, as MuJoCo does).
  const Eigen::Vector3d p = rho * piece.added_mass_m3.cwiseProduct(v);
  const Eigen::Vector3d l = rho * piece.added_inertia_m5.cwiseProduct(w);
  out.force_W_N += p.cross(w);
  out.torque_W_Nm += p.cross(v) + l.cross(w);
  return out;
}

AirWrench ComputeAirWrench(const AirSettings& air, const AirBody& body, const FreeBodyState& state,
                           const Eigen::Vector3d& g_W) {
  ValidateAirSettings(air);
  if (!std::isfinite(body.mass_kg) || body.mass_kg <= 0.0) {
    throw InputError("air: the body's mass must be > 0 kg, got " + Num(body.mass_kg));
  }
  if (!std::isfinite(body.volume_m3) || body.volume_m3 < 0.0) {
    throw InputError("air: the body's volume must be >= 0 m^3, got " + Num(body.volume_m3));
  }
  if (!state.X_WB.matrix().allFinite() || !state.v_WB.allFinite() || !state.w_WB.allFinite() || !g_W.allFinite()) {
    throw InputError("air: the body's state and gravity must be finite");
  }
  AirWrench total;
  if (!air.enabled) return total;
  // Buoyancy at the centroid of the displaced volume, which is the centre of mass: no torque.
  total.force_W_N = -air.density_kg_m3 * body.volume_m3 * g_W;
  const Eigen::Matrix3d R_WB = state.X_WB.linear();
  for (const AirPiece& piece : body.pieces) {
    CheckSemiAxes(piece.semi_axes_m);
    const Eigen::Matrix3d R_WP = R_WB * piece.X_BP.linear();
    const Eigen::Vector3d p_BP_W = R_WB * piece.X_BP.translation();  // centre of mass to the piece
    const Eigen::Vector3d v_P_W = state.v_WB + state.w_WB.cross(p_BP_W);
    const AirWrench local =
        EllipsoidPieceWrench(air, piece, R_WP.transpose() * v_P_W, R_WP.transpose() * state.w_WB);
    const Eigen::Vector3d f_W = R_WP * local.force_W_N;
    total.force_W_N += f_W;
    total.torque_W_Nm += R_WP * local.torque_W_Nm + p_BP_W.cross(f_W);
  }
  return total;
}

}  // namespace ringtoss
