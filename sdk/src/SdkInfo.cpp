#include "relact/Registration.h"

namespace relact {
// The ABI version this SDK library was built with; the kernel compares plugins against it.
int sdkAbiVersion() { return internal::SDK_ABI_VERSION; }
}  // namespace relact
