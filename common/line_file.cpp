#include "common/line_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace forage {
namespace {

std::string gz_message(gzFile gz) {
  int code = Z_OK;
  const char* message = gzerror(gz, &code);
  if (code == Z_ERRNO) return std::strerror(errno);
  return message && *message ? message : "unknown zlib error";
}

}  // namespace

bool has_gzip_name(const std::filesystem::path& path) {
  return path.extension() == ".gz";
}

LineWriter::LineWriter(std::filesystem::path path) : path_(std::move(path)) {
  const std::filesystem::path dir = path_.has_parent_path() ? path_.parent_path() : ".";
  // Hidden, beside the target (rename() needs the same file system), unique per writer.
  std::string name = path_.filename().string();
  name.insert(0, 1, '.');
  name.append(".tmpXXXXXX");
  temp_ = (dir / name).string();
  fd_ = ::mkstemp(temp_.data());
  if (fd_ < 0) fail("{}: cannot create a temporary file: {}", path_.string(), std::strerror(errno));
  ::fchmod(fd_, 0644);
  // zlib closes the descriptor it is given; it gets a duplicate so that commit() can still
  // fsync the file after gzclose. Mode "T" writes the lines uncompressed.
  const int dup_fd = ::dup(fd_);
  gz_ = dup_fd < 0 ? nullptr : gzdopen(dup_fd, has_gzip_name(path_) ? "wb6" : "wbT");
  if (!gz_) {
    if (dup_fd >= 0) ::close(dup_fd);
    ::close(fd_);
    ::unlink(temp_.c_str());
    fail("{}: cannot open for writing", path_.string());
  }
  gzbuffer(gz_, 1 << 17);
}

LineWriter::~LineWriter() {
  if (fd_ < 0) return;
  if (gz_) gzclose(gz_);
  ::close(fd_);
  ::unlink(temp_.c_str());
}

void LineWriter::write_line(std::string_view line) {
  const bool ok = (line.empty() || gzwrite(gz_, line.data(), static_cast<unsigned>(line.size())) ==
                                       static_cast<int>(line.size())) &&
                  gzputc(gz_, '\n') == '\n';
  if (!ok) fail("{}: cannot write: {}", path_.string(), gz_message(gz_));
}

void LineWriter::commit() {
  const int closed = gzclose(gz_);
  gz_ = nullptr;
  if (closed != Z_OK) fail("{}: cannot write (zlib error {})", path_.string(), closed);
  if (::fsync(fd_) != 0) fail("{}: cannot flush: {}", path_.string(), std::strerror(errno));
  ::close(fd_);
  fd_ = -1;
  if (::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    fail("{}: cannot replace: {}", path_.string(), std::strerror(err));
  }
}

LineReader::LineReader(std::filesystem::path path) : path_(std::move(path)) {
  require_regular_file(path_);
  gz_ = gzopen(path_.c_str(), "rb");  // reads uncompressed files transparently
  if (!gz_) fail("{}: cannot open: {}", path_.string(), std::strerror(errno));
  gzbuffer(gz_, 1 << 17);
}

LineReader::~LineReader() {
  if (gz_) gzclose(gz_);
}

bool LineReader::refill() {
  if (eof_) return false;
  buffer_.erase(0, pos_);
  pos_ = 0;
  char chunk[1 << 16];
  const int n = gzread(gz_, chunk, sizeof chunk);
  if (n < 0) {
    fail("{}: line {}: corrupt or truncated compressed data ({})", path_.string(), line_number_ + 1,
         gz_message(gz_));
  }
  if (n == 0) {
    int code = Z_OK;
    gzerror(gz_, &code);
    // zlib reports a gzip stream that ends early only as "end of input" plus Z_BUF_ERROR.
    if (code == Z_BUF_ERROR) {
      fail("{}: line {}: truncated compressed data (the gzip stream ends early)", path_.string(),
           line_number_ + 1);
    }
    eof_ = true;
    return false;
  }
  buffer_.append(chunk, static_cast<std::size_t>(n));
  return true;
}

bool LineReader::next(std::string& line) {
  std::size_t scanned = pos_;
  for (;;) {
    const std::size_t nl = buffer_.find('\n', scanned);
    if (nl != std::string::npos) {
      line.assign(buffer_, pos_, nl - pos_);
      pos_ = nl + 1;
      ++line_number_;
      return true;
    }
    if (buffer_.size() - pos_ > kMaxLineBytes) {
      fail("{}: line {}: longer than {} MB (not a line-oriented text file?)", path_.string(),
           line_number_ + 1, kMaxLineBytes >> 20);
    }
    scanned = buffer_.size() - pos_;  // where the search resumes once refill() drops pos_
    if (!refill()) break;
  }
  if (pos_ < buffer_.size()) {
    fail("{}: line {}: truncated (the file ends in the middle of a line)", path_.string(),
         line_number_ + 1);
  }
  return false;
}

}  // namespace forage
