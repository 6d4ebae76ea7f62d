#pragma once
/// @file
/// Figures through gnuplot (an external program: the I/O edge of the project).

#include <filesystem>
#include <string>
#include <vector>

namespace arclmi::report {

/// True if a `gnuplot` executable is on PATH.
[[nodiscard]] bool GnuplotAvailable();

/// Runs `script` with gnuplot in `workdir` (relative file names in the script resolve there).
/// Throws std::runtime_error with gnuplot's own error output if it fails.
void RunGnuplot(const std::string& script, const std::filesystem::path& workdir);

/// Runs several figure scripts in ONE gnuplot process, each from gnuplot's defaults (`reset`
/// between them, the previous PNG closed): gnuplot's start-up (~0.3 s, fonts and cairo) costs
/// more than drawing a figure, so a directory's figures are drawn together. Throws as RunGnuplot.
void RunGnuplot(const std::vector<std::string>& scripts, const std::filesystem::path& workdir);

/// The first lines of a script for one PNG figure: pngcairo terminal, size in pixels,
/// a readable font, grid, key outside the data, and the CSV separator.
[[nodiscard]] std::string GnuplotPngPreamble(const std::string& png_file, int width_px = 1000,
                                             int height_px = 600);

}  // namespace arclmi::report
