#pragma once
// Reads a RAP domain in the original `.g` format (docs/planning.md). The single entry point for
// text: every malformed input is an InputError with file:line:column, never an abort.
#include <string>
#include <string_view>

#include "planning/Domain.h"

namespace relact::internal {

/// The domain in `text`; `fileName` names it in errors.
Domain parseDomain(std::string_view text, const std::string& fileName);

/// parseDomain of a file's contents; InputError if it cannot be read.
Domain loadDomain(const std::string& path);

}  // namespace relact::internal
