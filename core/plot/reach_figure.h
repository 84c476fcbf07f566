#pragma once
// The reach map (core/analysis/reach_map.h) drawn from above, one panel per strategy: the robot
// base, the platform, each grid cell as its polar patch coloured by the strategy's result there,
// and the scene's current target.

#include "core/analysis/reach_map.h"
#include "core/plot/chart.h"
#include "core/scene/scene.h"

namespace ringtoss::plot {

// The fill colour of a result category ("ok" is green; each failure category its own colour).
std::string ReachCategoryColour(const std::string& category);

Figure ReachFigure(const Scene& scene, const ReachMap& map);

}  // namespace ringtoss::plot
