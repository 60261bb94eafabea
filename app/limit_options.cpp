#include "app/limit_options.h"

#include <limits>

#include "app/number_options.h"

namespace swarmbt::app {

void addLimitOptions(CLI::App& app, bt::Limits& l) {
  const std::string group = "Limits (docs/reliability.md)";
  const std::int64_t big = std::numeric_limits<std::int64_t>::max();
  const std::int64_t bigInt = std::numeric_limits<int>::max();
  auto add = [&](const char* name, auto& value, const char* what, std::int64_t most) {
    app.add_option(name, value, std::string(what) + " (default " + std::to_string(value) + ")")
        ->check(integerIn(1, most))
        ->group(group);
  };
  add("--max-nodes", l.max_nodes, "Nodes of a tree once SubTrees and behaviours are inlined", big);
  // A deeper tree could not be written and read back (bt::kMaxReadableDepth), and the recursive
  // walks (building, writing, the GP operators) stay this shallow.
  add("--max-depth", l.max_depth, "Depth of a tree once inlined, at most 96", bt::kMaxReadableDepth);
  add("--max-nesting", l.max_nesting, "SubTrees and behaviours nested in each other", bigInt);
  add("--max-trees", l.max_trees, "Trees (or behaviours) in one file", big);
  add("--max-diagnostics", l.max_diagnostics, "Problems listed per file (the rest are counted)", big);
  add("--max-attributes", l.max_attributes, "Attributes of one XML element", big);
  add("--max-quoted-bytes", l.max_quoted_bytes, "Bytes of an input value quoted in a message", big);
  add("--max-gp-nodes", l.max_gp_nodes, "Nodes of the largest tree a GP configuration allows", big);
}

}  // namespace swarmbt::app
