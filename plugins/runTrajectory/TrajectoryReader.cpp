#include "TrajectoryReader.h"

#include <relact/ActivityException.h>
#include <relact/InputError.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace relact::runtrajectory {
namespace {

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

std::vector<std::string> split(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool parseNumber(const std::string& word, double* value) {
  const char* begin = word.c_str();
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(begin, &end);
  return end != begin && *end == '\0' && errno != ERANGE && std::isfinite(*value);
}

}  // namespace

void Trajectory::sample(double s, Eigen::VectorXd& qOut, Eigen::VectorXd& qdotOut) const {
  if (s <= t.front()) {
    qOut = q.front();
    qdotOut = t.size() > 1 ? v.front() : Eigen::VectorXd::Zero(q.front().size());
    if (s < t.front()) qdotOut.setZero();
    return;
  }
  if (s >= t.back()) {
    qOut = q.back();
    qdotOut = Eigen::VectorXd::Zero(q.back().size());
    return;
  }
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), s) - t.begin()) - 1;
  const double a = (s - t[i]) / (t[i + 1] - t[i]);
  qOut = (1.0 - a) * q[i] + a * q[i + 1];
  qdotOut = (1.0 - a) * v[i] + a * v[i + 1];
}

Trajectory readTrajectory(const std::string& path, const std::vector<std::string>& expectedJoints) {
  std::ifstream in(path);
  if (!in) throw FileException(path + ": cannot open the trajectory file (missing or unreadable)");
  // file:line:column (column 1 for a problem with the whole line); one line of text.
  auto fail = [&](int line, const std::string& what, std::size_t column = 1) {
    throw FileException(
        oneLine(path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what));
  };

  Trajectory traj;
  std::string line;
  int lineNo = 0;
  bool haveJoints = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (lineNo == 1) {
      if (line != "# relact trajectory v1")
        fail(1, "expected the header '# relact trajectory v1', got '" + line + "'");
      continue;
    }
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    if (line[first] == '#') {
      const std::string prefix = "# joints:";
      if (line.compare(0, prefix.size(), prefix) == 0) {
        if (haveJoints) fail(lineNo, "a second '# joints:' line");
        if (!traj.t.empty()) fail(lineNo, "'# joints:' after the first data line");
        traj.joints = split(line.substr(prefix.size()));
        if (traj.joints != expectedJoints)
          fail(lineNo, "wrong dimension: the file has " + std::to_string(traj.joints.size()) +
                           " joints (" + join(traj.joints) + "), the robot has " +
                           std::to_string(expectedJoints.size()) + " (" + join(expectedJoints) +
                           ")");
        haveJoints = true;
      }
      continue;
    }
    if (!haveJoints) fail(lineNo, "a data line before the '# joints:' line");
    const auto words = split(line);
    const std::size_t n = expectedJoints.size();
    if (words.size() != n + 1)
      fail(lineNo, "wrong dimension: expected " + std::to_string(n + 1) + " numbers (t and " +
                       std::to_string(n) + " joints), got " + std::to_string(words.size()));
    double time = 0;
    Eigen::VectorXd q(static_cast<Eigen::Index>(n));
    std::size_t wordEnd = 0;
    for (std::size_t k = 0; k < words.size(); ++k) {
      const std::size_t wordStart = line.find(words[k], wordEnd);
      wordEnd = wordStart + words[k].size();
      double value = 0;
      if (!parseNumber(words[k], &value))
        fail(lineNo, "'" + words[k] + "' is not a finite number", wordStart + 1);
      if (k == 0)
        time = value;
      else
        q[static_cast<Eigen::Index>(k - 1)] = value;
    }
    if (traj.t.empty() && time != 0.0)
      fail(lineNo, "the first data line must have t = 0, got " + words[0]);
    if (!traj.t.empty() && !(time > traj.t.back()))
      fail(lineNo,
           "t must increase strictly: " + words[0] + " after " + std::to_string(traj.t.back()));
    traj.t.push_back(time);
    traj.q.push_back(q);
  }
  if (lineNo == 0) throw FileException(path + ": the trajectory file is empty");
  if (!haveJoints) fail(lineNo, "no '# joints:' line");
  if (traj.t.empty()) fail(lineNo, "no data line");

  const std::size_t rows = traj.t.size();
  traj.v.assign(rows, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(expectedJoints.size())));
  for (std::size_t i = 0; i < rows && rows > 1; ++i) {
    const std::size_t lo = i == 0 ? 0 : i - 1;
    const std::size_t hi = i + 1 == rows ? i : i + 1;
    traj.v[i] = (traj.q[hi] - traj.q[lo]) / (traj.t[hi] - traj.t[lo]);
  }
  return traj;
}

}  // namespace relact::runtrajectory
