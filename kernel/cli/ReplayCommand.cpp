#include "cli/ReplayCommand.h"

#include <cstdio>

#include "cli/ScenarioOptions.h"
#include "record/McapReader.h"
#include "record/RunReplay.h"

namespace relact::internal {

namespace {

double timeArgument(const CommandLine& cl, double end) {
  std::string at = cl.value("at", "end");
  if (at == "end") return end;
  try {
    std::size_t used = 0;
    double t = std::stod(at, &used);
    if (used == at.size() && t >= 0) return t;
  } catch (const std::exception&) {
  }
  throw UsageError("--at needs a time in seconds (>= 0) or 'end', not '" + at + "'");
}

}  // namespace

int replayCommand(const CommandLine& cl) {
  if (cl.positional.size() != 1) throw UsageError("'replay' needs exactly one FILE.mcap");
  return reportingErrors([&] {
    McapReader reader(cl.positional.front());
    RunReplay replay(reader);
    ReplayState state = replay.at(timeArgument(cl, replay.endTime()));
    if (reader.truncated())
      std::fprintf(stderr, "relact: %s ends before its footer (the run was killed); replaying "
                           "up to its last complete chunk\n", reader.path().c_str());
    if (cl.hasSwitch("json"))
      std::printf("%s\n", toJson(state).c_str());
    else
      std::fputs(toText(state).c_str(), stdout);
    return 0;
  });
}

}  // namespace relact::internal
