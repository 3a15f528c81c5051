// What runs over MPI rests on, tested without MPI: the work messages (policies and points out, outcomes back) and an
// evaluator whose episodes go through them; and the cluster behaviour every run has: SIGTERM as Ctrl-C, a lock on
// the output folder, and writes that fail without leaving a truncated file (a full tmpfs, a file-size limit).
#include <gtest/gtest.h>

#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "neuroevo/errors.hpp"
#include "neuroevo/evaluator.hpp"
#include "neuroevo/host/cluster.hpp"
#include "neuroevo/host/io.hpp"
#include "support/cli.hpp"
#include "support/registry.hpp"

using neuroevo::test::read_json_file;
using neuroevo::test::run_cli;
using neuroevo::test::slurp;
using neuroevo::test::TempDir;

namespace {

// The quick configs' champions: SBB, hierarchical SBB (a policy tree) and NEAT.
std::vector<std::unique_ptr<neuroevo::Policy>> golden_champions() {
  std::vector<std::unique_ptr<neuroevo::Policy>> policies;
  for (const char* name : {"acrobot_swingup_sbb", "acrobot_swingup_hsbb", "acrobot_swingup_neat"})
    policies.push_back(neuroevo::test::registry().load_policy(
        read_json_file(neuroevo::test::source_path("tests/data/golden/quick") / name / "champion.json")));
  return policies;
}

// The swing-up start (which the champions solve) and then test starts, n in all.
std::vector<neuroevo::Point> test_points(const neuroevo::Task& task, std::size_t n) {
  std::vector<neuroevo::Point> points{*task.success_point()};
  for (const auto& p : task.starts()->test_points())
    if (points.size() < n) points.push_back(p);
  return points;
}

// A backend that does what rank 0 and another rank do together, minus the transport: every piece is encoded,
// decoded with the registry (policies rebuilt from their JSON, or taken from the other side's store), simulated by a
// second evaluator, and its outcomes encoded and filled back into the pieces.
class LoopbackBackend final : public neuroevo::EpisodeBackend {
 public:
  explicit LoopbackBackend(const neuroevo::Evaluator& remote) : remote_(remote) {}
  void run(std::span<const neuroevo::EpisodeWork> work, const neuroevo::Evaluator& /*local*/) override {
    ++requests;
    const auto message = neuroevo::encode_work(work, ledger_, &candidate_bytes, &point_bytes);
    neuroevo::fill_outcomes(work, neuroevo::simulate_work(message, neuroevo::test::registry(), store, remote_));
  }
  void retain(std::span<const std::uint64_t> live) override {
    ledger_.retain(std::set<std::uint64_t>(live.begin(), live.end()));
  }
  int requests = 0;
  std::uint64_t candidate_bytes = 0;
  std::uint64_t point_bytes = 0;
  neuroevo::PolicyStore store;  // the "other rank's" policies

 private:
  const neuroevo::Evaluator& remote_;
  neuroevo::PolicyLedger ledger_;
};

std::vector<std::string> leftovers(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) found.push_back(e.path().string());
  return found;
}

const char* kSbb = R"(experiment:
  name: cluster_test
  seed: 3
  checkpoint_every: 4
task:
  name: acrobot_swingup
  max_steps: 120
  test_points: 40
algorithm:
  name: sbb
  generations: 12
  host_population: 20
  host_gap: 10
  point_population: 10
  point_gap: 2
)";

}  // namespace

TEST(Cluster, WorkMessagesCarryPoliciesThatActTheSame) {
  const auto task = neuroevo::test::make_task("acrobot_swingup", {{"max_steps", {"200", "test"}}});
  const auto points = test_points(*task, 24);
  const auto policies = golden_champions();
  // Three pieces per policy, of different sizes; outcomes computed here and after a trip through the wire format.
  std::vector<std::vector<neuroevo::Outcome>> here(9), there(9);
  std::vector<neuroevo::EpisodeWork> work;
  const std::span<const neuroevo::Point> all(points);
  for (std::size_t i = 0; i < 9; ++i) {
    const auto part = all.subspan(i % 3 * 8, 8 - i % 3);
    here[i].resize(part.size());
    work.push_back({policies[i / 3].get(), part, here[i], std::uint64_t{40} + i / 3});
  }
  neuroevo::Evaluator evaluator(*task, 2, 8);
  evaluator.simulate(work);

  std::uint64_t candidate_bytes = 0, point_bytes = 0;
  neuroevo::PolicyLedger ledger;
  neuroevo::PolicyStore store;
  const std::string message = neuroevo::encode_work(work, ledger, &candidate_bytes, &point_bytes);
  EXPECT_EQ(ledger.held, (std::set<std::uint64_t>{40, 41, 42}));
  EXPECT_EQ(candidate_bytes + point_bytes, message.size());
  // 63 points of `dim` doubles (1: the Acrobot's starts are θ1), a 12-byte header per piece, a 4-byte piece count.
  const std::size_t dim = points.front().values.size();
  const std::size_t header = 112, values = 63;  // 4 + 9 × 12 bytes; (8 + 7 + 6) × 3 points
  EXPECT_EQ(point_bytes, header + values * dim * 8);
  const auto decoded = neuroevo::decode_work(message, neuroevo::test::registry(), store);
  ASSERT_EQ(decoded.policies.size(), 3u);  // each policy once, however many pieces use it
  EXPECT_EQ(store.size(), 3u);
  ASSERT_EQ(decoded.points.size(), 9u);
  std::vector<neuroevo::EpisodeWork> rebuilt;
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(decoded.policy_of[i], i / 3);
    EXPECT_EQ(decoded.points[i], std::vector<neuroevo::Point>(work[i].points.begin(), work[i].points.end()));
    EXPECT_EQ(decoded.policies[decoded.policy_of[i]]->to_json(), policies[i / 3]->to_json());
    there[i].resize(decoded.points[i].size());
    rebuilt.push_back({decoded.policies[decoded.policy_of[i]].get(), decoded.points[i], there[i], std::nullopt});
  }
  evaluator.simulate(rebuilt);
  EXPECT_EQ(there, here);

  // Sent again, the policies the rank holds travel as their ids alone; a forgotten one is refused.
  std::uint64_t again_bytes = 0;
  const std::string again = neuroevo::encode_work(work, ledger, &again_bytes);
  EXPECT_LT(again_bytes * 20, candidate_bytes);
  const auto from_store = neuroevo::decode_work(again, neuroevo::test::registry(), store);
  EXPECT_EQ(from_store.policies[1].get(), decoded.policies[1].get());
  ledger.held.erase(41);
  ledger.forget.push_back(41);
  (void)neuroevo::decode_work(neuroevo::encode_work(std::span(work).subspan(0, 3), ledger), neuroevo::test::registry(),
                              store);
  EXPECT_EQ(store.count(41), 0u);
  neuroevo::PolicyLedger claims_all{{40, 41, 42}, {}};
  EXPECT_THROW((void)neuroevo::decode_work(neuroevo::encode_work(work, claims_all), neuroevo::test::registry(), store),
               std::runtime_error);
  int solved = 0;
  for (const auto& piece : here)
    for (const auto& o : piece) solved += o.solved ? 1 : 0;
  EXPECT_GE(solved, 3);  // each champion solves the swing-up start at least: the comparison is not of empty outcomes

  const auto flat = here[4];
  EXPECT_EQ(neuroevo::decode_outcomes(neuroevo::encode_outcomes(flat)), flat);
  EXPECT_EQ(neuroevo::encode_outcomes(flat).size(), 8 + flat.size() * 13);
  // A message cut short or with bytes left over is refused, never half read.
  neuroevo::PolicyStore fresh;
  EXPECT_THROW((void)neuroevo::decode_work(message.substr(0, message.size() - 3), neuroevo::test::registry(), fresh),
               std::runtime_error);
  EXPECT_THROW((void)neuroevo::decode_outcomes(neuroevo::encode_outcomes(flat) + "x"), std::runtime_error);
}

TEST(Cluster, AnEvaluatorThroughTheWireFormatGivesTheSameTableAndCounts) {
  const auto task = neuroevo::test::make_task("acrobot_swingup", {{"max_steps", {"150", "test"}}});
  const auto policies = golden_champions();
  const auto values = test_points(*task, 40);
  std::vector<neuroevo::IdentifiedPoint> points;
  for (std::size_t k = 0; k < 30; ++k) points.push_back({k + 1, values[k]});
  points.push_back({100, values[3]});  // a second id for one value: one episode, two evaluations
  std::vector<neuroevo::Candidate> candidates;
  for (std::size_t i = 0; i < policies.size(); ++i) candidates.push_back({i + 7, policies[i].get()});

  neuroevo::Evaluator plain(*task, 1, 16);
  neuroevo::Evaluator remote(*task, 2, 16);
  neuroevo::Evaluator through(*task, 1, 16);
  LoopbackBackend backend(remote);
  through.set_backend(&backend);
  const auto a = plain.evaluate(candidates, points);
  const auto b = through.evaluate(candidates, points);
  EXPECT_EQ(a.outcomes, b.outcomes);
  EXPECT_EQ(plain.counts().evaluations, 3u * 31u);
  EXPECT_EQ(through.counts().evaluations, plain.counts().evaluations);
  EXPECT_EQ(through.counts().episodes, 3u * 30u);
  EXPECT_EQ(through.counts().simulation_steps, plain.counts().simulation_steps);
  EXPECT_EQ(backend.requests, 1);
  // Cached outcomes never travel: the same request again sends nothing.
  (void)through.evaluate(candidates, points);
  EXPECT_EQ(backend.requests, 1);
  // New points for the same candidates: the policies are not sent again.
  const auto sent = backend.candidate_bytes;
  std::vector<neuroevo::IdentifiedPoint> more;
  for (std::size_t k = 30; k < 35; ++k) more.push_back({200 + k, values[k]});
  EXPECT_EQ(through.evaluate(candidates, more).outcomes, plain.evaluate(candidates, more).outcomes);
  EXPECT_EQ(backend.requests, 2);
  EXPECT_LT((backend.candidate_bytes - sent) * 20, sent);
  // A candidate the evaluator dropped is forgotten by the other side too.
  const std::vector<std::uint64_t> live{7, 9};
  through.retain(live, points);
  const std::vector<neuroevo::IdentifiedPoint> last{{400, values[36]}, {401, values[37]}};
  (void)through.evaluate(std::span(candidates).subspan(0, 1), last);
  EXPECT_EQ(backend.store.count(8), 0u);
  EXPECT_EQ(backend.store.size(), 2u);
  // judge goes through the backend too.
  std::vector<const neuroevo::Policy*> judged{policies[2].get(), policies[0].get()};
  EXPECT_EQ(through.judge(judged, std::span(values).subspan(0, 30)),
            plain.judge(judged, std::span(values).subspan(0, 30)));
  EXPECT_EQ(backend.requests, 4);
  EXPECT_GT(backend.candidate_bytes, 0u);
}

TEST(FolderLock, ASecondClaimIsRefusedNamingTheFolderAndTheHolder) {
  TempDir dir;
  const auto out = dir / "out";
  std::filesystem::create_directories(out);
  EXPECT_FALSE(neuroevo::FolderLock::holder(out));
  {
    const neuroevo::FolderLock lock(out, "neuroevo run");
    const auto holder = neuroevo::FolderLock::holder(out);
    ASSERT_TRUE(holder);
    EXPECT_NE(holder->find("neuroevo run (process " + std::to_string(::getpid()) + " on "), std::string::npos)
        << *holder;
    try {
      const neuroevo::FolderLock again(out, "neuroevo study");
      ADD_FAILURE() << "a second lock was granted";
    } catch (const neuroevo::UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(out.string() + " is in use: neuroevo run (process "), std::string::npos)
          << e.what();
    }
    EXPECT_FALSE(neuroevo::folder_has_files(out));  // the lock file alone is not content
  }
  EXPECT_FALSE(std::filesystem::exists(out / neuroevo::kFolderLockName));
  EXPECT_FALSE(neuroevo::FolderLock::holder(out));
  const neuroevo::FolderLock later(out, "neuroevo run");  // free again
}

TEST(FolderLock, ARunRefusesAFolderAnotherLiveRunIsWriting) {
  TempDir dir;
  const auto cfg = dir.write("c.yaml", kSbb);
  const auto out = dir / "busy";
  neuroevo::test::BackgroundCli busy(
      {"run", cfg.string(), "--out", out.string(), "--quiet", "--set", "algorithm.generations=100000"});
  ASSERT_TRUE(neuroevo::test::BackgroundCli::wait_until([&] {
    return std::filesystem::exists(out / "generations.csv") && neuroevo::test::csv_rows(out / "generations.csv") >= 1;
  }));
  for (const auto& args : std::vector<std::vector<std::string>>{{"run", "--resume", out.string(), "--quiet"},
                                                                {"run", cfg.string(), "--out", out.string()}}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(out.string() + " is in use: neuroevo run (process "), std::string::npos) << r.err;
  }
  ASSERT_TRUE(
      neuroevo::test::BackgroundCli::wait_until([&] { return std::filesystem::exists(out / "checkpoint.json"); }));
  busy.signal(SIGKILL);
  busy.wait();
  // A run killed outright leaves the folder free: the lock was the kernel's.
  const int at = read_json_file(out / "checkpoint.json").at("generation").get<int>();
  const auto r = run_cli({"run", "--resume", out.string(), "--quiet", "--stop-after", std::to_string(at + 1)});
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_EQ(read_json_file(out / "checkpoint.json").at("generation").get<int>(), at + 1);
}

TEST(Runner, SigtermCheckpointsLikeCtrlCAndTheResumedRunMatches) {
  TempDir dir;
  const auto cfg = dir.write("c.yaml", kSbb);
  const std::vector<std::string> sets{"--set", "algorithm.generations=300", "--quiet"};
  std::vector<std::string> full{"run", cfg.string(), "--out", (dir / "full").string()};
  full.insert(full.end(), sets.begin(), sets.end());
  ASSERT_EQ(run_cli(full).exit_code, 0);

  const auto part = dir / "part";
  std::vector<std::string> args{"run", cfg.string(), "--out", part.string()};
  args.insert(args.end(), sets.begin(), sets.end());
  neuroevo::test::BackgroundCli run(args);
  ASSERT_TRUE(neuroevo::test::BackgroundCli::wait_until([&] {
    return std::filesystem::exists(part / "generations.csv") && neuroevo::test::csv_rows(part / "generations.csv") >= 2;
  }));
  run.signal(SIGTERM);
  ASSERT_EQ(run.wait(), 130);
  EXPECT_FALSE(std::filesystem::exists(part / "summary.json"));
  const int stopped_at = read_json_file(part / "checkpoint.json").at("generation").get<int>();
  EXPECT_GT(stopped_at, 0);
  EXPECT_LT(stopped_at, 300);
  EXPECT_EQ(neuroevo::test::csv_rows(part / "generations.csv"), static_cast<std::size_t>(stopped_at));
  ASSERT_EQ(run_cli({"run", "--resume", part.string(), "--quiet"}).exit_code, 0);
  EXPECT_EQ(neuroevo::test::comparable_summary(dir / "full"), neuroevo::test::comparable_summary(part));
  EXPECT_EQ(slurp(dir / "full" / "champion.json"), slurp(part / "champion.json"));
}

namespace {

// A run stopped at generation 5 (checkpoint written), in `dir`; returns the checkpoint's bytes.
std::string stopped_run(const std::filesystem::path& cfg, const std::filesystem::path& dir) {
  const auto r = run_cli({"run", cfg.string(), "--out", dir.string(), "--quiet", "--stop-after", "5"});
  EXPECT_EQ(r.exit_code, 130) << r.err;
  return slurp(dir / "checkpoint.json");
}

// The resumed run could not write its next checkpoint: it says which file and why, and the folder holds what it
// held at the last good checkpoint (no summary, no temporary file, the old checkpoint intact and resumable).
void expect_failed_write(const neuroevo::test::CliResult& r, const std::filesystem::path& dir,
                         const std::string& checkpoint, const std::string& reason) {
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot write " + (dir / "checkpoint.json").string() + ": " + reason), std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(dir / "checkpoint.json"), checkpoint);
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json"));
  EXPECT_EQ(leftovers(dir), std::vector<std::string>{});
}

}  // namespace

TEST(Runner, AWritePastAFileSizeLimitLeavesTheLastCheckpoint) {
  TempDir dir;
  const auto cfg = dir.write("c.yaml", kSbb);
  const auto out = dir / "run";
  const std::string checkpoint = stopped_run(cfg, out);
  // A limit (ulimit -f, KiB) below the checkpoint's size but above every other file the run writes before it.
  const auto limit = checkpoint.size() / 1024 / 2;
  ASSERT_GT(limit, 8u);
  const auto r =
      neuroevo::test::run_cli_with({"bash", "-c", "ulimit -f " + std::to_string(limit) + " && exec \"$@\"", "bash"},
                                   {"run", "--resume", out.string(), "--quiet"});
  expect_failed_write(r, out, checkpoint, "File too large");
  // Once there is room, the run continues from that checkpoint to the same result as an uninterrupted one.
  ASSERT_EQ(run_cli({"run", "--resume", out.string(), "--quiet"}).exit_code, 0);
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "full").string(), "--quiet"}).exit_code, 0);
  EXPECT_EQ(neuroevo::test::comparable_summary(dir / "full"), neuroevo::test::comparable_summary(out));
}

TEST(Runner, AFullDiskLeavesTheLastCheckpoint) {
  TempDir dir;
  const auto cfg = dir.write("c.yaml", kSbb);
  const auto staged = dir / "staged";
  const std::string checkpoint = stopped_run(cfg, staged);
  // A tmpfs with room for the run folder as it is plus half a checkpoint: the next checkpoint cannot be written.
  const auto mnt = dir / "small";
  std::filesystem::create_directories(mnt);
  std::uintmax_t pages = 4;  // slack for the rows appended to generations.csv
  for (const auto& e : std::filesystem::directory_iterator(staged)) pages += (e.file_size() + 4095) / 4096;
  pages += (checkpoint.size() / 2) / 4096;
  const std::string size = "size=" + std::to_string(pages * 4) + "k";
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, size.c_str()) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno)
                 << "); the file-size limit test covers a failing write";
  struct Unmount {
    std::filesystem::path at;
    ~Unmount() { ::umount(at.c_str()); }
  } const unmount{mnt};
  const auto out = mnt / "run";
  std::filesystem::copy(staged, out);
  const auto r = run_cli({"run", "--resume", out.string(), "--quiet"});
  expect_failed_write(r, out, checkpoint, "No space left on device");
}
