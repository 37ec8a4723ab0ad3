// SPDX-License-Identifier: MIT
// Exceptions thrown by cspace for bad input.
#pragma once

#include <cspace/export.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace cspace {

/// Base of every exception cspace throws on bad input. Broken internal contracts throw
/// InternalError instead, never an Error.
class CSPACE_EXPORT Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A public API function was called with arguments that violate its documented
/// preconditions (a non-simple polygon, an empty name, a non-finite number, ...).
class CSPACE_EXPORT InvalidArgument : public Error {
 public:
  using Error::Error;
};

/// A file could not be read or does not follow its format. `what()` reads
/// `FILE:LINE:COLUMN: error: MESSAGE`; line and column are 1-based, the column counts bytes
/// of the line as written (a UTF-8 byte-order mark is not counted). Problems with the file as
/// a whole (missing, empty) are reported at 1:1.
class CSPACE_EXPORT ParseError : public Error {
 public:
  /// @param path the file name as given by the caller, @param line and @param column 1-based.
  ParseError(std::string path, std::size_t line, std::size_t column, std::string message);

  /// The file name as the caller gave it.
  const std::string& path() const noexcept { return path_; }
  /// 1-based line of the offending token.
  std::size_t line() const noexcept { return line_; }
  /// 1-based byte column of the offending token.
  std::size_t column() const noexcept { return column_; }
  /// The message without the location prefix.
  const std::string& message() const noexcept { return message_; }

 private:
  std::string path_;
  std::size_t line_;
  std::size_t column_;
  std::string message_;
};

/// A broken internal invariant: a bug in cspace, never a property of the input (which gets an
/// Error) nor an expected outcome (which is a status). The message names the check that failed
/// and where. Apps report it as an internal error with exit status 3.
class CSPACE_EXPORT InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace cspace
