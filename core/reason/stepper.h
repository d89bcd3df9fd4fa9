#pragma once

#include "model/types.h"
#include "reason/derived.h"
#include "reason/facts.h"
#include "reason/grounding.h"

#include <QList>

#include <memory>
#include <vector>

namespace sema::reason {

class World;

// A binding that can apply in a state, with what applying it gives: the
// validity of its effects (the least of its preconditions').
struct Applicable
{
    GroundRule rule;
    int validity = 100;
};

// A state stepped forward by hand, one binding at a time, and back: what the
// state explorer shows. It starts from the context as the planner sees it
// (closed under the static Logic rules) and applies a binding as the
// validator applies a plan's step: Effect- made false, Effect+ true at the
// least validity of the preconditions, then the state closed under the Logic
// rules over changing facts. Events and Logic rules apply the same way.
class StateStepper final
{
public:
    StateStepper(World &world, const QList<Id> &context);
    ~StateStepper();

    // The facts that hold now, with their validities.
    const Validities &state() const { return m_history.back().state; }
    // A fact a Logic rule derives here, rather than one the context or a step
    // asserted.
    bool derived(FactId f) const;
    // Every Logic, Action and Event binding whose preconditions hold with at
    // least the rule's threshold, in the rules' order.
    std::vector<Applicable> applicable() const;
    // Applies one binding (which need not be applicable: a hand-made what-if).
    void apply(const GroundRule &rule);
    // Applies the rule to these terms; false when it cannot be bound.
    bool apply(Id rule, const QList<Id> &terms);
    // Undoes the last apply; false at the start.
    bool back();
    int depth() const { return static_cast<int>(m_history.size()) - 1; }
    // What the last apply changed: facts made true (or changed validity), made false.
    const std::vector<FactId> &added() const { return m_history.back().added; }
    const std::vector<FactId> &removed() const { return m_history.back().removed; }
    // The bindings applied so far, in order.
    std::vector<GroundRule> path() const;
    const Grounding &grounding() const { return m_g; }

private:
    struct Point
    {
        Validities base, state;
        std::vector<FactId> added, removed;
        GroundRule applied;
    };
    World &m_world;
    Grounding m_g;
    std::unique_ptr<Derivations> m_derivations;
    Validities m_asserted; // the context's own facts, before any closure
    std::vector<Point> m_history;
};

} // namespace sema::reason
