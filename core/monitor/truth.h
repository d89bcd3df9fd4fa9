#pragma once

#include "reason/derived.h"
#include "reason/facts.h"
#include "reason/grounding.h"

#include <QList>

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
// with the static Logic bindings that close a sample of it.
class PossibleWorld final
{
public:
    PossibleWorld(reason::World &world, const reason::Validities &context);

    reason::World &world() const { return m_world; }
    const reason::Grounding &grounding() const { return m_g; }
    const reason::Derivations &derivations() const { return *m_derived; }
    const std::vector<const Rule *> &eventRules() const { return m_events; }
    const std::vector<const Rule *> &reflexRules() const { return m_reflexes; }
    const std::vector<const Rule *> &logicRules() const { return m_logic; }

    // base closed under every Logic rule, each fact true (validity 100).
    reason::Validities close(const std::unordered_set<reason::FactId> &base) const;
    // True in every state where what it is derived from is: a fault cannot
    // make it false by itself.
    bool derived(reason::FactId f) const;

private:
    reason::World &m_world;
    reason::Grounding m_g;
    std::unique_ptr<reason::Derivations> m_derived;
    std::vector<const Rule *> m_events, m_reflexes, m_logic;
    std::unordered_map<reason::FactId, std::vector<int>> m_staticReaders; // fact -> statics
    std::vector<int> m_staticNeeds; // per static binding: its distinct preconditions
    std::unordered_set<reason::FactId> m_staticHeads;
};

// The world of one run, as it really is: every fact true or false. It starts
// from a sample of the context and changes by the robot's actions, by events
// and by injected faults.
class Truth final
{
public:
    explicit Truth(const PossibleWorld &possible);

    bool holds(reason::FactId f) const { return m_state.contains(f); }
    const reason::Validities &state() const { return m_state; }
    // Makes facts true or false; returns the facts that changed in the
    // closed state, derived ones included.
    void change(const std::vector<reason::FactId> &add,
                const std::vector<reason::FactId> &del,
                std::vector<reason::FactId> *added,
                std::vector<reason::FactId> *removed);
    void reset(std::unordered_set<reason::FactId> base);

private:
    const PossibleWorld &m_possible;
    std::unordered_set<reason::FactId> m_base;
    reason::Validities m_state;
};

} // namespace sema::monitor
