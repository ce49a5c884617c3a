#pragma once
// Activity errors (thesis Appendix A.2). The kernel maps each to a state fact with the message.
#include <exception>
#include <string>
#include <utility>

#include "relact/State.h"

namespace relact {

class ActivityException : public std::exception {
 public:
  ActivityException() : msg_("ActivityError") {}
  explicit ActivityException(std::string msg) : msg_(std::move(msg)) {}
  const char* what() const noexcept override { return msg_.c_str(); }
  /// The state this error puts the activity in.
  virtual int state() const noexcept { return ERROR; }

 private:
  std::string msg_;
};

/// A file is missing, unreadable or malformed: FILEERR.
class FileException : public ActivityException {
 public:
  using ActivityException::ActivityException;
  int state() const noexcept override { return FILEERR; }
};

/// A motion cannot be executed (blocked, off the start, tracking error): MOVEERR.
class MoveException : public ActivityException {
 public:
  using ActivityException::ActivityException;
  int state() const noexcept override { return MOVEERR; }
};

/// Kept for the thesis's interface; a segmentation fault inside the kernel's process cannot be
/// recovered, so nothing raises this automatically: ERROR.
class SIGSEGVException : public ActivityException {
 public:
  using ActivityException::ActivityException;
};

}  // namespace relact
