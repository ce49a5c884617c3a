#include "record/RunReplay.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "common/InputError.h"
#include "record/JsonText.h"
#include "record/RunRecorder.h"

namespace relact::internal {

namespace {

/// "(on a b){ x=1 }" -> "(on a b)": a fact is one per tuple, its parameters may change.
std::string tupleOf(const std::string& fact) {
  auto close = fact.find(')');
  return close == std::string::npos ? fact : fact.substr(0, close + 1);
}

std::vector<double> numbers(const nlohmann::json& j) {
  std::vector<double> out;
  for (const auto& v : j) out.push_back(v.is_number() ? v.get<double>() : 0.0);
  return out;
}

}  // namespace

RunReplay::RunReplay(const McapReader& reader) {
  for (const McapMessage& m : reader.messages()) {
    const std::string& topic = reader.topic(m);
    endTime_ = std::max(endTime_, m.logTimeNs * 1e-9);
    if (topic != topics::kFacts && topic != topics::kJoints && topic != topics::kScene) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(m.data);
      if (topic == topics::kFacts) {
        facts_.push_back({m.logTimeNs, j.at("op") == "add", j.at("fact").get<std::string>()});
      } else if (topic == topics::kJoints) {
        joints_.push_back({m.logTimeNs, numbers(j.at("q")), numbers(j.at("qdot"))});
      } else {
        jointNames_ = j.at("joint_names").get<std::vector<std::string>>();
      }
    } catch (const nlohmann::json::exception& e) {
      throw InputError(reader.path(), 0, 0,
                       "RunReplay: a message on " + topic + " is malformed: " + e.what());
    }
  }
}

ReplayState RunReplay::at(double t) const {
  ReplayState s;
  s.time = t;
  std::uint64_t limit = toNanoseconds(t);
  std::map<std::string, std::string> holding;  // tuple -> fact as last added
  for (const FactChange& c : facts_) {
    if (c.ns > limit) break;
    if (c.added)
      holding[tupleOf(c.fact)] = c.fact;
    else
      holding.erase(tupleOf(c.fact));
  }
  for (const auto& [tuple, fact] : holding) s.facts.push_back(fact);
  std::sort(s.facts.begin(), s.facts.end());
  s.jointNames = jointNames_;
  auto after = std::upper_bound(joints_.begin(), joints_.end(), limit,
                                [](std::uint64_t ns, const JointSample& j) { return ns < j.ns; });
  if (after != joints_.begin()) {
    const JointSample& j = *std::prev(after);
    s.q = j.q;
    s.qdot = j.qdot;
    s.jointTime = j.ns * 1e-9;
  }
  return s;
}

std::string toJson(const ReplayState& s) {
  nlohmann::json j;
  j["t"] = s.time;
  j["facts"] = s.facts;
  j["joint_names"] = s.jointNames;
  j["q"] = s.q;
  j["qdot"] = s.qdot;
  j["joint_time"] = s.jointTime;
  return j.dump();
}

std::string toText(const ReplayState& s) {
  std::string out;
  for (const std::string& f : s.facts) out += f + "\n";
  if (s.q.empty()) return out;
  char line[160];
  std::snprintf(line, sizeof line, "# joints at t = %.3f s: position (rad or m), velocity\n",
                s.jointTime);
  out += line;
  for (std::size_t i = 0; i < s.q.size(); ++i) {
    std::string name = i < s.jointNames.size() ? s.jointNames[i] : "q" + std::to_string(i);
    std::snprintf(line, sizeof line, "%s %.17g %.17g\n", name.c_str(), s.q[i],
                  i < s.qdot.size() ? s.qdot[i] : 0.0);
    out += line;
  }
  return out;
}

}  // namespace relact::internal
