#pragma once

#include "export/dot.h"
#include "reason/planner.h"

#include <vector>

namespace sema::reason {
class World;
}

namespace sema {

// The plan as a graph for Graphviz: the context, the steps in order and the
// goal, joined by causal links (the fact a step needs, from the step or the
// context that supplies it), control facts in red with the events that
// threaten them. Node IDs: "context", "goal", "step-N" (from 1), "event-K"
// (the Grounding::events index), for a view to find what was clicked.
DotGraph planDot(const reason::World &world,
                 const reason::Grounding &g,
                 const reason::Plan &plan,
                 const std::vector<reason::FactId> &goals);

// The planning graph of a search: fact and action levels left to right, only
// what leads to the goals, at most maxPerLevel facts and actions per level
// (the rest counted in one node); the plan's actions and the goals in bold.
// Node IDs: "f-LEVEL-X", "a-LEVEL-X" (STRIPS indices of SearchGraph).
DotGraph planningGraphDot(const reason::World &world,
                          const reason::Grounding &g,
                          const reason::SearchGraph &graph,
                          const reason::Plan *plan,
                          int maxPerLevel = 12);

} // namespace sema
