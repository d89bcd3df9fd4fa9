#pragma once

#include "model/types.h"
#include "reason/facts.h"
#include "reason/planner.h"

#include <QList>
#include <QStringList>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <unordered_map>
#include <vector>

namespace sema::reason {
class World;
}

namespace sema::monitor {

class PossibleWorld;

struct MonitorOptions
{
    int maxReplans = 5;
    bool scriptsFirst = true; // look for a Script before asking the planner
    int maxLevels = 1000;     // the planner's bound on parallel steps
    const std::atomic<bool> *cancel = nullptr;
};

// When, around a step, something happens: before it (its list is checked),
// during it (control facts are watched, events fire), or after the last one.
enum class Moment { Before, During, After };

// A change forced on the world of a run. A fault makes a fact false from then
// on, to reproduce a failure on purpose, and does what every event that could
// make it false there would also do (the door that is not open is closed), as
// the Monitor will explain it; a sensor reading (ПЕРЕД-РБ-НАХОДИТСЯ_(…)) makes
// it true for that moment only: the reflexes it triggers fire, and it is gone.
struct Injection
{
    int step = 1; // the run's step: 1 + the number of actions done so far
    Moment when = Moment::Before;
    reason::FactId fact = reason::NoFact;
    bool reading = false;
};

// A plan the Monitor handed to the agent: a Script of the model, or the
// planner's.
struct ChosenPlan
{
    reason::Plan plan;
    Id script = 0; // 0: the planner's
    reason::PlanResult::Outcome outcome = reason::PlanResult::Outcome::Found;
    std::vector<reason::FactId> unreachable; // no plan: goal facts no state reaches
    QStringList warnings;
    bool found() const { return outcome == reason::PlanResult::Outcome::Found; }
};

enum class FailureKind {
    Listed,       // a fact of the list before the step is false
    Control,      // a control fact became false during the step
    Precondition, // the action cannot be done: a precondition the plan does not list is false
    Goal,         // after the last step, a goal fact is false
};

struct BeliefChange
{
    reason::FactId fact = reason::NoFact;
    int from = 0, to = 0; // validities; 0: false
};

// One line of a run's trace.
struct TraceEntry
{
    enum class Kind {
        Assumption, // an assumption of the context, drawn true or false for this run
        Plan,       // the Monitor hands a plan to the agent (plan = its index)
        Check,      // the agent checks a listed fact
        Fault,      // an injected fault makes a fact false
        Reading,    // an injected sensor reading
        Reflex,     // a reflex fires: the robot stops, then goes on
        Event,      // an event fires in the world
        Step,       // the agent does a step's action
        Failure,    // an unforeseen situation: the agent stops
        Belief,     // the Monitor updates what it believes
        Replan,     // the Monitor asks for a new plan from its beliefs
        NoPlan,     // … and there is none
        Limit,      // … or it has replanned as often as it may
        Reached,    // the goal holds in the world
    };
    Kind kind = Kind::Check;
    int plan = 0;    // 1-based index into RunResult::plans
    int step = 0;    // the plan's step, 1-based
    int runStep = 0; // the run's step (actions done + 1)
    Moment when = Moment::Before;
    reason::FactId fact = reason::NoFact;
    bool holds = true;    // Check, Assumption
    bool control = false; // Check: a control fact
    int validity = 0;     // Assumption: its validity in the context
    FailureKind failure = FailureKind::Listed;
    Id rule = 0; // Step, Event, Reflex; Belief: the event that explains the failure
    QList<Id> terms;
    std::vector<reason::FactId> added, removed; // what changed in the world
    // Belief: what the Monitor now believes; Step: what it predicts the step
    // did (Effect- false, Effect+ at the preconditions' validity).
    std::vector<BeliefChange> beliefs;
};

struct Failure
{
    int plan = 0, step = 0, runStep = 0;
    Moment when = Moment::Before;
    reason::FactId fact = reason::NoFact;
    FailureKind kind = FailureKind::Listed;
};

struct RunResult
{
    enum class End { Reached, NoPlan, NoPlanAfterFailure, ReplanLimit, Cancelled };
    std::uint64_t seed = 0;
    End end = End::NoPlan;
    int steps = 0; // actions done
    int replans = 0;
    std::vector<std::shared_ptr<const ChosenPlan>> plans;
    std::vector<Failure> failures;
    std::vector<TraceEntry> trace; // empty when the run was asked for none
    // With a trace: the facts true in the world as drawn, sorted. With the
    // added/removed of the entries after it, the world at any point of the
    // trace; with Simulator::contextState() and the entries' beliefs, what the
    // Monitor believes there.
    std::vector<reason::FactId> world;
    std::vector<Injection> unapplied; // injections for a moment the run never reached
    bool reached() const { return end == End::Reached; }
};

// Monte Carlo over seeds: how robust the plan is in its context.
struct FailureCount
{
    reason::FactId fact = reason::NoFact;
    int failures = 0;  // times the fact was found false
    int runs = 0;      // runs in which it was
    int unreached = 0; // of those, runs that did not reach the goal
    int validity = 0;  // in the context (100: a fact; 0: none holds it)
};

struct Statistics
{
    int runs = 0, reached = 0;
    std::uint64_t firstSeed = 1;
    double meanSteps = 0, meanReplans = 0;
    int noPlan = 0, replanLimit = 0;
    int plansMade = 0;                  // Scripts checked or planner runs: one per new belief
    int handOvers = 0;                  // plans handed to the agent, first ones and replans
    std::vector<FailureCount> failures; // most frequent first
    qint64 milliseconds = 0;
    bool cancelled = false;
    double successRate() const { return runs ? double(reached) / runs : 0.0; }
};

// The Monitor and the simulated navigation agent (DESIGN §3, the paper §6):
// the Monitor takes a Script whose precondition holds and whose steps reach
// the goal, or else the planner's plan; the agent does it step by step in a
// simulated world, checking the listed facts before each step and the control
// facts during it; on the first false fact it stops, and the Monitor updates
// its beliefs and replans from them, up to MonitorOptions::maxReplans.
class Simulator final
{
public:
    Simulator(reason::World &world,
              const QList<Id> &context,
              std::vector<reason::FactId> goals,
              MonitorOptions options = {});
    ~Simulator();

    // The plan every run starts with (its Script's, or the planner's).
    std::shared_ptr<const ChosenPlan> firstPlan();
    RunResult
    run(std::uint64_t seed, const std::vector<Injection> &injections = {}, bool trace = true);
    // Runs seeds firstSeed, firstSeed + 1, …; progress(done, runs) after each.
    Statistics monteCarlo(std::uint64_t firstSeed,
                          int runs,
                          const std::vector<Injection> &injections = {},
                          const std::function<void(int, int)> &progress = {});

    // A fault cannot make a derived fact false: it holds wherever what it is
    // derived from does.
    bool derived(reason::FactId f) const;
    const QList<Id> &context() const { return m_context; }
    const std::vector<reason::FactId> &goals() const { return m_goals; }
    const reason::Validities &contextState() const { return m_start; }
    QStringList warnings() const { return m_warnings; }

private:
    struct Agent;
    RunResult::End drive(Agent &agent); // plans, executes and replans
    std::shared_ptr<const ChosenPlan> choose(const reason::Validities &belief);
    std::shared_ptr<const ChosenPlan> scriptFor(const reason::Validities &belief);
    // What the Monitor expects after a step: Effect- false, Effect+ at the
    // lowest validity of the preconditions.
    void predict(reason::Validities &belief, const reason::PlanStep &step) const;

    reason::World &m_world;
    QList<Id> m_context;
    std::vector<reason::FactId> m_goals;
    MonitorOptions m_options;
    reason::Validities m_start; // the context's state, statically closed: the first beliefs
    std::unique_ptr<PossibleWorld> m_possible;
    std::unordered_map<std::string, std::shared_ptr<const ChosenPlan>> m_plans; // by beliefs
    int m_plansMade = 0;
    QStringList m_warnings;
};

} // namespace sema::monitor
