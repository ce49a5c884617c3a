// FramePosition: reports where a robot frame is, from the kinematic model.
//   (FramePosition endeff)  ->  (position endeff){ pos=[x, y, z] }, updated every tick
#include <relact/sdk.h>

#include <Eigen/Geometry>
#include <string>

struct FramePosition : relact::ActivityS {
  int frame = -1;
  relact::KinematicData data;  // the workspace: made once, reused every tick

  void configure() override {
    checkParams({});  // takes no parameters
    if (symbols.size() != 2)
      throw relact::ActivityException("FramePosition: expected (FramePosition FRAME)");
    const relact::KinematicModel& model = robot().model();
    frame = model.frameId(symbols[1]);  // a link name or a scenario alias such as endeff
    if (frame < 0)
      throw relact::ActivityException("FramePosition: the robot has no frame '" + symbols[1] + "'");
    data = model.createData();
  }

  void activitySpinnerStep(double) override {
    const relact::KinematicModel& model = robot().model();
    model.forwardKinematics(robot().state().q, data);  // every link's pose at the measured q
    const Eigen::Vector3d p = model.framePose(data, frame).translation();
    setFact("(position " + symbols[1] + "){ pos=[" + formatNumber(p.x()) + ", " +
            formatNumber(p.y()) + ", " + formatNumber(p.z()) + "] }");
    if (statenum == relact::RUNNING) changeState(relact::CONV);
  }
};

RELACT_REGISTER_ACTIVITY(FramePosition, "FramePosition")
