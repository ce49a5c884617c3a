#include "isolation/SharedChannel.h"

#include <fcntl.h>
#include <sched.h>
#include <linux/futex.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <new>
#include <stdexcept>
#include <thread>

namespace relact::internal {

namespace {

std::runtime_error systemError(const std::string& call) {
  return std::runtime_error("relact-worker channel: " + call + ": " + std::strerror(errno));
}

std::string uniqueName() {
  static std::atomic<int> counter{0};
  return "/relact-worker-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
}

ChannelLayout* mapLayout(int fd) {
  void* p = mmap(nullptr, sizeof(ChannelLayout), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (p == MAP_FAILED) throw systemError("mmap");
  return static_cast<ChannelLayout*>(p);
}

}  // namespace

SharedChannel SharedChannel::create() {
  // shm_open, then unlink at once: the descriptor (inherited by the child) keeps the memory,
  // and no name is left in /dev/shm when either side dies.
  std::string name = uniqueName();
  int fd = shm_open(name.c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);
  if (fd < 0) throw systemError("shm_open " + name);
  shm_unlink(name.c_str());
  if (ftruncate(fd, sizeof(ChannelLayout)) != 0) {
    close(fd);
    throw systemError("ftruncate");
  }
  ChannelLayout* layout = mapLayout(fd);
  new (layout) ChannelLayout();
  return SharedChannel(fd, layout);
}

SharedChannel SharedChannel::attach(int fd) {
  ChannelLayout* layout = mapLayout(fd);
  if (layout->magic != ChannelLayout::kMagic)
    throw std::runtime_error("relact-worker channel: descriptor " + std::to_string(fd) +
                             " is not a relact channel");
  return SharedChannel(fd, layout);
}

SharedChannel::SharedChannel(SharedChannel&& other) noexcept
    : fd_(other.fd_), layout_(other.layout_) {
  other.fd_ = -1;
  other.layout_ = nullptr;
}

SharedChannel::~SharedChannel() {
  if (layout_) munmap(layout_, sizeof(ChannelLayout));
  if (fd_ >= 0) close(fd_);
}

void futexWake(std::atomic<std::uint32_t>& word) {
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAKE, INT32_MAX, nullptr,
          nullptr, 0);
}

bool spinningHelps() {
  // With one CPU the other side cannot run while this one spins: block at once instead.
  static const bool helps = [] {
    cpu_set_t set;
    return sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 1;
  }();
  return helps;
}

namespace {

void futexWaitFor(std::atomic<std::uint32_t>& word, std::uint32_t seen, double seconds) {
  auto ns = static_cast<long long>(seconds * 1e9);
  timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAIT, seen, &ts, nullptr, 0);
}

void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

bool waitChange(std::atomic<std::uint32_t>& word, std::atomic<std::uint32_t>* sleepers,
                std::uint32_t seen, double spinMicros, double timeoutSeconds,
                std::atomic<int>* own, const std::atomic<int>* peer) {
  const double start = steadySeconds();
  if (spinMicros > 0 && spinUntilChange(word, seen, start + spinMicros * 1e-6, own, peer))
    return true;
  if (sleepers) return sleepOnChange(word, *sleepers, seen, start + timeoutSeconds - steadySeconds());
  const double deadline = start + timeoutSeconds;
  while (word.load(std::memory_order_acquire) == seen) {
    double left = deadline - steadySeconds();
    if (left <= 0) return false;
    futexWaitFor(word, seen, left);
  }
  return true;
}

}  // namespace

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

bool spinUntilChange(const std::atomic<std::uint32_t>& word, std::uint32_t seen,
                     double untilSeconds, std::atomic<int>* own, const std::atomic<int>* peer) {
  if (!spinningHelps()) return false;
  // The clock and the CPU are read every 32 pauses only: a pause takes tens of cycles.
  for (;;) {
    for (int i = 0; i < 32; ++i) {
      if (word.load(std::memory_order_acquire) != seen) return true;
      cpuRelax();
    }
    if (own) {
      int cpu = sched_getcpu();
      own->store(cpu, std::memory_order_relaxed);
      if (peer && peer->load(std::memory_order_relaxed) == cpu)
        return word.load(std::memory_order_acquire) != seen;
    }
    if (steadySeconds() >= untilSeconds) return word.load(std::memory_order_acquire) != seen;
  }
}

bool futexWaitChange(std::atomic<std::uint32_t>& word, std::uint32_t seen, double spinMicros,
                     double timeoutSeconds) {
  return waitChange(word, nullptr, seen, spinMicros, timeoutSeconds, nullptr, nullptr);
}

bool publish(std::atomic<std::uint32_t>& word, std::atomic<std::uint32_t>& sleepers,
             std::uint32_t value) {
  word.store(value, std::memory_order_seq_cst);
  if (sleepers.load(std::memory_order_seq_cst) == 0) return false;
  futexWake(word);
  return true;
}

bool sleepOnChange(std::atomic<std::uint32_t>& word, std::atomic<std::uint32_t>& sleepers,
                   std::uint32_t seen, double timeoutSeconds,
                   const std::atomic<std::uint32_t>* other, std::uint32_t otherSeen) {
  const double deadline = steadySeconds() + timeoutSeconds;
  auto otherChanged = [&] {
    return other && other->load(std::memory_order_seq_cst) != otherSeen;
  };
  for (;;) {
    if (word.load(std::memory_order_acquire) != seen) return true;
    double left = deadline - steadySeconds();
    if (left <= 0) return false;
    sleepers.fetch_add(1, std::memory_order_seq_cst);
    // The futex compares the word again in the kernel: a value published after the check
    // above, by a side that did not see this sleeper yet, is not slept through.
    if (!otherChanged()) futexWaitFor(word, seen, left);
    sleepers.fetch_sub(1, std::memory_order_seq_cst);
    if (otherChanged()) return word.load(std::memory_order_acquire) != seen;
  }
}

bool awaitChange(std::atomic<std::uint32_t>& word, std::atomic<std::uint32_t>& sleepers,
                 std::uint32_t seen, double spinMicros, double timeoutSeconds,
                 std::atomic<int>* own, const std::atomic<int>* peer) {
  return waitChange(word, &sleepers, seen, spinMicros, timeoutSeconds, own, peer);
}

}  // namespace relact::internal
