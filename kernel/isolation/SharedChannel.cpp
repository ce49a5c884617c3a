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

bool futexWaitChange(std::atomic<std::uint32_t>& word, std::uint32_t seen, double spinMicros,
                     double timeoutSeconds) {
  using Clock = std::chrono::steady_clock;
  if (!spinningHelps()) spinMicros = 0;
  const auto start = Clock::now();
  const auto spinUntil = start + std::chrono::duration<double, std::micro>(spinMicros);
  while (word.load(std::memory_order_acquire) == seen) {
    if (Clock::now() >= spinUntil) break;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  const auto deadline = start + std::chrono::duration<double>(timeoutSeconds);
  while (word.load(std::memory_order_acquire) == seen) {
    auto left = deadline - Clock::now();
    if (left <= Clock::duration::zero()) return false;
    auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
    timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
    syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAIT, seen, &ts, nullptr, 0);
  }
  return true;
}

}  // namespace relact::internal
