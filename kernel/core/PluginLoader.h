#pragma once
// Finds plugin files in folders, loads them (PluginLibrary) and keeps the registry of activity
// types they provide. Refused files are reported, never fatal.
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/PluginLibrary.h"

namespace relact::internal {

struct ActivityType {
  std::string name;
  std::string file;
  const ActivityFactory* factory = nullptr;
  std::shared_ptr<PluginLibrary> library;  ///< keeps the code loaded while instances live
};

class PluginLoader {
 public:
  explicit PluginLoader(std::string cacheDir);

  /// Loads every *.so in the folders, in order (later folders come on top: a type already
  /// loaded is refused). Returns the refusals.
  std::vector<PluginError> loadFolders(const std::vector<std::string>& folders);
  /// Loads one file; throws PluginError on refusal (not a plugin, no factory, ABI, duplicate),
  /// changing nothing. A new build of a loaded file goes through prepare() and replace().
  void loadFile(const std::string& file);
  /// Registers an activity type the kernel itself provides (the Planner); file "built-in".
  void addBuiltin(const ActivityFactory* factory);
  /// Loads a build without registering it (any thread): the first half of a hot reload.
  std::shared_ptr<PluginLibrary> prepare(const std::string& file) const;
  /// Replaces the types of `file` by those of a prepared build; returns the new type names.
  /// Throws PluginError (and changes nothing) when the build provides a type of another file.
  std::vector<std::string> replace(const std::string& file,
                                   const std::shared_ptr<PluginLibrary>& library);

  /// Not synchronised: for the kernel thread, which is the only writer.
  const ActivityType* find(const std::string& name) const;
  /// The types of one file, by name.
  std::vector<std::string> typesOf(const std::string& file) const;
  /// A copy of the registry; safe from any thread.
  std::vector<ActivityType> types() const;
  /// Files loaded, with the types each provides (not the built-in types).
  std::map<std::string, std::vector<std::string>> files() const;
  const std::string& cacheDir() const { return cacheDir_; }

 private:
  mutable std::mutex mutex_;  ///< guards types_ against readers on other threads
  std::map<std::string, ActivityType> types_;
  std::string cacheDir_;
};

/// The folder of bundled plugins next to the running executable (../lib/relact/plugins).
std::string bundledPluginFolder();

}  // namespace relact::internal
