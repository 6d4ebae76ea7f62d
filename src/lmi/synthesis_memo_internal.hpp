#pragma once
// What SynthesizeStateFeedback asks of the memo (arclmi/lmi/synthesis_memo.hpp).
#include <optional>

#include "arclmi/lmi/synthesis.hpp"

namespace arclmi::lmi::internal {

/// The kept result of an equal problem, if a memo is alive and holds one.
[[nodiscard]] std::optional<SynthesisResult> MemoLookup(const PolytopicSystem& system,
                                                        const SynthesisOptions& options);
/// Keeps `result` for the problem if a memo is alive.
void MemoKeep(const PolytopicSystem& system, const SynthesisOptions& options,
              const SynthesisResult& result);

}  // namespace arclmi::lmi::internal
