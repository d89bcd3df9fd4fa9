#pragma once

#include "model/types.h"
#include "reason/facts.h"
#include "reason/grounding.h"

#include <QList>
#include <QStringList>

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

namespace sema::reason {

class World;

// A fact of a plan's list, with the validity it has at that point of the
// plan and whether it is a control fact (also watched during the next step).
struct PlanFact
{
    FactId fact = NoFact;
    int validity = 100;
    bool control = false;
    int threat = -1; // a control fact: the Grounding::events index that could falsify it
};

struct PlanStep
{
    Id rule = 0;
    QList<Id> terms;                   // one per parameter, in parameter order
    int level = 0;                     // the parallel step (GraphPlan level) it belongs to, from 0
    int validity = 100;                // the minimum validity of its preconditions
    std::vector<FactId> pre, add, del; // its bound statements
    std::vector<PlanFact> facts;       // checked after the step
};

// A plan in the paper's format (§6): a precondition list, then numbered
// steps, each with the facts to check after it.
struct Plan
{
    std::vector<PlanFact> precondition;
    std::vector<PlanStep> steps;
    int levels = 0;     // parallel steps
    int validity = 100; // the minimum validity the plan relies on
};

struct PlannerOptions
{
    const std::atomic<bool> *cancel = nullptr;
    int maxLevels = 100000;
    // Stage ("ground", "plan"), and the planning-graph level reached.
    std::function<void(const QString &, int)> progress;
};

class PlanningGraph;

// The planning graph a search built, with what its STRIPS facts and actions
// stand for: fact x is "fluent[x / L] holds with validity >= levels[x % L]"
// (L = levels.size()), action a is the ground action groundAction[a] of
// the grounding, at validity level actionLevel[a].
struct SearchGraph
{
    std::shared_ptr<PlanningGraph> graph;
    int bound = 0;                 // facts below this validity took no part
    std::vector<int> levels;       // validity levels, from bound up
    std::vector<FactId> fluent;    // STRIPS fact / L -> the model's fact
    std::vector<int> groundAction; // STRIPS action -> Grounding::actions index
    std::vector<int> actionLevel;  // STRIPS action -> index into levels

    // NoFact for the goal fact a derived goal adds after the fluents' ones.
    FactId fact(int x) const
    {
        const std::size_t i = static_cast<std::size_t>(x) / levels.size();
        return i < fluent.size() ? fluent[i] : NoFact;
    }
    int factValidity(int x) const { return levels[static_cast<std::size_t>(x) % levels.size()]; }
};

struct PlanResult
{
    enum class Outcome { Found, NoPlan, Cancelled, LengthExceeded };
    Outcome outcome = Outcome::NoPlan;
    Plan plan;
    std::vector<FactId> unreachable; // goal facts no state can reach
    bool goalsConflict = false;      // each goal reachable, never all together
    bool groundingStopped = false;   // too many bindings: no search; the last warning says why
    qsizetype groundFacts = 0, groundActions = 0, groundEvents = 0, groundDerivations = 0;
    int graphLevels = 0, levelOff = -1;
    int searches = 0; // GraphPlan runs: the shortest length, then the validity bounds tried
    // The graph of the search that gave the plan (or proved there is none);
    // empty when planning stopped before building one.
    std::shared_ptr<const SearchGraph> graph;
    qint64 milliseconds = 0;
    QStringList warnings;
};

// Plans for goals in a context as the robot's planner does (DESIGN §3): the
// shortest plan in parallel steps, and among those the one with the highest
// validity. See docs/planner.md for how validity, thresholds and Logic rules
// enter the search.
class Planner final
{
public:
    explicit Planner(World &world);

    // Goals must hold with at least this validity at the end of the plan.
    static constexpr int GoalThreshold = DefaultThreshold;

    PlanResult plan(const QList<Id> &context,
                    const std::vector<FactId> &goals,
                    const PlannerOptions &options = {});
    // From a state rather than a context: what the Monitor believes after a
    // plan went wrong.
    PlanResult plan(const Validities &state,
                    const std::vector<FactId> &goals,
                    const PlannerOptions &options = {});

    // The grounding of the last plan() call, for the views that explain it.
    const Grounding &grounding() const { return m_grounding; }

private:
    World &m_world;
    Grounding m_grounding;
};

// Runs the steps from the context's state in the real semantics (validity
// propagation, thresholds) and fills each step's validity, the fact lists,
// the control facts and the plan's validity. Used for the planner's own
// plans and for a plan checked by hand.
void annotate(const World &world, const Grounding &g, const std::vector<FactId> &goals, Plan &plan);

} // namespace sema::reason
