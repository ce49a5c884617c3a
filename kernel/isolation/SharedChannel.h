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
/// the answer.
struct ChannelSlot {
  static constexpr std::size_t kCapacity = 4u << 20;
  alignas(64) std::atomic<std::uint32_t> posted{0};
  alignas(64) std::atomic<std::uint32_t> answered{0};
  /// Set to `posted` by the other side when it takes the message up (no wake-up): a child that
  /// dies before that did not die in that call.
  std::atomic<std::uint32_t> received{0};
  std::uint32_t messageSize = 0;
  std::uint32_t answerSize = 0;
  char message[kCapacity];
  char answer[kCapacity];
};

struct ChannelLayout {
  static constexpr std::uint32_t kMagic = 0x72656c31;  // "rel1"
  std::uint32_t magic = kMagic;
  ChannelSlot command;
  ChannelSlot request;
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

}  // namespace relact::internal
