#pragma once
// Several processes working on one job: MPI ranks (Open MPI) when the binary was built with MPI and started by
// `mpirun` / `srun`, otherwise none (the single process is the default and needs nothing of this).
//
// The host uses a Cluster two ways (docs/cluster.md):
//   - one run over ranks: rank 0 runs the algorithm; its evaluator's episode work goes through ClusterEpisodes,
//     which sends each rank its share (the policies as JSON, the points) and takes the outcomes back; ranks > 0 serve
//     in serve_runs. A piece of work gives the same outcomes wherever it runs, so the result is bit-identical to a
//     single-process run at any number of ranks.
//   - a study over ranks: rank 0 hands out whole runs (the study command, apps/study.cpp).
// Every call is made from the process's main thread, between evaluation phases (MPI_THREAD_FUNNELED).
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "neuroevo/evaluator.hpp"
#include "neuroevo/host/config.hpp"
#include "neuroevo/registry.hpp"

namespace neuroevo {

struct ClusterMessage {
  int source = -1;
  int tag = 0;
  std::string bytes;
};

class Cluster {
 public:
  virtual ~Cluster() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Ranks on this rank's node (they share its cores).
  virtual int node_ranks() const = 0;
  virtual void send(int to, int tag, const std::string& bytes) = 0;
  // The next message (from `from`, or any rank when from < 0); waits for it, sleeping between polls.
  virtual ClusterMessage receive(int from = -1) = 0;
  // The next message if one is waiting.
  virtual std::optional<ClusterMessage> poll() = 0;
  // Ends the whole job (every rank) with `code`: for a rank that cannot go on and cannot tell rank 0.
  [[noreturn]] virtual void abort(int code) = 0;

  // Evaluation threads for this rank: `configured` when given (> 0), else its share of the node's cores.
  int threads(int configured) const;
};

// Joins the job this process was started in: a Cluster when built with MPI and launched by an MPI starter (the
// environment says so) and NEUROEVO_NO_MPI is not set; nullptr otherwise (one process, MPI never initialized).
// MPI is finalized when the returned object dies.
std::unique_ptr<Cluster> join_cluster(int& argc, char**& argv);
// Whether this binary was built with MPI.
bool built_with_mpi();

// Message tags of the run protocol.
enum ClusterTag : int {
  kTagEnd = 1,         // rank 0 → all: the job is over
  kTagBeginRun = 2,    // rank 0 → all: a run starts; bytes: its resolved config (YAML)
  kTagWork = 3,        // rank 0 → r: episode work; bytes: see ClusterEpisodes
  kTagOutcomes = 4,    // r → rank 0: the outcomes of that work
  kTagStudyRun = 10,   // study: rank 0 → r: run this (JSON: args, log)
  kTagStudyDone = 11,  // study: r → rank 0: JSON {code, seconds}
  kTagStudyStop = 12,  // study: rank 0 → r: interrupt the run under way (Ctrl-C, SIGTERM)
};

// What rank 0 knows another rank holds: the ids of the policies it was sent, and those it may now forget.
struct PolicyLedger {
  std::set<std::uint64_t> held;
  std::vector<std::uint64_t> forget;
  // Moves every held id not in `live` to `forget` (sent with the next work message).
  void retain(const std::set<std::uint64_t>& live);
};
// The policies a rank keeps by id.
using PolicyStore = std::unordered_map<std::uint64_t, std::shared_ptr<const Policy>>;

// Bytes rank 0 sent and received for one run's evaluations (docs/performance.md).
struct ClusterTraffic {
  std::uint64_t requests = 0;         // work messages sent
  std::uint64_t pieces = 0;           // pieces of work in all (every rank's, rank 0's own included)
  std::uint64_t episodes = 0;         // episodes in those pieces
  std::uint64_t candidate_bytes = 0;  // serialized policies sent
  std::uint64_t point_bytes = 0;      // points sent
  std::uint64_t outcome_bytes = 0;    // outcomes received
  double send_seconds = 0.0;          // encoding and sending the work
  double local_seconds = 0.0;         // simulating rank 0's own share
  double wait_seconds = 0.0;          // waiting for and decoding the other ranks' outcomes
};

// Rank 0's episode backend: splits each request's pieces over the ranks (round-robin in widest-first order, rank 0
// included), sends every other rank its pieces, simulates its own, then collects. Every rank keeps the policies it
// was sent under their candidate ids for as long as the evaluator keeps them (Evaluator::retain), so a policy
// travels to a rank once, not every generation.
class ClusterEpisodes final : public EpisodeBackend {
 public:
  explicit ClusterEpisodes(Cluster& cluster) : cluster_(cluster) {}
  // Tells every rank that a run with this resolved config starts (they build its task).
  void begin_run(const ResolvedExperiment& config);
  void run(std::span<const EpisodeWork> work, const Evaluator& local) override;
  void retain(std::span<const std::uint64_t> live) override;
  const ClusterTraffic& traffic() const { return traffic_; }
  int ranks() const { return cluster_.size(); }
  int threads(int configured) const { return cluster_.threads(configured); }
  // Tells every rank the job is over (idempotent; also done by the destructor).
  void end();
  ~ClusterEpisodes() override;
  ClusterEpisodes(const ClusterEpisodes&) = delete;
  ClusterEpisodes& operator=(const ClusterEpisodes&) = delete;

 private:
  Cluster& cluster_;
  ClusterTraffic traffic_;
  bool ended_ = false;
  std::vector<PolicyLedger> ledgers_;  // per rank: what it holds, what it may forget
};

// Ranks > 0 of a `run`: build each run's task as rank 0 announces it, simulate the work sent, until kTagEnd.
// Returns the exit code (0).
int serve_runs(Cluster& cluster, const Registry& registry);

// The wire format of one work message (exposed for tests): the ids to forget, then each distinct policy once (its
// id and, unless `ledger` says the rank holds it, its JSON), then the pieces as (policy index, points); and of the
// outcomes sent back. encode_work records in `ledger` what the rank holds after it; decode_work applies the message
// to `store`.
std::string encode_work(std::span<const EpisodeWork> work, PolicyLedger& ledger,
                        std::uint64_t* candidate_bytes = nullptr, std::uint64_t* point_bytes = nullptr);
struct DecodedWork {
  std::vector<std::shared_ptr<const Policy>> policies;
  std::vector<std::vector<Point>> points;  // per piece
  std::vector<std::size_t> policy_of;      // per piece
};
DecodedWork decode_work(const std::string& bytes, const Registry& registry, PolicyStore& store);
std::string encode_outcomes(std::span<const Outcome> outcomes);
std::vector<Outcome> decode_outcomes(const std::string& bytes);

// What a rank does with a work message: decode it into `store`, simulate it on `evaluator`, encode the outcomes.
std::string simulate_work(const std::string& message, const Registry& registry, PolicyStore& store,
                          const Evaluator& evaluator);
// What rank 0 does with the answer: the outcomes, in order, into the pieces it sent (runtime_error on a mismatch).
void fill_outcomes(std::span<const EpisodeWork> work, const std::string& message);

}  // namespace neuroevo
