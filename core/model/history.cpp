#include "history.h"

#include "model/sqlutil.h"
#include "store/database.h"
#include "store/schema.h"

#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <QTimeZone>

#include <algorithm>

namespace sema::history {

namespace {

const QString HistoryTable = QStringLiteral("History");

QJsonArray rowToJson(const QVariantList &row)
{
    QJsonArray out;
    for (const QVariant &v : row) {
        if (v.isNull())
            out.append(QJsonValue::Null);
        else if (v.typeId() == QMetaType::QString)
            out.append(v.toString());
        else
            out.append(v.toLongLong()); // every number of the schema is an integer
    }
    return out;
}

QVariantList rowFromJson(const QJsonArray &row)
{
    QVariantList out;
    out.reserve(row.size());
    for (const QJsonValue &v : row) {
        if (v.isString())
            out << v.toString();
        else if (v.isDouble())
            out << v.toInteger();
        else
            out << QVariant();
    }
    return out;
}

QString encode(const ChangeSet &changes)
{
    QJsonArray rows;
    for (const RowChange &c : changes.rows) {
        QJsonObject o{{QStringLiteral("t"), c.table->name}};
        if (!c.before.isEmpty())
            o.insert(QStringLiteral("b"), rowToJson(c.before));
        if (!c.after.isEmpty())
            o.insert(QStringLiteral("a"), rowToJson(c.after));
        rows.append(o);
    }
    return QString::fromUtf8(QJsonDocument(rows).toJson(QJsonDocument::Compact));
}

Result<ChangeSet> decode(const QString &text, qint64 id)
{
    ChangeSet out;
    if (text.isEmpty())
        return out;
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(text.toUtf8(), &error);
    if (!doc.isArray())
        return Error{QStringLiteral("history entry %1: its rows are not readable (%2)")
                         .arg(id)
                         .arg(error.errorString())};
    for (const QJsonValue &v : doc.array()) {
        const QJsonObject o = v.toObject();
        const schema::Table &t = schema::table(o.value(QStringLiteral("t")).toString());
        RowChange c{&t, rowFromJson(o.value(QStringLiteral("b")).toArray()),
                    rowFromJson(o.value(QStringLiteral("a")).toArray())};
        const auto fits = [&](const QVariantList &row) {
            return row.isEmpty() || row.size() == t.columns.size();
        };
        if (t.columns.isEmpty() || (c.before.isEmpty() && c.after.isEmpty()) || !fits(c.before) ||
            !fits(c.after))
            return Error{QStringLiteral("history entry %1: a row of table “%2” does not match "
                                        "the schema")
                             .arg(id)
                             .arg(o.value(QStringLiteral("t")).toString())};
        out.rows << c;
    }
    return out;
}

// Which columns of a table's rows name an element, and of which table.
const QHash<QString, QList<QPair<QString, QString>>> &elementColumns()
{
    static const QHash<QString, QList<QPair<QString, QString>>> map = [] {
        const auto L = [](const char *s) {
            return QString::fromLatin1(s);
        };
        QHash<QString, QList<QPair<QString, QString>>> m;
        for (const char *t : {"Terms", "Predicates", "Groups", "Rules", "Scripts", "Tasks"})
            m[L(t)] = {{L(t), L("ID")}};
        m[L("PredicateTerms")] = {{L("Predicates"), L("PredicateID")}};
        m[L("Props")] = {{L("Props"), L("ID")}, {L("Terms"), L("TermID")}};
        m[L("PropGroups")] = {{L("Groups"), L("GroupID")}, {L("Props"), L("PropID")}};
        for (const char *t : {"RuleVariables", "RuleStatements"})
            m[L(t)] = {{L("Rules"), L("RuleID")}};
        for (const char *t : {"ScriptActions", "ScriptActionTerms", "ScriptConditions"})
            m[L(t)] = {{L("Scripts"), L("ScriptID")}};
        for (const char *t : {"TaskGroups", "TaskGoals"})
            m[L(t)] = {{L("Tasks"), L("TaskID")}};
        return m;
    }();
    return map;
}

Entry entryFrom(const QSqlQuery &q)
{
    Entry e;
    e.id = q.value(0).toLongLong();
    e.kind = Kind(q.value(1).toInt());
    e.target = q.value(2).toLongLong();
    e.description = q.value(3).toString();
    e.date = q.value(4).toString();
    e.user = q.value(5).toString();
    e.rows = q.value(6).toLongLong();
    e.revertible = e.rows > 0;
    return e;
}

const char *const EntryColumns =
    "SELECT ID, Kind, Target, Description, RecDate, RecUser, RowCount FROM History";

QString elementFilter(const std::optional<ElementKey> &element, QVariantList &binds)
{
    if (!element)
        return {};
    binds << element->table << element->id;
    return QStringLiteral(" WHERE ID IN (SELECT HistoryID FROM HistoryElements WHERE "
                          "ElementTable = ? AND ElementID = ?)");
}

} // namespace

bool isKept(const Database &db)
{
    return db.hasTable(HistoryTable) && db.hasTable(QStringLiteral("HistoryElements"));
}

Result<qint64> record(Database &db,
                      Kind kind,
                      qint64 target,
                      const QString &description,
                      const ChangeSet &changes,
                      bool bulk,
                      const QString &user,
                      const QString &date)
{
    if (!isKept(db))
        return qint64(0);
    // Edits take turns under the model's write lock, so the next ID is free.
    QSqlQuery q(db.sql());
    if (!q.exec(QStringLiteral("SELECT COALESCE(MAX(ID), 0) + 1 FROM History")) || !q.next())
        return Error{sqlError(db.path(), q.lastError())};
    const qint64 id = q.value(0).toLongLong();
    q.prepare(QStringLiteral("INSERT INTO History (ID, Kind, Target, Description, RowCount, "
                             "Changes, RecDate, RecUser) VALUES (?, ?, ?, ?, ?, ?, ?, ?)"));
    q.addBindValue(id);
    q.addBindValue(int(kind));
    q.addBindValue(target > 0 ? QVariant(target) : QVariant(QMetaType(QMetaType::LongLong)));
    // A null QString binds as NULL; these columns hold '' instead.
    const auto text = [](const QString &s) {
        return s.isNull() ? QString(QLatin1String("")) : s;
    };
    q.addBindValue(text(description));
    q.addBindValue(bulk ? qint64(0) : qint64(changes.rows.size()));
    q.addBindValue(bulk ? QString(QLatin1String("")) : encode(changes));
    q.addBindValue(text(date));
    q.addBindValue(text(user));
    if (!q.exec())
        return Error{sqlError(db.path(), q.lastError())};
    const QList<ElementKey> elements = elementsOf(changes);
    if (elements.isEmpty())
        return id;
    // Many rows per statement: on a server each statement is a round trip, and a
    // bulk edit names thousands of elements.
    constexpr qsizetype RowsPerInsert = 200;
    for (qsizetype from = 0; from < elements.size(); from += RowsPerInsert) {
        const qsizetype rows = std::min(RowsPerInsert, elements.size() - from);
        QSqlQuery insert(db.sql());
        insert.prepare(
            QStringLiteral("INSERT INTO HistoryElements (ElementTable, ElementID, HistoryID) "
                           "VALUES ") +
            QStringList(rows, QStringLiteral("(?, ?, ?)")).join(QStringLiteral(", ")));
        int at = 0;
        for (qsizetype i = from; i < from + rows; ++i) {
            insert.bindValue(at++, elements[i].table);
            insert.bindValue(at++, elements[i].id);
            insert.bindValue(at++, id);
        }
        if (!insert.exec())
            return Error{sqlError(db.path(), insert.lastError())};
    }
    return id;
}

Result<QList<Entry>>
entries(const Database &db, const std::optional<ElementKey> &element, int limit)
{
    QList<Entry> out;
    if (!isKept(db))
        return out;
    QVariantList binds;
    const QString where = elementFilter(element, binds);
    binds << limit;
    QSqlQuery q = runQuery(
        db, QString::fromLatin1(EntryColumns) + where + QStringLiteral(" ORDER BY ID DESC LIMIT ?"),
        binds);
    if (!q.isActive())
        return Error{sqlError(db.path(), q.lastError())};
    while (q.next())
        out << entryFrom(q);
    return out;
}

Result<qint64> count(const Database &db, const std::optional<ElementKey> &element)
{
    if (!isKept(db))
        return qint64(0);
    QVariantList binds;
    const QString where = elementFilter(element, binds);
    QSqlQuery q = runQuery(db, QStringLiteral("SELECT COUNT(*) FROM History") + where, binds);
    if (!q.next())
        return Error{sqlError(db.path(), q.lastError())};
    return q.value(0).toLongLong();
}

Result<qint64> latestId(const Database &db)
{
    if (!isKept(db))
        return qint64(0);
    QSqlQuery q = runQuery(db, QStringLiteral("SELECT COALESCE(MAX(ID), 0) FROM History"), {});
    if (!q.next())
        return Error{sqlError(db.path(), q.lastError())};
    return q.value(0).toLongLong();
}

Result<std::optional<Entry>> latestSince(const Database &db, const ElementKey &element, qint64 mark)
{
    if (!isKept(db))
        return std::optional<Entry>();
    for (const bool ofElement : {true, false}) {
        QVariantList binds;
        QString where = elementFilter(ofElement ? std::optional(element) : std::nullopt, binds);
        where += where.isEmpty() ? QStringLiteral(" WHERE ID > ?") : QStringLiteral(" AND ID > ?");
        binds << mark;
        QSqlQuery q = runQuery(db,
                               QString::fromLatin1(EntryColumns) + where +
                                   QStringLiteral(" ORDER BY ID DESC LIMIT 1"),
                               binds);
        if (!q.isActive())
            return Error{sqlError(db.path(), q.lastError())};
        if (q.next())
            return std::optional<Entry>(entryFrom(q));
    }
    return std::optional<Entry>();
}

Result<Entry> entry(const Database &db, qint64 id)
{
    if (!isKept(db))
        return Error{QStringLiteral("%1: keeps no change history").arg(db.path())};
    QSqlQuery q(db.sql());
    q.prepare(QString::fromLatin1(EntryColumns) + QStringLiteral(" WHERE ID = ?"));
    q.addBindValue(id);
    if (!q.exec())
        return Error{sqlError(db.path(), q.lastError())};
    if (!q.next())
        return Error{QStringLiteral("%1: no change #%2 in the history").arg(db.path()).arg(id)};
    return entryFrom(q);
}

Result<ChangeSet> changes(const Database &db, qint64 id)
{
    QSqlQuery q(db.sql());
    q.prepare(QStringLiteral("SELECT Changes FROM History WHERE ID = ?"));
    q.addBindValue(id);
    if (!q.exec())
        return Error{sqlError(db.path(), q.lastError())};
    if (!q.next())
        return Error{QStringLiteral("%1: no change #%2 in the history").arg(db.path()).arg(id)};
    return decode(q.value(0).toString(), id);
}

ChangeSet inverse(const ChangeSet &changes)
{
    ChangeSet out;
    for (auto it = changes.rows.crbegin(); it != changes.rows.crend(); ++it)
        out.rows << RowChange{it->table, it->after, it->before};
    return out;
}

std::optional<QPair<QString, QString>> ownerOf(const QString &table)
{
    const auto it = elementColumns().constFind(table);
    if (it == elementColumns().cend() || it->first().first == table)
        return std::nullopt;
    return it->first();
}

QList<ElementKey> elementsOf(const ChangeSet &changes)
{
    QList<ElementKey> out;
    QSet<QPair<QString, Id>> seen;
    for (const RowChange &c : changes.rows) {
        const auto columns = elementColumns().constFind(c.table->name);
        if (columns == elementColumns().cend())
            continue;
        for (const QVariantList *row : {&c.before, &c.after}) {
            if (row->isEmpty())
                continue;
            for (const auto &[table, column] : *columns) {
                const qsizetype at = c.table->columns.indexOf(column);
                const Id id = row->value(at).toLongLong();
                if (at >= 0 && !seen.contains({table, id})) {
                    seen.insert({table, id});
                    out << ElementKey{table, id};
                }
            }
        }
    }
    return out;
}

QString localDate(const QString &isoUtc)
{
    QDateTime at = QDateTime::fromString(isoUtc, Qt::ISODate);
    if (!at.isValid())
        return isoUtc;
    at.setTimeZone(QTimeZone::utc());
    return at.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"));
}

} // namespace sema::history
