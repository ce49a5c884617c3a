#include "core/SharedState.h"

#include <mutex>

namespace relact::internal {

std::string withParentheses(const std::string& text) {
  std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos || text[first] == '(') return text;
  return "(" + text + ")";
}

bool SharedState::apply(const Fact& fact) {
  std::unique_lock<std::shared_mutex> lock(mutex_);
  return state_.apply(fact);
}

bool SharedState::contains(const std::vector<std::string>& tuple) const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  return state_.contains(tuple);
}

bool SharedState::matches(const std::vector<std::string>& pattern) const {
  return matches(FactPattern(Fact{pattern, {}, std::nullopt, false}));
}

bool SharedState::matches(const FactPattern& pattern) const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  return state_.matches(pattern);
}

std::vector<std::string> SharedState::query(const std::vector<std::string>& pattern) const {
  return query(FactPattern(Fact{pattern, {}, std::nullopt, false}));
}

std::vector<std::string> SharedState::query(const FactPattern& pattern) const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const Fact* f : state_.query(pattern)) out.push_back(toString(*f));
  return out;
}

std::vector<std::string> SharedState::sortedFacts() const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const Fact& f : state_.sortedFacts()) out.push_back(toString(f));
  return out;
}

std::size_t SharedState::size() const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  return state_.size();
}

std::vector<StateChange> SharedState::takeChanges() {
  std::unique_lock<std::shared_mutex> lock(mutex_);
  return state_.takeChanges();
}

ChainResult SharedState::chain(ForwardChainer& chainer) {
  std::unique_lock<std::shared_mutex> lock(mutex_);
  return chainer.run(state_);
}

}  // namespace relact::internal
