// The fast paths of bulk work: a native prepared INSERT for loads and copies, and
// a native full-table scan for the checker (on a server, QtSql for both).
#include "database.h"
#include "schema.h"
#include "sqlitenative.h"

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QScopeGuard>
#include <QSqlDriver>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>

#include <sqlite3.h>

namespace sema {

using namespace native;

Database::BulkInsert::BulkInsert(const Database &db,
                                 const QString &table,
                                 const QStringList &columns)
    : m_db(db)
{
    QStringList cols, marks;
    for (const QString &c : columns) {
        cols << schema::sqlName(c);
        marks << QStringLiteral("?");
    }
    if (db.isServer()) {
        m_query = std::make_unique<QSqlQuery>(db.sql());
        if (!m_query->prepare(
                QStringLiteral("INSERT INTO %1 (%2) VALUES (%3)")
                    .arg(table, cols.join(QLatin1Char(',')), marks.join(QLatin1Char(',')))))
            m_query.reset();
        return;
    }
    sqlite3 *h = handle(db.sql());
    if (!h)
        return;
    // OR FAIL: a bulk load aborts as a whole on any error, so SQLite need not keep a
    // statement journal to undo a half-inserted row (its per-row cost, measured).
    const QByteArray sql =
        QStringLiteral("INSERT OR FAIL INTO %1 (%2) VALUES (%3)")
            .arg(table, cols.join(QLatin1Char(',')), marks.join(QLatin1Char(',')))
            .toUtf8();
    if (sqlite3_prepare_v2(h, sql.constData(), int(sql.size()), &m_stmt, nullptr) != SQLITE_OK)
        m_stmt = nullptr;
}

Database::BulkInsert::~BulkInsert()
{
    sqlite3_finalize(m_stmt);
}

Status Database::BulkInsert::insert(const QVariantList &values)
{
    if (m_query) {
        for (int i = 0; i < values.size(); ++i)
            m_query->bindValue(i, values[i]);
        if (!m_query->exec())
            return sqlError(m_db.path(), m_query->lastError());
        return {};
    }
    if (m_bound.size() != values.size())
        m_bound = QVariantList(values.size());
    for (int i = 0; i < values.size(); ++i) {
        const QVariant &v = values[i];
        if (m_bound[i].isValid() && v.typeId() == m_bound[i].typeId() && v == m_bound[i])
            continue;
        m_bound[i] = v;
        int rc = SQLITE_OK;
        switch (v.typeId()) {
        case QMetaType::LongLong:
        case QMetaType::Int:
        case QMetaType::UInt:
        case QMetaType::ULongLong:
        case QMetaType::Bool:
            rc = sqlite3_bind_int64(m_stmt, i + 1, v.toLongLong());
            break;
        case QMetaType::QString: {
            const QByteArray utf8 = v.toString().toUtf8();
            rc = sqlite3_bind_text(m_stmt, i + 1, utf8.constData(), int(utf8.size()),
                                   SQLITE_TRANSIENT);
            break;
        }
        default:
            if (v.isNull())
                rc = sqlite3_bind_null(m_stmt, i + 1);
            else {
                const QByteArray utf8 = v.toString().toUtf8();
                rc = sqlite3_bind_text(m_stmt, i + 1, utf8.constData(), int(utf8.size()),
                                       SQLITE_TRANSIENT);
            }
        }
        if (rc != SQLITE_OK)
            return Error{
                QStringLiteral("%1: %2").arg(m_db.path(), QString::fromUtf8(sqlite3_errstr(rc)))};
    }
    const int rc = sqlite3_step(m_stmt);
    sqlite3_reset(m_stmt);
    if (rc != SQLITE_DONE)
        m_bound = QVariantList(values.size());
    if (rc != SQLITE_DONE)
        return Error{QStringLiteral("%1: %2").arg(
            m_db.path(), QString::fromUtf8(sqlite3_errmsg(sqlite3_db_handle(m_stmt))))};
    return {};
}

namespace {

class NativeRow final : public RowView
{
public:
    explicit NativeRow(sqlite3_stmt *stmt)
        : m_stmt(stmt)
    {}
    bool isNull(int column) const override
    {
        return sqlite3_column_type(m_stmt, column) == SQLITE_NULL;
    }
    qint64 integer(int column) const override
    {
        // One column call (each takes the connection's mutex), then the value's own.
        sqlite3_value *v = sqlite3_column_value(m_stmt, column);
        const int type = sqlite3_value_type(v);
        if (type != SQLITE_INTEGER && type != SQLITE_FLOAT)
            return 0; // text in an ID column names nothing, like NULL
        return sqlite3_value_int64(v);
    }
    QString text(int column) const override
    {
        sqlite3_value *v = sqlite3_column_value(m_stmt, column);
        const auto *utf8 = reinterpret_cast<const char *>(sqlite3_value_text(v));
        return utf8 ? QString::fromUtf8(utf8, sqlite3_value_bytes(v)) : QString();
    }

private:
    sqlite3_stmt *m_stmt;
};

} // namespace

Status Database::scanTable(const QString &table,
                           const std::function<void(const RowView &)> &row,
                           const QStringList &skip) const
{
    if (!hasTable(table))
        return {};
    QStringList select;
    for (const QString &c : schema::table(table).columns) {
        if (hasColumn(table, c) && !skip.contains(c))
            select << schema::sqlName(c);
        else
            select << (c == QLatin1String("Deleted") ? QStringLiteral("0")
                                                     : QStringLiteral("NULL"));
    }
    const QString statement =
        QStringLiteral("SELECT %1 FROM %2").arg(select.join(QLatin1Char(',')), table);
    if (m_server)
        return scanServerTable(statement, int(select.size()), row);
    sqlite3 *h = handle(sql());
    if (!h)
        return Error{QStringLiteral("%1: no SQLite handle to read %2").arg(m_path, table)};
    const QByteArray text = statement.toUtf8();
    sqlite3_stmt *stmt = nullptr;
    // A scan reads each page once: the large cache of configure() would only copy
    // every page of the table into memory (100+ MB for a large model).
    sqlite3_exec(h, "PRAGMA cache_size = -2048", nullptr, nullptr, nullptr);
    const auto restoreCache =
        qScopeGuard([h] { sqlite3_exec(h, CacheSizePragma, nullptr, nullptr, nullptr); });
    if (sqlite3_prepare_v2(h, text.constData(), int(text.size()), &stmt, nullptr) != SQLITE_OK)
        return Error{QStringLiteral("%1: cannot read %2: %3")
                         .arg(m_path, table, QString::fromUtf8(sqlite3_errmsg(h)))};
    const NativeRow view(stmt);
    int rc;
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW)
        row(view);
    sqlite3_finalize(stmt);
    if (rc != SQLITE_DONE)
        return Error{QStringLiteral("%1: cannot read %2: %3")
                         .arg(m_path, table, QString::fromUtf8(sqlite3_errmsg(h)))};
    return {};
}

} // namespace sema
