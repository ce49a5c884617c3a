#pragma once
// Sees a sequence of configuration hashes enter a loop (docs/facts-and-rules.md, "The bound").
//
// Brent's cycle finding: the hash of a checkpoint is kept and compared with each new one; the
// checkpoint moves to the current step whenever the steps since it reach a power of two, which
// doubles. A loop of period p entered after m steps is thus seen within about 2·max(m, p) + p
// steps, in constant memory (a chain of 10^6 iterations keeps no history). A match is only a
// candidate until the same period repeats once more, so a single hash collision never stops a
// run that terminates.
#include <cstdint>

namespace relact::internal {

class CycleDetector {
 public:
  enum class Verdict {
    None,
    /// The checkpoint's hash came back after period() steps; one more period confirms it.
    Candidate,
    /// The same period repeated twice: the sequence loops.
    Cycle,
  };

  Verdict observe(std::uint64_t hash) {
    if (!started_) {
      started_ = true;
      saved_ = hash;
      return Verdict::None;
    }
    ++since_;
    if (hash == saved_) {
      if (since_ == period_) return Verdict::Cycle;
      period_ = since_;
      since_ = 0;
      return Verdict::Candidate;
    }
    if (since_ >= power_) {
      saved_ = hash;
      power_ *= 2;
      since_ = 0;
      period_ = 0;
    }
    return Verdict::None;
  }

  /// Steps between two equal hashes, after a Candidate or Cycle verdict.
  std::uint64_t period() const { return period_; }

 private:
  bool started_ = false;
  std::uint64_t saved_ = 0;
  std::uint64_t power_ = 1;
  std::uint64_t since_ = 0;
  std::uint64_t period_ = 0;
};

}  // namespace relact::internal
