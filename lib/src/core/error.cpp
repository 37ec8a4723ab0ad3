// SPDX-License-Identifier: MIT
// Error types and the library version.
#include <cspace/error.hpp>
#include <cspace/version.hpp>

#include <utility>

namespace cspace {

ParseError::ParseError(std::string path, std::size_t line, std::size_t column, std::string message)
    : Error(path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message),
      path_(std::move(path)),
      line_(line),
      column_(column),
      message_(std::move(message)) {}

const char* version() noexcept { return CSPACE_VERSION_STRING; }

}  // namespace cspace
