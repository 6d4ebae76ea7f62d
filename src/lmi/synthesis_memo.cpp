// The memo of SynthesizeStateFeedback (arclmi/lmi/synthesis_memo.hpp).
#include "arclmi/lmi/synthesis_memo.hpp"

#include <cstring>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "synthesis_memo_internal.hpp"

namespace arclmi::lmi {
namespace {

struct Memo {
  std::size_t capacity = 0;
  std::deque<std::pair<std::string, SynthesisResult>> kept;  // oldest first
  std::size_t hits = 0;
  std::size_t misses = 0;
};

std::mutex& MemoMutex() {
  static std::mutex mutex;
  return mutex;
}

Memo*& ActiveMemo() {
  static Memo* memo = nullptr;
  return memo;
}

void Append(std::string* key, const void* bytes, std::size_t size) {
  key->append(static_cast<const char*>(bytes), size);
}

void AppendNumber(std::string* key, double v) { Append(key, &v, sizeof v); }

void AppendMatrix(std::string* key, const Eigen::MatrixXd& m) {
  const Eigen::Index shape[2] = {m.rows(), m.cols()};
  Append(key, shape, sizeof shape);
  Append(key, m.data(), sizeof(double) * static_cast<std::size_t>(m.size()));
}

// The problem's bits: equal keys are equal problems (no hash, so no collision).
std::string Key(const PolytopicSystem& system, const SynthesisOptions& options) {
  std::string key;
  AppendMatrix(&key, system.A0);
  AppendMatrix(&key, system.B0);
  const std::size_t l = system.uncertain.size();
  Append(&key, &l, sizeof l);
  for (const UncertainDirection& d : system.uncertain) {
    AppendMatrix(&key, d.dA);
    AppendMatrix(&key, d.dB);
    AppendNumber(&key, d.min);
    AppendNumber(&key, d.max);
  }
  for (const double v :
       {options.alpha, options.verify_tolerance, options.alpha_margin, options.solver_scale}) {
    AppendNumber(&key, v);
  }
  return key;
}

}  // namespace

ScopedSynthesisMemo::ScopedSynthesisMemo(std::size_t capacity) {
  if (capacity == 0) throw std::invalid_argument("ScopedSynthesisMemo: capacity must be > 0");
  std::lock_guard<std::mutex> lock(MemoMutex());
  if (ActiveMemo() != nullptr) {
    throw std::logic_error("ScopedSynthesisMemo: another memo is alive in this process");
  }
  ActiveMemo() = new Memo{capacity, {}, 0, 0};
}

ScopedSynthesisMemo::~ScopedSynthesisMemo() {
  std::lock_guard<std::mutex> lock(MemoMutex());
  delete ActiveMemo();
  ActiveMemo() = nullptr;
}

std::size_t ScopedSynthesisMemo::hits() const {
  std::lock_guard<std::mutex> lock(MemoMutex());
  return ActiveMemo()->hits;
}

std::size_t ScopedSynthesisMemo::misses() const {
  std::lock_guard<std::mutex> lock(MemoMutex());
  return ActiveMemo()->misses;
}

namespace internal {

std::optional<SynthesisResult> MemoLookup(const PolytopicSystem& system,
                                          const SynthesisOptions& options) {
  std::lock_guard<std::mutex> lock(MemoMutex());
  Memo* memo = ActiveMemo();
  if (memo == nullptr) return std::nullopt;
  const std::string key = Key(system, options);
  for (const auto& [k, result] : memo->kept) {
    if (k == key) {
      ++memo->hits;
      return result;
    }
  }
  return std::nullopt;
}

void MemoKeep(const PolytopicSystem& system, const SynthesisOptions& options,
              const SynthesisResult& result) {
  std::lock_guard<std::mutex> lock(MemoMutex());
  Memo* memo = ActiveMemo();
  if (memo == nullptr) return;
  ++memo->misses;
  if (memo->kept.size() == memo->capacity) memo->kept.pop_front();
  memo->kept.emplace_back(Key(system, options), result);
}

}  // namespace internal
}  // namespace arclmi::lmi
