#pragma once
// The byte format of the messages between the kernel and a relact-worker: plain values, strings,
// the SDK's world types and parameter blocks, written and read in the same order on both sides.
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "relact/KinematicModel.h"
#include "relact/Params.h"
#include "relact/Registration.h"
#include "relact/World.h"

namespace relact::internal {

class WireWriter {
 public:
  template <class T>
  void pod(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void boolean(bool b) { pod<std::uint8_t>(b ? 1 : 0); }
  void string(const std::string& s);
  void strings(const std::vector<std::string>& list);
  void vector(const Eigen::VectorXd& v);
  void isometry(const Eigen::Isometry3d& pose);
  void params(const Params& params);
  void outcome(const Outcome& outcome);
  void robotState(const RobotState& state);
  void object(const ObjectInfo& object);
  void objects(const std::vector<ObjectInfo>& objects);
  void contacts(const std::vector<ContactInfo>& contacts);
  void model(const KinematicModel& model);

  const std::string& bytes() const { return bytes_; }
  void clear() { bytes_.clear(); }

 private:
  std::string bytes_;
};

/// Reads what a WireWriter wrote; a message cut short throws std::runtime_error.
class WireReader {
 public:
  WireReader(const char* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  bool boolean() { return pod<std::uint8_t>() != 0; }
  std::string string();
  std::vector<std::string> strings();
  Eigen::VectorXd vector();
  Eigen::Isometry3d isometry();
  Params params();
  Outcome outcome();
  RobotState robotState();
  /// The same into `state`, reusing its vectors' memory when the sizes match.
  void robotStateInto(RobotState& state);
  ObjectInfo object();
  std::vector<ObjectInfo> objects();
  std::vector<ContactInfo> contacts();
  KinematicModel model();

 private:
  const char* take(std::size_t n);
  void vectorInto(Eigen::VectorXd& v);
  const char* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace relact::internal
