#pragma once
// The MPI evaluation farm of `swarmbt evolve` (docs/cluster.md): rank 0 runs the GP, reads and
// writes the output folder and evaluates too; the other ranks only simulate what it sends.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gp/evaluation.h"
#include "gp/simulation_farm.h"

namespace swarmbt::app {

/// Whether this process was started as a rank of an MPI job (mpirun, srun): the launchers'
/// environment variables say so. Defined with and without MPI support.
bool launchedByMpi();
/// Whether this swarmbt was built with MPI.
bool builtWithMpi();

class MpiSession;

/// A command as one rank of an MPI job (docs/cluster.md): rank 0 runs `rank0` with the session
/// (it broadcasts a FarmSetup and evaluates through an MpiFarm), the others receive the setup
/// and serve simulations on `worker_threads` threads (0: one per hardware thread). A failure
/// of rank 0 ends the whole job (MPI_Abort) with its status. Without MPI support: an error.
/// `what` names the command in messages, `out_dir` the folder a stopped run can resume from.
int runAsMpiRank(const std::string& what, const std::function<int(MpiSession*)>& rank0, int worker_threads,
                 const std::string& out_dir);

#ifdef SWARMBT_WITH_MPI

/// MPI_Init_thread (only the main thread calls MPI) and MPI_Finalize.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ends every rank of the job with `code` (MPI_Abort).
  [[noreturn]] void abort(int code);

 private:
  int rank_ = 0, size_ = 1;
};

/// What a worker needs to build the fitness: sent by rank 0 once, before any simulation.
struct FarmSetup {
  std::string scenario_xml;            ///< the run's scenario (writeScenarioText)
  std::string objective;               ///< "fitness" or "task"
  std::vector<std::string> libraries;  ///< extra behaviour-library files, absolute paths
};
/// Rank 0 sends `setup`; the other ranks receive it into `setup`.
void broadcastSetup(FarmSetup& setup, const MpiSession& mpi);

/// Rank 0's side. Tasks (one simulation each) go to the ranks that ask for work, as many as
/// the asking rank has threads; rank 0's own `threads` threads take tasks from the same queue.
class MpiFarm final : public gp::SimulationFarm {
 public:
  MpiFarm(const MpiSession& mpi, gp::FitnessFunction fitness, int threads, double timeout_s);
  /// Throws std::runtime_error when a rank has held tasks for `timeout_s` without answering.
  std::vector<gp::FitnessResult> evaluate(std::span<const std::string> controllers,
                                          std::span<const std::uint64_t> seeds) override;
  /// Tells the other ranks that there is no more work (they return from serveSimulations).
  void stop();

  struct Stats {
    std::uint64_t simulations = 0;  ///< in all
    std::uint64_t remote = 0;       ///< run by the other ranks
    std::uint64_t bytes = 0;        ///< sent and received by rank 0
    double seconds = 0;             ///< spent in evaluate
  };
  /// Of the latest evaluate call, and of all of them.
  const Stats& last() const { return last_; }
  const Stats& total() const { return total_; }

 private:
  const MpiSession& mpi_;
  gp::FitnessFunction fitness_;
  int threads_;
  double timeout_s_;
  bool stopped_ = false;
  Stats last_, total_;
};

/// A worker rank's loop: simulates the tasks rank 0 sends, on `threads` threads, until rank 0
/// says stop.
void serveSimulations(const MpiSession& mpi, const gp::FitnessFunction& fitness, int threads);

#endif

}  // namespace swarmbt::app
