#include "app/run_progress.h"

#include <unistd.h>

#include <cmath>
#include <iostream>

#include "sim/world.h"

namespace swarmbt::app {

namespace {
constexpr double kEvery_s = 10.0;  // a line per 10 simulated seconds
}

RunProgress::RunProgress(std::string command, double total_s, sim::TraceSink* next)
    : command_(std::move(command)), total_s_(total_s), next_(next), tty_(isatty(STDERR_FILENO) != 0) {}

void RunProgress::begin(const sim::World& world, std::uint64_t seed) {
  if (next_) next_->begin(world, seed);
}

void RunProgress::step(const sim::World& world) {
  if (next_) next_->step(world);
  last_s_ = world.time_s();
  if (last_s_ >= shown_s_ + kEvery_s) {
    shown_s_ = std::floor(last_s_ / kEvery_s) * kEvery_s;
    show(shown_s_, false);
  }
}

void RunProgress::end(const sim::Evaluation& result) {
  if (next_) next_->end(result);
  if (tty_ || last_s_ > shown_s_) show(last_s_, true);  // the end, unless its line was just shown
}

void RunProgress::show(double t_s, bool last) {
  const std::string line = command_ + ": " + std::to_string(std::llround(t_s)) + "/" + std::to_string(std::llround(total_s_)) +
                           " s simulated";
  if (tty_)
    std::cerr << "\r" << line << (last ? "\n" : "") << std::flush;
  else
    std::cerr << line << "\n";
}

}  // namespace swarmbt::app
