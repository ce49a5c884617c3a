#pragma once
// Facts an activity asserts and answers for, such as a sensor's readings: it sets them, takes
// over those a previous instance left (after a restart or a hot reload the facts stay), retracts
// what has ended, and removes them all when its own fact is removed (from its destructor: the
// kernel lets a destructor remove facts only then).
#include <set>
#include <string>

#include "relact/ActivityS.h"

namespace relact {

class OwnedFacts {
 public:
  explicit OwnedFacts(ActivityS& owner) : owner_(owner) {}
  OwnedFacts(const OwnedFacts&) = delete;
  OwnedFacts& operator=(const OwnedFacts&) = delete;

  /// Sets `tuple` ("(pose objA)"), with an optional parameter block ("{ pos=[0,0,1] }").
  void set(const std::string& tuple, const std::string& params = "") {
    owner_.setFact(params.empty() ? tuple : tuple + params);
    owned_.insert(tuple);
  }
  void remove(const std::string& tuple) {
    owner_.removeFact(tuple);
    owned_.erase(tuple);
  }
  /// Owns `tuple` when it holds already; true then.
  bool adopt(const std::string& tuple) {
    if (!owner_.isTrue(tuple)) return false;
    owned_.insert(tuple);
    return true;
  }
  /// Makes the owned facts exactly `now` (tuples without parameters): removes those that ended
  /// and sets the new ones.
  void sync(const std::set<std::string>& now) {
    for (auto it = owned_.begin(); it != owned_.end();) {
      if (now.count(*it)) {
        ++it;
        continue;
      }
      owner_.removeFact(*it);
      it = owned_.erase(it);
    }
    for (const std::string& tuple : now)
      if (!owned_.count(tuple)) set(tuple);
  }
  /// For the destructor: removes every owned fact; an error is logged, never thrown.
  void removeAll() noexcept {
    try {
      for (const std::string& tuple : owned_) owner_.removeFact(tuple);
      owned_.clear();
    } catch (const std::exception& e) {
      owner_.log(owner_.name() + ": could not remove its facts: " + e.what(), LogLevel::Warning);
    } catch (...) {
      owner_.log(owner_.name() + ": could not remove its facts", LogLevel::Warning);
    }
  }

 private:
  ActivityS& owner_;
  std::set<std::string> owned_;
};

}  // namespace relact
