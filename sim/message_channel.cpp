#include "sim/message_channel.h"

namespace swarmbt::sim {

void MessageChannel::reset(std::size_t robots) {
  start_.assign(robots + 1, 0);
  freshStart_.assign(robots + 1, 0);
  entries_.clear();
  fresh_.clear();
  late_.clear();
  delayed_.clear();
  from_.clear();
}

void MessageChannel::receive(const NeighbourLists& near, std::span<const unsigned char> silent, double loss, double delay,
                             std::span<NoiseDraws> draws) {
  const std::size_t n = near.size();
  entries_.clear();
  fresh_.clear();
  delayed_.clear();
  std::size_t late = 0;  // walks late_, sorted by receiver then sender
  for (std::size_t i = 0; i < n; ++i) {
    start_[i] = static_cast<std::uint32_t>(entries_.size());
    freshStart_[i] = static_cast<std::uint32_t>(fresh_.size());
    const auto first = entries_.size();
    for (const std::uint32_t j : near.of(i)) {
      if (silent[j] || draws[i].chance(loss)) continue;
      if (draws[i].chance(delay)) {
        delayed_.push_back({static_cast<std::uint32_t>(i), j, {}});
        continue;
      }
      entries_.push_back({j, true, {}});
      fresh_.push_back(j);
    }
    // Merge the late messages for i: ascending sender, a fresh one of the same sender wins.
    std::size_t f = first;
    for (; late < late_.size() && late_[late].to == i; ++late) {
      const Late& m = late_[late];
      while (f < entries_.size() && entries_[f].from < m.from) ++f;
      if (f < entries_.size() && entries_[f].from == m.from) continue;
      entries_.insert(entries_.begin() + static_cast<std::ptrdiff_t>(f), {m.from, false, m.message});
      ++f;
    }
  }
  start_[n] = static_cast<std::uint32_t>(entries_.size());
  from_.clear();
  for (const Received& r : entries_) from_.push_back(r.from);
  freshStart_[n] = static_cast<std::uint32_t>(fresh_.size());
}

void MessageChannel::send(std::span<const Message> messages) {
  for (Received& r : entries_)
    if (r.fresh) r.message = messages[r.from];
  for (Late& d : delayed_) d.message = messages[d.from];
  late_.swap(delayed_);
}

}  // namespace swarmbt::sim
