#include <gtest/gtest.h>

#include "algorithms/registry.hpp"
#include "algorithms/training/trials_job.hpp"
#include "common/error.hpp"
#include "common/evaluation.hpp"

namespace forage {
namespace {

const char* kContext = R"([world]
nest_radius_m = 0.3
)";

TrialsRequest request(std::vector<TrialsRequest::Trial> trials) {
  TrialsRequest r;
  r.algorithm = "cpfa";
  r.settings = {{"p_s", "0.5"}};
  r.robots = 4;
  r.trials = std::move(trials);
  return r;
}

std::vector<TrialResult> evaluate(const Job& job, const TrialsRequest& r) {
  return decode_trials_results(make_job_runner(job)(encode_trials_request(r)));
}

// What the job answers is what run_trials gives in this process for the same world, settings
// and seeds: every reported field crosses the text boundary exactly.
TEST(TrialsJob, AnswersWhatTheTrialsGiveInProcess) {
  register_algorithm_jobs();
  const Job job = trials_job(kContext, 60.0);
  const TrialsRequest r = request({{11, "random"}, {12, "clustered"}});
  const auto answered = evaluate(job, r);

  WorldConfig world;
  world.nest_radius_m = 0.3;
  world.duration_s = 60;
  const auto cpfa = make_algorithm_from_map("cpfa", r.settings, world);
  std::vector<TrialSpec> specs{{11, &world.distribution("random")},
                               {12, &world.distribution("clustered")}};
  const auto local = run_trials(*cpfa, {&world, 4, PhysicsKind::kinematic, 0}, specs, 1);

  ASSERT_EQ(answered.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(answered[i].seed, local[i].seed);
    EXPECT_EQ(answered[i].robots, 4);
    EXPECT_EQ(answered[i].pickups, local[i].pickups);
    EXPECT_EQ(answered[i].deliveries, local[i].deliveries);
    EXPECT_EQ(answered[i].fitness, local[i].fitness);
    EXPECT_EQ(answered[i].percent_collected, local[i].percent_collected);
    EXPECT_EQ(answered[i].fitness_percent, local[i].fitness_percent);
  }
  EXPECT_EQ(total_fitness(answered), answered[0].fitness + answered[1].fitness);
}

// A payload's trials run as one lockstep batch, and each gives what it gives alone.
TEST(TrialsJob, ABatchGivesWhatEachTrialGivesAlone) {
  register_algorithm_jobs();
  const Job job = trials_job(kContext, 60.0);
  const auto batch =
      evaluate(job, request({{21, "random"}, {22, "random"}, {23, "semi-clustered"}}));
  ASSERT_EQ(batch.size(), 3u);
  const auto first = evaluate(job, request({{21, "random"}}));
  const auto last = evaluate(job, request({{23, "semi-clustered"}}));
  EXPECT_EQ(batch[0].fitness, first[0].fitness);
  EXPECT_EQ(batch[0].deliveries, first[0].deliveries);
  EXPECT_EQ(batch[2].fitness, last[0].fitness);
  EXPECT_EQ(batch[2].deliveries, last[0].deliveries);
}

TEST(TrialsJob, TheContextSetsTheWorldAndTheTrialLength) {
  register_algorithm_jobs();
  const TrialsRequest r = request({{31, "random"}});
  const auto short_trial = evaluate(trials_job(kContext, 10.0), r);
  const auto long_trial = evaluate(trials_job(kContext, 600.0), r);
  EXPECT_LT(short_trial[0].deliveries, long_trial[0].deliveries);
}

// A payload's [world] keys apply to its own trials, over the context's world.
TEST(TrialsJob, APayloadsWorldKeysApplyToItsTrialsAlone) {
  register_algorithm_jobs();
  const Job job = trials_job(kContext, 120.0);
  TrialsRequest blind = request({{41, "random"}});
  blind.world = "[world]\ndetection_miss = 1.0\n";
  EXPECT_EQ(evaluate(job, blind)[0].pickups, 0);
  EXPECT_GT(evaluate(job, request({{41, "random"}}))[0].pickups, 0);
  TrialsRequest bad = request({{41, "random"}});
  bad.world = "[world]\ndetection_miss = 2.0\n";
  EXPECT_THROW(evaluate(job, bad), UserError);
}

}  // namespace
}  // namespace forage
