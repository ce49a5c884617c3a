// Hot reload (docs/hot-reload.md): the kernel thread's half. The reloader has loaded the new build
// on its own thread; here, at a tick boundary, the build is swapped in and the live instances of
// its types are destroyed and recreated for the very same facts.
#include <algorithm>
#include <filesystem>
#include <set>

#include "core/Kernel.h"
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

}  // namespace

void Kernel::requestReload(const std::string& name) {
  std::lock_guard<std::mutex> lock(reloadMutex_);
  reloadRequests_.push_back(name);
}

bool Kernel::reloadPending() const {
  std::lock_guard<std::mutex> lock(reloadMutex_);
  return !reloadRequests_.empty() || reloadAllRequests_.load() > 0 || reloader_.busy() ||
         !restarting_.empty();
}

void Kernel::handleReloads() {
  std::vector<std::string> names;
  {
    std::lock_guard<std::mutex> lock(reloadMutex_);
    names.swap(reloadRequests_);
  }
  if (reloadAllRequests_.exchange(0) > 0) {
    logger_.info("plugins", "SIGHUP: reloading every plugin");
    for (const auto& [file, types] : loader_.files()) reloader_.request(file);
  }
  for (const std::string& name : names) {
    std::string file = reloadTarget(name);
    if (file.empty())
      refuseReload(name, "reload: no loaded plugin provides '" + name + "' or has that name");
    else
      reloader_.request(file);
  }
  for (PreparedReload& prepared : reloader_.takeReady()) applyReload(prepared);
  finishRestarts();
}

std::string Kernel::reloadTarget(const std::string& name) const {
  if (const ActivityType* type = loader_.find(name)) return type->file;
  for (const auto& [file, types] : loader_.files())
    if (file == name || fs::path(file).stem() == name) return file;
  return {};
}

void Kernel::refuseReload(const std::string& file, const std::string& reason) {
  logger_.error("plugins",
                "reload of " + file + " refused, the old build keeps running: " + reason);
  state_.apply(pluginErrorFact(file, reason, false));
}

void Kernel::applyReload(PreparedReload& prepared) {
  if (!prepared.library) return refuseReload(prepared.file, prepared.error);
  std::set<std::string> newTypes;
  for (const ActivityFactory* factory : prepared.library->factories())
    newTypes.insert(factory->typeName);
  std::vector<std::string> oldTypes = loader_.typesOf(prepared.file);
  std::shared_ptr<PluginLibrary> oldBuild =
      oldTypes.empty() ? nullptr : loader_.find(oldTypes.front())->library;
  std::vector<std::string> affected;
  for (const std::string& key : startOrder_) {
    const std::string& type = hosts_.at(key)->typeName();
    if (std::find(oldTypes.begin(), oldTypes.end(), type) == oldTypes.end()) continue;
    if (!newTypes.count(type))
      return refuseReload(prepared.file, "the new build no longer provides activity type '" + type +
                                             "', which has live instances");
    affected.push_back(key);
  }
  try {
    loader_.replace(prepared.file, prepared.library);
  } catch (const PluginError& e) {
    return refuseReload(prepared.file, e.reason());
  }
  prepared.library.reset();  // the registry holds it now; the old build goes with its last user
  state_.apply(pluginErrorFact(prepared.file, "", true));
  reloads_.fetch_add(1);
  if (oldTypes.empty()) return startWaitingActivities(prepared.file, newTypes);
  logger_.info("plugins", "reloaded " + prepared.file + "; restarting " +
                              std::to_string(affected.size()) +
                              (affected.size() == 1 ? " live instance" : " live instances"));
  double deadline = wallSeconds() + options_.workerStopTimeout;
  for (const std::string& key : affected) {
    if (hosts_.at(key)->suspendForReload())
      restart(key);
    else
      restarting_[key] = deadline;
  }
  if (oldBuild) reloader_.dispose(std::move(oldBuild));
}

void Kernel::startWaitingActivities(const std::string& file, const std::set<std::string>& types) {
  // A plugin new to this run: facts that name its types were waiting for it.
  std::vector<Fact> waiting;
  for (const std::string& type : types) {
    std::vector<std::string> pattern{type};
    for (std::size_t arity = 1; arity <= 16; ++arity, pattern.push_back("_"))
      for (const std::string& text : state_.query(pattern))
        waiting.push_back(parseFact(text, "reload"));
  }
  logger_.info("plugins", "loaded " + file + ", new to this run; starting " +
                              std::to_string(waiting.size()) +
                              (waiting.size() == 1 ? " waiting activity" : " waiting activities"));
  for (const Fact& fact : waiting)
    if (!hosts_.count(fact.tupleString())) startActivity(fact);
}

void Kernel::finishRestarts() {
  // Workers were asked to stop without waiting, so the spinner never blocks on a reload.
  for (auto it = restarting_.begin(); it != restarting_.end();) {
    auto host = hosts_.find(it->first);
    if (host == hosts_.end() || !host->second->suspended()) {
      it = restarting_.erase(it);  // its fact was removed (or re-added) meanwhile
    } else if (!host->second->workerRunning()) {
      std::string key = it->first;
      it = restarting_.erase(it);
      restart(key);
    } else if (wallSeconds() > it->second) {
      host->second->markError("hot reload: the worker did not stop within " +
                              formatSeconds(options_.workerStopTimeout) +
                              " s; the old build stays loaded until it does");
      it = restarting_.erase(it);
    } else {
      ++it;
    }
  }
}

void Kernel::restart(const std::string& key) {
  Fact fact = hosts_.at(key)->fact();
  stopActivity(key);  // its worker has finished: the old instance goes at once
  startActivity(fact);
}

}  // namespace relact::internal
