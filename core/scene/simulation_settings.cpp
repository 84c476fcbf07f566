#include "core/scene/simulation_settings.h"

#include <cmath>

#include "core/errors.h"
#include "core/scene/scene.h"
#include "core/text/number_text.h"

namespace ringtoss {

void CheckSimulationSettings(const SimulationSettings& settings) {
  if (!TimeStepInRange(settings.time_step_s)) {
    throw InputError("time step must be >= " + ShortestText(kMinTimeStep_s) + " and <= " +
                     ShortestText(kMaxTimeStep_s) + " s, got " + ShortestText(settings.time_step_s));
  }
  if (!std::isfinite(settings.gripper_speed_mps) || settings.gripper_speed_mps <= 0 ||
      !std::isfinite(settings.gripper_open_speed_mps) || settings.gripper_open_speed_mps <= 0) {
    throw InputError("gripper speeds must be > 0 m/s");
  }
}

}  // namespace ringtoss
