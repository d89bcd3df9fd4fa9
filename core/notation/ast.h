#pragma once

#include <QList>
#include <QString>
#include <QStringList>

#include <optional>

namespace sema::notation {

// A place in a text file, 1-based; column counts characters.
struct Pos
{
    int line = 0;
    int column = 0;
};

struct Name
{
    QString text;
    Pos pos;
};

// PREDICATE(Term, …) or, for classification, "A это B" (predicate empty).
struct FactAst
{
    Name predicate;
    QList<Name> terms;
    bool isClassification = false;
    bool control = false;        // '*' in a plan
    std::optional<int> validity; // ': N' in a group
    Pos pos;
};

struct TermAst
{
    Name name;
    QList<Name> parents;
    std::optional<QString> desc;
};

struct PredicateAst
{
    Name type;
    Name name;
    QList<Name> slots;
    std::optional<QString> desc;
};

struct GroupAst
{
    Name name;
    std::optional<QString> desc;
    QList<FactAst> facts;
};

struct ParamAst
{
    Name type; // the type-term, or the constant of a fixed parameter
    QString var;
};

struct ArgAst
{
    std::optional<Name> term; // type of a variable, or the constant
    QString var;
    Pos pos;
};

struct StatementAst
{
    Name predicate;
    QList<ArgAst> args;
};

struct RuleAst
{
    int type = 0; // RuleType
    Name name;
    QList<ParamAst> params;
    QList<StatementAst> sections[3];
    std::optional<int> threshold;
    std::optional<int> probability;
    std::optional<QString> desc;
    Pos pos;
};

struct StepAst
{
    int no = 0;
    bool isScript = false;
    Name action;
    QList<Name> terms;
    QList<FactAst> facts;
    Pos pos;
};

struct ScriptAst
{
    Name name;
    std::optional<QString> desc;
    QList<FactAst> precondition;
    QList<StepAst> steps;
};

struct TaskAst
{
    Name name;
    std::optional<QString> desc;
    QList<Name> context;
    QList<FactAst> goal;
    bool expectPlan = true;
    std::optional<int> maxSteps, minValidity, minSuccess, runs;
};

struct Document
{
    QString file;
    QList<TermAst> terms;
    QList<PredicateAst> predicates;
    QList<GroupAst> groups;
    QList<FactAst> ungroupedProps;
    QList<RuleAst> rules;
    QList<ScriptAst> scripts;
    QList<TaskAst> tasks;
    QStringList warnings; // "file:line:col: …", for what the parser accepted leniently
};

} // namespace sema::notation
