// SPDX-License-Identifier: MIT
// Reading and writing scenes: the `.scene` text format, WKT and the `.poly` maps of the
// any-angle benchmarks. Formats are described in docs/file-formats.md.
#pragma once

#include <cspace/error.hpp>
#include <cspace/export.hpp>
#include <cspace/scene.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cspace {

/// The scene file formats cspace reads and writes.
enum class SceneFormat {
  scene,  ///< cspace's own `.scene` statements
  wkt,    ///< `POLYGON` / `MULTIPOLYGON` well-known text, one obstacle per polygon
  poly,   ///< any-angle benchmark polygon maps: enclosures and obstacles
};

/// The format named by a file's extension (`.scene`, `.wkt`, `.poly`, in any case), or nothing.
CSPACE_EXPORT std::optional<SceneFormat> format_from_path(std::string_view path);
/// The format called `name` ("scene", "wkt", "poly"), or nothing.
CSPACE_EXPORT std::optional<SceneFormat> format_from_name(std::string_view name);
/// "scene", "wkt" or "poly".
CSPACE_EXPORT std::string_view format_name(SceneFormat format);

/// What a reader checks beyond the format. By default a file's start and goal must lie in the
/// workspace and outside every obstacle (a ParseError at their line otherwise); an app that
/// replaces the file's start (or goal) with its own reads with that check off and checks the
/// one it uses.
struct ReadOptions {
  bool check_start = true;  ///< check the file's `start` against the bounds and obstacles
  bool check_goal = true;   ///< check the file's `goal` against the bounds and obstacles
};

/// Parses `.scene` text. `path` only labels errors. Throws ParseError on any problem: unknown
/// statement, wrong argument count, bad number, invalid polygon, duplicate name or statement,
/// bounds with min ≥ max, start or goal outside the free region, a file with no statement.
CSPACE_EXPORT Scene parse_scene(std::string_view text, const std::string& path = "<string>",
                                const ReadOptions& options = {});
/// Parses WKT text: a sequence of POLYGON and MULTIPOLYGON geometries (Boost.Geometry's
/// reader), each polygon an obstacle named `P1`, `P2`, … in order. Throws ParseError.
CSPACE_EXPORT Scene parse_wkt(std::string_view text, const std::string& path = "<string>");
/// Parses a `.poly` map (`polygon 1`, `E O`, then E enclosures and O obstacles, one
/// `n x1 y1 … xn yn` line each); obstacles are named `O1`, `O2`, … Throws ParseError.
CSPACE_EXPORT Scene parse_poly(std::string_view text, const std::string& path = "<string>");
/// Parses text in the given format.
CSPACE_EXPORT Scene parse(std::string_view text, SceneFormat format,
                          const std::string& path = "<string>", const ReadOptions& options = {});

/// Reads a file; the format comes from `format` or else from the extension (ParseError at
/// 1:1 when neither names one, when the file cannot be opened, or when it is empty).
CSPACE_EXPORT Scene read_scene_file(const std::string& path,
                                    std::optional<SceneFormat> format = std::nullopt,
                                    const ReadOptions& options = {});

/// Writes `.scene` text; parse_scene() of it gives back an equal Scene.
CSPACE_EXPORT std::string format_scene(const Scene& scene);
/// Writes the obstacles as WKT, one POLYGON a line (bounds, robot, start and goal have no WKT
/// form and are left out). parse_wkt() gives back the same shapes.
CSPACE_EXPORT std::string format_wkt(const Scene& scene);
/// Writes a `.poly` map: the enclosures, or the bounds as one enclosure, counter-clockwise,
/// and the obstacles clockwise. InvalidArgument when an obstacle has holes or the scene has
/// neither bounds nor enclosures. parse_poly() gives back the same regions.
CSPACE_EXPORT std::string format_poly(const Scene& scene);
/// Writes the scene in the given format.
CSPACE_EXPORT std::string format(const Scene& scene, SceneFormat format);

/// One start-goal query of a query file.
struct PointQuery {
  ExactPoint2 start;      ///< start point (exact, as written)
  ExactPoint2 goal;       ///< goal point
  SourceLocation source;  ///< where the line is (its first number)
};

/// Parses a query file: one query a line, `sx sy gx gy` (decimal numbers, read exactly);
/// blank lines and `#` comments are skipped. ParseError (`file:line:col: error: ...`) for a
/// line without exactly four numbers or with a number that is not one; an empty list is fine.
CSPACE_EXPORT std::vector<PointQuery> parse_point_queries(std::string_view text, const std::string& path = "<string>");
/// Reads and parses a query file.
CSPACE_EXPORT std::vector<PointQuery> read_point_queries(const std::string& path);

/// Reads a whole file. ParseError at 1:1 when it cannot be opened or read.
CSPACE_EXPORT std::string read_text_file(const std::string& path);
/// Writes `content` to `path` through a temporary file in the same folder renamed into place,
/// so `path` is either left as it was or holds all of `content`. A new file gets mode 0666 less
/// the process's umask (the umask is never changed); an existing file keeps its mode, and one
/// that is not writable is refused. A symbolic link is followed (the file it names is written);
/// a device or pipe (`/dev/stdout`) is written in place. Safe to call from several threads at
/// once. Throws Error ("cannot write PATH: REASON") on failure.
CSPACE_EXPORT void write_file_atomically(const std::string& path, std::string_view content);

/// Writes several files as write_file_atomically() does, all or nothing: every temporary file is
/// written before any target is replaced, so when one cannot be written none is changed (short
/// of a failing rename, which leaves the ones before it replaced).
CSPACE_EXPORT void write_files_atomically(const std::vector<std::pair<std::string, std::string_view>>& files);

}  // namespace cspace
