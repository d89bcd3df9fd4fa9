#pragma once

#include <QList>
#include <QString>

#include <optional>

namespace sema {

using Id = qint64;

// Fixed IDs of the service rows (DESIGN §2) and of the rows `init` creates.
enum class PredicateType : int {
    Property = 1,
    Classification = 2,
    State = 3,
    Position = 4,
    PartOf = 5,
};
enum class RuleType : int { Logic = 1, Action = 2, Event = 3 };
enum class Section : int { Precondition = 1, EffectAdd = 2, EffectDel = 3 };
constexpr int SectionCount = 3;
constexpr int RuleTypeCount = 3;
inline int sectionIndex(Section s)
{
    return static_cast<int>(s) - 1;
}

constexpr Id RootTermId = 1;                // Терм
constexpr Id ClassificationPredicateId = 1; // ЭТО(Терм, Терм)
constexpr int DefaultThreshold = 50;

struct Term
{
    Id id = 0;
    QString name;
    QString desc;
    bool deleted = false;
    friend bool operator==(const Term &, const Term &) = default;
};

struct Predicate
{
    Id id = 0;
    QString name;
    QString desc;
    int typeId = static_cast<int>(PredicateType::Property);
    QList<Id> slots; // slot i (0-based) holds the type-term of PredicateTerms.TermNo i+1
    bool deleted = false;
    friend bool operator==(const Predicate &, const Predicate &) = default;
};

// A proposition (Высказывание): a predicate applied to terms.
struct Prop
{
    Id id = 0;
    Id predicateId = 0;
    QList<Id> terms;
    bool deleted = false;
    friend bool operator==(const Prop &, const Prop &) = default;
};

struct Group
{
    Id id = 0;
    QString name; // empty in a paper-schema file: the group is then named by its ID
    QString desc;
    bool deleted = false;
    friend bool operator==(const Group &, const Group &) = default;
};

struct Membership
{
    Id groupId = 0;
    Id propId = 0;
    int validity = 100;
    friend bool operator==(const Membership &, const Membership &) = default;
};

struct RuleParam
{
    Id typeTermId = 0;
    QString varName; // "?x"; empty for a fixed constant parameter (typeTermId is the constant)
    bool isConstant() const { return varName.isEmpty(); }
    friend bool operator==(const RuleParam &, const RuleParam &) = default;
};

// One slot of a rule statement: a variable (termId is its type) or a constant term.
struct Arg
{
    bool isVar = false;
    QString varName;
    Id termId = 0;
    friend bool operator==(const Arg &, const Arg &) = default;
};

struct Statement
{
    Id predicateId = 0;
    QList<Arg> args;
    friend bool operator==(const Statement &, const Statement &) = default;
};

struct Rule
{
    Id id = 0;
    QString name;
    QString desc;
    int typeId = static_cast<int>(RuleType::Action);
    QList<RuleParam> params;
    QList<Statement> sections[SectionCount];
    std::optional<int> threshold;   // extension; DefaultThreshold when absent
    std::optional<int> probability; // extension, for Event rules
    bool deleted = false;

    QList<Statement> &section(Section s) { return sections[sectionIndex(s)]; }
    const QList<Statement> &section(Section s) const { return sections[sectionIndex(s)]; }
    int effectiveThreshold() const { return threshold.value_or(DefaultThreshold); }
    bool operator==(const Rule &o) const
    {
        return id == o.id && name == o.name && desc == o.desc && typeId == o.typeId &&
               params == o.params && sections[0] == o.sections[0] && sections[1] == o.sections[1] &&
               sections[2] == o.sections[2] && threshold == o.threshold &&
               probability == o.probability && deleted == o.deleted;
    }
};

struct ScriptFact
{
    Id propId = 0;
    bool control = false;
    friend bool operator==(const ScriptFact &, const ScriptFact &) = default;
};

struct ScriptStep
{
    bool isScript = false; // RuleOrScript: 0 an Action rule, 1 a Script
    Id ruleOrScriptId = 0;
    QList<Id> terms;         // rule steps only (ScriptActionTerms)
    QList<ScriptFact> facts; // checked after the step
    friend bool operator==(const ScriptStep &, const ScriptStep &) = default;
};

struct Script
{
    Id id = 0;
    QString name;
    QString desc;
    QList<ScriptFact> precondition; // step 0
    QList<ScriptStep> steps;        // step i+1
    bool deleted = false;
    friend bool operator==(const Script &, const Script &) = default;
};

enum class ExpectedOutcome : int { Plan = 1, NoPlan = 0 };

// A saved goal with its context and expected outcome: the model's own regression test.
struct Task
{
    Id id = 0;
    QString name;
    QString desc;
    QList<Id> context; // groups, in order; later ones override earlier ones
    QList<Id> goal;    // props
    ExpectedOutcome expect = ExpectedOutcome::Plan;
    std::optional<int> maxSteps;
    std::optional<int> minValidity;
    std::optional<int> minSuccess; // percent of simulated runs
    std::optional<int> runs;
    bool deleted = false;
    friend bool operator==(const Task &, const Task &) = default;
};

} // namespace sema
