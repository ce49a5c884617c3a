#include "FuzzEntries.h"

#include <relact/ActivityException.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string_view>

#include "TrajectoryReader.h"
#include "common/InputError.h"
#include "core/Kernel.h"
#include "core/Scenario.h"
#include "komo/Specs.h"
#include "planning/DomainReader.h"
#include "planning/RapSimulator.h"
#include "relational/FactParser.h"
#include "relational/ForwardChainer.h"
#include "relational/RelationalState.h"
#include "relational/RuleParser.h"
#include "world/SimWorld.h"
#include "world/UrdfRobot.h"

namespace relact::internal::fuzz {
namespace fs = std::filesystem;

namespace {

// The files the entries write their input to, in the folder setUp() prepares.
struct Files {
  std::string scenario, urdf, trajectory, cache;
};
Files g_files;

/// Stops the process with a message the fuzzer prints with its crash report.
[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "relact fuzz finding: %s\n", what.c_str());
  std::abort();
}

/// The contract for bad input: one line, naming the file first.
void checkMessage(const std::string& message, const std::string& file) {
  if (message.find('\n') != std::string::npos || message.find('\r') != std::string::npos)
    finding("the error message spans several lines: " + message);
  if (message.compare(0, file.size(), file) != 0)
    finding("the error message does not start with the file '" + file + "': " + message);
}

std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

void writeFile(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (!out) finding("cannot write " + path);
  if (size > 0 && std::fwrite(data, 1, size, out) != size) finding("cannot write " + path);
  std::fclose(out);
}

/// A few facts for rules to match against, so chaining has something to do.
void seedState(RelationalState& state) {
  for (const char* f : {"(block a)", "(block b)", "(on a b)", "(on b table)", "(clear a)",
                        "(inhandNil)", "(goal a b)", "(conv KOMO)", "(moveerr runTrajectory)"})
    state.apply(parseFact(f));
}

void chain(RuleSet rules) {
  RelationalState state;
  seedState(state);
  for (const Fact& f : rules.facts()) state.apply(f);
  ForwardChainer chainer(std::move(rules), 50);
  chainer.run(state);
}

/// YAML from memory, a syntax error reported the way YamlReader::loadFile reports it.
YAML::Node loadYaml(std::string_view yaml, const std::string& file) {
  try {
    return YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg);
  }
}

}  // namespace

void setUp(const std::string& configsDir) {
  if (!g_files.scenario.empty()) return;
  std::string pattern = (fs::temp_directory_path() / "relact-fuzz-XXXXXX").string();
  if (!mkdtemp(pattern.data())) finding("cannot create a temporary folder");
  const fs::path root(pattern);
  fs::create_directories(root / "configs" / "fuzz");
  for (const char* sub : {"robots", "komo", "relational", "experiment", "examples"})
    if (fs::exists(fs::path(configsDir) / sub))
      fs::create_directory_symlink(fs::absolute(fs::path(configsDir) / sub),
                                   root / "configs" / sub);
  g_files.scenario = (root / "configs" / "fuzz" / "scenario.yaml").string();
  g_files.urdf = (root / "configs" / "fuzz" / "robot.urdf").string();
  g_files.trajectory = (root / "configs" / "fuzz" / "trajectory.dat").string();
  g_files.cache = (root / "plugin-cache").string();
  // The folder goes when the process ends normally; a crashing run leaves it for inspection.
  static const std::string cleanup = root.string();
  std::atexit([] {
    std::error_code ignored;
    fs::remove_all(cleanup, ignored);
  });
}

int factText(const std::uint8_t* data, std::size_t size) {
  const std::string file = "fuzz.facts";
  std::vector<Fact> facts;
  try {
    facts = parseFacts(text(data, size), file);
  } catch (const InputError& e) {
    checkMessage(e.what(), file);
    return 0;
  }
  // The fact syntax promises: printing a parsed fact and parsing it again gives the same fact.
  for (const Fact& f : facts) {
    const std::string printed = toString(f);
    Fact again;
    try {
      again = parseFact(printed);
    } catch (const InputError& e) {
      finding("a printed fact does not parse: " + printed + ": " + e.what());
    }
    if (toString(again) != printed) finding("round trip changes " + printed);
  }
  return 0;
}

int rulesYaml(const std::uint8_t* data, std::size_t size) {
  const std::string file = "fuzz-rules.yaml";
  try {
    YAML::Node root = loadYaml(text(data, size), file);
    // A whole scenario's `rules:` or the list itself.
    YAML::Node rules = root.IsMap() && root["rules"] ? root["rules"] : root;
    chain(parseRulesYaml(rules, file));
  } catch (const InputError& e) {
    checkMessage(e.what(), file);
  }
  return 0;
}

int rulesOriginal(const std::uint8_t* data, std::size_t size) {
  const std::string file = "fuzz.g";
  try {
    chain(parseRuleText(text(data, size), file));
  } catch (const InputError& e) {
    checkMessage(e.what(), file);
  }
  return 0;
}

int scenario(const std::uint8_t* data, std::size_t size) {
  writeFile(g_files.scenario, data, size);
  try {
    Scenario s = loadScenario(g_files.scenario);
    // Plugin folders are code the user chose to run; the fuzzer must not dlopen what it names.
    s.pluginPaths.clear();
    // Keep each input short: chaining is bounded as in a run, but a mutated bound may be huge.
    s.kernel.maxChainIterations = std::min(s.kernel.maxChainIterations, 100);
    KernelOptions options;
    options.loadBundledPlugins = false;
    options.logStream = nullptr;
    options.cacheDir = g_files.cache;
    Kernel kernel(options);
    kernel.load(s);
  } catch (const InputError& e) {
    // The scenario, or a file it names (a URDF, a rule file): always a path first.
    checkMessage(e.what(), "/");
  }
  return 0;
}

int urdf(const std::uint8_t* data, std::size_t size) {
  writeFile(g_files.urdf, data, size);
  try {
    WorldSpec spec;
    spec.scenarioFile = g_files.scenario;
    spec.robot.emplace();
    spec.robot->urdfPath = g_files.urdf;
    spec.robot->where = {g_files.scenario, 1, 1};
    spec.robot->q0Where = spec.robot->where;
    std::unique_ptr<SimWorld> world = SimWorld::create(spec);
    world->advanceTo(0.002);  // two driver steps: the model must also integrate
  } catch (const InputError& e) {
    // The URDF's own problems name the URDF; q0 and frames name the scenario.
    const std::string message = e.what();
    checkMessage(message, message.rfind(g_files.urdf, 0) == 0 ? g_files.urdf : g_files.scenario);
  }
  return 0;
}

int komoSpecs(const std::uint8_t* data, std::size_t size) {
  const std::string file = "fuzz-specs.yaml";
  try {
    komo::parseSpecs(std::string(text(data, size)), file);
  } catch (const komo::SpecsError& e) {
    checkMessage(e.what(), file);
  }
  return 0;
}

int trajectory(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> joints = {"joint1", "joint2", "joint3", "joint4",
                                                  "joint5", "joint6", "joint7"};
  writeFile(g_files.trajectory, data, size);
  try {
    runtrajectory::Trajectory t = runtrajectory::readTrajectory(g_files.trajectory, joints);
    Eigen::VectorXd q, qdot;
    for (double s : {-1.0, 0.0, 0.5 * t.duration(), t.duration(), t.duration() + 1.0})
      t.sample(s, q, qdot);
  } catch (const relact::FileException& e) {
    checkMessage(e.what(), g_files.trajectory);
  }
  return 0;
}

int planningDomain(const std::uint8_t* data, std::size_t size) {
  const std::string file = "fuzz-domain.g";
  std::shared_ptr<const Domain> domain;
  try {
    domain = std::make_shared<const Domain>(parseDomain(text(data, size), file));
  } catch (const InputError& e) {
    checkMessage(e.what(), file);
    return 0;
  }
  // A domain that reads must also simulate: a short seeded episode, the first decision each step.
  try {
    RapSimulator simulator(domain);
    Random random(1);
    RandomChance chance(random);
    PlanningState state = simulator.initialState(chance);
    std::vector<Decision> decisions;
    simulator.decisions(state, decisions);
    for (int step = 0; step < 20 && !decisions.empty(); ++step) {
      const Decision chosen = decisions[random.next() % decisions.size()];
      if (simulator.step(state, chosen, chance, step, decisions).terminal) break;
    }
  } catch (const std::runtime_error& e) {
    // The one documented run-time refusal: world rules that never reach a fixpoint.
    if (std::string(e.what()).find("found no fixpoint") == std::string::npos)
      finding(std::string("the simulator threw: ") + e.what());
  }
  return 0;
}

Entry entryNamed(const std::string& target) {
  static const std::map<std::string, Entry> entries = {
      {"fact_text", factText},
      {"rules_yaml", rulesYaml},
      {"rules_original", rulesOriginal},
      {"scenario", scenario},
      {"urdf", urdf},
      {"komo_specs", komoSpecs},
      {"trajectory", trajectory},
      {"planning_domain", planningDomain},
  };
  auto it = entries.find(target);
  return it == entries.end() ? nullptr : it->second;
}

}  // namespace relact::internal::fuzz
