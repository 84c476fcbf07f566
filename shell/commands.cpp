#include "shell/commands.h"

namespace ringtoss::shell {

CommandTable BuildCommandTable() {
  CommandTable table;
  RegisterBasicCommands(table);
  RegisterSceneCommands(table);
  RegisterShowCommands(table);
  RegisterKinematicsCommands(table);
  RegisterPhysicsCommands(table);
  RegisterIkCommands(table);
  RegisterPlanCommands(table);
  RegisterSlipCommands(table);
  RegisterPlotCommands(table);
  RegisterEnvelopeCommands(table);
  RegisterExperimentCommands(table);
  RegisterCollisionCommands(table);
  RegisterExportCommands(table);
  return table;
}

}  // namespace ringtoss::shell
