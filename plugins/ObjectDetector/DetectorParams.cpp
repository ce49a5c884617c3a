#include "DetectorParams.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace relact::internal {
namespace {

const std::vector<std::string> kKnownKeys = {"objects", "on_tol", "noise", "rate", "seed"};

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// A typo such as nosie=0.1 would otherwise silently mean "no noise".
void rejectUnknownKeys(const ActivityS& a) {
  for (const auto& [key, value] : a.params.values())
    if (std::find(kKnownKeys.begin(), kKnownKeys.end(), key) == kKnownKeys.end())
      throw ActivityException(a.name() + ": unknown parameter " + key + " (known: " +
                              joined(kKnownKeys) + ")");
}

double noiseParam(const ActivityS& a) {
  if (a.params.has("noise") && !a.params.number("noise"))
    throw ActivityException(a.name() + ": parameter noise must be a number");
  const double noise = a.params.numberOr("noise", 0.0);
  if (!(noise >= 0) || !std::isfinite(noise)) {
    std::ostringstream out;
    out << a.name() << ": parameter noise must be a standard deviation >= 0 (m), got " << noise;
    throw ActivityException(out.str());
  }
  return noise;
}

std::uint64_t seedParam(const ActivityS& a) {
  if (a.params.has("seed") && !a.params.number("seed"))
    throw ActivityException(a.name() + ": parameter seed must be a number");
  const double seed = a.params.numberOr("seed", 1.0);
  if (!(seed >= 0) || seed > 1e15 || seed != std::floor(seed)) {
    std::ostringstream out;
    out << a.name() << ": parameter seed must be an integer >= 0, got " << seed;
    throw ActivityException(out.str());
  }
  return static_cast<std::uint64_t>(seed);
}

std::vector<std::string> objectsParam(const ActivityS& a, const std::vector<std::string>& world) {
  if (!a.params.has("objects")) return world;
  const auto list = a.params.string("objects");
  if (!list)
    throw ActivityException(a.name() +
                            ": parameter objects must be a string of names, e.g. "
                            "objects=\"objA table\"");
  const std::vector<std::string> wanted = splitNames(*list);
  if (wanted.empty()) throw ActivityException(a.name() + ": parameter objects names no object");
  for (const auto& name : wanted)
    if (std::find(world.begin(), world.end(), name) == world.end())
      throw ActivityException(a.name() + ": parameter objects names '" + name +
                              "', which is not a world object (objects: " + joined(world) + ")");
  // The world's order, so that the noise is drawn in the same order however they are listed.
  std::vector<std::string> out;
  for (const auto& name : world)
    if (std::find(wanted.begin(), wanted.end(), name) != wanted.end()) out.push_back(name);
  return out;
}

}  // namespace

std::vector<std::string> splitNames(const std::string& list) {
  std::vector<std::string> names;
  std::string current;
  for (char c : list + " ") {
    if (c == ' ' || c == ',' || c == '\t') {
      if (!current.empty()) names.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  return names;
}

DetectorParams readDetectorParams(const ActivityS& a, const std::vector<std::string>& world) {
  rejectUnknownKeys(a);
  DetectorParams p;
  p.rate = a.positiveParam("rate", 10.0);
  p.noise = noiseParam(a);
  p.seed = seedParam(a);
  p.onTolerance = a.positiveParam("on_tol", 0.01);
  p.objects = objectsParam(a, world);
  return p;
}

}  // namespace relact::internal
