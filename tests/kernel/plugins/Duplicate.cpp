// Provides the activity type Counter a second time: the loader must refuse it.
#include <relact/sdk.h>

struct Counter : relact::ActivityS {};
RELACT_REGISTER_ACTIVITY(Counter, "Counter")
