#include "monitor/simulation.h"
#include "monitor/truth.h"
#include "reason/grounding.h"
#include "reason/world.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <algorithm>
#include <map>
#include <optional>
#include <set>

namespace sema::monitor {

using namespace sema::reason;

namespace {

class Tr
{
    Q_DECLARE_TR_FUNCTIONS(Simulation)
};

// The events that can fire in state and make f false, and what every one of
// them would also do (the door that is not open is closed).
struct Explanation
{
    std::vector<GroundRule> causes;
    std::vector<FactId> add, del; // common to every cause, sorted
    int validity = 100;           // the lowest validity of their preconditions in state
};

Explanation
explain(World &world, const std::vector<const Rule *> &events, const Validities &state, FactId f)
{
    Explanation out;
    for (GroundRule &g : applicable(world, events, state))
        if (g.probability != 0 && std::find(g.del.begin(), g.del.end(), f) != g.del.end())
            out.causes.push_back(std::move(g));
    if (out.causes.empty())
        return out;
    std::set<FactId> adds(out.causes.front().add.begin(), out.causes.front().add.end());
    std::set<FactId> dels(out.causes.front().del.begin(), out.causes.front().del.end());
    for (const GroundRule &c : out.causes) {
        std::set<FactId> a, d;
        std::set_intersection(adds.begin(), adds.end(), c.add.begin(), c.add.end(),
                              std::inserter(a, a.end()));
        adds = std::move(a);
        const std::set<FactId> cd(c.del.begin(), c.del.end());
        std::set_intersection(dels.begin(), dels.end(), cd.begin(), cd.end(),
                              std::inserter(d, d.end()));
        dels = std::move(d);
        for (FactId p : c.pre)
            out.validity = std::min(out.validity, validityOf(state, p));
    }
    out.add.assign(adds.begin(), adds.end());
    out.del.assign(dels.begin(), dels.end());
    return out;
}

} // namespace

// One run: the world as it is, what the Monitor believes, and the trace.
struct Simulator::Agent
{
    Simulator &sim;
    RunResult &r;
    Rng rng;
    const std::vector<Injection> &injections;
    std::vector<char> used;
    bool tracing;
    Truth truth;
    Validities belief;
    int plan = 0;           // 1-based index of the plan being done
    TraceEntry discarded{}; // what log() fills when the run keeps no trace

    TraceEntry &log(TraceEntry::Kind kind, int step, Moment when)
    {
        if (!tracing) {
            discarded = TraceEntry{};
            return discarded;
        }
        TraceEntry &e = r.trace.emplace_back();
        e.kind = kind;
        e.plan = plan;
        e.step = step;
        e.runStep = r.steps + 1;
        e.when = when;
        return e;
    }

    void sample()
    {
        std::vector<FactId> drawnTrue;
        for (const PossibleWorld::Draw &draw : sim.m_possible->draws()) {
            // One fact: true with probability v/100. Alternatives: exactly one
            // of them, each with probability v/100.
            double u = rng.uniform() * 100.0;
            for (const auto &[f, v] : draw) {
                const bool holds = u >= 0 && u < v;
                u = holds ? -1 : u - v;
                if (holds)
                    drawnTrue.push_back(f);
                TraceEntry &e = log(TraceEntry::Kind::Assumption, 0, Moment::Before);
                e.fact = f;
                e.validity = v;
                e.holds = holds;
            }
        }
        truth.start(drawnTrue);
        if (tracing)
            r.world = truth.trueFacts();
    }

    void handOver(const std::shared_ptr<const ChosenPlan> &chosen)
    {
        r.plans.push_back(chosen);
        plan = static_cast<int>(r.plans.size());
        log(chosen->found() ? TraceEntry::Kind::Plan : TraceEntry::Kind::NoPlan, 0, Moment::Before);
    }

    // Injected faults and sensor readings at this point, then the reflexes.
    void inject(int step, Moment when)
    {
        Validities readings;
        for (std::size_t i = 0; i < injections.size(); ++i) {
            const Injection &in = injections[i];
            if (used[i] || in.step != r.steps + 1 || in.when != when)
                continue;
            used[i] = 1;
            std::vector<FactId> added, removed;
            if (in.reading) {
                readings[in.fact] = 100;
            } else {
                // The fault is what an event that could make the fact false
                // now would do, as the Monitor will explain it: the door that
                // is not open is closed, not neither.
                const Explanation x =
                    explain(sim.m_world, sim.m_possible->eventRules(), truth.watched(), in.fact);
                std::vector<FactId> del = x.del;
                if (std::find(del.begin(), del.end(), in.fact) == del.end())
                    del.push_back(in.fact);
                truth.change(x.add, del, &added, &removed);
            }
            TraceEntry &e =
                log(in.reading ? TraceEntry::Kind::Reading : TraceEntry::Kind::Fault, step, when);
            e.fact = in.fact;
            e.added = std::move(added);
            e.removed = std::move(removed);
        }
        const std::vector<const Rule *> &reflexes = sim.m_possible->reflexRules();
        if (reflexes.empty())
            return;
        Validities sensed;
        if (!readings.empty()) {
            sensed = truth.watched();
            sensed.insert(readings.begin(), readings.end());
        }
        for (const GroundRule &g :
             applicable(sim.m_world, reflexes, readings.empty() ? truth.watched() : sensed)) {
            TraceEntry &e = log(TraceEntry::Kind::Reflex, step, when);
            e.rule = g.rule;
            e.terms = g.binding;
        }
    }

    std::optional<Failure> fail(int step, Moment when, FactId f, FailureKind kind)
    {
        Failure out{plan, step, r.steps + 1, when, f, kind};
        TraceEntry &e = log(TraceEntry::Kind::Failure, step, when);
        e.fact = f;
        e.failure = kind;
        r.failures.push_back(out);
        return out;
    }

    std::optional<Failure>
    check(const std::vector<PlanFact> &list, int step, Moment when, bool controlOnly)
    {
        std::vector<BeliefChange> verified;
        for (const PlanFact &pf : list) {
            if (controlOnly && !pf.control)
                continue;
            const bool holds = truth.holds(pf.fact);
            TraceEntry &e = log(TraceEntry::Kind::Check, step, when);
            e.fact = pf.fact;
            e.control = pf.control;
            e.holds = holds;
            if (!holds)
                return fail(step, when, pf.fact,
                            controlOnly ? FailureKind::Control : FailureKind::Listed);
            // Seen true: a fact now, unless it is derived (then its sources are what count).
            const int before = validityOf(belief, pf.fact);
            if (before < 100 && !sim.derived(pf.fact))
                verified.push_back({pf.fact, before, 100});
        }
        if (!verified.empty()) {
            std::vector<BeliefChange> changes;
            for (const BeliefChange &c : verified) {
                belief[c.fact] = 100;
                changes.push_back(c);
                // Exactly one of a fact's alternatives holds: the others do not.
                for (FactId other : sim.m_possible->alternatives(c.fact))
                    if (const int before = validityOf(belief, other); before > 0) {
                        belief.erase(other);
                        changes.push_back({other, before, 0});
                    }
            }
            log(TraceEntry::Kind::Belief, step, when).beliefs = std::move(changes);
        }
        return std::nullopt;
    }

    void fireEvents(int step)
    {
        const std::vector<const Rule *> &events = sim.m_possible->eventRules();
        if (events.empty())
            return;
        for (const GroundRule &g : applicable(sim.m_world, events, truth.watched())) {
            if (g.probability <= 0 || !rng.chance(g.probability))
                continue;
            // An earlier event of this step may have made it impossible.
            if (!std::all_of(g.pre.begin(), g.pre.end(), [&](FactId p) { return truth.holds(p); }))
                continue;
            std::vector<FactId> added, removed;
            truth.change(g.add, g.del, &added, &removed);
            if (added.empty() && removed.empty())
                continue;
            TraceEntry &e = log(TraceEntry::Kind::Event, step, Moment::During);
            e.rule = g.rule;
            e.terms = g.binding;
            e.added = std::move(added);
            e.removed = std::move(removed);
        }
    }

    // Does the plan; nullopt when the goal holds at its end.
    std::optional<Failure> execute(const Plan &p)
    {
        const int n = static_cast<int>(p.steps.size());
        for (int i = 0; i <= n; ++i) {
            const std::vector<PlanFact> &list = i == 0 ? p.precondition : p.steps[i - 1].facts;
            const int step = i < n ? i + 1 : n;
            const Moment at = i < n ? Moment::Before : Moment::After;
            inject(step, Moment::Before);
            if (std::optional<Failure> f = check(list, step, at, false))
                return f;
            if (i == n) {
                for (FactId g : sim.m_goals)
                    if (!truth.holds(g))
                        return fail(step, at, g, FailureKind::Goal);
                return std::nullopt;
            }
            const PlanStep &s = p.steps[i];
            for (FactId pre : s.pre)
                if (!truth.holds(pre))
                    return fail(step, Moment::Before, pre, FailureKind::Precondition);
            fireEvents(step);
            inject(step, Moment::During);
            if (std::optional<Failure> f = check(list, step, Moment::During, true))
                return f;
            // What changed during the step unwatched still stops the action.
            for (FactId pre : s.pre)
                if (!truth.holds(pre))
                    return fail(step, Moment::During, pre, FailureKind::Precondition);
            std::vector<FactId> added, removed;
            truth.change(s.add, s.del, &added, &removed);
            TraceEntry &e = log(TraceEntry::Kind::Step, step, Moment::During);
            e.rule = s.rule;
            e.terms = s.terms;
            e.added = std::move(added);
            e.removed = std::move(removed);
            ++r.steps;
            // predict changes only the step's effects: their validities
            // before it are the whole diff the trace needs.
            std::vector<std::pair<FactId, int>> was;
            if (tracing)
                for (const std::vector<FactId> *list : {&s.del, &s.add})
                    for (FactId f : *list)
                        if (std::none_of(was.begin(), was.end(),
                                         [f](const auto &w) { return w.first == f; }))
                            was.emplace_back(f, validityOf(belief, f));
            sim.predict(belief, s);
            for (const auto &[f, before] : was)
                if (const int now = validityOf(belief, f); now != before)
                    e.beliefs.push_back({f, before, now});
        }
        return std::nullopt;
    }

    // The agent reported f false. The Monitor believes it, and, when events
    // that could have fired in what it believed explain it, what every one of
    // them would also have done (the door that is not open is closed).
    void believeFailure(const Failure &f)
    {
        const Validities closed = sim.m_possible->derivations().close(belief);
        const Explanation x = explain(sim.m_world, sim.m_possible->eventRules(), closed, f.fact);
        std::vector<BeliefChange> changes;
        if (const int before = validityOf(belief, f.fact); before > 0) {
            belief.erase(f.fact);
            changes.push_back({f.fact, before, 0});
        }
        // One of the alternatives still holds: the others share the belief.
        const std::vector<FactId> others = sim.m_possible->alternatives(f.fact);
        int rest = 0;
        for (FactId g : others)
            rest += validityOf(belief, g);
        if (rest > 0)
            for (FactId g : others)
                if (const int before = validityOf(belief, g); before > 0) {
                    const int now = std::min(100, (before * 100 + rest / 2) / rest);
                    if (now != before) {
                        belief[g] = now;
                        changes.push_back({g, before, now});
                    }
                }
        TraceEntry &e = log(TraceEntry::Kind::Belief, f.step, f.when);
        e.fact = f.fact;
        if (!x.causes.empty()) {
            for (FactId d : x.del)
                if (const int before = validityOf(belief, d); before > 0) {
                    belief.erase(d);
                    changes.push_back({d, before, 0});
                }
            for (FactId a : x.add)
                if (const int before = validityOf(belief, a); before < x.validity) {
                    belief[a] = x.validity;
                    changes.push_back({a, before, x.validity});
                }
            if (x.causes.size() == 1) {
                e.rule = x.causes.front().rule;
                e.terms = x.causes.front().binding;
            }
        }
        e.beliefs = std::move(changes);
    }
};

Simulator::Simulator(World &world,
                     const QList<Id> &context,
                     std::vector<FactId> goals,
                     MonitorOptions options)
    : m_world(world)
    , m_context(context)
    , m_goals(std::move(goals))
    , m_options(options)
{
    const Validities groups = world.context(context);
    m_start = ground(world, groups).initial;
    m_possible = std::make_unique<PossibleWorld>(world, groups);
    for (const Rule *r : m_possible->eventRules())
        if (!r->probability)
            m_warnings << Tr::tr("Event «%1» has no probability: the simulation never fires it")
                              .arg(r->name);
}

Simulator::~Simulator() = default;

bool Simulator::derived(FactId f) const
{
    return m_possible->derived(f);
}

RunResult Simulator::run(std::uint64_t seed, const std::vector<Injection> &injections, bool trace)
{
    RunResult r;
    r.seed = seed;
    Agent a{*this,
            r,
            Rng(seed),
            injections,
            std::vector<char>(injections.size(), 0),
            trace,
            Truth(*m_possible),
            m_start};
    a.sample();
    r.end = drive(a);
    for (std::size_t i = 0; i < injections.size(); ++i)
        if (!a.used[i])
            r.unapplied.push_back(injections[i]);
    return r;
}

RunResult::End Simulator::drive(Agent &a)
{
    RunResult &r = a.r;
    std::shared_ptr<const ChosenPlan> plan = choose(a.belief);
    a.handOver(plan);
    if (!plan->found()) {
        return plan->outcome == PlanResult::Outcome::Cancelled ? RunResult::End::Cancelled
                                                               : RunResult::End::NoPlan;
    }
    for (;;) {
        const std::optional<Failure> failure = a.execute(plan->plan);
        if (!failure) {
            a.log(TraceEntry::Kind::Reached, static_cast<int>(plan->plan.steps.size()),
                  Moment::After);
            return RunResult::End::Reached;
        }
        a.believeFailure(*failure);
        if (r.replans >= m_options.maxReplans) {
            a.log(TraceEntry::Kind::Limit, failure->step, failure->when);
            return RunResult::End::ReplanLimit;
        }
        ++r.replans;
        a.log(TraceEntry::Kind::Replan, failure->step, failure->when);
        plan = choose(a.belief);
        a.handOver(plan);
        if (!plan->found()) {
            return plan->outcome == PlanResult::Outcome::Cancelled
                       ? RunResult::End::Cancelled
                       : RunResult::End::NoPlanAfterFailure;
        }
    }
}

Statistics Simulator::monteCarlo(std::uint64_t firstSeed,
                                 int runs,
                                 const std::vector<Injection> &injections,
                                 const std::function<void(int, int)> &progress)
{
    QElapsedTimer timer;
    timer.start();
    Statistics s;
    s.firstSeed = firstSeed;
    std::map<FactId, FailureCount> byFact;
    const int plansBefore = m_plansMade;
    double steps = 0, replans = 0;
    for (int i = 0; i < runs; ++i) {
        if (m_options.cancel && m_options.cancel->load()) {
            s.cancelled = true;
            break;
        }
        const RunResult r = run(firstSeed + static_cast<std::uint64_t>(i), injections, false);
        if (r.end == RunResult::End::Cancelled) {
            s.cancelled = true;
            break;
        }
        ++s.runs;
        s.reached += r.reached() ? 1 : 0;
        s.noPlan += r.end == RunResult::End::NoPlan || r.end == RunResult::End::NoPlanAfterFailure;
        s.replanLimit += r.end == RunResult::End::ReplanLimit;
        steps += r.steps;
        replans += r.replans;
        s.handOvers += static_cast<int>(r.plans.size());
        std::set<FactId> seen;
        for (const Failure &f : r.failures) {
            FailureCount &c = byFact[f.fact];
            c.fact = f.fact;
            ++c.failures;
            if (seen.insert(f.fact).second) {
                ++c.runs;
                c.unreached += r.reached() ? 0 : 1;
            }
        }
        if (progress)
            progress(i + 1, runs);
    }
    s.plansMade = m_plansMade - plansBefore;
    if (s.runs > 0) {
        s.meanSteps = steps / s.runs;
        s.meanReplans = replans / s.runs;
    }
    const Validities context = m_world.context(m_context);
    for (auto &[f, c] : byFact) {
        c.validity = validityOf(context, f);
        s.failures.push_back(c);
    }
    std::stable_sort(
        s.failures.begin(), s.failures.end(),
        [](const FailureCount &a, const FailureCount &b) { return a.failures > b.failures; });
    s.milliseconds = timer.elapsed();
    return s;
}

} // namespace sema::monitor
