// Edits of rules, scripts and tasks.
#include "model.h"
#include "model/rows.h"
#include "model/sqlutil.h"
#include "model/validation.h"
#include "store/database.h"
#include "store/writer.h"
#include "util/text.h"

namespace sema {

using validation::checkDesc;
using validation::checkPercent;

// ---------------------------------------------------------------- rules

Status Model::checkRule(const Rule &r) const
{
    if (Status s = checkName(tr("Rule"), r.name); !s)
        return s;
    if (Status s = checkDesc(tr("rule"), r.name, r.desc); !s)
        return s;
    if (r.typeId < 1 || r.typeId > RuleTypeCount)
        return Error{tr("rule '%1' has unknown type %2 (expected Логика, Действие or Событие)")
                         .arg(r.name)
                         .arg(r.typeId)};
    if (Status s = checkPercent(tr("the threshold"), r.name, r.threshold); !s)
        return s;
    if (Status s = checkPercent(tr("the probability"), r.name, r.probability); !s)
        return s;
    QSet<QString> vars;
    for (qsizetype i = 0; i < r.params.size(); ++i) {
        const RuleParam &p = r.params[i];
        std::optional<Term> t = term(p.typeTermId);
        if (!t || t->deleted)
            return Error{tr("parameter %1 of rule '%2' names no term (ID %3)")
                             .arg(i + 1)
                             .arg(r.name)
                             .arg(p.typeTermId)};
        if (!p.varName.isEmpty() && vars.contains(p.varName))
            return Error{tr("rule '%1' declares parameter %2 twice").arg(r.name, p.varName)};
        vars.insert(p.varName);
    }
    for (int sec = 0; sec < SectionCount; ++sec)
        for (const Statement &st : r.sections[sec]) {
            std::optional<Predicate> p = predicate(st.predicateId);
            if (!p || p->deleted)
                return Error{
                    tr("rule '%1' names no predicate (ID %2)").arg(r.name).arg(st.predicateId)};
            if (st.args.size() != p->slots.size())
                return Error{tr("rule '%1': %2 takes %3 terms, not %4")
                                 .arg(r.name, p->name)
                                 .arg(p->slots.size())
                                 .arg(st.args.size())};
            for (const Arg &a : st.args) {
                std::optional<Term> t = term(a.termId);
                if (!t || t->deleted)
                    return Error{tr("rule '%1': %2 names no term (ID %3)")
                                     .arg(r.name, p->name)
                                     .arg(a.termId)};
                if (a.isVar && a.varName.isEmpty())
                    return Error{
                        tr("rule '%1': a variable of %2 has no name").arg(r.name, p->name)};
            }
        }
    if (std::optional<Id> other = ruleId(r.name); other && *other != r.id)
        return Error{tr("a rule named '%1' already exists (ID %2)").arg(r.name).arg(*other)};
    return {};
}

Result<Edit> Model::createRule(const Rule &input)
{
    return edit(tr("Create rule %1").arg(input.name), [&](Writer &w) -> Result<Id> {
        Rule r = input;
        Result<Id> id = nextId(L("Rules"));
        if (!id)
            return id;
        r.id = *id;
        if (Status s = checkRule(r); !s)
            return Error{s.error()};
        if (Status s = rows::insertRule(w, r); !s)
            return Error{s.error()};
        return r.id;
    });
}

Result<Edit> Model::updateRule(const Rule &r)
{
    std::optional<Rule> old = rule(r.id);
    if (!old || old->deleted)
        return Error{tr("no rule with ID %1").arg(r.id)};
    return edit(tr("Change rule %1").arg(old->name), [&](Writer &w) -> Result<Id> {
        if (Status s = checkRule(r); !s)
            return Error{s.error()};
        if (Status s = w.update(L("Rules"), {r.id}, rows::rule(r)); !s)
            return Error{s.error()};
        for (const char *t : {"RuleVariables", "RuleStatements"})
            if (Status s = rows::removeChildren(w, m_db, L(t), L("RuleID"), r.id); !s)
                return Error{s.error()};
        if (Status s = rows::writeRuleBody(w, r); !s)
            return Error{s.error()};
        return r.id;
    });
}

Result<Edit> Model::deleteRule(Id id)
{
    QSqlQuery used = runQuery(m_db,
                              L("SELECT s.Name FROM ScriptActions a JOIN Scripts s ON s.ID = "
                                "a.ScriptID AND s.Deleted = 0 WHERE a.RuleOrScript = 0 AND "
                                "a.RuleOrScriptID = ?"),
                              {id});
    if (used.next())
        return Error{
            tr("rule %1 is a step of script %2; remove that step first")
                .arg(rule(id) ? rule(id)->name : QString::number(id), used.value(0).toString())};
    return setDeleted(L("Rules"), id, true, tr("rule"));
}

Result<Edit> Model::restoreRule(Id id)
{
    return setDeleted(L("Rules"), id, false, tr("rule"));
}

// ---------------------------------------------------------------- scripts

Status Model::checkScript(const Script &sc) const
{
    if (Status s = checkName(tr("Script"), sc.name); !s)
        return s;
    if (Status s = checkDesc(tr("script"), sc.name, sc.desc); !s)
        return s;
    auto checkFacts = [&](const QList<ScriptFact> &facts, int step) -> Status {
        QSet<Id> seen;
        for (const ScriptFact &f : facts) {
            std::optional<Prop> p = prop(f.propId);
            if (!p || p->deleted)
                return Error{tr("script '%1', step %2: no prop with ID %3")
                                 .arg(sc.name)
                                 .arg(step)
                                 .arg(f.propId)};
            if (seen.contains(f.propId))
                return Error{tr("script '%1', step %2: %3 is listed twice")
                                 .arg(sc.name)
                                 .arg(step)
                                 .arg(propText(p->predicateId, p->terms))};
            seen.insert(f.propId);
        }
        return {};
    };
    if (Status s = checkFacts(sc.precondition, 0); !s)
        return s;
    for (qsizetype i = 0; i < sc.steps.size(); ++i) {
        const ScriptStep &st = sc.steps[i];
        if (st.isScript) {
            if (!script(st.ruleOrScriptId) && st.ruleOrScriptId != sc.id)
                return Error{tr("script '%1', step %2: no script with ID %3")
                                 .arg(sc.name)
                                 .arg(i + 1)
                                 .arg(st.ruleOrScriptId)};
        } else if (const std::optional<Rule> r = rule(st.ruleOrScriptId); !r) {
            return Error{tr("script '%1', step %2: no rule with ID %3")
                             .arg(sc.name)
                             .arg(i + 1)
                             .arg(st.ruleOrScriptId)};
        } else if (r->typeId != int(RuleType::Action)) {
            return Error{tr("script '%1', step %2: %3 is not an Action rule")
                             .arg(sc.name)
                             .arg(i + 1)
                             .arg(r->name)};
        } else if (st.terms.size() != r->params.size()) {
            return Error{tr("script '%1', step %2: %3 takes %4 terms, not %5")
                             .arg(sc.name)
                             .arg(i + 1)
                             .arg(r->name)
                             .arg(r->params.size())
                             .arg(st.terms.size())};
        }
        for (Id t : st.terms)
            if (!term(t))
                return Error{
                    tr("script '%1', step %2: no term with ID %3").arg(sc.name).arg(i + 1).arg(t)};
        if (Status s = checkFacts(st.facts, int(i + 1)); !s)
            return s;
    }
    if (std::optional<Id> other = scriptId(sc.name); other && *other != sc.id)
        return Error{tr("a script named '%1' already exists (ID %2)").arg(sc.name).arg(*other)};
    return {};
}

Result<Edit> Model::createScript(const Script &input)
{
    return edit(tr("Create script %1").arg(input.name), [&](Writer &w) -> Result<Id> {
        Script sc = input;
        Result<Id> id = nextId(L("Scripts"));
        if (!id)
            return id;
        sc.id = *id;
        if (Status s = checkScript(sc); !s)
            return Error{s.error()};
        if (Status s = rows::insertScript(w, sc); !s)
            return Error{s.error()};
        return sc.id;
    });
}

Result<Edit> Model::updateScript(const Script &sc)
{
    std::optional<Script> old = script(sc.id);
    if (!old || old->deleted)
        return Error{tr("no script with ID %1").arg(sc.id)};
    return edit(tr("Change script %1").arg(old->name), [&](Writer &w) -> Result<Id> {
        if (Status s = checkScript(sc); !s)
            return Error{s.error()};
        if (Status s = w.update(L("Scripts"), {sc.id}, rows::script(sc)); !s)
            return Error{s.error()};
        for (const char *t : {"ScriptActions", "ScriptActionTerms", "ScriptConditions"})
            if (Status s = rows::removeChildren(w, m_db, L(t), L("ScriptID"), sc.id); !s)
                return Error{s.error()};
        if (Status s = rows::writeScriptBody(w, sc); !s)
            return Error{s.error()};
        return sc.id;
    });
}

Result<Edit> Model::deleteScript(Id id)
{
    QSqlQuery used = runQuery(m_db,
                              L("SELECT s.Name FROM ScriptActions a JOIN Scripts s ON s.ID = "
                                "a.ScriptID AND s.Deleted = 0 WHERE a.RuleOrScript = 1 AND "
                                "a.RuleOrScriptID = ? AND a.ScriptID <> ?"),
                              {id, id});
    if (used.next())
        return Error{tr("script %1 is a step of script %2; remove that step first")
                         .arg(script(id) ? script(id)->name : QString::number(id),
                              used.value(0).toString())};
    return setDeleted(L("Scripts"), id, true, tr("script"));
}

Result<Edit> Model::restoreScript(Id id)
{
    return setDeleted(L("Scripts"), id, false, tr("script"));
}

// ---------------------------------------------------------------- tasks

Status Model::checkTask(const Task &t) const
{
    if (Status s = checkName(tr("Task"), t.name); !s)
        return s;
    if (Status s = checkDesc(tr("task"), t.name, t.desc); !s)
        return s;
    for (Id g : t.context)
        if (!group(g))
            return Error{tr("task '%1': no group with ID %2").arg(t.name).arg(g)};
    for (Id p : t.goal)
        if (!prop(p))
            return Error{tr("task '%1': no prop with ID %2").arg(t.name).arg(p)};
    if (Status s = checkPercent(tr("the minimum validity"), t.name, t.minValidity); !s)
        return s;
    if (Status s = checkPercent(tr("the minimum success rate"), t.name, t.minSuccess); !s)
        return s;
    if (t.maxSteps && *t.maxSteps < 0)
        return Error{
            tr("task '%1': at most %2 steps (expected 0 or more)").arg(t.name).arg(*t.maxSteps)};
    if (t.runs && *t.runs < 1)
        return Error{tr("task '%1': %2 runs (expected 1 or more)").arg(t.name).arg(*t.runs)};
    if (std::optional<Id> other = taskId(t.name); other && *other != t.id)
        return Error{tr("a task named '%1' already exists (ID %2)").arg(t.name).arg(*other)};
    return {};
}

Result<Edit> Model::createTask(const Task &input)
{
    return edit(tr("Create task %1").arg(input.name), [&](Writer &w) -> Result<Id> {
        Task t = input;
        Result<Id> id = nextId(L("Tasks"));
        if (!id)
            return id;
        t.id = *id;
        if (Status s = checkTask(t); !s)
            return Error{s.error()};
        if (Status s = rows::insertTask(w, t); !s)
            return Error{s.error()};
        return t.id;
    });
}

Result<Edit> Model::updateTask(const Task &t)
{
    std::optional<Task> old = task(t.id);
    if (!old || old->deleted)
        return Error{tr("no task with ID %1").arg(t.id)};
    return edit(tr("Change task %1").arg(old->name), [&](Writer &w) -> Result<Id> {
        if (Status s = checkTask(t); !s)
            return Error{s.error()};
        if (Status s = w.update(L("Tasks"), {t.id}, rows::task(t)); !s)
            return Error{s.error()};
        for (const char *table : {"TaskGroups", "TaskGoals"})
            if (Status s = rows::removeChildren(w, m_db, L(table), L("TaskID"), t.id); !s)
                return Error{s.error()};
        if (Status s = rows::writeTaskBody(w, t); !s)
            return Error{s.error()};
        return t.id;
    });
}

Result<Edit> Model::deleteTask(Id id)
{
    return setDeleted(L("Tasks"), id, true, tr("task"));
}

Result<Edit> Model::restoreTask(Id id)
{
    return setDeleted(L("Tasks"), id, false, tr("task"));
}

} // namespace sema
