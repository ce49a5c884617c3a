// runTrajectory (docs/activities.md, thesis §5.1): follows a trajectory file through the joint
// driver.
//   (runTrajectory){ file="trajectory.dat" start_tol=0.05 track_tol=0.1 settle_time=2 }
// FILEERR: the file is missing, empty, malformed or of the wrong dimension.
// MOVEERR: the robot is not within start_tol of the first row, or the tracking error
//          max |q_ref - q| exceeds track_tol (something is in the way: the message names the
//          links in contact and what they touch, World::contacts()), or the robot does not
//          settle within start_tol of the last row within settle_time after the end. On a
//          tracking error the reference backs off `backoff` s (default 0.3) along the path
//          from the last point tracked within track_tol/4, and the driver holds it there.
// CONV:    the last row is reached within start_tol; the final reference is held afterwards.
#include <relact/sdk.h>

#include <algorithm>
#include <cmath>

#include "TrajectoryReader.h"

namespace {

/// Largest |a_i - b_i| and its index.
double maxAbsDiff(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Eigen::Index* at) {
  return (a - b).cwiseAbs().maxCoeff(at);
}

}  // namespace

struct RunTrajectory : relact::ActivityS {
  void configure() override {
    using relact::ParamType;
    checkParams({{"file", ParamType::String},
                 {"start_tol", ParamType::Number},
                 {"track_tol", ParamType::Number},
                 {"settle_time", ParamType::Number},
                 {"backoff", ParamType::Number}});
    file_ = params.stringOr("file", "trajectory.dat");
    startTol_ = positiveParam("start_tol", 0.05);
    trackTol_ = positiveParam("track_tol", 0.1);
    settleTime_ = positiveParam("settle_time", 2.0);
    backoff_ = params.numberOr("backoff", 0.3);
    if ((params.has("backoff") && !params.number("backoff")) || !(backoff_ >= 0) ||
        !std::isfinite(backoff_))
      throw relact::ActivityException("runTrajectory: parameter backoff must be a number >= 0");

    relact::Robot& r = robot();
    const auto& joints = r.model().jointNames();
    path_ = outputPath(file_);
    traj_ = relact::runtrajectory::readTrajectory(path_, joints);

    const Eigen::VectorXd q = r.state().q;
    Eigen::Index j = 0;
    const double err = maxAbsDiff(q, traj_.q.front(), &j);
    if (err > startTol_)
      throw relact::MoveException(name() + ": the robot is not at the start of " + path_ +
                                  ": joint " + joints[static_cast<std::size_t>(j)] +
                                  " differs by " + formatNumber(err) + " (start_tol=" + formatNumber(startTol_) +
                                  ")");
    log(name() + ": following " + path_ + " (" + std::to_string(traj_.t.size()) + " rows, " +
        formatNumber(traj_.duration()) + " s)");
  }

  /// Ctrl+C: stop where the arm is and stay aborted until the fact is removed.
  void interruptHandler(int signum) override {
    robot().setReference(robot().state().q, Eigen::VectorXd());
    relact::ActivityS::interruptHandler(signum);
  }

  void activitySpinnerStep(double) override {
    if (statenum == relact::ABORT) return;
    relact::Robot& r = robot();
    const Eigen::VectorXd q = r.state().q;
    const auto& joints = r.model().jointNames();

    // The robot had one tick to follow the reference set at the previous step.
    if (haveRef_) {
      Eigen::Index j = 0;
      const double err = maxAbsDiff(qRef_, q, &j);
      if (err <= 0.25 * trackTol_) lastGoodTime_ = activityTime;
      if (err > trackTol_) {
        // Stop pushing: back off along the path to where it was tracked well, so that a
        // replan starts from a free configuration. The driver holds this reference after the
        // activity is removed.
        const double back = std::max(0.0, lastGoodTime_ - backoff_);
        // Read before backing off: the contacts of the step that stopped the arm.
        const std::string touching =
            relact::describeRobotContacts(world().contacts(), r.model().linkNames());
        traj_.sample(back, qRef_, qdotRef_);
        r.setReference(qRef_, Eigen::VectorXd::Zero(qRef_.size()));
        throw relact::MoveException(
            name() + ": tracking error " + formatNumber(err) + " at joint " +
            joints[static_cast<std::size_t>(j)] + " passed track_tol=" + formatNumber(trackTol_) +
            " at t=" + formatNumber(activityTime) + " s of " + formatNumber(traj_.duration()) +
            (touching.empty() ? " s (something is in the way?, no contact reported)"
                              : " s: " + touching) +
            "; backing off to t=" + formatNumber(back) + " s");
      }
    }

    traj_.sample(activityTime, qRef_, qdotRef_);
    r.setReference(qRef_, qdotRef_);
    haveRef_ = true;

    if (activityTime >= traj_.duration()) {
      Eigen::Index j = 0;
      const double err = maxAbsDiff(traj_.q.back(), q, &j);
      if (err <= startTol_) {
        if (!converged_) {
          converged_ = true;
          changeState(relact::CONV);
        }
      } else if (!converged_ && activityTime > traj_.duration() + settleTime_) {
        throw relact::MoveException(name() + ": joint " + joints[static_cast<std::size_t>(j)] +
                                    " still " + formatNumber(err) + " from the end of " + path_ + " " +
                                    formatNumber(settleTime_) + " s after it (start_tol=" + formatNumber(startTol_) +
                                    ")");
      }
    }
  }

 private:
  std::string file_, path_;
  double startTol_ = 0.05, trackTol_ = 0.1, settleTime_ = 2.0, backoff_ = 0.3;
  double lastGoodTime_ = 0.0;
  relact::runtrajectory::Trajectory traj_;
  Eigen::VectorXd qRef_, qdotRef_;
  bool haveRef_ = false;
  bool converged_ = false;
};

RELACT_REGISTER_ACTIVITY(RunTrajectory, "runTrajectory")
