#pragma once
// What the planning suites share: domains from configs/planning, decisions by name, and a chance
// that takes the outcomes a test prescribes.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "planning/DomainReader.h"
#include "planning/RapSimulator.h"

namespace relact::internal::testing {

/// What a `relact` command printed (stdout and stderr together) and its exit status.
struct CommandOutput {
  int status;
  std::string text;
};

/// Runs `relact ARGUMENTS` (the binary of this build) and waits for it.
inline CommandOutput runRelact(const std::string& arguments) {
  std::string command = std::string(RELACT_BINARY) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::string text;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) text += buffer.data();
  int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

inline std::shared_ptr<Domain> domainFile(const std::string& name) {
  return std::make_shared<Domain>(loadDomain(std::string(RELACT_SOURCE_DIR) + "/configs/planning/" + name));
}

inline std::vector<std::string> names(const RapSimulator& sim, const std::vector<Decision>& ds) {
  std::vector<std::string> out;
  for (const Decision& d : ds) out.push_back(sim.decisionName(d));
  return out;
}

inline Decision byName(const RapSimulator& sim, const std::vector<Decision>& ds,
                       const std::string& name) {
  for (const Decision& d : ds)
    if (sim.decisionName(d) == name) return d;
  FAIL("no decision '" << name << "'");
  return {};
}

/// Outcome indices in the order the test gives them; fixed durations.
class ScriptedOutcomes : public Chance {
 public:
  explicit ScriptedOutcomes(std::vector<std::uint32_t> outcomes) : outcomes_(std::move(outcomes)) {}
  std::uint32_t choose(const std::vector<double>&) override {
    REQUIRE_MESSAGE(next_ < outcomes_.size(), "more stochastic outcomes than the test scripted");
    return outcomes_[next_++];
  }
  double duration(const DurationModel&, double mean) override { return mean; }
  bool allUsed() const { return next_ == outcomes_.size(); }

 private:
  std::vector<std::uint32_t> outcomes_;
  std::size_t next_ = 0;
};

}  // namespace relact::internal::testing
