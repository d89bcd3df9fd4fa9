#include "writer.h"

#include "database.h"
#include "schema.h"

#include <QDateTime>
#include <QSqlError>

#include <algorithm>

namespace sema {

namespace {

QString keyCondition(const schema::Table &t)
{
    QStringList parts;
    for (const QString &k : t.keys)
        parts << schema::sqlName(k) + QStringLiteral(" = ?");
    return parts.join(QStringLiteral(" AND "));
}

QString insertSql(const schema::Table &t)
{
    QStringList cols, marks;
    for (const QString &c : t.columns) {
        cols << schema::sqlName(c);
        marks << QStringLiteral("?");
    }
    return QStringLiteral("INSERT INTO %1 (%2) VALUES (%3)")
        .arg(t.name, cols.join(QLatin1Char(',')), marks.join(QLatin1Char(',')));
}

QString updateAllSql(const schema::Table &t)
{
    QStringList sets;
    for (const QString &c : t.columns)
        sets << schema::sqlName(c) + QStringLiteral(" = ?");
    return QStringLiteral("UPDATE %1 SET %2 WHERE %3")
        .arg(t.name, sets.join(QLatin1Char(',')), keyCondition(t));
}

QString selectSql(const schema::Table &t)
{
    QStringList cols;
    for (const QString &c : t.columns)
        cols << schema::sqlName(c);
    return QStringLiteral("SELECT %1 FROM %2 WHERE %3")
        .arg(cols.join(QLatin1Char(',')), t.name, keyCondition(t));
}

QString deleteSql(const schema::Table &t)
{
    return QStringLiteral("DELETE FROM %1 WHERE %2").arg(t.name, keyCondition(t));
}

Status run(QSqlQuery &q, const QVariantList &values, const Database &db)
{
    for (int i = 0; i < values.size(); ++i)
        q.bindValue(i, values[i]);
    if (!q.exec()) {
        const QSqlError e = q.lastError();
        return Error{QStringLiteral("%1: %2").arg(
            db.path(), e.databaseText().isEmpty() ? e.text() : e.databaseText())};
    }
    return {};
}

// A null QString binds as SQL NULL; text columns hold '' instead.
QVariant textOrEmpty(const QVariant &v)
{
    if (v.typeId() == QMetaType::QString && v.toString().isNull())
        return QString(QLatin1String(""));
    return v;
}

QVariantList keyOf(const schema::Table &t, const QVariantList &row)
{
    return row.mid(0, t.keys.size());
}

} // namespace

Writer::Writer(Database &db, QString user, ChangeSet *journal)
    : m_db(db)
    , m_user(std::move(user))
    , m_now(timestamp())
    , m_journal(journal)
{}

QString Writer::timestamp()
{
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
}

QSqlQuery &Writer::prepared(const QString &key, const std::function<QString()> &sql)
{
    auto it = m_queries.find(key);
    if (it == m_queries.end()) {
        QSqlQuery q(m_db.sql());
        q.prepare(sql());
        it = m_queries.insert(key, q);
    }
    return *it;
}

QVariantList Writer::fullRow(const QString &tableName, const QVariantMap &values) const
{
    const schema::Table &t = schema::table(tableName);
    QVariantList row;
    row.reserve(t.columns.size());
    for (const QString &c : t.columns) {
        if (values.contains(c))
            row << textOrEmpty(values.value(c));
        else if (c == QLatin1String("Deleted"))
            row << 0;
        else if (c == QLatin1String("RecDate"))
            row << m_now;
        else if (c == QLatin1String("RecUser"))
            row << m_user;
        else if (c == QLatin1String("Desc") || c == QLatin1String("VarName"))
            row << QString(QLatin1String(""));
        else
            row << QVariant();
    }
    return row;
}

Status Writer::insert(const QString &tableName, const QVariantMap &values)
{
    return insertFull(schema::table(tableName), fullRow(tableName, values));
}

Status Writer::insertRow(const QString &tableName, QVariantList values)
{
    const schema::Table &t = schema::table(tableName);
    for (QVariant &v : values)
        v = textOrEmpty(v);
    if (t.audited)
        values << 0 << m_now << m_user;
    Q_ASSERT(values.size() == t.columns.size());
    return insertFull(t, values);
}

Status Writer::insertFull(const schema::Table &t, const QVariantList &row)
{
    if (!m_journal) {
        std::shared_ptr<Database::BulkInsert> &bulk = m_bulk[t.name];
        if (!bulk)
            bulk = std::make_shared<Database::BulkInsert>(m_db, t.name, t.columns);
        if (bulk->isValid())
            return bulk->insert(row);
    }
    if (Status s =
            run(prepared(QStringLiteral("i:") + t.name, [&] { return insertSql(t); }), row, m_db);
        !s)
        return s;
    if (m_journal)
        m_journal->rows.append({&t, {}, row});
    return {};
}

Result<std::optional<QVariantList>> Writer::fetch(const QString &tableName, const QVariantList &key)
{
    const schema::Table &t = schema::table(tableName);
    QSqlQuery &q = prepared(QStringLiteral("f:") + t.name, [&] { return selectSql(t); });
    if (Status s = run(q, key, m_db); !s)
        return Error{s.error()};
    std::optional<QVariantList> row;
    if (q.next()) {
        QVariantList r;
        for (int i = 0; i < t.columns.size(); ++i)
            r << q.value(i);
        row = r;
    }
    q.finish();
    return row;
}

Status Writer::update(const QString &tableName, const QVariantList &key, const QVariantMap &values)
{
    const schema::Table &t = schema::table(tableName);
    auto before = fetch(tableName, key);
    if (!before)
        return Error{before.error()};
    if (!before.value())
        return Error{QStringLiteral("%1: no row to change").arg(tableName)};
    QVariantList after = *before.value();
    for (int i = 0; i < t.columns.size(); ++i) {
        const QString &c = t.columns[i];
        if (values.contains(c))
            after[i] = textOrEmpty(values.value(c));
        else if (t.audited && c == QLatin1String("RecDate"))
            after[i] = m_now;
        else if (t.audited && c == QLatin1String("RecUser"))
            after[i] = m_user;
    }
    if (Status s = run(prepared(QStringLiteral("u:") + t.name, [&] { return updateAllSql(t); }),
                       after + key, m_db);
        !s)
        return s;
    if (m_journal)
        m_journal->rows.append({&t, *before.value(), after});
    return {};
}

Status Writer::remove(const QString &tableName, const QVariantList &key)
{
    const schema::Table &t = schema::table(tableName);
    std::optional<QVariantList> before;
    if (m_journal) {
        auto r = fetch(tableName, key);
        if (!r)
            return Error{r.error()};
        before = r.value();
        if (!before)
            return {};
    }
    if (Status s =
            run(prepared(QStringLiteral("d:") + t.name, [&] { return deleteSql(t); }), key, m_db);
        !s)
        return s;
    if (m_journal)
        m_journal->rows.append({&t, *before, {}});
    return {};
}

namespace {

// Two values of one column, one as recorded in an edit and one as read back:
// SQLite hands back integers as qlonglong whatever the edit bound, and an empty
// text may have been bound as NULL (a null QString binds as NULL).
bool sameValue(const QVariant &a, const QVariant &b)
{
    const auto empty = [](const QVariant &v) {
        return v.isNull() || (v.typeId() == QMetaType::QString && v.toString().isEmpty());
    };
    if (empty(a) || empty(b))
        return empty(a) == empty(b);
    const auto numeric = [](const QVariant &v) {
        switch (v.typeId()) {
        case QMetaType::Bool:
        case QMetaType::Int:
        case QMetaType::UInt:
        case QMetaType::LongLong:
        case QMetaType::ULongLong:
        case QMetaType::Double:
            return true;
        default:
            return false;
        }
    };
    const auto integral = [](const QVariant &v) {
        return v.typeId() != QMetaType::Double;
    };
    if (numeric(a) && numeric(b))
        return integral(a) && integral(b) ? a.toLongLong() == b.toLongLong()
                                          : a.toDouble() == b.toDouble();
    // A number bound into a text column, or text into a numeric one, comes back
    // converted by the column's affinity: "5.0" may read as 5.
    if (numeric(a) != numeric(b)) {
        const QVariant &number = numeric(a) ? a : b;
        bool isNumber = false;
        const double text = (numeric(a) ? b : a).toString().toDouble(&isNumber);
        if (isNumber)
            return text == number.toDouble();
    }
    return a.toString() == b.toString();
}

bool sameRow(const QVariantList &a, const QVariantList &b)
{
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), sameValue);
}

// The row without its RecDate and RecUser.
QVariantList withoutStamps(const schema::Table &t, QVariantList row)
{
    for (const char *c : {"RecDate", "RecUser"})
        if (const qsizetype at = t.columns.indexOf(QLatin1String(c)); at >= 0 && at < row.size())
            row[at] = QVariant();
    return row;
}

// An undo or redo rewrites rows as they were recorded; if another program has
// changed one of them since, doing so would silently throw its change away.
Status requireUnchanged(Database &db,
                        const schema::Table &t,
                        const QVariantList &expected,
                        const QVariantList &key,
                        const QString &action,
                        bool stampsToo = true)
{
    QSqlQuery q(db.sql());
    q.prepare(selectSql(t));
    if (Status s = run(q, key, db); !s)
        return s;
    QVariantList current;
    if (q.next())
        for (int i = 0; i < t.columns.size(); ++i)
            current << q.value(i);
    if (stampsToo ? sameRow(current, expected)
                  : sameRow(withoutStamps(t, current), withoutStamps(t, expected)))
        return {};
    QStringList keyText;
    for (const QVariant &k : key)
        keyText << k.toString();
    const QString row = QStringLiteral("%1 %2").arg(t.name, keyText.join(QLatin1Char('/')));
    QString state = QStringLiteral("changed");
    if (current.isEmpty())
        state = QStringLiteral("removed");
    else if (expected.isEmpty())
        state = QStringLiteral("added");
    else if (const int at = int(t.columns.indexOf(QStringLiteral("RecUser"))); at >= 0)
        state = QStringLiteral("changed by %1 at %2")
                    .arg(current[at].toString(),
                         current[t.columns.indexOf(QStringLiteral("RecDate"))].toString());
    return Error{QStringLiteral("%1: cannot %2: row %3 was %4 since; nothing was changed")
                     .arg(db.path(), action, row, state)};
}

Status applyRow(Database &db,
                const schema::Table &t,
                const QVariantList &from,
                const QVariantList &to,
                const QString &action)
{
    if (Status s = requireUnchanged(db, t, from, keyOf(t, from.isEmpty() ? to : from), action); !s)
        return s;
    QSqlQuery q(db.sql());
    if (from.isEmpty()) {
        q.prepare(insertSql(t));
        return run(q, to, db);
    }
    if (to.isEmpty()) {
        q.prepare(deleteSql(t));
        return run(q, keyOf(t, from), db);
    }
    q.prepare(updateAllSql(t));
    return run(q, to + keyOf(t, from), db);
}

} // namespace

Status Writer::requireRow(Database &db,
                          const QString &table,
                          const QVariantList &key,
                          const QVariantList &expected,
                          const QString &action,
                          bool stampsToo)
{
    return requireUnchanged(db, schema::table(table), expected, key, action, stampsToo);
}

Status Writer::revert(Database &db, const ChangeSet &changes, const QString &description)
{
    const QString action = QStringLiteral("undo \u201c%1\u201d").arg(description);
    for (auto it = changes.rows.crbegin(); it != changes.rows.crend(); ++it)
        if (Status s = applyRow(db, *it->table, it->after, it->before, action); !s)
            return s;
    return {};
}

Status Writer::reapply(Database &db, const ChangeSet &changes, const QString &description)
{
    const QString action = QStringLiteral("redo \u201c%1\u201d").arg(description);
    for (const RowChange &c : changes.rows)
        if (Status s = applyRow(db, *c.table, c.before, c.after, action); !s)
            return s;
    return {};
}

} // namespace sema
