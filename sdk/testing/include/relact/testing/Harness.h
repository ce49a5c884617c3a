#pragma once
// A real kernel for a plugin's own test suite: a scenario (YAML text), the plugin files under
// test, and lockstep ticks driven by the test. Standard library and SDK types only.
#include <memory>
#include <string>
#include <vector>

#include "relact/World.h"

// The library is built with hidden visibility; only the harness is its interface.
#define RELACT_TESTING_API __attribute__((visibility("default")))

namespace relact::testing {

struct HarnessOptions {
  /// Folder that relative paths in the scenario (and plugin parameters) start from.
  std::string baseDir;
  /// Folder that activities write outputs to; default: a fresh temporary folder.
  std::string outputDir;
  /// Also load the bundled plugins (Timer, KOMO, ...) of the build or installation that this
  /// harness library belongs to (or of RELACT_PLUGIN_PATH when set).
  bool loadBundledPlugins = false;
  /// Print the kernel's log to stderr.
  bool verbose = false;
};

class RELACT_TESTING_API Harness {
 public:
  /// Loads the scenario text (docs/scenario.md) with the given plugin files. Throws
  /// std::runtime_error with the kernel's message on invalid input or a refused plugin.
  explicit Harness(const std::string& scenarioYaml, std::vector<std::string> pluginFiles = {},
                   HarnessOptions options = {});
  ~Harness();
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  /// Adds a fact, or removes it with a trailing '!'; takes effect at the next tick.
  void fact(const std::string& text);
  bool isTrue(const std::string& text) const;
  std::vector<std::string> query(const std::string& pattern) const;
  /// Every fact, printed and sorted.
  std::vector<std::string> facts() const;

  void tick(int count = 1);
  /// Ticks for `seconds` of kernel time.
  void runFor(double seconds);
  /// Ticks until the fact holds; false after `timeoutSeconds` of kernel time.
  bool runUntil(const std::string& text, double timeoutSeconds);
  /// Starts the activity of `fact` and ticks until it reports error, fileerr or moveerr, or
  /// `seconds` of kernel time pass; returns that state fact's msg ("" when there is none) and
  /// removes the fact again. One line per case to test a plugin's parameter checks:
  ///   CHECK(h.startError("(Blink){ duraton=1 }").find("unknown parameter duraton") == 0 ...);
  std::string startError(const std::string& fact, double seconds = 1.0);
  /// Sends what Ctrl+C sends: interruptHandler(2) of every live activity, at the next tick.
  void interrupt();
  /// Hot reload (docs/hot-reload.md) of the plugin that provides activity type `name` (or whose
  /// file stem is `name`), ticking until it is done: its live instances are destroyed and built
  /// again from the file as it is now, for the same facts. False when the build was refused
  /// (see the (error plugin ...) fact) or it took longer than `wallSeconds`.
  bool reload(const std::string& name, double wallSeconds = 10.0);

  double time() const;
  /// "+ (conv Timer)" / "- (running Timer)" lines, in order, since the start.
  const std::vector<std::string>& timeline() const;
  /// The kernel's log lines (warnings, errors, activity messages), in order.
  std::vector<std::string> log() const;
  /// The simulated world, or nullptr when the scenario has none.
  World* world();
  const std::string& outputDir() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace relact::testing
