#include "DetectorParams.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace relact::internal {
namespace {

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
  const std::vector<std::string> wanted = a.namesParam("objects", world, "a world object");
  // The world's order, so that the noise is drawn in the same order however they are listed.
  std::vector<std::string> out;
  for (const auto& name : world)
    if (std::find(wanted.begin(), wanted.end(), name) != wanted.end()) out.push_back(name);
  return out;
}

}  // namespace

DetectorParams readDetectorParams(const ActivityS& a, const std::vector<std::string>& world) {
  // A typo such as nosie=0.1 would otherwise silently mean "no noise".
  a.checkParams({{"objects", ParamType::String},
                 {"on_tol", ParamType::Number},
                 {"noise", ParamType::Number},
                 {"rate", ParamType::Number},
                 {"seed", ParamType::Number}});
  DetectorParams p;
  p.rate = a.positiveParam("rate", 10.0);
  p.noise = noiseParam(a);
  p.seed = seedParam(a);
  p.onTolerance = a.positiveParam("on_tol", 0.01);
  p.objects = objectsParam(a, world);
  return p;
}

}  // namespace relact::internal
