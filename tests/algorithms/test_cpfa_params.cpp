// CPFA parameter files: the shipped presets, validation against the SPEC's bounds, and the
// round trips through text (parameter files, settings) that tuned sets and evaluations rely on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "algorithms/cpfa/parameters.hpp"
#include "arena/geometry.hpp"
#include "common/error.hpp"
#include "common/rng.hpp"
#include "common/toml_reader.hpp"

namespace forage {
namespace {

const char* kValid =
    "p_s = 0.5\np_r = 0.01\nomega_rad = 0.2\nlambda_id = 1\nlambda_sf = 4\nlambda_lp = 3\n"
    "lambda_pd_per_s = 0.05\n";

CpfaParams parse(const std::string& text) {
  TomlReader r = TomlReader::from_string(text, "set.toml");
  return read_cpfa_params(r);
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(CpfaParams, PublishedPresetIsTheSpecSetInRadians) {
  const CpfaParams p = load_cpfa_params(resolve_cpfa_params_file("published"));
  EXPECT_EQ(p.p_s, 0.504);
  EXPECT_EQ(p.p_r, 0.001);
  EXPECT_EQ(p.omega_rad, 0.1222);
  EXPECT_NEAR(p.omega_rad, 7.0 * kPi / 180, 1e-4);
  EXPECT_EQ(p.lambda_id, 0.28);
  EXPECT_EQ(p.lambda_sf, 4.27);
  EXPECT_EQ(p.lambda_lp, 3.75);
  EXPECT_EQ(p.lambda_pd_per_s, 0.03);
  const CpfaParams i = load_cpfa_params(resolve_cpfa_params_file("iant-9"));
  EXPECT_NEAR(i.omega_rad, 13.274 * kPi / 180, 1e-4);
  EXPECT_EQ(i.lambda_pd_per_s, 0.0336);
}

TEST(CpfaParams, ValidFileReads) {
  const CpfaParams p = parse(kValid);
  EXPECT_EQ(p.p_s, 0.5);
  EXPECT_EQ(p.lambda_id, 1.0);
}

TEST(CpfaParams, OutOfBoundsNamesTheParameterAndFile) {
  const std::string e = error_of(replace(kValid, "p_r = 0.01", "p_r = 1.5"));
  EXPECT_NE(e.find("set.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("p_r"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 1]"), std::string::npos) << e;
  EXPECT_NE(error_of(replace(kValid, "omega_rad = 0.2", "omega_rad = 13")).find("omega_rad"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kValid, "lambda_sf = 4", "lambda_sf = -1")).find("lambda_sf"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kValid, "lambda_pd_per_s = 0.05", "lambda_pd_per_s = 21"))
                .find("lambda_pd_per_s"),
            std::string::npos);
}

TEST(CpfaParams, MissingUnknownAndMistypedKeysAreErrors) {
  EXPECT_NE(error_of(replace(kValid, "lambda_id = 1\n", "")).find("lambda_id: missing"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kValid) + "omega_deg = 7\n").find("omega_deg"), std::string::npos);
  EXPECT_NE(error_of(replace(kValid, "p_s = 0.5", "p_s = \"half\"")).find("p_s"),
            std::string::npos);
}

// The seven values of a set, in gene order.
Genes genes_of(const CpfaParams& p) {
  return {p.p_s, p.p_r, p.omega_rad, p.lambda_id, p.lambda_sf, p.lambda_lp, p.lambda_pd_per_s};
}

TEST(CpfaParams, FormattedSetReadsBackBitForBit) {
  const ParameterSpace& space = cpfa_parameter_space();
  Rng rng(3);
  for (int i = 0; i < 50; ++i) {
    const Genes g = draw_initial_genes(space, rng);
    const CpfaParams back = parse(format_parameter_file(space, g, "a comment\n\nover lines"));
    EXPECT_EQ(genes_of(back), g);
  }
}

TEST(CpfaParams, InitialDrawsLieWithinTheBounds) {
  const ParameterSpace& space = cpfa_parameter_space();
  Rng rng(11);
  for (int i = 0; i < 1000; ++i) {
    const Genes g = draw_initial_genes(space, rng);
    EXPECT_EQ(clamp_to_bounds(space, g), g);
  }
}

TEST(CpfaParams, SettingsOverrideTheFile) {
  Settings s;
  s.set("p_s", "0.25");
  const CpfaParams p = take_cpfa_params(s);
  EXPECT_EQ(p.p_s, 0.25);
  EXPECT_EQ(p.lambda_sf, 4.27);
  Settings bad;
  bad.set("p_s", "2");
  EXPECT_THROW(take_cpfa_params(bad), UserError);
  Settings missing;
  missing.set("params", "no-such-preset");
  EXPECT_THROW(take_cpfa_params(missing), UserError);
}

// What the tuners send: a set as settings gives the algorithm the same doubles.
TEST(CpfaParams, GenesAsSettingsRoundTripExactly) {
  const ParameterSpace& space = cpfa_parameter_space();
  Rng rng(5);
  for (int i = 0; i < 50; ++i) {
    const Genes g = draw_initial_genes(space, rng);
    Settings s;
    for (const auto& [k, v] : genes_to_settings(space, g)) s.set(k, v);
    EXPECT_EQ(genes_of(take_cpfa_params(s)), g);
  }
}

}  // namespace
}  // namespace forage
