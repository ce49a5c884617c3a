#pragma once
// The shared memory between the kernel and one relact-worker: a command slot (kernel → worker,
// one at a time, from the kernel's thread) and a request slot (worker → kernel, one at a time,
// from any worker thread), each with its answer, and futex words that wake the other side.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>

namespace relact::internal {

/// One direction's message and its answer. The sequence numbers are futex words: the writer
/// bumps `posted` after writing the message, the other side sets `answered` to it after writing
/// the answer. Each has a count of the threads asleep on it: a side that busy-waits for the
/// other (the fast path, docs/isolation.md) is not in the futex, and the other side then skips
/// the wake-up's system call.
struct ChannelSlot {
  static constexpr std::size_t kCapacity = 4u << 20;
  alignas(64) std::atomic<std::uint32_t> posted{0};
  std::atomic<std::uint32_t> postedSleepers{0};
  alignas(64) std::atomic<std::uint32_t> answered{0};
  std::atomic<std::uint32_t> answeredSleepers{0};
  /// Set to `posted` by the other side when it takes the message up (no wake-up): a child that
  /// dies before that did not die in that call.
  std::atomic<std::uint32_t> received{0};
  std::uint32_t messageSize = 0;
  std::uint32_t answerSize = 0;
  char message[kCapacity];
  char answer[kCapacity];
};

struct ChannelLayout {
  static constexpr std::uint32_t kMagic = 0x72656c32;  // "rel2"
  std::uint32_t magic = kMagic;
  ChannelSlot command;
  ChannelSlot request;
  /// The CPU the kernel's thread and the child's main thread last busy-waited on (the fast
  /// path): neither busy-waits on the other's, where it would only keep the other from running
  /// (the scheduler may well put both on one CPU).
  alignas(64) std::atomic<int> kernelCpu{-1};
  alignas(64) std::atomic<int> workerCpu{-1};
  /// Bumped by the kernel at the start of each tick when the child busy-waits (the fast path);
  /// it then wakes the child sleeping on command.posted, which gets ready for the tick's steps.
  alignas(64) std::atomic<std::uint32_t> tickAnnouncements{0};
  /// When the last announced tick started (steadySeconds()), written before the count.
  std::atomic<double> tickStartedAt{0.0};
};

/// A mapping of the channel. The kernel creates it (and passes the descriptor to the child);
/// the child maps the descriptor it inherited.
class SharedChannel {
 public:
  /// Creates a fresh channel; throws std::runtime_error naming the call that failed.
  static SharedChannel create();
  /// Maps the channel behind an inherited descriptor; throws std::runtime_error.
  static SharedChannel attach(int fd);
  SharedChannel(SharedChannel&& other) noexcept;
  SharedChannel& operator=(SharedChannel&&) = delete;
  ~SharedChannel();

  ChannelLayout& layout() const { return *layout_; }
  int fd() const { return fd_; }

 private:
  SharedChannel(int fd, ChannelLayout* layout) : fd_(fd), layout_(layout) {}
  int fd_ = -1;
  ChannelLayout* layout_ = nullptr;
};

/// Wakes every process waiting on `word`.
void futexWake(std::atomic<std::uint32_t>& word);
/// Waits until `word` differs from `seen`: spins about spinMicros (only when this process may
/// use more than one CPU), then sleeps up to timeoutSeconds (less when woken). True when it
/// changed.
bool futexWaitChange(std::atomic<std::uint32_t>& word, std::uint32_t seen, double spinMicros,
                     double timeoutSeconds);

/// Stores `value` in `word` and wakes the other side only when `sleepers` says it sleeps on it
/// (both sequentially consistent: either the sleeper sees the value before it sleeps, or this
/// side sees the sleeper). True when it had to wake it.
bool publish(std::atomic<std::uint32_t>& word, std::atomic<std::uint32_t>& sleepers,
             std::uint32_t value);
/// futexWaitChange for a word written with publish(): counts itself in `sleepers` while in the
/// futex.
bool awaitChange(std::atomic<std::uint32_t>& word, std::atomic<std::uint32_t>& sleepers,
                 std::uint32_t seen, double spinMicros, double timeoutSeconds,
                 std::atomic<int>* own = nullptr, const std::atomic<int>* peer = nullptr);
/// Sleeps in the futex until `word` differs from `seen` (true), `timeoutSeconds` pass, or
/// `other` differs from `otherSeen` (a second word whose writer wakes `word`'s sleepers: the
/// kernel's tick announcement). Counts itself in `sleepers` meanwhile.
bool sleepOnChange(std::atomic<std::uint32_t>& word, std::atomic<std::uint32_t>& sleepers,
                   std::uint32_t seen, double timeoutSeconds,
                   const std::atomic<std::uint32_t>* other = nullptr, std::uint32_t otherSeen = 0);
/// Busy-waits (with a pause instruction) until `word` differs from `seen` or the steady clock
/// passes `untilSeconds` (steadySeconds()); false without spinning on a single CPU. With a
/// place: writes the CPU it runs on to place->own, and gives up when that is the peer's.
bool spinUntilChange(const std::atomic<std::uint32_t>& word, std::uint32_t seen,
                     double untilSeconds, std::atomic<int>* own = nullptr,
                     const std::atomic<int>* peer = nullptr);
/// The steady clock in seconds (the same in every process of the machine: CLOCK_MONOTONIC).
double steadySeconds();
/// True when this process may run on more than one CPU: only then can busy-waiting help.
bool spinningHelps();

}  // namespace relact::internal
