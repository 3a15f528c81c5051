#pragma once
// Linear GP programs for bid-based GP (paper §2.1.1, docs/design.md §4).
//
// A program is a flat array of instructions over `registers` registers (zeroed before each execution):
//   R[x] ← R[x] op S   op ∈ {+, −, ×, ÷}
//   R[x] ← op(S)       op ∈ {cos, ln, exp}
//   if (R[x] < S) R[x] ← −R[x]
// where the source S is a register R[y] or, by the mode bit, observation y. Protected semantics: ln uses |S|; any
// non-finite result is replaced by 0. cos, ln and exp are neuroevo/vmath.hpp's (within 2 ulp of glibc; cos of
// |S| > 1e6 is NaN, hence 0), so that the lockstep interpreter and execute() agree bit for bit. The bid is
// sigmoid(R[0]); winners are compared on R[0] directly (the same order, without the sigmoid's float ties).
//
// Intron removal: only instructions that can affect R[0] are executed (`effective()`); the results are identical.
#include <cstdint>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "neuroevo/random.hpp"
#include "neuroevo/task.hpp"

namespace neuroevo::lgp {

enum class Op : std::uint8_t { Add, Sub, Mul, Div, Cos, Log, Exp, CondNegate };
inline constexpr int kNumOps = 8;
inline constexpr int kMaxRegisters = 64;

struct Instruction {
  Op op = Op::Add;
  std::uint8_t dst = 0;     // register x
  std::uint8_t src = 0;     // register y, or observation y when from_input
  bool from_input = false;  // the mode bit
  friend bool operator==(const Instruction&, const Instruction&) = default;
};

// What a random instruction may address.
struct Shape {  // an algorithm's settings give registers and max_length (SBB: Table 2); the task gives inputs
  int registers;
  int inputs;
  int max_length;
};

class Program {
 public:
  Program() = default;
  Program(std::vector<Instruction> code, int registers);

  // A random program of uniform length in [1, max_length].
  static Program random(const Shape& shape, Rng& rng);
  static Instruction random_instruction(const Shape& shape, Rng& rng);

  const std::vector<Instruction>& code() const { return code_; }
  // The instructions that can affect R[0], in execution order.
  const std::vector<Instruction>& effective() const { return effective_; }
  // The registers whose initial zero the effective instructions can see (read before written, and R[0] if never
  // written): the lockstep interpreter zeroes only these.
  const std::vector<std::uint8_t>& zeroed() const { return zeroed_; }
  int registers() const { return registers_; }

  // docs/design.md §4 program mutation: delete (p_delete), insert (p_add), change one field of one instruction
  // (p_mutate), swap two (p_swap), each tried in turn, repeated until the program changed. Length stays in [1,
  // max_length].
  struct MutationRates {  // an algorithm's settings give the values (SBB: Table 2)
    double p_delete, p_add, p_mutate, p_swap;
  };
  void mutate(const Shape& shape, const MutationRates& rates, Rng& rng);

  nlohmann::json to_json() const;
  static Program from_json(const nlohmann::json& j, int registers);

  friend bool operator==(const Program& a, const Program& b) { return a.code_ == b.code_; }

 private:
  void analyse();  // recomputes effective_
  std::vector<Instruction> code_;
  std::vector<Instruction> effective_;
  std::vector<std::uint8_t> zeroed_;
  int registers_ = 8;
};

// Executes a program on one observation and returns R[0]; `skip_introns = false` runs every instruction (the
// reference the intron removal is tested against).
double execute(const Program& p, std::span<const double> input, bool skip_introns = true);

// Lockstep batch execution (docs/design.md §8): the observations of the lanes are gathered once into padded columns,
// then each effective instruction runs across all lanes, simd::kWidth at a time, before the next. Lane i's result
// equals execute() on its observation bit for bit.
struct Scratch {
  std::size_t lanes = 0, padded = 0, input_count = 0;
  std::vector<double> inputs;     // input_count × padded, column-major
  std::vector<double> registers;  // registers × padded, register-major
};

// Copies the observation rows `lanes` of `obs` into scratch (once for all the programs of a host).
void gather(const Observations& obs, std::span<const int> lanes, Scratch& scratch);
// R[0] of `p` for every gathered lane: out[i] belongs to the i-th gathered lane.
void execute_gathered(const Program& p, Scratch& scratch, std::span<double> out);
// gather + execute_gathered.
void execute_batch(const Program& p, const Observations& obs, std::span<const int> lanes, std::span<double> out,
                   Scratch& scratch);

}  // namespace neuroevo::lgp
