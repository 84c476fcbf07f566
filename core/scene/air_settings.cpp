#include "core/scene/air_settings.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "core/errors.h"

namespace ringtoss {
namespace {

std::string Num(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::optional<AirSettingsIssue> OutOfRange(const std::string& key, double value, double max, const char* unit) {
  if (std::isfinite(value) && value >= 0.0 && value <= max) return std::nullopt;
  return AirSettingsIssue{key, key + " must be a finite number in [0, " + Num(max) + "]" + unit + ", got " + Num(value)};
}

}  // namespace

const char* AirModelName(AirModel model) {
  switch (model) {
    case AirModel::kEllipsoid: return "ellipsoid";
  }
  return "ellipsoid";
}

std::optional<AirSettingsIssue> FindAirSettingsIssue(const AirSettings& air) {
  if (auto issue = OutOfRange("air.density", air.density_kg_m3, kMaxAirDensity_kg_m3, " kg/m^3")) return issue;
  if (auto issue = OutOfRange("air.viscosity", air.viscosity_Pa_s, kMaxAirViscosity_Pa_s, " Pa*s")) return issue;
  const EllipsoidFluidCoefficients& c = air.coefficients;
  const std::pair<const char*, double> coefficients[] = {{"blunt_drag", c.blunt_drag},
                                                         {"slender_drag", c.slender_drag},
                                                         {"angular_drag", c.angular_drag},
                                                         {"kutta_lift", c.kutta_lift},
                                                         {"magnus_lift", c.magnus_lift}};
  for (const auto& [name, value] : coefficients) {
    if (auto issue = OutOfRange(std::string("air.coefficients.") + name, value, kMaxAirCoefficient, "")) return issue;
  }
  return std::nullopt;
}

void ValidateAirSettings(const AirSettings& air) {
  if (auto issue = FindAirSettingsIssue(air)) throw InputError(issue->message);
}

}  // namespace ringtoss
