// ObjectDetector (docs/activities.md, thesis §4.2): a simulated sensor that reports the world's
// ground truth as facts, with Gaussian noise on the positions (docs/sensors.md).
//   (ObjectDetector){ rate=10 noise=0.002 seed=1 objects="objA table" on_tol=0.01 }
// While its fact holds: (object X) for every detected object, (pose X){ pos=[x,y,z] } updated
// `rate` times a second, (on X Y) while X rests on Y (from the true poses, so that the noise
// does not make it flicker). Removing the fact removes them. ERROR: a bad parameter, or no world.
#include <relact/sdk.h>

#include <algorithm>
#include <charconv>
#include <random>
#include <set>

#include "DetectorParams.h"
#include "Resting.h"

namespace {

/// Shortest text that reads back to the same double, so that the fact holds the exact value.
std::string exact(double x) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, end) : std::to_string(x);
}

std::string vectorText(const Eigen::Vector3d& v) {
  return "[" + exact(v.x()) + "," + exact(v.y()) + "," + exact(v.z()) + "]";
}

}  // namespace

struct ObjectDetector : relact::ActivityS {
  void configure() override {
    std::vector<std::string> names;
    for (const auto& o : world().objects()) names.push_back(o.name);
    params_ = relact::internal::readDetectorParams(*this, names);
    random_.seed(params_.seed);
    adoptExistingFacts();
  }

  void activitySpinnerStep(double) override {
    if (statenum != relact::RUNNING || activityTime < nextUpdate_ - 1e-9) return;
    const double period = 1.0 / params_.rate;
    while (nextUpdate_ <= activityTime + 1e-9) nextUpdate_ += period;
    update();
  }

  ~ObjectDetector() override {
    readings_.removeAll();
    on_.removeAll();
  }

 private:
  /// The detector owns the facts about the objects it detects: after a hot reload (or a fact
  /// written by hand) it takes over what is there, so that it also removes what ends.
  void adoptExistingFacts() {
    for (const auto& o : params_.objects) {
      for (const char* predicate : {"object", "pose"})
        readings_.adopt("(" + std::string(predicate) + " " + o + ")");
      for (const auto& other : params_.objects) on_.adopt("(on " + o + " " + other + ")");
    }
  }

  void update() {
    std::vector<relact::ObjectInfo> seen;
    for (const auto& o : world().objects())
      if (detects(o.name)) seen.push_back(o);
    for (const auto& o : seen) {
      readings_.set("(object " + o.name + ")");
      readings_.set("(pose " + o.name + ")", "{ pos=" + vectorText(noisy(o)) + " }");
    }
    updateOn(seen);
  }

  void updateOn(const std::vector<relact::ObjectInfo>& seen) {
    std::set<std::string> now;
    for (const auto& x : seen)
      for (const auto& y : seen)
        if (x.name != y.name && relact::internal::restsOn(x, y, params_.onTolerance))
          now.insert("(on " + x.name + " " + y.name + ")");
    on_.sync(now);
  }

  Eigen::Vector3d noisy(const relact::ObjectInfo& o) {
    Eigen::Vector3d p = o.pose.translation();
    // Three draws per object and update whatever the noise, so that the sequence depends on
    // the seed and the objects only.
    for (int i = 0; i < 3; ++i) p[i] += params_.noise * gaussian_(random_);
    return p;
  }

  bool detects(const std::string& object) const {
    return std::find(params_.objects.begin(), params_.objects.end(), object) !=
           params_.objects.end();
  }

  relact::internal::DetectorParams params_;
  std::mt19937_64 random_;
  std::normal_distribution<double> gaussian_{0.0, 1.0};
  double nextUpdate_ = 0.0;
  relact::OwnedFacts readings_{*this};  ///< (object X), (pose X)
  relact::OwnedFacts on_{*this};        ///< (on X Y)
};

RELACT_REGISTER_ACTIVITY(ObjectDetector, "ObjectDetector")
