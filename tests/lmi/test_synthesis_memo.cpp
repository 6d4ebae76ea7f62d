// The memo of SynthesizeStateFeedback: a repeated problem is answered with the result a new
// solve gives, bit for bit; any changed bit of the problem is solved anew; the oldest result
// goes first; one memo per process.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "arclmi/lmi/synthesis.hpp"
#include "arclmi/lmi/synthesis_memo.hpp"

namespace arclmi::lmi {
namespace {

// A double integrator with an uncertain input gain in [0.5, 2]: the shape of one ARC channel.
PolytopicSystem Channel(double gain_max) {
  PolytopicSystem s;
  s.A0 = Eigen::MatrixXd::Zero(2, 2);
  s.A0(0, 1) = 1.0;
  s.B0 = Eigen::MatrixXd::Zero(2, 1);
  UncertainDirection g;
  g.dA = Eigen::MatrixXd::Zero(2, 2);
  g.dB = Eigen::MatrixXd::Zero(2, 1);
  g.dB(1, 0) = 1.0;
  g.min = 0.5;
  g.max = gain_max;
  s.uncertain.push_back(g);
  return s;
}

SynthesisOptions Alpha(double alpha) {
  SynthesisOptions o;
  o.alpha = alpha;
  return o;
}

void ExpectSameBits(const SynthesisResult& a, const SynthesisResult& b) {
  ASSERT_EQ(a.status, b.status);
  EXPECT_EQ(a.K, b.K);
  EXPECT_EQ(a.S, b.S);
  EXPECT_EQ(a.L, b.L);
  EXPECT_EQ(a.P, b.P);
  EXPECT_EQ(a.beta, b.beta);
  EXPECT_EQ(a.lambda_min_P, b.lambda_min_P);
  EXPECT_EQ(a.verification.certified_decay_rate, b.verification.certified_decay_rate);
}

TEST(SynthesisMemo, ARepeatedProblemIsAnsweredWithTheResultOfANewSolve) {
  const SynthesisResult fresh = SynthesizeStateFeedback(Channel(2.0), Alpha(3.0));
  ASSERT_TRUE(fresh.ok()) << fresh.reason;
  ScopedSynthesisMemo memo;
  const SynthesisResult first = SynthesizeStateFeedback(Channel(2.0), Alpha(3.0));
  int progress_calls = 0;
  SynthesisOptions counted = Alpha(3.0);
  counted.progress = [&](int, double) { ++progress_calls; };
  const SynthesisResult kept = SynthesizeStateFeedback(Channel(2.0), counted);
  EXPECT_EQ(memo.misses(), 1U);
  EXPECT_EQ(memo.hits(), 1U);
  EXPECT_EQ(progress_calls, 0) << "a kept result solves nothing";
  ExpectSameBits(fresh, first);
  ExpectSameBits(fresh, kept);
}

TEST(SynthesisMemo, AnyChangedBitOfTheProblemIsSolvedAnew) {
  ScopedSynthesisMemo memo;
  const SynthesisResult base = SynthesizeStateFeedback(Channel(2.0), Alpha(3.0));
  const SynthesisResult bound = SynthesizeStateFeedback(Channel(2.5), Alpha(3.0));
  const SynthesisResult alpha =
      SynthesizeStateFeedback(Channel(2.0), Alpha(std::nextafter(3.0, 4.0)));
  SynthesisOptions margin = Alpha(3.0);
  margin.alpha_margin = 0.01;
  const SynthesisResult margined = SynthesizeStateFeedback(Channel(2.0), margin);
  PolytopicSystem entry = Channel(2.0);
  entry.A0(1, 1) = -1e-3;
  const SynthesisResult a0 = SynthesizeStateFeedback(entry, Alpha(3.0));
  EXPECT_EQ(memo.hits(), 0U);
  EXPECT_EQ(memo.misses(), 5U);
  // The designs differ, so a wrong hit would have shown as an equal K.
  EXPECT_NE(base.K, bound.K);
  EXPECT_NE(base.K, margined.K);
  EXPECT_NE(base.K, a0.K);
  ASSERT_TRUE(alpha.ok()) << alpha.reason;
}

TEST(SynthesisMemo, KeepsAtMostItsCapacityDroppingTheOldest) {
  ScopedSynthesisMemo memo(2);
  (void)SynthesizeStateFeedback(Channel(2.0), Alpha(1.0));  // miss
  (void)SynthesizeStateFeedback(Channel(2.0), Alpha(2.0));  // miss
  (void)SynthesizeStateFeedback(Channel(2.0), Alpha(3.0));  // miss: alpha 1 dropped
  (void)SynthesizeStateFeedback(Channel(2.0), Alpha(3.0));  // hit
  (void)SynthesizeStateFeedback(Channel(2.0), Alpha(2.0));  // hit
  (void)SynthesizeStateFeedback(Channel(2.0), Alpha(1.0));  // miss
  EXPECT_EQ(memo.hits(), 2U);
  EXPECT_EQ(memo.misses(), 4U);
}

TEST(SynthesisMemo, OneMemoPerProcessAndNoneOutsideItsScope) {
  {
    ScopedSynthesisMemo memo;
    EXPECT_THROW(ScopedSynthesisMemo second, std::logic_error);
    (void)SynthesizeStateFeedback(Channel(2.0), Alpha(3.0));
    EXPECT_EQ(memo.misses(), 1U);
  }
  ScopedSynthesisMemo later;  // a new memo starts empty: what the first kept is gone
  (void)SynthesizeStateFeedback(Channel(2.0), Alpha(3.0));
  EXPECT_EQ(later.hits(), 0U);
  EXPECT_EQ(later.misses(), 1U);
  EXPECT_THROW(ScopedSynthesisMemo zero(0), std::invalid_argument);
}

}  // namespace
}  // namespace arclmi::lmi
