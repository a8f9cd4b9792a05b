#pragma once
// Evaluation backends: how an evolution gets its candidates evaluated, without knowing whether
// the work runs on this thread, on all cores, or on the ranks of an MPI job.
//
// Work is described as text so that it can cross process boundaries: a Job names a registered
// job kind and carries a context (e.g. the experiment's configuration, sent once), and each
// candidate is a payload (e.g. a genome as JSON plus its seed). A worker builds the runner for
// (kind, context) once and answers each payload with a result string. Runners must be pure
// functions of their payload, so every backend gives the same answers.
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace forage {

struct Job {
  std::string kind;     // a name passed to register_job_kind
  std::string context;  // shared by every payload of the job
};

using JobRunner = std::function<std::string(std::string_view payload)>;
using JobRunnerFactory = std::function<JobRunner(const std::string& context)>;

// Registers a job kind (call once per kind, before any backend runs it; idempotent by name).
void register_job_kind(const std::string& kind, JobRunnerFactory factory);
JobRunner make_job_runner(const Job& job);

// The last job something was kept for (a runner, answers): whether the next one differs.
class CurrentJob {
 public:
  // Makes `job` current; returns whether it differs from the previous one (the first does).
  bool change_to(const Job& job);

 private:
  std::string kind_, context_;
  bool set_ = false;
};

// What a backend keeps between calls: the runner of the last job, rebuilt only when the job
// changes (a new experiment stage).
class JobRunnerCache {
 public:
  // Makes `job` current; returns whether it differs from the previous one.
  bool use(const Job& job);
  const JobRunner& runner() const { return runner_; }

 private:
  CurrentJob job_;
  JobRunner runner_;
};

class EvaluationBackend {
 public:
  virtual ~EvaluationBackend() = default;
  // results[i] = runner(payloads[i]). Runners are pure, so a payload asked for again gets the
  // answer it had: a repeat within the call (a genome cloned into the population, on its
  // generation's common environments) runs once, and so does one from the last kRememberedCalls
  // calls of the same job (an elite back on fixed environments, a champion on the held-out ones).
  std::vector<std::string> run(const Job& job, std::span<const std::string> payloads);
  virtual std::string describe() const = 0;
  // Payloads evaluated at once: this process's threads, or every rank's under MPI (callers
  // may size batches by it).
  virtual int threads() const = 0;
  // Payloads answered without running, since this backend was made.
  long repeats_answered() const { return repeats_answered_; }

  // Two generations of a NeatFA evolution (its population, then its champion candidates).
  static constexpr int kRememberedCalls = 4;

 protected:
  // run() of distinct payloads, none of them remembered; the order of evaluation is the
  // backend's business.
  virtual std::vector<std::string> run_distinct(const Job& job,
                                                std::span<const std::string> payloads) = 0;

 private:
  struct Answer {
    std::string result;
    long call;  // the last call that asked for it
  };
  CurrentJob job_;
  std::unordered_map<std::string, Answer> answers_;  // the job's, from its last calls
  long calls_ = 0;
  long repeats_answered_ = 0;
};

// threads == 1: serial, in this thread. Otherwise a pool of `threads` threads.
std::unique_ptr<EvaluationBackend> make_thread_backend(int threads);

// What commands use: the MPI backend on rank 0 of an MPI job, else threads. Threads per process
// (0: its share of the cores).
std::unique_ptr<EvaluationBackend> make_backend(int requested_threads);

}  // namespace forage
