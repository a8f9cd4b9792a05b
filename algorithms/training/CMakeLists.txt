# What trainers share: the one evaluation job (trials_job), the trainer plug-in shape, and the
# tuners of real-valued parameter sets (the GA of SPEC 3 and NLopt's optimisers).
add_library(forage_algo_training
  parameter_space.cpp
  timing_csv.cpp
  trainer.cpp
  trials_job.cpp
  tuning/fitness.cpp
  tuning/ga.cpp
  tuning/ga_tuner.cpp
  tuning/nlopt_tuner.cpp
  tuning/tuner.cpp
  tuning/tuning_checkpoint.cpp
  tuning/tuning_config.cpp
  tuning/tuning_output.cpp
  tuning/tuning_trainer.cpp
)
# nlopt.hpp wraps the C library inline; the global algorithms used (ESCH, CRS2, ISRES) are in
# libnlopt itself.
target_link_libraries(forage_algo_training PUBLIC forage_arena forage_arena_io NLopt::nlopt
  nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
