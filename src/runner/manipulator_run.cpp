// The manipulator run's outputs: log.csv, summary.json, the figures of Section 2.3, report.html.
#include "arclmi/runner/manipulator_run.hpp"

#include <nlohmann/json.hpp>

#include "arclmi/report/gnuplot.hpp"
#include "arclmi/report/html_report.hpp"
#include "arclmi/report/mat_file.hpp"
#include "arclmi/report/output_directory.hpp"

namespace arclmi::scenario {

namespace {

nlohmann::json MatrixJson(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json SummaryJson(const ManipulatorResult& r) {
  const ManipulatorSummary& s = r.summary;
  const ManipulatorOptions& o = r.options;
  nlohmann::json j;
  j["scenario"] = "manipulator (thesis Section 2.3)";
  // Issue 5 statuses: ok -> completed, design_failed -> infeasible, diverged -> crashed.
  const std::string status = r.status == "ok"              ? "completed"
                             : r.status == "design_failed" ? "infeasible"
                             : r.status == "diverged"      ? "crashed"
                                                           : r.status;
  j["status"] = status;
  j["reason"] = r.reason;
  if (status == "crashed" && r.log.rows() > 0) j["time_s"] = r.log.Column("t_s").back();
  if (status == "infeasible") j["channel"] = "manipulator";
  j["K"] = std::vector<double>{r.config.K(0), r.config.K(1)};
  j["P"] = MatrixJson(r.config.P);
  j["alpha"] = r.config.alpha;
  j["epsilon"] = r.config.epsilon;
  j["kappa"] = r.config.kappa;
  j["lambda_min_P"] = r.config.lambda_min_P;
  j["beta"] = r.synthesis.beta;
  j["synthesis_status"] = lmi::ToString(r.synthesis.status);
  j["synthesis_verified"] = r.synthesis.verification.passed;
  j["dt"] = o.dt_s;
  j["dt_unit"] = "s";
  j["duration_s"] = o.duration_s;
  j["locate_disturbance_switches"] = o.locate_disturbance_switches;
  j["robust_term"] = o.robust_term;
  j["adaptation"] = o.adaptation;
  j["theta_true"] = std::vector<double>{o.theta(0), o.theta(1)};
  j["theta_min"] = std::vector<double>{o.theta_min(0), o.theta_min(1)};
  j["theta_max"] = std::vector<double>{o.theta_max(0), o.theta_max(1)};
  j["theta_hat_initial"] = std::vector<double>{o.theta_hat0(0), o.theta_hat0(1)};
  j["gamma"] = std::vector<double>{o.gamma(0), o.gamma(1)};
  j["delta_Nm"] = o.delta_Nm;
  j["max_error_norm"] = s.max_error_norm;
  j["max_error_to_bound_ratio"] = s.max_error_to_bound_ratio;
  j["max_lyapunov_to_bound_ratio"] = s.max_lyapunov_to_bound_ratio;
  j["bound_respected"] = s.max_error_to_bound_ratio <= 1.0;
  j["certified_radius"] = s.certified_radius;
  j["max_robust_gain_dt"] = s.max_robust_gain_dt;
  j["max_abs_z1_rad"] = s.max_abs_z1_rad;
  j["max_abs_z1_after_disturbance"] = s.max_abs_z1_after_disturbance_rad;
  j["after_disturbance_window_s"] = std::vector<double>{o.settle_window_start_s, o.duration_s};
  j["theta_hat_final"] = std::vector<double>{s.theta_hat_final(0), s.theta_hat_final(1)};
  j["theta_hat_min_seen"] = std::vector<double>{s.theta_hat_min_seen(0), s.theta_hat_min_seen(1)};
  j["theta_hat_max_seen"] = std::vector<double>{s.theta_hat_max_seen(0), s.theta_hat_max_seen(1)};
  j["max_abs_u"] = s.max_abs_u_Nm;
  j["max_abs_u_unit"] = "N m";
  j["steps"] = s.steps;
  j["located_switches"] = s.located_switches;
  j["all_outputs_valid"] = s.all_outputs_valid;
  return j;
}

// gnuplot column number (1-based) of a log column.
std::string Col(const report::TimeSeriesLog& log, const char* name) {
  return std::to_string(log.ColumnIndex(name) + 1);
}

std::string Figure22(const ManipulatorResult& r) {
  const auto& L = r.log;
  std::ostringstream g;
  g << report::GnuplotPngPreamble("fig_2_2_tracking_error.png", 1000, 750)
    << "set multiplot layout 2,1 title 'Figure 2.2: angle tracking error and error norm with "
       "the bound (2.40)'\n"
    << "set xlabel 't [s]'\nset ylabel 'z_1 = x_1 - x_d [rad]'\n"
    << "plot 'log.csv' skip 1 using " << Col(L, "t_s") << ":" << Col(L, "z1_rad")
    << " with lines lc rgb '#1f77b4' notitle\n"
    << "set ylabel '||z||, z = [z_1 rad, z_2 rad/s]'\nset logscale y\nset format y '10^{%L}'\n"
    << "set key inside left bottom Left reverse opaque box\n"
    << "plot 'log.csv' skip 1 using " << Col(L, "t_s") << ":" << Col(L, "norm_z")
    << " with lines lc rgb '#1f77b4' title '||z||', \\\n"
    << "     '' skip 1 using " << Col(L, "t_s") << ":" << Col(L, "bound")
    << " with lines lc rgb '#d62728' dt 2 title 'bound (2.40): sqrt(eps/(lambda_{min} alpha) "
       "(1-e^{-2 alpha t}))'\n"
    << "unset multiplot\n";
  return g.str();
}

std::string Figure23(const ManipulatorResult& r) {
  const auto& L = r.log;
  const auto& o = r.options;
  std::ostringstream g;
  g.precision(17);
  g << report::GnuplotPngPreamble("fig_2_3_parameter_errors.png", 1000, 500)
    << "set title 'Figure 2.3: parameter estimation errors (theta_{hat} - theta) / theta'\n"
    << "set key inside right top opaque box\n"
    << "set xlabel 't [s]'\nset ylabel 'error [%]'\n"
    << "plot 'log.csv' skip 1 using " << Col(L, "t_s") << ":(100*($"
    << Col(L, "theta_hat_1_per_s2") << "-" << o.theta(0) << ")/" << o.theta(0)
    << ") with lines lc rgb '#1f77b4' title 'theta_1', \\\n"
    << "     '' skip 1 using " << Col(L, "t_s") << ":(100*($"
    << Col(L, "theta_hat_2_per_rad") << "-" << o.theta(1) << ")/" << o.theta(1)
    << ") with lines lc rgb '#ff7f0e' title 'theta_2'\n";
  return g.str();
}

std::string Figure24(const ManipulatorResult& r) {
  const auto& L = r.log;
  std::ostringstream g;
  g << report::GnuplotPngPreamble("fig_2_4_control_input.png", 1000, 750)
    << "set multiplot layout 2,1 title 'Figure 2.4: control torque and disturbance'\n"
    << "set xlabel 't [s]'\nset ylabel 'control torque u [N m]'\n"
    << "plot 'log.csv' skip 1 using " << Col(L, "t_s") << ":" << Col(L, "u_Nm")
    << " with lines lc rgb '#1f77b4' notitle\n"
    << "set ylabel 'disturbance d [N m]'\nset yrange [-1.5:1.5]\n"
    << "plot 'log.csv' skip 1 using " << Col(L, "t_s") << ":" << Col(L, "d_Nm")
    << " with steps lc rgb '#2ca02c' notitle\n"
    << "unset multiplot\n";
  return g.str();
}

}  // namespace

std::vector<std::string> WriteManipulatorRun(const ManipulatorResult& result,
                                             const std::filesystem::path& out_dir,
                                             const ManipulatorWriteOptions& write_options) {
  std::vector<std::string> warnings;
  report::StagedDirectory staged(out_dir);
  result.log.WriteCsv(staged.path() / "log.csv");
  report::WriteJsonFile(staged.path() / "summary.json", SummaryJson(result));
  if (write_options.plots && result.log.rows() > 1) {
    if (report::GnuplotAvailable()) {
      report::RunGnuplot({Figure22(result), Figure23(result), Figure24(result)}, staged.path());
    } else {
      warnings.push_back("gnuplot not found on PATH: figures skipped");
    }
  }
  if (write_options.mat) report::WriteMatFile(staged.path() / "log.mat", result.log);
  if (write_options.html_report) {
    try {
      report::HtmlReportOptions o;
      o.empty_log_is_error = false;  // an infeasible design logs nothing: the report says why
      report::WriteHtmlReport(staged.path(), o);
    } catch (const report::ReportIoError&) {
      throw;  // a file of the run could not be written (a full disk): the run is not committed
    } catch (const std::exception& e) {
      warnings.push_back(std::string("report.html not written: ") + e.what());
    }
  }
  staged.Commit();
  return warnings;
}

}  // namespace arclmi::scenario
