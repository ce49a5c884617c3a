#pragma once
// The child's side of a relact-worker: hosts the instances of one activity type, runs the
// kernel's commands on its main thread, and gives each instance an ActivityContext and a World
// that forward to the kernel over the channel (from any of the child's threads).
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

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

 private:
  ChannelSlot& slot_;
  int parentPid_;
  std::mutex mutex_;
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
  std::map<std::uint32_t, std::unique_ptr<Hosted>> hosted_;
  bool quit_ = false;
};

}  // namespace relact::internal
