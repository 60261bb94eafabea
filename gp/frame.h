#pragma once
#include <optional>
#include <string>

#include <tinyxml2.h>

#include "gp/genome.h"
#include "xml/tree_document.h"

namespace swarmbt::gp {

/// The fixed frame of SPEC §6 that every evolved subtree runs in: ReactiveFallback(Avoidance,
/// evolved). It is added for evaluation and output only; genomes never contain it, so no
/// operator can touch it.
inline constexpr const char* kFrameTag = "ReactiveFallback";
inline constexpr const char* kFrameAvoidance = "Avoidance";

/// Appends the framed controller (a new ReactiveFallback holding <Avoidance/> and a deep
/// copy of `evolved`) to `parent`, in parent's document. Returns the ReactiveFallback.
tinyxml2::XMLElement* appendFramed(const tinyxml2::XMLElement& evolved, tinyxml2::XMLNode& parent);

/// A one-tree document (main tree "MainTree") holding the framed controller of a genome: what
/// `best.xml` holds and what the simulator runs.
xml::TreeDocument framedDocument(const Genome& genome, std::string file = {});

/// If `body` is a framed controller (a ReactiveFallback of exactly two children, the first a
/// bare <Avoidance/>), the evolved subtree inside it; else null.
const tinyxml2::XMLElement* evolvedPart(const tinyxml2::XMLElement& body);

/// The evolved part of a framed controller written with more than one node after the bare
/// <Avoidance/> (ReactiveFallback(Avoidance, a, b, ...)): a ReactiveFallback of a, b, ..., which
/// ticks them exactly as the frame did; with one node after it, that node (as evolvedPart).
/// nullopt when `body` is not framed so.
std::optional<Genome> unframed(const tinyxml2::XMLElement& body);

}  // namespace swarmbt::gp
