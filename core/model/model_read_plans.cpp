// Reads of rules, scripts and tasks, from a Sema model or a paper-schema file.
#include "model.h"
#include "model/sqlutil.h"
#include "store/database.h"
#include "util/text.h"

namespace sema {

// ---------------------------------------------------------------- rules

namespace {

QList<Rule> readRules(const Database &db, const QString &where, const QVariantList &binds)
{
    QList<Rule> out;
    QHash<Id, qsizetype> index;
    if (!db.hasTable(L("Rules")))
        return out;
    QSqlQuery q = runQuery(db,
                           L("SELECT ID, Name, %1, TypeID, ParamCount, %2, %3, %4 FROM Rules WHERE "
                             "%5 ORDER BY ID")
                               .arg(column(db, L("Rules"), L("Desc"), L("''")),
                                    column(db, L("Rules"), L("Threshold")),
                                    column(db, L("Rules"), L("Probability")),
                                    column(db, L("Rules"), L("Deleted"), L("0")), where),
                           binds);
    while (q.next()) {
        Rule r;
        r.id = q.value(0).toLongLong();
        r.name = q.value(1).toString();
        r.desc = q.value(2).toString();
        r.typeId = q.value(3).toInt();
        r.params.resize(qMax(0, q.value(4).toInt()));
        if (!q.value(5).isNull())
            r.threshold = q.value(5).toInt();
        if (!q.value(6).isNull())
            r.probability = q.value(6).toInt();
        r.deleted = q.value(7).toInt() != 0;
        index.insert(r.id, out.size());
        out.append(r);
    }
    if (out.isEmpty())
        return out;
    const QString filter = out.size() == 1 ? L("RuleID = %1").arg(out.first().id) : L("TRUE");
    if (db.hasTable(L("RuleVariables"))) {
        QSqlQuery v = runQuery(db, L("SELECT RuleID, VarNo, VarTermID, VarName FROM RuleVariables "
                                     "WHERE %1 AND %2 ORDER BY RuleID, VarNo")
                                       .arg(filter, db.live(L("RuleVariables"))));
        while (v.next()) {
            auto it = index.find(v.value(0).toLongLong());
            if (it == index.end())
                continue;
            Rule &r = out[*it];
            const int no = v.value(1).toInt();
            if (no < 1)
                continue;
            if (no > r.params.size())
                r.params.resize(no);
            r.params[no - 1] = {v.value(2).toLongLong(), v.value(3).toString()};
        }
    }
    if (db.hasTable(L("RuleStatements"))) {
        QSqlQuery s = runQuery(db, L("SELECT RuleID, TypeID, PredicateNo, TermNo, PredicateID, "
                                     "VarOrTerm, VarName, TermID FROM RuleStatements WHERE %1 AND "
                                     "%2 ORDER BY RuleID, TypeID, PredicateNo, TermNo")
                                       .arg(filter, db.live(L("RuleStatements"))));
        while (s.next()) {
            auto it = index.find(s.value(0).toLongLong());
            const int type = s.value(1).toInt();
            if (it == index.end() || type < 1 || type > SectionCount)
                continue;
            QList<Statement> &sec = out[*it].sections[type - 1];
            const int pno = s.value(2).toInt();
            const int tno = s.value(3).toInt();
            if (pno < 1 || tno < 1)
                continue;
            if (sec.size() < pno)
                sec.resize(pno);
            Statement &st = sec[pno - 1];
            st.predicateId = s.value(4).toLongLong();
            if (st.args.size() < tno)
                st.args.resize(tno);
            st.args[tno - 1] = {s.value(5).toInt() == 1, s.value(6).toString(),
                                s.value(7).toLongLong()};
        }
    }
    return out;
}

} // namespace

QList<Rule> Model::rules() const
{
    return readRules(m_db, m_db.live(L("Rules")), {});
}

std::optional<Rule> Model::rule(Id id) const
{
    const QList<Rule> list = readRules(m_db, L("ID = ?"), {id});
    if (list.isEmpty())
        return std::nullopt;
    return list.first();
}

std::optional<Id> Model::ruleId(const QString &name) const
{
    if (!m_db.hasTable(L("Rules")))
        return std::nullopt;
    QSqlQuery q = runQuery(
        m_db,
        L("SELECT ID FROM Rules WHERE Name = ? AND %1 ORDER BY ID").arg(m_db.live(L("Rules"))),
        {name});
    if (!q.next())
        return std::nullopt;
    return q.value(0).toLongLong();
}

// ---------------------------------------------------------------- scripts

namespace {

QList<Script> readScripts(const Database &db, const QString &where, const QVariantList &binds)
{
    QList<Script> out;
    QHash<Id, qsizetype> index;
    if (!db.hasTable(L("Scripts")))
        return out;
    QSqlQuery q = runQuery(db,
                           L("SELECT ID, Name, %1, StepCount, %2 FROM Scripts WHERE %3 "
                             "ORDER BY ID")
                               .arg(column(db, L("Scripts"), L("Desc"), L("''")),
                                    column(db, L("Scripts"), L("Deleted"), L("0")), where),
                           binds);
    while (q.next()) {
        Script s;
        s.id = q.value(0).toLongLong();
        s.name = q.value(1).toString();
        s.desc = q.value(2).toString();
        s.steps.resize(qMax(0, q.value(3).toInt()));
        s.deleted = q.value(4).toInt() != 0;
        index.insert(s.id, out.size());
        out.append(s);
    }
    if (out.isEmpty())
        return out;
    const QString filter = out.size() == 1 ? L("ScriptID = %1").arg(out.first().id) : L("TRUE");
    auto stepOf = [&](Id scriptId, int no) -> ScriptStep * {
        auto it = index.find(scriptId);
        if (it == index.end() || no < 1)
            return nullptr;
        Script &s = out[*it];
        if (s.steps.size() < no)
            s.steps.resize(no);
        return &s.steps[no - 1];
    };
    if (db.hasTable(L("ScriptActions"))) {
        QSqlQuery a = runQuery(db, L("SELECT ScriptID, StepNo, RuleOrScript, RuleOrScriptID FROM "
                                     "ScriptActions WHERE %1 AND %2")
                                       .arg(filter, db.live(L("ScriptActions"))));
        while (a.next())
            if (ScriptStep *st = stepOf(a.value(0).toLongLong(), a.value(1).toInt())) {
                st->isScript = a.value(2).toInt() == 1;
                st->ruleOrScriptId = a.value(3).toLongLong();
            }
    }
    if (db.hasTable(L("ScriptActionTerms"))) {
        QSqlQuery t = runQuery(db, L("SELECT ScriptID, StepNo, TermNo, TermID FROM "
                                     "ScriptActionTerms WHERE %1 AND %2 ORDER BY ScriptID, StepNo, "
                                     "TermNo")
                                       .arg(filter, db.live(L("ScriptActionTerms"))));
        while (t.next())
            if (ScriptStep *st = stepOf(t.value(0).toLongLong(), t.value(1).toInt())) {
                const int no = t.value(2).toInt();
                if (no < 1)
                    continue;
                if (st->terms.size() < no)
                    st->terms.resize(no);
                st->terms[no - 1] = t.value(3).toLongLong();
            }
    }
    if (db.hasTable(L("ScriptConditions"))) {
        // The paper has no order column; Sema's FactNo extension keeps the order the facts
        // were written in, a paper-schema file is read in FactID order.
        QSqlQuery c =
            runQuery(db, L("SELECT ScriptID, StepNo, FactID, Contr FROM "
                           "ScriptConditions WHERE %1 AND %2 ORDER BY ScriptID, StepNo, "
                           "%3, FactID")
                             .arg(filter, db.live(L("ScriptConditions")),
                                  column(db, L("ScriptConditions"), L("FactNo"), L("0"))));
        while (c.next()) {
            const ScriptFact f{c.value(2).toLongLong(), c.value(3).toInt() != 0};
            const int no = c.value(1).toInt();
            if (no == 0) {
                auto it = index.find(c.value(0).toLongLong());
                if (it != index.end())
                    out[*it].precondition.append(f);
            } else if (ScriptStep *st = stepOf(c.value(0).toLongLong(), no)) {
                st->facts.append(f);
            }
        }
    }
    return out;
}

} // namespace

QList<Script> Model::scripts() const
{
    return readScripts(m_db, m_db.live(L("Scripts")), {});
}

std::optional<Script> Model::script(Id id) const
{
    const QList<Script> list = readScripts(m_db, L("ID = ?"), {id});
    if (list.isEmpty())
        return std::nullopt;
    return list.first();
}

std::optional<Id> Model::scriptId(const QString &name) const
{
    if (!m_db.hasTable(L("Scripts")))
        return std::nullopt;
    QSqlQuery q = runQuery(
        m_db,
        L("SELECT ID FROM Scripts WHERE Name = ? AND %1 ORDER BY ID").arg(m_db.live(L("Scripts"))),
        {name});
    if (!q.next())
        return std::nullopt;
    return q.value(0).toLongLong();
}

// ---------------------------------------------------------------- tasks

namespace {

QList<Task> readTasks(const Database &db, const QString &where, const QVariantList &binds)
{
    QList<Task> out;
    QHash<Id, qsizetype> index;
    if (!db.hasTable(L("Tasks")))
        return out;
    QSqlQuery q = runQuery(db,
                           L("SELECT ID, Name, \"Desc\", Expect, MaxSteps, MinValidity, "
                             "MinSuccess, Runs, Deleted FROM Tasks WHERE %1 ORDER BY ID")
                               .arg(where),
                           binds);
    auto opt = [](const QVariant &v) {
        return v.isNull() ? std::optional<int>() : std::optional<int>(v.toInt());
    };
    while (q.next()) {
        Task t;
        t.id = q.value(0).toLongLong();
        t.name = q.value(1).toString();
        t.desc = q.value(2).toString();
        t.expect = q.value(3).toInt() == 0 ? ExpectedOutcome::NoPlan : ExpectedOutcome::Plan;
        t.maxSteps = opt(q.value(4));
        t.minValidity = opt(q.value(5));
        t.minSuccess = opt(q.value(6));
        t.runs = opt(q.value(7));
        t.deleted = q.value(8).toInt() != 0;
        index.insert(t.id, out.size());
        out.append(t);
    }
    if (out.isEmpty())
        return out;
    const QString filter = out.size() == 1 ? L("TaskID = %1").arg(out.first().id) : L("TRUE");
    QSqlQuery g = runQuery(db, L("SELECT TaskID, GroupID FROM TaskGroups WHERE %1 AND Deleted = 0 "
                                 "ORDER BY TaskID, Pos")
                                   .arg(filter));
    while (g.next())
        if (auto it = index.find(g.value(0).toLongLong()); it != index.end())
            out[*it].context.append(g.value(1).toLongLong());
    QSqlQuery f = runQuery(db, L("SELECT TaskID, FactID FROM TaskGoals WHERE %1 AND Deleted = 0 "
                                 "ORDER BY TaskID, GoalNo")
                                   .arg(filter));
    while (f.next())
        if (auto it = index.find(f.value(0).toLongLong()); it != index.end())
            out[*it].goal.append(f.value(1).toLongLong());
    return out;
}

} // namespace

QList<Task> Model::tasks() const
{
    return readTasks(m_db, L("Deleted = 0"), {});
}

std::optional<Task> Model::task(Id id) const
{
    const QList<Task> list = readTasks(m_db, L("ID = ?"), {id});
    if (list.isEmpty())
        return std::nullopt;
    return list.first();
}

std::optional<Id> Model::taskId(const QString &name) const
{
    if (!m_db.hasTable(L("Tasks")))
        return std::nullopt;
    QSqlQuery q = runQuery(m_db, L("SELECT ID FROM Tasks WHERE Name = ? AND Deleted = 0"), {name});
    if (!q.next())
        return std::nullopt;
    return q.value(0).toLongLong();
}

} // namespace sema
