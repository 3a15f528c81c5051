#include "linear_gp/program.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "neuroevo/errors.hpp"
#include "neuroevo/json_int.hpp"
#include "neuroevo/vmath.hpp"

namespace neuroevo::lgp {
namespace {

bool reads_destination(Op op) {
  return op != Op::Cos && op != Op::Log && op != Op::Exp;
}

// One instruction on one lane (V = double) or on simd::kWidth lanes (V = simd::Batch): the same operations, so the
// scalar reference and the lockstep interpreter agree bit for bit.
template <Op op, class V>
V apply(const V& x, const V& s) {
  V r(0.0);
  if constexpr (op == Op::Add) r = x + s;
  if constexpr (op == Op::Sub) r = x - s;
  if constexpr (op == Op::Mul) r = x * s;
  if constexpr (op == Op::Div) r = x / s;
  if constexpr (op == Op::Cos) r = vm::cos(s);
  if constexpr (op == Op::Log) r = vm::log(simd::abs(s));
  if constexpr (op == Op::Exp) r = vm::exp(s);
  if constexpr (op == Op::CondNegate) r = simd::select(x < s, simd::neg(x), x);
  return simd::select(simd::is_finite(r), r, V(0.0));  // protected semantics (docs/design.md §4)
}

// A table over the operations of f<op> (f a function template), so that an instruction picks its code once.
template <template <Op> class F>
constexpr auto by_op() {
  return []<std::size_t... I>(std::index_sequence<I...>) {
    return std::array{&F<static_cast<Op>(I)>::run...};
  }
  (std::make_index_sequence<kNumOps>{});
}

template <Op op>
struct ScalarOp {
  static double run(double x, double s) { return apply<op>(x, s); }
};

// Runs one instruction across `padded` lanes, simd::kWidth at a time.
template <Op op>
struct LaneOp {
  static void run(double* x, const double* s, std::size_t padded) {
    using V = simd::Batch;
    for (std::size_t b = 0; b < padded; b += simd::kWidth)
      simd::store(x + b, apply<op>(simd::load<V>(x + b), simd::load<V>(s + b)));
  }
};

constexpr auto kScalarOps = by_op<ScalarOp>();
constexpr auto kLaneOps = by_op<LaneOp>();

double run(const std::vector<Instruction>& code, std::span<const double> input) {
  std::array<double, kMaxRegisters> r{};  // every register index is below registers() ≤ kMaxRegisters
  const auto n_in = input.size();
  for (const auto& ins : code) {
    const double s = ins.from_input ? input[ins.src % n_in] : r[ins.src];
    r[ins.dst] = kScalarOps[static_cast<std::size_t>(ins.op)](r[ins.dst], s);
  }
  return r[0];
}

}  // namespace

Program::Program(std::vector<Instruction> code, int registers) : code_(std::move(code)), registers_(registers) {
  if (registers < 1 || registers > kMaxRegisters)
    throw UsageError("linear GP program: registers must be in [1, " + std::to_string(kMaxRegisters) + "]");
  analyse();
}

Instruction Program::random_instruction(const Shape& shape, Rng& rng) {
  Instruction ins;
  ins.op = static_cast<Op>(rng.below(kNumOps));
  ins.dst = static_cast<std::uint8_t>(rng.below(static_cast<std::uint64_t>(shape.registers)));
  ins.from_input = rng.bernoulli(0.5);
  ins.src =
      static_cast<std::uint8_t>(rng.below(static_cast<std::uint64_t>(ins.from_input ? shape.inputs : shape.registers)));
  return ins;
}

Program Program::random(const Shape& shape, Rng& rng) {
  const auto length = static_cast<std::size_t>(rng.between(1, shape.max_length));
  std::vector<Instruction> code;
  code.reserve(length);
  for (std::size_t i = 0; i < length; ++i) code.push_back(random_instruction(shape, rng));
  return Program(std::move(code), shape.registers);
}

void Program::analyse() {
  // Backwards from the output: an instruction is effective if it writes a register that is read later on the way
  // to R[0]. A write by cos/ln/exp overwrites its destination, so that register is no longer needed before it.
  std::vector<std::uint8_t> needed(static_cast<std::size_t>(registers_), 0);
  needed[0] = 1;
  std::vector<Instruction> eff;
  for (std::size_t i = code_.size(); i-- > 0;) {
    const Instruction& ins = code_[i];
    if (needed[ins.dst] == 0) continue;
    eff.push_back(ins);
    if (!reads_destination(ins.op)) needed[ins.dst] = 0;
    if (!ins.from_input) needed[ins.src] = 1;
  }
  std::reverse(eff.begin(), eff.end());
  effective_ = std::move(eff);
  // Forwards: a register read (as a source, or as the destination of an op that reads it) before any write sees
  // its initial zero; so does R[0] when nothing writes it.
  std::vector<std::uint8_t> written(static_cast<std::size_t>(registers_), 0), seen(written);
  auto read = [&](std::uint8_t r) {
    if (written[r] == 0) seen[r] = 1;
  };
  for (const Instruction& ins : effective_) {
    if (!ins.from_input) read(ins.src);
    if (reads_destination(ins.op)) read(ins.dst);
    written[ins.dst] = 1;
  }
  read(0);
  zeroed_.clear();
  for (int r = 0; r < registers_; ++r)
    if (seen[static_cast<std::size_t>(r)] != 0) zeroed_.push_back(static_cast<std::uint8_t>(r));
}

void Program::mutate(const Shape& shape, const MutationRates& rates, Rng& rng) {
  const auto before = code_;
  const auto max_len = static_cast<std::size_t>(shape.max_length);
  for (int round = 0; code_ == before; ++round) {
    if (round == 64) {  // rates that cannot change this program (e.g. only swaps of equal instructions)
      auto& ins = code_[rng.below(code_.size())];
      ins.from_input = !ins.from_input;  // a mode-bit flip always changes it
      ins.src = static_cast<std::uint8_t>(ins.src % (ins.from_input ? shape.inputs : shape.registers));
      break;
    }
    if (code_.size() > 1 && rng.bernoulli(rates.p_delete))
      code_.erase(code_.begin() + static_cast<std::ptrdiff_t>(rng.below(code_.size())));
    if (code_.size() < max_len && rng.bernoulli(rates.p_add))
      code_.insert(code_.begin() + static_cast<std::ptrdiff_t>(rng.below(code_.size() + 1)),
                   random_instruction(shape, rng));
    if (rng.bernoulli(rates.p_mutate)) {
      auto& ins = code_[rng.below(code_.size())];
      switch (rng.below(4)) {  // one field: op, destination, source, or the mode bit
        case 0:
          ins.op = static_cast<Op>(rng.below(kNumOps));
          break;
        case 1:
          ins.dst = static_cast<std::uint8_t>(rng.below(static_cast<std::uint64_t>(shape.registers)));
          break;
        case 2:
          ins.src = static_cast<std::uint8_t>(
              rng.below(static_cast<std::uint64_t>(ins.from_input ? shape.inputs : shape.registers)));
          break;
        default:
          ins.from_input = !ins.from_input;
          ins.src = static_cast<std::uint8_t>(ins.src % (ins.from_input ? shape.inputs : shape.registers));
          break;
      }
    }
    if (code_.size() > 1 && rng.bernoulli(rates.p_swap)) {
      const auto a = rng.below(code_.size());
      const auto b = rng.below(code_.size());
      std::swap(code_[a], code_[b]);
    }
  }
  analyse();
}

nlohmann::json Program::to_json() const {
  nlohmann::json code = nlohmann::json::array();
  for (const auto& i : code_)
    code.push_back({static_cast<int>(i.op), static_cast<int>(i.dst), static_cast<int>(i.src), i.from_input ? 1 : 0});
  return code;
}

Program Program::from_json(const nlohmann::json& j, int registers) {
  std::vector<Instruction> code;
  for (const auto& row : j) {
    if (!row.is_array() || row.size() != 4 ||
        !std::all_of(row.begin(), row.end(), [](const nlohmann::json& v) { return v.is_number_integer(); }))
      throw UsageError("linear GP program: instruction " + row.dump() + " is not four integers");
    const int op = json_int<int>(row.at(0)), dst = json_int<int>(row.at(1)), src = json_int<int>(row.at(2));
    const bool input = json_int<int>(row.at(3)) != 0;
    if (op < 0 || op >= kNumOps || dst < 0 || dst >= registers || src < 0 || src > 255 || (!input && src >= registers))
      throw UsageError("linear GP program: instruction " + row.dump() + " is out of range");
    code.push_back({static_cast<Op>(op), static_cast<std::uint8_t>(dst), static_cast<std::uint8_t>(src), input});
  }
  if (code.empty()) throw UsageError("linear GP program: no instructions");
  return Program(std::move(code), registers);
}

double execute(const Program& p, std::span<const double> input, bool skip_introns) {
  return run(skip_introns ? p.effective() : p.code(), input);
}

void gather(const Observations& obs, std::span<const int> lanes, Scratch& scratch) {
  const std::size_t n = lanes.size();
  scratch.lanes = n;
  scratch.padded = (n + simd::kWidth - 1) / simd::kWidth * simd::kWidth;
  scratch.input_count = static_cast<std::size_t>(obs.cols());
  scratch.inputs.assign(scratch.input_count * scratch.padded, 0.0);
  for (std::size_t c = 0; c < scratch.input_count; ++c) {
    double* col = scratch.inputs.data() + c * scratch.padded;
    for (std::size_t i = 0; i < n; ++i) col[i] = obs(lanes[i], static_cast<Eigen::Index>(c));
  }
}

void execute_gathered(const Program& p, Scratch& scratch, std::span<double> out) {
  const std::size_t padded = scratch.padded;
  // Only the registers whose zero can be read are cleared (Program::zeroed); the others are written first.
  const std::size_t size = static_cast<std::size_t>(p.registers()) * padded;
  if (scratch.registers.size() < size) scratch.registers.resize(size);
  double* r = scratch.registers.data();
  for (const std::uint8_t z : p.zeroed()) std::fill_n(r + z * padded, padded, 0.0);
  const double* in = scratch.inputs.data();
  for (const auto& ins : p.effective()) {
    double* x = r + ins.dst * padded;
    const double* s = ins.from_input ? in + (ins.src % scratch.input_count) * padded : r + ins.src * padded;
    kLaneOps[static_cast<std::size_t>(ins.op)](x, s, padded);  // the operation is chosen outside the lane loop
  }
  std::copy_n(r, scratch.lanes, out.begin());
}

void execute_batch(const Program& p, const Observations& obs, std::span<const int> lanes, std::span<double> out,
                   Scratch& scratch) {
  gather(obs, lanes, scratch);
  execute_gathered(p, scratch, out);
}

}  // namespace neuroevo::lgp
