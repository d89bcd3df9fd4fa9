#pragma once

#include "reason/derived.h"
#include "reason/facts.h"
#include "reason/grounding.h"

#include <QList>
#include <QSet>

#include <cstdint>
#include <memory>
#include <random>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace sema::reason {
class World;
}

namespace sema::monitor {

// The seeded random numbers of a run. mt19937_64 is fully specified by the
// standard and the mapping to [0, 1) is ours, so a seed gives the same run
// with any compiler.
class Rng final
{
public:
    explicit Rng(std::uint64_t seed)
        : m_engine(seed)
    {}
    double uniform() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }
    bool chance(int percent) { return uniform() * 100.0 < percent; }

private:
    std::mt19937_64 m_engine;
};

// What every run in one context shares: the possible world — every fact the
// context, the actions and the events can ever make true — grounded once,
// with the static Logic bindings that close a sample of it, and the closure
// of what is certain (true in every run).
class PossibleWorld final
{
public:
    PossibleWorld(reason::World &world, const reason::Validities &context);

    reason::World &world() const { return m_world; }
    const reason::Grounding &grounding() const { return m_g; }
    const reason::Derivations &derivations() const { return *m_derived; }
    const std::vector<const Rule *> &eventRules() const { return m_events; }
    const std::vector<const Rule *> &reflexRules() const { return m_reflexes; }
    // The context's assumptions (0 < validity < 100) as the draws of a run,
    // in order. A draw of one fact makes it true with probability v/100.
    // Facts that differ only in their last term and whose validities add up
    // to exactly 100 (Открыта : 70, Закрыта : 30) are alternatives: one draw
    // makes exactly one of them true.
    using Draw = std::vector<std::pair<reason::FactId, int>>;
    const std::vector<Draw> &draws() const { return m_draws; }
    // The other alternatives of f's draw; none for a fact drawn alone.
    std::vector<reason::FactId> alternatives(reason::FactId f) const;

    // True in every state where what it is derived from is: a fault cannot
    // make it false by itself.
    bool derived(reason::FactId f) const;

private:
    friend class Truth;
    bool staticRelevant(reason::FactId f) const
    {
        return static_cast<std::size_t>(f) < m_staticFact.size() && m_staticFact[f];
    }

    reason::World &m_world;
    reason::Grounding m_g;
    std::unique_ptr<reason::Derivations> m_derived;
    std::vector<const Rule *> m_events, m_reflexes;
    QSet<Id> m_watched; // predicates events and reflexes read
    std::vector<Draw> m_draws;
    std::unordered_map<reason::FactId, int> m_drawOf; // a fact of alternatives -> its draw
    std::vector<reason::FactId> m_certain;
    std::unordered_map<reason::FactId, std::vector<int>> m_staticReaders; // fact -> statics
    std::vector<int> m_staticNeeds; // per static binding: its distinct preconditions
    std::vector<char> m_staticFact; // per fact: a static binding reads or derives it
    bool m_certainClosed = false;
    std::vector<char> m_certainTrue; // the certain facts closed under the statics
    std::vector<int> m_needsAfterCertain;
};

// The world of one run, as it really is: every fact true or false. It starts
// from the certain facts and a sample of the assumptions, and changes by the
// robot's actions, by events and by injected faults; it is always closed
// under the Logic rules.
class Truth final
{
public:
    explicit Truth(const PossibleWorld &possible);

    void start(const std::vector<reason::FactId> &trueAssumptions);
    bool holds(reason::FactId f) const
    {
        return static_cast<std::size_t>(f) < m_true.size() && m_true[f];
    }
    // Every true fact, sorted.
    std::vector<reason::FactId> trueFacts() const;
    // The true facts of the predicates that events and reflexes read: what
    // their bindings are made over.
    const reason::Validities &watched() const { return m_watchedTrue; }
    // Makes facts true or false, then re-closes; the facts that changed,
    // derived ones included, sorted.
    void change(const std::vector<reason::FactId> &add,
                const std::vector<reason::FactId> &del,
                std::vector<reason::FactId> *added,
                std::vector<reason::FactId> *removed);

private:
    friend class PossibleWorld;
    void set(reason::FactId f, bool value);
    void chain(std::vector<reason::FactId> queue, std::vector<int> &needs);
    void closeStatics();
    void deriveFluents();

    const PossibleWorld &m_possible;
    std::vector<char> m_base, m_true;
    std::vector<reason::FactId> m_derivedOnly;              // true only by a fluent derivation
    std::vector<std::pair<reason::FactId, bool>> m_flipped; // (fact, its value before)
    reason::Validities m_watchedTrue;
};

} // namespace sema::monitor
