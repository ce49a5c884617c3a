#include "record/RecordingSchemas.h"

#include "record/RunRecorder.h"

namespace relact::internal {

namespace {

constexpr const char* kPose = R"({"type":"object","properties":{"name":{"type":"string"},)"
                              R"("pos":{"type":"array","items":{"type":"number"}},)"
                              R"("quat":{"type":"array","items":{"type":"number"},)"
                              R"("description":"x, y, z, w"}}})";

const std::string& poseList(const char* key) {
  static std::string frames = std::string(R"({"type":"object","properties":{"t":{"type":"number"},")") +
                              "frames" + R"(":{"type":"array","items":)" + kPose + "}}}";
  static std::string objects = std::string(R"({"type":"object","properties":{"t":{"type":"number"},")") +
                               "objects" + R"(":{"type":"array","items":)" + kPose + "}}}";
  return std::string(key) == "frames" ? frames : objects;
}

}  // namespace

const std::array<ChannelSchema, 8>& recordingSchemas() {
  static const std::array<ChannelSchema, 8> schemas{{
      {topics::kScene, "relact.Scene",
       R"({"type":"object","description":"Everything needed to draw the run: the URDF text, joint and link names, frame aliases, objects with shapes and initial poses; meshes are attachments named as in the URDF","properties":{"name":{"type":"string"},"scenario":{"type":"string"},"rate_hz":{"type":"number"},"clock":{"type":"string"},"urdf_path":{"type":"string"},"urdf":{"type":"string"},"joint_names":{"type":"array","items":{"type":"string"}},"link_names":{"type":"array","items":{"type":"string"}},"base":{"type":"object"},"q0":{"type":"array","items":{"type":"number"}},"frames":{"type":"array","items":{"type":"object","properties":{"name":{"type":"string"},"link":{"type":"string"},"pos":{"type":"array"},"quat":{"type":"array"}}}},"objects":{"type":"array","items":{"type":"object","properties":{"name":{"type":"string"},"shape":{"type":"string","enum":["box","sphere","cylinder","capsule"]},"size":{"type":"array"},"radius":{"type":"number"},"length":{"type":"number"},"pos":{"type":"array"},"quat":{"type":"array"},"fixed":{"type":"boolean"}}}},"visuals":{"type":"array","description":"URDF visual elements: link, pos, quat (in the link frame), and mesh (the attachment's name) with scale, or shape with size, radius, length","items":{"type":"object"}},"collision":{"type":"array","description":"what the simulation and the planners collide with, apart from the visuals: sphere-swept segments a-b (link frame) of radius; a == b is a sphere","items":{"type":"object","properties":{"link":{"type":"string"},"a":{"type":"array","items":{"type":"number"}},"b":{"type":"array","items":{"type":"number"}},"radius":{"type":"number"}}}},"meshes":{"type":"array","items":{"type":"string"}}}})"},
      {topics::kFacts, "relact.FactChange",
       R"({"type":"object","properties":{"t":{"type":"number","description":"simulation seconds"},"op":{"type":"string","enum":["add","del"]},"fact":{"type":"string","description":"the fact as printed, with its parameters"}},"required":["t","op","fact"]})"},
      {topics::kActivityStates, "relact.ActivityState",
       R"({"type":"object","properties":{"t":{"type":"number"},"op":{"type":"string","enum":["add","del"]},"activity":{"type":"string","description":"the activity's fact without parameters, e.g. Control pos endeff objA"},"state":{"type":"string","description":"configure, running, conv, abort, error, fileerr, moveerr or s<N>"},"fact":{"type":"string"}},"required":["t","op","activity","state"]})"},
      {topics::kJoints, "relact.JointState",
       R"({"type":"object","description":"joint positions and velocities in the scene's joint_names order, at most 100 Hz","properties":{"t":{"type":"number"},"q":{"type":"array","items":{"type":"number"}},"qdot":{"type":"array","items":{"type":"number"}}},"required":["t","q","qdot"]})"},
      {topics::kFrames, "relact.FramePoses", poseList("frames").c_str()},
      {topics::kObjects, "relact.ObjectPoses", poseList("objects").c_str()},
      {topics::kTrajectories, "relact.Trajectory",
       R"({"type":"object","description":"a trajectory file as an activity wrote it","properties":{"t":{"type":"number"},"file":{"type":"string"},"joints":{"type":"array","items":{"type":"string"}},"times":{"type":"array","items":{"type":"number"}},"q":{"type":"array","items":{"type":"array","items":{"type":"number"}}}}})"},
      {topics::kLog, "relact.Log",
       R"({"type":"object","properties":{"t":{"type":"number"},"level":{"type":"string","enum":["debug","info","warning","error"]},"who":{"type":"string"},"message":{"type":"string"}},"required":["t","level","who","message"]})"},
  }};
  return schemas;
}

}  // namespace relact::internal
