#pragma once
// Activity state constants (thesis Appendix A, docs/activities.md). Any other integer is a user
// state. The names below are the one place where state names are printed and parsed: the
// predicate of a state fact, `(conv KOMO)`, `(s7 Blink)` for the user state 7.
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace relact {

constexpr int CONFIGURE = -1;
constexpr int RUNNING = 0;
constexpr int CONV = 1;
constexpr int ABORT = 2;
constexpr int ERROR = 3;
constexpr int FILEERR = 4;
constexpr int MOVEERR = 5;

/// Lower-case name used in state facts: "conv", "moveerr"; nullptr for a user state.
inline const char* stateNameOrNull(int statenum) {
  switch (statenum) {
    case CONFIGURE: return "configure";
    case RUNNING: return "running";
    case CONV: return "conv";
    case ABORT: return "abort";
    case ERROR: return "error";
    case FILEERR: return "fileerr";
    case MOVEERR: return "moveerr";
    default: return nullptr;
  }
}

/// The predicate of the state fact: "conv", "moveerr", or "s<N>" for the user state N ("s7",
/// "s-3").
inline std::string stateName(int statenum) {
  const char* name = stateNameOrNull(statenum);
  return name ? std::string(name) : "s" + std::to_string(statenum);
}

/// The state a state fact's predicate names: the inverse of stateName ("conv" gives CONV, "s7"
/// gives 7, "s-3" gives -3). Anything stateName never prints gives nullopt: other words, "s",
/// "s07", "s+7", "s1" (state 1 is "conv"), numbers beyond int.
inline std::optional<int> parseStateName(std::string_view name) {
  for (int state = CONFIGURE; state <= MOVEERR; ++state)
    if (name == stateNameOrNull(state)) return state;
  if (name.size() < 2 || name[0] != 's') return std::nullopt;
  std::string_view digits = name.substr(name[1] == '-' ? 2 : 1);
  if (digits.empty() || digits.size() > 10) return std::nullopt;
  long long value = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + (c - '0');
  }
  if (name[1] == '-') value = -value;
  if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
    return std::nullopt;
  const int state = static_cast<int>(value);
  if (stateName(state) != name) return std::nullopt;  // "s07", "s-0", "s1": not printed so
  return state;
}

/// True for the predicate of a state fact (parseStateName gives a state).
inline bool isStateName(std::string_view name) {
  return parseStateName(name).has_value();
}

/// The states that end an activity without success: abort, error, fileerr, moveerr.
inline bool isFailureState(int statenum) {
  return statenum == ABORT || statenum == ERROR || statenum == FILEERR || statenum == MOVEERR;
}

}  // namespace relact
