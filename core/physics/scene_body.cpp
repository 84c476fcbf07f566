#include "core/physics/scene_body.h"

#include "core/errors.h"
#include "core/text/quote_text.h"

namespace ringtoss {

const char* SceneBodyName(SceneBody body) {
  switch (body) {
    case SceneBody::kRobot: return "robot";
    case SceneBody::kRing: return "ring";
    case SceneBody::kPeg: return "peg";
    case SceneBody::kPlatform: return "platform";
    case SceneBody::kGround: return "ground";
  }
  return "?";
}

SceneBody ParseSceneBody(const std::string& name) {
  for (const SceneBody body : {SceneBody::kRobot, SceneBody::kRing, SceneBody::kPeg, SceneBody::kPlatform,
                               SceneBody::kGround}) {
    if (name == SceneBodyName(body)) return body;
  }
  throw InputError("unknown body " + QuotedWord(name) + " (bodies: robot, ring, peg, platform, ground)");
}

}  // namespace ringtoss
