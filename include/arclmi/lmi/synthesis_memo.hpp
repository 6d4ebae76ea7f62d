#pragma once
/// @file
/// A process-wide memo of SynthesizeStateFeedback, for callers that design the same controller
/// many times (a campaign's worker designs it for each of its runs: about 6 % of a package
/// delivery's CPU time, docs/campaigns.md "Throughput").
///
/// While a ScopedSynthesisMemo lives, SynthesizeStateFeedback keeps the result of each problem
/// it solves and returns that result, unchanged, for a later problem equal to it bit for bit:
/// the same A0, B0, uncertain directions and bounds, and the same alpha, verify_tolerance,
/// alpha_margin and solver_scale (the progress callback is not part of the problem; a kept
/// result calls it never). The synthesis is a deterministic function of those inputs, so a
/// kept result is the one a new solve would give, and results do not depend on which runs a
/// process flew before. A kept result carries the solve_time_s and csdp_solves of the solve
/// that produced it. Without a memo every call solves.

#include <cstddef>

namespace arclmi::lmi {

class ScopedSynthesisMemo {
 public:
  /// Keeps at most `capacity` results (> 0), dropping the oldest. Throws std::logic_error if
  /// another memo is alive in this process, std::invalid_argument for capacity 0.
  explicit ScopedSynthesisMemo(std::size_t capacity = 64);
  ~ScopedSynthesisMemo();
  ScopedSynthesisMemo(const ScopedSynthesisMemo&) = delete;
  ScopedSynthesisMemo& operator=(const ScopedSynthesisMemo&) = delete;

  /// Calls answered from the memo, and calls that solved (and were then kept).
  [[nodiscard]] std::size_t hits() const;
  [[nodiscard]] std::size_t misses() const;
};

}  // namespace arclmi::lmi
