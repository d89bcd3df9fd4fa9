// How every edit reaches the database: one transaction, journalled, checked
// against what the user saw, and recorded in the change history; and the undo,
// redo and revert that replay those journals.
#include "model.h"
#include "model/history.h"
#include "model/sqlutil.h"
#include "model/uses.h"
#include "store/database.h"
#include "store/schema.h"
#include "store/writer.h"

#include <QHash>
#include <QSet>

namespace sema {

Status Model::requireWritable() const
{
    if (const QString why = readOnlyReason(m_db); !why.isEmpty())
        return Error{why};
    if (m_db.isReadOnly())
        return Error{tr("%1: the model is open read-only").arg(m_db.path())};
    if (m_db.flavour() != Database::Flavour::Sema)
        return Error{tr("%1: a database in the paper's schema from another tool; save it as a "
                        "Sema model before editing")
                         .arg(m_db.path())};
    return {};
}

Result<Edit> Model::edit(const QString &description,
                         const std::function<Result<Id>(Writer &)> &body,
                         bool journal)
{
    return recordedEdit(description, body, journal, history::Kind::Edit, 0);
}

Result<Edit> Model::recordedEdit(const QString &description,
                                 const std::function<Result<Id>(Writer &)> &body,
                                 bool journal,
                                 history::Kind kind,
                                 qint64 target)
{
    if (Status s = requireWritable(); !s)
        return Error{s.error()};
    Edit e;
    e.description = description;
    if (m_openWriter) {
        // Nested: the outer edit's transaction and journal take these changes.
        Result<Id> r = body(*m_openWriter);
        if (!r)
            return Error{r.error()};
        e.id = r.value();
        return e;
    }
    const std::optional<Basis> basis = std::exchange(m_expected, std::nullopt);
    if (Status s = m_db.begin(); !s)
        return Error{s.error()};
    // Inside the transaction, under the model's write lock: no other client can
    // change the element between this look and the edit.
    if (basis)
        if (Status s = requireBasis(*basis, description); !s) {
            m_db.rollback();
            m_refusedAsStale = true;
            return Error{s.error()};
        }
    // The writer's prepared statements are freed after the rollback: on a server
    // a failed statement aborts the transaction, and nothing runs in it until then.
    std::optional<Writer> w(std::in_place, m_db, m_user, journal ? &e.changes : nullptr);
    m_openWriter = &*w;
    Result<Id> r = body(*w);
    m_openWriter = nullptr;
    if (r && (!e.changes.isEmpty() || !journal)) {
        Result<qint64> recorded =
            history::record(m_db, kind, target, description, e.changes, !journal, m_user, w->now());
        if (recorded)
            e.historyId = recorded.value();
        else
            r = Error{recorded.error()};
    }
    if (!r) {
        m_db.rollback();
        w.reset();
        return Error{r.error()};
    }
    w.reset();
    if (Status s = m_db.commit(); !s)
        return Error{s.error()};
    e.id = r.value();
    return e;
}

Status Model::rewrite(const Edit &e, bool forward)
{
    if (Status s = requireWritable(); !s)
        return s;
    if (Status s = m_db.begin(); !s)
        return s;
    Status s = forward ? Writer::reapply(m_db, e.changes, e.description)
                       : Writer::revert(m_db, e.changes, e.description);
    if (s) {
        Result<qint64> recorded = history::record(
            m_db, forward ? history::Kind::Redo : history::Kind::Undo, e.historyId, e.description,
            forward ? e.changes : history::inverse(e.changes), false, m_user, Writer::timestamp());
        if (!recorded)
            s = Error{recorded.error()};
    }
    if (!s) {
        m_db.rollback();
        return s;
    }
    return m_db.commit();
}

Status Model::undo(const Edit &e)
{
    return rewrite(e, false);
}

Status Model::redo(const Edit &e)
{
    return rewrite(e, true);
}

namespace {

// One row's net change over a whole edit: as it was before the edit first wrote
// it and after it last did (an edit may write a row twice).
struct NetRow
{
    const schema::Table *table = nullptr;
    QVariantList key, before, after;
};

QList<NetRow> netRows(const ChangeSet &changes)
{
    QList<NetRow> out;
    QHash<QString, qsizetype> index;
    for (const RowChange &c : changes.rows) {
        const QVariantList key =
            (c.before.isEmpty() ? c.after : c.before).mid(0, c.table->keys.size());
        QStringList id{c.table->name};
        for (const QVariant &k : key)
            id << k.toString();
        const QString name = id.join(QLatin1Char('\x1f'));
        if (const auto it = index.constFind(name); it != index.cend()) {
            out[*it].after = c.after;
            continue;
        }
        index.insert(name, out.size());
        out << NetRow{c.table, key, c.before, c.after};
    }
    return out;
}

// The tables whose rows are elements, soft-deleted rather than removed.
bool isElementTable(const QString &table)
{
    static const QStringList elements{QStringLiteral("Terms"), QStringLiteral("Predicates"),
                                      QStringLiteral("Props"), QStringLiteral("Groups"),
                                      QStringLiteral("Rules"), QStringLiteral("Scripts"),
                                      QStringLiteral("Tasks")};
    return elements.contains(table);
}

bool isLive(const schema::Table &t, const QVariantList &row)
{
    const qsizetype at = t.columns.indexOf(QLatin1String("Deleted"));
    return !row.isEmpty() && (at < 0 || row.value(at).toInt() == 0);
}

// What still names an element a revert takes out of the model.
QStringList liveUses(const Database &db, const QString &table, Id id)
{
    QStringList uses;
    const auto names = [&](const QString &sql, const QString &format) {
        QSqlQuery q = runQuery(db, sql, {id});
        while (q.next())
            uses << format.arg(q.value(0).toString());
    };
    if (table == QLatin1String("Terms")) {
        uses << termUses(db, id);
        for (Id prop : propsNamingTerm(db, id, false))
            uses << Model::tr("prop %1").arg(prop);
    } else if (table == QLatin1String("Props")) {
        uses << propUses(db, id);
    } else if (table == QLatin1String("Predicates")) {
        names(QStringLiteral("SELECT DISTINCT ID FROM Props WHERE PredicateID = ? AND Deleted = 0"),
              Model::tr("prop %1"));
        names(QStringLiteral("SELECT DISTINCT r.Name FROM Rules r JOIN RuleStatements s ON "
                             "s.RuleID = r.ID WHERE r.Deleted = 0 AND s.PredicateID = ?"),
              Model::tr("rule %1"));
    } else if (table == QLatin1String("Rules") || table == QLatin1String("Scripts")) {
        names(QStringLiteral("SELECT DISTINCT s.Name FROM Scripts s JOIN ScriptActions a ON "
                             "a.ScriptID = s.ID WHERE s.Deleted = 0 AND a.RuleOrScriptID = ? AND "
                             "a.RuleOrScript = %1")
                  .arg(table == QLatin1String("Rules") ? 0 : 1),
              Model::tr("script %1"));
    } else if (table == QLatin1String("Groups")) {
        names(QStringLiteral("SELECT DISTINCT t.Name FROM Tasks t JOIN TaskGroups g ON g.TaskID "
                             "= t.ID WHERE t.Deleted = 0 AND g.GroupID = ?"),
              Model::tr("task %1"));
    }
    return uses;
}

// The elements a row names (besides its own key and its owner), by column:
// what must be live for the row to stand. A prop's terms and predicate are
// checked as a prop; a group may hold deleted props (Delete leaves them in).
const QHash<QString, QList<QPair<QString, QString>>> &references()
{
    static const QHash<QString, QList<QPair<QString, QString>>> map = [] {
        const auto L = [](const char *s) {
            return QString::fromLatin1(s);
        };
        QHash<QString, QList<QPair<QString, QString>>> m;
        m[L("PredicateTerms")] = {{L("TermID"), L("Terms")}};
        m[L("RuleVariables")] = {{L("VarTermID"), L("Terms")}};
        m[L("RuleStatements")] = {{L("PredicateID"), L("Predicates")}, {L("TermID"), L("Terms")}};
        m[L("ScriptActions")] = {}; // a rule or a script, by RuleOrScript
        m[L("ScriptActionTerms")] = {{L("TermID"), L("Terms")}};
        m[L("ScriptConditions")] = {{L("FactID"), L("Props")}};
        m[L("TaskGroups")] = {{L("GroupID"), L("Groups")}};
        m[L("TaskGoals")] = {{L("FactID"), L("Props")}};
        return m;
    }();
    return map;
}

bool isLiveElement(const Database &db, const QString &table, Id id)
{
    return runQuery(db, QStringLiteral("SELECT 1 FROM %1 WHERE ID = ? AND Deleted = 0").arg(table),
                    {id})
        .next();
}

// A row the revert writes back, checked in the model as it is now (before it is
// written: the unique index would refuse it with a message of its own): a live
// element's name is its own. Empty when it is.
QString nameClash(const Database &db, const NetRow &row)
{
    const schema::Table &t = *row.table;
    const qsizetype at = t.columns.indexOf(QLatin1String("Name"));
    if (at < 0 || !t.audited || !isLive(t, row.before))
        return {};
    QSqlQuery other = runQuery(
        db,
        QStringLiteral("SELECT ID FROM %1 WHERE Name = ? AND Deleted = 0 AND ID <> ?").arg(t.name),
        {row.before[at], row.key.value(0)});
    if (!other.next())
        return {};
    return Model::tr("%1 %2 would be named “%3”, which %1 %4 is named now")
        .arg(t.name, row.key.value(0).toString(), row.before[at].toString(),
             other.value(0).toString());
}

// The same once every row is written and the classification made again: the
// elements a live row names are live (the revert may have brought them back
// too), unless its owner is not (a deleted rule's statements name what they
// like). Empty when they are.
QString
deadReference(const Model &m, const Database &db, const schema::Table &t, const QVariantList &row)
{
    if (!isLive(t, row))
        return {};
    const QString key = row.value(0).toString();
    if (const auto owner = history::ownerOf(t.name))
        if (!isLiveElement(db, owner->first,
                           row.value(t.columns.indexOf(owner->second)).toLongLong()))
            return {};
    QList<QPair<QString, QString>> refs = references().value(t.name);
    if (t.name == QLatin1String("ScriptActions"))
        refs << qMakePair(QStringLiteral("RuleOrScriptID"),
                          row[t.columns.indexOf(QLatin1String("RuleOrScript"))].toInt() == 0
                              ? QStringLiteral("Rules")
                              : QStringLiteral("Scripts"));
    for (const auto &[column, table] : std::as_const(refs)) {
        const QVariant value = row.value(t.columns.indexOf(column));
        if (value.isNull() || value.toLongLong() == 0)
            continue; // a variable's slot, not a term
        if (!isLiveElement(db, table, value.toLongLong()))
            return Model::tr("%1 %2 names %3 %4, which has been deleted since")
                .arg(t.name, key, table, value.toString());
    }
    if (t.name != QLatin1String("Props") ||
        row.value(t.columns.indexOf(QLatin1String("TermNo"))).toInt() != 1)
        return {};
    const Id id = row.value(0).toLongLong();
    const std::optional<Prop> p = m.prop(id);
    if (!p || p->terms.isEmpty())
        return {};
    if (Status s = m.checkPropTerms(p->predicateId, p->terms); !s)
        return Model::tr("prop %1: %2").arg(key, s.error());
    QSqlQuery same =
        runQuery(db,
                 QStringLiteral("SELECT ID FROM Props WHERE PredicateID = ? AND TermNo "
                                "= 1 AND TermID = ? AND Deleted = 0 AND ID <> ?"),
                 {p->predicateId, p->terms.first(), id});
    while (same.next())
        if (const std::optional<Prop> other = m.prop(same.value(0).toLongLong());
            other && other->terms == p->terms)
            return Model::tr("%1 would be there twice (prop %2 is now)")
                .arg(m.propText(p->predicateId, p->terms), same.value(0).toString());
    return {};
}

// The body of an element the revert brings back (a rule's statements, a task's
// goals), which the revert may not have written: what it names must be live.
QString deadReferenceInBody(const Model &m, const Database &db, const QString &table, Id id)
{
    for (const schema::Table &body : schema::tables()) {
        const auto owner = history::ownerOf(body.name);
        if (!owner || owner->first != table || !references().contains(body.name))
            continue;
        QStringList columns;
        for (const QString &c : body.columns)
            columns << schema::sqlName(c);
        QSqlQuery q =
            runQuery(db,
                     QStringLiteral("SELECT %1 FROM %2 WHERE %3 = ?")
                         .arg(columns.join(QStringLiteral(", ")), body.name, owner->second),
                     {id});
        while (q.next()) {
            QVariantList row;
            for (int i = 0; i < body.columns.size(); ++i)
                row << q.value(i);
            if (const QString why = deadReference(m, db, body, row); !why.isEmpty())
                return why;
        }
    }
    return {};
}

} // namespace

Result<Edit> Model::revertChange(qint64 historyId)
{
    Result<history::Entry> entry = history::entry(m_db, historyId);
    if (!entry)
        return Error{entry.error()};
    Result<ChangeSet> old = history::changes(m_db, historyId);
    if (!old)
        return Error{old.error()};
    const QString what = entry->description;
    if (old->isEmpty())
        return Error{tr("change #%1 “%2” cannot be reverted: a bulk load is recorded without "
                        "its rows")
                         .arg(historyId)
                         .arg(what)};
    const QString description = tr("Revert “%1”").arg(what);
    const QString action =
        QStringLiteral("revert change #%1 \u201c%2\u201d").arg(historyId).arg(what);
    const QList<NetRow> rows = netRows(*old);
    // Elements the change created: reverting it retires them as the model deletes
    // one, keeping their bodies (slots, statements, steps, memberships) for a Restore.
    QSet<QPair<QString, Id>> created;
    for (const NetRow &r : rows)
        if (r.before.isEmpty() && isElementTable(r.table->name))
            created.insert({r.table->name, r.key.value(0).toLongLong()});
    const auto ofCreated = [&](const NetRow &r) {
        for (const history::ElementKey &k :
             history::elementsOf(ChangeSet{{RowChange{r.table, {}, r.after}}}))
            if (created.contains({k.table, k.id}))
                return true;
        return false;
    };
    const auto refusal = [&](const QString &why) {
        return Error{tr("cannot revert change #%1 “%2”: %3; nothing was changed")
                         .arg(QString::number(historyId), what, why)};
    };
    return recordedEdit(
        description,
        [&](Writer &w) -> Result<Id> {
            QSet<Id> children; // terms whose superclasses change: TermTypes is made again below
            QList<QPair<QString, Id>> retired; // elements the revert takes out of the model
            QList<QPair<QString, Id>> revived; // elements it brings back
            QList<const NetRow *> written;     // rows written back, checked once all are
            // Latest row first, as an undo does. Each must still hold what the change
            // left (whoever wrote it since); what is written is the row as it was,
            // stamped now by this user.
            for (auto it = rows.crbegin(); it != rows.crend(); ++it) {
                const schema::Table &t = *it->table;
                if (t.name == QLatin1String("TermTypes"))
                    continue; // derived from the classification
                if (it->before.isEmpty() && !isElementTable(t.name) && ofCreated(*it))
                    continue; // whatever was made of it since, it goes with its element
                if (Status s = Writer::requireRow(m_db, t.name, it->key, it->after, action, false);
                    !s)
                    return Error{s.error()};
                if (t.name == QLatin1String("Props"))
                    for (const QVariantList *row : {&it->before, &it->after})
                        if (!row->isEmpty() &&
                            row->value(t.columns.indexOf(QLatin1String("TermNo"))).toInt() == 1 &&
                            isClassificationPredicate(
                                row->value(t.columns.indexOf(QLatin1String("PredicateID")))
                                    .toLongLong()))
                            children.insert(row->value(t.columns.indexOf(QLatin1String("TermID")))
                                                .toLongLong());
                const bool element = isElementTable(t.name);
                if (element && isLive(t, it->after) && !isLive(t, it->before))
                    retired.append({t.name, it->key.value(0).toLongLong()});
                if (element && !isLive(t, it->after) && isLive(t, it->before))
                    revived.append({t.name, it->key.value(0).toLongLong()});
                if (!it->before.isEmpty()) {
                    if (const QString why = nameClash(m_db, *it); !why.isEmpty())
                        return refusal(why);
                    written << &*it;
                }
                Status s;
                if (it->before.isEmpty()) {
                    // A creation: an element is deleted as the model deletes one, so its
                    // ID is never given to another.
                    s = element ? w.update(t.name, it->key, {{QStringLiteral("Deleted"), 1}})
                                : w.remove(t.name, it->key);
                } else {
                    QVariantMap values;
                    for (qsizetype i = 0; i < t.columns.size(); ++i)
                        if (t.columns[i] != QLatin1String("RecDate") &&
                            t.columns[i] != QLatin1String("RecUser"))
                            values.insert(t.columns[i], it->before[i]);
                    s = it->after.isEmpty() ? w.insert(t.name, values)
                                            : w.update(t.name, it->key, values);
                }
                if (!s)
                    return Error{s.error()};
            }
            for (const auto &[table, id] : std::as_const(retired))
                if (const QStringList uses = liveUses(m_db, table, id); !uses.isEmpty())
                    return refusal(tr("it would delete %1 %2, which %3 still use")
                                       .arg(table, QString::number(id), usesText(uses)));
            // The rebuild adds what the restored edges imply and finds cycles; the
            // subtree recomputation then drops what the removed edges implied.
            if (Status s = closureRebuild(w, children); !s)
                return refusal(s.error());
            for (Id child : std::as_const(children))
                if (Status s = closureRemoveEdge(w, child); !s)
                    return Error{s.error()};
            // Checked in the model as the revert leaves it: a restored fact's
            // slots fit by the classification made again just above.
            for (const NetRow *row : std::as_const(written))
                if (const QString why = deadReference(*this, m_db, *row->table, row->before);
                    !why.isEmpty())
                    return refusal(why);
            for (const auto &[table, id] : std::as_const(revived))
                if (const QString why = deadReferenceInBody(*this, m_db, table, id); !why.isEmpty())
                    return refusal(why);
            return Id(0);
        },
        true, history::Kind::Revert, historyId);
}

Model::Basis Model::basisOf(const QString &table, Id id) const
{
    Basis b;
    b.table = table;
    b.id = id;
    Writer w(m_db, m_user, nullptr);
    if (Result<std::optional<QVariantList>> row = w.fetch(table, {id}); row && row.value())
        b.row = *row.value();
    if (Result<qint64> mark = history::latestId(m_db))
        b.historyMark = mark.value();
    return b;
}

Status Model::requireBasis(const Basis &basis, const QString &description) const
{
    if (!basis.textNow)
        return Writer::requireRow(m_db, basis.table, {basis.id}, basis.row,
                                  QStringLiteral("make \u201c%1\u201d").arg(description));
    // The text covers the row and every row the element's definition prints.
    if (basis.textNow() == basis.text)
        return {};
    // Who first: a window may show only the message's first lines.
    QString by = tr("another client changed the element");
    if (Result<std::optional<history::Entry>> since =
            history::latestSince(m_db, {basis.table, basis.id}, basis.historyMark);
        since && since.value())
        by = tr("%1 changed the element at %2 (\u201c%3\u201d)")
                 .arg(since.value()->user, history::localDate(since.value()->date),
                      since.value()->description);
    return Error{tr("%1: %2 since you began editing its text, so \u201c%3\u201d was not made; "
                    "nothing was changed. Apply again to replace it with your text, or Revert "
                    "to see it")
                     .arg(m_db.path(), by, description)};
}

} // namespace sema
