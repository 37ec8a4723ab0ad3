// SPDX-License-Identifier: MIT
// Private text helpers shared by the readers and error messages.
#pragma once

#include <string>
#include <string_view>

namespace cspace::detail {

/// `'text'` for an error message: control and non-ASCII bytes as \xNN, long text cut to its
/// first 40 bytes with the full length noted.
std::string quoted(std::string_view text);

}  // namespace cspace::detail
