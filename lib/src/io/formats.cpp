// SPDX-License-Identifier: MIT
// Format names, extensions, and dispatch.
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>

#include <cctype>
#include <string>

namespace cspace {

std::optional<SceneFormat> format_from_name(std::string_view name) {
  if (name == "scene") return SceneFormat::scene;
  if (name == "wkt") return SceneFormat::wkt;
  if (name == "poly") return SceneFormat::poly;
  return std::nullopt;
}

std::optional<SceneFormat> format_from_path(std::string_view path) {
  const auto dot = path.rfind('.');
  const auto slash = path.find_last_of("/\\");
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) {
    return std::nullopt;
  }
  // Extensions in any case: x.WKT is WKT.
  std::string extension(path.substr(dot + 1));
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return format_from_name(extension);
}

std::string_view format_name(SceneFormat format) {
  switch (format) {
    case SceneFormat::scene: return "scene";
    case SceneFormat::wkt: return "wkt";
    case SceneFormat::poly: return "poly";
  }
  return "scene";
}

Scene parse(std::string_view text, SceneFormat format, const std::string& path, const ReadOptions& options) {
  switch (format) {
    case SceneFormat::wkt: return parse_wkt(text, path);
    case SceneFormat::poly: return parse_poly(text, path);
    case SceneFormat::scene: break;
  }
  return parse_scene(text, path, options);
}

std::string format(const Scene& scene, SceneFormat format) {
  switch (format) {
    case SceneFormat::wkt: return format_wkt(scene);
    case SceneFormat::poly: return format_poly(scene);
    case SceneFormat::scene: break;
  }
  return format_scene(scene);
}

Scene read_scene_file(const std::string& path, std::optional<SceneFormat> format, const ReadOptions& options) {
  const std::string text = read_text_file(path);
  if (!format) format = format_from_path(path);
  if (!format) {
    throw ParseError(path, 1, 1, "unknown file kind: expected a .scene, .wkt or .poly file");
  }
  return parse(text, *format, path, options);
}

}  // namespace cspace
