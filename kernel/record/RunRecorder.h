#pragma once
// A run as an MCAP recording (docs/viewer.md): one JSON channel per kind of record, each with
// its JSON schema. Thread-safe: the kernel thread records facts, joints and objects, any thread
// may record log lines. Chunks close after a simulated second (or 1 MiB) and are flushed, so a
// killed run leaves a readable file up to its last chunk.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "record/McapWriter.h"
#include "relact/KinematicModel.h"
#include "relact/Shapes.h"

namespace relact::internal {

/// The topics of a relact recording.
namespace topics {
inline constexpr const char* kScene = "/relact/scene";
inline constexpr const char* kFacts = "/relact/facts";
inline constexpr const char* kActivityStates = "/relact/activity_states";
inline constexpr const char* kJoints = "/relact/joints";
inline constexpr const char* kFrames = "/relact/frames";
inline constexpr const char* kObjects = "/relact/objects";
inline constexpr const char* kTrajectories = "/relact/trajectories";
inline constexpr const char* kLog = "/relact/log";
}  // namespace topics

struct SceneFrame {
  std::string name, link;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
};

/// What the file needs to draw and replay the run without the scenario's files.
struct SceneDescription {
  std::string name, scenarioFile;
  double rateHz = 100.0;
  std::string clock;
  std::string urdfPath, urdfText;  ///< empty without a robot
  std::vector<std::string> jointNames, linkNames;
  Eigen::Isometry3d basePose = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q0;
  std::vector<SceneFrame> frames;
  std::vector<relact::ObjectInfo> objects;
  /// Mesh files the URDF names, by the filename as written there; stored as attachments.
  std::map<std::string, std::string> meshes;
  /// What the robot looks like (URDF <visual>, meshes by the name as written, with their own
  /// origins) and, apart from it, what the simulation and the planners collide with.
  std::vector<relact::LinkVisual> visuals;
  std::vector<relact::CollisionBody> collision;
};

struct PoseSample {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

class RunRecorder {
 public:
  /// A message as it is written: topic, log time in ns, JSON text (for live viewing).
  using Tap = std::function<void(const std::string& topic, std::uint64_t ns, const std::string&)>;

  /// Creates (truncates) the file; throws InputError when it cannot.
  explicit RunRecorder(const std::string& path);
  ~RunRecorder();

  void setTap(Tap tap);
  /// Hands over each attachment (a mesh file) as it is written.
  using AttachmentTap = std::function<void(const std::string& name, const std::string& data)>;
  void setAttachmentTap(AttachmentTap tap);
  void recordScene(double t, const SceneDescription& scene);
  void recordFact(double t, bool added, const std::string& fact);
  /// `activity` is the activity's fact without parameters, e.g. "Control pos endeff objA".
  void recordActivityState(double t, bool added, const std::string& activity,
                           const std::string& state, const std::string& fact);
  void recordJoints(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot);
  void recordFrames(double t, const std::vector<PoseSample>& frames);
  void recordObjects(double t, const std::vector<PoseSample>& objects);
  /// A trajectory file as written ("# relact trajectory v1"): times and configurations.
  void recordTrajectory(double t, const std::string& file, const std::vector<std::string>& joints,
                        const std::vector<double>& times,
                        const std::vector<std::vector<double>>& configurations);
  void recordLog(double t, const std::string& level, const std::string& who,
                 const std::string& message);
  /// Closes the chunk when it spans a simulated second or holds 1 MiB.
  void maybeFlush(double t);
  /// Writes the summary and the footer; later records are dropped.
  void close();
  const std::string& path() const { return path_; }

 private:
  void write(int channel, double t, const std::string& json);

  std::string path_;
  std::mutex mutex_;
  std::unique_ptr<McapWriter> writer_;
  std::vector<std::uint16_t> channels_;
  std::vector<std::string> topicNames_;
  Tap tap_;
  AttachmentTap attachmentTap_;
  double chunkOpenedAt_ = -1.0;
};

/// log time in ns of simulated time t (s).
std::uint64_t toNanoseconds(double t);

}  // namespace relact::internal
