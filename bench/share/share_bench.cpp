// Kernel-to-kernel fact sharing over loopback (docs/sharing.md), two processes:
//   latency     a fact added in kernel A (`(ping){ seq=N t0=T }`, T its wall time) until it
//               holds in kernel B (B's change listener, at B's tick boundary), one way;
//   throughput  N distinct facts `(item I){ v=I }` added in one tick of A until all hold in B.
// Both kernels tick in realtime at --rate Hz. Prints one line of JSON.
// Usage: share_bench [--rate HZ] [--pings N] [--items N]
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/Kernel.h"
#include "relational/FactParser.h"

namespace fs = std::filesystem;
using namespace relact::internal;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::unique_ptr<Kernel> kernel(const fs::path& dir, const std::string& name, double rate,
                               const std::string& share) {
  fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << "name: " << name << "\nkernel: { rate_hz: " << rate
                      << ", clock: realtime, timeout: 0 }\nshare: { domain: 7, " << share << " }\n";
  KernelOptions options;
  options.loadBundledPlugins = false;
  options.logStream = nullptr;
  auto k = std::make_unique<Kernel>(options);
  k->load(loadScenario(file.string()));
  return k;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

/// Kernel B: answers readiness, measures ping latency and item arrival; reports on `out`.
int receiver(const fs::path& dir, double rate, int items, std::FILE* out) {
  auto b = kernel(dir, "bench-b", rate,
                  "publish: [\"(ready)\", \"(received)\"], subscribe: [\"(ping)\", \"(item _)\", \"(done)\"]");
  std::vector<double> latencies;
  int itemsSeen = 0;
  double lastItem = 0;
  b->addListener([&](const FactEvent& e) {
    if (e.op != ChangeOp::Add) return;
    if (e.fact.rfind("(ping)", 0) == 0) {
      Fact f = parseFact(e.fact);
      latencies.push_back(now() - f.params.number("t0").value_or(0));
    } else if (e.fact.rfind("(item ", 0) == 0 && ++itemsSeen == items) {
      lastItem = now();
    }
  });
  b->addFact("(ready)");
  bool told = false;
  while (!b->isTrue("(done)")) {
    b->tick();
    if (itemsSeen == items && !told) b->addFact("(received)");
    told = told || itemsSeen == items;
  }
  std::fprintf(out, "%zu %.9f %d", latencies.size(), lastItem, itemsSeen);
  for (double l : latencies) std::fprintf(out, " %.9f", l);
  std::fprintf(out, "\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  double rate = 1000;
  int pings = 500, items = 2000;
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string flag = argv[i];
    if (flag == "--rate") rate = std::atof(argv[i + 1]);
    else if (flag == "--pings") pings = std::atoi(argv[i + 1]);
    else if (flag == "--items") items = std::atoi(argv[i + 1]);
  }
  fs::path dir = fs::temp_directory_path() / ("relact-share-bench-" + std::to_string(getpid()));
  fs::create_directories(dir);
  int pipeFds[2];
  if (pipe(pipeFds) != 0) return 2;
  pid_t child = fork();  // before any kernel or DDS thread exists
  if (child == 0) {
    close(pipeFds[0]);
    std::FILE* out = fdopen(pipeFds[1], "w");
    int rc = receiver(dir, rate, items, out);
    std::fclose(out);
    std::_Exit(rc);
  }
  close(pipeFds[1]);
  auto a = kernel(dir, "bench-a", rate,
                  "publish: [\"(ping)\", \"(item _)\", \"(done)\"], subscribe: [\"(ready)\", \"(received)\"]");
  while (!a->isTrue("(ready)")) a->tick();
  for (int i = 0; i < 50; ++i) a->tick();  // both directions matched and settled
  // One ping every 5 ticks, so that B takes each before the next replaces it (KEEP_LAST 1).
  for (int i = 0; i < pings; ++i) {
    a->addFact("(ping){ seq=" + std::to_string(i) + " t0=" + formatNumber(now()) + " }");
    for (int t = 0; t < 5; ++t) a->tick();
  }
  double itemsStart = now();
  for (int i = 0; i < items; ++i)
    a->addFact("(item i" + std::to_string(i) + "){ v=" + std::to_string(i) + " }");
  for (double end = now() + 10; now() < end && !a->isTrue("(received)");) a->tick();
  a->addFact("(done)");
  for (int t = 0; t < 0.2 * rate; ++t) a->tick();
  std::FILE* in = fdopen(pipeFds[0], "r");
  std::size_t received = 0;
  double lastItem = 0;
  int itemsSeen = 0;
  std::vector<double> latencies;
  if (std::fscanf(in, "%zu %lf %d", &received, &lastItem, &itemsSeen) == 3) {
    latencies.resize(received);
    for (double& l : latencies)
      if (std::fscanf(in, "%lf", &l) != 1) break;
  }
  int status = 0;
  waitpid(child, &status, 0);
  fs::remove_all(dir);
  if (latencies.size() < 20 || itemsSeen < items) {
    std::fprintf(stderr, "share_bench: B saw %zu pings and %d of %d items\n", latencies.size(),
                 itemsSeen, items);
    return 1;
  }
  latencies.erase(latencies.begin(), latencies.begin() + 10);  // warm-up
  std::printf("{\"rate_hz\": %g, \"pings\": %zu, \"latency_p50_us\": %.1f, "
              "\"latency_p99_us\": %.1f, \"items\": %d, \"facts_per_s\": %.0f}\n",
              rate, latencies.size(), percentile(latencies, 0.5) * 1e6,
              percentile(latencies, 0.99) * 1e6, items, items / (lastItem - itemsStart));
  return 0;
}
