// Benchmarks of the relational machine (issue 2):
//  (a) transitive closure over a chain of N nodes, side by side with CLIPS in the same run;
//  (b) one fact added and removed, with a chaining run after each, in a state of 100 000 facts
//      where no rule matches;
//  (c) the closure again, also reading every change event's text and predicate (as the kernel
//      does);
//  (d) whole processes, relact and CLIPS alternating, on N facts: loading a fact file (original
//      format; YAML, a scenario's facts list), a sequential retract-and-assert chain of N rule
//      firings, a three-way join, a join with negation (wall time and peak resident memory of
//      each process, from wait4's rusage, as /usr/bin/time -v reports them).
// Usage: relational_bench [--repeats R] [--sizes 100,200,500,1000] [--chains 100000,1000000]
//                         [--workloads load,yaml,chain,join3,negjoin]
//                         [--processes-only] [--no-clips] [--clips PATH]
// Pin it for stable numbers: taskset -c 0 relational_bench
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "core/Scenario.h"
#include "relational/FactFileLoader.h"
#include "relational/FactParser.h"
#include "relational/ForwardChainer.h"
#include "relational/RuleParser.h"

// ---- A counting allocator: live heap bytes of this process ---------------------------------

namespace {
std::atomic<long long> liveBytes{0};
// Counting costs a malloc_usable_size per call: it is on only in the (untimed) memory passes,
// which allocate and free everything they count.
bool counting = false;
}  // namespace

void* operator new(std::size_t size) {
  void* p = std::malloc(size ? size : 1);
  if (!p) throw std::bad_alloc();
  if (counting)
    liveBytes.fetch_add(static_cast<long long>(malloc_usable_size(p)), std::memory_order_relaxed);
  return p;
}
void operator delete(void* p) noexcept {
  if (!p) return;
  if (counting)
    liveBytes.fetch_sub(static_cast<long long>(malloc_usable_size(p)), std::memory_order_relaxed);
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  operator delete(p);
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void operator delete[](void* p) noexcept {
  operator delete(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  operator delete(p);
}
// The store's large arrays are 2 MiB aligned (HugePageAllocator): count them too, by the size
// asked for (malloc_usable_size of an aligned block counts the untouched rest of its mapping).
namespace {
struct AlignedBlock {
  void* data;
  std::size_t size;
};
AlignedBlock alignedBlocks[4096];  // few and big: a plain array, no allocation while counting
std::size_t alignedBlockCount = 0;
}  // namespace

void* operator new(std::size_t size, std::align_val_t alignment) {
  auto align = static_cast<std::size_t>(alignment);
  std::size_t rounded = (size + align - 1) / align * align;
  void* p = std::aligned_alloc(align, rounded);
  if (!p) throw std::bad_alloc();
  if (counting) {
    if (alignedBlockCount == std::size(alignedBlocks)) {
      std::fprintf(stderr, "relational_bench: too many aligned blocks to count\n");
      std::abort();
    }
    alignedBlocks[alignedBlockCount++] = {p, rounded};
    liveBytes.fetch_add(static_cast<long long>(rounded), std::memory_order_relaxed);
  }
  return p;
}
void operator delete(void* p, std::align_val_t) noexcept {
  for (std::size_t i = 0; i < alignedBlockCount; ++i)
    if (alignedBlocks[i].data == p) {
      liveBytes.fetch_sub(static_cast<long long>(alignedBlocks[i].size), std::memory_order_relaxed);
      alignedBlocks[i] = alignedBlocks[--alignedBlockCount];
      break;
    }
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t alignment) noexcept {
  operator delete(p, alignment);
}

using namespace relact::internal;

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point from) {
  return std::chrono::duration<double>(Clock::now() - from).count();
}

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

const char* kClosureRules = R"(
Rule base { X, Y, { (edge X Y) } { (path X Y) } }
Rule step { X, Y, Z, { (path X Y) (edge Y Z) } { (path X Z) } }
)";

std::string node(int i) {
  return "n" + std::to_string(i);
}

struct Sample {
  double seconds = 0;      // the first run in a fresh process (cold heap)
  double warmSeconds = 0;  // a second run in the same process (heap already grown)
  double readSeconds = 0;  // a third run in the same process that also reads every event
  double facts = 0;        // facts in the state (or CLIPS's fact list) at the fixpoint
  double derived = 0;      // facts derived by the rules
  double bytesPerFact = 0;
};

/// Our chainer on the chain of n nodes: time of run() to the fixpoint, or (measureMemory) the
/// heap per fact at the fixpoint, with the change events drained as the scheduler does and
/// (readEvents) each event's fact read, as the kernel's publish() does.
Sample closureOurs(int n, bool measureMemory, bool readEvents = false) {
  counting = measureMemory;
  long long before = liveBytes.load();
  Sample sample;
  {
    RelationalState state;
    for (int i = 0; i < n; ++i) state.add(Fact{{"edge", node(i), node(i + 1)}, {}, {}, false});
    ForwardChainer chainer(parseRuleText(kClosureRules, "closure.g"), 1 << 30);
    state.takeChanges();
    auto start = Clock::now();
    ChainResult result = chainer.run(state);
    // The scheduler drains the change events every tick; their copies are part of the cost.
    std::vector<StateChange> changes = state.takeChanges();
    std::size_t events = changes.size(), symbols = 0;
    if (readEvents)  // what Kernel::publish and Kernel::react read of every event
      for (const StateChange& change : changes)
        if (change.fact.predicate() == "path" && change.fact.text().size() > 8) symbols += 3;
    changes = {};
    sample.seconds = seconds(start);
    sample.facts = static_cast<double>(state.size());
    sample.derived = result.firings;
    sample.bytesPerFact = static_cast<double>(liveBytes.load() - before) / sample.facts;
    if (!result.fixpoint || events != std::size_t(result.firings) ||
        (readEvents && symbols != 3 * events) ||
        state.size() != std::size_t(n) + std::size_t(n) * (n + 1) / 2) {
      std::fprintf(stderr, "closure: wrong result for n=%d: %zu facts\n", n, state.size());
      std::exit(1);
    }
  }
  counting = false;
  return sample;
}

/// closureOurs in a fresh process (this program with --single N), so that, like CLIPS, each
/// sample starts from a cold heap.
bool closureOursFresh(int n, Sample& sample) {
  std::string command = "/proc/" + std::to_string(getpid()) + "/exe --single " + std::to_string(n);
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return false;
  bool ok =
      std::fscanf(pipe, "TIME %lf WARM %lf READ %lf FACTS %lf DERIVED %lf", &sample.seconds,
                  &sample.warmSeconds, &sample.readSeconds, &sample.facts, &sample.derived) == 5;
  return pclose(pipe) == 0 && ok;
}

/// CLIPS on the same rules and facts; times only (run), with CLIPS's own (time) and (mem-used).
bool closureClips(const std::string& clips, int n, Sample& sample) {
  char path[] = "/tmp/relact-bench-XXXXXX.clp";
  int fd = mkstemps(path, 4);
  if (fd < 0) return false;
  close(fd);
  {
    std::ofstream out(path);
    out << "(defglobal ?*t0* = 0.0 ?*m0* = 0)\n"
           "(defrule base (edge ?x ?y) => (assert (path ?x ?y)))\n"
           "(defrule step (path ?x ?y) (edge ?y ?z) => (assert (path ?x ?z)))\n"
           "(deffacts chain\n";
    for (int i = 0; i < n; ++i) out << " (edge " << node(i) << " " << node(i + 1) << ")\n";
    out << ")\n(bind ?*m0* (mem-used))\n(reset)\n(bind ?*t0* (time))\n(run)\n"
           "(printout t \"TIME \" (- (time) ?*t0*) crlf)\n"
           "(printout t \"MEM \" (- (mem-used) ?*m0*) crlf)\n"
           "(printout t \"FACTS \" (length$ (get-fact-list)) crlf)\n"
           "(reset)\n(bind ?*t0* (time))\n(run)\n"
           "(printout t \"WARM \" (- (time) ?*t0*) crlf)\n(exit)\n";
  }
  std::string command = clips + " -f2 " + path + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return false;
  char line[512];
  double mem = 0;
  bool sawTime = false;
  while (std::fgets(line, sizeof line, pipe)) {
    std::istringstream in(line);
    std::string key;
    in >> key;
    if (key == "TIME") sawTime = static_cast<bool>(in >> sample.seconds);
    if (key == "MEM") in >> mem;
    if (key == "FACTS") in >> sample.facts;
    if (key == "WARM") in >> sample.warmSeconds;
  }
  pclose(pipe);
  std::remove(path);
  sample.derived = sample.facts - n;
  sample.bytesPerFact = sample.facts > 0 ? mem / sample.facts : 0;
  return sawTime && sample.facts > 0;
}

void benchClosure(const std::vector<int>& sizes, int repeats, const std::string& clips,
                  bool useClips) {
  std::printf(
      "\n(a) transitive closure over a chain of N nodes: time of the run to the fixpoint"
      " (median of %d, alternating, each a fresh process)\n",
      repeats);
  std::printf("cold: first run in a fresh process; warm: a second run in the same process\n");
  std::printf("%6s %9s | %9s %9s %10s %7s | %9s %9s %10s %7s | %7s %7s %6s\n", "N", "facts",
              "relact s", "warm s", "derived/s", "B/fact", "CLIPS s", "warm s", "derived/s",
              "B/fact", "cold x", "warm x", "mem x");
  struct ReadRow {
    int n;
    double ours, clipsWarm;
  };
  std::vector<ReadRow> readRows;
  for (int n : sizes) {
    std::vector<double> ours, theirs, oursWarm, theirsWarm, oursRead;
    Sample lastOurs, lastClips;
    bool clipsOk = useClips;
    double bytesPerFact = closureOurs(n, true).bytesPerFact;
    for (int r = 0; r < repeats; ++r) {
      if (!closureOursFresh(n, lastOurs)) {
        std::fprintf(stderr, "closure: the child run for n=%d failed\n", n);
        std::exit(1);
      }
      lastOurs.bytesPerFact = bytesPerFact;
      ours.push_back(lastOurs.seconds);
      oursWarm.push_back(lastOurs.warmSeconds);
      oursRead.push_back(lastOurs.readSeconds);
      if (clipsOk && (clipsOk = closureClips(clips, n, lastClips))) {
        theirs.push_back(lastClips.seconds);
        theirsWarm.push_back(lastClips.warmSeconds);
      }
    }
    double t = median(ours), tw = median(oursWarm);
    std::printf("%6d %9.0f | %9.4f %9.4f %10.0f %7.0f |", n, lastOurs.facts, t, tw,
                lastOurs.derived / t, lastOurs.bytesPerFact);
    if (clipsOk) {
      double c = median(theirs), cw = median(theirsWarm);
      std::printf(" %9.4f %9.4f %10.0f %7.0f | %6.1fx %6.1fx %5.1fx\n", c, cw,
                  lastClips.derived / c, lastClips.bytesPerFact, c / t, cw / tw,
                  lastClips.bytesPerFact / lastOurs.bytesPerFact);
      readRows.push_back({n, median(oursRead), cw});
    } else {
      readRows.push_back({n, median(oursRead), 0});
      std::printf(" %9s %9s %10s %7s | %7s %7s %6s\n", "-", "-", "-", "-", "-", "-", "-");
    }
    std::fflush(stdout);
  }
  std::printf(
      "\n(c) the same, warm, also reading every change event's text and predicate (as "
      "Kernel::publish and react do, from the events' symbol ids)\n");
  std::printf("%6s | %14s | %13s | %7s\n", "N", "relact+read s", "CLIPS warm s", "warm x");
  for (const ReadRow& row : readRows) {
    std::printf("%6d | %14.4f |", row.n, row.ours);
    if (row.clipsWarm > 0)
      std::printf(" %13.4f | %6.1fx\n", row.clipsWarm, row.clipsWarm / row.ours);
    else
      std::printf(" %13s | %7s\n", "-", "-");
  }
  std::fflush(stdout);
}

void benchOneFact(int stateSize, int operations, int repeats) {
  std::printf(
      "\n(b) one fact added and removed, each followed by a chaining run, in a state of %d"
      " facts (rules loaded, none matches)\n",
      stateSize);
  RelationalState state;
  for (int i = 0; i < stateSize; ++i)
    state.add(
        Fact{{"item", "i" + std::to_string(i), "kind" + std::to_string(i % 100)}, {}, {}, false});
  RuleSet rules = parseRuleText(kClosureRules, "closure.g");
  rules.append(loadRuleFile(std::string(RELACT_SOURCE_DIR) + "/configs/relational/blocks.g"));
  ForwardChainer chainer(std::move(rules));
  chainer.run(state);  // the first run matches the whole state once
  state.takeChanges();
  std::vector<double> addMedians, removeMedians;
  for (int r = 0; r < repeats; ++r) {
    std::vector<double> adds, removes;
    for (int k = 0; k < operations; ++k) {
      Fact probe{{"probe", "p" + std::to_string(k % 64)}, {}, {}, false};
      auto start = Clock::now();
      state.add(probe);
      chainer.run(state);
      adds.push_back(seconds(start));
      start = Clock::now();
      state.remove(probe.symbols);
      chainer.run(state);
      removes.push_back(seconds(start));
      if (k % 256 == 0) state.takeChanges();
    }
    addMedians.push_back(median(adds));
    removeMedians.push_back(median(removes));
  }
  std::printf("%-28s %10.3f us\n%-28s %10.3f us\n", "add + run (median)", median(addMedians) * 1e6,
              "remove + run (median)", median(removeMedians) * 1e6);
}

// ---- (d) whole processes: fact files loaded, rule workloads run ------------------------------

/// One whole-process workload: a fact file of about n facts, the rules run on it (none: the load
/// alone), and what the state holds at the end.
struct Workload {
  const char* name;
  const char* rules;       // original format; "" loads the facts only
  const char* clipsRules;  // the same rules for CLIPS
  bool yaml;               // relact reads the facts from a scenario's `facts:` list
  void (*writeFacts)(std::ostream& out, int n);
  long (*factsAtEnd)(int n);
  long (*firings)(int n);
  bool yamlBlock = false;  // the `facts:` list as one `|` block of original-format facts
};

/// A chain of n `next` facts and a token at its start.
void chainFacts(std::ostream& out, int n) {
  for (int i = 0; i < n; ++i) out << "(next " << node(i) << " " << node(i + 1) << ")\n";
  out << "(at " << node(0) << ")\n";
}

/// n/3 independent paths p-q-r of three facts each.
void joinFacts(std::ostream& out, int n) {
  for (int i = 0; i < n / 3; ++i)
    out << "(p x" << i << " y" << i << ")\n(q y" << i << " z" << i << ")\n(r z" << i << " w" << i
        << ")\n";
}

/// n/2 facts (p xI yI) and, for every even I, (q yI): half of the p facts are blocked.
void negationFacts(std::ostream& out, int n) {
  for (int i = 0; i < n / 2; ++i) {
    out << "(p x" << i << " y" << i << ")\n";
    if (i % 2 == 0) out << "(q y" << i << ")\n";
  }
}

const Workload kWorkloads[] = {
    {"load", "", "", false, chainFacts, [](int n) { return n + 1L; }, [](int) { return 0L; }},
    {"yaml", "", "", true, chainFacts, [](int n) { return n + 1L; }, [](int) { return 0L; }},
    {"yamlblock", "", "", true, chainFacts, [](int n) { return n + 1L; }, [](int) { return 0L; },
     true},
    // A sequential retract-and-assert chain: n firings, each in its own chaining iteration.
    {"chain", "Rule walk { X, Y, { (at X) (next X Y) } { (at X)! (at Y) } }\n",
     "(defrule walk ?f <- (at ?x) (next ?x ?y) => (retract ?f) (assert (at ?y)))\n", false,
     chainFacts, [](int n) { return n + 1L; }, [](int n) { return static_cast<long>(n); }},
    // A three-way join: each path p-q-r derives one t.
    {"join3", "Rule join3 { X, Y, Z, W, { (p X Y) (q Y Z) (r Z W) } { (t X W) } }\n",
     "(defrule join3 (p ?x ?y) (q ?y ?z) (r ?z ?w) => (assert (t ?x ?w)))\n", false, joinFacts,
     [](int n) { return 4L * (n / 3); }, [](int n) { return n / 3L; }},
    // A join with negation: the p facts whose y has no q.
    {"negjoin", "Rule free { X, Y, { (p X Y) (q Y)! } { (free X) } }\n",
     "(defrule free (p ?x ?y) (not (q ?y)) => (assert (free ?x)))\n", false, negationFacts,
     [](int n) {
       long m = n / 2;
       return m + (m + 1) / 2 + m / 2;
     },
     [](int n) { return (n / 2L) / 2; }},
};

const Workload* findWorkload(const std::string& name) {
  for (const Workload& w : kWorkloads)
    if (name == w.name) return &w;
  return nullptr;
}

/// The workload's facts in the original format (also a CLIPS load-facts file) and, for a YAML
/// workload, as a scenario with the same facts.
std::string writeFactFile(const Workload& w, int n, bool yaml) {
  std::string path = "/tmp/relact-bench-" + std::string(w.name) + "-" + std::to_string(getpid()) +
                     "-" + std::to_string(n) + (yaml ? ".yaml" : ".facts");
  std::ofstream out(path);
  if (!yaml) {
    w.writeFacts(out, n);
    return path;
  }
  std::ostringstream facts;
  w.writeFacts(facts, n);
  std::istringstream lines(facts.str());
  out << "name: bench\nfacts:" << (w.yamlBlock ? " |" : "") << "\n";
  for (std::string line; std::getline(lines, line);)
    out << (w.yamlBlock ? "  " + line : "  - \"" + line + "\"") << "\n";
  return path;
}

/// Child mode: load the file into a state (as the kernel loads a scenario's facts) and run the
/// workload's rules with the default settings to their fixpoint.
int processMode(const std::string& name, const std::string& path) {
  const Workload* w = findWorkload(name);
  if (!w) return 2;
  RelationalState state;
  if (w->yaml) {
    const Scenario scenario = loadScenario(path);  // as the kernel: facts interned from text
    scenario.facts.applyTo(state);
  } else {
    applyFactFile(state, path);  // parsed and interned straight into the state
  }
  double firings = 0;
  if (*w->rules) {
    ForwardChainer chainer(parseRuleText(w->rules, std::string(w->name) + ".g"));
    ChainResult result = chainer.run(state);
    if (!result.fixpoint) {
      std::fprintf(stderr, "%s: %s\n", w->name, result.error.c_str());
      return 1;
    }
    firings = result.firings;
    state.takeChanges();
  }
  std::printf("FACTS %zu FIRINGS %.0f\n", state.size(), firings);
  return 0;
}

struct ProcessSample {
  double seconds = 0;
  double peakMb = 0;  // ru_maxrss
  std::string out;
};

/// Runs argv as a child process (it inherits this process's CPU pinning); false if it failed.
bool runProcess(const std::vector<std::string>& args, ProcessSample& sample) {
  int fds[2];
  if (pipe(fds) != 0) return false;
  auto start = Clock::now();
  pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    dup2(fds[1], 1);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(fds[1]);
  sample.out.clear();
  char buffer[4096];
  for (ssize_t got; (got = read(fds[0], buffer, sizeof buffer)) > 0;)
    sample.out.append(buffer, got);
  close(fds[0]);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return false;
  sample.seconds = seconds(start);
  sample.peakMb = usage.ru_maxrss / 1024.0;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/// A CLIPS script for the same work: load-facts, and the rules run to the end.
std::string writeClipsScript(const Workload& w, const std::string& factFile) {
  std::string path = factFile + "." + w.name + ".clp";
  std::ofstream out(path);
  out << w.clipsRules;
  out << "(load-facts \"" << factFile << "\")\n";
  if (*w.clipsRules) out << "(run)\n";
  out << "(printout t \"FACTS \" (length$ (get-fact-list)) crlf)\n(exit)\n";
  return path;
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  in >> one;
  return one;
}

void benchProcesses(const std::vector<int>& sizes, int repeats, const std::string& clips,
                    bool useClips, const std::vector<std::string>& only) {
  std::printf(
      "\n(d) whole processes (median of %d, alternating relact and CLIPS), each loading a fact "
      "file of N facts (yaml: relact reads them from a scenario's facts list, CLIPS from the "
      "original format) and running its rules with the default settings\n",
      repeats);
  std::printf("%8s %8s | %9s %8s | %9s %8s | %7s %6s | %s\n", "N", "work", "relact s", "peak MB",
              "CLIPS s", "peak MB", "time x", "mem x", "load avg");
  std::string self = "/proc/" + std::to_string(getpid()) + "/exe";
  if (char* resolved = realpath(self.c_str(), nullptr)) {  // the children run from /tmp paths too
    self = resolved;
    std::free(resolved);
  }
  for (int n : sizes) {
    for (const Workload& w : kWorkloads) {
      if (!only.empty() && std::find(only.begin(), only.end(), w.name) == only.end()) continue;
      const std::string file = writeFactFile(w, n, false);
      const std::string ourFile = w.yaml ? writeFactFile(w, n, true) : file;
      const std::string script = writeClipsScript(w, file);
      const std::string before = loadAverage();
      std::vector<double> ours, oursMb, theirs, theirsMb;
      bool clipsOk = useClips;
      for (int r = 0; r < repeats; ++r) {
        ProcessSample sample;
        if (!runProcess({self, "--process", w.name, ourFile}, sample) ||
            sample.out.find("FACTS " + std::to_string(w.factsAtEnd(n)) + " ") ==
                std::string::npos ||
            sample.out.find("FIRINGS " + std::to_string(w.firings(n))) == std::string::npos) {
          std::fprintf(stderr, "(d): the relact child for %s n=%d failed: %s\n", w.name, n,
                       sample.out.c_str());
          std::exit(1);
        }
        ours.push_back(sample.seconds);
        oursMb.push_back(sample.peakMb);
        if (clipsOk &&
            (clipsOk = runProcess({clips, "-f2", script}, sample) &&
                       // CLIPS 6.30 counts its (initial-fact) too
                       sample.out.find("FACTS " + std::to_string(w.factsAtEnd(n) + 1)) !=
                           std::string::npos)) {
          theirs.push_back(sample.seconds);
          theirsMb.push_back(sample.peakMb);
        }
      }
      std::remove(script.c_str());
      std::remove(file.c_str());
      if (ourFile != file) std::remove(ourFile.c_str());
      double t = median(ours), m = median(oursMb);
      std::printf("%8d %8s | %9.3f %8.1f |", n, w.name, t, m);
      if (clipsOk) {
        double c = median(theirs), cm = median(theirsMb);
        std::printf(" %9.3f %8.1f | %6.2fx %5.2fx |", c, cm, c / t, cm / m);
      } else {
        std::printf(" %9s %8s | %7s %6s |", "-", "-", "-", "-");
      }
      std::printf(" %s-%s\n", before.c_str(), loadAverage().c_str());
      std::fflush(stdout);
    }
  }
}

std::vector<int> parseSizes(const std::string& text) {
  std::vector<int> sizes;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) sizes.push_back(std::stoi(item));
  return sizes;
}

std::vector<std::string> parseNames(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) names.push_back(item);
  return names;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{100, 200, 500, 1000};
  std::vector<int> chains{100000, 1000000};
  int repeats = 5;
  std::string clips = "/usr/bin/clips";
  bool useClips = true, processesOnly = false;
  std::vector<std::string> workloads;  // of (d); empty: all
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--repeats" && i + 1 < argc)
      repeats = std::stoi(argv[++i]);
    else if (arg == "--sizes" && i + 1 < argc)
      sizes = parseSizes(argv[++i]);
    else if (arg == "--chains" && i + 1 < argc)
      chains = parseSizes(argv[++i]);
    else if (arg == "--process" && i + 2 < argc)  // a child of (d)
      return processMode(argv[i + 1], argv[i + 2]);
    else if (arg == "--workloads" && i + 1 < argc)
      workloads = parseNames(argv[++i]);
    else if (arg == "--clips" && i + 1 < argc)
      clips = argv[++i];
    else if (arg == "--processes-only")
      processesOnly = true;
    else if (arg == "--no-clips")
      useClips = false;
    else if (arg == "--single" && i + 1 < argc) {  // one timed closure, for closureOursFresh
      int n = std::stoi(argv[++i]);
      Sample sample = closureOurs(n, false);
      double warm = closureOurs(n, false).seconds;
      double read = closureOurs(n, false, true).seconds;
      std::printf("TIME %.9f WARM %.9f READ %.9f FACTS %.0f DERIVED %.0f\n", sample.seconds, warm,
                  read, sample.facts, sample.derived);
      return 0;
    } else {
      std::fprintf(stderr,
                   "usage: %s [--repeats R] [--sizes 100,200,500,1000] "
                   "[--chains 100000,1000000] [--workloads load,yaml,chain,join3,negjoin] "
                   "[--processes-only] [--no-clips] [--clips PATH]\n",
                   argv[0]);
      return 2;
    }
  }
  if (useClips && access(clips.c_str(), X_OK) != 0) {
    std::printf("CLIPS not found at %s: skipping the CLIPS columns (Debian package 'clips')\n",
                clips.c_str());
    useClips = false;
  }
  if (!processesOnly) {
    benchClosure(sizes, repeats, clips, useClips);
    benchOneFact(100000, 20000, repeats);
  }
  benchProcesses(chains, repeats, clips, useClips, workloads);
  return 0;
}
