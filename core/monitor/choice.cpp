// The Monitor's plans (DESIGN §3): a Script of the model whose steps apply in
// what it believes and reach the goal, or else the planner's plan; made once
// per belief.
#include "model/model.h"
#include "monitor/simulation.h"
#include "monitor/truth.h"
#include "reason/flatten.h"
#include "reason/grounding.h"
#include "reason/world.h"

#include <algorithm>
#include <optional>

namespace sema::monitor {

using namespace sema::reason;

namespace {

// The beliefs as a key: plans are a pure function of them.
std::string beliefKey(const Validities &belief)
{
    std::vector<std::pair<FactId, int>> sorted(belief.begin(), belief.end());
    std::sort(sorted.begin(), sorted.end());
    return std::string(reinterpret_cast<const char *>(sorted.data()),
                       sorted.size() * sizeof(sorted.front()));
}

} // namespace

void Simulator::predict(Validities &belief, const PlanStep &step) const
{
    const Derivations &derived = m_possible->derivations();
    const Validities closed = derived.empty() ? Validities{} : derived.close(belief);
    int v = 100;
    for (FactId p : step.pre)
        v = std::min(v, validityOf(derived.empty() ? belief : closed, p));
    for (FactId d : step.del)
        belief.erase(d);
    if (v > 0)
        for (FactId a : step.add)
            belief[a] = v;
}

std::shared_ptr<const ChosenPlan> Simulator::scriptFor(const Validities &belief)
{
    // A goal that holds already is not achieved by a Script: any valid one
    // would leave it holding, and the robot would drive about for nothing.
    const Validities now = m_possible->derivations().close(belief);
    if (std::all_of(m_goals.begin(), m_goals.end(),
                    [&](FactId f) { return validityOf(now, f) >= Planner::GoalThreshold; }))
        return nullptr;
    const Grounding g = ground(m_world, belief);
    std::optional<FlatPlan> best;
    PlanValidation bestCheck;
    Id bestId = 0;
    for (const Script &s : m_world.model().scripts()) {
        Result<FlatPlan> flat = flatten(m_world, s.id);
        if (!flat)
            continue; // the checker reports a script that cannot be read
        PlanValidation v = checkPlan(m_world, g, *flat);
        if (!v.valid || !std::all_of(m_goals.begin(), m_goals.end(), [&](FactId f) {
                return validityOf(v.finalState, f) >= Planner::GoalThreshold;
            }))
            continue;
        // The shortest, then the most valid, then the first.
        if (best && (v.plan.steps.size() > bestCheck.plan.steps.size() ||
                     (v.plan.steps.size() == bestCheck.plan.steps.size() &&
                      v.plan.validity <= bestCheck.plan.validity)))
            continue;
        best = std::move(flat).value();
        bestCheck = std::move(v);
        bestId = s.id;
    }
    if (!best)
        return nullptr;
    // The Script's own lists and control facts, sub-plans' preconditions
    // checked before the step that follows them.
    auto chosen = std::make_shared<ChosenPlan>();
    chosen->script = bestId;
    Plan &plan = chosen->plan;
    plan.steps = std::move(bestCheck.plan.steps);
    for (PlanStep &s : plan.steps)
        s.facts.clear();
    std::vector<PlanFact> *list = &plan.precondition;
    std::size_t next = 0;
    for (const ListedFact &l : best->precondition)
        list->push_back({l.fact, 0, l.control, -1});
    for (const FlatStep &st : best->steps) {
        if (st.rule != 0)
            list = &plan.steps[next++].facts;
        for (const ListedFact &l : st.facts) {
            auto same = std::find_if(list->begin(), list->end(),
                                     [&](const PlanFact &p) { return p.fact == l.fact; });
            if (same == list->end())
                list->push_back({l.fact, 0, l.control, -1});
            else
                same->control = same->control || l.control;
        }
    }
    // The validity each listed fact is believed to have where it is checked.
    Validities state = belief;
    auto fill = [&](std::vector<PlanFact> &facts) {
        const Validities closed = m_possible->derivations().close(state);
        for (PlanFact &f : facts)
            f.validity = validityOf(closed, f.fact);
    };
    fill(plan.precondition);
    for (PlanStep &s : plan.steps) {
        predict(state, s);
        fill(s.facts);
    }
    plan.levels = static_cast<int>(plan.steps.size());
    plan.validity = bestCheck.plan.validity;
    return chosen;
}

std::shared_ptr<const ChosenPlan> Simulator::choose(const Validities &belief)
{
    const std::string key = beliefKey(belief);
    if (const auto it = m_plans.find(key); it != m_plans.end())
        return it->second;
    ++m_plansMade;
    std::shared_ptr<const ChosenPlan> chosen = m_options.scriptsFirst ? scriptFor(belief) : nullptr;
    if (!chosen) {
        Planner planner(m_world);
        PlannerOptions o;
        o.cancel = m_options.cancel;
        o.maxLevels = m_options.maxLevels;
        PlanResult r = planner.plan(belief, m_goals, o);
        auto c = std::make_shared<ChosenPlan>();
        c->plan = std::move(r.plan);
        c->outcome = r.outcome;
        c->unreachable = std::move(r.unreachable);
        c->warnings = std::move(r.warnings);
        chosen = std::move(c);
    }
    if (chosen->outcome != PlanResult::Outcome::Cancelled)
        m_plans.emplace(key, chosen);
    return chosen;
}

std::shared_ptr<const ChosenPlan> Simulator::firstPlan()
{
    return choose(m_start);
}

} // namespace sema::monitor
