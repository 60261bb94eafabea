#include "sim/flooded_agreement.h"

namespace swarmbt::sim {

FloodedAgreement::FloodedAgreement(std::size_t robots) : tables_(robots), sent_(robots) {}

void FloodedAgreement::step(long round, std::span<const Porter> porters, const Hearing& hears,
                            std::span<Decision> out) {
  const std::size_t n = tables_.size();
  // Broadcast: last step's table (or a new one for a new load) plus this round's own vote.
  for (std::size_t i = 0; i < n; ++i) {
    const Porter& p = porters[i];
    Table& t = sent_[i];
    if (p.load == 0) {
      t = Table{};
      continue;
    }
    if (tables_[i].load == p.load) {
      t = tables_[i];
    } else {
      t.load = p.load;
      t.porters = p.porters;
      t.votes.assign(static_cast<std::size_t>(messageEntries(p.porters)), Vote{});
    }
    t.round = round;
    if (p.point >= 0) {
      const long window = lag(p.porters) + 1;
      t.votes[static_cast<std::size_t>((round % window) * p.porters + p.point)] = {round, p.pvote, p.vvote};
    }
  }
  // Process: merge the messages heard from the same load's robots (the newest vote per slot),
  // then decide on round − L.
  for (std::size_t i = 0; i < n; ++i) {
    Decision& d = out[i];
    d = Decision{};
    Table& t = tables_[i];
    t = sent_[i];
    if (t.load == 0) continue;
    for (const std::uint32_t j : hears(i)) {
      if (j == i || sent_[j].load != t.load) continue;
      const std::vector<Vote>& theirs = sent_[j].votes;
      for (std::size_t k = 0; k < t.votes.size(); ++k)
        if (theirs[k].round > t.votes[k].round) t.votes[k] = theirs[k];
    }
    const long decided = round - lag(t.porters);
    const long window = lag(t.porters) + 1;
    if (decided < 0) continue;
    const std::size_t first = static_cast<std::size_t>((decided % window) * t.porters);
    bool complete = true;
    double p = 0;
    bt::Vec2 v;
    for (std::size_t q = 0; q < static_cast<std::size_t>(t.porters) && complete; ++q) {
      const Vote& vote = t.votes[first + q];
      complete = vote.round == decided;
      p += vote.pvote;
      v = v + vote.vvote;
    }
    if (complete) d = {true, p, v};
  }
}

int FloodedAgreement::pointsKnown(std::size_t robot, int load, int own) const {
  const Table& t = tables_[robot];
  if (load == 0 || t.load != load) return own >= 0 ? 1 : 0;
  const std::size_t m = static_cast<std::size_t>(t.porters);
  int known = 0;
  for (std::size_t q = 0; q < m; ++q) {
    bool taken = static_cast<int>(q) == own;
    for (std::size_t slot = q; slot < t.votes.size() && !taken; slot += m)
      taken = t.votes[slot].round >= t.round - lag(t.porters) && t.votes[slot].round >= 0;
    known += taken ? 1 : 0;
  }
  return known;
}

}  // namespace swarmbt::sim
