#include "core/PluginReloader.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/inotify.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>

#include "core/WallClock.h"

namespace relact::internal {
namespace fs = std::filesystem;

namespace {

std::string absolutePath(const std::string& file) {
  std::error_code ec;
  fs::path p = fs::absolute(file, ec);
  return (ec ? fs::path(file) : p).lexically_normal().string();
}

}  // namespace

PluginReloader::PluginReloader(const PluginLoader& loader, double debounceSeconds)
    : loader_(loader), debounce_(debounceSeconds) {}

PluginReloader::~PluginReloader() {
  if (thread_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    wake();
    thread_.join();
  }
  if (inotify_ >= 0) close(inotify_);
  if (wakeFd_ >= 0) close(wakeFd_);
}

void PluginReloader::ensureThread() {
  if (thread_.joinable()) return;
  inotify_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  wakeFd_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  thread_ = std::thread([this] { loop(); });
}

std::vector<std::string> PluginReloader::watch(const std::vector<std::string>& files,
                                               const std::vector<std::string>& folders) {
  std::vector<std::string> problems;
  std::lock_guard<std::mutex> lock(mutex_);
  ensureThread();
  for (const std::string& file : files) {
    std::string path = absolutePath(file);
    watched_[path] = file;
    addFolderWatch(fs::path(path).parent_path().string(), problems);
  }
  for (const std::string& folder : folders) {
    std::string path = absolutePath(folder);
    if (addFolderWatch(path, problems)) newPluginFolders_.insert(path);
  }
  return problems;
}

bool PluginReloader::addFolderWatch(const std::string& folder, std::vector<std::string>& problems) {
  for (const auto& [wd, dir] : watchedFolders_)
    if (dir == folder) return true;
  // A rebuild may replace the file (new inode), so the folder is watched, not the file.
  int wd = inotify_ < 0 ? -1
                        : inotify_add_watch(inotify_, folder.c_str(),
                                            IN_CLOSE_WRITE | IN_MODIFY | IN_MOVED_TO | IN_CREATE);
  if (wd < 0) {
    problems.push_back(folder + ": cannot watch for plugin changes: " + std::strerror(errno));
    return false;
  }
  watchedFolders_[wd] = folder;
  return true;
}

void PluginReloader::request(const std::string& file) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ensureThread();
    requests_.push_back(file);
  }
  wake();
}

void PluginReloader::dispose(std::shared_ptr<PluginLibrary> library) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ensureThread();
    disposals_.push_back(std::move(library));
  }
  wake();
}

std::vector<PreparedReload> PluginReloader::takeReady() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<PreparedReload> out;
  out.swap(ready_);
  return out;
}

bool PluginReloader::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return preparing_ || !requests_.empty() || !changedAt_.empty() || !ready_.empty() ||
         !disposals_.empty();
}

bool PluginReloader::loading() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !requests_.empty() || !changedAt_.empty() || (preparing_ && ready_.empty());
}

void PluginReloader::wake() {
  if (wakeFd_ < 0) return;
  std::uint64_t one = 1;
  [[maybe_unused]] ssize_t n = write(wakeFd_, &one, sizeof one);
}

void PluginReloader::loop() {
  // Lowest priority: on a busy core the scheduler would otherwise run a load or an unload the
  // moment it is requested, inside the spinner's tick.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 19);
  while (true) {
    int timeoutMs = -1;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (quit_) return;
      for (const auto& [file, at] : changedAt_) {
        int ms = static_cast<int>((at + debounce_ - wallSeconds()) * 1000.0) + 1;
        timeoutMs = timeoutMs < 0 ? std::max(ms, 0) : std::min(timeoutMs, std::max(ms, 0));
      }
    }
    pollfd fds[2] = {{wakeFd_, POLLIN, 0}, {inotify_, POLLIN, 0}};
    poll(fds, inotify_ >= 0 ? 2 : 1, timeoutMs);
    std::uint64_t count;
    while (read(wakeFd_, &count, sizeof count) > 0) {
    }
    drainFileEvents();
    std::vector<std::string> files;
    std::vector<std::shared_ptr<PluginLibrary>> dropped;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (quit_) return;
      dropped.swap(disposals_);
      files.swap(requests_);
      for (const std::string& f : dueFiles()) files.push_back(f);
      preparing_ = !files.empty() || !dropped.empty();
    }
    dropped.clear();  // the last reference to an old build: dlclose runs here
    for (const std::string& file : files) prepare(file);
    std::lock_guard<std::mutex> lock(mutex_);
    preparing_ = false;
  }
}

void PluginReloader::drainFileEvents() {
  if (inotify_ < 0) return;
  alignas(inotify_event) char buffer[16 * (sizeof(inotify_event) + NAME_MAX + 1)];
  while (true) {
    ssize_t n = read(inotify_, buffer, sizeof buffer);
    if (n <= 0) return;
    std::lock_guard<std::mutex> lock(mutex_);
    for (char* p = buffer; p < buffer + n;) {
      auto* event = reinterpret_cast<inotify_event*>(p);
      p += sizeof(inotify_event) + event->len;
      auto folder = watchedFolders_.find(event->wd);
      if (folder == watchedFolders_.end() || event->len == 0) continue;
      fs::path path = fs::path(folder->second) / event->name;
      auto file = watched_.find(path.string());
      if (file != watched_.end())
        changedAt_[file->second] = wallSeconds();
      else if (path.extension() == ".so" && newPluginFolders_.count(folder->second))
        changedAt_[path.string()] = wallSeconds();  // a plugin new to this run
    }
  }
}

std::vector<std::string> PluginReloader::dueFiles() {
  // A file is loaded once it has been quiet for the debounce time: a linker still writing it
  // keeps pushing the time back, so a half-written build is not picked up.
  std::vector<std::string> due;
  double now = wallSeconds();
  for (auto it = changedAt_.begin(); it != changedAt_.end();) {
    if (now - it->second < debounce_) {
      ++it;
      continue;
    }
    std::error_code ec;
    if (fs::is_regular_file(it->first, ec)) due.push_back(it->first);
    it = changedAt_.erase(it);
  }
  return due;
}

void PluginReloader::prepare(const std::string& file) {
  PreparedReload result{file, nullptr, ""};
  try {
    result.library = loader_.prepare(file);
  } catch (const PluginError& e) {
    result.error = e.reason();
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ready_.push_back(std::move(result));
}

}  // namespace relact::internal
