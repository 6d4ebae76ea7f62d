// arclmi wind FILE.yaml --out DIR: the air a vehicle hovering at a fixed altitude meets
// (docs/wind.md). Writes DIR/wind.csv, DIR/summary.json and DIR/wind.png through a staged
// directory, so DIR is complete or untouched. Exit 0 ok, 2 bad flags or a refused --out, 3 bad
// wind file, 4 I/O or --out busy, 130/143 interrupted.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arclmi/config/wind_file.hpp"
#include "arclmi/env/wind_field.hpp"
#include "arclmi/report/gnuplot.hpp"
#include "arclmi/report/interrupt.hpp"
#include "arclmi/report/output_directory.hpp"
#include "arclmi/report/time_series_log.hpp"
#include "cli_numbers.hpp"
#include "commands.hpp"
#include "run_support.hpp"

namespace arclmi::app {
namespace {

// Most samples (README "Limits"): wind.csv is written row by row (memory stays flat), about
// 300 bytes a row with the rates, so at most ~3 GB of disk and a few minutes.
constexpr std::uint64_t kMaxSamples = 10'000'000;

struct WindArgs {
  std::string file;
  std::string out;
  double duration_s = 60.0;
  double dt_s = 0.01;
  double altitude_m = 10.0;
  bool no_plots = false;
};

struct Moments {
  double sum = 0.0, sum_sq = 0.0;
  std::size_t n = 0;
  void Add(double x) {
    sum += x;
    sum_sq += x * x;
    ++n;
  }
  [[nodiscard]] double Mean() const { return n ? sum / n : 0.0; }
  [[nodiscard]] double Std() const {
    if (n < 2) return 0.0;
    const double m = Mean();
    return std::sqrt(std::max(0.0, (sum_sq - n * m * m) / (n - 1)));
  }
};

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v(0), v(1), v(2)}; }

nlohmann::json ScalesJson(const env::DrydenScales& s, double airspeed_mps) {
  const double lv = env::TransverseLength8785(s.spec, s.l_v_m);
  const double lw = env::TransverseLength8785(s.spec, s.l_w_m);
  return {{"spec", std::string(env::ToString(s.spec))},
          {"l_u_m", s.l_u_m},
          {"l_v_m", s.l_v_m},
          {"l_w_m", s.l_w_m},
          {"sigma_u_mps", s.sigma_u_mps},
          {"sigma_v_mps", s.sigma_v_mps},
          {"sigma_w_mps", s.sigma_w_mps},
          {"tau_u_s", s.l_u_m / airspeed_mps},
          {"tau_v_s", lv / airspeed_mps},
          {"tau_w_s", lw / airspeed_mps}};
}

std::string PlotScript(bool has_rates) {
  std::ostringstream s;
  s << report::GnuplotPngPreamble("wind.png", 1100, 800)
    << "set multiplot layout 3,1 title 'Air velocity met by a vehicle hovering (NED)'\n"
    << "set key autotitle columnhead\n"
    << "set ylabel 'north [m/s]'\nplot 'wind.csv' using 1:2 with lines lw 1 lc rgb '#1f77b4' "
       "title 'wind N'\n"
    << "set ylabel 'east [m/s]'\nplot 'wind.csv' using 1:3 with lines lw 1 lc rgb '#2ca02c' "
       "title 'wind E'\n"
    << "set xlabel 'time [s]'\nset ylabel 'down [m/s]'\nplot 'wind.csv' using 1:4 with lines lw 1 "
       "lc rgb '#d62728' title 'wind D'\n"
    << "unset multiplot\n";
  (void)has_rates;
  return s.str();
}

int RunWind(const WindArgs& a) {
  // Flags: CLI11 has checked signs; the rest is checked here (exit 2).
  if (a.dt_s > a.duration_s) {
    std::cerr << "arclmi wind: --dt-s " << a.dt_s << " is longer than --duration-s " << a.duration_s
              << "; allowed: 0 < dt <= duration [s]\n";
    return kExitUsage;
  }
  const double samples_d = std::floor(a.duration_s / a.dt_s + 1e-9) + 1.0;
  if (!(samples_d <= static_cast<double>(kMaxSamples))) {
    std::ostringstream msg;
    msg << std::setprecision(17) << samples_d;
    std::cerr << "arclmi wind: --duration-s " << a.duration_s << " / --dt-s " << a.dt_s << " gives "
              << msg.str() << " samples; the limit is " << kMaxSamples
              << " (README \"Limits\"); use a larger --dt-s or a shorter --duration-s\n";
    return kExitUsage;
  }
  const std::filesystem::path path(a.file);
  const std::vector<std::filesystem::path> inputs = {path};
  if (!CheckOutOrReport("arclmi wind", a.out, inputs)) return PendingExitCode();
  env::WindFieldOptions options;
  try {
    options = config::LoadWindFile(path);  // one open: a FIFO works
  } catch (const config::FileReadError& e) {
    std::cerr << "arclmi wind: " << e.what() << "\n";
    return e.too_large() ? kExitBadInput : kExitIoError;
  } catch (const config::ConfigError& e) {
    std::cerr << "arclmi wind: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::optional<env::WindField> field;
  try {
    field.emplace(options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "arclmi wind: " << a.file << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  const bool rates = options.turbulence && options.turbulence->rates;
  std::vector<std::string> cols = {"t_s",        "wind_n_mps", "wind_e_mps",  "wind_d_mps",
                                   "turb_n_mps", "turb_e_mps", "turb_d_mps",  "gust_n_mps",
                                   "gust_e_mps", "gust_d_mps", "airspeed_mps"};
  if (rates) {
    for (const char* c : {"turb_p_rps", "turb_q_rps", "turb_r_rps"}) cols.emplace_back(c);
  }
  const auto n = static_cast<std::size_t>(samples_d);
  report::StopSignals signals;
  std::optional<report::StagedDirectory> dir;  // claimed before the work, committed at the end
  std::optional<report::CsvWriter> csv;
  try {
    dir.emplace(a.out, inputs);
    csv.emplace(dir->path() / "wind.csv", cols);
  } catch (const report::OutputRefused& e) {
    std::cerr << "arclmi wind: " << e.what() << "\n";
    return kExitUsage;
  } catch (const report::OutputBusy& e) {
    std::cerr << "arclmi wind: " << e.what() << "\n";
    return kExitIoError;
  } catch (const std::exception& e) {
    std::cerr << "arclmi wind: cannot write " << a.out << ": " << e.what() << "\n";
    return kExitIoError;
  }
  // An interruption or a failed write ends here: nothing committed, the staging directory named.
  auto fail = [&](const std::exception& e) {
    csv.reset();
    if (const int sig = report::StopSignal(); sig != 0) {
      dir->Abort(std::string("interrupted by ") + report::SignalName(sig));
      std::cerr << "arclmi wind: interrupted by " << report::SignalName(sig)
                << "; nothing committed to " << a.out << "; partial results (not results) in "
                << dir->path().string() << "\n";
      return 128 + sig;
    }
    std::cerr << "arclmi wind: cannot write " << a.out << ": " << e.what()
              << "; partial files (not results) in " << dir->path().string() << "\n";
    return static_cast<int>(kExitIoError);
  };
  const bool tty = isatty(STDERR_FILENO) != 0;
  auto last_shown = std::chrono::steady_clock::now();
  // Hovering in place over flat ground: p_N = [0 0 -H], v_N = 0.
  const Eigen::Vector3d p_N(0.0, 0.0, -a.altitude_m);
  const Eigen::Vector3d v_N = Eigen::Vector3d::Zero();
  Moments wind[3], turb[3];
  Moments airspeed;
  std::vector<double> row(cols.size());
  try {
    for (std::size_t k = 0; k < n; ++k) {
      if (k % 4096 == 0) {
        report::ThrowIfInterrupted("sampling the air");
        if (tty && std::chrono::steady_clock::now() - last_shown > std::chrono::milliseconds(100)) {
          last_shown = std::chrono::steady_clock::now();
          std::fprintf(stderr, "\rarclmi wind: %3.0f %%\033[K", 100.0 * k / n);
        }
      }
      const double t = static_cast<double>(k) * a.dt_s;
      const env::WindSample s = field->Step(t, p_N, v_N, a.dt_s);
      row[0] = t;
      for (int i = 0; i < 3; ++i) {
        row[1 + i] = s.v_wind_N(i);
        row[4 + i] = s.v_turbulence_N(i);
        row[7 + i] = s.v_gust_N(i);
        wind[i].Add(s.v_wind_N(i));
        turb[i].Add(s.v_turbulence_N(i));
      }
      row[10] = s.airspeed_mps;
      airspeed.Add(s.airspeed_mps);
      if (rates) {
        for (int i = 0; i < 3; ++i) row[11 + i] = s.w_turbulence_N(i);
      }
      csv->Append(row);
    }
    csv->Close();
  } catch (const std::exception& e) {
    if (tty) std::fprintf(stderr, "\r\033[K");
    return fail(e);
  }
  if (tty) std::fprintf(stderr, "\r\033[K");

  nlohmann::json summary;
  summary["file"] = a.file;
  summary["duration_s"] = a.duration_s;
  summary["dt_s"] = a.dt_s;
  summary["altitude_m"] = a.altitude_m;
  summary["samples"] = n;
  summary["constant_wind_ned_mps"] = Vec(env::ConstantWindN(options.constant));
  summary["wind_mean_ned_mps"] = {wind[0].Mean(), wind[1].Mean(), wind[2].Mean()};
  summary["wind_std_ned_mps"] = {wind[0].Std(), wind[1].Std(), wind[2].Std()};
  summary["turbulence_std_ned_mps"] = {turb[0].Std(), turb[1].Std(), turb[2].Std()};
  summary["airspeed_mean_mps"] = airspeed.Mean();
  summary["time_gusts"] = options.time_gusts.size();
  summary["distance_gusts"] = options.distance_gusts.size();
  if (options.turbulence && field->turbulence()) {
    const env::DrydenTurbulence& t = *field->turbulence();
    const env::DrydenOptions& o = t.options();
    const double v = std::max(airspeed.Mean(), 1e-9);
    const env::DrydenOutput out = t.Output(a.altitude_m);
    nlohmann::json j;
    j["mode"] = o.mode == env::DrydenMode::kExact ? "exact" : "zoh";
    j["seed"] = o.seed;
    j["w20_mps"] = o.w20_mps;
    j["axes_from_deg"] = o.from_deg;
    j["high_altitude_weight"] = out.high_weight;
    j["low_altitude_bank"] = ScalesJson(t.LowScales(a.altitude_m), v);
    j["high_altitude_bank"] = ScalesJson(t.HighScales(a.altitude_m), v);
    if (o.mode == env::DrydenMode::kZoh) j["noise_sample_time_s"] = o.noise_sample_time_s;
    if (o.rates) {
      j["wingspan_m"] = o.wingspan_m;
      const auto& s =
          out.high_weight >= 1.0 ? t.HighScales(a.altitude_m) : t.LowScales(a.altitude_m);
      j["sigma_p_rps"] = env::SigmaP(s, o.wingspan_m);
    }
    // Theory for the N axes, outside the 1000-2000 ft blend: R(psi) [u v w].
    if (out.high_weight == 0.0 || out.high_weight == 1.0) {
      const env::DrydenScales s =
          out.high_weight == 0.0 ? t.LowScales(a.altitude_m) : t.HighScales(a.altitude_m);
      const double psi = o.from_deg * std::numbers::pi / 180.0;
      const double c2 = std::cos(psi) * std::cos(psi), s2 = std::sin(psi) * std::sin(psi);
      const double su2 = s.sigma_u_mps * s.sigma_u_mps, sv2 = s.sigma_v_mps * s.sigma_v_mps;
      j["theory_std_ned_mps"] = {std::sqrt(c2 * su2 + s2 * sv2), std::sqrt(s2 * su2 + c2 * sv2),
                                 s.sigma_w_mps};
      j["note"] = "sample std approaches theory only for duration >> tau and a stationary start";
    }
    summary["turbulence"] = j;
  }

  try {
    report::WriteJsonFile(dir->path() / "summary.json", summary);
    if (!a.no_plots) {
      if (report::GnuplotAvailable()) {
        report::RunGnuplot(PlotScript(rates), dir->path());
      } else {
        std::cerr << "arclmi wind: warning: gnuplot not found, no wind.png written\n";
      }
    }
    dir->Commit();
  } catch (const report::OutputRefused& e) {
    std::cerr << "arclmi wind: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    return fail(e);
  }
  std::cout << "arclmi wind: " << n << " samples written to " << a.out << "\n";
  return kExitOk;
}

}  // namespace

void RegisterWindCommand(CLI::App& app) {
  auto args = std::make_shared<WindArgs>();
  auto* cmd = app.add_subcommand(
      "wind",
      "Sample the air (constant wind + Dryden turbulence + gusts) a vehicle hovering at a fixed "
      "altitude meets; writes DIR/wind.csv (t_s, wind_n_mps, wind_e_mps, wind_d_mps = air velocity "
      "in NED, and its parts), DIR/summary.json (means, standard deviations, the L and sigma used) "
      "and DIR/wind.png");
  cmd->add_option(
         "file", args->file,
         "YAML file: a scenario with a top-level 'wind:' key, or a file that is just the "
         "wind section (keys constant, turbulence, gusts, airspeed_floor_mps; docs/wind.md)")
      ->required();
  cmd->add_option("--out", args->out,
                  "output directory [path]: new, empty, or earlier results of arclmi (replaced as "
                  "a whole when complete); anything else is refused (README \"Output "
                  "directories\")")
      ->required();
  cmd->add_option("--duration-s", args->duration_s, "sampled duration [s], > 0")
      ->check(PositiveNumber("s"))
      ->capture_default_str();
  cmd->add_option("--dt-s", args->dt_s,
                  "sample step [s], > 0; the air is held over each step; at most 1e7 samples")
      ->check(PositiveNumber("s"))
      ->capture_default_str();
  cmd->add_option("--altitude-m", args->altitude_m, "height above flat ground [m]")
      ->check(NumberIn(0.0, 30000.0, "m"))
      ->capture_default_str();
  cmd->add_flag("--no-plots", args->no_plots, "do not run gnuplot (no wind.png)");
  cmd->callback([args] {
    try {
      PendingExitCode() = RunWind(*args);
    } catch (const std::exception& e) {
      std::cerr << "arclmi wind: internal error: " << e.what() << "\n";
      PendingExitCode() = kExitInternal;
    }
  });
}

}  // namespace arclmi::app
