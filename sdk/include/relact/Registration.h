#pragma once
// How a plugin exports its activity types. The exception barrier lives here, compiled into the
// plugin: no exception, std::function or type_info from plugin code ever reaches the kernel.
#include <string>
#include <type_traits>
#include <utility>

#include "relact/ActivityS.h"
#include "relact/ThreadedActivity.h"

namespace relact {
namespace internal {

/// Bumped whenever the layout of anything in this SDK that crosses the plugin boundary changes.
constexpr int SDK_ABI_VERSION = 2;  // 2: worker-thread failure (ActivityInstance), floating base, World::floor

/// Result of one guarded call into plugin code.
struct Outcome {
  bool ok = true;
  int state = ERROR;  ///< the state an exception maps to
  std::string message;
};

/// Runs f, turning any exception into an Outcome (the thesis's exception barrier, §4.4).
template <class F>
Outcome guarded(F&& f) noexcept {
  try {
    f();
    return {};
  } catch (const ActivityException& e) {
    return {false, e.state(), e.what()};
  } catch (const std::exception& e) {
    return {false, ERROR, e.what()};
  } catch (...) {
    return {false, ERROR, "unknown exception"};
  }
}

/// The kernel's handle on one live activity. Every method is noexcept.
class ActivityInstance {
 public:
  virtual ~ActivityInstance() = default;
  virtual Activity& activity() noexcept = 0;
  /// Attaches fact, symbols, params and the context, then calls configure().
  virtual Outcome configure(ActivityContext* context, const std::string& fact,
                            const std::vector<std::string>& symbols, const Params& params) noexcept = 0;
  /// Starts the worker of a ThreadedActivity; nothing for others.
  virtual Outcome start() noexcept = 0;
  virtual Outcome step(double dt) noexcept = 0;
  virtual Outcome interrupt(int signum) noexcept = 0;
  /// Asks a worker to stop and waits up to timeout s; false when it is still running.
  virtual bool stopWorker(double timeoutSeconds) noexcept = 0;
  /// True while a ThreadedActivity's open() is still running.
  virtual bool workerRunning() const noexcept = 0;
  /// True when a ThreadedActivity's open() ended with an exception: the activity has failed
  /// (its state fact says how) and is stepped no more.
  virtual bool workerFailed() const noexcept = 0;
  /// Runs the activity's destructor (inside the barrier) and frees this handle.
  virtual Outcome destroy() noexcept = 0;
};

template <class T>
class ActivityInstanceImpl final : public ActivityInstance {
 public:
  explicit ActivityInstanceImpl(T* a) : a_(a) {}
  Activity& activity() noexcept override { return *a_; }
  Outcome configure(ActivityContext* context, const std::string& fact,
                    const std::vector<std::string>& symbols, const Params& params) noexcept override {
    return guarded([&] {
      a_->context_ = context;
      a_->fact = fact;
      a_->symbols = symbols;
      a_->params = params;
      a_->configure();
    });
  }
  Outcome start() noexcept override {
    if constexpr (std::is_base_of_v<ThreadedActivity, T>) {
      return guarded([&] {
        T* a = a_;
        a_->startWorker([a](auto&& work) {
          Outcome o = guarded(work);
          if (o.ok) return;
          a->failed_.store(true, std::memory_order_release);  // before the state shows it
          a->changeState(o.state, o.message);
        });
      });
    }
    return {};
  }
  Outcome step(double dt) noexcept override {
    return guarded([&] {
      a_->activityTime += dt;
      a_->activitySpinnerStep(dt);
    });
  }
  Outcome interrupt(int signum) noexcept override {
    return guarded([&] { a_->interruptHandler(signum); });
  }
  bool stopWorker(double timeoutSeconds) noexcept override {
    if constexpr (std::is_base_of_v<ThreadedActivity, T>) {
      bool done = true;
      Outcome o = guarded([&] { done = a_->stopAndJoin(timeoutSeconds); });
      return o.ok && done;
    }
    (void)timeoutSeconds;
    return true;
  }
  bool workerRunning() const noexcept override {
    if constexpr (std::is_base_of_v<ThreadedActivity, T>) {
      return a_->workerStarted() && !a_->workerFinished();
    }
    return false;
  }
  bool workerFailed() const noexcept override {
    if constexpr (std::is_base_of_v<ThreadedActivity, T>) {
      return a_->workerFailed();
    }
    return false;
  }
  Outcome destroy() noexcept override {
    Outcome o = guarded([&] { delete a_; });
    delete this;
    return o;
  }

 private:
  T* a_;
};

/// What RELACT_REGISTER_ACTIVITY exports, found by the kernel through a Boost.DLL alias.
struct ActivityFactory {
  int abiVersion;
  const char* typeName;
  /// Builds an instance; on an exception from the constructor returns nullptr and fills *out.
  ActivityInstance* (*create)(Outcome* out) noexcept;
};

template <class T>
ActivityInstance* createInstance(Outcome* out) noexcept {
  static_assert(std::is_base_of_v<ActivityS, T>, "an activity derives from relact::ActivityS");
  T* a = nullptr;
  *out = guarded([&] { a = new T(); });
  if (!out->ok) return nullptr;
  return new ActivityInstanceImpl<T>(a);
}

}  // namespace internal
}  // namespace relact

/// Section the kernel lists to find a plugin's activity types (as Boost.DLL's aliases do).
#define RELACT_ACTIVITY_SECTION "relact_activities"

/// Exports activity class `Class` (an unqualified name) as activity type `Name`.
/// The symbol is a Boost.DLL alias: a pointer to the factory, `relact_activity_<Class>`.
#define RELACT_REGISTER_ACTIVITY(Class, Name)                                                  \
  namespace {                                                                                  \
  const ::relact::internal::ActivityFactory relact_factory_##Class = {                         \
      ::relact::internal::SDK_ABI_VERSION, Name, &::relact::internal::createInstance<Class>};  \
  }                                                                                            \
  extern "C" __attribute__((visibility("default"), section(RELACT_ACTIVITY_SECTION), used))    \
  const void* const relact_activity_##Class = &relact_factory_##Class;
