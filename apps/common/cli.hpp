// SPDX-License-Identifier: MIT
// Shared by the apps: argument parsing and the exit-code contract (0 ok, 1 bad input,
// 2 bad usage), so every app answers the same way.
#pragma once

#include <cspace/error.hpp>

#include <CLI/CLI.hpp>

#include <exception>
#include <functional>
#include <iostream>

namespace cspace::apps {

/// Exit status for bad input (a cspace::Error).
inline constexpr int kExitBadInput = 1;
/// Exit status for bad usage (unknown option, missing argument).
inline constexpr int kExitBadUsage = 2;
/// Exit status for an internal error (a bug in cspace, never the input's fault).
inline constexpr int kExitInternalError = 3;

/// Makes `--help` show every option's default value (call before adding options; subcommands
/// made afterwards inherit it).
inline void show_defaults(CLI::App& app) { app.option_defaults()->always_capture_default(); }

/// Parses the command line, then runs `body`. `--help` prints help and returns 0; a usage
/// error prints CLI11's message and returns 2; a cspace::Error prints `what()` on stderr and
/// returns 1; a cspace::InternalError prints it and returns 3. Output files are written by
/// `body` only after all work succeeded.
inline int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // CLI11's message and its "Run with --help for more information."
    return kExitBadUsage;
  }
  try {
    return body();
  } catch (const cspace::Error& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return kExitBadInput;
  } catch (const cspace::InternalError& e) {
    std::cerr << e.what() << '\n';
    return kExitInternalError;
  }
}

}  // namespace cspace::apps
