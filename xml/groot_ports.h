#pragma once
#include <string>
#include <vector>

#include "xml/behaviour_library.h"
#include "xml/tree_document.h"

namespace swarmbt::xml {

/// The subtree view of behaviours with ports (docs/groot.md): a behaviour is one
/// <BehaviorTree ID="Porter"> whose body reads its arguments from the ports {arg0}, {arg1}, ...,
/// and every use passes its arguments as SubTree ports: <SubTreePlus ID="Porter" arg0="1.000"
/// __autoremap="true"/> for Groot 1 (BehaviorTree.CPP 3.8), <SubTree ID="Porter" arg0="1.000"
/// _autoremap="true"/> for Groot 2 (version 4).

/// Whether a behaviour can be shown so: every "$argN" of its body is an argument (argN) of a
/// node, which a port can feed, and not another attribute (a name="$arg0" label), and every
/// behaviour its body uses can be shown so too. The others get one tree per call, with the
/// arguments in the ID (behaviourTreeId).
bool hasPortedTree(const Behaviour& behaviour, const BehaviourLibrary& library);

/// "{arg0}", "{arg1}", ...: what stands for the behaviour's arguments in its ported tree.
std::vector<std::string> portReferences(const Behaviour& behaviour);

/// Undoes the ported view in a document normalised to compact syntax and not yet checked
/// (see readTreeText's `beforeChecking`): every tree but the main one whose ID is a behaviour's
/// name (with an optional "__N") and whose body, its own SubTree uses of such trees folded, is
/// that behaviour's body read from {argN}, is removed, and each <SubTree> use of it becomes the
/// behaviour element, its argN ports the arguments (name and other attributes kept, for the
/// checker to judge). A tree that has such an ID and uses {argN} but was changed (in Groot) stays
/// a tree if every use gives it the same arguments: they are written into its body and the uses
/// lose them; otherwise it is left as it is, for the checker to report.
void foldPortedBehaviourTrees(TreeDocument& document, const BehaviourLibrary& library);

}  // namespace swarmbt::xml
