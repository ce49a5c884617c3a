#pragma once
// The relational state as the kernel shares it: activities change and read it from any thread;
// one lock serialises writers, readers see a consistent snapshot (docs/activities.md, Threads).
#include <functional>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <vector>

#include "relational/FactPattern.h"
#include "relational/ForwardChainer.h"
#include "relational/RelationalState.h"

namespace relact::internal {

class SharedState {
 public:
  /// Adds the fact, or removes it when negated. Returns whether the state changed.
  bool apply(const Fact& fact);
  bool contains(const std::vector<std::string>& tuple) const;
  /// True when some fact matches the pattern (docs/facts-and-rules.md, "Patterns").
  bool matches(const FactPattern& pattern) const;
  /// matches() of a tuple pattern (variables '?X', wildcard '_').
  bool matches(const std::vector<std::string>& pattern) const;
  /// The texts of the facts that match.
  std::vector<std::string> query(const FactPattern& pattern) const;
  std::vector<std::string> query(const std::vector<std::string>& pattern) const;
  std::vector<std::string> sortedFacts() const;
  std::size_t size() const;
  std::vector<StateChange> takeChanges();
  ChainResult chain(ForwardChainer& chainer);

  /// Runs f with the state locked for writing (for read-modify-write sequences).
  template <class F>
  auto withExclusive(F&& f) {
    std::unique_lock<std::shared_mutex> lock(mutex_);
    return f(state_);
  }

 private:
  mutable std::shared_mutex mutex_;
  RelationalState state_;
};

/// The thesis writes queries without parentheses: isTrue("conv KOMO") means "(conv KOMO)".
std::string withParentheses(const std::string& text);

}  // namespace relact::internal
