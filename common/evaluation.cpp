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

  std::vector<std::string> run_distinct(const Job& job,
                                        std::span<const std::string> payloads) override {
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

std::vector<std::string> EvaluationBackend::run(const Job& job,
                                                std::span<const std::string> payloads) {
  if (job_.change_to(job)) answers_.clear();
  const long call = ++calls_;
  // The payloads not answered before, each once, in the order they first appear.
  std::unordered_map<std::string_view, std::size_t> fresh_index;
  for (const std::string& p : payloads) {
    if (!answers_.contains(p)) fresh_index.try_emplace(p, fresh_index.size());
  }
  std::vector<std::string> fresh_results;
  if (fresh_index.size() == payloads.size()) {
    fresh_results = run_distinct(job, payloads);  // no repeats, as in most calls
  } else if (!fresh_index.empty()) {
    std::vector<std::string> fresh(fresh_index.size());
    for (const auto& [p, k] : fresh_index) fresh[k] = p;
    fresh_results = run_distinct(job, fresh);
  }
  std::vector<std::string> results;
  results.reserve(payloads.size());
  for (const std::string& p : payloads) {
    auto it = answers_.find(p);
    if (it == answers_.end()) {
      it = answers_.emplace(p, Answer{std::move(fresh_results[fresh_index.at(p)]), call}).first;
    } else {
      repeats_answered_ += 1;
      it->second.call = call;
    }
    results.push_back(it->second.result);
  }
  std::erase_if(answers_, [&](const auto& a) { return a.second.call <= call - kRememberedCalls; });
  return results;
}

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

bool CurrentJob::change_to(const Job& job) {
  if (set_ && job.kind == kind_ && job.context == context_) return false;
  kind_ = job.kind;
  context_ = job.context;
  set_ = true;
  return true;
}

bool JobRunnerCache::use(const Job& job) {
  if (!job_.change_to(job) && runner_) return false;
  runner_ = {};  // a factory that throws leaves none, so that the next use() builds again
  runner_ = make_job_runner(job);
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
