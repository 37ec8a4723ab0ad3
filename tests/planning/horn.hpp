// SPDX-License-Identifier: MIT
// The chain problem a horn scene (scripts/chain-horn N) describes: width-0 links, the base at the
// origin, the scene's start and goal (degrees in the file).
#pragma once

#include <cspace/cspace.hpp>
#include <cspace/planning/plan.hpp>

#include <cmath>
#include <vector>

namespace cspace::planning::testing {

inline Problem horn_problem(const Scene& s) {
  std::vector<ChainLink> links;
  State start, goal;
  for (std::size_t k = 0; k < s.chain->lengths.size(); ++k) {
    links.push_back({s.chain->lengths[k].to_double(), 0.0});
    start.push_back(s.chain->start_degrees[k].to_double() * M_PI / 180);
    goal.push_back(s.chain->goal_degrees[k].to_double() * M_PI / 180);
  }
  return Problem::chain(s, CollisionRobot::chain(links), Pose2{{0, 0}, 0}, start, goal);
}

}  // namespace cspace::planning::testing
