// Says hello as a fact, then converges.
#include <relact/sdk.h>

struct Greeter : relact::ActivityS {
  void activitySpinnerStep(double) override {
    if (statenum != relact::RUNNING) return;
    setFact("(greeted " + params.stringOr("who", "world") + ")");
    changeState(relact::CONV);
  }
};
RELACT_REGISTER_ACTIVITY(Greeter, "Greeter")
