// The Cluster over MPI (built when CMake finds MPI: NEUROEVO_MPI=AUTO|ON). MPI is initialized only in a process an
// MPI starter launched (mpirun, srun: their environment variables say so), with MPI_THREAD_FUNNELED: only the main
// thread calls MPI, between the evaluation phases that use TBB threads.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include <fmt/format.h>

#include "neuroevo/host/cluster.hpp"

namespace neuroevo {

namespace {

bool launched_by_mpi_starter() {
  const char* no_mpi = std::getenv("NEUROEVO_NO_MPI");
  if (no_mpi != nullptr && *no_mpi != '\0' && std::string(no_mpi) != "0") return false;
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) {
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(rc, text, &length);
    throw std::runtime_error(fmt::format("{}: {}", what, std::string(text, static_cast<std::size_t>(length))));
  }
}

class MpiCluster final : public Cluster {
 public:
  MpiCluster(int& argc, char**& argv) {
    int provided = 0;
    check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    if (provided < MPI_THREAD_FUNNELED) {
      MPI_Finalize();
      throw std::runtime_error("this MPI library does not support MPI_THREAD_FUNNELED");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &node_ranks_);
    MPI_Comm_free(&node);
  }
  ~MpiCluster() override { MPI_Finalize(); }
  MpiCluster(const MpiCluster&) = delete;
  MpiCluster& operator=(const MpiCluster&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int node_ranks() const override { return node_ranks_; }

  void send(int to, int tag, const std::string& bytes) override {
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw std::runtime_error(fmt::format("a message of {} bytes is too large for one MPI send", bytes.size()));
    check(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD), "MPI_Send");
  }

  ClusterMessage receive(int from) override {
    // A generation can take a few milliseconds, so the answer is awaited by polling (yielding the core) for the first
    // half millisecond, then with sleeps of at most half a millisecond: never blocked in MPI_Probe, which spins a core
    // at full speed, so that a rank waiting for the next generation leaves an oversubscribed node's cores to the
    // ranks at work.
    const auto waiting_since = std::chrono::steady_clock::now();
    auto pause = std::chrono::microseconds(20);
    for (;;) {
      if (auto m = probe(from)) return std::move(*m);
      if (std::chrono::steady_clock::now() - waiting_since < std::chrono::microseconds(500)) {
        std::this_thread::yield();
        continue;
      }
      std::this_thread::sleep_for(pause);
      pause = std::min(pause * 2, std::chrono::microseconds(500));
    }
  }

  std::optional<ClusterMessage> poll() override { return probe(-1); }

  [[noreturn]] void abort(int code) override {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);
  }

 private:
  std::optional<ClusterMessage> probe(int from) {
    int flag = 0;
    MPI_Status status;
    check(MPI_Iprobe(from < 0 ? MPI_ANY_SOURCE : from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
    if (flag == 0) return std::nullopt;
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    ClusterMessage m;
    m.source = status.MPI_SOURCE;
    m.tag = status.MPI_TAG;
    m.bytes.resize(static_cast<std::size_t>(count));
    check(
        MPI_Recv(m.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
    return m;
  }

  int rank_ = 0;
  int size_ = 1;
  int node_ranks_ = 1;
};

}  // namespace

std::unique_ptr<Cluster> join_cluster(int& argc, char**& argv) {
  if (!launched_by_mpi_starter()) return nullptr;
  auto cluster = std::make_unique<MpiCluster>(argc, argv);
  // The processes a rank starts (a study's runs, the analysis step) inherit the starter's variables but are not
  // ranks: they must not initialize MPI.
  ::setenv("NEUROEVO_NO_MPI", "1", 1);
  return cluster;
}

bool built_with_mpi() {
  return true;
}

}  // namespace neuroevo
