#include "core/KernelRecorder.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/Kernel.h"
#include "core/Logger.h"
#include "relact/State.h"
#include "relational/FactParser.h"
#include "world/WorldSpec.h"

namespace relact::internal {
namespace fs = std::filesystem;

namespace {

constexpr double kSamplePeriod = 0.01;  // joints, frames and objects at most at 100 Hz

std::string predicateOf(const std::string& fact) {
  auto end = fact.find_first_of(" ){", 1);
  return fact.size() > 1 ? fact.substr(1, end == std::string::npos ? end : end - 1) : "";
}

std::string readWholeFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Eigen::Isometry3d fromRpy(const Eigen::Vector3d& pos, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  pose.translation() = pos;
  return pose;
}

/// The mesh files a URDF names that can be read, by the filename as written in the URDF.
std::map<std::string, std::string> meshesOf(const std::string& urdfText, const fs::path& urdf) {
  std::map<std::string, std::string> out;
  static const std::regex mesh(R"re(<mesh[^>]*filename\s*=\s*"([^"]+)")re");
  for (auto it = std::sregex_iterator(urdfText.begin(), urdfText.end(), mesh);
       it != std::sregex_iterator(); ++it) {
    std::string name = (*it)[1];
    std::string file = name.rfind("file://", 0) == 0 ? name.substr(7) : name;
    fs::path path = fs::path(file).is_absolute() ? fs::path(file) : urdf.parent_path() / file;
    std::error_code ec;
    if (!out.count(name) && fs::is_regular_file(path, ec)) out[name] = readWholeFile(path);
  }
  return out;
}

struct FileStamp {
  fs::file_time_type time;
  std::uintmax_t size = 0;
  bool operator==(const FileStamp& o) const { return time == o.time && size == o.size; }
};

}  // namespace

struct KernelRecorder::Impl {
  Kernel& kernel;
  RunRecorder recorder;
  std::string outputDir;
  bool sceneWritten = false;
  bool finished = false;
  double lastSample = -1.0;
  std::vector<PoseSample> lastObjects;
  std::vector<std::pair<std::string, int>> frameIds;  ///< recorded frames and their ids
  std::map<std::string, FileStamp> trajectoryStamps;
  KinematicData data;

  Impl(Kernel& k, const std::string& path, const std::string& out)
      : kernel(k), recorder(path), outputDir(out) {
    trajectoryStamps = stamps();  // files from earlier runs are not this run's plans
  }

  void onFact(const FactEvent& e) {
    ensureScene();
    bool added = e.op == ChangeOp::Add;
    recorder.recordFact(e.time, added, e.fact);
    std::string predicate = predicateOf(e.fact);
    if (relact::isStateName(predicate)) recordState(e, added);
    if (added && (predicate == "conv" || predicate == "runTrajectory")) scanTrajectories(e.time);
  }

  void recordState(const FactEvent& e, bool added) {
    Fact fact = parseFact(e.fact, "recorder");
    if (fact.symbols.size() < 2 || !kernel.plugins().find(fact.symbols[1])) return;
    std::string activity;
    for (std::size_t i = 1; i < fact.symbols.size(); ++i)
      activity += (i > 1 ? " " : "") + fact.symbols[i];
    recorder.recordActivityState(e.time, added, activity, fact.symbols[0], e.fact);
  }

  void onTick() {
    ensureScene();
    double t = kernel.time();
    if (t - lastSample >= kSamplePeriod - 1e-9) sample(t);
    recorder.maybeFlush(t);
  }

  void ensureScene() {
    if (sceneWritten) return;
    sceneWritten = true;
    recorder.recordScene(kernel.time(), describeScene());
    sample(kernel.time());
  }

  SceneDescription describeScene() {
    const Scenario& scenario = kernel.scenario();
    SceneDescription s;
    s.name = scenario.name;
    s.scenarioFile = scenario.file;
    s.rateHz = scenario.kernel.rateHz;
    s.clock = scenario.kernel.clock == ClockMode::Realtime ? "realtime" : "lockstep";
    World* world = kernel.world();
    if (!world) return s;
    s.objects = world->objects();
    Robot* robot = world->robot();
    if (!robot) return s;
    const WorldSpec& spec = *scenario.world;
    const KinematicModel& model = robot->model();
    s.urdfPath = spec.robot->urdfPath;
    s.urdfText = readWholeFile(s.urdfPath);
    s.meshes = meshesOf(s.urdfText, s.urdfPath);
    s.jointNames = model.jointNames();
    s.linkNames = model.linkNames();
    s.visuals = model.visuals();
    s.collision = model.collisionBodies();
    s.basePose = model.basePose();
    s.q0 = robot->state().q;
    for (const FrameAlias& f : spec.robot->frames) {
      s.frames.push_back({f.name, f.link, fromRpy(f.pos, f.rpy)});
      frameIds.emplace_back(f.name, model.frameId(f.name));
    }
    const std::string& tip = model.linkNames().back();
    frameIds.emplace_back(tip, model.frameId(tip));
    data = model.createData();
    return s;
  }

  void sample(double t) {
    lastSample = t;
    World* world = kernel.world();
    if (!world) return;
    if (Robot* robot = world->robot()) {
      RobotState state = robot->state();
      recorder.recordJoints(t, state.q, state.qdot);
      recordFrames(t, robot->model(), state.q);
    }
    std::vector<PoseSample> objects;
    for (const ObjectInfo& o : world->objects()) objects.push_back({o.name, o.pose});
    if (moved(objects)) {
      recorder.recordObjects(t, objects);
      lastObjects = std::move(objects);
    }
  }

  void recordFrames(double t, const KinematicModel& model, const Eigen::VectorXd& q) {
    if (frameIds.empty()) return;
    model.forwardKinematics(q, data);
    std::vector<PoseSample> frames;
    for (const auto& [name, id] : frameIds)
      if (id >= 0) frames.push_back({name, model.framePose(data, id)});
    recorder.recordFrames(t, frames);
  }

  bool moved(const std::vector<PoseSample>& objects) const {
    if (objects.size() != lastObjects.size()) return true;
    for (std::size_t i = 0; i < objects.size(); ++i)
      if (!objects[i].pose.isApprox(lastObjects[i].pose, 1e-12)) return true;
    return false;
  }

  std::map<std::string, FileStamp> stamps() const {
    std::map<std::string, FileStamp> out;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(outputDir, ec)) {
      if (!entry.is_regular_file(ec) || entry.path().extension() == ".mcap") continue;
      out[entry.path().string()] = {entry.last_write_time(ec), entry.file_size(ec)};
    }
    return out;
  }

  void scanTrajectories(double t) {
    for (const auto& [path, stamp] : stamps()) {
      auto it = trajectoryStamps.find(path);
      if (it != trajectoryStamps.end() && it->second == stamp) continue;
      trajectoryStamps[path] = stamp;
      recordTrajectoryFile(t, path);
    }
  }

  void recordTrajectoryFile(double t, const std::string& path) {
    std::ifstream in(path);
    std::string line;
    if (!std::getline(in, line) || line.rfind("# relact trajectory v1", 0) != 0) return;
    std::vector<std::string> joints;
    std::vector<double> times;
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
      std::istringstream words(line);
      if (line.rfind("# joints:", 0) == 0) {
        words.ignore(9);
        for (std::string j; words >> j;) joints.push_back(j);
        continue;
      }
      if (line.empty() || line[0] == '#') continue;
      double time = 0;
      if (!(words >> time)) return;
      std::vector<double> q;
      for (double v; words >> v;) q.push_back(v);
      times.push_back(time);
      rows.push_back(std::move(q));
    }
    recorder.recordTrajectory(t, fs::path(path).filename().string(), joints, times, rows);
  }
};

KernelRecorder::KernelRecorder(Kernel& kernel, const std::string& path,
                               const std::string& outputDir)
    : impl_(std::make_shared<Impl>(kernel, path, outputDir)) {
  std::shared_ptr<Impl> impl = impl_;
  kernel.addListener([impl](const FactEvent& e) { impl->onFact(e); });
  kernel.addTickListener([impl] { impl->onTick(); });
  kernel.logger().addObserver(
      [impl](double t, LogLevel level, const std::string& who, const std::string& message) {
        impl->recorder.recordLog(t, levelName(level), who, message);
      });
}

KernelRecorder::~KernelRecorder() {
  finish();
}

void KernelRecorder::setTap(RunRecorder::Tap tap, RunRecorder::AttachmentTap attachments) {
  impl_->recorder.setTap(std::move(tap));
  impl_->recorder.setAttachmentTap(std::move(attachments));
}

void KernelRecorder::finish() {
  if (impl_->finished) return;
  impl_->finished = true;
  impl_->ensureScene();
  if (impl_->kernel.time() > impl_->lastSample + 1e-9) impl_->sample(impl_->kernel.time());
  impl_->recorder.close();
}

const std::string& KernelRecorder::path() const {
  return impl_->recorder.path();
}

}  // namespace relact::internal
