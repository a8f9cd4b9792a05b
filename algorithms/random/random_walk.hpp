#pragma once
// The baseline, and the worked example of docs/adding-an-algorithm.md: each robot walks a
// correlated random walk (straight steps, each turned by a normal draw from the last), and
// once it holds a seed drives home to the nest, then walks again.
#include <memory>

#include "arena/config.hpp"
#include "arena/controller.hpp"
#include "common/settings.hpp"

namespace forage {

std::shared_ptr<const Algorithm> make_random_walk(Settings& settings, const WorldConfig& world);

}  // namespace forage
