#pragma once
// The reach map (core/analysis/reach_map.h) drawn from above, one panel per strategy: the robot
// base, the platform, each grid cell as its polar patch coloured by the strategy's result there,
// the scene's current target, and the throwing envelope's bound (core/planning/throw_envelope.h)
// as a dashed curve when the map has it.

#include "core/analysis/reach_map.h"
#include "core/plot/chart.h"
#include "core/scene/scene.h"

namespace ringtoss::plot {

// The fill colour of a result category ("ok" is green; each failure category its own colour).
std::string ReachCategoryColour(const std::string& category);

// The envelope curve's colour.
extern const char* const kEnvelopeColour;

Figure ReachFigure(const Scene& scene, const ReachMap& map);

}  // namespace ringtoss::plot
