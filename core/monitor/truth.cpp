#include "monitor/truth.h"

#include "reason/world.h"

#include <algorithm>
#include <deque>

namespace sema::monitor {

using namespace sema::reason;

PossibleWorld::PossibleWorld(World &world, const Validities &context)
    : m_world(world)
{
    // Every fact that can be true at all at 100; events add what only they
    // make true (a door that only a draught closes), until nothing is new.
    Validities all;
    for (const auto &[f, v] : context)
        if (v > 0)
            all[f] = 100;
    for (;;) {
        m_g = ground(world, all, {nullptr, true});
        bool grew = false;
        for (const GroundRule &e : m_g.events)
            for (FactId f : e.add)
                if (f >= static_cast<FactId>(m_g.reachable.size()) || !m_g.reachable[f])
                    grew = all.emplace(f, 100).second || grew;
        if (!grew)
            break;
    }
    m_derived = std::make_unique<Derivations>(world, m_g);
    for (const Rule &r : world.rules()) {
        if (r.typeId == static_cast<int>(RuleType::Event))
            m_events.push_back(&r);
        else if (r.typeId == static_cast<int>(RuleType::Logic))
            m_logic.push_back(&r);
        else if (r.section(Section::EffectAdd).isEmpty() && r.section(Section::EffectDel).isEmpty())
            m_reflexes.push_back(&r);
    }
    for (int i = 0; i < static_cast<int>(m_g.statics.size()); ++i) {
        const GroundRule &s = m_g.statics[i];
        for (FactId p : s.pre)
            m_staticReaders[p].push_back(i);
        m_staticNeeds.push_back(static_cast<int>(s.pre.size()));
        m_staticHeads.insert(s.add.begin(), s.add.end());
    }
}

bool PossibleWorld::derived(FactId f) const
{
    return m_staticHeads.contains(f) || m_derived->derivable(f);
}

Validities PossibleWorld::close(const std::unordered_set<FactId> &base) const
{
    // Forward chaining over the static bindings: each fires once the last of
    // its preconditions is true.
    Validities state;
    std::deque<FactId> queue;
    auto make = [&](FactId f) {
        if (state.emplace(f, 100).second)
            queue.push_back(f);
    };
    std::vector<FactId> sorted(base.begin(), base.end());
    std::sort(sorted.begin(), sorted.end());
    for (FactId f : sorted)
        make(f);
    std::vector<int> needs = m_staticNeeds;
    for (int i = 0; i < static_cast<int>(needs.size()); ++i)
        if (needs[i] == 0)
            for (FactId h : m_g.statics[i].add)
                make(h);
    while (!queue.empty()) {
        const FactId f = queue.front();
        queue.pop_front();
        const auto it = m_staticReaders.find(f);
        if (it == m_staticReaders.end())
            continue;
        for (int i : it->second)
            if (--needs[i] == 0)
                for (FactId h : m_g.statics[i].add)
                    make(h);
    }
    return m_derived->close(state);
}

Truth::Truth(const PossibleWorld &possible)
    : m_possible(possible)
{}

void Truth::reset(std::unordered_set<FactId> base)
{
    m_base = std::move(base);
    m_state = m_possible.close(m_base);
}

void Truth::change(const std::vector<FactId> &add,
                   const std::vector<FactId> &del,
                   std::vector<FactId> *added,
                   std::vector<FactId> *removed)
{
    for (FactId f : del)
        m_base.erase(f);
    for (FactId f : add)
        m_base.insert(f);
    Validities next = m_possible.close(m_base);
    if (added)
        for (const auto &[f, v] : next)
            if (!m_state.contains(f))
                added->push_back(f);
    if (removed)
        for (const auto &[f, v] : m_state)
            if (!next.contains(f))
                removed->push_back(f);
    for (auto *list : {added, removed})
        if (list)
            std::sort(list->begin(), list->end());
    m_state = std::move(next);
}

} // namespace sema::monitor
