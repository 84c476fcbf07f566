#pragma once
// Registration of the shell's commands, one function per group (one file each).
// A later command group adds its file and one line to BuildCommandTable().

#include "shell/command_table.h"

namespace ringtoss::shell {

void RegisterBasicCommands(CommandTable& table);       // help, echo, source, quit
void RegisterSceneCommands(CommandTable& table);       // load, set joint(s), set BODY pose
void RegisterShowCommands(CommandTable& table);        // show ...
void RegisterKinematicsCommands(CommandTable& table);  // fk, jacobian
void RegisterPhysicsCommands(CommandTable& table);     // step, run, reset, state, contacts, grip, follow, ...
void RegisterIkCommands(CommandTable& table);          // ik, diffik
void RegisterPlanCommands(CommandTable& table);        // plan ..., show plan, execute, toss, report, export ...
void RegisterSlipCommands(CommandTable& table);        // analyze slip, export slip
void RegisterPlotCommands(CommandTable& table);        // plot circle|flight|joints|reach|slip|sweep|trials, analyze reach
void RegisterEnvelopeCommands(CommandTable& table);    // analyze envelope
void RegisterExperimentCommands(CommandTable& table);  // sweep, trials
void RegisterCollisionCommands(CommandTable& table);   // show collisions
void RegisterExportCommands(CommandTable& table);      // export trajectory, export log, export replay

}  // namespace ringtoss::shell
