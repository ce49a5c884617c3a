// The KOMO activity (docs/komo.md): plans a trajectory from the robot's current configuration on a
// worker thread and writes it to the trajectory file.
//   (KOMO){ specs="komo/reach_objA.yaml" }
// FILEERR: specs missing or invalid; ERROR: start in collision, infeasible, target missed, NaN;
// set-ups that will likely end in contact are logged as warnings before the first iteration;
// CONV: trajectory written; ABORT: interrupted (the interrupt handler sets it).
#include <relact/sdk.h>

#include <cstdio>

#include "komo/ProblemChecks.h"
#include "komo/Solver.h"
#include "komo/Specs.h"
#include "komo/TrajectoryFile.h"

namespace {

using namespace relact;

struct KOMO : ThreadedActivity {
  void open() override {
    const komo::Specs specs = readSpecs();
    Robot& r = robot();
    const KinematicModel& model = r.model();
    const RobotState start = r.state();
    std::vector<ObjectInfo> objects = world().objects();
    if (const auto floor = world().floor()) objects.push_back(*floor);  // "floor" in specs
    std::unique_ptr<komo::Problem> problem;
    try {
      problem = std::make_unique<komo::Problem>(specs, model, start.q, objects, start.basePose);
    } catch (const komo::SpecsError& e) {
      throw FileException(e.what());
    }
    for (const std::string& warning : komo::problemWarnings(*problem, objects))
      log("KOMO: " + warning, LogLevel::Warning);
    const komo::Result result = komo::solve(
        *problem, specs.solver, [this](const komo::IterationLog& it) { logIteration(it); },
        [this] { return stopRequested(); });
    if (result.status == komo::Status::Stopped) return;  // the interrupt handler set ABORT
    const std::string reason = komo::rejectionReason(*problem, specs.solver, result);
    if (!reason.empty()) throw ActivityException("KOMO: " + reason);
    const std::string path = outputPath(specs.output);
    try {
      komo::writeTrajectory(path, model.jointNames(), result.trajectory, problem->tau);
    } catch (const std::exception& e) {
      throw FileException(std::string("KOMO: ") + e.what());
    }
    log(summary(result, path));
    finishWith(CONV);  // an interrupt that came while the file was written keeps its ABORT
  }

  void configure() override {
    // Its parameters name the specs file: a wrong one is a file error, as a missing file is.
    if (auto e = paramCheckError("KOMO", params, {{"specs", ParamType::String}}); !e.empty())
      throw FileException(e);
  }

  komo::Specs readSpecs() {
    auto name = params.string("specs");
    if (!name) throw FileException("KOMO: parameter specs=\"FILE\" missing");
    try {
      return komo::loadSpecs(inputPath(*name));
    } catch (const komo::SpecsError& e) {
      throw FileException(e.what());
    }
  }

  void logIteration(const komo::IterationLog& it) {
    char line[160];
    std::snprintf(line, sizeof line,
                  "KOMO iteration %d (AL round %d): cost %.6g, max violation %.3g, damping %.2g%s",
                  it.iteration, it.outer, it.cost, it.maxViolation, it.damping,
                  it.accepted ? "" : " (rejected)");
    log(line, LogLevel::Debug);
  }

  static std::string summary(const komo::Result& r, const std::string& path) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "KOMO: %s after %d iterations in %.1f ms, cost %.6g, max violation %.3g; wrote ",
                  komo::statusName(r.status), r.iterations, 1e3 * r.seconds, r.cost,
                  r.maxViolation);
    return line + path;
  }
};

}  // namespace

RELACT_REGISTER_ACTIVITY(KOMO, "KOMO")
