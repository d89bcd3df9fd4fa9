#include "monitor/truth.h"

#include "reason/world.h"

#include <algorithm>
#include <map>
#include <span>

namespace sema::monitor {

using namespace sema::reason;

namespace {

void mark(std::vector<char> &bits, FactId f)
{
    if (static_cast<std::size_t>(f) >= bits.size())
        bits.resize(static_cast<std::size_t>(f) + 1, 0);
    bits[f] = 1;
}

} // namespace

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
        const bool reflex = r.typeId == static_cast<int>(RuleType::Action) &&
                            r.section(Section::EffectAdd).isEmpty() &&
                            r.section(Section::EffectDel).isEmpty();
        if (r.typeId == static_cast<int>(RuleType::Event))
            m_events.push_back(&r);
        else if (reflex)
            m_reflexes.push_back(&r);
        else
            continue;
        for (const Statement &s : r.section(Section::Precondition))
            m_watched.insert(s.predicateId);
    }
    // Assumptions by everything but their last term: the candidates for alternatives.
    std::map<std::pair<Id, std::vector<Id>>, Draw> byHead;
    for (const auto &[f, v] : context) {
        if (v >= 100) {
            m_certain.push_back(f);
        } else if (v > 0) {
            const std::span<const Id> terms = world.facts().terms(f);
            std::vector<Id> head(terms.begin(), terms.end());
            if (!head.empty())
                head.pop_back();
            byHead[{world.facts().predicate(f), head}].emplace_back(f, v);
        }
    }
    std::sort(m_certain.begin(), m_certain.end());
    for (auto &[head, facts] : byHead) {
        std::sort(facts.begin(), facts.end());
        int sum = 0;
        for (const auto &[f, v] : facts)
            sum += v;
        if (facts.size() > 1 && sum == 100)
            m_draws.push_back(facts);
        else
            for (const auto &fv : facts)
                m_draws.push_back({fv});
    }
    std::sort(m_draws.begin(), m_draws.end()); // by their first fact: a fixed order
    for (int i = 0; i < static_cast<int>(m_draws.size()); ++i)
        if (m_draws[i].size() > 1)
            for (const auto &[f, v] : m_draws[i])
                m_drawOf[f] = i;

    for (int i = 0; i < static_cast<int>(m_g.statics.size()); ++i) {
        const GroundRule &s = m_g.statics[i];
        for (FactId p : s.pre) {
            m_staticReaders[p].push_back(i);
            mark(m_staticFact, p);
        }
        for (FactId h : s.add)
            mark(m_staticFact, h);
        m_staticNeeds.push_back(static_cast<int>(s.pre.size()));
    }
    // What is certain, closed once: a run only chains on from its assumptions.
    Truth certain(*this);
    certain.start({});
    m_certainTrue = certain.m_true;
    m_certainClosed = true;
    m_needsAfterCertain = m_staticNeeds;
    for (int i = 0; i < static_cast<int>(m_g.statics.size()); ++i)
        for (FactId p : m_g.statics[i].pre)
            if (certain.holds(p))
                --m_needsAfterCertain[i];
}

std::vector<FactId> PossibleWorld::alternatives(FactId f) const
{
    std::vector<FactId> out;
    if (const auto it = m_drawOf.find(f); it != m_drawOf.end())
        for (const auto &[g, v] : m_draws[it->second])
            if (g != f)
                out.push_back(g);
    return out;
}

bool PossibleWorld::derived(FactId f) const
{
    if (m_derived->derivable(f))
        return true;
    return std::any_of(m_g.statics.begin(), m_g.statics.end(), [&](const GroundRule &s) {
        return std::find(s.add.begin(), s.add.end(), f) != s.add.end();
    });
}

Truth::Truth(const PossibleWorld &possible)
    : m_possible(possible)
{}

void Truth::set(FactId f, bool value)
{
    if (static_cast<std::size_t>(f) >= m_true.size())
        m_true.resize(static_cast<std::size_t>(f) + 1, 0);
    if (static_cast<bool>(m_true[f]) == value)
        return;
    m_flipped.emplace_back(f, !value);
    m_true[f] = value ? 1 : 0;
    if (m_possible.m_watched.contains(m_possible.m_world.facts().predicate(f))) {
        if (value)
            m_watchedTrue[f] = 100;
        else
            m_watchedTrue.erase(f);
    }
}

// Forward chaining over the static bindings: each fires once the last of its
// preconditions is true.
void Truth::chain(std::vector<FactId> queue, std::vector<int> &needs)
{
    const std::vector<GroundRule> &statics = m_possible.m_g.statics;
    while (!queue.empty()) {
        const FactId f = queue.back();
        queue.pop_back();
        const auto it = m_possible.m_staticReaders.find(f);
        if (it == m_possible.m_staticReaders.end())
            continue;
        for (int i : it->second)
            if (--needs[i] == 0)
                for (FactId h : statics[i].add)
                    if (!holds(h)) {
                        set(h, true);
                        queue.push_back(h);
                    }
    }
}

void Truth::closeStatics()
{
    for (FactId f = 0; f < static_cast<FactId>(m_true.size()); ++f)
        if (m_true[f] && !(static_cast<std::size_t>(f) < m_base.size() && m_base[f]))
            set(f, false);
    std::vector<FactId> queue;
    for (FactId f = 0; f < static_cast<FactId>(m_base.size()); ++f)
        if (m_base[f]) {
            set(f, true);
            queue.push_back(f);
        }
    std::vector<int> needs = m_possible.m_staticNeeds;
    const std::vector<GroundRule> &statics = m_possible.m_g.statics;
    for (int i = 0; i < static_cast<int>(needs.size()); ++i)
        if (needs[i] == 0)
            for (FactId h : statics[i].add)
                if (!holds(h)) {
                    set(h, true);
                    queue.push_back(h);
                }
    chain(std::move(queue), needs);
}

// Logic rules over changing facts: what only they made true is re-derived.
void Truth::deriveFluents()
{
    const std::vector<GroundRule> &derivations = m_possible.m_g.derivations;
    if (derivations.empty())
        return;
    for (FactId f : m_derivedOnly)
        if (!(static_cast<std::size_t>(f) < m_base.size() && m_base[f]))
            set(f, false);
    m_derivedOnly.clear();
    for (bool grew = true; grew;) {
        grew = false;
        for (const GroundRule &d : derivations) {
            if (!std::all_of(d.pre.begin(), d.pre.end(), [&](FactId p) { return holds(p); }))
                continue;
            for (FactId h : d.add)
                if (!holds(h)) {
                    set(h, true);
                    m_derivedOnly.push_back(h);
                    grew = true;
                }
        }
    }
}

void Truth::start(const std::vector<FactId> &trueAssumptions)
{
    m_base.assign(m_possible.m_world.facts().size(), 0);
    for (FactId f : m_possible.m_certain)
        mark(m_base, f);
    for (FactId f : trueAssumptions)
        mark(m_base, f);
    m_derivedOnly.clear();
    m_watchedTrue.clear();
    if (!m_possible.m_certainClosed) { // closing the certain facts themselves
        m_true.assign(m_base.size(), 0);
        closeStatics();
    } else {
        m_true.assign(m_base.size(), 0);
        for (FactId f = 0; f < static_cast<FactId>(m_possible.m_certainTrue.size()); ++f)
            if (m_possible.m_certainTrue[f])
                set(f, true);
        std::vector<int> needs = m_possible.m_needsAfterCertain;
        std::vector<FactId> queue;
        for (FactId f : trueAssumptions)
            if (!holds(f)) {
                set(f, true);
                queue.push_back(f);
            }
        chain(std::move(queue), needs);
    }
    deriveFluents();
    m_flipped.clear();
}

std::vector<FactId> Truth::trueFacts() const
{
    std::vector<FactId> out;
    for (FactId f = 0; f < static_cast<FactId>(m_true.size()); ++f)
        if (m_true[f])
            out.push_back(f);
    return out;
}

void Truth::change(const std::vector<FactId> &add,
                   const std::vector<FactId> &del,
                   std::vector<FactId> *added,
                   std::vector<FactId> *removed)
{
    m_flipped.clear();
    bool statics = false;
    for (FactId f : del) {
        if (static_cast<std::size_t>(f) < m_base.size())
            m_base[f] = 0;
        statics = statics || m_possible.staticRelevant(f);
    }
    for (FactId f : add) {
        mark(m_base, f);
        statics = statics || m_possible.staticRelevant(f);
    }
    if (statics) {
        closeStatics(); // rare: an action or an event changed what static rules read
    } else {
        for (FactId f : del)
            set(f, false);
        for (FactId f : add)
            set(f, true);
    }
    deriveFluents();
    // A fact that flipped twice (made false, derived again) has not changed.
    std::stable_sort(m_flipped.begin(), m_flipped.end(),
                     [](const auto &a, const auto &b) { return a.first < b.first; });
    m_flipped.erase(std::unique(m_flipped.begin(), m_flipped.end(),
                                [](const auto &a, const auto &b) { return a.first == b.first; }),
                    m_flipped.end());
    for (const auto &[f, was] : m_flipped)
        if (holds(f) != was) {
            if (holds(f) && added)
                added->push_back(f);
            else if (!holds(f) && removed)
                removed->push_back(f);
        }
    m_flipped.clear();
}

} // namespace sema::monitor
