// @NAME@: a relact activity (docs/writing-an-activity.md). Made by `relact new-activity` as a
// working example of every lifecycle method; replace the example work with yours.
//   (@NAME@){ duration=1 }   works for `duration` seconds, then converges: (conv @NAME@)
//   (hold @NAME@)            while this fact holds, the work pauses
// Errors: an unknown parameter, or a duration that is not a number > 0, gives
// (error @NAME@){ msg="..." }.
#include <relact/sdk.h>

#include <string>

struct @NAME@ : relact::ActivityS {
  double duration = 1.0;
  double worked = 0.0;  ///< seconds of work done, not counting pauses

  // Once, after fact, symbols and params are attached (the SDK helpers work from here on).
  // Throwing here, or anywhere else in this class, sets the matching error state with the message.
  void configure() override {
    // Every parameter the activity takes, with its type: a misspelt key or a wrong type is an
    // error naming the key, the expected type and the value, never a silent default.
    checkParams({{"duration", relact::ParamType::Number}});
    duration = positiveParam("duration", 1.0);
    log(name() + ": working for " + formatNumber(duration) + " s");
  }

  // Every tick while the fact holds. Converging does not end the activity: it stays, holding its
  // result, until its fact is removed.
  void activitySpinnerStep(double dt) override {
    if (statenum != relact::RUNNING) return;
    if (isTrue(about("hold"))) return;
    worked += dt;
    // Half a tick of slack: duration=1 at 100 Hz converges on tick 100, not 101.
    if (worked >= duration - 1e-9) changeState(relact::CONV);
  }

  // Ctrl+C (signum 2), on the kernel's thread. The base class sets ABORT; a strategy (rules) can
  // react to (abort @NAME@) while the kernel keeps running.
  void interruptHandler(int signum) override {
    log(name() + ": interrupted after " + formatNumber(worked) + " s of work");
    relact::ActivityS::interruptHandler(signum);
  }

  // The fact was removed (or the kernel shuts down). Release what the activity holds; facts can
  // no longer be changed from here, the log still works.
  ~@NAME@() override { log(name() + ": stopped after " + formatNumber(worked) + " s of work"); }

  // "(hold @NAME@ a b)" for the fact "(@NAME@ a b)": a fact about this very activity.
  std::string about(const std::string& word) const { return "(" + word + " " + fact.substr(1); }
};

RELACT_REGISTER_ACTIVITY(@NAME@, "@NAME@")
