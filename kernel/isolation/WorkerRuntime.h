#pragma once
// The child's side of a relact-worker: hosts the instances of one activity type, runs the
// kernel's commands on its main thread, and gives each instance an ActivityContext and a World
// that forward to the kernel over the channel (from any of the child's threads).
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "isolation/CommandWaiter.h"
#include "isolation/SharedChannel.h"
#include "isolation/WireFormat.h"

namespace relact::internal {

/// The child's end of the request slot: one request at a time, from any thread.
class RequestLine {
 public:
  explicit RequestLine(ChannelLayout& layout, int parentPid)
      : slot_(layout.request), parentPid_(parentPid) {}
  /// Sends and waits for the answer. Throws ActivityException when the kernel is gone.
  std::string ask(const WireWriter& request);
  /// The fast path: how long to busy-wait for an answer before sleeping.
  void setSpin(double micros) { spinMicros_.store(micros); }

 private:
  ChannelSlot& slot_;
  int parentPid_;
  std::atomic<double> spinMicros_{0.0};
  std::mutex mutex_;
};

enum class WorkerCommand : std::uint8_t;

/// The child's Robot: requests to the kernel, but within a step the robot's state that came
/// with the step command (the main thread only).
class ProxyRobot final : public Robot {
 public:
  ProxyRobot(RequestLine& line, KinematicModel model);
  int dof() const override { return model_.dof(); }
  const KinematicModel& model() const override { return model_; }
  RobotState state() const override;
  void setReference(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) override;
  std::pair<Eigen::VectorXd, Eigen::VectorXd> reference() const override;
  /// Main thread, before each command: a step's RobotSync is read from `in`; any other command
  /// forgets the state (the world may have moved since).
  void beginCommand(WorkerCommand command, WireReader* in);

 private:
  RequestLine& line_;
  KinematicModel model_;
  std::thread::id mainThread_;
  bool stepState_ = false;  ///< cached_ is the world's now (main thread only)
  RobotState cached_;
};

class WorkerRuntime {
 public:
  /// factory is null when the plugin could not be loaded; loadError then says why, and the
  /// kernel's first command is answered with it.
  WorkerRuntime(SharedChannel channel, int parentPid, const ActivityFactory* factory,
                std::string loadError);
  ~WorkerRuntime();
  /// Answers commands until Quit. Returns the process's exit status.
  int run();

 private:
  struct Hosted;
  struct StepFields;
  void execute(WireReader& in, WireWriter& out);
  void hello(WireReader& in, WireWriter& out);
  static void status(const ActivityInstance* instance, WireWriter& out);
  /// The state the kernel set, when a Start or Step command carries one.
  static void takeStatenum(WireReader& in, ActivityInstance& instance);

  SharedChannel channel_;
  RequestLine requests_;
  const ActivityFactory* factory_;
  std::string loadError_;
  std::unique_ptr<World> world_;
  ProxyRobot* robot_ = nullptr;  ///< world_'s robot, when it has one
  std::map<std::uint32_t, std::unique_ptr<Hosted>> hosted_;
  CommandWaiter waiter_;  ///< no busy-waiting until Hello says so
  bool quit_ = false;
};

}  // namespace relact::internal
