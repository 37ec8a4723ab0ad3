// SPDX-License-Identifier: MIT
// Error types, status names and the library version.
#include <cspace/error.hpp>
#include <cspace/shortest_path.hpp>
#include <cspace/status.hpp>
#include <cspace/version.hpp>

#include "detail/assert.hpp"

#include <cstring>
#include <utility>

namespace cspace {

ParseError::ParseError(std::string path, std::size_t line, std::size_t column, std::string message)
    : Error(path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message),
      path_(std::move(path)),
      line_(line),
      column_(column),
      message_(std::move(message)) {}

const char* version() noexcept { return CSPACE_VERSION_STRING; }

namespace {
constexpr const char* kStatusNames[] = {"found",         "no_path",      "start_blocked", "goal_blocked",
                                        "start_outside", "goal_outside", "limit_reached"};
}

const char* to_string(PathStatus status) { return kStatusNames[static_cast<int>(status)]; }

std::optional<PathStatus> path_status_from_string(std::string_view name) {
  for (int i = 0; i < static_cast<int>(std::size(kStatusNames)); ++i) {
    if (name == kStatusNames[i]) return static_cast<PathStatus>(i);
  }
  return std::nullopt;
}

const char* to_string(Pinches pinches) { return pinches == Pinches::closed ? "closed" : "open"; }

std::optional<Pinches> pinches_from_string(std::string_view name) {
  if (name == "open") return Pinches::open;
  if (name == "closed") return Pinches::closed;
  return std::nullopt;
}

void detail::internal_error(const char* condition, const char* file, int line, const char* message) {
  const char* base = std::strrchr(file, '/');
  throw InternalError(std::string("internal error: ") + message + " (check '" + condition + "' failed at " +
                      (base ? base + 1 : file) + ":" + std::to_string(line) + "; this is a bug in cspace)");
}

}  // namespace cspace
