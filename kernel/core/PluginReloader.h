#pragma once
// The first half of a hot reload, off the spinner thread: watches plugin files (inotify),
// waits until a changed file has been quiet for the debounce time, and loads the new build.
// The kernel thread collects the prepared builds and swaps them in at a tick boundary.
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "core/PluginLoader.h"

namespace relact::internal {

struct PreparedReload {
  std::string file;                        ///< as the loader knows it
  std::shared_ptr<PluginLibrary> library;  ///< null when the build was refused
  std::string error;                       ///< why it was refused
};

class PluginReloader {
 public:
  PluginReloader(const PluginLoader& loader, double debounceSeconds);
  ~PluginReloader();
  PluginReloader(const PluginReloader&) = delete;
  PluginReloader& operator=(const PluginReloader&) = delete;

  /// Reloads these files whenever they change on disk, and loads a plugin file (*.so) that
  /// appears in one of `folders`. Returns the folders that cannot be watched, with the reason.
  std::vector<std::string> watch(const std::vector<std::string>& files,
                                 const std::vector<std::string>& folders);
  /// Loads a build of `file` now (no debounce). Safe from any thread.
  void request(const std::string& file);
  /// Drops a build on the reloader thread, so that its dlclose does not pause the spinner.
  void dispose(std::shared_ptr<PluginLibrary> library);
  /// Builds loaded (or refused) since the last call.
  std::vector<PreparedReload> takeReady();
  /// Requests and changes not yet prepared, prepared and not yet taken, or old builds not yet
  /// unloaded.
  bool busy() const;
  /// Requests and changes not yet prepared (the builds being loaded).
  bool loading() const;

 private:
  void ensureThread();
  bool addFolderWatch(const std::string& folder, std::vector<std::string>& problems);
  void loop();
  void drainFileEvents();
  std::vector<std::string> dueFiles();
  void prepare(const std::string& file);
  void wake();

  const PluginLoader& loader_;
  double debounce_;
  int inotify_ = -1;
  int wakeFd_ = -1;
  std::map<int, std::string> watchedFolders_;   ///< inotify watch descriptor → folder
  std::map<std::string, std::string> watched_;  ///< absolute path → the loader's name for it
  std::set<std::string> newPluginFolders_;      ///< where a new *.so is loaded too
  std::map<std::string, double> changedAt_;     ///< files changed, by wall time of last change
  mutable std::mutex mutex_;
  std::vector<std::string> requests_;
  std::vector<PreparedReload> ready_;
  std::vector<std::shared_ptr<PluginLibrary>> disposals_;
  bool preparing_ = false;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace relact::internal
