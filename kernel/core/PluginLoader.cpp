#include "core/PluginLoader.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <unistd.h>

namespace relact::internal {
namespace fs = std::filesystem;

PluginLoader::PluginLoader(std::string cacheDir) : cacheDir_(std::move(cacheDir)) {}

std::vector<PluginError> PluginLoader::loadFolders(const std::vector<std::string>& folders) {
  std::vector<PluginError> refused;
  for (const std::string& folder : folders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
      refused.push_back(PluginError::folder(folder, "does not exist"));
      continue;
    }
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(folder, ec))
      if (entry.is_regular_file() && entry.path().extension() == ".so")
        files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());  // a deterministic order of refusals
    for (const std::string& file : files) {
      try {
        loadFile(file);
      } catch (const PluginError& e) {
        refused.push_back(e);
      }
    }
  }
  return refused;
}

void PluginLoader::loadFile(const std::string& file) {
  std::vector<std::string> loaded = typesOf(file);
  if (!loaded.empty())
    throw PluginError(file, "provides activity type '" + loaded.front() +
                                "', already loaded from " + file);
  replace(file, prepare(file));
}

void PluginLoader::addBuiltin(const ActivityFactory* factory) {
  std::lock_guard<std::mutex> lock(mutex_);
  types_[factory->typeName] = ActivityType{factory->typeName, "built-in", factory, nullptr};
}

std::shared_ptr<PluginLibrary> PluginLoader::prepare(const std::string& file) const {
  return std::make_shared<PluginLibrary>(file, cacheDir_);
}

std::vector<std::string> PluginLoader::replace(const std::string& file,
                                               const std::shared_ptr<PluginLibrary>& library) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const ActivityFactory* factory : library->factories()) {
    std::string name = factory->typeName ? factory->typeName : "";
    auto it = types_.find(name);
    if (it != types_.end() && it->second.file != file)
      throw PluginError(file, "provides activity type '" + name + "', already loaded from " +
                                  it->second.file);
    if (!seen.insert(name).second)
      throw PluginError(file, "registers activity type '" + name + "' twice");
    names.push_back(name);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = types_.begin(); it != types_.end();)
    it = it->second.file == file ? types_.erase(it) : std::next(it);
  for (const ActivityFactory* factory : library->factories())
    types_[factory->typeName] = ActivityType{factory->typeName, file, factory, library};
  return names;
}

const ActivityType* PluginLoader::find(const std::string& name) const {
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> PluginLoader::typesOf(const std::string& file) const {
  std::vector<std::string> out;
  for (const auto& [name, type] : types_)
    if (type.file == file) out.push_back(name);
  return out;
}

std::vector<ActivityType> PluginLoader::types() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<ActivityType> out;
  for (const auto& [name, type] : types_) out.push_back(type);
  return out;
}

std::map<std::string, std::vector<std::string>> PluginLoader::files() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, std::vector<std::string>> out;
  for (const auto& [name, type] : types_)
    if (type.library) out[type.file].push_back(name);  // built-in types come from no file
  return out;
}

std::string bundledPluginFolder() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path().parent_path() / "lib" / "relact" / "plugins").string();
}

}  // namespace relact::internal
