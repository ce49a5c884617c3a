// The example of docs/planning.md, read from the page itself, so the documentation cannot drift
// from what the reader and the solvers do.
#include <cmath>
#include <fstream>

#include "PlanningTestSupport.h"
#include "planning/ExactSolver.h"

using namespace relact::internal;
using namespace relact::internal::testing;

namespace {

std::string fencedBlock(const std::string& path, const std::string& tag) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "cannot open " << path);
  std::string line, body;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!inside && line == "```" + tag) {
      inside = true;
    } else if (inside && line == "```") {
      return body;
    } else if (inside) {
      body += line + "\n";
    }
  }
  FAIL("no ```" << tag << " block in " << path);
  return body;
}

}  // namespace

TEST_SUITE("planning.simulator") {
  TEST_CASE("the example of docs/planning.md has the optimal value the page states") {
    std::string path = std::string(RELACT_SOURCE_DIR) + "/docs/planning.md";
    auto domain = std::make_shared<Domain>(parseDomain(fencedBlock(path, "planning-example"), path));
    RapSimulator sim(domain);
    ScriptedOutcomes none({});
    PlanningState start = sim.initialState(none);
    ExactSolver exact(sim);
    double value = exact.value(start, 0);
    CHECK(value == doctest::Approx(6.3 / (1 - 0.2 * std::pow(0.9, 1.5))));
    CHECK(value == doctest::Approx(7.5974).epsilon(1e-4));
    std::vector<Decision> ds;
    sim.decisions(start, ds);
    CHECK(exact.decisionValues(start, 0, ds)[1] == doctest::Approx(5.8));
  }
}
