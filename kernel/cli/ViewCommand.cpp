#include "cli/ViewCommand.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli/HttpServer.h"
#include "cli/RecordOption.h"
#include "cli/RecordingFeed.h"
#include "cli/ScenarioOptions.h"
#include "common/InputError.h"
#include "core/Kernel.h"
#include "record/McapReader.h"

namespace relact::internal {
namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stopViewing{false};

extern "C" void onStopViewing(int) {
  g_stopViewing.store(true);
}

/// The viewer's files: $RELACT_VIEWER_DIR, the installed share/relact/viewer, the source tree.
fs::path viewerDir() {
  if (const char* env = std::getenv("RELACT_VIEWER_DIR"); env && *env) return env;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  fs::path installed = exe.parent_path().parent_path() / "share" / "relact" / "viewer";
  if (!ec && fs::exists(installed / "index.html", ec)) return installed;
  return RELACT_VIEWER_SOURCE_DIR;
}

std::string contentType(const fs::path& file) {
  std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".png") return "image/png";
  return "application/octet-stream";
}

bool readFile(const fs::path& path, std::string* out) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  *out = s.str();
  return true;
}

/// The page, its scripts, and three.js from the viewer's node_modules; nothing outside them.
void serveStatic(const fs::path& root, const HttpRequest& request, HttpConnection& connection) {
  std::string path = request.path == "/" ? "/index.html" : request.path;
  bool allowed = path == "/index.html" || path.rfind("/src/", 0) == 0 ||
                 path.rfind("/node_modules/three/", 0) == 0;
  std::string body;
  if (!allowed || path.find("..") != std::string::npos || !readFile(root / path.substr(1), &body)) {
    connection.respond(404, "text/plain", "not found: " + request.path + "\n");
    return;
  }
  connection.respond(200, contentType(path), body);
}

void streamEvents(const RecordingFeed& feed, const HttpRequest& request,
                  HttpConnection& connection) {
  std::size_t next = 0;
  try {
    next = std::stoul(request.parameter("from"));
  } catch (const std::exception&) {
  }
  if (!connection.startEvents()) return;
  while (!g_stopViewing.load()) {
    bool done = false;
    std::vector<std::string> events = feed.waitFrom(next, 0.2, &done);
    for (const std::string& e : events)
      if (!connection.sendEvent("", e)) return;
    next += events.size();
    if (done && events.empty()) {
      connection.sendEvent("end", "{}");
      return;
    }
  }
}

/// Serves until Ctrl+C; 1 when the port cannot be had.
int serve(const RecordingFeed& feed, bool live, const std::string& source, int port) {
  fs::path root = viewerDir();
  std::error_code ec;
  if (!fs::exists(root / "node_modules" / "three", ec))
    std::fprintf(stderr,
                 "relact view: %s has no node_modules/three: run `npm ci` there (scripts/setup.sh "
                 "does) or the page cannot draw\n",
                 root.c_str());
  std::unique_ptr<HttpServer> listening;
  try {
    listening = std::make_unique<HttpServer>(port);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "relact view: %s (another --port, or none for a free one)\n", e.what());
    return 1;
  }
  HttpServer& server = *listening;
  std::printf("relact view: http://127.0.0.1:%d/  (Ctrl+C stops)\n", server.port());
  std::fflush(stdout);
  server.serve(
      [&](const HttpRequest& request, HttpConnection& connection) {
        if (request.path == "/api/recording") {
          connection.respond(200, "application/json", feed.snapshot(live, source));
        } else if (request.path == "/api/stream") {
          streamEvents(feed, request, connection);
        } else if (request.path == "/api/attachment") {
          std::string data;
          if (feed.attachment(request.parameter("name"), &data))
            connection.respond(200, "application/octet-stream", data);
          else
            connection.respond(404, "text/plain", "no attachment\n");
        } else {
          serveStatic(root, request, connection);
        }
      },
      g_stopViewing);
  return 0;
}

int portArgument(const CommandLine& cl) {
  std::string text = cl.value("port", "0");
  try {
    std::size_t used = 0;
    int port = std::stoi(text, &used);
    if (used == text.size() && port >= 0 && port <= 65535) return port;
  } catch (const std::exception&) {
  }
  throw UsageError("--port needs a port number (0-65535), not '" + text + "'");
}

void installStopHandler() {
  struct sigaction action {};
  action.sa_handler = onStopViewing;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

std::string liveRecordingPath(const CommandLine& cl) {
  std::string path = recordingPath(cl);
  if (!path.empty() || cl.hasSwitch("no-record")) return path;
  return (fs::temp_directory_path() / ("relact-live-" + std::to_string(getpid()) + ".mcap"))
      .string();
}

int viewLive(const CommandLine& cl, int port) {
  Scenario scenario = scenarioWithOverrides(cl);
  if (!cl.has("clock")) scenario.kernel.clock = ClockMode::Realtime;  // watch it at its pace
  KernelOptions options = kernelOptions(cl);
  fs::create_directories(options.outputDir);
  Kernel kernel(options);
  RecordingFeed feed;
  std::string path = liveRecordingPath(cl);
  if (path.empty()) throw UsageError("--live needs a recording to stream; drop --no-record");
  KernelRecorder recorder(kernel, path, options.outputDir);
  recorder.setTap([&feed](const std::string& topic, std::uint64_t ns,
                          const std::string& json) { feed.add(topic, ns, json); },
                  [&feed](const std::string& name, const std::string& data) {
                    feed.addAttachment(name, data);
                  });
  kernel.load(scenario);
  std::thread runner([&] {
    RunResult result = kernel.run(scenario.kernel.timeout);
    kernel.shutdown();
    recorder.finish();
    feed.finish();
    std::fprintf(stderr, "relact view: the run ended: %s: %s (t = %.3f s); recorded in %s\n",
                 toString(result.outcome), result.reason.c_str(), result.time, path.c_str());
  });
  int status = serve(feed, true, scenario.file, port);
  kernel.requestStop();
  runner.join();
  return status;
}

}  // namespace

int viewCommand(const CommandLine& cl) {
  int port = portArgument(cl);
  return reportingErrors([&] {
    installStopHandler();
    if (cl.hasSwitch("live")) return viewLive(cl, port);
    if (cl.positional.size() != 1) throw UsageError("'view' needs exactly one FILE.mcap");
    McapReader reader(cl.positional.front());
    RecordingFeed feed;
    feed.load(reader);
    return serve(feed, false, reader.path(), port);
  });
}

}  // namespace relact::internal
