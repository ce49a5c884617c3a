#pragma once
// Bad input from a file or a text: the SDK's InputError (relact/InputError.h), which every
// configuration reader throws, named here for the kernel's code.
#include <relact/InputError.h>

namespace relact::internal {

using InputError = relact::InputError;

}  // namespace relact::internal
