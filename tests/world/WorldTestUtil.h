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

/// A box-shaped object at `pos`: fixed (a table, a shelf) or free with `mass` kg.
inline internal::ObjectSpec box(const std::string& name, const Eigen::Vector3d& size,
                                const Eigen::Vector3d& pos, bool fixed, double mass = 0.1) {
  internal::ObjectSpec o;
  o.info.name = name;
  o.info.shape.type = ShapeType::Box;
  o.info.shape.size = size;
  o.info.pose.translation() = pos;
  o.info.fixed = fixed;
  o.mass = mass;
  return o;
}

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
