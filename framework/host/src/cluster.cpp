// The run protocol over a Cluster (cluster.hpp): rank 0's episode backend and the other ranks' service loop. No MPI
// here: the transport is the Cluster (mpi_cluster.cpp).
#include "neuroevo/host/cluster.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "neuroevo/errors.hpp"

namespace neuroevo {

int Cluster::threads(int configured) const {
  if (configured > 0) return configured;
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, node_ranks()));
}

namespace {

// Little-endian host order both ways: every rank of a job runs the same binary on the same kind of machine.
class Writer {
 public:
  template <typename T>
  void put(const T& value) {
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes_.append(p, sizeof(T));
  }
  void put_bytes(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_ += s;
  }
  std::size_t size() const { return bytes_.size(); }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string get_bytes() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void need(std::size_t n) const {
    if (bytes_.size() - at_ < n) throw std::runtime_error("cluster message ends early");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::string encode_work(std::span<const EpisodeWork> work, PolicyLedger& ledger, std::uint64_t* candidate_bytes,
                        std::uint64_t* point_bytes) {
  // Each distinct policy once, in order of first use.
  std::vector<const EpisodeWork*> firsts;
  std::vector<std::uint32_t> policy_of;
  policy_of.reserve(work.size());
  for (const auto& piece : work) {
    auto it =
        std::find_if(firsts.begin(), firsts.end(), [&](const EpisodeWork* f) { return f->policy == piece.policy; });
    if (it == firsts.end()) {
      firsts.push_back(&piece);
      it = firsts.end() - 1;
    }
    policy_of.push_back(static_cast<std::uint32_t>(it - firsts.begin()));
  }
  nlohmann::json policies = nlohmann::json::array();
  for (const EpisodeWork* f : firsts) {
    nlohmann::json entry = nlohmann::json::object();
    if (f->policy_id) entry["id"] = *f->policy_id;
    if (!f->policy_id || !ledger.held.contains(*f->policy_id)) entry["policy"] = f->policy->to_json();
    if (f->policy_id) ledger.held.insert(*f->policy_id);
    policies.push_back(std::move(entry));
  }
  const nlohmann::json head = {{"forget", ledger.forget}, {"policies", policies}};
  ledger.forget.clear();
  const std::vector<std::uint8_t> packed = nlohmann::json::to_msgpack(head);
  Writer w;
  w.put_bytes(std::string(packed.begin(), packed.end()));
  const std::size_t after_policies = w.size();
  w.put<std::uint32_t>(static_cast<std::uint32_t>(work.size()));
  for (std::size_t i = 0; i < work.size(); ++i) {
    const auto& points = work[i].points;
    const std::size_t dim = points.empty() ? 0 : points.front().values.size();
    w.put<std::uint32_t>(policy_of[i]);
    w.put<std::uint32_t>(static_cast<std::uint32_t>(points.size()));
    w.put<std::uint32_t>(static_cast<std::uint32_t>(dim));
    for (const Point& p : points) {
      if (p.values.size() != dim) throw std::invalid_argument("encode_work: points of one piece differ in size");
      for (const double v : p.values) w.put(v);
    }
  }
  if (candidate_bytes != nullptr) *candidate_bytes += after_policies;
  if (point_bytes != nullptr) *point_bytes += w.size() - after_policies;
  return w.take();
}

DecodedWork decode_work(const std::string& bytes, const Registry& registry, PolicyStore& store) {
  Reader r(bytes);
  DecodedWork d;
  const std::string packed = r.get_bytes();
  const nlohmann::json head = nlohmann::json::from_msgpack(packed);
  for (const auto& id : head.at("forget")) store.erase(id.get<std::uint64_t>());
  for (const auto& entry : head.at("policies")) {
    std::shared_ptr<const Policy> policy;
    if (entry.contains("policy")) {
      policy = registry.load_policy(entry.at("policy"));
      if (entry.contains("id")) store[entry.at("id").get<std::uint64_t>()] = policy;
    } else {
      const auto it = store.find(entry.at("id").get<std::uint64_t>());
      if (it == store.end()) throw std::runtime_error("cluster message names a policy this rank does not hold");
      policy = it->second;
    }
    d.policies.push_back(std::move(policy));
  }
  const auto pieces = r.get<std::uint32_t>();
  d.points.resize(pieces);
  d.policy_of.resize(pieces);
  for (std::uint32_t i = 0; i < pieces; ++i) {
    d.policy_of[i] = r.get<std::uint32_t>();
    if (d.policy_of[i] >= d.policies.size()) throw std::runtime_error("cluster message names a missing policy");
    const auto n = r.get<std::uint32_t>();
    const auto dim = r.get<std::uint32_t>();
    d.points[i].resize(n);
    for (auto& p : d.points[i]) {
      p.values.resize(dim);
      for (auto& v : p.values) v = r.get<double>();
    }
  }
  if (!r.done()) throw std::runtime_error("cluster message has trailing bytes");
  return d;
}

std::string encode_outcomes(std::span<const Outcome> outcomes) {
  Writer w;
  w.put<std::uint64_t>(outcomes.size());
  for (const Outcome& o : outcomes) {
    w.put(o.fitness);
    w.put<std::int32_t>(o.steps);
    w.put<std::uint8_t>(o.solved ? 1 : 0);
  }
  return w.take();
}

std::vector<Outcome> decode_outcomes(const std::string& bytes) {
  Reader r(bytes);
  std::vector<Outcome> outcomes(r.get<std::uint64_t>());
  for (auto& o : outcomes) {
    o.fitness = r.get<double>();
    o.steps = r.get<std::int32_t>();
    o.solved = r.get<std::uint8_t>() != 0;
  }
  if (!r.done()) throw std::runtime_error("cluster message has trailing bytes");
  return outcomes;
}

void ClusterEpisodes::begin_run(const ResolvedExperiment& config) {
  const std::string yaml = to_yaml(config);
  for (int r = 1; r < cluster_.size(); ++r) cluster_.send(r, kTagBeginRun, yaml);
  traffic_ = {};
  ledgers_.assign(static_cast<std::size_t>(cluster_.size()), {});
}

void ClusterEpisodes::retain(std::span<const std::uint64_t> live) {
  const std::set<std::uint64_t> keep(live.begin(), live.end());
  for (auto& ledger : ledgers_) ledger.retain(keep);
}

void ClusterEpisodes::run(std::span<const EpisodeWork> work, const Evaluator& local) {
  const int ranks = cluster_.size();
  traffic_.pieces += work.size();
  for (const auto& piece : work) traffic_.episodes += piece.points.size();
  if (ranks <= 1) {
    local.simulate(work);
    return;
  }
  // Widest first, dealt round-robin: every rank gets about the same number of lanes.
  std::vector<std::size_t> order(work.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return work[x].points.size() > work[y].points.size(); });
  std::vector<std::vector<EpisodeWork>> share(static_cast<std::size_t>(ranks));
  for (std::size_t i = 0; i < order.size(); ++i) share[i % share.size()].push_back(work[order[i]]);
  using Clock = std::chrono::steady_clock;
  const auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  auto t = Clock::now();
  for (int r = 1; r < ranks; ++r) {
    const auto& mine = share[static_cast<std::size_t>(r)];
    if (mine.empty()) continue;
    cluster_.send(
        r, kTagWork,
        encode_work(mine, ledgers_.at(static_cast<std::size_t>(r)), &traffic_.candidate_bytes, &traffic_.point_bytes));
    ++traffic_.requests;
  }
  traffic_.send_seconds += since(t);
  t = Clock::now();
  local.simulate(share[0]);
  traffic_.local_seconds += since(t);
  t = Clock::now();
  struct Waited {
    double& total;
    Clock::time_point from;
    ~Waited() { total += std::chrono::duration<double>(Clock::now() - from).count(); }
  } const waited{traffic_.wait_seconds, t};
  for (int r = 1; r < ranks; ++r) {
    const auto& mine = share[static_cast<std::size_t>(r)];
    if (mine.empty()) continue;
    const ClusterMessage m = cluster_.receive(r);
    if (m.tag != kTagOutcomes) throw std::runtime_error(fmt::format("rank {} answered with message {}", r, m.tag));
    traffic_.outcome_bytes += m.bytes.size();
    try {
      fill_outcomes(mine, m.bytes);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(fmt::format("rank {}: {}", r, e.what()));
    }
  }
}

void ClusterEpisodes::end() {
  if (ended_) return;
  ended_ = true;
  for (int r = 1; r < cluster_.size(); ++r) cluster_.send(r, kTagEnd, {});
}

ClusterEpisodes::~ClusterEpisodes() {
  try {
    end();
  } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw; the job ends anyway
  }
}

std::string simulate_work(const std::string& message, const Registry& registry, PolicyStore& store,
                          const Evaluator& evaluator) {
  const DecodedWork d = decode_work(message, registry, store);
  std::vector<std::vector<Outcome>> outcomes(d.points.size());
  std::vector<EpisodeWork> work;
  work.reserve(d.points.size());
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    outcomes[i].resize(d.points[i].size());
    work.push_back({d.policies[d.policy_of[i]].get(), d.points[i], outcomes[i], std::nullopt});
  }
  evaluator.simulate(work);
  std::vector<Outcome> all;
  for (const auto& o : outcomes) all.insert(all.end(), o.begin(), o.end());
  return encode_outcomes(all);
}

void fill_outcomes(std::span<const EpisodeWork> work, const std::string& message) {
  const auto outcomes = decode_outcomes(message);
  std::size_t at = 0;
  for (const auto& piece : work) {
    if (at + piece.outcomes.size() > outcomes.size()) throw std::runtime_error("too few outcomes for the work sent");
    std::copy_n(outcomes.begin() + static_cast<std::ptrdiff_t>(at), piece.outcomes.size(), piece.outcomes.begin());
    at += piece.outcomes.size();
  }
  if (at != outcomes.size()) throw std::runtime_error("more outcomes than the work sent");
}

void PolicyLedger::retain(const std::set<std::uint64_t>& live) {
  for (auto it = held.begin(); it != held.end();) {
    if (live.contains(*it)) {
      ++it;
    } else {
      forget.push_back(*it);
      it = held.erase(it);
    }
  }
}

int serve_runs(Cluster& cluster, const Registry& registry) {
  std::unique_ptr<ResolvedExperiment> config;
  std::unique_ptr<Task> task;
  std::unique_ptr<Evaluator> evaluator;
  PolicyStore store;
  for (;;) {
    ClusterMessage m = cluster.receive(0);
    switch (m.tag) {
      case kTagEnd:
        return 0;
      case kTagBeginRun: {
        evaluator.reset();
        store.clear();
        task.reset();
        config = std::make_unique<ResolvedExperiment>(
            resolve_experiment(parse_experiment_config(m.bytes, "config sent by rank 0"), registry));
        task = make_task(*config, registry);
        const ExperimentSettings settings = config->settings();
        evaluator = std::make_unique<Evaluator>(*task, cluster.threads(settings.threads), settings.batch_width);
        break;
      }
      case kTagWork:
        if (!evaluator) throw std::runtime_error("work arrived before its run began");
        cluster.send(0, kTagOutcomes, simulate_work(m.bytes, registry, store, *evaluator));
        break;
      default:
        throw std::runtime_error(fmt::format("unexpected message {} from rank {}", m.tag, m.source));
    }
  }
}

}  // namespace neuroevo
