#include "LoopbackCyclone.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>
#include <stdexcept>

namespace relact::test {
namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Removes the folders and files a test process made, at its exit.
struct Leftovers {
  std::vector<std::filesystem::path> paths;
  ~Leftovers() {
    std::error_code ignored;
    for (const auto& p : paths) std::filesystem::remove_all(p, ignored);
  }
};

Leftovers& leftovers() {
  static Leftovers instance;
  return instance;
}

}  // namespace

std::string temporaryFolder(const std::string& name) {
  static int counter = 0;
  auto dir = std::filesystem::temp_directory_path() /
             ("relact-share-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + "-" +
              name);
  std::filesystem::create_directories(dir);
  leftovers().paths.push_back(dir);
  return dir.string();
}

std::string loopbackConfiguration() {
  const std::string docs = readAll(DOCS_SHARING_MD);
  std::size_t mark = docs.find("<!-- loopback configuration");
  std::size_t start = mark == std::string::npos ? mark : docs.find("```xml\n", mark);
  std::size_t end = start == std::string::npos ? start : docs.find("```", start + 7);
  if (end == std::string::npos)
    throw std::runtime_error(std::string(DOCS_SHARING_MD) + ": no loopback xml block");
  return docs.substr(start + 7, end - start - 7);
}

const std::string& useLoopbackCyclone() {
  static const std::string partition = [] {
    auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    std::string tag = "relact-test-" + std::to_string(getpid()) + "-" + std::to_string(now);
    std::string file = (std::filesystem::temp_directory_path() / (tag + ".xml")).string();
    std::ofstream(file) << loopbackConfiguration();
    leftovers().paths.push_back(file);
    setenv("CYCLONEDDS_URI", ("file://" + file).c_str(), 1);
    setenv("RELACT_SHARE_PARTITION", tag.c_str(), 1);
    return tag;
  }();
  return partition;
}

}  // namespace relact::test
