#include "cli/HttpServer.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace relact::internal {

namespace {

const char* statusText(int status) {
  switch (status) {
    case 200: return "OK";
    case 400: return "Bad Request";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    default: return "Error";
  }
}

/// Reads up to the end of the request head; "" on error or a head over 16 KiB.
std::string readHead(int fd) {
  std::string head;
  char buf[2048];
  while (head.find("\r\n\r\n") == std::string::npos && head.size() < 16384) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 5000) <= 0) return "";
    ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n <= 0) return "";
    head.append(buf, static_cast<std::size_t>(n));
  }
  return head;
}

HttpRequest parseRequestLine(const std::string& head) {
  HttpRequest r;
  std::string line = head.substr(0, head.find("\r\n"));
  auto space = line.find(' ');
  auto space2 = line.find(' ', space + 1);
  if (space == std::string::npos || space2 == std::string::npos) return r;
  r.method = line.substr(0, space);
  std::string target = line.substr(space + 1, space2 - space - 1);
  auto q = target.find('?');
  r.path = percentDecode(target.substr(0, q));
  if (q != std::string::npos) r.query = target.substr(q + 1);
  return r;
}

}  // namespace

std::string percentDecode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out.push_back(static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16)));
      i += 2;
    } else {
      out.push_back(s[i]);
    }
  }
  return out;
}

std::string HttpRequest::parameter(const std::string& name) const {
  std::size_t at = 0;
  while (at <= query.size()) {
    std::size_t end = query.find('&', at);
    if (end == std::string::npos) end = query.size();
    std::string pair = query.substr(at, end - at);
    auto eq = pair.find('=');
    if (pair.substr(0, eq) == name) return eq == std::string::npos ? "" : percentDecode(pair.substr(eq + 1));
    at = end + 1;
  }
  return "";
}

bool HttpConnection::writeAll(const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    ssize_t n = send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

void HttpConnection::respond(int status, const std::string& contentType, const std::string& body) {
  std::string head = "HTTP/1.1 " + std::to_string(status) + " " + statusText(status) +
                     "\r\nContent-Type: " + contentType +
                     "\r\nContent-Length: " + std::to_string(body.size()) +
                     "\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n";
  writeAll(head + body);
}

bool HttpConnection::startEvents() {
  return writeAll(
      "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-store\r\n"
      "Connection: close\r\n\r\n");
}

bool HttpConnection::sendEvent(const std::string& event, const std::string& data) {
  std::string text;
  if (!event.empty()) text += "event: " + event + "\n";
  text += "data: " + data + "\n\n";  // data is one line of JSON
  return writeAll(text);
}

HttpServer::HttpServer(int port) {
  fd_ = socket(AF_INET, SOCK_STREAM, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("HttpServer: socket: ") + std::strerror(errno));
  int one = 1;
  setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  if (bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || listen(fd_, 16) != 0) {
    std::string why = std::strerror(errno);
    close(fd_);
    throw std::runtime_error("HttpServer: cannot listen on 127.0.0.1:" + std::to_string(port) +
                             ": " + why);
  }
  socklen_t size = sizeof addr;
  getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &size);
  port_ = ntohs(addr.sin_port);
}

HttpServer::~HttpServer() {
  for (std::thread& t : connections_)
    if (t.joinable()) t.join();
  if (fd_ >= 0) close(fd_);
}

void HttpServer::serve(const Handler& handler, const std::atomic<bool>& stop) {
  while (!stop.load()) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;
    int client = accept(fd_, nullptr, nullptr);
    if (client < 0) continue;
    connections_.emplace_back([client, &handler] {
      HttpConnection connection(client);
      std::string head = readHead(client);
      HttpRequest request = parseRequestLine(head);
      if (request.method.empty())
        connection.respond(400, "text/plain", "bad request\n");
      else if (request.method != "GET")
        connection.respond(405, "text/plain", "only GET\n");
      else
        handler(request, connection);
      close(client);
    });
  }
  for (std::thread& t : connections_)
    if (t.joinable()) t.join();
  connections_.clear();
}

}  // namespace relact::internal
