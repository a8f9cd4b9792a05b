#include "algorithms/training/tuning/tuning_checkpoint.hpp"

#include <limits>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/json_fields.hpp"

namespace forage {
using nlohmann::json;

namespace {

constexpr const char* kFormat = "forage-tuning-checkpoint";

// Wall-clock times stay out (timing.csv has them): the checkpoint is reproducible byte for byte.
json row_json(const TuningRow& r) {
  return {r.generation, r.best, r.mean, r.stddev, r.evaluations};
}

TuningRow row_from(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 5) fail("{}: a row is an array of 5 numbers", where);
  for (const json& v : j) {
    if (!v.is_number()) fail("{}: a row is an array of 5 numbers", where);
  }
  return {
      static_cast<int>(json_field::element(j, 0, where, 0, std::numeric_limits<int>::max())),
      j[1].get<double>(),
      j[2].get<double>(),
      j[3].get<double>(),
      static_cast<long>(json_field::element(j, 4, where, 0, std::numeric_limits<int64_t>::max())),
      0.0};
}

}  // namespace

void save_tuning_checkpoint(const std::filesystem::path& file, const std::string& config_text,
                            const TuningProgress& p) {
  json rows = json::array();
  for (const TuningRow& r : p.rows) rows.push_back(row_json(r));
  const json ck{
      {"format", kFormat},
      {"version", 1},
      {"config_text", config_text},
      {"rows", rows},
      {"best", {{"genes", p.best.genes}, {"fitness", p.best.fitness}, {"how", p.best.how}}},
      {"evaluations", p.evaluations},
      {"state", p.state}};
  write_file_atomically(file, ck.dump());
}

TuningProgress load_tuning_checkpoint(const std::filesystem::path& file,
                                      const std::string& config_text) {
  const std::string where = file.string();
  const json ck = parse_json(read_file(file), where);
  if (!ck.is_object() || ck.value("format", "") != kFormat) {
    fail("{}: not a forage tuning checkpoint (\"format\" must be \"{}\")", where, kFormat);
  }
  json_field::only_keys(
      ck, {"format", "version", "config_text", "rows", "best", "evaluations", "state"}, where);
  if (json_field::integer(ck, "version", where) != 1) fail("{}.version: unsupported", where);
  if (json_field::string(ck, "config_text", where) != config_text) {
    fail("{}: the run was started with a different configuration (see config.toml beside it)",
         where);
  }
  TuningProgress p;
  const auto& rows = json_field::array(ck, "rows", where);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    p.rows.push_back(row_from(rows[i], fmt::format("{}: rows[{}]", where, i)));
  }
  const json& best = json_field::member(ck, "best", where);
  try {
    p.best = {best.at("genes").get<Genes>(), best.at("fitness").get<double>(),
              best.at("how").get<std::string>()};
    p.state = ck.at("state");
  } catch (const json::exception&) {
    fail("{}: best must hold genes, fitness and how", where);
  }
  p.evaluations = static_cast<long>(
      json_field::integer(ck, "evaluations", where, 0, std::numeric_limits<int64_t>::max()));
  if (p.rows.empty() || p.rows.back().evaluations != p.evaluations) {
    fail("{}: its rows do not end at its {} evaluations", where, p.evaluations);
  }
  return p;
}

}  // namespace forage
