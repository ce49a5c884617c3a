#pragma once
// Loads a text of facts (the original format, docs/facts-and-rules.md) straight into a state:
// each tuple's symbols are interned as they are read, and no Fact object is built for a fact
// without parameters or a value. A file of 10^6 facts then costs the state's memory and a few
// bytes per fact while it is read, not a std::vector<Fact> of it.
#include <string>
#include <string_view>

#include "relational/RelationalState.h"

namespace relact::internal {

/// Applies every fact of `text` to `state` in order, as RelationalState::apply would (a fact
/// with '!' removes its tuple). The whole text is read first: a malformed one throws the same
/// InputError as parseFacts (`file:3:10: fact "(conv KOMO": expected ')'`) and adds no fact.
/// Returns the number of facts applied that changed the state.
std::size_t applyFactText(RelationalState& state, std::string_view text, const std::string& source);

/// applyFactText of a file's contents; InputError if the file cannot be read.
std::size_t applyFactFile(RelationalState& state, const std::string& path);

}  // namespace relact::internal
