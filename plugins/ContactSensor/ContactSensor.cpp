// ContactSensor (docs/activities.md, thesis §4.2): a simulated sensor that reports the world's
// robot-object contacts as facts (docs/sensors.md).
//   (ContactSensor){ links="link6 link7" objects="objA" }
// While its fact holds: (contact LINK OBJ) while World::contacts() reports that link touching
// that object; the fact goes when the contact ends, and all of them go with the sensor's fact.
// `links` and `objects` (names separated by spaces or commas) restrict what is reported;
// default: every link and every object. ERROR: a bad parameter, no world or no robot.
#include <relact/sdk.h>

#include <algorithm>
#include <set>

#include "ContactParams.h"

struct ContactSensor : relact::ActivityS {
  void configure() override {
    std::vector<std::string> objects;
    for (const auto& o : world().objects()) objects.push_back(o.name);
    params_ = relact::internal::readContactParams(*this, robot().model().linkNames(), objects);
    adoptExistingFacts();
  }

  void activitySpinnerStep(double) override {
    if (statenum != relact::RUNNING) return;
    std::set<std::string> now;
    for (const auto& c : world().contacts())
      if (reports(c)) now.insert("(contact " + c.bodyA + " " + c.bodyB + ")");
    contacts_.sync(now);
  }

  ~ContactSensor() override { contacts_.removeAll(); }

 private:
  /// The sensor owns the contact facts of the links and objects it watches: after a hot reload
  /// (or a fact written by hand) it takes over what is there, so that it removes what ends.
  void adoptExistingFacts() {
    for (const auto& link : params_.links)
      for (const auto& object : params_.objects)
        contacts_.adopt("(contact " + link + " " + object + ")");
  }

  /// Link-object contacts that pass the filters; object-object contacts are not the robot's.
  bool reports(const relact::ContactInfo& c) const {
    return contains(params_.links, c.bodyA) && contains(params_.objects, c.bodyB);
  }

  static bool contains(const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  }

  relact::internal::ContactParams params_;
  relact::OwnedFacts contacts_{*this};
};

RELACT_REGISTER_ACTIVITY(ContactSensor, "ContactSensor")
