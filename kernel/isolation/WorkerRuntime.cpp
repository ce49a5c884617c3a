#include "isolation/WorkerRuntime.h"

#include <unistd.h>

#include "isolation/WorkerProtocol.h"

namespace relact::internal {

namespace {

WireWriter requestFor(WorkerRequest code) {
  WireWriter w;
  w.pod(code);
  return w;
}

WireWriter requestFor(WorkerRequest code, std::uint32_t id) {
  WireWriter w = requestFor(code);
  w.pod(id);
  return w;
}

}  // namespace

ProxyRobot::ProxyRobot(RequestLine& line, KinematicModel model)
    : line_(line), model_(std::move(model)), mainThread_(std::this_thread::get_id()) {}

RobotState ProxyRobot::state() const {
  // The main thread runs the kernel's commands: within a step, the state the step command
  // brought is the world's. Worker threads run between ticks too, and ask.
  // The thread test comes first: stepState_ belongs to the main thread, which writes it.
  if (std::this_thread::get_id() == mainThread_ && stepState_) return cached_;
  std::string a = line_.ask(requestFor(WorkerRequest::RobotState));
  WireReader in(a.data(), a.size());
  return in.robotState();
}

void ProxyRobot::setReference(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  WireWriter w = requestFor(WorkerRequest::SetReference);
  w.vector(q);
  w.vector(qdot);
  line_.ask(w);
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> ProxyRobot::reference() const {
  std::string a = line_.ask(requestFor(WorkerRequest::Reference));
  WireReader in(a.data(), a.size());
  Eigen::VectorXd q = in.vector();
  return {q, in.vector()};
}

void ProxyRobot::beginCommand(WorkerCommand command, WireReader* in) {
  if (command != WorkerCommand::Step) {
    // configure, interrupt handlers, destructors: the world may have moved since the last step.
    stepState_ = false;
    return;
  }
  switch (in->pod<RobotSync>()) {
    case kRobotState:
      in->robotStateInto(cached_);
      stepState_ = true;
      break;
    case kRobotUnchanged:
      break;  // what the last step brought, if nothing came between
    default:
      stepState_ = false;
  }
}

namespace {

class ProxyWorld final : public World {
 public:
  ProxyWorld(RequestLine& line, std::optional<KinematicModel> model) : line_(line) {
    if (model) robot_ = std::make_unique<ProxyRobot>(line, std::move(*model));
  }
  Robot* robot() override { return robot_.get(); }
  double time() const override {
    std::string a = line_.ask(requestFor(WorkerRequest::WorldTime));
    WireReader in(a.data(), a.size());
    return in.pod<double>();
  }
  std::vector<ObjectInfo> objects() const override {
    std::string a = line_.ask(requestFor(WorkerRequest::Objects));
    WireReader in(a.data(), a.size());
    return in.objects();
  }
  std::optional<ObjectInfo> object(const std::string& name) const override {
    WireWriter w = requestFor(WorkerRequest::Object);
    w.string(name);
    std::string a = line_.ask(w);
    WireReader in(a.data(), a.size());
    if (!in.boolean()) return std::nullopt;
    return in.object();
  }
  std::vector<ContactInfo> contacts() const override {
    std::string a = line_.ask(requestFor(WorkerRequest::Contacts));
    WireReader in(a.data(), a.size());
    return in.contacts();
  }

 private:
  RequestLine& line_;
  std::unique_ptr<ProxyRobot> robot_;
};

/// One instance's view of the kernel, as the kernel's ActivityHost gives it in process.
class RemoteContext final : public ActivityContext {
 public:
  RemoteContext(RequestLine& line, std::uint32_t id, World* world)
      : line_(line), id_(id), world_(world) {}
  std::string applyFact(const std::string& text) override {
    WireWriter w = requestFor(WorkerRequest::ApplyFact, id_);
    w.string(text);
    std::string a = line_.ask(w);
    WireReader in(a.data(), a.size());
    return in.string();
  }
  int truth(const std::string& text, std::string* error) override {
    WireWriter w = requestFor(WorkerRequest::Truth, id_);
    w.string(text);
    std::string a = line_.ask(w);
    WireReader in(a.data(), a.size());
    int t = in.pod<std::int32_t>();
    std::string e = in.string();
    if (error) *error = e;
    return t;
  }
  std::vector<std::string> query(const std::string& pattern, std::string* error) override {
    WireWriter w = requestFor(WorkerRequest::Query, id_);
    w.string(pattern);
    std::string a = line_.ask(w);
    WireReader in(a.data(), a.size());
    std::vector<std::string> facts = in.strings();
    std::string e = in.string();
    if (error) *error = e;
    return facts;
  }
  void setState(int statenum, const std::string& message) override {
    WireWriter w = requestFor(WorkerRequest::SetState, id_);
    w.pod<std::int32_t>(statenum);
    w.string(message);
    line_.ask(w);
  }
  World* world() override { return world_; }
  double time() const override {
    std::string a = line_.ask(requestFor(WorkerRequest::Time, id_));
    WireReader in(a.data(), a.size());
    return in.pod<double>();
  }
  void log(LogLevel level, const std::string& message) override {
    WireWriter w = requestFor(WorkerRequest::Log, id_);
    w.pod(level);
    w.string(message);
    line_.ask(w);
  }
  std::string resolvePath(const std::string& path, bool output) const override {
    WireWriter w = requestFor(WorkerRequest::ResolvePath, id_);
    w.string(path);
    w.boolean(output);
    std::string a = line_.ask(w);
    WireReader in(a.data(), a.size());
    return in.string();
  }

 private:
  RequestLine& line_;
  std::uint32_t id_;
  World* world_;
};

}  // namespace

std::string RequestLine::ask(const WireWriter& request) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (request.bytes().size() > ChannelSlot::kCapacity)
    throw ActivityException("relact-worker: a request of " +
                            std::to_string(request.bytes().size()) + " bytes is too large");
  std::memcpy(slot_.message, request.bytes().data(), request.bytes().size());
  slot_.messageSize = static_cast<std::uint32_t>(request.bytes().size());
  const std::uint32_t seq = slot_.posted.load(std::memory_order_relaxed) + 1;
  publish(slot_.posted, slot_.postedSleepers, seq);
  while (slot_.answered.load(std::memory_order_acquire) != seq) {
    awaitChange(slot_.answered, slot_.answeredSleepers, seq - 1, spinMicros_.load(), 0.05);
    if (slot_.answered.load(std::memory_order_acquire) == seq) break;
    if (getppid() != parentPid_) throw ActivityException("relact-worker: the kernel is gone");
  }
  return std::string(slot_.answer, slot_.answerSize);
}

struct WorkerRuntime::Hosted {
  ActivityInstance* instance = nullptr;
  std::unique_ptr<RemoteContext> context;
};

WorkerRuntime::WorkerRuntime(SharedChannel channel, int parentPid, const ActivityFactory* factory,
                             std::string loadError)
    : channel_(std::move(channel)), requests_(channel_.layout(), parentPid), factory_(factory),
      loadError_(std::move(loadError)), waiter_(channel_.layout(), 0.0) {}

WorkerRuntime::~WorkerRuntime() {
  for (auto& [id, hosted] : hosted_)
    if (hosted->instance && hosted->instance->stopWorker(1.0)) hosted->instance->destroy();
}

int WorkerRuntime::run() {
  ChannelSlot& slot = channel_.layout().command;
  std::uint32_t done = 0;
  WireWriter out;
  while (!quit_) {
    waiter_.wait(done);
    std::uint32_t posted = slot.posted.load(std::memory_order_acquire);
    if (posted == done) continue;
    slot.received.store(posted, std::memory_order_release);
    waiter_.arrived();
    out.clear();
    WireReader in(slot.message, slot.messageSize);
    execute(in, out);
    std::memcpy(slot.answer, out.bytes().data(), out.bytes().size());
    slot.answerSize = static_cast<std::uint32_t>(out.bytes().size());
    done = posted;
    // A kernel busy-waiting for the answer is not woken: it sees the number change.
    publish(slot.answered, slot.answeredSleepers, done);
    waiter_.answered();
  }
  return 0;
}

void WorkerRuntime::status(const ActivityInstance* instance, WireWriter& out) {
  std::uint8_t s = 0;
  if (instance && instance->workerRunning()) s |= kWorkerRunning;
  if (instance && instance->workerFailed()) s |= kWorkerFailed;
  out.pod(s);
}

void WorkerRuntime::takeStatenum(WireReader& in, ActivityInstance& instance) {
  if (in.boolean()) instance.activity().statenum = in.pod<std::int32_t>();
}

struct WorkerRuntime::StepFields {
  double dt = 0.0;
  std::optional<std::int32_t> statenum;
};

void WorkerRuntime::hello(WireReader& in, WireWriter& out) {
  double spinMicros = in.pod<double>();
  waiter_.setSpin(spinMicros);
  requests_.setSpin(spinMicros);
  bool hasWorld = in.boolean();
  bool hasRobot = in.boolean();
  std::optional<KinematicModel> model;
  if (hasRobot) model.emplace(in.model());
  if (hasWorld) {
    world_ = std::make_unique<ProxyWorld>(requests_, std::move(model));
    robot_ = static_cast<ProxyRobot*>(world_->robot());
  }
  if (factory_)
    out.outcome({});
  else
    out.outcome({false, ERROR, loadError_});
}

void WorkerRuntime::execute(WireReader& in, WireWriter& out) {
  auto command = in.pod<WorkerCommand>();
  if (command == WorkerCommand::Hello) return hello(in, out);
  if (command == WorkerCommand::Quit) {
    quit_ = true;
    return;
  }
  auto id = in.pod<std::uint32_t>();
  StepFields step;
  if (command == WorkerCommand::Step) {
    // Read in full before the instance is looked up: the robot's state must be taken even when
    // the instance is gone, or a later step would read a stale one.
    step.dt = in.pod<double>();
    if (in.boolean()) step.statenum = in.pod<std::int32_t>();
  }
  if (robot_) {
    robot_->beginCommand(command, &in);
  } else if (command == WorkerCommand::Step) {
    in.pod<RobotSync>();
  }
  if (command == WorkerCommand::Create) {
    auto hosted = std::make_unique<Hosted>();
    Outcome o;
    hosted->instance = factory_->create(&o);
    hosted->context = std::make_unique<RemoteContext>(requests_, id, world_.get());
    out.outcome(o);
    status(hosted->instance, out);
    if (hosted->instance) hosted_[id] = std::move(hosted);
    return;
  }
  auto it = hosted_.find(id);
  if (it == hosted_.end()) {
    out.outcome({false, ERROR, "relact-worker: no instance " + std::to_string(id)});
    out.pod<std::uint8_t>(0);
    return;
  }
  ActivityInstance* instance = it->second->instance;
  Outcome o;
  switch (command) {
    case WorkerCommand::Configure: {
      std::string fact = in.string();
      std::vector<std::string> symbols = in.strings();
      Params params = in.params();
      o = instance->configure(it->second->context.get(), fact, symbols, params);
      break;
    }
    case WorkerCommand::Start:
      takeStatenum(in, *instance);
      o = instance->start();
      break;
    case WorkerCommand::Step:
      if (step.statenum) instance->activity().statenum = *step.statenum;
      // A failed worker's activity is stepped no more, as in process (the kernel learns it
      // from this answer's status).
      if (!instance->workerFailed()) o = instance->step(step.dt);
      break;
    case WorkerCommand::Interrupt:
      o = instance->interrupt(in.pod<std::int32_t>());
      break;
    case WorkerCommand::StopWorker:
      out.boolean(instance->stopWorker(in.pod<double>()));
      return;
    case WorkerCommand::WorkerRunning:
      status(instance, out);
      return;
    case WorkerCommand::Destroy:
      o = instance->destroy();
      hosted_.erase(it);
      out.outcome(o);
      out.pod<std::uint8_t>(0);
      return;
    default:
      o = {false, ERROR, "relact-worker: unknown command"};
  }
  out.outcome(o);
  status(instance, out);
}

}  // namespace relact::internal
