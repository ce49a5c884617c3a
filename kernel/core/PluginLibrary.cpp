#include "core/PluginLibrary.h"

#include <unistd.h>

#include <boost/dll/library_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace relact::internal {
namespace fs = std::filesystem;

struct PluginLibrary::Handle {
  boost::dll::shared_library library;
};

namespace {

std::vector<std::string> listFactorySymbols(const std::string& file) {
  try {
    boost::dll::library_info info(file);
    return info.symbols(RELACT_ACTIVITY_SECTION);
  } catch (const std::exception& e) {
    throw PluginError(file, std::string("not a plugin (not a shared library: ") + e.what() + ")");
  }
}

std::string uniqueCopyPath(const std::string& file, const std::string& cacheDir) {
  // mkstemps creates the file, so no other loader (another kernel in this process, another
  // process sharing the folder) can pick the same path while this copy is mapped.
  fs::create_directories(cacheDir);
  std::string stem = fs::path(file).stem().string();
  std::string path = (fs::path(cacheDir) / (stem + "-XXXXXX.so")).string();
  int fd = mkstemps(path.data(), 3);
  if (fd < 0) throw PluginError(file, "cannot create a copy in " + cacheDir);
  close(fd);
  return path;
}

}  // namespace

PluginLibrary::PluginLibrary(const std::string& file, const std::string& cacheDir)
    : file_(file), handle_(std::make_unique<Handle>()) {
  if (!fs::is_regular_file(file)) throw PluginError(file, "no such file");
  std::vector<std::string> symbols = listFactorySymbols(file);
  if (symbols.empty())
    throw PluginError(file, "no activity factory (the plugin exports no RELACT_REGISTER_ACTIVITY)");
  copy_ = uniqueCopyPath(file, cacheDir);
  fs::copy_file(file, copy_, fs::copy_options::overwrite_existing);
  try {
    handle_->library.load(copy_.c_str(),
                          boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    fs::remove(copy_);
    throw PluginError(file, std::string("cannot be loaded: ") + e.what());
  }
  for (const std::string& symbol : symbols) {
    if (!handle_->library.has(symbol)) continue;
    const ActivityFactory& factory = handle_->library.get_alias<const ActivityFactory>(symbol);
    if (factory.abiVersion != SDK_ABI_VERSION) {
      std::string reason = "built for SDK ABI version " + std::to_string(factory.abiVersion) +
                           ", this kernel has version " + std::to_string(SDK_ABI_VERSION) +
                           " (rebuild the plugin against this SDK)";
      handle_.reset();
      fs::remove(copy_);
      throw PluginError(file, reason);
    }
    factories_.push_back(&factory);
  }
  if (factories_.empty()) {
    handle_.reset();
    fs::remove(copy_);
    throw PluginError(file, "no activity factory could be resolved");
  }
}

PluginLibrary::~PluginLibrary() {
  factories_.clear();
  handle_.reset();
  std::error_code ignored;
  fs::remove(copy_, ignored);
}

bool isPluginFile(const std::string& file) {
  try {
    return !boost::dll::library_info(file).symbols(RELACT_ACTIVITY_SECTION).empty();
  } catch (const std::exception&) {
    return false;
  }
}

bool isMappedIntoProcess(const std::string& path) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(path) != std::string::npos) return true;
  return false;
}

}  // namespace relact::internal
