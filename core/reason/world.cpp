#include "reason/world.h"

#include "model/model.h"

#include <QCoreApplication>

#include <algorithm>

namespace sema::reason {

World::World(const Model &model)
    : m_model(&model)
    , m_rules(model.rules())
{
    for (int i = 0; i < m_rules.size(); ++i)
        m_ruleIndex.insert(m_rules[i].id, i);
    for (const Predicate &p : model.predicates()) {
        m_arity.insert(p.id, static_cast<int>(p.slots.size()));
        if (p.typeId == static_cast<int>(PredicateType::Classification))
            m_classification.insert(p.id);
    }
    for (const Prop &p : model.props()) {
        const FactId f = m_facts.intern(p.predicateId, {p.terms.cbegin(), p.terms.cend()});
        m_propFact.insert(p.id, f);
        m_factProp.emplace(f, p.id); // the first (lowest) ID of duplicates
        if (m_classification.contains(p.predicateId) && p.terms.size() == 2)
            m_children[p.terms[1]].append(p.terms[0]);
    }
    for (const Membership &m : model.memberships())
        if (const FactId f = m_propFact.value(m.propId, NoFact); f != NoFact)
            m_members[m.groupId].append({f, m.validity});
}

const Rule *World::rule(Id id) const
{
    const auto it = m_ruleIndex.constFind(id);
    return it == m_ruleIndex.cend() ? nullptr : &m_rules[*it];
}

const std::vector<Id> &World::below(Id type) const
{
    if (const auto it = m_below.find(type); it != m_below.end())
        return it->second;
    // Depth-first down the DAG; a cycle (a checker error) just stops the walk.
    std::vector<Id> out;
    QSet<Id> seen{type};
    std::vector<Id> stack{type};
    while (!stack.empty()) {
        const Id t = stack.back();
        stack.pop_back();
        for (Id c : m_children.value(t))
            if (!seen.contains(c)) {
                seen.insert(c);
                out.push_back(c);
                stack.push_back(c);
            }
    }
    std::sort(out.begin(), out.end());
    return m_below.emplace(type, std::move(out)).first->second;
}

bool World::isBelow(Id term, Id type) const
{
    const std::vector<Id> &b = below(type);
    return std::binary_search(b.begin(), b.end(), term);
}

Validities World::context(const QList<Id> &groups) const
{
    Validities v;
    for (Id g : groups) {
        // Within one group, duplicates of a prop count at their highest validity.
        std::unordered_map<FactId, int> inGroup;
        for (const auto &[f, validity] : m_members.value(g)) {
            auto [it, added] = inGroup.emplace(f, validity);
            if (!added)
                it->second = std::max(it->second, validity);
        }
        for (const auto &[f, validity] : inGroup)
            v[f] = validity;
    }
    std::erase_if(v, [](const auto &kv) { return kv.second <= 0; });
    return v;
}

std::optional<Id> World::supplier(const QList<Id> &groups, FactId f) const
{
    for (auto g = groups.crbegin(); g != groups.crend(); ++g) {
        int best = -1;
        for (const auto &[member, validity] : m_members.value(*g))
            if (member == f)
                best = std::max(best, validity);
        if (best > 0)
            return *g;
        if (best == 0)
            return std::nullopt;
    }
    return std::nullopt;
}

std::optional<Id> World::factProp(FactId f) const
{
    const auto it = m_factProp.find(f);
    if (it == m_factProp.end())
        return std::nullopt;
    return it->second;
}

Result<std::vector<FactId>> World::taskGoals(const Task &task) const
{
    std::vector<FactId> out;
    for (Id prop : task.goal) {
        const FactId f = propFact(prop);
        if (f == NoFact)
            return Error{QCoreApplication::translate(
                             "Tasks", "its goal names prop %1, which the model no longer has")
                             .arg(prop)};
        out.push_back(f);
    }
    return out;
}

} // namespace sema::reason
