#pragma once
// Activity state constants (thesis Appendix A, docs/activities.md). Any other integer is a user
// state.

namespace relact {

constexpr int CONFIGURE = -1;
constexpr int RUNNING = 0;
constexpr int CONV = 1;
constexpr int ABORT = 2;
constexpr int ERROR = 3;
constexpr int FILEERR = 4;
constexpr int MOVEERR = 5;

/// Lower-case name used in state facts: "conv", "moveerr", or "s<N>" for a user state.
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

}  // namespace relact
