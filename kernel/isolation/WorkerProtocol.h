#pragma once
// What the kernel asks a relact-worker (commands) and what the worker's activities ask the
// kernel (requests). Every message starts with its code; an instance id follows where it names
// one activity. "statenum?" is a flag and, when it is set, the state the kernel set (RUNNING
// after configure, ...) for the child to apply before the call.
#include <cstdint>

namespace relact::internal {

enum class WorkerCommand : std::uint8_t {
  Hello,          ///< world description (has world, has robot, the kinematic model)
  Create,         ///< id → Outcome
  Configure,      ///< id, fact, symbols, params → Outcome
  Start,          ///< id, statenum? → Outcome
  Step,           ///< id, dt, statenum?, RobotSync → Outcome
  Interrupt,      ///< id, signum → Outcome
  StopWorker,     ///< id, timeout → bool
  WorkerRunning,  ///< id → bool
  Destroy,        ///< id → Outcome
  Quit,
};

/// Every answer to Create/Configure/Start/Step/Interrupt/Destroy ends with the instance's
/// worker status, so the kernel need not ask for it.
enum WorkerStatus : std::uint8_t { kWorkerRunning = 1, kWorkerFailed = 2 };

/// What a Step command says of the robot's state, so that a step reading it (Control,
/// runTrajectory) needs no request of its own: the world moves only between ticks.
enum RobotSync : std::uint8_t {
  kRobotUnchanged = 0,  ///< the state this child got last is still the world's
  kRobotState = 1,      ///< a RobotState follows
  kNoRobot = 2,         ///< no robot, or no state to give
};

enum class WorkerRequest : std::uint8_t {
  ApplyFact,     ///< id, text → error
  Truth,         ///< id, text → int, error
  Query,         ///< id, pattern → facts, error
  SetState,      ///< id, statenum, message
  Log,           ///< id, level, message
  ResolvePath,   ///< id, path, output → path
  Time,          ///< id → kernel seconds
  RobotState,    ///< → RobotState
  SetReference,  ///< q, qdot
  Reference,     ///< → q, qdot
  WorldTime,     ///< → seconds
  Objects,       ///< → objects
  Object,        ///< name → found, object
  Contacts,      ///< → contacts
};

}  // namespace relact::internal
