#include "shell/current_plan.h"

#include "core/errors.h"
#include "core/text/number_text.h"

namespace ringtoss::shell {

const TossPlan& RequireCurrentPlan(Session& session) {
  session.RequireScene();
  if (!session.OfLastPlan(session.plan)) {
    throw InputError(session.plan && session.plan->load != session.loads
                         ? "the scene or the joints changed since the plan was made: plan again"
                         : "no plan yet: run 'plan' (or 'plan grasp' and 'plan throw') first");
  }
  if (!session.OfThisScene(session.plan)) {
    throw InputError("the scene or the joints changed since the plan was made: plan again");
  }
  const TossPlan& plan = session.plan->value;
  // The plan's release sits on the step grid and its landing is the discrete flight's at that step.
  const double step_s = session.scene->scene().simulation.time_step_s;
  if (plan.simulation.time_step_s != step_s) {
    throw InputError("the time step changed since the plan was made (planned at " +
                     ShortestText(plan.simulation.time_step_s) + " s, now " + ShortestText(step_s) +
                     " s): plan again");
  }
  return plan;
}

}  // namespace ringtoss::shell
