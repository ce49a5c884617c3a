// A plugin built for another SDK ABI version: the loader must refuse it.
#include <relact/sdk.h>

struct Old : relact::ActivityS {};

namespace {
const relact::internal::ActivityFactory oldFactory = {
    relact::internal::SDK_ABI_VERSION + 98, "Old", &relact::internal::createInstance<Old>};
}
extern "C" __attribute__((visibility("default"), section(RELACT_ACTIVITY_SECTION), used))
const void* const relact_activity_Old = &oldFactory;
