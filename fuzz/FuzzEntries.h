#pragma once
// One entry point per input kind a user hands relact. The libFuzzer targets (fuzz/targets) and
// the corpus replay test of the normal build both call these, so a crash found once is replayed
// by every build afterwards.
//
// Each entry feeds `data` to the real reader the way `relact run` does (through a file where the
// reader takes a path) and accepts exactly the documented failure: an InputError-like exception
// whose message is one line starting with the file name. Anything else -- a crash, a sanitizer
// report, another exception type, a message over several lines or without the file -- aborts,
// and the fuzzer reports it.
#include <cstddef>
#include <cstdint>
#include <string>

namespace relact::internal::fuzz {

/// Where scenarios and URDFs are written: a temporary folder holding `configs/<x>` links to the
/// source tree's configs, so a scenario in `configs/fuzz/` finds `../robots/arm7.urdf` and
/// `../komo/reach_objA.yaml` like the shipped ones. Call once before the entries; `configsDir`
/// is the source tree's configs/ folder.
void setUp(const std::string& configsDir);

int factText(const std::uint8_t* data, std::size_t size);       ///< parseFacts + round trip
int rulesYaml(const std::uint8_t* data, std::size_t size);      ///< parseRulesYaml + chaining
int rulesOriginal(const std::uint8_t* data, std::size_t size);  ///< parseRuleText + chaining
int scenario(const std::uint8_t* data, std::size_t size);       ///< loadScenario + Kernel::load
int urdf(const std::uint8_t* data, std::size_t size);           ///< URDF -> SimWorld
int komoSpecs(const std::uint8_t* data, std::size_t size);      ///< komo::parseSpecs
int trajectory(const std::uint8_t* data, std::size_t size);     ///< readTrajectory + sample
int planningDomain(const std::uint8_t* data, std::size_t size); ///< parseDomain + a few steps

/// The entry of a target by its name (fact_text, rules_yaml, ...); nullptr if there is none.
using Entry = int (*)(const std::uint8_t*, std::size_t);
Entry entryNamed(const std::string& target);

}  // namespace relact::internal::fuzz
