#pragma once
// The air the thrown body flies through (scene key `air:`; docs/air.md has the equations). Off by
// default: the default scene is the study's vacuum. SI units.

#include <optional>
#include <string>

namespace ringtoss {

// The force model. kEllipsoid: MuJoCo's ellipsoid fluid model per piece of the body (docs/air.md).
enum class AirModel { kEllipsoid };
const char* AirModelName(AirModel model);  // "ellipsoid"

// MuJoCo's five `fluidcoef` numbers (same order and defaults, dimensionless).
struct EllipsoidFluidCoefficients {
  double blunt_drag = 0.5;
  double slender_drag = 0.25;
  double angular_drag = 1.5;
  double kutta_lift = 1.0;
  double magnus_lift = 1.0;
};

struct AirSettings {
  bool enabled = false;
  double density_kg_m3 = 1.204;     // dry air at 20 °C, 101.325 kPa
  double viscosity_Pa_s = 1.81e-5;  // dynamic viscosity of air at 20 °C
  AirModel model = AirModel::kEllipsoid;
  EllipsoidFluidCoefficients coefficients;
};

// The upper bounds the checks use: water is 1000 kg/m³ and 1e-3 Pa·s; the model is meant for air
// but is not wrong for a denser medium. Coefficients are in [0, kMaxAirCoefficient].
inline constexpr double kMaxAirDensity_kg_m3 = 2000.0;
inline constexpr double kMaxAirViscosity_Pa_s = 1.0;
inline constexpr double kMaxAirCoefficient = 10.0;

// What is wrong with the settings, if anything: the scene key (e.g. "air.density",
// "air.coefficients.kutta_lift") and a one-line message that starts with it.
struct AirSettingsIssue {
  std::string key;
  std::string message;
};
std::optional<AirSettingsIssue> FindAirSettingsIssue(const AirSettings& air);

// Throws InputError with FindAirSettingsIssue's message.
void ValidateAirSettings(const AirSettings& air);

}  // namespace ringtoss
