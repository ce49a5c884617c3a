#include "BundledPlugins.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace relact::internal {
namespace fs = std::filesystem;

namespace {
// The kernel looks next to the running executable, but a plugin's suite runs from the plugin's
// own build folder: the harness library's location is what names the installation.
fs::path folderOfThisLibrary() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&harnessBundledPluginFolder), &info) == 0 || !info.dli_fname)
    return {};
  std::error_code ec;
  fs::path lib = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : lib.parent_path();
}
}  // namespace

std::string harnessBundledPluginFolder() {
  const char* env = std::getenv("RELACT_PLUGIN_PATH");
  if (env && *env) return env;
  fs::path libDir = folderOfThisLibrary();
  if (libDir.empty()) return {};
  for (const char* relative : {RELACT_TESTING_BUILD_PLUGINS, RELACT_TESTING_INSTALLED_PLUGINS}) {
    fs::path candidate = (libDir / relative).lexically_normal();
    std::error_code ec;
    if (fs::is_directory(candidate, ec)) return candidate.string();
  }
  return {};
}

}  // namespace relact::internal
