#pragma once
// A small HTTP/1.1 server on 127.0.0.1 for `relact view`: GET only, one thread per connection,
// `Connection: close` after each response except event streams (server-sent events).
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace relact::internal {

struct HttpRequest {
  std::string method, path, query;  ///< path and query split at '?', path percent-decoded
  /// The value of ?name=... (percent-decoded), or "".
  std::string parameter(const std::string& name) const;
};

class HttpConnection {
 public:
  explicit HttpConnection(int fd) : fd_(fd) {}
  void respond(int status, const std::string& contentType, const std::string& body);
  /// Starts a text/event-stream; then send() each event. False once the client has gone.
  bool startEvents();
  bool sendEvent(const std::string& event, const std::string& data);

 private:
  bool writeAll(const std::string& bytes);
  int fd_;
};

class HttpServer {
 public:
  using Handler = std::function<void(const HttpRequest&, HttpConnection&)>;
  /// Listens on 127.0.0.1:port (0: a free port). Throws std::runtime_error when it cannot.
  explicit HttpServer(int port);
  ~HttpServer();
  int port() const { return port_; }
  /// Serves until `stop` becomes true (checked every 100 ms); then waits for open connections,
  /// whose handlers must watch `stop` too.
  void serve(const Handler& handler, const std::atomic<bool>& stop);

 private:
  int fd_ = -1;
  int port_ = 0;
  std::vector<std::thread> connections_;
};

/// "a%20b" -> "a b"; '+' stays.
std::string percentDecode(const std::string& s);

}  // namespace relact::internal
