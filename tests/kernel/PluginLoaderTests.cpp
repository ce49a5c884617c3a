// The loader refuses what is not a usable plugin, naming the file and the reason.
#include <doctest/doctest.h>

#include <filesystem>

#include "core/PluginLoader.h"
#include "relact/Registration.h"

using namespace relact::internal;
namespace fs = std::filesystem;

namespace {
std::string dir(const char* name) { return std::string(TEST_PLUGIN_DIR) + "/" + name; }
std::string cache() { return (fs::temp_directory_path() / "relact-loader-tests").string(); }

PluginError onlyRefusal(const std::vector<std::string>& folders) {
  PluginLoader loader(cache());
  auto refused = loader.loadFolders(folders);
  REQUIRE(refused.size() == 1);
  return refused.front();
}
}  // namespace

TEST_CASE("the loader lists the activity types of a plugin and their file") {
  PluginLoader loader(cache());
  CHECK(loader.loadFolders({dir("good")}).empty());
  const ActivityType* counter = loader.find("Counter");
  REQUIRE(counter);
  CHECK(counter->file == TEST_ACTIVITIES);
  CHECK(loader.find("Thrower"));
  CHECK(loader.find("Forever"));
  CHECK_FALSE(loader.find("Nope"));
  CHECK(loader.files().at(TEST_ACTIVITIES).size() >= 6);
}

TEST_CASE("a file that is not a shared library is refused") {
  PluginError e = onlyRefusal({dir("notaplugin")});
  CHECK(e.file() == dir("notaplugin") + "/README.so");
  CHECK(e.reason().find("not a plugin") != std::string::npos);
}

TEST_CASE("a library without the factory is refused") {
  PluginError e = onlyRefusal({dir("nofactory")});
  CHECK(e.file().find("NoFactory.so") != std::string::npos);
  CHECK(e.reason().find("no activity factory") != std::string::npos);
}

TEST_CASE("a plugin built for another SDK ABI version is refused") {
  PluginError e = onlyRefusal({dir("wrongabi")});
  // WrongAbi.cpp declares this kernel's version + 98.
  const std::string version = std::to_string(relact::internal::SDK_ABI_VERSION + 98);
  CHECK(e.reason().find("SDK ABI version " + version) != std::string::npos);
  CHECK(e.reason().find("rebuild") != std::string::npos);
}

TEST_CASE("a second plugin providing a type already loaded is refused; the first stays") {
  PluginLoader loader(cache());
  auto refused = loader.loadFolders({dir("good"), dir("duplicate")});
  REQUIRE(refused.size() == 1);
  CHECK(refused[0].file().find("Duplicate.so") != std::string::npos);
  CHECK(refused[0].reason().find("'Counter', already loaded from " TEST_ACTIVITIES) !=
        std::string::npos);
  CHECK(loader.find("Counter")->file == TEST_ACTIVITIES);
}

TEST_CASE("a missing plugin folder is reported, not fatal") {
  PluginError e = onlyRefusal({dir("does-not-exist")});
  CHECK(e.reason().find("does not exist") != std::string::npos);
}

TEST_CASE("the library is loaded from a private copy that leaves the process on unload") {
  std::string copy;
  {
    PluginLoader loader(cache());
    loader.loadFile(TEST_ACTIVITIES);
    copy = loader.find("Counter")->library->loadedCopy();
    CHECK(copy != TEST_ACTIVITIES);
    CHECK(isMappedIntoProcess(copy));
  }
  CHECK_FALSE(isMappedIntoProcess(copy));
  CHECK_FALSE(fs::exists(copy));
}
