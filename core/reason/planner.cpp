#include "reason/planner.h"

#include "reason/derived.h"
#include "reason/graphplan.h"
#include "reason/world.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <algorithm>
#include <limits>
#include <map>
#include <set>

namespace sema::reason {

namespace {

// The planning task for one validity bound b: only facts with validity >= b
// take part, so every plan of it has validity >= b. A fluent fact f becomes
// one STRIPS fact per level l of `levels` — "f holds with validity >= l" —
// where the levels are b and the thresholds above it. An action has a copy
// per level it can guarantee: the copy at l needs its preconditions at l,
// makes its Effect+ facts hold at l and below (and no longer above: their
// validity is now the minimum of the preconditions), and deletes its Effect-
// facts at every level. Every plan of the encoding is a plan of the model;
// every plan of the model is one of the encoding, with each step at the
// level its preconditions really have.
struct Encoding
{
    StripsTask task;
    std::vector<int> levels;
    std::vector<FactId> fluent;               // dense index -> fact
    std::unordered_map<FactId, int> fluentIx; // fact -> dense index
    std::vector<int> groundAction;            // STRIPS action -> Grounding::actions index
    std::vector<int> actionLevel;             // STRIPS action -> its validity level
    bool impossible = false;                  // a static goal below the bound
    // A derived goal: the goal is one STRIPS fact after all the others, made
    // true by a last step (groundAction -1) per way the goals can hold.
    bool goalStep = false;

    int L() const { return static_cast<int>(levels.size()); }
    int levelFor(int required) const
    {
        // The first level at or above `required` (levels hold every threshold above b).
        const auto it = std::lower_bound(levels.begin(), levels.end(), required);
        return it == levels.end() ? L() - 1 : static_cast<int>(it - levels.begin());
    }
    int fluentIndex(FactId f)
    {
        auto [it, added] = fluentIx.emplace(f, static_cast<int>(fluent.size()));
        if (added)
            fluent.push_back(f);
        return it->second;
    }
    int fact(int ix, int level) const { return ix * L() + level; }
};

int initialValidity(const Grounding &g, FactId f)
{
    const auto it = g.initial.find(f);
    return it == g.initial.end() ? 0 : it->second;
}

Encoding encode(const World &world,
                const Grounding &g,
                Derivations &derived,
                const std::vector<FactId> &goals,
                int bound,
                QStringList &warnings)
{
    Encoding e;
    std::set<int> levels{bound};
    for (const auto *rules : {&g.actions, &g.derivations})
        for (const GroundRule &a : *rules)
            if (a.threshold > bound)
                levels.insert(a.threshold);
    if (Planner::GoalThreshold > bound)
        levels.insert(Planner::GoalThreshold);
    e.levels.assign(levels.begin(), levels.end());
    const int L = e.L();
    const FactTable &facts = world.facts();
    bool truncated = false;
    // The ways a list of facts can hold together, derived ones expanded.
    auto ways = [&](const std::vector<FactId> &list, int need, int &staticMin) {
        std::vector<Support> out{Support{}};
        for (FactId p : list) {
            if (g.isStatic(facts, p)) {
                staticMin = std::min(staticMin, initialValidity(g, p));
                continue;
            }
            if (!derived.derivable(p)) {
                for (Support &s : out)
                    s.facts.emplace_back(p, need);
                continue;
            }
            std::vector<Support> of = derived.supports(p);
            for (Support &s : of)
                for (auto &[f, n] : s.facts)
                    n = std::max(n, need);
            out = combine(out, of, Derivations::MaxSupports, truncated);
        }
        return out;
    };

    for (int ai = 0; ai < static_cast<int>(g.actions.size()); ++ai) {
        const GroundRule &a = g.actions[ai];
        int staticMin = 100;
        const std::vector<Support> pres = ways(a.pre, a.threshold, staticMin);
        std::vector<int> add, del;
        for (FactId f : a.add)
            add.push_back(e.fluentIndex(f));
        for (FactId f : a.del)
            if (std::find(a.add.begin(), a.add.end(), f) == a.add.end())
                del.push_back(e.fluentIndex(f));
        for (const Support &pre : pres) {
            const int cap = std::min(staticMin, pre.staticMin);
            for (int l = e.levelFor(std::max(bound, a.threshold)); l < L; ++l) {
                if (e.levels[l] > cap)
                    break;
                StripsAction s;
                for (const auto &[p, need] : pre.facts)
                    s.pre.push_back(e.fact(e.fluentIndex(p), std::max(l, e.levelFor(need))));
                for (int f : add) {
                    for (int j = 0; j <= l; ++j)
                        s.add.push_back(e.fact(f, j));
                    for (int j = l + 1; j < L; ++j)
                        s.del.push_back(e.fact(f, j));
                }
                for (int f : del)
                    for (int j = 0; j < L; ++j)
                        s.del.push_back(e.fact(f, j));
                e.task.actions.push_back(std::move(s));
                e.groundAction.push_back(ai);
                e.actionLevel.push_back(l);
            }
        }
    }
    const int goalNeed = std::max(bound, Planner::GoalThreshold);
    int goalCap = 100;
    const std::vector<Support> goalWays = ways(goals, goalNeed, goalCap);
    if (goalCap < goalNeed)
        e.impossible = true; // a static goal below the bound
    e.goalStep = goalWays.size() != 1;
    const int goalFact = static_cast<int>(std::numeric_limits<int>::max()); // placed below
    for (const Support &w : goalWays) {
        std::vector<int> pre;
        for (const auto &[f, need] : w.facts)
            pre.push_back(e.fact(e.fluentIndex(f), e.levelFor(need)));
        if (!e.goalStep) {
            // The only way: a static fact it reads below the bound rules it out.
            e.impossible = e.impossible || w.staticMin < goalNeed;
            e.task.goal = pre;
            break;
        }
        if (w.staticMin < goalNeed)
            continue;
        e.task.actions.push_back(StripsAction{pre, {goalFact}, {}});
        e.groundAction.push_back(-1);
        e.actionLevel.push_back(0);
    }
    for (const auto &[f, v] : g.initial) {
        if (g.isStatic(facts, f) || v < bound)
            continue;
        const int ix = e.fluentIndex(f);
        for (int l = 0; l < L && e.levels[l] <= v; ++l)
            e.task.init.push_back(e.fact(ix, l));
    }
    e.task.facts = static_cast<int>(e.fluent.size()) * L;
    if (e.goalStep) {
        // The goal fact gets the first index after the fluents' ones.
        for (StripsAction &s : e.task.actions)
            std::replace(s.add.begin(), s.add.end(), goalFact, e.task.facts);
        e.task.goal = {e.task.facts};
        ++e.task.facts;
    }
    for (StripsAction &s : e.task.actions)
        for (auto *v : {&s.pre, &s.add, &s.del}) {
            std::sort(v->begin(), v->end());
            v->erase(std::unique(v->begin(), v->end()), v->end());
        }
    std::sort(e.task.init.begin(), e.task.init.end());
    std::sort(e.task.goal.begin(), e.task.goal.end());
    e.task.goal.erase(std::unique(e.task.goal.begin(), e.task.goal.end()), e.task.goal.end());
    if (truncated || derived.truncated())
        warnings << QCoreApplication::translate(
                        "Planner",
                        "A derived fact has more than %1 derivations; the planner uses the first "
                        "%1 of them, and may miss a plan that needs another")
                        .arg(Derivations::MaxSupports);
    return e;
}

struct Run
{
    PlanningGraph::Outcome outcome = PlanningGraph::Outcome::NoPlan;
    Plan plan;
    int levels = 0, levelOff = -1;
    bool impossible = false;
    std::shared_ptr<SearchGraph> graph;
};

Run search(const World &world,
           const Grounding &g,
           Derivations &derived,
           const std::vector<FactId> &goals,
           int bound,
           int maxLevels,
           const PlannerOptions &options,
           QStringList &warnings)
{
    Run run;
    Encoding e = encode(world, g, derived, goals, bound, warnings);
    if (e.impossible) {
        run.impossible = true;
        return run;
    }
    run.graph = std::make_shared<SearchGraph>();
    run.graph->graph = std::make_shared<PlanningGraph>(std::move(e.task));
    run.graph->bound = bound;
    run.graph->levels = e.levels;
    run.graph->fluent = e.fluent;
    run.graph->groundAction = e.groundAction;
    run.graph->actionLevel = e.actionLevel;
    PlanningGraph &graph = *run.graph->graph;
    GraphPlanOptions o;
    o.maxLevels = maxLevels + (e.goalStep ? 1 : 0);
    o.cancel = options.cancel;
    if (options.progress)
        o.progress = [&](int level, int, int) {
            options.progress(QStringLiteral("plan"), level);
        };
    run.outcome = graph.solve(o);
    run.levels = graph.levelsBuilt();
    run.levelOff = graph.levelOff();
    if (run.outcome != PlanningGraph::Outcome::Found)
        return run;
    int level = 0;
    for (const std::vector<int> &step : graph.plan()) {
        if (std::none_of(step.begin(), step.end(), [&](int a) { return e.groundAction[a] >= 0; }))
            continue; // the goal step, or no-ops only
        for (int a : step) {
            if (e.groundAction[a] < 0)
                continue;
            const GroundRule &ga = g.actions[e.groundAction[a]];
            PlanStep s;
            s.rule = ga.rule;
            s.terms = ga.binding;
            s.level = level;
            s.pre = ga.pre;
            s.add = ga.add;
            s.del = ga.del;
            run.plan.steps.push_back(std::move(s));
        }
        ++level;
    }
    run.plan.levels = level;
    return run;
}

// The validities a plan can have: those of the context's usable facts.
std::vector<int> candidateBounds(const Grounding &g)
{
    int lowest = Planner::GoalThreshold;
    for (const auto *rules : {&g.actions, &g.derivations})
        for (const GroundRule &a : *rules)
            lowest = std::min(lowest, a.threshold);
    std::set<int> values{100};
    for (const auto &[f, v] : g.initial)
        if (v >= lowest)
            values.insert(v);
    return {values.begin(), values.end()};
}

} // namespace

Planner::Planner(World &world)
    : m_world(world)
{}

PlanResult Planner::plan(const QList<Id> &context,
                         const std::vector<FactId> &goals,
                         const PlannerOptions &options)
{
    return plan(m_world.context(context), goals, options);
}

PlanResult Planner::plan(const Validities &state,
                         const std::vector<FactId> &goals,
                         const PlannerOptions &options)
{
    QElapsedTimer timer;
    timer.start();
    PlanResult r;
    if (options.progress)
        options.progress(QStringLiteral("ground"), 0);
    m_grounding = ground(m_world, state, {options.cancel});
    const Grounding &g = m_grounding;
    r.warnings = g.warnings;
    r.groundFacts = g.reachableFacts;
    r.groundActions = static_cast<qsizetype>(g.actions.size());
    r.groundEvents = static_cast<qsizetype>(g.events.size());
    r.groundDerivations = static_cast<qsizetype>(g.derivations.size());
    auto finish = [&](PlanResult::Outcome o) {
        r.outcome = o;
        r.milliseconds = timer.elapsed();
        return r;
    };
    if (options.cancel && options.cancel->load())
        return finish(PlanResult::Outcome::Cancelled);
    // A search over an incomplete grounding would be slow and its "no plan" wrong.
    if (g.overflowed) {
        r.groundingStopped = true;
        return finish(PlanResult::Outcome::NoPlan);
    }
    for (FactId f : goals)
        if (static_cast<std::size_t>(f) >= g.reachable.size() || !g.reachable[f])
            r.unreachable.push_back(f);
    if (!r.unreachable.empty())
        return finish(PlanResult::Outcome::NoPlan);

    const std::vector<int> bounds = candidateBounds(g);
    Derivations derived(m_world, g);
    Run best =
        search(m_world, g, derived, goals, bounds.front(), options.maxLevels, options, r.warnings);
    ++r.searches;
    r.graphLevels = best.levels;
    r.levelOff = best.levelOff;
    r.graph = best.graph;
    if (best.outcome != PlanningGraph::Outcome::Found) {
        r.goalsConflict = !best.impossible;
        switch (best.outcome) {
        case PlanningGraph::Outcome::Cancelled:
            return finish(PlanResult::Outcome::Cancelled);
        case PlanningGraph::Outcome::LengthExceeded:
            return finish(PlanResult::Outcome::LengthExceeded);
        default:
            return finish(PlanResult::Outcome::NoPlan);
        }
    }
    annotate(m_world, g, goals, best.plan);

    // The highest bound that still admits a plan of the shortest length:
    // feasibility only shrinks as the bound grows, so bisect the candidates.
    const int shortest = best.plan.levels;
    std::vector<int> higher;
    for (int b : bounds)
        if (b > best.plan.validity)
            higher.push_back(b);
    std::size_t lo = 0, hi = higher.size(); // answers lie in higher[lo, hi)
    while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        Run run = search(m_world, g, derived, goals, higher[mid], shortest, options, r.warnings);
        ++r.searches;
        if (run.outcome == PlanningGraph::Outcome::Cancelled)
            return finish(PlanResult::Outcome::Cancelled);
        if (run.outcome == PlanningGraph::Outcome::Found && run.plan.levels <= shortest) {
            annotate(m_world, g, goals, run.plan);
            Q_ASSERT(run.plan.validity >= higher[mid]);
            best = std::move(run);
            // Its validity is at least the bound, often more: skip what it beats.
            lo = std::max(mid + 1,
                          static_cast<std::size_t>(
                              std::upper_bound(higher.begin(), higher.end(), best.plan.validity) -
                              higher.begin()));
        } else {
            hi = mid;
        }
    }
    r.plan = std::move(best.plan);
    r.graph = best.graph;
    return finish(PlanResult::Outcome::Found);
}

void annotate(const World &world, const Grounding &g, const std::vector<FactId> &goals, Plan &plan)
{
    const FactTable &facts = world.facts();
    std::unordered_map<FactId, std::vector<const GroundRule *>> eventsDeleting;
    for (const GroundRule &e : g.events)
        if (e.probability != 0)
            for (FactId f : e.del)
                eventsDeleting[f].push_back(&e);

    const Derivations derived(world, g);
    Validities base = g.initial; // what the context and the steps made true
    Validities state = derived.close(base);
    std::vector<Validities> states{state};
    std::unordered_map<FactId, int> producer; // fact -> step that last added it
    std::vector<FactId> fromContext;
    auto need = [&](FactId f) {
        if (!producer.contains(f) &&
            std::find(fromContext.begin(), fromContext.end(), f) == fromContext.end())
            fromContext.push_back(f);
    };
    // A fact is needed from the list where it first holds (0: the context's,
    // i: after step i) to the list of the step that reads it.
    struct Span
    {
        FactId fact;
        int from, to;
    };
    std::vector<Span> spans;
    auto span = [&](FactId f, int reader) {
        const auto it = producer.find(f);
        spans.push_back({f, it == producer.end() ? 0 : it->second + 1, reader});
    };
    const auto validityIn = validityOf;
    int planValidity = 100;
    // The steps of one parallel level all read the state before the level
    // (as GraphPlan chose them), and a fact two of them add gets the lower
    // validity; the lists after each step follow the steps one by one.
    Validities levelStart = state;
    std::unordered_map<FactId, int> addedInLevel;
    for (int i = 0; i < static_cast<int>(plan.steps.size()); ++i) {
        PlanStep &step = plan.steps[i];
        if (i == 0 || step.level != plan.steps[i - 1].level) {
            levelStart = state;
            addedInLevel.clear();
        }
        int v = 100;
        for (FactId p : step.pre) {
            v = std::min(v, validityIn(levelStart, p));
            need(p);
            span(p, i);
        }
        step.validity = v;
        planValidity = std::min(planValidity, v);
        for (FactId d : step.del)
            base.erase(d);
        for (FactId f : step.add) {
            auto [it, first] = addedInLevel.emplace(f, v);
            if (!first)
                it->second = std::min(it->second, v);
            base[f] = it->second;
            producer[f] = i;
        }
        state = derived.close(base);
        if (!derived.empty()) // derived facts the step made true are its own
            for (const auto &[f, fv] : state)
                if (!states.back().contains(f))
                    producer[f] = i;
        states.push_back(state);
    }
    for (FactId f : goals) {
        need(f);
        span(f, static_cast<int>(plan.steps.size()));
        planValidity = std::min(planValidity, validityIn(state, f));
    }
    plan.validity = planValidity;

    // The first event that can fire in s and falsify f, or -1.
    auto threat = [&](FactId f, const Validities &s) {
        const auto it = eventsDeleting.find(f);
        if (it == eventsDeleting.end())
            return -1;
        for (const GroundRule *e : it->second) {
            bool fires = true;
            for (FactId p : e->pre)
                fires = fires && validityIn(s, p) >= e->threshold;
            if (fires)
                return static_cast<int>(e - g.events.data());
        }
        return -1;
    };
    const int n = static_cast<int>(plan.steps.size());
    auto list = [&](int after, const std::vector<FactId> &which) {
        std::vector<PlanFact> out;
        for (FactId f : which) {
            if (g.isMap(facts, f))
                continue;
            const int t = after < n ? threat(f, states[after]) : -1;
            out.push_back({f, validityIn(states[after], f), t >= 0, t});
        }
        return out;
    };
    plan.precondition = list(0, fromContext);
    for (int i = 0; i < n; ++i)
        plan.steps[i].facts = list(i + 1, i + 1 < n ? plan.steps[i + 1].pre : goals);
    // While a later step still needs a fact, every list in between watches it
    // where an event could falsify it (the paper's door, controlled during
    // every step up to the one that passes it), so that the agent stops at
    // once, not only when the robot gets there.
    for (const Span &sp : spans) {
        if (g.isMap(facts, sp.fact))
            continue;
        for (int l = sp.from + 1; l < sp.to && l < n; ++l) {
            const int t = threat(sp.fact, states[l]);
            if (t < 0)
                continue;
            std::vector<PlanFact> &at = l == 0 ? plan.precondition : plan.steps[l - 1].facts;
            if (std::none_of(at.begin(), at.end(),
                             [&](const PlanFact &pf) { return pf.fact == sp.fact; }))
                at.push_back({sp.fact, validityIn(states[l], sp.fact), true, t});
        }
    }
}

} // namespace sema::reason
