#include "model/rows.h"

#include "model/sqlutil.h"
#include "store/schema.h"
#include "store/writer.h"
#include "util/text.h"

namespace sema::rows {

namespace {

QVariant optional(std::optional<int> v)
{
    return v ? QVariant(*v) : QVariant();
}

QVariantMap withId(QVariantMap row, Id id)
{
    row.insert(L("ID"), id);
    return row;
}

} // namespace

QVariantMap predicate(const Predicate &p)
{
    return {{L("Name"), p.name},
            {L("Desc"), p.desc},
            {L("TypeID"), p.typeId},
            {L("TermCount"), int(p.slots.size())}};
}

QVariantMap rule(const Rule &r)
{
    return {{L("Name"), r.name},
            {L("Desc"), r.desc},
            {L("TypeID"), r.typeId},
            {L("ParamCount"), int(r.params.size())},
            {L("Threshold"), optional(r.threshold)},
            {L("Probability"), optional(r.probability)}};
}

QVariantMap script(const Script &s)
{
    return {{L("Name"), s.name}, {L("Desc"), s.desc}, {L("StepCount"), int(s.steps.size())}};
}

QVariantMap task(const Task &t)
{
    return {{L("Name"), t.name},
            {L("Desc"), t.desc},
            {L("Expect"), int(t.expect)},
            {L("MaxSteps"), optional(t.maxSteps)},
            {L("MinValidity"), optional(t.minValidity)},
            {L("MinSuccess"), optional(t.minSuccess)},
            {L("Runs"), optional(t.runs)}};
}

Status insertTerm(Writer &w, const Term &t)
{
    return w.insertRow(L("Terms"), {t.id, t.name, t.desc});
}

Status insertProp(Writer &w, const Prop &p)
{
    for (qsizetype i = 0; i < p.terms.size(); ++i)
        if (Status s = w.insertRow(L("Props"), {p.id, int(i + 1), p.predicateId, p.terms[i]}); !s)
            return s;
    return {};
}

Status insertPredicate(Writer &w, const Predicate &p)
{
    if (Status s = w.insert(L("Predicates"), withId(predicate(p), p.id)); !s)
        return s;
    return writePredicateSlots(w, p);
}

Status insertGroup(Writer &w, const Group &g)
{
    return w.insert(L("Groups"), {{L("ID"), g.id}, {L("Name"), g.name}, {L("Desc"), g.desc}});
}

Status insertRule(Writer &w, const Rule &r)
{
    if (Status s = w.insert(L("Rules"), withId(rule(r), r.id)); !s)
        return s;
    return writeRuleBody(w, r);
}

Status insertScriptRow(Writer &w, const Script &s)
{
    return w.insert(L("Scripts"), withId(script(s), s.id));
}

Status insertScript(Writer &w, const Script &s)
{
    if (Status st = insertScriptRow(w, s); !st)
        return st;
    return writeScriptBody(w, s);
}

Status insertTask(Writer &w, const Task &t)
{
    if (Status s = w.insert(L("Tasks"), withId(task(t), t.id)); !s)
        return s;
    return writeTaskBody(w, t);
}

Status writeRuleBody(Writer &w, const Rule &r)
{
    for (qsizetype i = 0; i < r.params.size(); ++i)
        if (Status s = w.insert(L("RuleVariables"), {{L("RuleID"), r.id},
                                                     {L("VarNo"), int(i + 1)},
                                                     {L("VarTermID"), r.params[i].typeTermId},
                                                     {L("VarName"), r.params[i].varName}});
            !s)
            return s;
    for (int sec = 0; sec < SectionCount; ++sec)
        for (qsizetype n = 0; n < r.sections[sec].size(); ++n) {
            const Statement &st = r.sections[sec][n];
            for (qsizetype a = 0; a < st.args.size(); ++a)
                if (Status s = w.insert(
                        L("RuleStatements"),
                        {{L("RuleID"), r.id},
                         {L("TypeID"), sec + 1},
                         {L("PredicateNo"), int(n + 1)},
                         {L("TermNo"), int(a + 1)},
                         {L("PredicateID"), st.predicateId},
                         {L("VarOrTerm"), st.args[a].isVar ? 1 : 0},
                         {L("VarName"), st.args[a].isVar ? st.args[a].varName : QString(L(""))},
                         {L("TermID"), st.args[a].termId}});
                    !s)
                    return s;
        }
    return {};
}

Status writeScriptBody(Writer &w, const Script &sc)
{
    auto writeFacts = [&](const QList<ScriptFact> &facts, int step) -> Status {
        for (qsizetype n = 0; n < facts.size(); ++n)
            if (Status s = w.insert(L("ScriptConditions"), {{L("ScriptID"), sc.id},
                                                            {L("StepNo"), step},
                                                            {L("FactID"), facts[n].propId},
                                                            {L("Contr"), facts[n].control ? 1 : 0},
                                                            {L("FactNo"), int(n + 1)}});
                !s)
                return s;
        return {};
    };
    if (Status s = writeFacts(sc.precondition, 0); !s)
        return s;
    for (qsizetype i = 0; i < sc.steps.size(); ++i) {
        const ScriptStep &st = sc.steps[i];
        const int no = int(i + 1);
        if (Status s = w.insert(L("ScriptActions"), {{L("ScriptID"), sc.id},
                                                     {L("StepNo"), no},
                                                     {L("RuleOrScript"), st.isScript ? 1 : 0},
                                                     {L("RuleOrScriptID"), st.ruleOrScriptId}});
            !s)
            return s;
        if (!st.isScript)
            for (qsizetype t = 0; t < st.terms.size(); ++t)
                if (Status s = w.insert(L("ScriptActionTerms"), {{L("ScriptID"), sc.id},
                                                                 {L("StepNo"), no},
                                                                 {L("TermNo"), int(t + 1)},
                                                                 {L("TermID"), st.terms[t]}});
                    !s)
                    return s;
        if (Status s = writeFacts(st.facts, no); !s)
            return s;
    }
    return {};
}

Status writeTaskBody(Writer &w, const Task &t)
{
    for (qsizetype i = 0; i < t.context.size(); ++i)
        if (Status s = w.insert(
                L("TaskGroups"),
                {{L("TaskID"), t.id}, {L("Pos"), int(i + 1)}, {L("GroupID"), t.context[i]}});
            !s)
            return s;
    for (qsizetype i = 0; i < t.goal.size(); ++i)
        if (Status s = w.insert(
                L("TaskGoals"),
                {{L("TaskID"), t.id}, {L("GoalNo"), int(i + 1)}, {L("FactID"), t.goal[i]}});
            !s)
            return s;
    return {};
}

Status writePredicateSlots(Writer &w, const Predicate &p)
{
    for (qsizetype i = 0; i < p.slots.size(); ++i)
        if (Status s = w.insert(
                L("PredicateTerms"),
                {{L("PredicateID"), p.id}, {L("TermNo"), int(i + 1)}, {L("TermID"), p.slots[i]}});
            !s)
            return s;
    return {};
}

Status
removeChildren(Writer &w, const Database &db, const QString &table, const QString &owner, Id id)
{
    const schema::Table &t = schema::table(table);
    QSqlQuery q = runQuery(
        db, L("SELECT %1 FROM %2 WHERE %3 = ?").arg(t.keys.join(L(",")), table, owner), {id});
    QList<QVariantList> keys;
    while (q.next()) {
        QVariantList key;
        for (int i = 0; i < t.keys.size(); ++i)
            key << q.value(i);
        keys << key;
    }
    for (const QVariantList &key : std::as_const(keys))
        if (Status s = w.remove(table, key); !s)
            return s;
    return {};
}

} // namespace sema::rows
