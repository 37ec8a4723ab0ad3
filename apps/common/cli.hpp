// SPDX-License-Identifier: MIT
// Shared by the apps: argument parsing and the exit-code contract (0 ok, 1 bad input,
// 2 bad usage, 3 internal error), with one error format, so every app answers the same way:
//   FILE:LINE:COL: error: MESSAGE   for a problem in a file (what cspace::ParseError says)
//   APP: error: MESSAGE             for everything else (command-line values, writing files)
// and every usage error is followed by "Run with --help for more information."
#pragma once

#include <cspace/error.hpp>
#include <cspace/scene.hpp>
#include <cspace/status.hpp>

#include "format.hpp"

#include <CLI/CLI.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <functional>
#include <initializer_list>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cspace::apps {

/// Exit status for bad input (a cspace::Error).
inline constexpr int kExitBadInput = 1;
/// Exit status for bad usage (unknown option, missing argument).
inline constexpr int kExitBadUsage = 2;
/// Exit status for an internal error (a bug in cspace, never the input's fault).
inline constexpr int kExitInternalError = 3;

/// A usage problem found after parsing (a missing start, options that do not go together):
/// reported as `APP: error: MESSAGE` with the --help hint, exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Makes `--help` show every option's default value (call before adding options; subcommands
/// made afterwards inherit it).
inline void show_defaults(CLI::App& app) { app.option_defaults()->always_capture_default(); }

/// "1 pair", "3 pairs".
inline std::string count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

/// "a, b or c".
inline std::string either(const std::vector<std::string>& names, const char* last = " or ") {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? last : ", ";
    out += names[i];
  }
  return out;
}

/// A CLI11 validator: the text is a whole number in [lo, hi] ("'four' is not a whole number").
inline CLI::Validator whole_number(long lo, long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long v = std::strtol(text.c_str(), &end, 10);
        const bool digits = !text.empty() && (std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-' || text[0] == '+');
        if (!digits || *end != '\0') return "'" + text + "' is not a whole number";
        if (errno == ERANGE) return "must be from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + text;
        if (v < lo || v > hi) return "must be from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + text;
        return {};
      },
      "in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]");
}

/// A CLI11 validator: the text is a finite number of at least `lo` ("'abc' is not a number").
inline CLI::Validator real_number(double lo = -HUGE_VAL) {
  return CLI::Validator(
      [lo](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])) || *end != '\0' || !std::isfinite(v)) {
          return "'" + text + "' is not a number";
        }
        if (v < lo) return "must be at least " + shortest(lo) + ", got " + text;
        return {};
      },
      std::isfinite(lo) ? ">= " + shortest(lo) : std::string());
}

/// A CLI11 validator for a file name: not empty.
inline CLI::Validator file_name() {
  return CLI::Validator([](std::string& text) -> std::string { return text.empty() ? "an empty file name" : std::string(); },
                        "");
}

/// A CLI11 validator: the text is one of `names` ("'fast' is not one of naive, sweep, reduced").
inline CLI::Validator one_of(std::vector<std::string> names) {
  return CLI::Validator(
      [names](std::string& text) -> std::string {
        for (const std::string& n : names) {
          if (text == n) return {};
        }
        return "'" + text + "' is not one of " + either(names, ", ");
      },
      "{" + CLI::detail::join(names, ",") + "}");
}

namespace detail {

// CLI11's message, rephrased where it misleads: an unknown subcommand names the known ones, and
// unexpected arguments say which kind they are.
inline std::string usage_message(const CLI::App& app, int argc, char** argv, const CLI::ParseError& e) {
  const std::vector<const CLI::App*> subs = app.get_subcommands([](const CLI::App*) { return true; });
  if (!subs.empty() && app.get_require_subcommand_min() > 0) {
    bool any_parsed = false;
    std::vector<std::string> known;
    for (const CLI::App* s : subs) {
      any_parsed = any_parsed || s->parsed();
      known.push_back(s->get_name());
    }
    if (!any_parsed) {
      // The subcommand comes first: a first word that is not an option names an unknown one.
      if (argc > 1 && argv[1][0] != '-' && argv[1][0] != '\0') {
        return "unknown subcommand '" + std::string(argv[1]) + "': the subcommands are " + either(known, " and ");
      }
      if (std::string(e.what()).find("subcommand") != std::string::npos) {
        return "a subcommand is required, before its options: " + either(known);
      }
    }
  }
  std::string what = e.what();
  // CLI11's counting messages, in words.
  if (what.find("At Most 1 required but received") != std::string::npos) {
    return what.substr(0, what.find(':')) + ": given more than once";
  }
  if (what.find("1 required") != std::string::npos && what.find("missing") != std::string::npos) {
    return what.substr(0, what.find(':')) + ": needs a value";
  }
  for (const char* prefix : {"The following argument was not expected: ", "The following arguments were not expected: "}) {
    if (what.rfind(prefix, 0) == 0) {
      const std::string rest = what.substr(std::string(prefix).size());
      return (rest.rfind("-", 0) == 0 ? "unknown option or extra argument: " : "unexpected argument: ") + rest;
    }
  }
  return what;
}

}  // namespace detail

/// Parses the command line, then runs `body`. `--help` prints help and returns 0; a usage
/// error (CLI11's or a UsageError) prints `APP: error: …` and the --help hint and returns 2; a
/// cspace::ParseError prints `FILE:LINE:COL: error: …`, another cspace::Error `APP: error: …`,
/// and both return 1; a cspace::InternalError prints `APP: internal error: …` and returns 3.
/// Output files are written by `body` only after all work succeeded.
namespace detail {

// An empty list as a default says nothing in --help ("=[]"): drop it, in every subcommand too.
inline void drop_empty_defaults(CLI::App& app) {
  for (CLI::Option* o : app.get_options()) {
    if (o->get_default_str() == "[]") o->default_str("");
  }
  for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) drop_empty_defaults(*sub);
}

}  // namespace detail

inline int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  const std::string name = app.get_name();
  detail::drop_empty_defaults(app);
  auto usage = [&](const std::string& message) {
    std::cerr << name << ": error: " << message << "\nRun with --help for more information.\n";
    return kExitBadUsage;
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return usage(detail::usage_message(app, argc, argv, e));
  }
  try {
    const int status = body();
    // A report that cannot be written (a full disk, a closed pipe) is an error, not a success.
    std::cout.flush();
    if (!std::cout) {
      std::cerr << name << ": error: cannot write standard output\n";
      return kExitBadInput;
    }
    return status;
  } catch (const UsageError& e) {
    return usage(e.what());
  } catch (const cspace::ParseError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const cspace::Error& e) {
    std::cerr << name << ": error: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << name << ": error: out of memory\n";
    return kExitBadInput;
  } catch (const cspace::InternalError& e) {
    std::cerr << name << ": internal error: " << e.what() << '\n';
    return kExitInternalError;
  } catch (const std::exception& e) {
    // Anything else is a bug in cspace too (a library below it failing unexpectedly).
    std::cerr << name << ": internal error: " << e.what() << '\n';
    return kExitInternalError;
  }
}

/// Throws the error for a start or goal a planner refused (status start_blocked, start_outside,
/// goal_blocked or goal_outside): at the scene file's `start`/`goal` line when the file gave
/// it, else as the command-line option's (`--start (3.5, 5) is inside obstacle 'A'`).
[[noreturn]] inline void placement_refused(PathStatus status, const std::string& reason, const Scene& scene) {
  const bool start = status == PathStatus::start_blocked || status == PathStatus::start_outside;
  const std::optional<Placement>& p = start ? scene.start : scene.goal;
  if (p && p->source.known()) throw ParseError(p->source.path, p->source.line, p->source.column, reason);
  const bool named = reason.rfind(start ? "start " : "goal ", 0) == 0;
  throw Error(named ? "--" + reason : reason);
}

}  // namespace cspace::apps
