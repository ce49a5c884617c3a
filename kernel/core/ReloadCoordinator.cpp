#include "core/ReloadCoordinator.h"

#include <algorithm>
#include <filesystem>

#include "core/WallClock.h"
#include "relational/FactParser.h"

namespace relact::internal {
namespace fs = std::filesystem;

namespace {

Fact pluginErrorFact(const std::string& file, const std::string& reason, bool remove) {
  Fact f;
  f.symbols = {"error", "plugin", fs::path(file).stem().string()};
  if (!reason.empty()) f.params.set("msg", reason);
  f.negated = remove;
  return f;
}

std::string formatSeconds(double s) {
  std::string text = std::to_string(s);
  return text.substr(0, text.find('.') + 2);
}

std::string counted(std::size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + (n == 1 ? one : many);
}

}  // namespace

ReloadCoordinator::ReloadCoordinator(PluginLoader& loader, ActivityTable& activities,
                                     SharedState& state, Logger& logger, double debounceSeconds,
                                     double workerStopTimeout)
    : loader_(loader),
      activities_(activities),
      state_(state),
      logger_(logger),
      workerStopTimeout_(workerStopTimeout),
      reloader_(loader, debounceSeconds) {}

std::vector<std::string> ReloadCoordinator::watch(const std::vector<std::string>& files,
                                                  const std::vector<std::string>& folders) {
  return reloader_.watch(files, folders);
}

void ReloadCoordinator::request(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  requests_.push_back(name);
}

bool ReloadCoordinator::pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !requests_.empty() || allRequests_.load() > 0 || reloader_.busy() || !restarting_.empty();
}

void ReloadCoordinator::handle() {
  takeRequests();
  for (PreparedReload& prepared : reloader_.takeReady()) apply(prepared);
  finishRestarts();
}

void ReloadCoordinator::takeRequests() {
  std::vector<std::string> names;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    names.swap(requests_);
  }
  if (allRequests_.exchange(0) > 0) {
    logger_.info("plugins", "SIGHUP: reloading every plugin");
    for (const auto& [file, types] : loader_.files()) reloader_.request(file);
  }
  for (const std::string& name : names) {
    std::string file = targetFile(name);
    if (file.empty())
      refuse(name, "reload: no loaded plugin provides '" + name + "' or has that name");
    else
      reloader_.request(file);
  }
}

std::string ReloadCoordinator::targetFile(const std::string& name) const {
  if (const ActivityType* type = loader_.find(name)) return type->file;
  for (const auto& [file, types] : loader_.files())
    if (file == name || fs::path(file).stem() == name) return file;
  return {};
}

void ReloadCoordinator::refuse(const std::string& file, const std::string& reason) {
  logger_.error("plugins",
                "reload of " + file + " refused, the old build keeps running: " + reason);
  state_.apply(pluginErrorFact(file, reason, false));
}

void ReloadCoordinator::apply(PreparedReload& prepared) {
  if (!prepared.library) return refuse(prepared.file, prepared.error);
  std::set<std::string> newTypes;
  for (const ActivityFactory* factory : prepared.library->factories())
    newTypes.insert(factory->typeName);
  std::vector<std::string> oldTypes = loader_.typesOf(prepared.file);
  std::shared_ptr<PluginLibrary> oldBuild =
      oldTypes.empty() ? nullptr : loader_.find(oldTypes.front())->library;
  std::vector<std::string> affected;
  if (!liveInstancesOf(oldTypes, newTypes, prepared.file, affected)) return;
  try {
    loader_.replace(prepared.file, prepared.library);
  } catch (const PluginError& e) {
    return refuse(prepared.file, e.reason());
  }
  prepared.library.reset();  // the registry holds it now; the old build goes with its last user
  state_.apply(pluginErrorFact(prepared.file, "", true));
  reloads_.fetch_add(1);
  if (oldTypes.empty()) return startWaitingActivities(prepared.file, newTypes);
  restartAfterReload(prepared.file, affected);
  if (oldBuild) reloader_.dispose(std::move(oldBuild));
}

bool ReloadCoordinator::liveInstancesOf(const std::vector<std::string>& oldTypes,
                                        const std::set<std::string>& newTypes,
                                        const std::string& file,
                                        std::vector<std::string>& affected) {
  // A build that drops a type with live instances would leave them without code: refused.
  for (const std::string& key : activities_.startOrder()) {
    const std::string& type = activities_.find(key)->typeName();
    if (std::find(oldTypes.begin(), oldTypes.end(), type) == oldTypes.end()) continue;
    if (!newTypes.count(type)) {
      refuse(file, "the new build no longer provides activity type '" + type +
                       "', which has live instances");
      return false;
    }
    affected.push_back(key);
  }
  return true;
}

void ReloadCoordinator::restartAfterReload(const std::string& file,
                                           const std::vector<std::string>& affected) {
  logger_.info("plugins", "reloaded " + file + "; restarting " +
                              counted(affected.size(), " live instance", " live instances"));
  double deadline = wallSeconds() + workerStopTimeout_;
  for (const std::string& key : affected) {
    if (activities_.find(key)->suspendForReload())
      restart(key);
    else
      restarting_[key] = deadline;
  }
}

void ReloadCoordinator::startWaitingActivities(const std::string& file,
                                               const std::set<std::string>& types) {
  // A plugin new to this run: facts that name its types were waiting for it.
  std::vector<Fact> waiting;
  for (const std::string& type : types) {
    std::vector<std::string> pattern{type};
    for (std::size_t arity = 1; arity <= 16; ++arity, pattern.push_back("_"))
      for (const std::string& text : state_.query(pattern))
        waiting.push_back(parseFact(text, "reload"));
  }
  logger_.info("plugins", "loaded " + file + ", new to this run; starting " +
                              counted(waiting.size(), " waiting activity", " waiting activities"));
  for (const Fact& fact : waiting)
    if (!activities_.contains(fact.tupleString()))
      activities_.start(fact, *loader_.find(fact.symbols.front()));
}

void ReloadCoordinator::finishRestarts() {
  // Workers were asked to stop without waiting, so the spinner never blocks on a reload.
  for (auto it = restarting_.begin(); it != restarting_.end();) {
    ActivityHost* host = activities_.find(it->first);
    if (!host || !host->suspended()) {
      it = restarting_.erase(it);  // its fact was removed (or re-added) meanwhile
    } else if (!host->workerRunning()) {
      std::string key = it->first;
      it = restarting_.erase(it);
      restart(key);
    } else if (wallSeconds() > it->second) {
      host->markError("hot reload: the worker did not stop within " +
                      formatSeconds(workerStopTimeout_) +
                      " s; the old build stays loaded until it does");
      it = restarting_.erase(it);
    } else {
      ++it;
    }
  }
}

void ReloadCoordinator::restart(const std::string& key) {
  const std::string type = activities_.find(key)->typeName();
  activities_.restart(key, *loader_.find(type));
}

}  // namespace relact::internal
