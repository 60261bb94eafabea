#pragma once
// Messages that may be lost or late (docs/noise.md, "Messages"). Without message noise the
// world uses its perfect broadcast (every robot within r_comms hears every message of the same
// step); with it, this channel decides what each robot receives.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "bt/vec2.h"
#include "sim/noise_draws.h"
#include "sim/spatial_grid.h"

namespace swarmbt::sim {

/// What one robot broadcasts in a step (SPEC §8's fields).
struct Message {
  int load = 0;      ///< l: the load whose lifting-point marker it sees, else 0
  int group = 0;     ///< g after this step's group ids
  double pvote = 0;  ///< its platform vote
  bt::Vec2 vvote;    ///< its velocity vote, global frame
};

class MessageChannel {
 public:
  /// One message received in a step.
  struct Received {
    std::uint32_t from = 0;
    bool fresh = true;  ///< sent in this step; else sent in the previous step and late
    Message message;    ///< its content (for a fresh one: filled by send() at the step's end)
  };

  void reset(std::size_t robots);

  /// Who receives what in this step. Robot j's message reaches robot i (j in near.of(i)) unless
  /// j is silent (failed) or it is lost (probability `loss`); a message not lost is late with
  /// probability `delay`, and then arrives in the next step instead. A late message is kept
  /// only when no fresh one of the same sender arrives with it. Draws come from the receiver's
  /// stream, senders in ascending order: loss, then delay.
  void receive(const NeighbourLists& near, std::span<const unsigned char> silent, double loss, double delay,
               std::span<NoiseDraws> draws);
  /// This step's messages, one per robot: the content of the fresh messages received, and of
  /// the late ones that arrive in the next step.
  void send(std::span<const Message> messages);

  /// The messages robot i received in this step, ascending sender.
  std::span<const Received> inbox(std::size_t i) const { return {entries_.data() + start_[i], entries_.data() + start_[i + 1]}; }
  /// The senders of all messages robot i received in this step, ascending.
  std::span<const std::uint32_t> senders(std::size_t i) const { return {from_.data() + start_[i], from_.data() + start_[i + 1]}; }
  /// The senders of the fresh messages robot i received in this step, ascending.
  std::span<const std::uint32_t> freshFrom(std::size_t i) const {
    return {fresh_.data() + freshStart_[i], fresh_.data() + freshStart_[i + 1]};
  }

 private:
  struct Late {
    std::uint32_t to = 0, from = 0;
    Message message;
  };
  std::vector<std::uint32_t> start_, freshStart_;
  std::vector<Received> entries_;
  std::vector<std::uint32_t> fresh_;
  std::vector<std::uint32_t> from_;  // the senders of entries_
  std::vector<Late> late_;     // sent in the previous step, arriving in this one (by receiver, sender)
  std::vector<Late> delayed_;  // sent in this step, arriving in the next one
};

}  // namespace swarmbt::sim
