#include "arclmi/report/gnuplot.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace arclmi::report {

namespace fs = std::filesystem;

bool GnuplotAvailable() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

void RunGnuplot(const std::string& script, const fs::path& workdir) {
  const fs::path script_file = workdir / ".figure.gp";
  const fs::path err_file = workdir / ".figure.err";
  {
    std::ofstream out(script_file);
    if (!out) throw std::runtime_error("cannot write " + script_file.string());
    out << script;
  }
  const std::string cmd = "cd '" + workdir.string() + "' && gnuplot .figure.gp 2> .figure.err";
  const int rc = std::system(cmd.c_str());
  std::stringstream err;
  err << std::ifstream(err_file).rdbuf();
  std::error_code ec;
  fs::remove(script_file, ec);
  fs::remove(err_file, ec);
  if (rc != 0) {
    throw std::runtime_error("gnuplot failed (exit " + std::to_string(WEXITSTATUS(rc)) +
                             "): " + err.str());
  }
}

void RunGnuplot(const std::vector<std::string>& scripts, const fs::path& workdir) {
  std::string all;
  for (const std::string& script : scripts) {
    if (!all.empty()) all += "\nunset output\nreset\n";
    all += script;
  }
  if (!all.empty()) RunGnuplot(all + "\nunset output\n", workdir);
}

std::string GnuplotPngPreamble(const std::string& png_file, int width_px, int height_px) {
  std::ostringstream s;
  s << "set terminal pngcairo size " << width_px << "," << height_px
    << " enhanced font 'Sans,11' linewidth 1.5\n"
    << "set output '" << png_file << "'\n"
    << "set datafile separator ','\n"
    << "set key outside right top\n"
    << "set grid\n";
  return s.str();
}

}  // namespace arclmi::report
