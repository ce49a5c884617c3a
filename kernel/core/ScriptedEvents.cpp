#include "core/ScriptedEvents.h"

#include <algorithm>

#include "relational/FactPattern.h"
#include "world/SimWorld.h"

namespace relact::internal {

void ScriptedEvents::schedule(std::vector<ScriptedEvent> events, std::string file,
                              SimWorld* world) {
  events_ = std::move(events);
  fired_.assign(events_.size(), false);
  armedAt_.assign(events_.size(), -1.0);
  file_ = std::move(file);
  world_ = world;
}

bool ScriptedEvents::pending() const {
  return std::find(fired_.begin(), fired_.end(), false) != fired_.end();
}

void ScriptedEvents::fireDue(double time) {
  for (std::size_t i = 0; i < events_.size(); ++i) {
    if (fired_[i] || !due(i, time)) continue;
    fired_[i] = true;
    fire(events_[i]);
  }
}

bool ScriptedEvents::due(std::size_t index, double time) {
  const ScriptedEvent& e = events_[index];
  double& armedAt = armedAt_[index];
  if (e.when && armedAt < 0 && state_.matches(FactPattern(*e.when))) armedAt = time;
  double dueAt = e.at ? *e.at : (armedAt >= 0 ? armedAt + e.after : -1);
  return dueAt >= 0 && time + 1e-9 >= dueAt;
}

void ScriptedEvents::fire(const ScriptedEvent& event) {
  if (event.fact)
    state_.apply(*event.fact);
  else
    move(event);
}

void ScriptedEvents::move(const ScriptedEvent& event) {
  if (!world_) {
    logger_.error("events", where(event) + "cannot move '" + event.moveObject +
                                "': the scenario has no world");
    return;
  }
  try {
    world_->moveObject(event.moveObject, event.to);
    logger_.info("events", "moved " + event.moveObject);
  } catch (const std::exception& ex) {
    logger_.error("events", where(event) + ex.what());
  }
}

std::string ScriptedEvents::where(const ScriptedEvent& event) const {
  return file_ + ":" + std::to_string(event.line) + ": ";
}

}  // namespace relact::internal
