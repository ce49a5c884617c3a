// A trivial activity: the kernel's own overhead is what the benchmark measures.
#include <relact/sdk.h>

struct Noop : relact::ActivityS {
  void activitySpinnerStep(double) override {}
};
RELACT_REGISTER_ACTIVITY(Noop, "Noop")
