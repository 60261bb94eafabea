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
// worker sends kResults messages, each a head {tasks asked for, results carried, kind} and
// the results (task index, size, bytes). Rank 0 answers every message that asks for tasks
// with kTasks (task indices, at most as many as asked for) and none that only carries results.
// The worker asks for its next tasks before it runs its current ones (kPrefetch), so that it
// never waits for rank 0 between tasks. Rank 0 answers a prefetch only while more tasks are
// left than all ranks have threads, so that the last tasks of a job go to whoever is free;
// an empty answer to a prefetch means "not now", and the worker asks again (kRequest) when
// its tasks are done. An empty answer to a kRequest means the job is done for it.
constexpr int kResults = 1;
constexpr int kTasks = 2;
constexpr int kJob = 3;
constexpr std::int64_t kRequest = 0;
constexpr std::int64_t kPrefetch = 1;
constexpr std::size_t kHeadBytes = 3 * sizeof(std::int64_t);

using Clock = std::chrono::steady_clock;

// A job as bytes: controller count, seed count, text lengths, texts, seeds.
std::vector<char> packJob(std::span<const std::string> controllers, std::span<const std::uint64_t> seeds) {
  std::vector<std::int64_t> head{static_cast<std::int64_t>(controllers.size()), static_cast<std::int64_t>(seeds.size())};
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
  std::memcpy(counts, bytes.data(), sizeof counts);
  std::vector<std::int64_t> lengths(static_cast<std::size_t>(counts[0]));
  std::size_t at = sizeof counts;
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

int hardwareThreadsOr(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// The next message with `tag` from rank 0, into `into` (resized to it).
template <class T>
void receiveFromRoot(int tag, MPI_Datatype type, std::vector<T>& into) {
  MPI_Status status;
  waitFor(0, tag, status);
  int count = 0;
  MPI_Get_count(&status, type, &count);
  into.resize(static_cast<std::size_t>(count));
  MPI_Recv(into.data(), count, type, 0, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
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

MpiJobs::MpiJobs(const MpiSession& mpi, int threads, double timeout_s)
    : mpi_(mpi), threads_(std::max(1, threads)), timeout_s_(timeout_s) {}

std::vector<std::string> MpiJobs::run(const std::vector<char>& payload, std::size_t tasks, const TaskFunction& local) {
  const auto start = Clock::now();
  last_ = Stats{};
  std::vector<char> job(sizeof(std::int64_t));
  const std::int64_t go = 1;
  std::memcpy(job.data(), &go, sizeof go);
  job.insert(job.end(), payload.begin(), payload.end());
  if (job.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("a job of more than 2 GiB is too large for one MPI message");
  std::vector<MPI_Request> sends(static_cast<std::size_t>(mpi_.size() - 1));
  for (int w = 1; w < mpi_.size(); ++w)
    MPI_Isend(job.data(), static_cast<int>(job.size()), MPI_CHAR, w, kJob, MPI_COMM_WORLD, &sends[static_cast<std::size_t>(w - 1)]);
  last_.bytes += job.size() * static_cast<std::uint64_t>(mpi_.size() - 1);

  std::vector<std::string> results(tasks);
  std::mutex queue;
  std::size_t next = 0;
  auto take = [&]() -> std::optional<std::size_t> {
    std::lock_guard lock(queue);
    if (next >= tasks) return std::nullopt;
    return next++;
  };
  auto tasksLeft = [&] {
    std::lock_guard lock(queue);
    return tasks - next;
  };
  std::atomic<bool> abandon{false};
  std::exception_ptr failure;
  std::vector<std::thread> locals;
  for (int k = 0; k < threads_; ++k)
    locals.emplace_back([&] {
      while (!abandon) {
        const auto t = take();
        if (!t) return;
        try {
          results[*t] = local(*t);
        } catch (...) {
          std::lock_guard lock(queue);
          if (!failure) failure = std::current_exception();
          abandon = true;
        }
      }
    });
  auto joinLocals = [&] {
    for (auto& t : locals) t.join();
    locals.clear();
  };

  // Serve the other ranks until each has been told that the job is done.
  const std::size_t ranks = static_cast<std::size_t>(mpi_.size());
  std::vector<int> holding(ranks, 0);
  std::vector<bool> done(ranks, false);  // told that the job is done for it
  std::vector<bool> released(ranks, false);  // and holds no task: nothing more comes from it
  std::vector<std::int64_t> workerThreads(ranks, 1);
  std::vector<Clock::time_point> heard(ranks, Clock::now());
  std::size_t left = ranks - 1;
  std::vector<char> message;
  // Rank 0's threads simulate meanwhile: poll less often the longer nothing comes (20 µs up to
  // 2 ms: little CPU taken from them; a worker has its next tasks while it waits for an answer,
  // so it does not wait for the answer but for its own simulations).
  auto pause = std::chrono::microseconds(20);
  while (left > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kResults, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      // A rank that owes an answer (results, or its first request of the job) for too long hangs.
      const auto now = Clock::now();
      for (std::size_t w = 1; w < ranks; ++w)
        if (!released[w] && std::chrono::duration<double>(now - heard[w]).count() > timeout_s_) {
          abandon = true;
          joinLocals();
          throw std::runtime_error("MPI rank " + std::to_string(w) + " has not answered for " +
                                   std::to_string(static_cast<int>(timeout_s_)) + " s (holding " +
                                   std::to_string(holding[w]) + " simulations)");
        }
      std::this_thread::sleep_for(pause);
      pause = std::min(2 * pause, std::chrono::microseconds(2000));
      continue;
    }
    pause = std::chrono::microseconds(20);
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    message.resize(static_cast<std::size_t>(count));
    MPI_Recv(message.data(), count, MPI_CHAR, status.MPI_SOURCE, kResults, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const std::size_t w = static_cast<std::size_t>(status.MPI_SOURCE);
    heard[w] = Clock::now();
    last_.bytes += static_cast<std::uint64_t>(count);
    // asked, results, kind; then per result: task, size, bytes.
    std::int64_t head[3];
    std::memcpy(head, message.data(), sizeof head);
    std::size_t at = sizeof head;
    for (std::int64_t r = 0; r < head[1]; ++r) {
      std::int64_t entry[2];
      std::memcpy(entry, message.data() + at, sizeof entry);
      at += sizeof entry;
      results[static_cast<std::size_t>(entry[0])].assign(message.data() + at, static_cast<std::size_t>(entry[1]));
      at += static_cast<std::size_t>(entry[1]);
    }
    holding[w] -= static_cast<int>(head[1]);
    last_.remote += static_cast<std::uint64_t>(head[1]);
    if (head[0] > 0) {
      workerThreads[w] = head[0];
      std::int64_t threadsInAll = threads_;
      for (std::size_t r = 1; r < ranks; ++r) threadsInAll += workerThreads[r];
      const bool prefetch = head[2] == kPrefetch;
      std::vector<std::int64_t> give;
      if (!abandon && (!prefetch || tasksLeft() > static_cast<std::size_t>(threadsInAll)))
        for (std::int64_t k = 0; k < head[0]; ++k)
          if (const auto t = take()) give.push_back(static_cast<std::int64_t>(*t));
      holding[w] += static_cast<int>(give.size());
      MPI_Send(give.data(), static_cast<int>(give.size()), MPI_INT64_T, status.MPI_SOURCE, kTasks, MPI_COMM_WORLD);
      last_.bytes += give.size() * sizeof(std::int64_t);
      if (give.empty() && !prefetch) done[w] = true;
    }
    if (done[w] && holding[w] == 0 && !released[w]) {
      released[w] = true;
      --left;
    }
  }
  joinLocals();
  MPI_Waitall(static_cast<int>(sends.size()), sends.data(), MPI_STATUSES_IGNORE);  // every worker has the job
  if (failure) std::rethrow_exception(failure);
  last_.tasks = tasks;
  last_.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  total_.tasks += last_.tasks;
  total_.remote += last_.remote;
  total_.bytes += last_.bytes;
  total_.seconds += last_.seconds;
  return results;
}

void MpiJobs::stop() {
  if (stopped_) return;
  stopped_ = true;
  const std::int64_t go = 0;
  for (int w = 1; w < mpi_.size(); ++w) MPI_Send(&go, 1, MPI_INT64_T, w, kJob, MPI_COMM_WORLD);
}

void serveJobs(const MpiSession&, int threads, const std::function<TaskFunction(const std::vector<char>&)>& prepare) {
  threads = std::max(1, threads);
  std::vector<char> bytes;
  for (;;) {
    receiveFromRoot(kJob, MPI_CHAR, bytes);
    std::int64_t go = 0;
    std::memcpy(&go, bytes.data(), sizeof go);
    if (go == 0) return;
    const TaskFunction task = prepare(std::vector<char>(bytes.begin() + sizeof go, bytes.end()));
    auto ask = [&](std::int64_t kind) {
      const std::int64_t head[3] = {threads, 0, kind};
      MPI_Send(head, static_cast<int>(sizeof head), MPI_CHAR, 0, kResults, MPI_COMM_WORLD);
    };
    std::vector<char> message;
    std::vector<std::int64_t> tasks, next;
    ask(kRequest);
    receiveFromRoot(kTasks, MPI_INT64_T, tasks);
    while (!tasks.empty()) {
      ask(kPrefetch);  // the next tasks come while these run
      std::vector<std::string> done(tasks.size());
      auto runOne = [&](std::size_t k) {
        try {
          done[k] = task(static_cast<std::size_t>(tasks[k]));
        } catch (...) {
          done[k].clear();  // rank 0 reports it
        }
      };
      std::vector<std::thread> pool;
      for (std::size_t k = 1; k < tasks.size(); ++k) pool.emplace_back(runOne, k);
      runOne(0);
      for (auto& t : pool) t.join();
      const std::int64_t head[3] = {0, static_cast<std::int64_t>(tasks.size()), kRequest};  // results only
      message.assign(reinterpret_cast<const char*>(head), reinterpret_cast<const char*>(head) + kHeadBytes);
      for (std::size_t k = 0; k < tasks.size(); ++k) {
        const std::int64_t entry[2] = {tasks[k], static_cast<std::int64_t>(done[k].size())};
        const char* e = reinterpret_cast<const char*>(entry);
        message.insert(message.end(), e, e + sizeof entry);
        message.insert(message.end(), done[k].begin(), done[k].end());
      }
      MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kResults, MPI_COMM_WORLD);
      receiveFromRoot(kTasks, MPI_INT64_T, next);  // the answer to the prefetch
      if (next.empty()) {  // "not now": ask again, now that this rank is free
        ask(kRequest);
        receiveFromRoot(kTasks, MPI_INT64_T, next);
      }
      tasks.swap(next);
    }
  }
}

namespace {
std::string packFitness(const gp::FitnessResult& r) {
  const double v[3] = {r.fitness, r.normalised, r.delivered};
  return std::string(reinterpret_cast<const char*>(v), sizeof v);
}
}  // namespace

MpiFarm::MpiFarm(const MpiSession& mpi, gp::FitnessFunction fitness, int threads, double timeout_s)
    : jobs_(mpi, threads, timeout_s), fitness_(std::move(fitness)) {}

std::vector<gp::FitnessResult> MpiFarm::evaluate(std::span<const std::string> controllers,
                                                 std::span<const std::uint64_t> seeds) {
  std::vector<tinyxml2::XMLDocument> docs(controllers.size());
  for (std::size_t c = 0; c < controllers.size(); ++c) docs[c].Parse(controllers[c].data(), controllers[c].size());
  std::vector<std::string> bytes;
  try {
    bytes = jobs_.run(packJob(controllers, seeds), controllers.size() * seeds.size(), [&](std::size_t t) {
      return packFitness(fitness_(*docs[t / seeds.size()].RootElement(), seeds[t % seeds.size()]));
    });
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + "; the finished generations are saved: continue with --resume");
  }
  std::vector<gp::FitnessResult> results(bytes.size());
  for (std::size_t t = 0; t < bytes.size(); ++t) {
    if (bytes[t].size() != 3 * sizeof(double)) throw std::runtime_error("an MPI rank could not run a simulation");
    double v[3];
    std::memcpy(v, bytes[t].data(), sizeof v);
    results[t] = {v[0], v[1], v[2]};
  }
  return results;
}

void serveSimulations(const MpiSession& mpi, const gp::FitnessFunction& fitness, int threads) {
  std::shared_ptr<Job> job;
  serveJobs(mpi, threads, [&](const std::vector<char>& payload) -> TaskFunction {
    job = std::make_shared<Job>(unpackJob(payload));
    return [job, &fitness](std::size_t t) {
      return packFitness(fitness(*job->controllers[t / job->seeds.size()]->RootElement(), job->seeds[t % job->seeds.size()]));
    };
  });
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

int runAsMpiRank(const std::string&, const std::function<int(MpiSession*)>& rank0,
                 const std::function<int(MpiSession*)>& worker, const std::string& stopped) {
  MpiSession mpi;
  if (mpi.rank() == 0) {
    // When a rank dies, the launcher stops the others with SIGTERM: say what it means.
    static std::string message;
    message = stopped + "\n";
    gStoppedMessage = message.c_str();
    std::signal(SIGTERM, onTerminate);
  }
  const int status = mpi.rank() == 0 ? rank0(&mpi) : worker(&mpi);
  if (status != 0) mpi.abort(status);  // the others may be waiting for work
  return 0;
}

int serveEvolution(MpiSession* mpi, int worker_threads) {
  FarmSetup setup;
  broadcastSetup(setup, *mpi);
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
    std::cerr << "swarmbt evolve: MPI rank " << mpi->rank() << " cannot build the simulator\n";
    return 1;
  }
  serveSimulations(*mpi, *fitness, hardwareThreadsOr(worker_threads));
  return 0;
}

}  // namespace swarmbt::app
