// Noise and faults of World (docs/noise.md): noisy distance sensors and cameras, noisy motors,
// messages that are lost or late and the negotiation that stays safe with them, and robots
// that fail. None of it runs, and no draw is made, when the scenario has no noise.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "sim/kinematics.h"
#include "sim/world.h"

namespace swarmbt::sim {

void World::setUpNoise(std::uint64_t seed) {
  const NoiseModel& noise = scenario_.noise;
  const std::size_t n = robots_.size();
  noisySensing_ = noise.sensing();
  noisyMotors_ = noise.motors();
  imperfectMessages_ = noise.messages() || scenario_.failures.any();
  auto streams = [&](std::vector<NoiseDraws>& draws, std::uint64_t kind) {
    draws.clear();
    for (std::size_t i = 0; i < n; ++i) draws.emplace_back(noiseSeed(seed, 3 * i + kind));
  };
  if (noisySensing_) streams(senseDraws_, 0);
  if (noisyMotors_) streams(motorDraws_, 1);
  if (imperfectMessages_) {
    streams(messageDraws_, 2);
    channel_.reset(n);
    sent_.assign(n, Message{});
  }
  if (scenario_.failures.any()) {
    failed_.assign(n, 0);
    failAt_.assign(n, -1);
    failureDraws_ = NoiseDraws(noiseSeed(seed, kFailureStream));
  }
}

void World::scheduleFailures() {
  if (failed_.empty()) return;
  const FailureModel& f = scenario_.failures;
  const std::size_t n = robots_.size();
  // Which robots: the first k of a random permutation (a partial Fisher-Yates shuffle).
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  const std::size_t k = std::min(static_cast<std::size_t>(f.robots), n);
  const long first = std::lround(f.from_s * kControlRate_hz);
  const long end = f.to_s < 0 ? scenario_.controlSteps() : std::lround(f.to_s * kControlRate_hz);
  const long last = std::max(first, end - 1);
  std::fill(failAt_.begin(), failAt_.end(), -1);
  for (std::size_t q = 0; q < k; ++q) {
    const auto pick = static_cast<std::size_t>(failureDraws_.uniformInt(static_cast<std::int64_t>(q), static_cast<std::int64_t>(n - 1)));
    std::swap(order[q], order[pick]);
    failAt_[order[q]] = scoreStart_ + failureDraws_.uniformInt(first, last);
  }
}

void World::updateFailures() {
  for (std::size_t i = 0; i < robots_.size(); ++i)
    if (failAt_[i] >= 0 && steps_ >= failAt_[i]) failed_[i] = 1;
}

void World::perturbProximity(std::size_t i) {
  // Noise on the distance a sensor measures: a sensor that sees nothing reads 0 still.
  for (double& reading : robots_[i].percept.proximity)
    if (reading != 0.0) reading = std::clamp(reading + senseDraws_[i].normal(scenario_.noise.proximity), 0.0, 1.0);
}

bool World::perceive(std::size_t i, bt::Vec2& offset) {
  const NoiseModel& noise = scenario_.noise;
  NoiseDraws& draws = senseDraws_[i];
  if (draws.chance(noise.miss)) return false;
  if (noise.range_m > 0 || noise.bearing_rad > 0) {
    const double range = std::max(fastLength(offset) + draws.normal(noise.range_m), 0.0);
    offset = bt::Vec2::polar(range, offset.angle() + draws.normal(noise.bearing_rad));
  }
  return true;
}

void World::senseNeighboursNoisy(std::size_t i, const Rotation& toHeading) {
  Robot& r = robots_[i];
  const RobotState& s = r.state;
  Percept& p = r.percept;
  // The messages of the previous step that arrived: sender, its l and g.
  struct Heard {
    std::uint32_t from;
    int load, group;
  };
  std::vector<Heard> heard;
  if (imperfectMessages_) {
    for (const MessageChannel::Received& m : channel_.inbox(i)) heard.push_back({m.from, m.message.load, m.message.group});
  } else {
    for (const std::uint32_t j : heard_.of(i)) heard.push_back({j, robots_[j].messageLoad, robots_[j].state.group});
  }
  p.neighbours = 0;
  p.recruiters = 0;
  p.porters = 0;
  if (s.group > 0)
    for (const Heard& h : heard)
      if (h.group == s.group) ++p.porters;
  bt::Vec2 attr, recr;
  auto h = heard.begin();  // both lists ascend: walk them together
  for (const std::uint32_t j : near_.of(i)) {
    bt::Vec2 d = positions_[j] - s.position_m;
    if (noisySensing_ && !perceive(i, d)) continue;  // a missed robot is neither counted nor recruits
    const double range = fastLength(d);
    const bt::Vec2 term = range > 0 ? (1.0 / (1.0 + range)) * (1.0 / range) * d : bt::Vec2{};
    ++p.neighbours;
    attr = attr + term;
    while (h != heard.end() && h->from < j) ++h;
    if (h != heard.end() && h->from == j && h->load != 0 && h->group == 0) {
      ++p.recruiters;
      recr = recr + term;
    }
  }
  p.vattr = p.neighbours > 0 ? toHeading(attr) : bt::Vec2{1.0, 0.0};
  p.vrecr = p.recruiters > 0 ? toHeading(recr) : bt::Vec2{1.0, 0.0};
}

void World::communicateImperfect() {
  const std::size_t n = robots_.size();
  const NoiseModel& noise = scenario_.noise;
  std::vector<unsigned char> silent = failed_;
  silent.resize(n, 0);
  channel_.receive(near_, silent, noise.loss, noise.delay, messageDraws_);

  std::vector<unsigned char>& flooded = flooded_;
  flooded.assign(n, 0);
  if (anyFloodedLoad_)
    for (std::size_t i = 0; i < n; ++i) flooded[i] = !failed(i) && agreesByFlooding(i) ? 1 : 0;

  // Group ids as in World::communicate, from the messages that arrived (fresh or late); a
  // failed robot has none unless it holds a load.
  std::vector<int> group(n);
  for (std::size_t i = 0; i < n; ++i) {
    const RobotState& s = robots_[i].state;
    group[i] = s.group;
    if (failed(i)) {
      if (!s.platform_up) group[i] = 0;
      continue;
    }
    if (s.platform_up || flooded[i]) continue;
    const int l = s.load_seen;
    int count = 0;
    if (l != 0) {
      count = 1;
      for (const MessageChannel::Received& m : channel_.inbox(i))
        if ((m.fresh ? robots_[m.from].state.load_seen : m.message.load) == l) ++count;
    }
    group[i] = directGroup(s.group, l, count, robots_[i].multiplicity);
  }
  for (std::size_t i = 0; i < n; ++i) robots_[i].state.group = group[i];
  if (anyFloodedLoad_) agreeByFlooding(flooded, [this](std::size_t i) { return channel_.freshFrom(i); });

  // Safe negotiation (docs/noise.md): a robot of a group acts on the group's command only when
  // this step's votes of all m members arrived; it sums them in ascending robot order, so that
  // every member that acts has the same bits. Otherwise it holds still.
  for (std::size_t i = 0; i < n; ++i) {
    if (flooded[i]) continue;
    RobotState& s = robots_[i].state;
    if (failed(i)) {
      s.pgoal = 0.0;
      s.vgoal = {};
      continue;
    }
    if (s.group == 0) {
      s.pgoal = s.pvote;
      s.vgoal = s.pvote != 0.0 ? bt::Vec2{} : s.vvote;
      continue;
    }
    const int m = s.platform_up ? loads_[static_cast<std::size_t>(s.carrying)].state.geometry.porters
                                : robots_[i].multiplicity;
    int members = 1;
    for (const std::uint32_t j : channel_.freshFrom(i))
      if (robots_[j].state.group == s.group) ++members;
    if (members < m) {
      s.pgoal = 0.0;
      s.vgoal = {};
      continue;
    }
    double p = 0.0;
    bt::Vec2 v;
    bool self = false;
    for (const std::uint32_t j : channel_.freshFrom(i)) {
      if (robots_[j].state.group != s.group) continue;
      if (!self && j > i) {
        p += s.pvote;
        v = v + s.vvote;
        self = true;
      }
      p += robots_[j].state.pvote;
      v = v + robots_[j].state.vvote;
    }
    if (!self) {
      p += s.pvote;
      v = v + s.vvote;
    }
    s.pgoal = p;
    s.vgoal = p != 0.0 ? bt::Vec2{} : v;
  }

  for (std::size_t i = 0; i < n; ++i) {
    Robot& r = robots_[i];
    sent_[i] = {r.state.load_seen, r.state.group, r.state.pvote, r.state.vvote};
    r.messageLoad = r.state.load_seen;
  }
  channel_.send(sent_);
}

bt::Vec2 World::noisyTarget(std::size_t i, bt::Vec2 target_mps) {
  if (failed(i)) return {};  // stopped for good: the motors brake
  if (!(scenario_.noise.speed > 0)) return target_mps;
  const Robot& r = robots_[i];
  NoiseDraws& draws = motorDraws_[i];
  bt::Vec2 body = r.toBody(target_mps);
  body.x *= 1.0 + draws.normal(scenario_.noise.speed);
  body.y *= 1.0 + draws.normal(scenario_.noise.speed);
  return r.toBody.inverse()(body);
}

bt::Vec2 World::forceNoise(std::size_t i) {
  if (failed(i)) return {};
  NoiseDraws& draws = motorDraws_[i];
  const double fx = draws.normal(scenario_.noise.force_N);
  const double fy = draws.normal(scenario_.noise.force_N);
  return {fx, fy};
}

}  // namespace swarmbt::sim
