// The MPI evaluation backend (built when OpenMPI is found; common/mpi_none.cpp otherwise).
//
// Protocol, rank 0 to workers: Hello (thread request) once, then per job a Job message (kind and
// context) before the first Work message of that job; Work carries a chunk of payloads with the
// index of the first. Workers answer Hello with their thread count, Work with a Result (same
// indices) or an Error. Stop ends a worker. Dynamic load balancing: every rank takes more work
// when it has finished some, rank 0's own threads taking one payload at a time, workers a chunk
// per thread with two chunks in flight so they never wait for the next. Results are stored by
// index, so the answer is the same whichever rank evaluated what.
//
// Only the main thread calls MPI (MPI_THREAD_FUNNELED); waiting polls with short sleeps rather
// than blocking, because OpenMPI's blocking calls spin and would steal a core from evaluation.
#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/mpi.hpp"
#include "common/parallel.hpp"

namespace forage {
namespace {

enum Tag : int { kHello = 1, kJob, kWork, kResult, kError, kStop };
constexpr int kChunksInFlight = 2;

bool g_active = false;  // rank 0 of an MPI job, until shutdown
int g_size = 1;

// Length-prefixed fields in one byte buffer: what every message carries.
class Writer {
 public:
  void put(uint64_t v) { bytes_.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void put(std::string_view s) {
    put(static_cast<uint64_t>(s.size()));
    bytes_.append(s);
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  uint64_t number() {
    need(sizeof(uint64_t));
    uint64_t v;
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string_view text() {
    const uint64_t n = number();
    need(n);
    const std::string_view s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }

 private:
  void need(uint64_t n) const {
    if (n > bytes_.size() - at_) throw std::runtime_error("mpi: truncated message");
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
};

// Sleeps between polls, longer the longer nothing arrives (50 us up to 2 ms): answers come
// back quickly, and a rank waiting through a long evaluation costs next to no CPU.
class Backoff {
 public:
  void wait() {
    std::this_thread::sleep_for(std::chrono::microseconds(us_));
    us_ = std::min(2 * us_, 2000);
  }
  void reset() { us_ = 50; }

 private:
  int us_ = 50;
};

// Waits (without spinning a core) for a message from `source` (or any) and receives it.
std::string receive(int source, MPI_Status& status) {
  int ready = 0;
  Backoff backoff;
  for (;;) {
    MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &ready, &status);
    if (ready) break;
    backoff.wait();
  }
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::string bytes(static_cast<std::size_t>(count), '\0');
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

void send(int dest, Tag tag, const std::string& bytes) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD);
}

int resolve_threads(uint64_t requested) {
  return requested > 0 ? static_cast<int>(requested) : default_thread_count();
}

// A worker rank: serves rank 0 until Stop.
void serve() {
  JobRunner runner;
  int threads = 1;
  for (;;) {
    MPI_Status status;
    const std::string bytes = receive(0, status);
    Reader in(bytes);
    if (status.MPI_TAG == kStop) return;
    if (status.MPI_TAG == kHello) {
      threads = resolve_threads(in.number());
      Writer out;
      out.put(static_cast<uint64_t>(threads));
      send(0, kHello, out.bytes());
      continue;
    }
    try {
      if (status.MPI_TAG == kJob) {
        Job job;
        job.kind = in.text();
        job.context = in.text();
        runner = make_job_runner(job);
        continue;
      }
      const uint64_t first = in.number(), count = in.number();
      std::vector<std::string_view> payloads(count);
      for (auto& p : payloads) p = in.text();
      std::vector<std::string> results(count);
      parallel_for(count, threads, [&](std::size_t i) { results[i] = runner(payloads[i]); });
      Writer out;
      out.put(first);
      out.put(count);
      for (const auto& r : results) out.put(r);
      send(0, kResult, out.bytes());
    } catch (const std::exception& e) {
      Writer err;
      err.put(dynamic_cast<const UserError*>(&e) ? 1 : 0);
      err.put(e.what());
      send(0, kError, err.bytes());
    }
  }
}

void shutdown() {
  if (!g_active) return;
  g_active = false;
  for (int r = 1; r < g_size; ++r) send(r, kStop, "");
  MPI_Finalize();
}

class MpiBackend final : public EvaluationBackend {
 public:
  explicit MpiBackend(int requested_threads) : threads_(resolve_threads(requested_threads)) {
    Writer hello;
    hello.put(static_cast<uint64_t>(requested_threads));
    for (int r = 1; r < g_size; ++r) send(r, kHello, hello.bytes());
    workers_.resize(static_cast<std::size_t>(g_size));
    for (int r = 1; r < g_size; ++r) {
      MPI_Status status;
      const std::string bytes = receive(r, status);
      workers_[r].threads = static_cast<int>(Reader(bytes).number());
      total_threads_ += workers_[r].threads;
    }
    total_threads_ += threads_;
  }

  std::vector<std::string> run_distinct(const Job& job,
                                        std::span<const std::string> payloads) override {
    // After a failure, answers to the abandoned round may still arrive: refuse to go on.
    if (broken_) throw std::logic_error("mpi backend used after a failed evaluation");
    if (cache_.use(job)) ++job_serial_;
    Round round;
    round.payloads = payloads;
    round.results.resize(payloads.size());
    std::vector<std::thread> local;
    for (int t = 0; t < threads_; ++t) local.emplace_back([&] { evaluate_locally(round); });
    try {
      dispatch(job, round);
    } catch (...) {
      round.stop = true;
      broken_ = true;
      for (auto& th : local) th.join();
      throw;
    }
    for (auto& th : local) th.join();
    if (round.local_error) {
      broken_ = true;
      std::rethrow_exception(round.local_error);
    }
    return std::move(round.results);
  }

  std::string describe() const override {
    return fmt::format("{} MPI ranks, {} threads", g_size, total_threads_);
  }
  int threads() const override { return total_threads_; }

 private:
  struct Worker {
    int threads = 1;
    int in_flight = 0;
    long job_serial = -1;  // the job this worker has built a runner for
  };

  // One call of run(): the payloads, their results, and who takes what next.
  struct Round {
    std::span<const std::string> payloads;
    std::vector<std::string> results;
    std::mutex mutex;
    std::size_t next = 0;
    std::atomic<std::size_t> done{0};
    std::atomic<bool> stop{false};
    std::exception_ptr local_error;

    // The next `count` unclaimed payloads [first, last).
    std::pair<std::size_t, std::size_t> claim(std::size_t count) {
      std::lock_guard lock(mutex);
      const std::size_t first = next;
      next = std::min(payloads.size(), next + count);
      return {first, next};
    }
  };

  void evaluate_locally(Round& round) {
    while (!round.stop) {
      const auto [i, end] = round.claim(1);
      if (i == end) return;
      try {
        round.results[i] = cache_.runner()(round.payloads[i]);
      } catch (...) {
        std::lock_guard lock(round.mutex);
        if (!round.local_error) round.local_error = std::current_exception();
        round.stop = true;
      }
      round.done.fetch_add(1);
    }
  }

  // Rank 0's main thread: keeps every worker fed and collects its results.
  void dispatch(const Job& job, Round& round) {
    std::deque<std::pair<std::string, MPI_Request>> sends;  // buffers live until sent
    auto post = [&](int dest, Tag tag, std::string bytes) {
      sends.emplace_back(std::move(bytes), MPI_REQUEST_NULL);
      auto& [buffer, request] = sends.back();
      MPI_Isend(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD,
                &request);
    };
    Backoff backoff;
    while (round.done.load() < round.payloads.size() && !round.stop) {
      for (int r = 1; r < g_size; ++r) {
        Worker& w = workers_[r];
        while (w.in_flight < kChunksInFlight) {
          const auto [first, last] = round.claim(static_cast<std::size_t>(w.threads));
          if (first == last) break;
          if (w.job_serial != job_serial_) {
            Writer j;
            j.put(job.kind);
            j.put(job.context);
            post(r, kJob, std::move(j.bytes()));
            w.job_serial = job_serial_;
          }
          Writer work;
          work.put(first);
          work.put(last - first);
          for (std::size_t i = first; i < last; ++i) work.put(round.payloads[i]);
          post(r, kWork, std::move(work.bytes()));
          ++w.in_flight;
        }
      }
      while (!sends.empty()) {  // release the buffers of completed sends, oldest first
        int sent = 0;
        MPI_Test(&sends.front().second, &sent, MPI_STATUS_IGNORE);
        if (!sent) break;
        sends.pop_front();
      }
      int ready = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &ready, &status);
      if (!ready) {
        backoff.wait();
        continue;
      }
      backoff.reset();
      receive_result(status, round);
    }
    for (auto& [buffer, request] : sends) MPI_Wait(&request, MPI_STATUS_IGNORE);
  }

  void receive_result(const MPI_Status& probed, Round& round) {
    MPI_Status status = probed;
    const std::string bytes = receive(probed.MPI_SOURCE, status);
    Reader in(bytes);
    if (status.MPI_TAG == kError) {
      const bool user = in.number() != 0;
      const std::string message = fmt::format("MPI rank {}: {}", status.MPI_SOURCE, in.text());
      if (user) throw UserError(message);
      throw std::runtime_error(message);
    }
    if (status.MPI_TAG != kResult) {
      throw std::runtime_error(fmt::format("mpi: unexpected message {} from rank {}",
                                           status.MPI_TAG, status.MPI_SOURCE));
    }
    const uint64_t first = in.number(), count = in.number();
    for (uint64_t i = 0; i < count; ++i) round.results[first + i] = in.text();
    --workers_[status.MPI_SOURCE].in_flight;
    round.done.fetch_add(count);
  }

  int threads_;
  int total_threads_ = 0;
  std::vector<Worker> workers_;
  JobRunnerCache cache_;
  long job_serial_ = 0;  // counts the jobs: a worker is sent a job it has not built yet
  bool broken_ = false;
};

}  // namespace

bool mpi_built() {
  return true;
}

bool mpi_active() {
  return g_active;
}

int run_mpi_aware(int argc, char** argv, int (*command)(int, char**)) {
  if (!launched_by_mpirun()) return command(argc, argv);
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  // Ranks that share a node share its cores: each defaults to its share.
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int on_node = 1;
  MPI_Comm_size(node, &on_node);
  MPI_Comm_free(&node);
  set_processes_per_node(on_node);
  if (rank != 0) {
    serve();
    MPI_Finalize();
    return 0;
  }
  g_active = true;
  std::atexit(shutdown);  // also when the command exits early (an interrupted run)
  const int status = command(argc, argv);
  shutdown();
  return status;
}

std::unique_ptr<EvaluationBackend> make_mpi_backend(int requested_threads) {
  return std::make_unique<MpiBackend>(requested_threads);
}

}  // namespace forage
