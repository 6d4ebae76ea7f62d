// arclmi report DIR: (re)writes DIR/report.html from DIR/log.csv and DIR/summary.json.
// Exit 0 written, 3 a malformed or empty log.csv, a summary.json that is not an object, a log
// beyond the limits (README "Limits"), 4 unreadable or unwritable, 130/143 interrupted.
#include <filesystem>
#include <iostream>
#include <string>

#include "arclmi/report/html_report.hpp"
#include "arclmi/report/interrupt.hpp"
#include "cli_numbers.hpp"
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
      ->check(IntegerIn(4, 10'000'000, "count"));
  cmd->callback([dir, max_points] {
    report::HtmlReportOptions options;
    options.max_points_per_trace = *max_points;
    report::StopSignals signals;  // a stop leaves report.html as it was
    try {
      const auto out = report::WriteHtmlReport(*dir, options);
      std::cout << out.string() << "\n";
      PendingExitCode() = kExitOk;
    } catch (const report::Interrupted& e) {
      std::cerr << "arclmi report: " << e.what() << "; " << *dir << "/report.html unchanged\n";
      PendingExitCode() = 128 + e.signal();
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
