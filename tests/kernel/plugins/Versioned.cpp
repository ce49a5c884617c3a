// One plugin built twice (VERSIONED_BUILD=1 and 2) to watch a hot reload swap the code: each
// instance reports the build it runs in (built TYPE ARGS){ build=N }.
#include <relact/sdk.h>

#include <chrono>
#include <thread>

using namespace relact;

namespace {
std::string builtFact(const std::string& fact) {
  return "(built " + fact.substr(1, fact.size() - 2) +
         "){ build=" + std::to_string(VERSIONED_BUILD) + " }";
}
}  // namespace

struct Versioned : ActivityS {
  void configure() override { setFact(builtFact(fact)); }
};
RELACT_REGISTER_ACTIVITY(Versioned, "Versioned")

/// A worker that runs until asked to stop, or with `hang=S` ignores the request for S seconds.
struct VersionedWorker : ThreadedActivity {
  void open() override {
    setFact(builtFact(fact));
    double hang = params.numberOr("hang", 0.0);
    auto start = std::chrono::steady_clock::now();
    while (true) {
      double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (hang > 0 ? elapsed > hang : stopRequested()) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
};
RELACT_REGISTER_ACTIVITY(VersionedWorker, "VersionedWorker")
