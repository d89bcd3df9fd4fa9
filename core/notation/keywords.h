#pragma once

#include <QString>

namespace sema::notation {

// Every keyword of the notation, with its Russian (printed) and English spelling.
enum class Keyword {
    None,
    // headers
    Terms,
    Predicates,
    Group,
    Props,
    Logic,
    Action,
    Event,
    Plan,
    Task,
    // rule sections
    Parameters,
    Precondition,
    EffectAdd,
    EffectDel,
    Threshold,
    Probability,
    Description,
    // task sections
    Context,
    Goal,
    Expect,
    MaxSteps,
    MinValidity,
    MinSuccess,
    Runs,
    // words
    Is,
    ExpectPlan,
    ExpectNoPlan,
};

enum class Language { Russian, English };

Keyword keyword(const QString &word);
QString spelling(Keyword k, Language lang);
// The header a rule of this RuleTypes ID is written under (Логика, Действие, Событие).
Keyword ruleHeader(int typeId);
bool isHeader(Keyword k);
// The English spelling of the paper's five predicate types (PredicateTypes IDs
// 1..5); empty for other IDs, which print under their database name.
QString englishPredicateType(int typeId);

// A word that cannot stand unquoted for a name (это, is).
bool isReservedWord(const QString &word);

} // namespace sema::notation
