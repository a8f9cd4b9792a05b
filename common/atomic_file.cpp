#include "common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/limits.hpp"

namespace forage {
namespace {

void write_all(int fd, std::string_view data, const std::filesystem::path& path) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("{}: cannot write: {}", path.string(), std::strerror(errno));
    }
    data.remove_prefix(static_cast<size_t>(n));
  }
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  // Appended piecewise: "." + name + ... trips GCC 12's false -Wrestrict positive.
  std::string name = ".";
  name += path.filename().string();
  name += ".tmpXXXXXX";
  std::string tmpl = (dir / name).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) fail("{}: cannot create a temporary file: {}", path.string(), std::strerror(errno));
  try {
    write_all(fd, contents, path);
    if (::fsync(fd) != 0) fail("{}: cannot flush: {}", path.string(), std::strerror(errno));
  } catch (...) {
    ::close(fd);
    ::unlink(tmpl.c_str());
    throw;
  }
  ::fchmod(fd, 0644);
  ::close(fd);
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    fail("{}: cannot replace: {}", path.string(), std::strerror(err));
  }
  // Make the rename itself durable.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void append_line_durably(const std::filesystem::path& path, std::string_view line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) fail("{}: cannot open for appending: {}", path.string(), std::strerror(errno));
  std::string data(line);
  data.push_back('\n');
  try {
    write_all(fd, data, path);
    ::fdatasync(fd);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
}

void require_regular_file(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  switch (status.type()) {
    case fs::file_type::regular:
      return;
    case fs::file_type::not_found:
      if (fs::is_symlink(fs::symlink_status(path, ec))) {
        fail("{}: a symbolic link to nothing (no such file)", path.string());
      }
      fail("{}: no such file", path.string());
    case fs::file_type::directory:
      fail("{}: is a folder, not a file", path.string());
    case fs::file_type::fifo:
      fail("{}: is a FIFO (named pipe), not a file", path.string());
    case fs::file_type::socket:
      fail("{}: is a socket, not a file", path.string());
    case fs::file_type::block:
    case fs::file_type::character:
      fail("{}: is a device, not a file", path.string());
    default:
      // status() failed for another reason than absence: a folder on the way not searchable.
      fail("{}: cannot be read: {}", path.string(), ec ? ec.message() : "not a file");
  }
}

std::string read_file(const std::filesystem::path& path) {
  require_regular_file(path);
  std::error_code ec;
  // A huge file (a video passed as --config, say) is refused before it is read into memory.
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) {
    fail("{}: too large ({} bytes; files read whole may hold at most {} MiB)", path.string(), size,
         kMaxFileBytes >> 20);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("{}: cannot open", path.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace forage
