#pragma once

#include "export/dot.h"
#include "reason/planner.h"

#include <QHash>
#include <QList>

#include <vector>

namespace sema::reason {
class World;
}

namespace sema {

// What a node of the plan's graph stands for, for a view that opens it.
struct PlanNode
{
    enum class Kind { Context, Group, Step, Fact, Event, Goal };
    Kind kind = Kind::Context;
    Id id = 0;                            // Group: the group; Step, Event: the rule
    int step = 0;                         // Step: from 1
    reason::FactId fact = reason::NoFact; // Fact
    QList<Id> terms;                      // Step, Event: the binding
};

struct PlanGraph
{
    DotGraph graph;
    QHash<QString, PlanNode> nodes; // by node ID
};

// The plan as a graph for Graphviz: the context's groups, the steps in order
// and the goal, joined by causal links through the facts they carry (each
// fact a node, from the step or the group that supplies it to every step
// that reads it from there); control facts in red, with the events that
// threaten them. Node IDs: "context" (derived facts), "group-ID", "step-N"
// (from 1), "fact-FROM-F", "event-K" (the Grounding::events index), "goal".
PlanGraph planDot(const reason::World &world,
                  const reason::Grounding &g,
                  const reason::Plan &plan,
                  const std::vector<reason::FactId> &goals,
                  const QList<Id> &context);

struct PlanningGraphView
{
    int maxPerLevel = 12; // facts and actions drawn per level, the rest counted
    bool mutexes = false; // dashed red lines between drawn mutex pairs
    int maxMutexes = 300;
};

// The planning graph of a search: fact and action levels left to right, only
// what leads to the goals, at most maxPerLevel facts and actions per level
// (each level says how many it holds in all); the plan's actions and the
// goals in bold, the level the goals first appear at and the level-off point
// marked. Node IDs: "f-LEVEL-X", "a-LEVEL-X" (STRIPS indices of SearchGraph).
DotGraph planningGraphDot(const reason::World &world,
                          const reason::Grounding &g,
                          const reason::SearchGraph &graph,
                          const reason::Plan *plan,
                          const PlanningGraphView &view = {});

} // namespace sema
