// The relact command: a thin front on the kernel library.
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "cli/Commands.h"
#include "cli/CommandLine.h"
#include "cli/NewActivityCommand.h"
#include "cli/PlanCommand.h"
#include "cli/ReplayCommand.h"
#include "cli/ShellCommand.h"
#include "cli/ViewCommand.h"

namespace {

const char* kUsage =
    "usage:\n"
    "  relact run SCENARIO.yaml [--clock realtime|lockstep] [--timeout S] [--events FILE.jsonl]\n"
    "                           [--final-state FILE] [--plugin-path DIR]... [--out DIR] [--quiet]\n"
    "                           [--no-watch]   (default: reload a plugin when its file changes;\n"
    "                                           SIGHUP reloads every plugin)\n"
    "                           [--hide PATTERN]... [--show PATTERN]...\n"
    "                                          (leave matching changes out of the timeline,\n"
    "                                           e.g. --hide '(pose _)'; --show: print anyway)\n"
    "                           [--isolate TYPE]... [--isolate-all]   (run activity types in\n"
    "                                           worker processes: docs/isolation.md)\n"
    "                           [--record FILE.mcap | --no-record]  (default with --out:\n"
    "                                           OUT/run.mcap; docs/viewer.md)\n"
    "                           [--realtime-priority P]  (realtime clock: SCHED_FIFO priority,\n"
    "                                           default 80, 0 = normal scheduler; docs/realtime.md)\n"
    "  relact check SCENARIO.yaml [--plugin-path DIR]...   validate only\n"
    "  relact plugins [--plugin-path DIR]...               list activity types and their files\n"
    "  relact shell SCENARIO.yaml [--clock realtime|lockstep] [--timeout S] [--events FILE.jsonl]\n"
    "                             [--plugin-path DIR]... [--out DIR] [--no-watch]\n"
    "                                                      run it and type facts (docs/shell.md)\n"
    "  relact new-activity NAME [--threaded] [--dir DIR]   a new plugin folder from the template\n"
    "  relact plan DOMAIN.g [--solver mcts|mc|exact] [--episodes N] [--seed S]\n"
    "                       [--budget-ms B | --rollouts R] [--trace] [--json]\n"
    "                                                      simulate episodes (docs/planning.md)\n"
    "  relact replay FILE.mcap [--at T|end] [--json]       the facts and joints of a recording at T\n"
    "  relact view FILE.mcap [--port N]                    the recording in a browser (127.0.0.1)\n"
    "  relact view --live SCENARIO.yaml [run flags] [--port N]   run it and watch it live\n"
    "exit codes: 0 goal reached (or nothing left to do); 1 a fail fact or timeout;\n"
    "            2 invalid input; 130 interrupted\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace relact::internal;
  if (argc >= 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "help") == 0)) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  try {
    CommandLine cl = parseCommandLine(
        argc, argv,
        {"clock", "timeout", "events", "final-state", "plugin-path", "out", "dir", "hide", "show",
         "solver", "episodes", "seed", "budget-ms", "rollouts", "isolate", "record", "at", "port",
         "realtime-priority"},
        {"quiet", "threaded", "no-watch", "trace", "json", "isolate-all", "no-record", "live"});
    if (cl.command == "run") return runCommand(cl);
    if (cl.command == "check") return checkCommand(cl);
    if (cl.command == "plugins") return pluginsCommand(cl);
    if (cl.command == "shell") return shellCommand(cl);
    if (cl.command == "new-activity") return newActivityCommand(cl);
    if (cl.command == "plan") return planCommand(cl);
    if (cl.command == "replay") return replayCommand(cl);
    if (cl.command == "view") return viewCommand(cl);
    throw UsageError("unknown command '" + cl.command + "'");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "relact: %s\n%s", e.what(), kUsage);
    return 2;
  }
}
