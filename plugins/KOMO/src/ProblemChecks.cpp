#include "komo/ProblemChecks.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include <relact/ShapeGeometry.h>

namespace relact::komo {

namespace {

/// Metres with millimetre resolution: "0.036 m".
std::string metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m", value);
  return text;
}

std::string point(const Eigen::Vector3d& p) {
  char text[80];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
  return text;
}

const std::string& linkOf(const KinematicModel& model, int body) {
  return model.linkNames()[model.collisionBodies()[body].link];
}

void targetsInsideFixedObjects(const Problem& p, const std::vector<ObjectInfo>& world,
                               std::vector<std::string>& out) {
  for (const ReachTask& r : p.reach) {
    for (const ObjectInfo& o : world) {
      if (!o.fixed || !o.collide) continue;
      const double d = shapeDistance(o.shape, o.pose, r.target).distance;
      if (d >= 0) continue;
      out.push_back("the target of reach " + r.description + " " + point(r.target) + " lies " +
                    metres(-d) + " inside the fixed object '" + o.name +
                    "': the frame can only get there through contact (give the reach an offset "
                    "out of it)");
    }
  }
}

void framesInsideOwnLinks(const Problem& p, std::vector<std::string>& out) {
  const KinematicModel& m = p.model;
  std::vector<int> reported;
  for (const ReachTask& r : p.reach) {
    if (std::find(reported.begin(), reported.end(), r.frame) != reported.end()) continue;
    reported.push_back(r.frame);
    const KinematicFrame& f = m.frame(r.frame);
    double deepest = 0;
    for (const CollisionBody& c : m.collisionBodies())
      if (c.link == f.link) deepest = std::min(deepest, capsuleDistance(f.offset.translation(), c.a, c.b, c.radius));
    if (deepest >= 0) continue;
    const std::string& link = m.linkNames()[f.link];
    out.push_back("frame '" + f.name + "' lies " + metres(-deepest) +
                  " inside the collision body of its own link '" + link +
                  "': where the frame reaches, " + link +
                  " is in contact (move the frame out of the link, e.g. further along its "
                  "axis)");
  }
}

void unmovablePairs(const Problem& p, std::vector<std::string>& out) {
  // One line per link and object: a meshed link has several spheres.
  std::map<std::pair<int, int>, UnmovablePair> worst;
  for (const UnmovablePair& u : p.unmovable) {
    const std::pair<int, int> key{p.model.collisionBodies()[u.pair.body].link, u.pair.object};
    auto it = worst.find(key);
    if (it == worst.end() || u.distance < it->second.distance) worst[key] = u;
  }
  for (const auto& [key, u] : worst) {
    const std::string& link = p.model.linkNames()[key.first];
    const std::string& object = p.obstacles[key.second].name;
    const std::string where = u.distance < 0 ? metres(-u.distance) + " inside '" + object + "'"
                                             : metres(u.distance) + " from '" + object + "'";
    out.push_back("'" + link + "' is " + where +
                  " at the start and no motion of the joints moves it more than " +
                  metres(u.reach) + ", so it cannot keep the collision margin " + metres(p.margin) +
                  ": that pair is left out of the collision constraint "
                  "(move the object or lower the margin)");
  }
}

}  // namespace

std::vector<std::string> problemWarnings(const Problem& p, const std::vector<ObjectInfo>& world) {
  std::vector<std::string> out;
  targetsInsideFixedObjects(p, world, out);
  framesInsideOwnLinks(p, out);
  unmovablePairs(p, out);
  return out;
}

std::string startCollision(const Problem& p, double tolerance) {
  KinematicData data = p.model.createData();
  data.floatingBase = p.floatingBase;
  p.model.forwardKinematics(p.q0, data);
  Eigen::VectorXd gradient(p.n);
  const CollisionPair* deepest = nullptr;
  double depth = tolerance;
  std::set<std::pair<int, int>> colliding;  // link and object: a meshed link has many spheres
  for (const CollisionPair& pair : p.pairs) {
    const double d = p.model.distance(data, pair.body, p.obstacles[pair.object], gradient);
    if (-d <= tolerance) continue;
    colliding.insert({p.model.collisionBodies()[pair.body].link, pair.object});
    if (-d > depth) {
      depth = -d;
      deepest = &pair;
    }
  }
  if (!deepest) return "";
  std::string message = "the start configuration is in collision: '" +
                        linkOf(p.model, deepest->body) + "' is " + metres(depth) + " inside '" +
                        p.obstacles[deepest->object].name + "'";
  if (colliding.size() > 1)
    message += " (and " + std::to_string(colliding.size() - 1) + " more link-object pairs overlap)";
  return message + "; move the robot out of contact before planning";
}

}  // namespace relact::komo
