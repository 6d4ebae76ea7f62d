#pragma once
/// @file
/// Figures through gnuplot (an external program: the I/O edge of the project).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace arclmi::report {

/// True if a `gnuplot` executable is on PATH.
[[nodiscard]] bool GnuplotAvailable();

/// Runs `script` with gnuplot in `workdir` (relative file names in the script resolve there).
/// Throws std::runtime_error with gnuplot's own error output if it fails.
void RunGnuplot(const std::string& script, const std::filesystem::path& workdir);

/// Runs several figure scripts, each from gnuplot's defaults (`reset` between them, the previous
/// PNG closed), in GnuplotProcessCount(scripts.size()) gnuplot processes at once, shared by
/// ShareGnuplotScripts: gnuplot's start-up (~0.05-0.1 s, its libraries, fonts and cairo) costs
/// about as much as drawing a figure, so a process draws several. A stop signal (StopSignals)
/// terminates every process and throws Interrupted once all are gone. Throws as RunGnuplot,
/// with the first failing process's message in the order of the scripts.
void RunGnuplot(const std::vector<std::string>& scripts, const std::filesystem::path& workdir);
/// The same in `processes` processes (at most one per script).
void RunGnuplot(const std::vector<std::string>& scripts, const std::filesystem::path& workdir,
                std::size_t processes);

/// How many gnuplot processes draw `script_count` figures: one per hardware thread the machine's
/// 1-minute load average leaves idle (at least one), at most one per figure (0 for none). The
/// figures are the same whatever the count; only the time to draw them depends on it.
[[nodiscard]] std::size_t GnuplotProcessCount(std::size_t script_count);

/// Which scripts each of `processes` processes draws (indices, ascending in each share): the
/// largest script first, each to the least loaded process, a script's cost taken as its size
/// plus a fixed cost per figure. Deterministic; every index in exactly one share; no empty share.
/// Throws std::invalid_argument for 0 processes and a script to draw.
[[nodiscard]] std::vector<std::vector<std::size_t>> ShareGnuplotScripts(
    const std::vector<std::string>& scripts, std::size_t processes);

/// The first lines of a script for one PNG figure: pngcairo terminal, size in pixels,
/// a readable font, grid, key outside the data, and the CSV separator.
[[nodiscard]] std::string GnuplotPngPreamble(const std::string& png_file, int width_px = 1000,
                                             int height_px = 600);

}  // namespace arclmi::report
