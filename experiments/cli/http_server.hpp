#pragma once
// A tiny blocking HTTP/1.1 file server for `forage view`: it listens on 127.0.0.1 only,
// answers GET and HEAD, one request per connection (a thread each), and serves only the files
// a resolver names. Enough for one person's browser on the same machine, nothing more.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace forage::cli {

class HttpListener {
 public:
  // Port 0 picks a free port. A port in use is a UserError.
  explicit HttpListener(int port);
  ~HttpListener();
  HttpListener(const HttpListener&) = delete;
  HttpListener& operator=(const HttpListener&) = delete;

  int port() const { return port_; }
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  int port_ = 0;
};

// Maps a decoded request path ("/", "/viewer.js") to the file to send, or nothing (404).
using FileResolver = std::function<std::optional<std::filesystem::path>(const std::string&)>;

// Answers requests until `stop()` returns true (it is checked a few times a second).
void serve_files(const HttpListener& listener, const FileResolver& resolve,
                 const std::function<bool()>& stop);

// "text/html; charset=utf-8" for .html, and so on; application/octet-stream if unknown.
std::string content_type_of(const std::filesystem::path& file);

}  // namespace forage::cli
