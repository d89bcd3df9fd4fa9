#pragma once

#include "model/types.h"
#include "reason/facts.h"

#include <QSet>
#include <QStringList>

#include <atomic>
#include <optional>
#include <vector>

namespace sema::reason {

class World;

// One binding (означивание) of a rule: every parameter replaced by a term.
struct GroundRule
{
    Id rule = 0;
    RuleType type = RuleType::Action;
    QList<Id> binding;                 // the term of each parameter, in parameter order
    std::vector<FactId> pre, add, del; // distinct, in the order the rule writes them
    int threshold = DefaultThreshold;
    int probability = -1; // Event rules: percent per step; -1 when the model gives none
};

// The model grounded for one context: what the planner, the validator and the
// simulator search. Only what is reachable from the context is ground
// (relaxed reachability: a binding is made once all its preconditions can
// hold), never the cross product of the parameters' types.
struct Grounding
{
    // The context's facts closed under the static Logic rules, with validities.
    Validities initial;
    // Predicates some Action rule changes, and the heads of Logic rules that
    // read them: their facts change from step to step. The others are static.
    QSet<Id> fluentPredicates;
    std::vector<GroundRule> actions;     // Action rules with effects: the planner's operators
    std::vector<GroundRule> events;      // Event rules whose preconditions can hold
    std::vector<GroundRule> derivations; // Logic rules over changing facts, re-derived every step
    std::vector<GroundRule> statics;     // with keepStatics: the static Logic bindings that applied
    std::vector<char> reachable;         // per FactId: can hold in some state
    qsizetype reachableFacts = 0;
    QStringList warnings;    // rules the grounding could not read (a checker error names them)
    bool overflowed = false; // stopped at GroundingOptions::maxBindings: incomplete

    bool isStatic(const FactTable &facts, FactId f) const
    {
        return !fluentPredicates.contains(facts.predicate(f));
    }
    // Predicates an Event rule changes: static for the planner (the robot
    // cannot change them), but a plan must still check their facts.
    QSet<Id> eventPredicates;
    // A certain fact nothing changes: the map, never worth checking in a plan.
    bool isMap(const FactTable &facts, FactId f) const
    {
        const auto it = initial.find(f);
        return isStatic(facts, f) && !eventPredicates.contains(facts.predicate(f)) &&
               it != initial.end() && it->second == 100;
    }
};

struct GroundingOptions
{
    const std::atomic<bool> *cancel = nullptr;
    // Keep the static Logic bindings that applied, for a simulated world that
    // re-closes a sample of the context's facts under them.
    bool keepStatics = false;
    // Bindings examined in all before the grounding gives up (Grounding::overflowed).
    qsizetype maxBindings = 1'000'000;
};

// Grounds the world's rules from the context's facts. Static Logic rules are
// evaluated here, once, to a fixpoint: a derived fact gets the minimum
// validity of the facts it is derived from, and the highest such value over
// its derivations (a rule applies only when they reach its threshold).
Grounding ground(World &world, const Validities &context, const GroundingOptions &options = {});

// The binding of one rule to the given terms (one per parameter, constants
// included), without checking that they fit the parameters' types: what a
// plan written by hand names. nullopt when the rule cannot be read or the
// number of terms differs.
std::optional<GroundRule> bindRule(World &world, const Rule &rule, const QList<Id> &terms);

// Every binding of the rules whose preconditions all hold in state with at
// least the rule's threshold: what can apply or fire there. In the rules'
// order, each rule's bindings in a fixed order.
std::vector<GroundRule>
applicable(World &world, const std::vector<const Rule *> &rules, const Validities &state);

} // namespace sema::reason
