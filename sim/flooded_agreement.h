#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "bt/vec2.h"

namespace swarmbt::sim {

/// Group agreement over several hops (docs/simulator.md, "Flooded agreement"). The porters
/// of one load need not all hear each other: each message carries, besides SPEC §8's fields,
/// the votes the sender knows of the latest rounds, one per lifting point, and every porter
/// relays them. A round is a control step; the votes cast in round ρ are acted on in step
/// ρ + L(m), and only by a porter that by then holds the votes of all m lifting points of
/// round ρ; so every porter that acts, acts on the same round with the same sums. A vote
/// travels one hop per step beyond the first, and m porters whose hearing graph is connected
/// are at most m − 1 hops apart, so L(m) = m − 2 lets every porter of such a group act.
class FloodedAgreement {
 public:
  /// What one robot brings to this step's process stage.
  struct Porter {
    int load = 0;      ///< id of the load whose agreement the robot takes part in (0: none)
    int porters = 0;   ///< m of that load
    int point = -1;    ///< its lifting point: it votes in this round (−1: it only listens)
    double pvote = 0;  ///< its vote of this round
    bt::Vec2 vvote;    ///< its vote of this round, global frame
  };
  /// The round acted on in this step, as the robot knows it.
  struct Decision {
    bool complete = false;  ///< the votes of all m points of the round are known
    double pgoal = 0;       ///< Σ p_vote over the points, in point order (when complete)
    bt::Vec2 vgoal;         ///< Σ v_vote over the points, in point order (when complete)
  };

  /// Control steps between a round and the step that acts on it, for an m-porter load.
  static int lag(int porters) { return porters - 2; }
  /// Entries of one message at most (rounds of the window times points).
  static int messageEntries(int porters) { return (lag(porters) + 1) * porters; }

  explicit FloodedAgreement(std::size_t robots);

  /// The robots whose messages robot i receives in this step (any order).
  using Hearing = std::function<std::span<const std::uint32_t>(std::size_t robot)>;

  /// One process stage: robot i broadcasts its table and its vote of `round`; every robot
  /// merges what it hears from the robots of hears(i) that take part in the same load, and
  /// decides on round `round` − L. Robots with load 0 forget their table.
  void step(long round, std::span<const Porter> porters, const Hearing& hears, std::span<Decision> out);

  /// The lifting points of `load` that robot i knew to be taken after the last step (those
  /// with a vote of the last L + 1 rounds in its table; none if its table is of another
  /// load), counting `own` (its point now, or −1) as taken.
  int pointsKnown(std::size_t robot, int load, int own) const;

 private:
  struct Vote {
    long round = -1;  ///< −1: empty
    double pvote = 0;
    bt::Vec2 vvote;
  };
  // One robot's knowledge of its load's votes: slot (ρ mod (L + 1)) * m + point.
  struct Table {
    int load = 0;
    int porters = 0;
    long round = -1;  ///< the round of the step that made it
    std::vector<Vote> votes;
  };

  std::vector<Table> tables_;
  std::vector<Table> sent_;  // this step's messages
};

}  // namespace swarmbt::sim
