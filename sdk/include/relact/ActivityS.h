#pragma once
// The base class for new activities (thesis Appendix A.2): state changes that the relational
// state follows, and helpers to set, remove and query facts and to reach the world.
#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "relact/Activity.h"
#include "relact/ActivityContext.h"
#include "relact/ActivityException.h"
#include "relact/ParamCheck.h"
#include "relact/World.h"

namespace relact {

namespace internal {
template <class T>
class ActivityInstanceImpl;
}

struct ActivityS : Activity {
  ActivityS() = default;

  /// Replaces this activity's state fact by the one for newStatenum.
  void changeState(int newStatenum) { changeState(newStatenum, std::string()); }
  /// As above, with a message stored as the state fact's msg parameter.
  void changeState(int newStatenum, const std::string& message) {
    std::lock_guard<std::mutex> lock(stateMutex_);
    statenum = newStatenum;
    if (context_) context_->setState(newStatenum, message);
  }
  /// "abort KOMO" for state 2 of the activity (KOMO); "s243 KOMO" for a user state.
  std::string getStateString(int num) const {
    std::string out = stateName(num);
    for (const auto& s : symbols) out += " " + s;
    return out;
  }
  /// The activity's type name, the fact's first symbol.
  const std::string& name() const { return symbols.front(); }

  /// The default handler aborts: Ctrl+C is SIGINT == 2 == ABORT.
  void interruptHandler(int signum) override {
    (void)signum;
    changeState(ABORT);
  }

  /// Adds a fact, or removes it when the text ends in '!'.
  void setFact(const std::string& text) { check(context().applyFact(text)); }
  void removeFact(const std::string& text) { setFact(text + "!"); }
  bool isTrue(const std::string& text) {
    std::string error;
    int t = context().truth(text, &error);
    check(error);
    return t == 1;
  }
  /// Facts matching a pattern such as "(pose ?X)" or "(on _ table)", printed.
  std::vector<std::string> query(const std::string& pattern) {
    std::string error;
    auto out = context().query(pattern, &error);
    check(error);
    return out;
  }

  /// The number parameter `key` (fallback when absent); throws an ActivityException naming the
  /// activity and the key when it is not a finite number > 0.
  double positiveParam(const std::string& key, double fallback) const {
    if (const ParamValue* given = params.find(key); given && !params.number(key))
      throw ActivityException(name() + ": parameter " + key + " must be a number > 0, got " +
                              paramValueText(*given) + " (" + paramValueKind(*given) + ")");
    const double v = params.numberOr(key, fallback);
    if (!(v > 0) || !std::isfinite(v)) {
      std::ostringstream out;
      out << name() << ": parameter " << key << " must be a number > 0, got " << v;
      throw ActivityException(out.str());
    }
    return v;
  }

  /// The one line that checks a fact's parameters: throws an ActivityException naming the
  /// activity, the key, the expected type and the value for an unknown key or a wrong type.
  ///   checkParams({{"duration", ParamType::Number}, {"label", ParamType::String}});
  void checkParams(const std::vector<ParamSpec>& specs) const {
    check(paramCheckError(name(), params, specs));
  }

  /// Throws an ActivityException naming the first parameter that is not in `known`: a typo such
  /// as link="link7" would otherwise be silently ignored.
  void requireKnownParams(const std::vector<std::string>& known) const {
    for (const auto& [key, value] : params.values()) {
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      throw ActivityException(name() + ": unknown parameter " + key + " (known: " +
                              joinedNames(known) + ")");
    }
  }

  /// The names listed in string parameter `key` (`objects="objA table"`, spaces or commas
  /// between), each one of `allowed`; all of `allowed` when the parameter is absent. Throws an
  /// ActivityException naming the activity, the key and the name; `what` says what a name must
  /// be ("a world object").
  std::vector<std::string> namesParam(const std::string& key,
                                      const std::vector<std::string>& allowed,
                                      const std::string& what) const {
    if (!params.has(key)) return allowed;
    const auto list = params.string(key);
    if (!list)
      throw ActivityException(name() + ": parameter " + key + " must be a string of names, e.g. " +
                              key + "=\"" + (allowed.empty() ? "NAME" : allowed.front()) + "\"");
    std::vector<std::string> names;
    std::string current;
    for (char c : *list + " ") {
      if (c != ' ' && c != ',' && c != '\t') {
        current += c;
      } else if (!current.empty()) {
        names.push_back(current);
        current.clear();
      }
    }
    if (names.empty()) throw ActivityException(name() + ": parameter " + key + " names nothing");
    for (const std::string& n : names)
      if (std::find(allowed.begin(), allowed.end(), n) == allowed.end())
        throw ActivityException(name() + ": parameter " + key + " names '" + n +
                                "', which is not " + what + " (" + joinedNames(allowed) + ")");
    return names;
  }

  /// A number for a message, in 4 significant digits: 0.1235, 1.2e-05.
  static std::string formatNumber(double x) {
    std::ostringstream out;
    out.precision(4);
    out << x;
    return out.str();
  }

  /// "a, b, c": for messages that list names.
  static std::string joinedNames(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  }

  bool hasWorld() { return context().world() != nullptr; }
  World& world() {
    World* w = context().world();
    if (!w) throw ActivityException(name() + ": the scenario has no world");
    return *w;
  }
  Robot& robot() {
    Robot* r = world().robot();
    if (!r) throw ActivityException(name() + ": the world has no robot");
    return *r;
  }
  double time() const { return context_ ? context_->time() : 0.0; }
  /// An input file named in a parameter, relative to the scenario file.
  std::string inputPath(const std::string& p) const { return context().resolvePath(p, false); }
  /// An output file, relative to the run's output folder (relact run --out).
  std::string outputPath(const std::string& p) const { return context().resolvePath(p, true); }
  void log(const std::string& message, LogLevel level = LogLevel::Info) {
    if (context_) context_->log(level, message);
  }

 protected:
  /// changeState, unless `veto()` (called under the state lock) returns true. Returns whether
  /// the state changed. For state changes that must not race with another thread's.
  template <class Veto>
  bool changeStateUnless(int newStatenum, Veto veto) {
    std::lock_guard<std::mutex> lock(stateMutex_);
    if (veto()) return false;
    statenum = newStatenum;
    if (context_) context_->setState(newStatenum, std::string());
    return true;
  }

  ActivityContext& context() const {
    if (!context_) throw ActivityException("activity is not attached to a kernel yet");
    return *context_;
  }

 private:
  template <class T>
  friend class internal::ActivityInstanceImpl;
  static void check(const std::string& error) {
    if (!error.empty()) throw ActivityException(error);
  }
  ActivityContext* context_ = nullptr;
  std::mutex stateMutex_;
};

}  // namespace relact
