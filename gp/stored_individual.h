#pragma once
#include <optional>
#include <string>

#include "bt/diagnostic.h"
#include "gp/genome.h"
#include "xml/behaviour_library.h"

namespace swarmbt::gp {

/// One genome as an evolution run stored it: an <individual> of a population file
/// (population/gen-NNNN.xml) or of state.xml, with the figures written beside it.
struct StoredIndividual {
  std::string file;       ///< the file it was read from
  int line = 0;           ///< the line of its <individual> element
  int generation = -1;    ///< the file's generation (-1 when the file does not say)
  int index = 0;
  std::string origin;     ///< as written ("elite", "crossover", ...; may be empty)
  std::string fitness;    ///< as written
  std::string normalised; ///< as written
  Genome genome;
};

/// The individual with index `index` of a population file or a state.xml. Every problem (a
/// missing file, malformed XML, another kind of file, no such index, a genome that is not a
/// valid tree for `library`) is appended to `out` with the file and line; nullopt then.
std::optional<StoredIndividual> readStoredIndividual(const std::string& file, int index,
                                                     const xml::BehaviourLibrary& library, bt::Diagnostics& out);

/// The individual as a controller file that `simulate`, `check` and `groot` read: its genome in
/// the frame (what best.xml holds), under a comment saying where it came from.
std::string storedIndividualXml(const StoredIndividual& individual, const xml::BehaviourLibrary& library);

}  // namespace swarmbt::gp
