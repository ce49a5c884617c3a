#include "isolation/RemoteInstance.h"

#include <cstdio>

#include "isolation/WorkerProtocol.h"

namespace relact::internal {

namespace {

WireWriter commandFor(WorkerCommand code, std::uint32_t id) {
  WireWriter w;
  w.pod(code);
  w.pod(id);
  return w;
}

}  // namespace

RemoteInstance::RemoteInstance(std::shared_ptr<WorkerProcess> process, const std::string& typeName,
                               Outcome* out)
    : process_(std::move(process)), fact_("(" + typeName + ")") {
  id_ = process_->attach(nullptr);
  attached_ = true;
  *out = send(commandFor(WorkerCommand::Create, id_), "constructor",
              process_->limits().stepTimeout);
}

std::string RemoteInstance::label(const char* what) const {
  return std::string(what) + " of " + fact_;
}

Outcome RemoteInstance::lost(const char* what) const {
  std::optional<WorkerFault> f = process_->fault();
  Outcome o;
  o.ok = false;
  o.state = ERROR;
  if (!f) {
    o.message = label(what) + ": the worker process stopped answering";
  } else if (f->instance == id_ || f->during.empty()) {
    o.message = f->what;
    if (!f->killed && !f->during.empty())
      o.message += " in " + f->during.substr(0, f->during.find(' '));
  } else {
    o.message = f->what + " in " + f->during + ", which shares its worker process";
  }
  return o;
}

Outcome RemoteInstance::send(const WireWriter& command, const char* what, double timeout) {
  WireReader in(nullptr, 0);
  if (!process_->call(command, id_, {what, &fact_}, timeout, &in)) return lost(what);
  try {
    Outcome o = in.outcome();
    auto status = in.pod<std::uint8_t>();
    workerRunning_ = (status & kWorkerRunning) != 0;
    workerFailed_ = (status & kWorkerFailed) != 0;
    return o;
  } catch (const std::exception& e) {
    return {false, ERROR, label(what) + ": " + e.what()};
  }
}

Outcome RemoteInstance::configure(ActivityContext* context, const std::string& fact,
                                  const std::vector<std::string>& symbols,
                                  const Params& params) noexcept {
  try {
    fact_ = fact;
    process_->bind(id_, context);  // from now on its requests reach the kernel's host
    WireWriter w = commandFor(WorkerCommand::Configure, id_);
    w.string(fact);
    w.strings(symbols);
    w.params(params);
    return send(w, "configure", process_->limits().stepTimeout);
  } catch (const std::exception& e) {
    return {false, ERROR, label("configure") + ": " + e.what()};
  }
}

void RemoteInstance::writeStatenum(WireWriter& command) {
  // Only a change: the activity may have set its own state since, which must not be undone.
  int kernelState = shadow_->statenum.load();
  bool changed = kernelState != forwardedStatenum_;
  forwardedStatenum_ = kernelState;
  command.boolean(changed);
  if (changed) command.pod<std::int32_t>(kernelState);
}

Outcome RemoteInstance::start() noexcept {
  WireWriter w = commandFor(WorkerCommand::Start, id_);
  writeStatenum(w);
  return send(w, "start", process_->limits().stepTimeout);
}

Outcome RemoteInstance::step(double dt) noexcept {
  try {
    // One writer for every step: its buffer, once grown to hold a robot state, is reused.
    stepCommand_.clear();
    stepCommand_.pod(WorkerCommand::Step);
    stepCommand_.pod(id_);
    stepCommand_.pod(dt);
    writeStatenum(stepCommand_);
    process_->writeRobotState(stepCommand_);
    return send(stepCommand_, "step", process_->limits().stepTimeout);
  } catch (const std::exception& e) {
    return {false, ERROR, label("step") + ": " + e.what()};
  }
}

Outcome RemoteInstance::interrupt(int signum) noexcept {
  WireWriter w = commandFor(WorkerCommand::Interrupt, id_);
  w.pod<std::int32_t>(signum);
  return send(w, "interruptHandler", process_->limits().stepTimeout);
}

bool RemoteInstance::stopWorker(double timeoutSeconds) noexcept {
  if (!workerRunning_ || !process_->alive()) return true;
  WireWriter w = commandFor(WorkerCommand::StopWorker, id_);
  w.pod(timeoutSeconds);
  WireReader in(nullptr, 0);
  if (!process_->call(w, id_, {"stopWorker", &fact_},
                      timeoutSeconds + process_->limits().stepTimeout, &in))
    return true;  // the child is gone, and its worker with it
  bool stopped = in.boolean();
  // Without a wait (a hot reload's request, asked again later) "not yet" is an answer.
  if (!stopped && timeoutSeconds <= 0) return false;
  if (!stopped) {
    // In process such a worker would keep its library loaded for ever; here the process goes,
    // and the worker with it (other instances of the type fail with it).
    char text[32];
    std::snprintf(text, sizeof text, "%g", timeoutSeconds);
    process_->terminate(std::string("the worker thread of ") + fact_ + " did not stop within " +
                        text + " s");
  }
  workerRunning_ = false;
  return true;
}

bool RemoteInstance::workerRunning() const noexcept {
  // A worker that has ended cannot start again by itself: ask the child only while it runs.
  if (!workerRunning_) return false;
  auto* self = const_cast<RemoteInstance*>(this);
  WireReader in(nullptr, 0);
  if (!self->process_->call(commandFor(WorkerCommand::WorkerRunning, id_), id_,
                            {"workerRunning", &fact_}, process_->limits().stepTimeout, &in)) {
    self->workerRunning_ = false;
    return false;
  }
  auto status = in.pod<std::uint8_t>();
  self->workerRunning_ = (status & kWorkerRunning) != 0;
  self->workerFailed_ = (status & kWorkerFailed) != 0;
  return workerRunning_;
}

Outcome RemoteInstance::destroy() noexcept {
  Outcome o;
  if (process_->alive())
    o = send(commandFor(WorkerCommand::Destroy, id_), "destructor", process_->limits().stepTimeout);
  if (attached_) process_->detach(id_);
  delete this;
  return o;
}

std::string RemoteInstance::processFault() const {
  std::optional<WorkerFault> f = process_->fault();
  return f ? f->signal : std::string();
}

}  // namespace relact::internal
