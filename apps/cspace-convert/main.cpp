// SPDX-License-Identifier: MIT
// cspace-convert: converts scenes between .scene, .wkt and .poly and draws them as SVG.
#include <cspace/cspace.hpp>

#include "../common/cli.hpp"

#include <iostream>
#include <string>
#include <vector>

namespace {

// Says on stderr what the output format cannot carry of this scene (nothing for .scene).
void note_dropped(const cspace::Scene& scene, cspace::SceneFormat format) {
  if (format == cspace::SceneFormat::scene) return;
  std::vector<std::string> lost;
  const bool wkt = format == cspace::SceneFormat::wkt;
  if (wkt && scene.bounds) lost.push_back("the bounds");
  if (wkt && !scene.enclosures.empty()) lost.push_back("the enclosures");
  if (scene.robot) lost.push_back("the robot");
  if (scene.start) lost.push_back("the start");
  if (scene.goal) lost.push_back("the goal");
  // Names are lost unless they already are the ones the format gives (P1, P2, ... or O1, ...).
  bool renamed = false;
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    renamed = renamed || scene.obstacles[i].name != (wkt ? "P" : "O") + std::to_string(i + 1);
  }
  if (renamed) lost.push_back(wkt ? "the obstacle names (they become P1, P2, ...)" : "the obstacle names (they become O1, O2, ...)");
  if (lost.empty()) return;
  std::cerr << "cspace-convert: note: " << (wkt ? "WKT" : ".poly") << " cannot hold " << cspace::apps::either(lost, " and ")
            << "; they are left out\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Convert a scene between the .scene, .wkt and .poly formats, and draw it as SVG. A MovingAI\n"
      "grid map (.map) becomes an exact polygon map: bounds [0, width] x [0, height], blocked cells\n"
      "as merged rectangles, row 0 at the top (cell (x, y) is [x, x+1] x [height-y-1, height-y]).\n"
      "The converted text goes to -o FILE, or to standard output when no -o and no --svg is given\n"
      "(or when --to is given without -o). Nothing is written when the input has an error.\n"
      "WKT holds obstacles only: bounds, start, goal, robot and names are dropped (said on stderr).",
      "cspace-convert"};
  cspace::apps::show_defaults(app);
  std::string input, from, to, output, svg;
  const CLI::Validator formats = cspace::apps::one_of({"scene", "wkt", "poly"});
  app.add_option("IN", input, "input file (.scene, .wkt, .poly, or a MovingAI .map)")->required()->check(cspace::apps::file_name());
  app.add_option("--from", from, "input format (default: from the extension)")
      ->check(cspace::apps::one_of({"scene", "wkt", "poly", "map"}));
  app.add_option("--to", to, "output format (default: from -o's extension, else scene)")
      ->check(formats);
  app.add_option("-o,--output", output, "write the converted scene to this file")->check(cspace::apps::file_name());
  app.add_option("--svg", svg, "draw the scene to this SVG file")->check(cspace::apps::file_name());

  return cspace::apps::run(app, argc, argv, [&] {
    const bool grid = from == "map" || (from.empty() && input.size() > 4 && input.compare(input.size() - 4, 4, ".map") == 0);
    auto in_format = from.empty() || grid ? std::nullopt : cspace::format_from_name(from);
    const cspace::Scene scene = grid ? cspace::polygon_map(cspace::GridMap::parse_movingai(cspace::read_text_file(input), input)) : cspace::read_scene_file(input, in_format);

    std::optional<cspace::SceneFormat> out_format = cspace::format_from_name(to);
    if (!out_format && !output.empty()) {
      out_format = cspace::format_from_path(output);
      if (!out_format) {
        throw cspace::apps::UsageError("cannot tell the output format of '" + output +
                                       "' from its extension: name it .scene, .wkt or .poly, or give --to");
      }
    }
    if (!out_format) out_format = cspace::SceneFormat::scene;
    const bool text_wanted = !output.empty() || !to.empty() || svg.empty();

    // Everything is produced before anything is written.
    const std::string text = text_wanted ? cspace::format(scene, *out_format) : std::string();
    std::string picture;
    if (!svg.empty()) {
      cspace::SvgCanvas canvas = cspace::draw_scene(scene);
      canvas.title("cspace-convert: " + input + " (" + cspace::apps::count(scene.obstacles.size(), "obstacle", "obstacles") +
                   (scene.robot && !scene.robot->is_point() ? ", robot " + scene.robot->name : std::string()) + ")");
      picture = canvas.str();
    }

    if (text_wanted) note_dropped(scene, *out_format);

    std::vector<std::pair<std::string, std::string_view>> files;
    if (!output.empty()) files.emplace_back(output, text);
    if (!svg.empty()) files.emplace_back(svg, picture);
    cspace::write_files_atomically(files);  // all or none
    if (output.empty() && text_wanted) std::cout << text;
    return 0;
  });
}
