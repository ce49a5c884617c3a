#include "komo/TrajectoryFile.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace relact::komo {

void writeTrajectory(const std::string& path, const std::vector<std::string>& jointNames,
                     const Eigen::MatrixXd& trajectory, double dt) {
  if (static_cast<Eigen::Index>(jointNames.size()) != trajectory.rows())
    throw std::runtime_error("writeTrajectory: " + std::to_string(jointNames.size()) +
                             " joint names for " + std::to_string(trajectory.rows()) + " rows");
  // Write to a temporary file and rename it, so a reader never sees half a trajectory.
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write the trajectory file '" + path + "'");
  std::fprintf(f, "# relact trajectory v1\n# joints:");
  for (const std::string& name : jointNames) std::fprintf(f, " %s", name.c_str());
  std::fprintf(f, "\n");
  for (Eigen::Index t = 0; t < trajectory.cols(); ++t) {
    std::fprintf(f, "%.17g", static_cast<double>(t) * dt);
    for (Eigen::Index j = 0; j < trajectory.rows(); ++j)
      std::fprintf(f, " %.17g", trajectory(j, t));
    std::fprintf(f, "\n");
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("error writing '" + path + "'");
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot move the trajectory to '" + path + "': " + ec.message());
}

}  // namespace relact::komo
