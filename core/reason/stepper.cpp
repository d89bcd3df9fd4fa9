#include "reason/stepper.h"

#include "reason/world.h"

#include <algorithm>

namespace sema::reason {

StateStepper::StateStepper(World &world, const QList<Id> &context)
    : m_world(world)
    , m_asserted(world.context(context))
{
    m_g = ground(world, m_asserted);
    m_derivations = std::make_unique<Derivations>(world, m_g);
    Point start;
    start.base = m_g.initial;
    start.state = m_derivations->close(start.base);
    m_history.push_back(std::move(start));
}

StateStepper::~StateStepper() = default;

bool StateStepper::derived(FactId f) const
{
    const Point &now = m_history.back();
    if (!now.state.contains(f))
        return false;
    if (!now.base.contains(f))
        return true; // only a derivation over changing facts holds it
    // In the base: asserted by the context or by a step, unless the static
    // closure put it there.
    if (m_asserted.contains(f))
        return false;
    for (const Point &p : m_history)
        if (p.applied.rule != 0 &&
            std::find(p.applied.add.begin(), p.applied.add.end(), f) != p.applied.add.end())
            return false;
    return true;
}

std::vector<Applicable> StateStepper::applicable() const
{
    std::vector<const Rule *> rules;
    for (const Rule &r : m_world.rules())
        rules.push_back(&r);
    std::vector<Applicable> out;
    for (GroundRule &r : reason::applicable(m_world, rules, state())) {
        int v = 100;
        for (FactId p : r.pre)
            v = std::min(v, validityOf(state(), p));
        out.push_back({std::move(r), v});
    }
    return out;
}

void StateStepper::apply(const GroundRule &rule)
{
    Point next;
    next.base = m_history.back().base;
    const Validities &before = m_history.back().state;
    int v = 100;
    for (FactId p : rule.pre)
        v = std::min(v, validityOf(before, p));
    for (FactId d : rule.del)
        next.base.erase(d);
    for (FactId a : rule.add)
        next.base[a] = v;
    next.state = m_derivations->close(next.base);
    for (const auto &[f, validity] : next.state)
        if (validityOf(before, f) != validity)
            next.added.push_back(f);
    for (const auto &[f, validity] : before)
        if (!next.state.contains(f))
            next.removed.push_back(f);
    std::sort(next.added.begin(), next.added.end());
    std::sort(next.removed.begin(), next.removed.end());
    next.applied = rule;
    m_history.push_back(std::move(next));
}

bool StateStepper::apply(Id rule, const QList<Id> &terms)
{
    const Rule *r = m_world.rule(rule);
    if (!r)
        return false;
    const std::optional<GroundRule> bound = bindRule(m_world, *r, terms);
    if (!bound)
        return false;
    apply(*bound);
    return true;
}

bool StateStepper::back()
{
    if (m_history.size() < 2)
        return false;
    m_history.pop_back();
    return true;
}

std::vector<GroundRule> StateStepper::path() const
{
    std::vector<GroundRule> out;
    for (std::size_t i = 1; i < m_history.size(); ++i)
        out.push_back(m_history[i].applied);
    return out;
}

} // namespace sema::reason
