// The KOMO activity on the third-party KUKA iiwa with its real STL meshes
// (RELACT_THIRD_PARTY_ROBOTS/kuka_iiwa_meshes), reaching over a table that reaches under the
// base (centred 0.2 m in front of it) with a 10 cm collision margin. lbr_iiwa_link_1's lowest
// fitted sphere is 6.5 cm above the table and only turns about joint 1's axis, through it: no
// motion gives it the margin. Held anyway, that pair made KOMO report "a constraint is violated
// by 0.035 after 200 iterations"; now it is named before the first iteration, left out, and the
// plan converges while every other link keeps the margin.
// ctest: plugin.KOMO.iiwa_meshes; exits 77 (ctest: skipped) when the folder is absent.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>
#include <relact/testing/Harness.h>
#include <cstdlib>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using relact::testing::Harness;
namespace fs = std::filesystem;

namespace {

std::string urdfPath() {
  return std::string(RELACT_THIRD_PARTY_ROBOTS) + "/kuka_iiwa_meshes/model.urdf";
}

std::string scenario() {
  return "kernel: { rate_hz: 100 }\n"
         "world:\n"
         "  robot:\n"
         "    urdf: " +
         urdfPath() +
         "\n"
         "    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]\n"
         "    frames: { endeff: { link: lbr_iiwa_link_7, pos: [0, 0, 0.1] } }\n"
         "  objects:\n"
         "    - { name: table, shape: box, size: [0.8, 0.8, 0.05], pos: [0.2, 0, 0.0], "
         "fixed: true }\n"
         "    - { name: objA, shape: sphere, radius: 0.03, pos: [0.55, 0.25, 0.055] }\n";
}

const char* const kSpecs =
    "T: 100\nduration: 4.0\nobjectives:\n"
    "  - { type: reach, frame: endeff, target: objA, offset: [0, 0, 0.05] }\n"
    "  - { type: rest }\n"
    "constraints:\n"
    "  - { type: collision, margin: 0.1, objects: [table] }\n"
    "  - { type: joint_limits, margin: 0.02 }\n";

/// The joint rows of a trajectory file (docs/trajectory-format.md), one column per step.
Eigen::MatrixXd readJoints(const std::string& path, int dof) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "cannot read " << path);
  std::string line;
  std::vector<Eigen::VectorXd> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double t = 0;
    fields >> t;
    Eigen::VectorXd q(dof);
    for (int j = 0; j < dof; ++j) fields >> q[j];
    rows.push_back(q);
  }
  Eigen::MatrixXd m(dof, static_cast<Eigen::Index>(rows.size()));
  for (std::size_t c = 0; c < rows.size(); ++c) m.col(static_cast<Eigen::Index>(c)) = rows[c];
  return m;
}

}  // namespace

TEST_CASE("a link no motion can lift off the table is named and left out; the reach converges") {
  std::string dir = (fs::temp_directory_path() / "relact-komo-iiwa-XXXXXX").string();
  REQUIRE(mkdtemp(dir.data()) != nullptr);
  std::ofstream(dir + "/specs.yaml") << kSpecs;
  relact::testing::HarnessOptions options;
  options.outputDir = dir;
  Harness h(scenario(), {KOMO_PLUGIN}, options);
  h.fact("(KOMO){ specs=\"" + dir + "/specs.yaml\" }");
  const bool converged = h.runUntil("(conv KOMO)", 3.0);
  std::string warnings;
  for (const std::string& line : h.log())
    if (line.find("warning") != std::string::npos && line.find("KOMO: ") != std::string::npos)
      warnings += line + "\n";
  INFO("warnings:\n" << warnings);
  INFO("error: " << (h.query("(error KOMO)").empty() ? "" : h.query("(error KOMO)").front()));
  REQUIRE(converged);
  CHECK(warnings.find("'lbr_iiwa_link_1' is 0.06") != std::string::npos);
  CHECK(warnings.find("m from 'table' at the start and no motion of the joints moves it more "
                      "than 0.00") != std::string::npos);
  CHECK(warnings.find("cannot keep the collision margin 0.100 m: that pair is left out") !=
        std::string::npos);
  CHECK(warnings.find("lbr_iiwa_link_2") == std::string::npos);  // only the link that cannot

  // Checked on the written plan: every other moving link keeps the margin; link 1 stays where
  // it was, clear of the table.
  const relact::KinematicModel& m = h.world()->robot()->model();
  const Eigen::MatrixXd plan = readJoints(dir + "/trajectory.dat", m.dof());
  REQUIRE(plan.cols() == 101);
  const relact::ObjectInfo table = *h.world()->object("table");
  relact::KinematicData d = m.createData();
  Eigen::VectorXd g(m.dof());
  double others = 1e9, link1 = 1e9;
  for (int t = 0; t < plan.cols(); ++t) {
    m.forwardKinematics(plan.col(t), d);
    for (int b = 0; b < static_cast<int>(m.collisionBodies().size()); ++b) {
      const int link = m.collisionBodies()[b].link;
      if (!m.linkMoves(link)) continue;
      const double distance = m.distance(d, b, table, g);
      double& smallest = m.linkNames()[link] == "lbr_iiwa_link_1" ? link1 : others;
      smallest = std::min(smallest, distance);
    }
  }
  CHECK(others >= 0.1 - 1e-3);
  CHECK(link1 > 0.06);
  fs::remove_all(dir);
}

int main(int argc, char** argv) {
  if (!fs::exists(urdfPath())) {
    std::printf("skipped: %s is absent (set RELACT_THIRD_PARTY_ROBOTS)\n", urdfPath().c_str());
    return 77;
  }
  doctest::Context context(argc, argv);
  return context.run();
}
