// forage view: serves the replay viewer (viewer/) and one trace on 127.0.0.1 and prints the
// URL to open. The trace is validated first, so that a broken file is an error here rather
// than a blank page.
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "arena/io/trace.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/http_server.hpp"
#include "experiments/cli/options.hpp"

namespace forage::cli {
namespace {

namespace fs = std::filesystem;

struct ViewOptions {
  std::string trace_file;
  int port = 8765;
  std::string viewer_dir = FORAGE_VIEWER_DIR;
};

// Characters a URL path segment may hold as they are; the rest is percent-encoded.
std::string url_encode(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out.push_back(static_cast<char>(c));
    } else {
      out += fmt::format("%{:02X}", c);
    }
  }
  return out;
}

// The viewer's own files (nothing outside its folder, no hidden files) and the trace.
FileResolver viewer_files(const fs::path& viewer_dir, const fs::path& trace,
                          const std::string& trace_url) {
  return [=](const std::string& path) -> std::optional<fs::path> {
    if (path == trace_url) return trace;
    const std::string relative = path == "/" ? "index.html" : path.substr(1);
    const fs::path candidate = fs::path(relative).lexically_normal();
    if (candidate.is_absolute() || candidate.empty()) return std::nullopt;
    for (const fs::path& part : candidate) {
      if (part.string().empty() || part.string()[0] == '.') return std::nullopt;  // "..", ".git"
    }
    std::error_code ec;
    const fs::path file = fs::weakly_canonical(viewer_dir / candidate, ec);
    if (ec || !fs::is_regular_file(file, ec)) return std::nullopt;
    // Symbolic links must not lead out of the folder either.
    const fs::path inside = file.lexically_relative(viewer_dir);
    if (inside.empty() || *inside.begin() == "..") return std::nullopt;
    return file;
  };
}

void view(const ViewOptions& o) {
  if (o.port < 0 || o.port > 65535) fail("--port: must be between 0 and 65535, got {}", o.port);
  std::error_code ec;
  const fs::path viewer_dir = fs::canonical(o.viewer_dir, ec);
  if (ec || !fs::is_regular_file(viewer_dir / "index.html")) {
    fail("{}: not the viewer's folder (no index.html)", o.viewer_dir);
  }
  const Trace trace = read_trace(o.trace_file);
  const fs::path trace_path = fs::absolute(o.trace_file);
  const std::string trace_url = "/trace/" + url_encode(trace_path.filename().string());

  HttpListener listener(o.port);
  install_stop_handlers();  // Ctrl-C ends the loop below (a second one exits at once)

  const TraceHeader& h = trace.header;
  std::printf("forage view: %s (%s, %s, %d robots, %lld ticks, %d of %d seeds collected)\n",
              o.trace_file.c_str(), h.algorithm.c_str(), h.distribution.c_str(), h.robots,
              static_cast<long long>(trace.result.ticks), trace.result.deliveries,
              trace.result.seeds_total);
  std::printf("open http://127.0.0.1:%d/?trace=%s\n(Ctrl-C stops the server)\n", listener.port(),
              trace_url.substr(1).c_str());
  std::fflush(stdout);
  serve_files(listener, viewer_files(viewer_dir, trace_path, trace_url), stop_requested);
  std::printf("forage view: stopped\n");
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto opts = std::make_shared<ViewOptions>();
  CLI::App* c = app.add_subcommand("view", "Serve the replay viewer and a trace on 127.0.0.1");
  c->add_option("trace", opts->trace_file, "Trace file (from forage run --trace)")
      ->required()
      ->check(non_empty());
  c->add_option("--port,-p", opts->port, "Port (0: any free port)")->capture_default_str();
  c->add_option("--viewer-dir", opts->viewer_dir, "The viewer's folder")->capture_default_str();
  c->callback([opts] { view(*opts); });
}

}  // namespace forage::cli
