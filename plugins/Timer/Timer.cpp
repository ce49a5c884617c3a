// Timer: converges `duration` seconds after it starts — the RAP's wait operator
// (docs/activities.md).
#include <relact/sdk.h>

struct Timer : relact::ActivityS {
  double duration = 1.0;

  void configure() override {
    checkParams({{"duration", relact::ParamType::Number}});
    duration = params.numberOr("duration", 1.0);
    if (!(duration >= 0.0))
      throw relact::ActivityException("Timer: duration must be a number >= 0, got " +
                                      formatNumber(duration));
  }

  void activitySpinnerStep(double) override {
    // Half a tick of slack so that duration=1 at 100 Hz converges on tick 100, not 101.
    if (statenum == relact::RUNNING && activityTime >= duration - 1e-9) changeState(relact::CONV);
  }
};

RELACT_REGISTER_ACTIVITY(Timer, "Timer")
