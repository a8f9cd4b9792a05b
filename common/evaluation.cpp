#include "common/evaluation.hpp"

#include <map>
#include <mutex>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/mpi.hpp"
#include "common/parallel.hpp"

namespace forage {
namespace {

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

std::map<std::string, JobRunnerFactory>& registry() {
  static std::map<std::string, JobRunnerFactory> r;
  return r;
}

class ThreadBackend final : public EvaluationBackend {
 public:
  explicit ThreadBackend(int threads) : threads_(threads < 1 ? 1 : threads) {}

  std::vector<std::string> run(const Job& job, std::span<const std::string> payloads) override {
    cache_.use(job);
    const JobRunner& runner = cache_.runner();
    std::vector<std::string> results(payloads.size());
    parallel_for(payloads.size(), threads_,
                 [&](std::size_t i) { results[i] = runner(payloads[i]); });
    return results;
  }

  std::string describe() const override {
    return threads_ == 1 ? "serial" : fmt::format("{} threads", threads_);
  }
  int threads() const override { return threads_; }

 private:
  int threads_;
  JobRunnerCache cache_;
};

}  // namespace

void register_job_kind(const std::string& kind, JobRunnerFactory factory) {
  std::lock_guard lock(registry_mutex());
  registry()[kind] = std::move(factory);
}

JobRunner make_job_runner(const Job& job) {
  JobRunnerFactory factory;
  {
    std::lock_guard lock(registry_mutex());
    auto it = registry().find(job.kind);
    if (it == registry().end()) throw std::logic_error("unregistered job kind: " + job.kind);
    factory = it->second;
  }
  return factory(job.context);
}

bool JobRunnerCache::use(const Job& job) {
  if (runner_ && job.kind == kind_ && job.context == context_) return false;
  runner_ = make_job_runner(job);
  kind_ = job.kind;
  context_ = job.context;
  return true;
}

std::unique_ptr<EvaluationBackend> make_thread_backend(int threads) {
  return std::make_unique<ThreadBackend>(threads);
}

std::unique_ptr<EvaluationBackend> make_backend(int requested_threads) {
  if (mpi_active()) return make_mpi_backend(requested_threads);
  return make_thread_backend(requested_threads > 0 ? requested_threads : default_thread_count());
}

}  // namespace forage
