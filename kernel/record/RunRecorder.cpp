#include "record/RunRecorder.h"

#include <cmath>

#include "record/JsonText.h"
#include "record/RecordingSchemas.h"
#include "relact/ShapeGeometry.h"

namespace relact::internal {

using json::appendArray;
using json::appendNumber;
using json::appendString;

namespace {

enum ChannelIndex { Scene, Facts, ActivityStates, Joints, Frames, Objects, Trajectories, Log };

constexpr double kChunkSeconds = 1.0;
constexpr std::size_t kChunkBytes = 1 << 20;

std::string header(double t) {
  std::string out = "{\"t\":";
  appendNumber(out, t);
  return out;
}

void appendPose(std::string& out, const Eigen::Isometry3d& pose) {
  Eigen::Quaterniond q(pose.rotation());
  out += ",\"pos\":";
  appendArray(out, Eigen::Vector3d(pose.translation()));
  out += ",\"quat\":";
  appendArray(out, Eigen::Vector4d(q.x(), q.y(), q.z(), q.w()));
}

void appendPoses(std::string& out, const std::vector<PoseSample>& poses) {
  out.push_back('[');
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i) out.push_back(',');
    out += "{\"name\":";
    appendString(out, poses[i].name);
    appendPose(out, poses[i].pose);
    out.push_back('}');
  }
  out.push_back(']');
}

void appendStrings(std::string& out, const std::vector<std::string>& items) {
  out.push_back('[');
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out.push_back(',');
    appendString(out, items[i]);
  }
  out.push_back(']');
}

void appendObject(std::string& out, const relact::ObjectInfo& o) {
  out += "{\"name\":";
  appendString(out, o.name);
  out += ",\"shape\":";
  appendString(out, relact::shapeTypeName(o.shape.type));
  out += ",\"size\":";
  appendArray(out, o.shape.size);
  out += ",\"radius\":";
  appendNumber(out, o.shape.radius);
  out += ",\"length\":";
  appendNumber(out, o.shape.length);
  appendPose(out, o.pose);
  out += o.fixed ? ",\"fixed\":true}" : ",\"fixed\":false}";
}

void appendVisual(std::string& out, const relact::LinkVisual& v,
                  const std::vector<std::string>& links) {
  out += "{\"link\":";
  appendString(out, v.link >= 0 && v.link < static_cast<int>(links.size()) ? links[v.link] : "");
  appendPose(out, v.pose);
  if (v.isMesh) {
    out += ",\"mesh\":";
    appendString(out, v.meshFileAsWritten);
    out += ",\"scale\":";
    appendArray(out, v.meshScale);
  } else {
    out += ",\"shape\":";
    appendString(out, relact::shapeTypeName(v.shape.type));
    out += ",\"size\":";
    appendArray(out, v.shape.size);
    out += ",\"radius\":";
    appendNumber(out, v.shape.radius);
    out += ",\"length\":";
    appendNumber(out, v.shape.length);
  }
  out.push_back('}');
}

/// A collision body as a sphere-swept segment a-b in its link's frame (a == b: a sphere).
void appendCollisionBody(std::string& out, const relact::CollisionBody& b,
                         const std::vector<std::string>& links) {
  out += "{\"link\":";
  appendString(out, b.link >= 0 && b.link < static_cast<int>(links.size()) ? links[b.link] : "");
  out += ",\"a\":";
  appendArray(out, b.a);
  out += ",\"b\":";
  appendArray(out, b.b);
  out += ",\"radius\":";
  appendNumber(out, b.radius);
  out.push_back('}');
}

std::string sceneJson(double t, const SceneDescription& s) {
  std::string out = header(t);
  out += ",\"name\":";
  appendString(out, s.name);
  out += ",\"scenario\":";
  appendString(out, s.scenarioFile);
  out += ",\"rate_hz\":";
  appendNumber(out, s.rateHz);
  out += ",\"clock\":";
  appendString(out, s.clock);
  out += ",\"urdf_path\":";
  appendString(out, s.urdfPath);
  out += ",\"urdf\":";
  appendString(out, s.urdfText);
  out += ",\"joint_names\":";
  appendStrings(out, s.jointNames);
  out += ",\"link_names\":";
  appendStrings(out, s.linkNames);
  out += ",\"base\":{\"name\":\"base\"";
  appendPose(out, s.basePose);
  out += "},\"q0\":";
  appendArray(out, s.q0);
  out += ",\"frames\":[";
  for (std::size_t i = 0; i < s.frames.size(); ++i) {
    out += i ? ",{\"name\":" : "{\"name\":";
    appendString(out, s.frames[i].name);
    out += ",\"link\":";
    appendString(out, s.frames[i].link);
    appendPose(out, s.frames[i].offset);
    out.push_back('}');
  }
  out += "],\"objects\":[";
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    if (i) out.push_back(',');
    appendObject(out, s.objects[i]);
  }
  out += "],\"visuals\":[";
  for (std::size_t i = 0; i < s.visuals.size(); ++i) {
    if (i) out.push_back(',');
    appendVisual(out, s.visuals[i], s.linkNames);
  }
  out += "],\"collision\":[";
  for (std::size_t i = 0; i < s.collision.size(); ++i) {
    if (i) out.push_back(',');
    appendCollisionBody(out, s.collision[i], s.linkNames);
  }
  out += "],\"meshes\":";
  std::vector<std::string> meshes;
  for (const auto& [name, data] : s.meshes) meshes.push_back(name);
  appendStrings(out, meshes);
  out.push_back('}');
  return out;
}

}  // namespace

std::uint64_t toNanoseconds(double t) {
  return t <= 0 ? 0 : static_cast<std::uint64_t>(std::llround(t * 1e9));
}

RunRecorder::RunRecorder(const std::string& path)
    : path_(path), writer_(std::make_unique<McapWriter>(path, "relact")) {
  for (const ChannelSchema& c : recordingSchemas()) {
    std::uint16_t schema = writer_->addSchema(c.schemaName, "jsonschema", c.jsonSchema);
    channels_.push_back(writer_->addChannel(c.topic, schema, "json"));
    topicNames_.push_back(c.topic);
  }
  writer_->flush();  // a run killed before its first chunk still leaves an MCAP file
}

RunRecorder::~RunRecorder() {
  close();
}

void RunRecorder::setTap(Tap tap) {
  std::lock_guard<std::mutex> lock(mutex_);
  tap_ = std::move(tap);
}

void RunRecorder::setAttachmentTap(AttachmentTap tap) {
  std::lock_guard<std::mutex> lock(mutex_);
  attachmentTap_ = std::move(tap);
}

void RunRecorder::write(int channel, double t, const std::string& json) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!writer_) return;
  std::uint64_t ns = toNanoseconds(t);
  writer_->write(channels_[channel], ns, json);
  if (chunkOpenedAt_ < 0) chunkOpenedAt_ = t;
  if (tap_) tap_(topicNames_[channel], ns, json);
}

void RunRecorder::recordScene(double t, const SceneDescription& scene) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!writer_) return;
    for (const auto& [name, data] : scene.meshes) {
      writer_->addAttachment(name, "model/stl", data, toNanoseconds(t));
      if (attachmentTap_) attachmentTap_(name, data);
    }
    writer_->flush();
  }
  write(Scene, t, sceneJson(t, scene));
}

void RunRecorder::recordFact(double t, bool added, const std::string& fact) {
  std::string out = header(t);
  out += added ? ",\"op\":\"add\",\"fact\":" : ",\"op\":\"del\",\"fact\":";
  appendString(out, fact);
  out.push_back('}');
  write(Facts, t, out);
}

void RunRecorder::recordActivityState(double t, bool added, const std::string& activity,
                                      const std::string& state, const std::string& fact) {
  std::string out = header(t);
  out += added ? ",\"op\":\"add\",\"activity\":" : ",\"op\":\"del\",\"activity\":";
  appendString(out, activity);
  out += ",\"state\":";
  appendString(out, state);
  out += ",\"fact\":";
  appendString(out, fact);
  out.push_back('}');
  write(ActivityStates, t, out);
}

void RunRecorder::recordJoints(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  std::string out = header(t);
  out += ",\"q\":";
  appendArray(out, q);
  out += ",\"qdot\":";
  appendArray(out, qdot);
  out.push_back('}');
  write(Joints, t, out);
}

void RunRecorder::recordFrames(double t, const std::vector<PoseSample>& frames) {
  std::string out = header(t);
  out += ",\"frames\":";
  appendPoses(out, frames);
  out.push_back('}');
  write(Frames, t, out);
}

void RunRecorder::recordObjects(double t, const std::vector<PoseSample>& objects) {
  std::string out = header(t);
  out += ",\"objects\":";
  appendPoses(out, objects);
  out.push_back('}');
  write(Objects, t, out);
}

void RunRecorder::recordTrajectory(double t, const std::string& file,
                                   const std::vector<std::string>& joints,
                                   const std::vector<double>& times,
                                   const std::vector<std::vector<double>>& configurations) {
  std::string out = header(t);
  out += ",\"file\":";
  appendString(out, file);
  out += ",\"joints\":";
  appendStrings(out, joints);
  out += ",\"times\":";
  appendArray(out, times);
  out += ",\"q\":[";
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    if (i) out.push_back(',');
    appendArray(out, configurations[i]);
  }
  out += "]}";
  write(Trajectories, t, out);
}

void RunRecorder::recordLog(double t, const std::string& level, const std::string& who,
                            const std::string& message) {
  std::string out = header(t);
  out += ",\"level\":";
  appendString(out, level);
  out += ",\"who\":";
  appendString(out, who);
  out += ",\"message\":";
  appendString(out, message);
  out.push_back('}');
  write(Log, t, out);
}

void RunRecorder::maybeFlush(double t) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!writer_ || chunkOpenedAt_ < 0) return;
  if (t - chunkOpenedAt_ < kChunkSeconds && writer_->chunkBytes() < kChunkBytes) return;
  writer_->flushChunk();
  chunkOpenedAt_ = -1.0;
}

void RunRecorder::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (writer_) writer_->close();
  writer_.reset();
}

}  // namespace relact::internal
