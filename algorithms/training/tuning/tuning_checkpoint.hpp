#pragma once
// A tuning run's checkpoint.json: its configuration and its progress (tuner.hpp), written after
// every row, last, so that it never refers to outputs that are not on disk. Doubles are written
// in their shortest round-trip form: a resumed run continues from the same bits. Wall-clock
// times are not in it (the rows read back have wall_seconds 0): they are timing.csv's.
#include <filesystem>
#include <string>

#include "algorithms/training/tuning/tuner.hpp"

namespace forage {

void save_tuning_checkpoint(const std::filesystem::path& file, const std::string& identity,
                            const TuningProgress& progress);
// A UserError (naming the file) if it is not a tuning checkpoint, or was written for another
// configuration than `identity`.
TuningProgress load_tuning_checkpoint(const std::filesystem::path& file,
                                      const std::string& identity);

}  // namespace forage
