// arclmi report DIR: (re)writes DIR/report.html from DIR/log.csv and DIR/summary.json.
#include <filesystem>
#include <iostream>
#include <string>

#include "arclmi/report/html_report.hpp"
#include "commands.hpp"

namespace arclmi::app {

void RegisterReportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "report",
      "Write DIR/report.html (self-contained, opens offline) from a run directory's log.csv and "
      "summary.json: 3-D flight path, time series with units, summary table");
  auto dir = std::make_shared<std::string>();
  auto max_points = std::make_shared<std::size_t>(report::HtmlReportOptions{}.max_points_per_trace);
  cmd->add_option("DIR", *dir, "run directory written by `arclmi run` (must contain log.csv)")
      ->required();
  cmd->add_option(
         "--max-points", *max_points,
         "most samples drawn per trace [count]; longer traces keep each interval's min and max")
      ->default_val(*max_points)
      ->check(CLI::Range(std::size_t{4}, std::size_t{10'000'000}));
  cmd->callback([dir, max_points] {
    report::HtmlReportOptions options;
    options.max_points_per_trace = *max_points;
    try {
      const auto out = report::WriteHtmlReport(*dir, options);
      std::cout << out.string() << "\n";
      PendingExitCode() = kExitOk;
    } catch (const report::ReportIoError& e) {
      std::cerr << "arclmi report: " << e.what() << "\n";
      PendingExitCode() = kExitIoError;
    } catch (const report::ReportInputError& e) {
      std::cerr << "arclmi report: " << e.what() << "\n";
      PendingExitCode() = kExitBadInput;
    }
  });
}

}  // namespace arclmi::app
