#include "core/RealtimeScheduling.h"

#include <fcntl.h>
#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define RELACT_UNDER_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define RELACT_UNDER_SANITIZER 1
#endif
#endif

namespace relact::internal {
namespace {

constexpr int kCapSysNice = 23;  // linux/capability.h
constexpr int kCapIpcLock = 14;
constexpr std::size_t kStackPrefault = 256 * 1024;
constexpr std::size_t kHeapPrefault = 8 * 1024 * 1024;
constexpr std::size_t kMmapThreshold = 16 * 1024 * 1024;

bool hasCapability(int capability) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("CapEff:", 0) == 0)
      return (std::strtoull(line.c_str() + 7, nullptr, 16) >> capability) & 1ULL;
  return false;
}

std::string limitText(int resource, const char* unit, rlim_t scale) {
  rlimit limit{};
  if (getrlimit(resource, &limit) != 0) return "unknown";
  if (limit.rlim_cur == RLIM_INFINITY) return "unlimited";
  return std::to_string(limit.rlim_cur / scale) + unit;
}

// The locked pages a process holds are counted per process: several kernels in one process
// (tests, a harness) share one lock.
std::mutex lockMutex;
int lockHolders = 0;

// Touches the stack the loop will use, so that its pages are present (and locked) before the
// first deadline instead of faulting in during a tick.
__attribute__((noinline)) void prefaultStack() {
  volatile char frame[kStackPrefault];
  for (std::size_t i = 0; i < sizeof(frame); i += 4096) frame[i] = 0;
}

void prefaultHeap() {
  // Freed memory stays in the process (no trimming; blocks below 16 MB from the heap, not from
  // a mapping of their own), so the pages touched here serve later allocations without a fault.
  mallopt(M_TRIM_THRESHOLD, -1);
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMmapThreshold));
  char* block = static_cast<char*>(std::malloc(kHeapPrefault));
  if (!block) return;
  for (std::size_t i = 0; i < kHeapPrefault; i += 4096) static_cast<volatile char*>(block)[i] = 0;
  std::free(block);
}

}  // namespace

RealtimeScheduling::RealtimeScheduling(const RealtimeSettings& settings)
    : thread_(static_cast<pid_t>(syscall(SYS_gettid))) {
  oldPolicy_ = sched_getscheduler(0);
  sched_getparam(0, &oldParam_);
  if (settings.priority > 0) enterFifo(settings.priority);
  if (settings.lockMemory) lockMemory();
  if (settings.cpuLatencyUs >= 0) holdCpuLatency(settings.cpuLatencyUs);
}

RealtimeScheduling::~RealtimeScheduling() {
  if (latencyFd_ >= 0) close(latencyFd_);  // closing the file withdraws the request
  // By thread id: the thread that ticked may have ended; then this fails harmlessly (ESRCH).
  if (fifo_) sched_setscheduler(thread_, oldPolicy_ < 0 ? SCHED_OTHER : oldPolicy_, &oldParam_);
  if (!memoryLocked_) return;
  std::lock_guard<std::mutex> lock(lockMutex);
  if (--lockHolders == 0) munlockall();
}

void RealtimeScheduling::enterFifo(int priority) {
  // SCHED_RESET_ON_FORK: threads and processes the kernel thread starts later (activity
  // workers, isolated workers) run on the normal scheduler, not at the kernel's priority.
  sched_param param{};
  param.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO | SCHED_RESET_ON_FORK, &param) == 0) {
    fifo_ = true;
    priority_ = priority;
    return;
  }
  const int error = errno;
  rlimit limit{};
  if (error == EPERM && getrlimit(RLIMIT_RTPRIO, &limit) == 0 && limit.rlim_cur >= 1 &&
      limit.rlim_cur < static_cast<rlim_t>(priority)) {
    param.sched_priority = static_cast<int>(limit.rlim_cur);
    if (sched_setscheduler(0, SCHED_FIFO | SCHED_RESET_ON_FORK, &param) == 0) {
      fifo_ = true;
      priority_ = param.sched_priority;
      warnings_.push_back("realtime: SCHED_FIFO priority " + std::to_string(priority) +
                          " lowered to " + std::to_string(priority_) +
                          ", the process's RLIMIT_RTPRIO (docs/realtime.md)");
      return;
    }
  }
  std::string why = std::strerror(error);
  if (error == EPERM)
    why = "EPERM: RLIMIT_RTPRIO is " + limitText(RLIMIT_RTPRIO, "", 1) +
          (hasCapability(kCapSysNice) ? "" : " and the process lacks CAP_SYS_NICE");
  warnings_.push_back("realtime: SCHED_FIFO priority " + std::to_string(priority) +
                      " not permitted (" + why +
                      "); ticks run on the normal scheduler (docs/realtime.md)");
}

void RealtimeScheduling::lockMemory() {
  // With a finite RLIMIT_MEMLOCK, MCL_FUTURE would make every allocation past the limit fail
  // (malloc, thread stacks): lock only what the process may lock without bound.
  rlimit limit{};
  const bool unlimited = getrlimit(RLIMIT_MEMLOCK, &limit) == 0 && limit.rlim_cur == RLIM_INFINITY;
  if (!unlimited && !hasCapability(kCapIpcLock)) {
    warnings_.push_back("realtime: memory not locked: RLIMIT_MEMLOCK is " +
                        limitText(RLIMIT_MEMLOCK, " KB", 1024) +
                        " and the process lacks CAP_IPC_LOCK; page faults may delay ticks "
                        "(docs/realtime.md)");
    return;
  }
#ifdef RELACT_UNDER_SANITIZER
  // A sanitizer's shadow memory is reserved, not used; locking it would hold it in RAM.
  memoryNote_ = "memory not locked (sanitizer build)";
  return;
#endif
  std::lock_guard<std::mutex> lock(lockMutex);
  // MCL_ONFAULT: pages are locked as they are touched; locking every mapping now would read in
  // whole files and every thread's 8 MB stack.
  if (lockHolders == 0 && mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) != 0) {
    warnings_.push_back(std::string("realtime: mlockall failed (") + std::strerror(errno) +
                        "); page faults may delay ticks (docs/realtime.md)");
    return;
  }
  ++lockHolders;
  memoryLocked_ = true;
  prefaultStack();
  prefaultHeap();
}

void RealtimeScheduling::holdCpuLatency(int microseconds) {
  const char* path = "/dev/cpu_dma_latency";
  const int fd = open(path, O_WRONLY | O_CLOEXEC);
  const std::int32_t value = microseconds;
  if (fd >= 0 && write(fd, &value, sizeof value) == static_cast<ssize_t>(sizeof value)) {
    latencyFd_ = fd;
    latencyUs_ = microseconds;
    return;
  }
  const int error = errno;
  if (fd >= 0) close(fd);
  warnings_.push_back("realtime: CPU wake-up latency " + std::to_string(microseconds) +
                      " us not held: " + path + ": " + std::strerror(error) +
                      (error == EACCES ? " (root, or write access to that file, is needed)" : "") +
                      "; idle CPUs may wake late (docs/realtime.md)");
}

std::string RealtimeScheduling::summary() const {
  std::string s = fifo_ ? "SCHED_FIFO priority " + std::to_string(priority_) : "normal scheduler";
  if (memoryLocked_)
    s += ", memory locked";
  else if (!memoryNote_.empty())
    s += ", " + memoryNote_;
  else
    s += ", memory not locked";
  if (latencyFd_ >= 0) s += ", CPU wake-up latency held at " + std::to_string(latencyUs_) + " us";
  return s;
}

}  // namespace relact::internal
