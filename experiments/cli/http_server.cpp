#include "experiments/cli/http_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string_view>
#include <thread>

#include "common/error.hpp"

namespace forage::cli {
namespace {

constexpr std::size_t kMaxRequestBytes = 16 * 1024;

bool send_all(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::send(fd, data.data(), data.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;  // the browser went away: nothing to do
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

void send_status(int fd, int code, const char* reason, const char* extra_headers = "") {
  const std::string body = std::to_string(code) + " " + reason + "\n";
  send_all(fd, fmt::format("HTTP/1.1 {} {}\r\nContent-Type: text/plain; charset=utf-8\r\n"
                           "Content-Length: {}\r\n{}Connection: close\r\n\r\n{}",
                           code, reason, body.size(), extra_headers, body));
}

// The request head (request line and headers), or "" if the client sent nothing usable in
// time (a receive timeout is set on the socket).
std::string read_request_head(int fd) {
  std::string head;
  char buf[4096];
  while (head.find("\r\n\r\n") == std::string::npos && head.size() < kMaxRequestBytes) {
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return {};
    head.append(buf, static_cast<std::size_t>(n));
  }
  return head;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Percent-decodes the path of a request target (the query is dropped); nullopt if malformed.
std::optional<std::string> decode_path(std::string_view target) {
  target = target.substr(0, target.find_first_of("?#"));
  if (target.empty() || target[0] != '/') return std::nullopt;
  std::string out;
  for (std::size_t i = 0; i < target.size(); ++i) {
    if (target[i] != '%') {
      out.push_back(target[i]);
      continue;
    }
    const int hi = i + 2 < target.size() ? hex_value(target[i + 1]) : -1;
    const int lo = hi >= 0 ? hex_value(target[i + 2]) : -1;
    if (lo < 0) return std::nullopt;
    const char c = static_cast<char>(hi * 16 + lo);
    if (c == '\0') return std::nullopt;
    out.push_back(c);
    i += 2;
  }
  return out;
}

void send_file(int fd, const std::filesystem::path& file, bool with_body) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (!in || ec) return send_status(fd, 404, "Not Found");
  // no-store: a trace re-recorded under the same name must not come from the cache.
  if (!send_all(fd, fmt::format("HTTP/1.1 200 OK\r\nContent-Type: {}\r\nContent-Length: {}\r\n"
                                "Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\n"
                                "Connection: close\r\n\r\n",
                                content_type_of(file), size))) {
    return;
  }
  if (!with_body) return;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    if (!send_all(fd, std::string_view(buf, static_cast<std::size_t>(in.gcount())))) return;
  }
}

void answer(int fd, const FileResolver& resolve) {
  const std::string head = read_request_head(fd);
  if (head.empty()) return;
  const std::string_view line(head.data(), head.find("\r\n"));
  const std::size_t sp1 = line.find(' '), sp2 = line.rfind(' ');
  if (sp1 == std::string_view::npos || sp2 <= sp1 ||
      line.substr(sp2 + 1).rfind("HTTP/1.", 0) != 0) {
    return send_status(fd, 400, "Bad Request");
  }
  const std::string_view method = line.substr(0, sp1);
  if (method != "GET" && method != "HEAD") {
    return send_status(fd, 405, "Method Not Allowed", "Allow: GET, HEAD\r\n");
  }
  const auto path = decode_path(line.substr(sp1 + 1, sp2 - sp1 - 1));
  if (!path) return send_status(fd, 400, "Bad Request");
  const auto file = resolve(*path);
  if (!file) return send_status(fd, 404, "Not Found");
  send_file(fd, *file, method == "GET");
}

}  // namespace

HttpListener::HttpListener(int port) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) fail("--port {}: cannot create a socket: {}", port, std::strerror(errno));
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd_, 16) != 0) {
    const int err = errno;
    ::close(fd_);
    fail("--port {}: cannot listen on 127.0.0.1: {}", port, std::strerror(err));
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
}

HttpListener::~HttpListener() {
  ::close(fd_);
}

void serve_files(const HttpListener& listener, const FileResolver& resolve,
                 const std::function<bool()>& stop) {
  // Polls rather than blocks in accept(), so that `stop` is checked even though signal
  // handlers restart interrupted calls.
  pollfd waiting{listener.fd(), POLLIN, 0};
  while (!stop()) {
    const int ready = ::poll(&waiting, 1, 200);
    if (ready <= 0) {
      if (ready < 0 && errno != EINTR)
        fail("cannot wait for connections: {}", std::strerror(errno));
      continue;
    }
    const int client = ::accept4(listener.fd(), nullptr, nullptr, SOCK_CLOEXEC);
    if (client < 0) {
      if (errno == EINTR || errno == ECONNABORTED) continue;
      fail("cannot accept a connection: {}", std::strerror(errno));
    }
    // A client that connects and sends nothing must not hold its thread for long.
    const timeval timeout{5, 0};
    ::setsockopt(client, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    ::setsockopt(client, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof timeout);
    // Browsers open idle connections ahead of need: one thread per connection, so that such a
    // connection does not hold up the request behind it. Each thread owns a copy of the
    // resolver (it may outlive this function when the server stops).
    std::thread([client, resolve] {
      answer(client, resolve);
      ::close(client);
    }).detach();
  }
}

std::string content_type_of(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".jsonl") return "application/x-ndjson";
  if (ext == ".gz") return "application/gzip";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".ico") return "image/x-icon";
  if (ext == ".md" || ext == ".txt") return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

}  // namespace forage::cli
