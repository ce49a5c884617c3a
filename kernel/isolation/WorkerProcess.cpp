#include "isolation/WorkerProcess.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "isolation/WorkerProtocol.h"

extern char** environ;

namespace relact::internal {

namespace {

constexpr int kChildChannelFd = 3;

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", s);
  return text;
}

}  // namespace

std::string signalName(int signum) {
  const char* abbrev = sigabbrev_np(signum);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(signum);
}

WorkerProcess::WorkerProcess(const std::string& typeName, const std::string& pluginFile,
                             World* world, WorkerLimits limits)
    : pluginFile_(pluginFile), world_(world), limits_(std::move(limits)),
      channel_(SharedChannel::create()) {
  spawn(typeName);
  service_ = std::thread([this] { serveRequests(); });
  WireWriter hello;
  hello.pod(WorkerCommand::Hello);
  hello.pod(limits_.workerSpins ? limits_.spinMicros : 0.0);
  Robot* robot = world_ ? world_->robot() : nullptr;
  hello.boolean(world_ != nullptr);
  hello.boolean(robot != nullptr);
  if (robot) hello.model(robot->model());
  WireReader in(nullptr, 0);
  // Loading the plugin (and, under sanitizers, the runtime) may take a while on a busy machine.
  if (!call(hello, 0, {"start"}, 30.0, &in)) {
    std::optional<WorkerFault> f = fault();
    throw std::runtime_error("relact-worker for " + typeName + " " +
                             (f ? f->what : std::string("did not start")));
  }
  Outcome started = in.outcome();
  if (!started.ok) {
    kill("refused to start");
    throw std::runtime_error(started.message);
  }
}

WorkerProcess::~WorkerProcess() {
  if (reap()) {
    WireWriter quit;
    quit.pod(WorkerCommand::Quit);
    WireReader ignored(nullptr, 0);
    call(quit, 0, {"quit"}, 1.0, &ignored);
    for (int i = 0; i < 200 && reap(); ++i) usleep(1000);
    if (reap()) kill("quit");
  }
  stopping_.store(true);
  service_.join();
}

void WorkerProcess::spawn(const std::string& typeName) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, channel_.fd(), kChildChannelFd);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  std::string parent = std::to_string(getpid());
  std::vector<std::string> args = {limits_.executable, "--channel", std::to_string(kChildChannelFd),
                                   "--plugin", pluginFile_, "--type", typeName,
                                   "--cache", limits_.cacheDir, "--parent", parent};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int rc = posix_spawn(&pid_, limits_.executable.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw std::runtime_error("cannot start " + limits_.executable + ": " + std::strerror(rc));
}

bool WorkerProcess::call(const WireWriter& command, std::uint32_t instance, CallName during,
                         double timeoutSeconds, WireReader* answer) {
  // A child that died since the last call is found when this one is not answered: no waitpid
  // on the way.
  if (ended_.load(std::memory_order_acquire)) return false;
  ChannelSlot& slot = channel_.layout().command;
  if (command.bytes().size() > ChannelSlot::kCapacity) {
    kill(callName(during) + ": a message of " + std::to_string(command.bytes().size()) +
         " bytes does not fit the channel");
    return false;
  }
  {
    std::lock_guard<std::mutex> lock(faultMutex_);
    during_ = during;
    duringInstance_ = instance;
  }
  std::memcpy(slot.message, command.bytes().data(), command.bytes().size());
  slot.messageSize = static_cast<std::uint32_t>(command.bytes().size());
  const std::uint32_t seq = slot.posted.load(std::memory_order_relaxed) + 1;
  // A child busy-waiting for this command is not woken: it sees the number change.
  ChannelLayout& layout = channel_.layout();
  if (limits_.spinMicros > 0) layout.kernelCpu.store(sched_getcpu(), std::memory_order_relaxed);
  publish(slot.posted, slot.postedSleepers, seq);
  double deadline = -1.0;  // read the clock only when the first wait slice has passed
  double nextMemoryCheck = 0.0;
  double spin = limits_.spinMicros;
  while (slot.answered.load(std::memory_order_acquire) != seq) {
    awaitChange(slot.answered, slot.answeredSleepers, seq - 1, spin, 0.002, &layout.kernelCpu,
                &layout.workerCpu);
    spin = 0;  // once per call: a long step is slept through
    if (slot.answered.load(std::memory_order_acquire) == seq) break;
    if (!reap()) return false;
    double now = steadySeconds();
    if (deadline < 0) deadline = now + timeoutSeconds - 0.002;
    if (now >= nextMemoryCheck) {
      nextMemoryCheck = now + 0.005;
      if (overMemory()) return false;
    }
    if (now > deadline) {
      kill(std::string(during.what) + " did not return within " + seconds(timeoutSeconds) +
           " s");
      return false;
    }
  }
  *answer = WireReader(slot.answer, slot.answerSize);
  std::lock_guard<std::mutex> lock(faultMutex_);
  during_ = {nullptr};
  duringInstance_ = 0;
  return true;
}

void WorkerProcess::announceTick() {
  if (!limits_.workerSpins || ended_.load(std::memory_order_acquire)) return;
  ChannelLayout& layout = channel_.layout();
  layout.tickStartedAt.store(steadySeconds(), std::memory_order_relaxed);
  layout.tickAnnouncements.fetch_add(1, std::memory_order_seq_cst);
  if (layout.command.postedSleepers.load(std::memory_order_seq_cst) != 0)
    futexWake(layout.command.posted);
}

std::string WorkerProcess::callName(CallName name) {
  if (!name.what) return {};
  return name.of ? std::string(name.what) + " of " + *name.of : std::string(name.what);
}

void WorkerProcess::writeRobotState(WireWriter& command) {
  Robot* robot = world_ ? world_->robot() : nullptr;
  if (!robot) {
    command.pod(kNoRobot);
    return;
  }
  // The robot's state changes with the world's time only (the simulation advances between
  // ticks): once per tick per child, not once per step.
  double t = world_->time();
  if (t == robotSentAt_) {
    command.pod(kRobotUnchanged);
    return;
  }
  robotSentAt_ = t;
  command.pod(kRobotState);
  command.robotState(robot->state());
}

bool WorkerProcess::alive() {
  return reap();
}

std::optional<WorkerFault> WorkerProcess::fault() const {
  std::lock_guard<std::mutex> lock(faultMutex_);
  return fault_;
}

std::uint32_t WorkerProcess::attach(ActivityContext* context) {
  std::lock_guard<std::mutex> lock(contextsMutex_);
  std::uint32_t id = nextId_++;
  contexts_[id] = context;
  return id;
}

void WorkerProcess::bind(std::uint32_t instance, ActivityContext* context) {
  std::lock_guard<std::mutex> lock(contextsMutex_);
  contexts_[instance] = context;
}

void WorkerProcess::detach(std::uint32_t instance) {
  std::lock_guard<std::mutex> lock(contextsMutex_);
  contexts_.erase(instance);
}

std::size_t WorkerProcess::attached() const {
  std::lock_guard<std::mutex> lock(contextsMutex_);
  return contexts_.size();
}

bool WorkerProcess::reap() {
  std::lock_guard<std::mutex> lock(faultMutex_);
  if (reaped_) return false;
  int status = 0;
  pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == 0) return true;
  reaped_ = true;
  ended_.store(true, std::memory_order_release);
  if (r == pid_) recordExit(status);
  return false;
}

void WorkerProcess::recordExit(int status) {
  WorkerFault f;
  // A child that died between calls (a worker thread's crash) and is found only by the call
  // after: that call never reached it, and is not named.
  const ChannelSlot& slot = channel_.layout().command;
  bool reached = slot.received.load(std::memory_order_acquire) ==
                 slot.posted.load(std::memory_order_acquire);
  f.during = reached ? callName(during_) : std::string();
  f.instance = reached ? duringInstance_ : 0;
  if (!pendingKill_.empty()) {
    f.signal = "SIGKILL";
    f.what = pendingKill_;
    f.killed = true;
  } else if (WIFSIGNALED(status)) {
    int sig = WTERMSIG(status);
    f.signal = signalName(sig);
    f.what = "the worker process died of " + f.signal + " (" + strsignal(sig) + ")";
  } else {
    f.signal = "exit";
    f.what = "the worker process exited with status " + std::to_string(WEXITSTATUS(status));
  }
  fault_ = f;
}

void WorkerProcess::kill(const std::string& what) {
  {
    std::lock_guard<std::mutex> lock(faultMutex_);
    if (reaped_) return;
    if (pendingKill_.empty()) pendingKill_ = what;
    ::kill(pid_, SIGKILL);
  }
  // SIGKILL cannot be caught: the child is gone within milliseconds.
  while (reap()) usleep(200);
}

bool WorkerProcess::overMemory() {
  if (limits_.memoryMb <= 0) return false;
  // Read without streams or allocations: the service thread does this every 10 ms.
  char path[40];
  std::snprintf(path, sizeof path, "/proc/%d/statm", static_cast<int>(pid_));
  int fd = open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  char text[128];
  ssize_t n = read(fd, text, sizeof text - 1);
  close(fd);
  if (n <= 0) return false;
  text[n] = '\0';
  long pages = 0, resident = 0;
  if (std::sscanf(text, "%ld %ld", &pages, &resident) != 2) return false;
  double mb = static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1e6;
  if (mb <= limits_.memoryMb) return false;
  kill("the worker process used " + std::to_string(static_cast<long>(mb)) +
       " MB, over kernel.worker_memory_mb = " + seconds(limits_.memoryMb));
  return true;
}

void WorkerProcess::serveRequests() {
  ChannelSlot& slot = channel_.layout().request;
  std::uint32_t served = 0;
  WireWriter out;
  double nextCheck = 0.0;
  while (!stopping_.load()) {
    awaitChange(slot.posted, slot.postedSleepers, served, 0.0, 0.01);
    std::uint32_t posted = slot.posted.load(std::memory_order_acquire);
    if (posted == served) {
      double now = steadySeconds();
      if (now >= nextCheck) {  // a worker thread may crash or grow between the kernel's calls
        nextCheck = now + 0.01;
        if (reap()) overMemory();
      }
      continue;
    }
    out.clear();
    try {
      WireReader in(slot.message, slot.messageSize);
      answer(in, out);
    } catch (const std::exception& e) {
      out.clear();
      out.string(e.what());
    }
    std::memcpy(slot.answer, out.bytes().data(), std::min(out.bytes().size(), slot.kCapacity));
    slot.answerSize = static_cast<std::uint32_t>(std::min(out.bytes().size(), slot.kCapacity));
    served = posted;
    publish(slot.answered, slot.answeredSleepers, served);
  }
}

void WorkerProcess::answer(WireReader& in, WireWriter& out) {
  auto request = in.pod<WorkerRequest>();
  Robot* robot = world_ ? world_->robot() : nullptr;
  switch (request) {
    case WorkerRequest::RobotState:
      out.robotState(robot ? robot->state() : RobotState{});
      return;
    case WorkerRequest::SetReference: {
      Eigen::VectorXd q = in.vector();
      Eigen::VectorXd qdot = in.vector();
      if (robot) robot->setReference(q, qdot);
      return;
    }
    case WorkerRequest::Reference: {
      auto ref = robot ? robot->reference() : std::pair<Eigen::VectorXd, Eigen::VectorXd>{};
      out.vector(ref.first);
      out.vector(ref.second);
      return;
    }
    case WorkerRequest::WorldTime:
      out.pod(world_ ? world_->time() : 0.0);
      return;
    case WorkerRequest::Objects:
      out.objects(world_ ? world_->objects() : std::vector<ObjectInfo>{});
      return;
    case WorkerRequest::Object: {
      std::optional<ObjectInfo> o = world_ ? world_->object(in.string()) : std::nullopt;
      out.boolean(o.has_value());
      if (o) out.object(*o);
      return;
    }
    case WorkerRequest::Contacts:
      out.contacts(world_ ? world_->contacts() : std::vector<ContactInfo>{});
      return;
    default:
      break;
  }
  auto id = in.pod<std::uint32_t>();
  // Held while the context is used: detach() waits for a request in flight.
  std::lock_guard<std::mutex> lock(contextsMutex_);
  auto it = contexts_.find(id);
  ActivityContext* context = it == contexts_.end() ? nullptr : it->second;
  // (An unbound instance is one whose constructor runs: it has no context yet, as in process.)
  const std::string gone = "the activity has been removed";
  switch (request) {
    case WorkerRequest::ApplyFact: {
      std::string text = in.string();
      out.string(context ? context->applyFact(text) : std::string());
      return;
    }
    case WorkerRequest::Truth: {
      std::string text = in.string();
      std::string error;
      int t = context ? context->truth(text, &error) : -1;
      if (!context) error = "isTrue: " + gone;
      out.pod<std::int32_t>(t);
      out.string(error);
      return;
    }
    case WorkerRequest::Query: {
      std::string pattern = in.string();
      std::string error;
      std::vector<std::string> facts;
      if (context)
        facts = context->query(pattern, &error);
      else
        error = "query: " + gone;
      out.strings(facts);
      out.string(error);
      return;
    }
    case WorkerRequest::SetState: {
      auto statenum = in.pod<std::int32_t>();
      std::string message = in.string();
      if (context) context->setState(statenum, message);
      return;
    }
    case WorkerRequest::Log: {
      auto level = in.pod<LogLevel>();
      std::string message = in.string();
      if (context) context->log(level, message);
      return;
    }
    case WorkerRequest::Time:
      out.pod(context ? context->time() : 0.0);
      return;
    case WorkerRequest::ResolvePath: {
      std::string path = in.string();
      bool output = in.boolean();
      out.string(context ? context->resolvePath(path, output) : path);
      return;
    }
    default:
      throw std::runtime_error("relact-worker: unknown request " +
                               std::to_string(static_cast<int>(request)));
  }
}

}  // namespace relact::internal
