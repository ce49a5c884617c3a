#pragma once
// Helpers shared by the world tests: robot paths, temporary files, small scenarios.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "world/SimWorld.h"
#include "world/WorldSpec.h"

namespace relact::test {

inline std::string robotPath(const std::string& name) {
  return std::string(RELACT_ROBOTS_DIR) + "/" + name;
}

inline std::string iiwaPath() {
  return std::string(RELACT_THIRD_PARTY_ROBOTS) + "/kuka_iiwa/model.urdf";
}

inline bool haveIiwa() {
  return std::filesystem::exists(iiwaPath());
}

/// A file under the build's temp dir, removed when the object goes.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& content)
      : path_((std::filesystem::temp_directory_path() /
               ("relact_world_" + std::to_string(::getpid()) + "_" + name))
                  .string()) {
    std::ofstream(path_) << content;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Parses `world:` YAML text as if it were in `file`.
inline internal::WorldSpec parseWorld(const std::string& yaml,
                                      const std::string& file = "/tmp/scenario.yaml") {
  return internal::parseWorldSpec(YAML::Load(yaml), file);
}

}  // namespace relact::test
