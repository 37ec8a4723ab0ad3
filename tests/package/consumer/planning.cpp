// SPDX-License-Identifier: MIT
// Plans through the installed cspace::planning library (OMPL inside), as a user's program would.
#include <cspace/cspace.hpp>
#include <cspace/planning/plan.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: planning_consumer SCENE\n";
    return 2;
  }
  try {
    namespace pl = cspace::planning;
    pl::quiet_ompl();
    const cspace::Scene scene = cspace::read_scene_file(argv[1]);
    const pl::PlanResult r = pl::plan(pl::Problem::point(scene, {1, 1}, {9, 9}), pl::PlanRequest{});
    std::cout << "status: " << pl::to_string(r.status) << "\ncertified: " << (r.certified ? "yes" : "no") << '\n';
    return r.status == pl::PlanStatus::exact && r.certified ? 0 : 1;
  } catch (const cspace::Error& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }
}
