#include "bt/tree_outline.h"

namespace swarmbt::bt {

std::string_view toString(OutlineKind kind) {
  switch (kind) {
    case OutlineKind::Action: return "Action";
    case OutlineKind::Condition: return "Condition";
    case OutlineKind::Control: return "Control";
    case OutlineKind::Decorator: return "Decorator";
    case OutlineKind::SubTree: return "SubTree";
  }
  return "?";
}

}  // namespace swarmbt::bt
