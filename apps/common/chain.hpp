// SPDX-License-Identifier: MIT
// Shared by the apps that take a planar chain: --chain N [--link-length L] [--link-width W]
// [--base X Y THETA], or the scene's own chain (a `chain` statement).
#pragma once

#include <cspace/cspace.hpp>

#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace cspace::apps {

/// The chain options of an app. Values are kept as text and read when the chain is chosen, so
/// that a bad value (a chain of 0 links, a negative or NaN width) is an input error (exit 1)
/// naming the option, as bad values in files are.
struct ChainOptions {
  std::string links;             ///< --chain N
  std::string length;            ///< --link-length L (default 1 / N: the chain is 1 long)
  std::string width;             ///< --link-width W (default 0: line segments)
  std::vector<std::string> base; ///< --base X Y THETA (degrees)
};

/// Adds --chain, --link-length, --link-width and --base to `app`.
inline void add_chain_options(CLI::App& app, ChainOptions& o) {
  app.add_option("--chain", o.links, "a planar chain of N links (instead of a rigid robot); default: the scene's chain, if any")
      ->type_name("N");
  app.add_option("--link-length", o.length, "length of each link of --chain (default 1/N: the chain is 1 long)")
      ->type_name("L");
  app.add_option("--link-width", o.width, "width of each link of --chain (0: line segments, as in OMPL's kinematic-chain demo)")
      ->type_name("W");
  app.add_option("--base", o.base, "the chain's base pose, THETA in degrees (default: the scene chain's base, else 0 0 0)")
      ->expected(3)
      ->type_name("X Y THETA");
}

/// A chain to check or plan for, and where it came from.
struct ChosenChain {
  std::string name;               ///< the scene chain's name, or "chain"
  std::string source;             ///< "--chain N" or "the scene's"
  std::vector<ChainLink> links;
  Pose2 base;                     ///< radians
  double base_degrees = 0;        ///< as given
  const SceneChain* scene = nullptr;  ///< the scene's chain when it is the one chosen
};

namespace detail {

// A finite decimal from an option's text (InvalidArgument naming the option otherwise).
inline double option_number(const std::string& option, const std::string& text) {
  try {
    const Decimal d = Decimal::parse(text);
    check_coordinate_range(d);
    return d.to_double();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(option + ": " + e.what());
  }
}

}  // namespace detail

/// The joint angles of `option` (degrees, one per link), in degrees as given; InvalidArgument
/// when the count is not the chain's or an angle is not a finite number.
inline std::vector<double> joint_degrees(const std::string& option, const std::vector<std::string>& degrees, std::size_t links) {
  if (degrees.size() != links) {
    throw InvalidArgument(option + ": the chain has " + std::to_string(links) + (links == 1 ? " link" : " links") + " but " +
                          std::to_string(degrees.size()) + (degrees.size() == 1 ? " angle was" : " angles were") + " given");
  }
  std::vector<double> out;
  for (const std::string& d : degrees) out.push_back(detail::option_number(option, d));
  return out;
}

/// Each link of `links` at `pose` as drawn: its two ends for a width-0 link, its four corners
/// (counter-clockwise) otherwise.
inline std::vector<std::vector<Point2>> link_outlines(const std::vector<ChainLink>& links, const ChainPose& pose) {
  std::vector<std::vector<Point2>> out;
  const auto ends = chain_link_ends(links, pose);
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const auto& [a, b] = ends[i];
    if (links[i].width > 0) {
      const Point2 d = (b - a).normalized(), n = Point2(-d.y(), d.x()) * (links[i].width / 2);
      out.push_back({a - n, b - n, b + n, a + n});
    } else {
      out.push_back({a, b});
    }
  }
  return out;
}

/// True when the options ask for a chain or the scene has one and no rigid robot was asked for.
inline bool wants_chain(const Scene& scene, const ChainOptions& o, bool rigid_asked) {
  return !o.links.empty() || (scene.chain.has_value() && !rigid_asked);
}

/// The chain the options name: `--chain N` (links `--link-length` long and `--link-width` wide),
/// else the scene's chain; its base from `--base`, else the scene chain's, else the origin.
/// InvalidArgument for a bad value; UsageError for chain options without a chain.
inline ChosenChain choose_chain(const Scene& scene, const ChainOptions& o) {
  ChosenChain out;
  if (!o.links.empty()) {
    long n = -1;
    if (!o.links.empty() && o.links.size() <= 6 && std::all_of(o.links.begin(), o.links.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      n = std::stol(o.links);
    }
    if (n < 1 || n > 100000) {
      throw InvalidArgument("--chain: a chain needs a whole number of links from 1 to 100000, got '" + o.links + "'");
    }
    const double length = o.length.empty() ? 1.0 / static_cast<double>(n) : detail::option_number("--link-length", o.length);
    const double width = o.width.empty() ? 0.0 : detail::option_number("--link-width", o.width);
    if (!(length > 0)) throw InvalidArgument("--link-length: a link's length must be positive, got " + o.length);
    if (width < 0) throw InvalidArgument("--link-width: a link's width must not be negative, got " + o.width);
    out.name = "chain";
    out.source = "--chain " + o.links;
    out.links.assign(static_cast<std::size_t>(n), ChainLink{length, width});
  } else if (scene.chain) {
    if (!o.length.empty() || !o.width.empty()) {
      throw UsageError("--link-length and --link-width shape a --chain N; the scene's chain has its own links");
    }
    out.name = scene.chain->name;
    out.source = "the scene's";
    out.scene = &*scene.chain;
    for (std::size_t k = 0; k < scene.chain->lengths.size(); ++k) {
      out.links.push_back({scene.chain->lengths[k].to_double(), scene.chain->widths[k].to_double()});
    }
    out.base_degrees = scene.chain->base_theta_degrees.to_double();
    out.base = Pose2{scene.chain->base.approx(), out.base_degrees * M_PI / 180.0};
  } else {
    throw UsageError("--link-length, --link-width and --base need a chain: give --chain N");
  }
  if (o.base.size() == 3) {
    out.base_degrees = detail::option_number("--base", o.base[2]);
    out.base = Pose2{{detail::option_number("--base", o.base[0]), detail::option_number("--base", o.base[1])},
                     out.base_degrees * M_PI / 180.0};
  }
  return out;
}

}  // namespace cspace::apps
