#include "app/mpi_farm.h"

#include <mpi.h>
#include <tinyxml2.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <exception>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "app/common.h"
#include "app/simulator_fitness.h"
#include "sim/scenario.h"

namespace swarmbt::app {
namespace {

// Messages between rank 0 and a worker, all point to point (a collective would let one hung
// rank block rank 0): rank 0 sends kJob (a go flag, 1 or 0 for stop, then the job); the
// worker sends kResults (its threads, then the results it has: task index, fitness,
// normalised, delivered; none in its first message of a job) and rank 0 answers kTasks (task
// indices, at most the worker's threads; none: the job is done for it).
constexpr int kResults = 1;
constexpr int kTasks = 2;
constexpr int kJob = 3;

using Clock = std::chrono::steady_clock;

// A job as bytes: controller count, seed count, text lengths, texts, seeds.
std::vector<char> packJob(std::span<const std::string> controllers, std::span<const std::uint64_t> seeds) {
  std::vector<std::int64_t> head{1, static_cast<std::int64_t>(controllers.size()), static_cast<std::int64_t>(seeds.size())};
  for (const std::string& c : controllers) head.push_back(static_cast<std::int64_t>(c.size()));
  std::vector<char> bytes(head.size() * sizeof(std::int64_t));
  std::memcpy(bytes.data(), head.data(), bytes.size());
  for (const std::string& c : controllers) bytes.insert(bytes.end(), c.begin(), c.end());
  const std::size_t at = bytes.size();
  bytes.resize(at + seeds.size() * sizeof(std::uint64_t));
  std::memcpy(bytes.data() + at, seeds.data(), seeds.size() * sizeof(std::uint64_t));
  return bytes;
}

struct Job {
  std::vector<std::unique_ptr<tinyxml2::XMLDocument>> controllers;
  std::vector<std::uint64_t> seeds;
};

Job unpackJob(const std::vector<char>& bytes) {
  std::int64_t counts[2];
  std::memcpy(counts, bytes.data() + sizeof(std::int64_t), sizeof counts);
  std::vector<std::int64_t> lengths(static_cast<std::size_t>(counts[0]));
  std::size_t at = sizeof(std::int64_t) + sizeof counts;
  std::memcpy(lengths.data(), bytes.data() + at, lengths.size() * sizeof(std::int64_t));
  at += lengths.size() * sizeof(std::int64_t);
  Job job;
  for (std::int64_t n : lengths) {
    auto doc = std::make_unique<tinyxml2::XMLDocument>();
    doc->Parse(bytes.data() + at, static_cast<std::size_t>(n));
    job.controllers.push_back(std::move(doc));
    at += static_cast<std::size_t>(n);
  }
  job.seeds.resize(static_cast<std::size_t>(counts[1]));
  std::memcpy(job.seeds.data(), bytes.data() + at, job.seeds.size() * sizeof(std::uint64_t));
  return job;
}

// MPI_Probe without the busy wait of Open MPI's blocking calls: a waiting rank sleeps, so it
// leaves its core to the simulations of the ranks that share it.
void waitFor(int source, int tag, MPI_Status& status) {
  for (int flag = 0;;) {
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
    if (flag) return;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

void broadcastBytes(std::vector<char>& bytes, int root) {
  std::int64_t n = static_cast<std::int64_t>(bytes.size());
  MPI_Bcast(&n, 1, MPI_INT64_T, root, MPI_COMM_WORLD);
  bytes.resize(static_cast<std::size_t>(n));
  // MPI counts are int: send in pieces of 1 GiB at most.
  for (std::size_t at = 0; at < bytes.size(); at += 1u << 30)
    MPI_Bcast(bytes.data() + at, static_cast<int>(std::min<std::size_t>(bytes.size() - at, 1u << 30)), MPI_CHAR, root,
              MPI_COMM_WORLD);
}

}  // namespace

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

void broadcastSetup(FarmSetup& setup, const MpiSession& mpi) {
  std::string text;
  if (mpi.rank() == 0) {
    text = setup.objective + '\n';
    for (const std::string& l : setup.libraries) text += l + '\n';
    text += '\n' + setup.scenario_xml;
  }
  std::vector<char> bytes(text.begin(), text.end());
  broadcastBytes(bytes, 0);
  if (mpi.rank() == 0) return;
  text.assign(bytes.begin(), bytes.end());
  std::size_t at = text.find('\n');
  setup.objective = text.substr(0, at);
  setup.libraries.clear();
  for (std::size_t next; (next = text.find('\n', at + 1)) != at + 1; at = next) setup.libraries.push_back(text.substr(at + 1, next - at - 1));
  setup.scenario_xml = text.substr(at + 2);
}

MpiFarm::MpiFarm(const MpiSession& mpi, gp::FitnessFunction fitness, int threads, double timeout_s)
    : mpi_(mpi), fitness_(std::move(fitness)), threads_(std::max(1, threads)), timeout_s_(timeout_s) {}

std::vector<gp::FitnessResult> MpiFarm::evaluate(std::span<const std::string> controllers,
                                                 std::span<const std::uint64_t> seeds) {
  const auto start = Clock::now();
  last_ = Stats{};
  const std::vector<char> bytes = packJob(controllers, seeds);
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("a generation's controllers exceed 2 GiB: too large for one MPI message");
  std::vector<MPI_Request> sends(static_cast<std::size_t>(mpi_.size() - 1));
  for (int w = 1; w < mpi_.size(); ++w)
    MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, w, kJob, MPI_COMM_WORLD, &sends[static_cast<std::size_t>(w - 1)]);
  last_.bytes += bytes.size() * static_cast<std::uint64_t>(mpi_.size() - 1);

  // Rank 0's own documents for its threads.
  std::vector<tinyxml2::XMLDocument> docs(controllers.size());
  for (std::size_t c = 0; c < controllers.size(); ++c) docs[c].Parse(controllers[c].data(), controllers[c].size());

  const std::size_t tasks = controllers.size() * seeds.size();
  std::vector<gp::FitnessResult> results(tasks);
  std::mutex queue;
  std::size_t next = 0;
  auto take = [&]() -> std::optional<std::size_t> {
    std::lock_guard lock(queue);
    if (next >= tasks) return std::nullopt;
    return next++;
  };
  std::atomic<bool> abandon{false};
  std::exception_ptr failure;
  std::vector<std::thread> local;
  for (int k = 0; k < threads_; ++k)
    local.emplace_back([&] {
      while (!abandon) {
        const auto t = take();
        if (!t) return;
        try {
          results[*t] = fitness_(*docs[*t / seeds.size()].RootElement(), seeds[*t % seeds.size()]);
        } catch (...) {
          std::lock_guard lock(queue);
          if (!failure) failure = std::current_exception();
          abandon = true;
        }
      }
    });
  auto joinLocal = [&] {
    for (auto& t : local) t.join();
    local.clear();
  };

  // Serve the other ranks until each has been told that the job is done.
  const int workers = mpi_.size() - 1;
  std::vector<int> holding(static_cast<std::size_t>(mpi_.size()), 0);
  std::vector<bool> done(static_cast<std::size_t>(mpi_.size()), false);
  std::vector<Clock::time_point> heard(static_cast<std::size_t>(mpi_.size()), Clock::now());
  int released = 0;
  std::vector<double> message;
  while (released < workers) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kResults, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      const auto now = Clock::now();
      // A rank that owes an answer (results, or its first request of the job) for too long hangs.
      for (int w = 1; w < mpi_.size(); ++w)
        if (!done[static_cast<std::size_t>(w)] &&
            std::chrono::duration<double>(now - heard[static_cast<std::size_t>(w)]).count() > timeout_s_) {
          abandon = true;
          joinLocal();
          throw std::runtime_error("MPI rank " + std::to_string(w) + " has not answered for " +
                                   std::to_string(static_cast<int>(timeout_s_)) + " s (holding " +
                                   std::to_string(holding[static_cast<std::size_t>(w)]) +
                                   " simulations); the finished generations are saved: continue with --resume");
        }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    int count = 0;
    MPI_Get_count(&status, MPI_DOUBLE, &count);
    message.resize(static_cast<std::size_t>(count));
    MPI_Recv(message.data(), count, MPI_DOUBLE, status.MPI_SOURCE, kResults, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const std::size_t w = static_cast<std::size_t>(status.MPI_SOURCE);
    heard[w] = Clock::now();
    last_.bytes += static_cast<std::uint64_t>(count) * sizeof(double);
    const int capacity = static_cast<int>(message[0]);
    const std::size_t got = static_cast<std::size_t>(message[1]);
    for (std::size_t r = 0; r < got; ++r) {
      const double* e = &message[2 + 4 * r];
      results[static_cast<std::size_t>(e[0])] = {e[1], e[2], e[3]};
    }
    holding[w] -= static_cast<int>(got);
    last_.remote += got;
    std::vector<std::int64_t> give;
    if (!abandon)
      for (int k = 0; k < capacity; ++k)
        if (const auto t = take()) give.push_back(static_cast<std::int64_t>(*t));
    holding[w] += static_cast<int>(give.size());
    MPI_Send(give.data(), static_cast<int>(give.size()), MPI_INT64_T, status.MPI_SOURCE, kTasks, MPI_COMM_WORLD);
    last_.bytes += give.size() * sizeof(std::int64_t);
    if (give.empty()) {
      ++released;
      done[w] = true;
    }
  }
  joinLocal();
  MPI_Waitall(static_cast<int>(sends.size()), sends.data(), MPI_STATUSES_IGNORE);  // every worker has the job
  if (failure) std::rethrow_exception(failure);
  last_.simulations = tasks;
  last_.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  total_.simulations += last_.simulations;
  total_.remote += last_.remote;
  total_.bytes += last_.bytes;
  total_.seconds += last_.seconds;
  return results;
}

void MpiFarm::stop() {
  if (stopped_) return;
  stopped_ = true;
  const std::int64_t go = 0;
  for (int w = 1; w < mpi_.size(); ++w) MPI_Send(&go, 1, MPI_INT64_T, w, kJob, MPI_COMM_WORLD);
}

void serveSimulations(const MpiSession&, const gp::FitnessFunction& fitness, int threads) {
  threads = std::max(1, threads);
  std::vector<char> bytes;
  for (;;) {
    MPI_Status probe;
    waitFor(0, kJob, probe);
    int size = 0;
    MPI_Get_count(&probe, MPI_CHAR, &size);
    bytes.resize(static_cast<std::size_t>(size));
    MPI_Recv(bytes.data(), size, MPI_CHAR, 0, kJob, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    std::int64_t go = 0;
    std::memcpy(&go, bytes.data(), sizeof go);
    if (go == 0) return;
    const Job job = unpackJob(bytes);
    std::vector<double> message{static_cast<double>(threads), 0.0};
    std::vector<std::int64_t> tasks;
    for (;;) {
      MPI_Send(message.data(), static_cast<int>(message.size()), MPI_DOUBLE, 0, kResults, MPI_COMM_WORLD);
      MPI_Status status;
      waitFor(0, kTasks, status);
      int count = 0;
      MPI_Get_count(&status, MPI_INT64_T, &count);
      tasks.resize(static_cast<std::size_t>(count));
      MPI_Recv(tasks.data(), count, MPI_INT64_T, 0, kTasks, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (tasks.empty()) break;
      // One thread per task; a failing simulation answers NaN, which rank 0 reports.
      std::vector<gp::FitnessResult> done(tasks.size());
      auto run = [&](std::size_t k) {
        const std::size_t t = static_cast<std::size_t>(tasks[k]);
        try {
          done[k] = fitness(*job.controllers[t / job.seeds.size()]->RootElement(), job.seeds[t % job.seeds.size()]);
        } catch (...) {
          done[k] = {std::nan(""), std::nan(""), 0.0};
        }
      };
      std::vector<std::thread> pool;
      for (std::size_t k = 1; k < tasks.size(); ++k) pool.emplace_back(run, k);
      run(0);
      for (auto& t : pool) t.join();
      message.assign({static_cast<double>(threads), static_cast<double>(tasks.size())});
      for (std::size_t k = 0; k < tasks.size(); ++k)
        message.insert(message.end(), {static_cast<double>(tasks[k]), done[k].fitness, done[k].normalised, done[k].delivered});
    }
  }
}

namespace {
const char* gStoppedMessage = nullptr;  // what rank 0 prints when the launcher stops the job

extern "C" void onTerminate(int) {
  if (gStoppedMessage) {
    const ssize_t ignored = ::write(2, gStoppedMessage, std::strlen(gStoppedMessage));
    (void)ignored;
  }
  ::_exit(1);
}
}  // namespace

int runAsMpiRank(const std::string& what, const std::function<int(MpiSession*)>& rank0, int worker_threads,
                 const std::string& out_dir) {
  MpiSession mpi;
  if (mpi.rank() == 0) {
    // When a rank dies, the launcher stops the others with SIGTERM: say what it means.
    static std::string message;
    message = "swarmbt " + what + ": the MPI job was stopped (a rank died, or the launcher was interrupted); " +
              "every finished generation is saved in " + out_dir + ": continue with --resume\n";
    gStoppedMessage = message.c_str();
    std::signal(SIGTERM, onTerminate);
    const int status = rank0(&mpi);
    if (status != 0) mpi.abort(status);  // the others may be waiting for work
    return 0;
  }
  FarmSetup setup;
  broadcastSetup(setup, mpi);
  bt::Diagnostics problems;
  auto library = loadLibrary(setup.libraries);
  std::optional<sim::Scenario> scenario;
  std::optional<gp::FitnessFunction> fitness;
  if (library) scenario = sim::readScenarioText(setup.scenario_xml, "<scenario from rank 0>", problems);
  if (scenario)
    fitness = simulatorFitness(*scenario, std::make_shared<const xml::BehaviourLibrary>(std::move(*library)),
                               setup.objective, problems);
  if (!fitness) {
    printDiagnostics(problems);
    std::cerr << "swarmbt " << what << ": MPI rank " << mpi.rank() << " cannot build the simulator\n";
    mpi.abort(1);
  }
  const int threads = worker_threads > 0 ? worker_threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  serveSimulations(mpi, *fitness, threads);
  return 0;
}

}  // namespace swarmbt::app
