#pragma once
// One loaded plugin file. The file is copied to a unique path before loading so that a rebuild
// may overwrite the original and the dynamic loader never hands back an old handle
// (docs/hot-reload.md).
#include <memory>
#include <string>
#include <vector>

#include "relact/Registration.h"

namespace relact::internal {

class PluginLibrary {
 public:
  /// Loads `file` from a private copy in `cacheDir`. Throws PluginError when it is refused.
  PluginLibrary(const std::string& file, const std::string& cacheDir);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const std::string& file() const { return file_; }
  const std::string& loadedCopy() const { return copy_; }
  const std::vector<const ActivityFactory*>& factories() const { return factories_; }

 private:
  struct Handle;
  std::string file_;
  std::string copy_;
  std::unique_ptr<Handle> handle_;
  std::vector<const ActivityFactory*> factories_;
};

/// A refused plugin file, with the reason.
class PluginError : public std::runtime_error {
 public:
  PluginError(const std::string& file, const std::string& reason)
      : std::runtime_error("plugin " + file + ": " + reason), file_(file), reason_(reason) {}
  /// A refused plugin folder: "plugin folder FOLDER REASON".
  static PluginError folder(const std::string& folder, const std::string& reason) {
    return PluginError(folder, reason, "plugin folder " + folder + " " + reason);
  }
  const std::string& file() const { return file_; }
  const std::string& reason() const { return reason_; }

 private:
  PluginError(const std::string& file, const std::string& reason, const std::string& message)
      : std::runtime_error(message), file_(file), reason_(reason) {}
  std::string file_;
  std::string reason_;
};

/// True when `file` is a shared library that exports an activity factory; loads nothing.
bool isPluginFile(const std::string& file);

/// True while a file at `path` is mapped into this process (/proc/self/maps).
bool isMappedIntoProcess(const std::string& path);

}  // namespace relact::internal
