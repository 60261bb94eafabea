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
/// The rank the launcher gave this process (OMPI_COMM_WORLD_RANK, PMI_RANK or PMIX_RANK), or
/// −1 when it was not started by one (or the variable is not a rank).
int launcherRank();
/// Whether this swarmbt was built with MPI.
bool builtWithMpi();

class MpiSession;

/// A command as one rank of an MPI job (docs/cluster.md): rank 0 runs `rank0`, the others
/// `worker` (both get the session). A non-zero status of either ends the whole job
/// (MPI_Abort) with it. `what` names the command in messages; `stopped` is what rank 0 says
/// when the launcher stops the job (a rank died). Without MPI support: an error.
int runAsMpiRank(const std::string& what, const std::function<int(MpiSession*)>& rank0,
                 const std::function<int(MpiSession*)>& worker, const std::string& stopped);
/// The worker side of `swarmbt evolve`: receives the FarmSetup, builds the simulator's fitness
/// and serves MpiFarm's jobs on `threads` threads (0: one per hardware thread).
int serveEvolution(MpiSession* mpi, int threads);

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

/// One task of a job: its index in, its result out (any bytes).
using TaskFunction = std::function<std::string(std::size_t task)>;

/// Rank 0's side of jobs of independent tasks. A job's `payload` goes to every other rank;
/// its tasks (one simulation each) go to the ranks that ask for work, as many as the asking
/// rank has threads; rank 0's own `threads` threads run tasks from the same queue.
class MpiJobs {
 public:
  MpiJobs(const MpiSession& mpi, int threads, double timeout_s);
  /// The results of tasks 0..tasks−1, in task order; `local` runs a task on rank 0. Throws
  /// std::runtime_error when a rank has owed an answer for `timeout_s`, and rethrows what
  /// `local` throws; a task a worker could not run comes back empty.
  std::vector<std::string> run(const std::vector<char>& payload, std::size_t tasks, const TaskFunction& local);
  /// Tells the other ranks that there is no more work (they return from serveJobs).
  void stop();

  struct Stats {
    std::uint64_t tasks = 0;   ///< in all
    std::uint64_t remote = 0;  ///< run by the other ranks
    std::uint64_t bytes = 0;   ///< sent and received by rank 0
    double seconds = 0;        ///< spent in run
  };
  /// Of the latest run call, and of all of them.
  const Stats& last() const { return last_; }
  const Stats& total() const { return total_; }
  const MpiSession& session() const { return mpi_; }

 private:
  const MpiSession& mpi_;
  int threads_;
  double timeout_s_;
  bool stopped_ = false;
  Stats last_, total_;
};

/// A worker rank's loop: for each job, `prepare(payload)` gives the function that runs one of
/// its tasks; tasks run on `threads` threads; returns when rank 0 says stop. A task that
/// throws answers an empty result.
void serveJobs(const MpiSession& mpi, int threads, const std::function<TaskFunction(const std::vector<char>&)>& prepare);

/// The GP's simulations as MPI jobs: a job per evaluation, its payload the distinct framed
/// controllers and the seeds.
class MpiFarm final : public gp::SimulationFarm {
 public:
  MpiFarm(const MpiSession& mpi, gp::FitnessFunction fitness, int threads, double timeout_s);
  std::vector<gp::FitnessResult> evaluate(std::span<const std::string> controllers,
                                          std::span<const std::uint64_t> seeds) override;
  void stop() { jobs_.stop(); }
  const MpiJobs::Stats& last() const { return jobs_.last(); }

 private:
  MpiJobs jobs_;
  gp::FitnessFunction fitness_;
};

/// A worker rank of `swarmbt evolve`: serves MpiFarm's jobs with `fitness`.
void serveSimulations(const MpiSession& mpi, const gp::FitnessFunction& fitness, int threads);

#endif

}  // namespace swarmbt::app
