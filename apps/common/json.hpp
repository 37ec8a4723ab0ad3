// SPDX-License-Identifier: MIT
// The apps' JSON text: indented by 2, and a file or scene name that is not valid UTF-8 (JSON
// strings must be) has its bad bytes replaced by U+FFFD instead of failing the whole report.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace cspace::apps {

/// `j` as the apps print it, with a final newline.
inline std::string json_text(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace cspace::apps
