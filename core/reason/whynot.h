#pragma once

#include "model/types.h"
#include "notation/keywords.h"
#include "reason/facts.h"
#include "reason/planformat.h"

#include <QJsonObject>
#include <QList>
#include <QSet>
#include <QString>

#include <optional>
#include <vector>

namespace sema::reason {

class World;
struct Grounding;

// "Why not?" (docs/planner.md): why a rule the user expected to apply does
// not, and why goals have no plan. Pure functions of a World and a state.

// One bound precondition judged in a state: it holds (validity at least the
// rule's threshold), is missing (no validity), or holds below the threshold.
struct PreconditionVerdict
{
    enum class Kind { Holds, Missing, BelowThreshold };
    FactId fact = NoFact;
    Kind kind = Kind::Missing;
    int validity = 0; // in the state; 0 when missing
    int threshold = DefaultThreshold;
};

// A pinned term that does not fit its parameter: not below its type, or not
// the constant a constant parameter is.
struct TypeMismatch
{
    int param = 0; // index into the rule's parameters
    Id term = 0;   // the term given
    Id type = 0;   // the parameter's type-term (the constant, for a constant parameter)
    bool constant = false;
};

struct BindingExplanation
{
    QList<Id> terms; // one per parameter, as bound (a constant parameter is its constant)
    std::vector<PreconditionVerdict> preconditions; // distinct, in the rule's order
    std::vector<TypeMismatch> mismatches;
    std::vector<std::pair<FactId, int>> effects; // Effect+ facts, with their validity in the state
    bool applies = false;
    int validity = 0; // when it applies: what its Effect+ facts get (the preconditions' minimum)

    int failing() const;
};

struct RuleExplanation
{
    Id rule = 0;
    int threshold = DefaultThreshold;
    std::vector<BindingExplanation> bindings; // most promising first, at most maxBindings
    qint64 total = 0;       // bindings in the cross product of the free parameters' types
    qint64 considered = 0;  // of them, enumerated (at most MaxEnumerated)
    bool truncated = false; // the cross product was larger than MaxEnumerated
    qint64 applying = 0;    // bindings that apply: all of them, even when truncated
    QString error;          // the rule cannot be read, or fixed has the wrong size

    bool applies() const { return applying > 0; }
};

// Past this many bindings of the free parameters the enumeration stops (and
// says so); the count of bindings that apply is exact regardless.
constexpr qint64 MaxEnumerated = 100000;

// The state the planner, the validator and the simulator start from in a
// context: its facts closed under the static Logic rules (ground()) and under
// the Logic rules over changing facts (their derived facts).
Validities plannerState(World &world, const QList<Id> &context);
Validities plannerState(World &world, const Grounding &g);

// Every binding of rule in state (parameters over world.below(type), a
// constant parameter fixed), each precondition judged. fixed, when not
// empty, has one entry per parameter: a pinned term is used even when it does
// not fit (a TypeMismatch, which makes the binding fail). Bindings are
// ordered by the number of failures (failing preconditions and mismatches),
// then in the rule's order (the first parameter varies slowest).
RuleExplanation explainRule(World &world,
                            const Rule &rule,
                            const Validities &state,
                            const QList<std::optional<Id>> &fixed = {},
                            int maxBindings = 50);

// A binding of an Action or Logic rule that would add a fact, and what it
// needs that never reaches its threshold in the relaxed planning graph
// (verdicts against the best validity any state reaches; Holds ones left out).
struct Blocker
{
    Id rule = 0;
    QList<Id> terms; // empty when a term of the fact does not fit (mismatches say which)
    std::vector<PreconditionVerdict> failing;
    std::vector<TypeMismatch> mismatches; // a term of the fact that does not fit
    int validity = 0; // with no failing precondition: the validity it gives the fact
};

// Why a fact never holds with the validity it needs.
struct FactWhy
{
    FactId fact = NoFact;
    int need = DefaultThreshold;   // the goal threshold, or the threshold of the rule reading it
    int validity = 0;              // in the starting state
    int best = 0;                  // the highest validity any state reaches (relaxed)
    bool noAdder = false;          // no Action or Logic rule's Effect+ matches it
    qint64 adders = 0;             // bindings of such rules that would add it (considered)
    std::vector<Blocker> blockers; // the most promising few
};

struct GoalVerdict
{
    enum class Kind { Holds, Reachable, Unreachable };
    FactId fact = NoFact;
    Kind kind = Kind::Unreachable;
    int validity = 0; // in the starting state
    int level =
        -1; // the first level of the relaxed planning graph where it holds at the goal threshold
    int best = 0; // its validity there (Unreachable: the highest it ever gets, 0 when never)
    bool groundReachable = false; // the grounding's reachability (PlanResult::unreachable's test)
};

struct GoalExplanation
{
    int threshold = DefaultThreshold; // Planner::GoalThreshold
    int levelOff = 0; // the relaxed graph levels off there: no later level adds or raises a fact
    std::vector<GoalVerdict> goals;
    // The unreachable goals, and then (up to a depth) the changing facts that
    // block them, each once.
    std::vector<FactWhy> why;
    // Predicates some Action rule changes (Grounding::fluentPredicates): a
    // missing fact of another one is the context's to give.
    QSet<Id> changing;

    bool reachable() const;
    const FactWhy *whyOf(FactId f) const;
};

// Each goal in the context: holds already, reachable at the earliest level of
// the relaxed planning graph (thresholds and the goal threshold respected,
// Effect- ignored: a lower bound on the plan's parallel steps), or
// unreachable, and then why.
GoalExplanation
explainGoals(World &world, const QList<Id> &context, const std::vector<FactId> &goals);
// From a state rather than a context (as Planner::plan): what the Monitor
// believes after a plan went wrong.
GoalExplanation
explainGoals(World &world, const Validities &state, const std::vector<FactId> &goals);

// The explanations as text in the paper's notation (messages translatable,
// context "WhyNot") and as JSON.
class WhyPrinter final
{
public:
    explicit WhyPrinter(const World &world, notation::Language lang = notation::Language::Russian);

    QString text(const Rule &rule, const RuleExplanation &e) const;
    QJsonObject json(const Rule &rule, const RuleExplanation &e) const;
    QString text(const GoalExplanation &e) const;
    QJsonObject json(const GoalExplanation &e) const;

    // One line on a precondition: "below the threshold: … has validity 30 < 50".
    QString verdict(const PreconditionVerdict &v, bool relaxed = false) const;
    QString mismatch(const Rule &rule, const TypeMismatch &m) const;

private:
    QJsonObject json(const PreconditionVerdict &v) const;
    QJsonObject json(const Rule &rule, const TypeMismatch &m) const;
    void
    whyText(const GoalExplanation &e, FactId f, int depth, QSet<FactId> &done, QString &out) const;

    const World &m_world;
    PlanPrinter m_printer;
};

} // namespace sema::reason
