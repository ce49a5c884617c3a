// The recording's scene keeps the robot's visual geometry (meshes with their own origins) apart
// from its collision geometry (the spheres and capsules the simulation and planners use).
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "record/McapReader.h"
#include "record/RunRecorder.h"

using namespace relact::internal;

TEST_SUITE("record") {
  TEST_CASE("the scene lists visuals (mesh, origin, scale) and collision bodies separately") {
    const std::string file = (std::filesystem::temp_directory_path() /
                              ("relact-scene-" + std::to_string(::getpid()) + ".mcap"))
                                 .string();
    {
      SceneDescription scene;
      scene.linkNames = {"base", "hand"};
      relact::LinkVisual mesh;
      mesh.link = 1;
      mesh.isMesh = true;
      mesh.meshFileAsWritten = "meshes/hand.stl";
      mesh.meshScale = Eigen::Vector3d(0.001, 0.001, 0.001);
      mesh.pose.translation() = Eigen::Vector3d(0, 0, 0.05);
      relact::LinkVisual box;
      box.link = 0;
      box.shape.type = relact::ShapeType::Box;
      box.shape.size = Eigen::Vector3d(0.1, 0.2, 0.3);
      scene.visuals = {mesh, box};
      relact::CollisionBody sphere;
      sphere.link = 1;
      sphere.a = sphere.b = Eigen::Vector3d(0, 0, 0.02);
      sphere.radius = 0.04;
      scene.collision = {sphere};
      RunRecorder recorder(file);
      recorder.recordScene(0.0, scene);
      recorder.close();
    }
    McapReader reader(file);
    std::filesystem::remove(file);
    nlohmann::json scene;
    for (const McapMessage& m : reader.messages())
      if (reader.topic(m) == "/relact/scene") scene = nlohmann::json::parse(m.data);
    REQUIRE(scene["visuals"].size() == 2);
    CHECK(scene["visuals"][0]["link"] == "hand");
    CHECK(scene["visuals"][0]["mesh"] == "meshes/hand.stl");
    CHECK(scene["visuals"][0]["pos"][2] == doctest::Approx(0.05));
    CHECK(scene["visuals"][0]["scale"][0] == doctest::Approx(0.001));
    CHECK(scene["visuals"][1]["shape"] == "box");
    CHECK(scene["visuals"][1]["size"][2] == doctest::Approx(0.3));
    REQUIRE(scene["collision"].size() == 1);
    CHECK(scene["collision"][0]["link"] == "hand");
    CHECK(scene["collision"][0]["radius"] == doctest::Approx(0.04));
    CHECK(scene["collision"][0]["a"][2] == doctest::Approx(0.02));
  }
}
