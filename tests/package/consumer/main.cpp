// SPDX-License-Identifier: MIT
// Reads a scene through the installed library and prints what it found.
#include <cspace/cspace.hpp>

#include <cstring>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer SCENE\n";
    return 2;
  }
  try {
    const cspace::Scene scene = cspace::read_scene_file(argv[1]);
    std::cout << "cspace " << cspace::version() << '\n'
              << "obstacles: " << scene.obstacles.size() << '\n'
              << "svg bytes: " << cspace::draw_scene(scene).str().size() << '\n';
    return std::strcmp(cspace::version(), "0.1.0") == 0 ? 0 : 1;
  } catch (const cspace::Error& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }
}
