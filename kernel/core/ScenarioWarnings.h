#pragma once
// Mistakes in a valid scenario that would otherwise fail silently: a fact that looks like it
// should start an activity but names no loaded type and that nothing in the scenario reads
// (`(Timr first)`), and a plugin folder given one level too high.
#include <string>
#include <vector>

#include "core/Scenario.h"

namespace relact::internal {

/// One line per fact the scenario adds (its facts, rule effects, scripted events) whose
/// predicate is not an activity type in `types` but looks like one — capitalised, or at most
/// two edits from a type's name — and that no rule condition, goal, fail pattern or `when`
/// matches. Names the close type: "did you mean Timer?".
std::vector<std::string> unreadActivityLikeFacts(const Scenario& scenario,
                                                 const std::vector<std::string>& types);

/// One line per folder that holds no plugin file itself but has one in a folder below
/// (at most three levels down): "... did you mean --plugin-path build/Blink?".
std::vector<std::string> misplacedPluginFolders(const std::vector<std::string>& folders);

}  // namespace relact::internal
