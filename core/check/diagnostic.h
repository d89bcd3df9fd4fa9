#pragma once

#include "model/types.h"

#include <QList>
#include <QString>

namespace sema::check {

enum class Severity { Error, Warning };

// The element a diagnostic belongs to: where the editor shows it.
enum class Kind { Model, Term, Predicate, Prop, Group, Rule, Script, Task };

struct ElementRef
{
    Kind kind = Kind::Model;
    Id id = 0;
    Id member = 0; // groups: the prop whose membership the diagnostic is about
    friend bool operator==(const ElementRef &, const ElementRef &) = default;
    friend auto operator<=>(const ElementRef &, const ElementRef &) = default;
};
size_t qHash(const ElementRef &e, size_t seed = 0);

// The part of the element: a column or a numbered part of it.
enum class Part {
    Whole,
    Name,
    Desc,
    Type,      // TypeID
    Count,     // TermCount, ParamCount, StepCount
    TermTypes, // the term's TermTypes rows
    Slot,      // index: TermNo
    Member,    // index: the prop's ID (PropGroups)
    Param,     // index: VarNo
    Statement, // index: section (1 precondition, 2 effect+, 3 effect-), sub: PredicateNo
    Threshold,
    Probability,
    Step,      // index: StepNo
    Condition, // index: StepNo (0 the precondition), sub: FactID
    Context,   // index: position
    Goal,      // index: GoalNo
    Key,       // index: the repeated key (model.duplicate-key)
};

struct Field
{
    Part part = Part::Whole;
    qint64 index = 0, sub = 0;
    friend bool operator==(const Field &, const Field &) = default;
    friend auto operator<=>(const Field &, const Field &) = default;
};

// A message argument, kept as IDs and numbers: the text is made when the
// diagnostic is shown, with the names and the language of that moment.
struct Arg
{
    // Terms: a list of terms; Path: terms each это the next; Scripts: a chain of
    // calls; Robot: the robot itself (the object of a one-slot State predicate).
    enum Type {
        Number,
        Text,
        Term,
        Terms,
        Path,
        Predicate,
        Prop,
        Rule,
        Script,
        Scripts,
        Ids,
        Robot
    };
    Type type = Number;
    qint64 n = 0;
    QString text;
    QList<Id> ids;
    friend bool operator==(const Arg &, const Arg &) = default;
    friend auto operator<=>(const Arg &a, const Arg &b)
    {
        if (auto c = a.type <=> b.type; c != 0)
            return c;
        if (auto c = a.n <=> b.n; c != 0)
            return c;
        if (auto c = QString::compare(a.text, b.text) <=> 0; c != 0)
            return c;
        return std::lexicographical_compare_three_way(a.ids.begin(), a.ids.end(), b.ids.begin(),
                                                      b.ids.end());
    }
};

inline Arg number(qint64 n)
{
    return {Arg::Number, n, {}, {}};
}
inline Arg text(const QString &s)
{
    return {Arg::Text, 0, s, {}};
}
inline Arg ref(Arg::Type type, Id id)
{
    return {type, id, {}, {}};
}
// A list that names the first few of total: rendered "…, and N more".
inline Arg list(Arg::Type type, const QList<Id> &ids, qint64 total = 0)
{
    return {type, total, {}, ids};
}

// The checks, in the order of docs/checks.md.
enum class CheckId {
    TermEmptyName,
    TermDuplicateName,
    TermNaming,
    TermDescTooLong,
    TermCycle,
    TermStaleClosure,
    TermOutsideHierarchy,
    TermSameVolume,
    PredicateEmptyName,
    PredicateDuplicateName,
    PredicateNameCase,
    PredicateDescTooLong,
    PredicateTermCount,
    PredicateSlotNumbering,
    PredicateMissingTerm,
    PredicateConstantSlot,
    PredicateUnknownType,
    PredicateClassificationArity,
    PropMissingPredicate,
    PropMixedPredicates,
    PropArity,
    PropSlotNumbering,
    PropMissingTerm,
    PropSlotType,
    PropDuplicate,
    PropNoGroup,
    GroupValidityRange,
    GroupDuplicateMember,
    GroupMissingProp,
    GroupConflictingStates,
    RuleEmptyName,
    RuleDuplicateName,
    RuleDescTooLong,
    RuleUnknownType,
    RuleParamCount,
    RuleParamNumbering,
    RuleVarName,
    RuleDuplicateVar,
    RuleMissingTerm,
    RuleMissingPredicate,
    RuleStatementArity,
    RuleUndeclaredVar,
    RuleEffectVarNotParam,
    RuleVarTypeMismatch,
    RuleConstantSlotType,
    RuleVarSlotType,
    RuleVarSlotPartial,
    RuleUnusedParam,
    RuleThresholdRange,
    RuleProbabilityRange,
    RuleEventWithoutProbability,
    RuleProbabilityNotEvent,
    RuleNeverApplicable,
    ScriptEmptyName,
    ScriptDuplicateName,
    ScriptDescTooLong,
    ScriptStepCount,
    ScriptStepNumbering,
    ScriptStepMissing,
    ScriptStepNotAction,
    ScriptStepTermCount,
    ScriptStepTermType,
    ScriptStepFixedParam,
    ScriptMissingTerm,
    ScriptSubscriptCycle,
    ScriptConditionMissingProp,
    ScriptControlInEmpty,
    TaskContextMissingGroup,
    TaskGoalMissing,
    TaskGoalMissingPredicate,
    TaskGoalMissingTerm,
    TaskGoalArity,
    ModelNoRoot,
    ModelDuplicateKey,
    Count_
};

struct Diagnostic
{
    CheckId check = CheckId::ModelNoRoot;
    ElementRef element;
    Field field;
    QList<Arg> args;
    friend bool operator==(const Diagnostic &, const Diagnostic &) = default;
    friend auto operator<=>(const Diagnostic &a, const Diagnostic &b)
    {
        if (auto c = a.element <=> b.element; c != 0)
            return c;
        if (auto c = a.field <=> b.field; c != 0)
            return c;
        if (auto c = a.check <=> b.check; c != 0)
            return c;
        return std::lexicographical_compare_three_way(a.args.begin(), a.args.end(), b.args.begin(),
                                                      b.args.end());
    }
};

// What a check is: its stable id, severity and texts (English source strings of
// the "Checks" translation context; %1… are the diagnostic's args).
struct CheckInfo
{
    CheckId check;
    const char *id;
    Severity severity;
    const char *message;
    const char *fix; // nullptr when no fix is obvious
    bool repairedByExport = false;
};
const CheckInfo &info(CheckId check);

} // namespace sema::check
