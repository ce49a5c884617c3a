// The CAM termination schemes (thesis §2.5) written as RAP domains in configs/planning:
// a1 (1 s) and a2 (3 s) start together; a3 (2 s) may start once a1 has ended.
#include "PlanningTestSupport.h"

using namespace relact::internal;
using namespace relact::internal::testing;

namespace {

struct Run {
  explicit Run(const std::string& file) : sim(domainFile(file)), chance({}) {
    state = sim.initialState(chance);
    sim.decisions(state, decisions);
  }
  StepResult take(const std::string& name) {
    std::vector<Decision> next;
    StepResult r = sim.step(state, byName(sim, decisions, name), chance, taken++, next);
    decisions = next;
    time += r.duration;
    return r;
  }
  std::vector<std::string> offered() const { return names(sim, decisions); }
  std::string facts() const { return sim.stateText(state); }

  RapSimulator sim;
  ScriptedOutcomes chance;
  PlanningState state;
  std::vector<Decision> decisions;
  double time = 0;
  int taken = 0;
};

}  // namespace

TEST_SUITE("planning.cam") {
  TEST_CASE("T_any: the first termination ends every running action") {
    Run run("cam_any.g");
    run.take("start_a1");
    run.take("start_a2");
    run.take("WAIT");
    CHECK(run.time == 1);
    CHECK(run.facts().find("(a2)") == std::string::npos);  // a2 was cut with a1's end
    CHECK(run.facts().find("(cut a2)") != std::string::npos);
    CHECK(run.facts().find("(ended a1)") != std::string::npos);
    // Nothing runs, so no WAIT; the cut a2 may start again.
    CHECK(run.offered() == std::vector<std::string>{"start_a2", "start_a3"});
    run.take("start_a3");
    StepResult r = run.take("WAIT");
    CHECK(run.time == 3);
    CHECK(r.success);
  }

  TEST_CASE("T_continue: the others go on, and a new action may start beside them") {
    Run run("cam_continue.g");
    run.take("start_a1");
    run.take("start_a2");
    run.take("WAIT");
    CHECK(run.time == 1);
    CHECK(run.facts().find("(a2)=2") != std::string::npos);  // a2 still runs, 2 s to go
    CHECK(run.offered() == std::vector<std::string>{"start_a3", "WAIT"});
    run.take("start_a3");
    run.take("WAIT");  // a3 (2 s) and a2 (2 s left) end together
    CHECK(run.time == 3);
    CHECK(run.facts().find("(QUIT)") != std::string::npos);
  }

  TEST_CASE("T_all: blocked keeps new actions from starting until all have ended") {
    Run run("cam_all.g");
    run.take("start_a1");
    run.take("start_a2");
    run.take("WAIT");
    CHECK(run.time == 1);
    CHECK(run.facts().find("(blocked)") != std::string::npos);
    CHECK(run.offered() == std::vector<std::string>{"WAIT"});  // a3 may not start yet
    run.take("WAIT");
    CHECK(run.time == 3);
    CHECK(run.facts().find("(blocked)") == std::string::npos);
    CHECK(run.offered() == std::vector<std::string>{"start_a3"});
    run.take("start_a3");
    StepResult r = run.take("WAIT");
    CHECK(run.time == 5);
    CHECK(r.success);
  }
}
