#include "LoopbackCyclone.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace relact::test {
namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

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
    setenv("CYCLONEDDS_URI", ("file://" + file).c_str(), 1);
    setenv("RELACT_SHARE_PARTITION", tag.c_str(), 1);
    return tag;
  }();
  return partition;
}

}  // namespace relact::test
