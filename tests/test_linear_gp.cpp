// Linear GP programs (docs/design.md §4): instruction semantics, protected operators, intron removal, batch execution,
// mutation and save/load.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "linear_gp/program.hpp"

using namespace neuroevo;
using namespace neuroevo::lgp;

namespace {

Instruction reg(Op op, int dst, int src) {
  return {op, static_cast<std::uint8_t>(dst), static_cast<std::uint8_t>(src), false};
}
Instruction in(Op op, int dst, int src) {
  return {op, static_cast<std::uint8_t>(dst), static_cast<std::uint8_t>(src), true};
}

}  // namespace

TEST(LinearGp, InstructionSemanticsByHand) {
  const std::vector<double> x{2.0, -3.0, 0.5, 4.0};
  // R0 = 0 + x0 = 2; R1 = cos(x2) ; R0 = R0 * x1 = -6; R0 = R0 - R1; if (R0 < x3) R0 = -R0
  const Program p(
      {in(Op::Add, 0, 0), in(Op::Cos, 1, 2), in(Op::Mul, 0, 1), reg(Op::Sub, 0, 1), in(Op::CondNegate, 0, 3)}, 8);
  EXPECT_DOUBLE_EQ(execute(p, x), -(2.0 * -3.0 - std::cos(0.5)));
  // exp and ln(|·|): R2 = exp(x0) = e², R0 = ln|R2| = 2 (then R0 = R0 / x3 = 0.5)
  const Program q({in(Op::Exp, 2, 0), reg(Op::Log, 0, 2), in(Op::Div, 0, 3)}, 8);
  EXPECT_DOUBLE_EQ(execute(q, x), std::log(std::exp(2.0)) / 4.0);
  // ln uses |y|: ln|−3|
  EXPECT_DOUBLE_EQ(execute(Program({in(Op::Log, 0, 1)}, 8), x), std::log(3.0));
  // a condition that does not hold leaves the register
  EXPECT_DOUBLE_EQ(execute(Program({in(Op::Add, 0, 3), in(Op::CondNegate, 0, 0)}, 8), x), 4.0);
}

TEST(LinearGp, ProtectedSemanticsReplaceNonFiniteByZero) {
  const std::vector<double> x{0.0, 1000.0, 1.0, 1.0};
  EXPECT_EQ(execute(Program({in(Op::Add, 0, 2), in(Op::Div, 0, 0)}, 8), x), 0.0);  // 1 / 0
  EXPECT_EQ(execute(Program({in(Op::Log, 0, 0)}, 8), x), 0.0);                     // ln 0
  EXPECT_EQ(execute(Program({in(Op::Exp, 0, 1)}, 8), x), 0.0);                     // e^1000
  // registers start at 0: 0 / 0 is NaN → 0
  EXPECT_EQ(execute(Program({reg(Op::Div, 0, 1)}, 8), x), 0.0);
}

TEST(LinearGp, IntronRemovalGivesIdenticalBidsOnManyRandomPrograms) {
  Rng rng(2024);
  const Shape shape{8, 4, 48};
  std::size_t total = 0, effective = 0;
  for (int i = 0; i < 5000; ++i) {
    const Program p = Program::random(shape, rng);
    total += p.code().size();
    effective += p.effective().size();
    for (int t = 0; t < 4; ++t) {
      const std::vector<double> x{rng.uniform(0, 6.3), rng.uniform(-3.2, 3.2), rng.normal(0, 3), rng.normal(0, 5)};
      const double with = execute(p, x, true), without = execute(p, x, false);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(with), std::bit_cast<std::uint64_t>(without)) << "program " << i;
    }
  }
  // Intron removal is worth doing: most instructions do not reach R[0].
  EXPECT_LT(static_cast<double>(effective), 0.6 * static_cast<double>(total));
}

TEST(LinearGp, EffectiveInstructionsByHand) {
  // R3 = x0 (dead: R3 never reaches R0); R1 = x1; R0 = cos(R1); R2 = R2 + x2 (dead)
  const Program p({in(Op::Add, 3, 0), in(Op::Add, 1, 1), reg(Op::Cos, 0, 1), in(Op::Add, 2, 2)}, 8);
  ASSERT_EQ(p.effective().size(), 2u);
  EXPECT_EQ(p.effective()[0], in(Op::Add, 1, 1));
  EXPECT_EQ(p.effective()[1], reg(Op::Cos, 0, 1));
  // R0 = x0 is overwritten by R0 = exp(x1): the first write is an intron
  const Program q({in(Op::Add, 0, 0), in(Op::Exp, 0, 1)}, 8);
  ASSERT_EQ(q.effective().size(), 1u);
  EXPECT_EQ(q.effective()[0].op, Op::Exp);
}

TEST(LinearGp, BatchExecutionEqualsScalar) {
  Rng rng(7);
  const Shape shape{8, 4, 48};
  Observations obs(13, 4);
  for (int i = 0; i < obs.rows(); ++i)
    for (int j = 0; j < 4; ++j) obs(i, j) = rng.normal(0, 3);
  const std::vector<int> lanes{0, 2, 3, 5, 8, 12};
  Scratch scratch;
  std::vector<double> out(lanes.size());
  for (int i = 0; i < 500; ++i) {
    const Program p = Program::random(shape, rng);
    execute_batch(p, obs, lanes, out, scratch);
    for (std::size_t k = 0; k < lanes.size(); ++k) {
      const std::vector<double> x{obs(lanes[k], 0), obs(lanes[k], 1), obs(lanes[k], 2), obs(lanes[k], 3)};
      ASSERT_EQ(std::bit_cast<std::uint64_t>(out[k]), std::bit_cast<std::uint64_t>(execute(p, x)));
    }
  }
}

TEST(LinearGp, MutationAlwaysChangesTheProgramAndKeepsItsLength) {
  Rng rng(3);
  const Shape shape{8, 4, 12};
  Program p = Program::random(shape, rng);
  for (int i = 0; i < 2000; ++i) {
    const Program before = p;
    p.mutate(shape, {}, rng);
    ASSERT_FALSE(p == before);
    ASSERT_GE(p.code().size(), 1u);
    ASSERT_LE(p.code().size(), 12u);
    for (const auto& ins : p.code()) {
      ASSERT_LT(ins.dst, 8);
      ASSERT_LT(ins.src, ins.from_input ? 4 : 8);
    }
  }
  // Only swaps enabled still changes a program of distinct instructions.
  Program s({in(Op::Add, 0, 0), in(Op::Sub, 1, 1)}, 8);
  s.mutate(shape, {0.0, 0.0, 0.0, 1.0}, rng);
  EXPECT_EQ(s.code()[0], in(Op::Sub, 1, 1));
}

TEST(LinearGp, SaveAndLoad) {
  Rng rng(5);
  const Program p = Program::random({8, 4, 48}, rng);
  const Program q = Program::from_json(nlohmann::json::parse(p.to_json().dump()), 8);
  EXPECT_TRUE(p == q);
  EXPECT_EQ(p.effective(), q.effective());
  EXPECT_THROW(Program::from_json(nlohmann::json::parse("[[9,0,0,0]]"), 8), std::exception);
  EXPECT_THROW(Program::from_json(nlohmann::json::parse("[[0,8,0,0]]"), 8), std::exception);
  EXPECT_THROW(Program::from_json(nlohmann::json::parse("[]"), 8), std::exception);
}

TEST(LinearGp, MutationEndsEvenWhenTheRatesCannotChangeTheProgram) {
  // Only swaps, on two identical instructions: no swap changes anything, so the bounded loop flips a mode bit.
  Rng rng(1);
  const Shape shape{8, 4, 2};
  Program p({in(Op::Add, 0, 1), in(Op::Add, 0, 1)}, 8);
  const Program before = p;
  p.mutate(shape, {0.0, 0.0, 0.0, 1.0}, rng);
  EXPECT_FALSE(p == before);
  // A one-instruction program with only deletion enabled (deletion needs two instructions).
  Program q({in(Op::Cos, 0, 2)}, 8);
  q.mutate({8, 4, 1}, {1.0, 0.0, 0.0, 0.0}, rng);
  EXPECT_EQ(q.code().size(), 1u);
  EXPECT_FALSE(q.code()[0].from_input);
}
