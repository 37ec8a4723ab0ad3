// SPDX-License-Identifier: MIT
// cspace-bench's pictures: SVG box plots of a measure per planner, a bar chart of the share of
// runs solved, and the index.html that shows them with a table of medians and quartiles.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace cspace::apps::bench {

/// A measure's values for one planner (runs without a value left out).
struct Series {
  std::string planner;
  std::vector<double> values;
  std::size_t runs = 0;  ///< all runs of the planner, with or without a value
};

/// Five-number summary with Tukey's whiskers (the extreme values within 1.5 IQR of the box).
struct Summary {
  std::size_t n = 0;
  double q1 = 0, median = 0, q3 = 0, low = 0, high = 0;  ///< low/high: the whiskers' ends
  std::vector<double> outliers;
};

/// Quartiles by linear interpolation between order statistics (R's type 7); n = 0 gives zeros.
Summary summarize(std::vector<double> values);

/// An SVG box plot of `series`: one box per planner, on a log axis when `log_scale` (values ≤ 0
/// are then left out), `n =` under each box. `what` is the axis title with its unit.
std::string box_plot(const std::string& title, const std::string& what, const std::vector<Series>& series, bool log_scale);

/// An SVG bar chart of the percentage of runs each planner solved (exact solutions), with the
/// certified share beside it.
struct Solved {
  std::string planner;
  std::size_t runs = 0, exact = 0, certified = 0;
};
std::string solved_chart(const std::string& title, const std::vector<Solved>& solved);

/// Escapes text for XML and HTML.
std::string escape(const std::string& text);

}  // namespace cspace::apps::bench
