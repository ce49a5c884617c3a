// Control (docs/activities.md, thesis §4.3.1): a PD law in task space, executed through the joint
// driver.
//   (Control pos FRAME TARGET){ tol=.01 PD=[1,1,1,10] offset=[0,0,0] }  frame to an object
//   (Control pos FRAME){ target=[x,y,z] tol=.01 }                       frame to a point
//   (Control qItself){ target=[q1,...,qn] tol=.01 }                      joint-space target
// PD = [decay time s, damping ratio, max velocity, max acceleration] as in the original: the
// error decays to 10 % in `decay time`. The law runs on a reference configuration q_r that the
// driver tracks: a = Kp e - Kd y'_r (clipped to max acceleration), v = y'_r + a dt (clipped
// to max velocity), q'_r = J^T (J J^T + lambda^2 I)^-1 v (damped least squares with the
// frame's position Jacobian), q_r += q'_r dt within the joint limits. q_r never leads the
// measured configuration by more than `max_lead` rad, so a blocked arm pushes with a bounded
// force.
// CONV while the measured error is within tol (RUNNING again beyond 2 tol). MOVEERR when the
// error, outside tol, has not shrunk by 10 % within `stuck_time` s (default 1): blocked or out
// of reach; the message names the links in contact and what they touch. A warning at configure
// time when the target lies inside a fixed object. ERROR on invalid parameters, an unknown frame
// or object.
#include <relact/ShapeGeometry.h>
#include <relact/sdk.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

struct Control : relact::ActivityS {
  void configure() override {
    if (symbols.size() < 2)
      throw relact::ActivityException(
          "Control: expected (Control pos FRAME TARGET) or (Control qItself), got " + fact);
    using relact::ParamType;
    checkParams({{"tol", ParamType::Number},
                 {"PD", ParamType::Array},
                 {"stuck_time", ParamType::Number},
                 {"max_lead", ParamType::Number},
                 {"dls_damping", ParamType::Number},
                 {"offset", ParamType::Array},
                 {"target", ParamType::Array}});
    relact::Robot& r = robot();
    const relact::KinematicModel& m = r.model();
    mode_ = symbols[1];
    tol_ = positiveParam("tol", 0.01);
    std::vector<double> pd = params.array("PD").value_or(std::vector<double>{1, 1, 1, 10});
    if (params.has("PD") && !params.array("PD"))
      throw relact::ActivityException(
          "Control: PD must be [decay time, damping, max vel, max acc]");
    if (pd.size() != 4)
      throw relact::ActivityException("Control: PD must have 4 numbers, got " +
                                      std::to_string(pd.size()));
    for (double v : pd)
      if (!(v > 0) || !std::isfinite(v))
        throw relact::ActivityException("Control: PD entries must be > 0");
    // Natural gains of the original: lambda = -decay * damping / ln(0.1).
    const double lambda = -pd[0] * pd[1] / std::log(0.1);
    kp_ = 1.0 / (lambda * lambda);
    kd_ = 2.0 * pd[1] / lambda;
    maxVel_ = pd[2];
    maxAcc_ = pd[3];
    stuckTime_ = positiveParam("stuck_time", 1.0);
    maxLead_ = positiveParam("max_lead", 0.2);
    damping_ = positiveParam("dls_damping", 0.05);

    if (mode_ == "pos") {
      if (symbols.size() < 3 || symbols.size() > 4)
        throw relact::ActivityException("Control: expected (Control pos FRAME TARGET), got " +
                                        fact);
      frame_ = m.frameId(symbols[2]);
      if (frame_ < 0)
        throw relact::ActivityException("Control: the robot has no frame '" + symbols[2] + "'");
      if (symbols.size() == 4) {
        object_ = symbols[3];
        if (!world().object(object_))
          throw relact::ActivityException("Control: the world has no object '" + object_ + "'");
        offset_ = vector3("offset", Eigen::Vector3d::Zero());
      } else {
        if (!params.has("target"))
          throw relact::ActivityException(
              "Control: (Control pos FRAME) needs target=[x,y,z] (or a TARGET object)");
        point_ = vector3("target", Eigen::Vector3d::Zero());
      }
    } else if (mode_ == "qItself") {
      if (symbols.size() != 2)
        throw relact::ActivityException("Control: expected (Control qItself){ target=[...] }");
      auto t = params.array("target");
      if (!t || static_cast<int>(t->size()) != r.dof())
        throw relact::ActivityException("Control: qItself needs target=[...] with " +
                                        std::to_string(r.dof()) + " numbers");
      qTarget_ = Eigen::Map<const Eigen::VectorXd>(t->data(), r.dof());
      for (int i = 0; i < r.dof(); ++i)
        if (qTarget_[i] < m.lowerLimits()[i] || qTarget_[i] > m.upperLimits()[i])
          throw relact::ActivityException("Control: qItself target of " + m.jointNames()[i] + " (" +
                                          formatNumber(qTarget_[i]) + ") is outside its limits");
    } else {
      throw relact::ActivityException("Control: unknown task '" + mode_ + "' (pos or qItself)");
    }
    if (mode_ == "pos") {
      warnIfFrameInsideOwnLink(m);
      warnIfTargetInsideFixedObject();
    }
    data_ = m.createData();
    J_.resize(3, r.dof());
    qr_ = r.state().q;
    qdr_ = Eigen::VectorXd::Zero(r.dof());
  }

  /// Ctrl+C: stop where the arm is and stay aborted until the fact is removed.
  void interruptHandler(int signum) override {
    robot().setReference(robot().state().q, Eigen::VectorXd());
    relact::ActivityS::interruptHandler(signum);
  }

  void activitySpinnerStep(double dt) override {
    if (statenum == relact::ABORT) return;
    relact::Robot& r = robot();
    const relact::KinematicModel& m = r.model();
    const relact::RobotState state = r.state();
    const Eigen::VectorXd& q = state.q;
    data_.floatingBase = state.basePose;  // a free base is where it stands, not commanded

    const double err = error(m, q);
    if (err <= tol_) {
      if (statenum != relact::CONV) changeState(relact::CONV);
    } else if (statenum == relact::CONV && err > 2 * tol_) {
      changeState(relact::RUNNING);
    }

    // Stuck detection on the measured error.
    if (err <= tol_ || err < 0.9 * checkError_) {
      checkError_ = err;
      checkTime_ = activityTime;
    } else if (activityTime - checkTime_ > stuckTime_) {
      const std::string touching = relact::describeRobotContacts(world().contacts(), m.linkNames());
      throw relact::MoveException("Control: " + fact.substr(1, fact.size() - 2) +
                                  " cannot progress: error " + formatNumber(err) + " (tol=" + formatNumber(tol_) +
                                  ") has not shrunk by 10 % in " + formatNumber(stuckTime_) +
                                  (touching.empty() ? " s (out of reach, or blocked)"
                                                    : " s, blocked: " + touching));
    }

    // The PD law on the reference configuration.
    Eigen::VectorXd e, yd;
    if (mode_ == "pos") {
      m.forwardKinematics(qr_, data_);
      m.framePositionJacobian(data_, frame_, J_);
      e = target() - m.framePose(data_, frame_).translation();
      yd = J_ * qdr_;
    } else {
      e = qTarget_ - qr_;
      yd = qdr_;
    }
    Eigen::VectorXd a = kp_ * e - kd_ * yd;
    if (a.norm() > maxAcc_) a *= maxAcc_ / a.norm();
    Eigen::VectorXd v = yd + a * dt;
    if (v.norm() > maxVel_) v *= maxVel_ / v.norm();
    if (mode_ == "pos") {
      Eigen::Matrix3d JJt = J_ * J_.transpose();
      JJt.diagonal().array() += damping_ * damping_;
      qdr_ = J_.transpose() * JJt.ldlt().solve(v);
    } else {
      qdr_ = v;
    }
    Eigen::VectorXd next = qr_ + qdr_ * dt;
    next = next.cwiseMax(m.lowerLimits()).cwiseMin(m.upperLimits());
    // Bound the lead over the measured configuration.
    const Eigen::VectorXd lead = Eigen::VectorXd::Constant(q.size(), maxLead_);
    next = next.cwiseMax(q - lead).cwiseMin(q + lead);
    qdr_ = (next - qr_) / dt;
    qr_ = next;
    r.setReference(qr_, qdr_);
  }

 private:
  Eigen::Vector3d target() {
    if (object_.empty()) return point_;
    auto o = world().object(object_);
    if (!o) throw relact::ActivityException("Control: the object '" + object_ + "' is gone");
    return o->pose.translation() + offset_;
  }

  /// A frame inside its own link's collision body puts that link in contact wherever the frame
  /// goes (a hand frame at the flange, say): say so before the motion is blocked.
  void warnIfFrameInsideOwnLink(const relact::KinematicModel& m) {
    const relact::KinematicFrame& f = m.frame(frame_);
    double deepest = 0;
    for (const relact::CollisionBody& c : m.collisionBodies())
      if (c.link == f.link)
        deepest = std::min(deepest, relact::capsuleDistance(f.offset.translation(), c.a, c.b,
                                                            c.radius));
    if (deepest >= 0) return;
    const std::string& link = m.linkNames()[f.link];
    log("Control: frame '" + f.name + "' lies " + formatNumber(std::round(-deepest * 1e4) / 10) +
            " mm inside the collision body of its own link '" + link + "': where the frame goes, " +
            link + " is in contact (move the frame out of the link, e.g. further along its axis)",
        relact::LogLevel::Warning);
  }

  /// A frame cannot reach a point inside a fixed object (the centre of a table, say): say so
  /// now, not only when the motion is stuck. Markers (collide: false) do not block.
  void warnIfTargetInsideFixedObject() {
    const Eigen::Vector3d goal = target();
    std::vector<relact::ObjectInfo> fixed = world().objects();
    if (auto floor = world().floor()) fixed.push_back(*floor);
    for (const relact::ObjectInfo& o : fixed) {
      if (!o.fixed || !o.collide) continue;
      const double d = relact::shapeDistance(o.shape, o.pose, goal).distance;
      if (d >= 0) continue;
      log("Control: the target [" + formatNumber(goal.x()) + ", " + formatNumber(goal.y()) +
              ", " + formatNumber(goal.z()) + "] of " + fact + " lies " +
              formatNumber(std::round(-d * 1e4) / 10) + " mm inside fixed object '" + o.name +
              "': the frame cannot reach it (an offset=[x,y,z] can put the target on its surface)",
          relact::LogLevel::Warning);
    }
  }

  /// The measured task error: position error in m, or the largest joint error in rad.
  double error(const relact::KinematicModel& m, const Eigen::VectorXd& q) {
    if (mode_ == "pos") {
      m.forwardKinematics(q, data_);
      return (target() - m.framePose(data_, frame_).translation()).norm();
    }
    return (qTarget_ - q).cwiseAbs().maxCoeff();
  }

  Eigen::Vector3d vector3(const char* key, const Eigen::Vector3d& fallback) const {
    if (!params.has(key)) return fallback;
    auto a = params.array(key);
    if (!a || a->size() != 3)
      throw relact::ActivityException("Control: parameter " + std::string(key) +
                                      " must be [x, y, z]");
    return {(*a)[0], (*a)[1], (*a)[2]};
  }

  std::string mode_, object_;
  int frame_ = -1;
  Eigen::Vector3d point_ = Eigen::Vector3d::Zero(), offset_ = Eigen::Vector3d::Zero();
  Eigen::VectorXd qTarget_;
  double tol_ = 0.01, kp_ = 1, kd_ = 1, maxVel_ = 1, maxAcc_ = 10;
  double stuckTime_ = 1, maxLead_ = 0.2, damping_ = 0.05;
  double checkError_ = 1e300, checkTime_ = 0;
  relact::KinematicData data_;
  Eigen::MatrixXd J_;
  Eigen::VectorXd qr_, qdr_;
};

RELACT_REGISTER_ACTIVITY(Control, "Control")
