// Genomes: invariants, JSON round trip, malformed files, DOT export.
#include <gtest/gtest.h>

#include <filesystem>

#include "algorithms/neatfa/neat/genome_io.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "tests/neat/neat_test_util.hpp"

namespace forage::neat {
namespace {

using testing::make_genome;

Genome sample() {
  return make_genome(2, true, 1, {7},
                     {{0, 0, 3, 0.1}, {1, 1, 3, -2.5, false}, {4, 2, 7, 1.0 / 3}, {5, 7, 3, 1e-17}},
                     42);
}

// The message of the UserError `fn` throws ("" if none).
template <typename Fn>
std::string error_of(Fn fn) {
  try {
    fn();
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(NeatGenome, JsonRoundTripIsExact) {
  const Genome g = sample();
  const nlohmann::json j = genome_to_json(g);
  EXPECT_EQ(genome_from_json(nlohmann::json::parse(j.dump()), "x"), g);
}

TEST(NeatGenome, FileRoundTrip) {
  const auto path = std::filesystem::temp_directory_path() / "forage_test_neat_genome.json";
  save_genome(sample(), path);
  EXPECT_EQ(load_genome(path), sample());
  std::filesystem::remove(path);
}

TEST(NeatGenome, MalformedGenomesAreNamedErrors) {
  auto load = [](const std::string& text) {
    return error_of([&] { genome_from_json(parse_json(text, "g.json"), "g.json"); });
  };
  const std::string nodes = R"("nodes": [{"id": 0, "type": "input"}, {"id": 1, "type": "output"}])";
  auto with = [&](const std::string& connections) {
    return R"({"id": 1, )" + nodes + R"(, "connections": [)" + connections + "]}";
  };
  EXPECT_EQ(load(with(R"({"innovation": 0, "from": 0, "to": 1, "weight": 1, "enabled": true})")),
            "");
  EXPECT_NE(load(with(R"({"innovation": 0, "from": 0, "to": 9, "weight": 1, "enabled": true})"))
                .find("g.json: connections[0]: to node 9 does not exist"),
            std::string::npos);
  EXPECT_NE(load(with(R"({"innovation": 3, "from": 0, "to": 1, "weight": 1, "enabled": true},
                         {"innovation": 3, "from": 1, "to": 1, "weight": 1, "enabled": true})"))
                .find("connections[1]: innovation 3 is duplicated"),
            std::string::npos);
  EXPECT_NE(load(with(R"({"innovation": 0, "from": 0, "to": 1, "weight": "x", "enabled": true})"))
                .find("connections[0].weight: must be a number"),
            std::string::npos);
  EXPECT_NE(load(with(R"({"innovation": 0, "from": 0, "to": 0, "weight": 1, "enabled": true})"))
                .find("targets input node 0"),
            std::string::npos);
  EXPECT_NE(load(R"({"id": 1, "nodes": [{"id": 0, "type": "input"}, {"id": 0, "type": "output"}],
                     "connections": []})")
                .find("nodes[1]: id 0 is duplicated"),
            std::string::npos);
  EXPECT_NE(load(R"({"id": 1, "nodes": [{"id": 0, "type": "neuron"}], "connections": []})")
                .find("unknown node type"),
            std::string::npos);
  EXPECT_NE(load("{\"id\": 1, ").find("g.json: not valid JSON"), std::string::npos);
  // JSON cannot hold infinity or NaN: a weight beyond double range is unreadable, and null
  // (what writers emit for NaN) is not a number.
  EXPECT_NE(load(with(R"({"innovation": 0, "from": 0, "to": 1, "weight": 1e999, "enabled": true})"))
                .find("g.json: unreadable JSON"),
            std::string::npos);
  EXPECT_NE(load(with(R"({"innovation": 0, "from": 0, "to": 1, "weight": null, "enabled": true})"))
                .find("weight: must be a number"),
            std::string::npos);
}

TEST(NeatGenome, DotExportShowsEveryNodeAndConnection) {
  const std::string dot = genome_to_dot(sample());
  EXPECT_NE(dot.find("digraph genome_42"), std::string::npos);
  EXPECT_NE(dot.find("n7 [label=\"hidden 7\""), std::string::npos);
  EXPECT_NE(dot.find("n1 -> n3"), std::string::npos);
  EXPECT_NE(dot.find("style=dashed"), std::string::npos);  // the disabled connection
  EXPECT_NE(dot.find("innovation 5"), std::string::npos);
}

TEST(NeatGenome, CycleQueries) {
  const Genome g = make_genome(1, false, 1, {2, 3},
                               {{0, 0, 2, 1}, {1, 2, 3, 1}, {2, 3, 1, 1}, {3, 3, 2, 1, false}});
  EXPECT_TRUE(path_exists(g, 0, 1));
  EXPECT_TRUE(path_exists(g, 3, 3));  // through the disabled 3 -> 2
  EXPECT_FALSE(path_exists(g, 1, 0));
  EXPECT_FALSE(has_enabled_cycle(g));
  Genome cyclic = g;
  cyclic.connections[3].enabled = true;
  EXPECT_TRUE(has_enabled_cycle(cyclic));
}

}  // namespace
}  // namespace forage::neat
