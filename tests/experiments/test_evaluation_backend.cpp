// The evaluation backends' shared contract: results in the payloads' order, and a payload asked
// for again (runners are pure) answered without running it: repeats within a call, and those
// of the last kRememberedCalls calls of the same job.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "common/evaluation.hpp"

namespace forage {
namespace {

std::atomic<int> g_runs{0};

Job counting_job(const std::string& context) {
  register_job_kind("test-counting", [](const std::string& ctx) -> JobRunner {
    return [ctx](std::string_view payload) {
      ++g_runs;
      return ctx + ":" + std::string(payload);
    };
  });
  return {"test-counting", context};
}

using Strings = std::vector<std::string>;

TEST(EvaluationBackend, RepeatsWithinACallRunOnceAndKeepTheirPlaces) {
  auto backend = make_thread_backend(2);
  const Job job = counting_job("a");
  g_runs = 0;
  EXPECT_EQ(backend->run(job, Strings{"x", "y", "x", "z", "y"}),
            (Strings{"a:x", "a:y", "a:x", "a:z", "a:y"}));
  EXPECT_EQ(g_runs, 3);
  EXPECT_EQ(backend->repeats_answered(), 2);
  EXPECT_EQ(backend->run(job, Strings{}), Strings{});
}

TEST(EvaluationBackend, RecentCallsOfTheSameJobAreRemembered) {
  auto backend = make_thread_backend(1);
  const Job job = counting_job("a");
  g_runs = 0;
  backend->run(job, Strings{"x", "y"});
  EXPECT_EQ(backend->run(job, Strings{"y", "w"}), (Strings{"a:y", "a:w"}));
  EXPECT_EQ(g_runs, 3);  // only w ran
  // x was last asked for in the first call, y in the second: after kRememberedCalls calls
  // without x, x runs again, while y is still remembered.
  for (int k = 1; k < EvaluationBackend::kRememberedCalls; ++k) backend->run(job, Strings{"v"});
  g_runs = 0;
  EXPECT_EQ(backend->run(job, Strings{"x", "y"}), (Strings{"a:x", "a:y"}));
  EXPECT_EQ(g_runs, 1);
}

TEST(EvaluationBackend, AnotherJobRunsEveryPayloadAgain) {
  auto backend = make_thread_backend(2);
  backend->run(counting_job("a"), Strings{"x"});
  g_runs = 0;
  EXPECT_EQ(backend->run(counting_job("b"), Strings{"x"}), Strings{"b:x"});
  EXPECT_EQ(g_runs, 1);
  EXPECT_EQ(backend->repeats_answered(), 0);
}

}  // namespace
}  // namespace forage
