#pragma once
// The run report's figures as Plotly JSON (internal to arclmi_report): a time-series figure per
// section and the 3-D flight path, and the script that draws them in the page.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report_columns.hpp"
#include "report_scene.hpp"

namespace arclmi::report::internal {

struct Figure {
  std::string id;
  json data = json::array();
  json layout = json::object();
  double height_px = 0;
};

struct VerticalMark {
  double t_s;
  std::string label;
};

/// A figure of stacked panels sharing the time axis `t`; every trace thinned to `max_points`
/// (MinMaxDecimate), `marks` drawn as vertical dotted lines on each panel.
[[nodiscard]] Figure TimeFigure(const std::string& id, const std::vector<Panel>& panels,
                                const std::vector<double>& t, const std::string& t_title,
                                const std::vector<VerticalMark>& marks, std::size_t max_points);

/// What the 3-D flight path shows beside the path.
struct PathScene {
  std::vector<Marker> waypoints;
  std::vector<Marker> releases;
  std::optional<Box> building;
  std::string status;  // the run's status; a run that did not end well ends in an x
};

/// The flight path (x = E, y = N, z = h) with its desired path, start and end, and the scene;
/// `actual` has n, e and h (or d).
[[nodiscard]] Figure PathFigure(const PositionSeries& actual, const PositionSeries& desired,
                                const PathScene& scene, std::size_t max_points);

/// The figures and the time column `t` they share as the page's data elements, and the script that
/// draws them (it sets the root's data-plots-rendered to their count, or data-plot-error).
/// A time-series trace has no x of its own: its x is `t` at the rows `x_row_steps` gives
/// (plot_data.hpp RowSteps), or every row of `t` if it has no x_row_steps.
[[nodiscard]] std::string FiguresScript(const std::vector<Figure>& figures,
                                        const std::vector<double>& t);

}  // namespace arclmi::report::internal
