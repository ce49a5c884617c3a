#pragma once
// Finds plugin files in folders, loads them (PluginLibrary) and keeps the registry of activity
// types they provide. Refused files are reported, never fatal.
#include <map>
#include <memory>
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
  /// Loads one file; throws PluginError on refusal (not a plugin, no factory, ABI, duplicate).
  void loadFile(const std::string& file);
  /// Loads a new build of a file that is already loaded, replacing its types. Throws
  /// PluginError and keeps the old build when the new one is refused.
  std::vector<std::string> reloadFile(const std::string& file);

  const ActivityType* find(const std::string& name) const;
  std::vector<ActivityType> types() const;
  /// Files loaded, with the types each provides.
  std::map<std::string, std::vector<std::string>> files() const;
  const std::string& cacheDir() const { return cacheDir_; }

 private:
  std::map<std::string, ActivityType> types_;
  std::string cacheDir_;
};

/// The folder of bundled plugins next to the running executable (../lib/relact/plugins).
std::string bundledPluginFolder();

}  // namespace relact::internal
