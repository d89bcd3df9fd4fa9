#pragma once

#include "changeset.h"
#include "database.h"
#include "util/result.h"

#include <QHash>
#include <QSqlQuery>
#include <QString>
#include <QVariantMap>

#include <functional>
#include <memory>
#include <optional>

namespace sema {

namespace schema {
struct Table;
}

// Every write of a model edit goes through a Writer: values always through
// bound parameters, audit columns stamped, and (with a journal) the rows
// before and after recorded so the edit can be reverted exactly.
class Writer final
{
public:
    Writer(Database &db, QString user, ChangeSet *journal);

    // values: column -> value; audit columns are filled in when absent.
    Status insert(const QString &table, const QVariantMap &values);
    // The fast form of insert for bulk work: the values of the table's columns
    // other than the audit ones, in schema order (keys first).
    Status insertRow(const QString &table, QVariantList values);
    // Changes the given columns of the row with this key; stamps RecDate/RecUser.
    Status update(const QString &table, const QVariantList &key, const QVariantMap &values);
    Status remove(const QString &table, const QVariantList &key);
    Result<std::optional<QVariantList>> fetch(const QString &table, const QVariantList &key);

    const QString &now() const { return m_now; }
    // RecDate's form: the current time, UTC, ISO 8601.
    static QString timestamp();
    const QString &user() const { return m_user; }

    // Undo and redo of a recorded edit, inside the caller's transaction. Each row
    // must still be as the edit left it (undo) or found it (redo): one that another
    // program has changed since is refused, naming the row, who and when.
    static Status revert(Database &db, const ChangeSet &changes, const QString &description);
    static Status reapply(Database &db, const ChangeSet &changes, const QString &description);
    // The same check for one row the caller read before: refused, naming who
    // changed it and when, unless the row is still as expected (empty: absent).
    // action completes "cannot …" ("make “Rename term”").
    // With stampsToo false, RecDate and RecUser are not compared: a revert asks
    // whether the data is as the change left it, not who wrote it last.
    static Status requireRow(Database &db,
                             const QString &table,
                             const QVariantList &key,
                             const QVariantList &expected,
                             const QString &action,
                             bool stampsToo = true);

private:
    QSqlQuery &prepared(const QString &key, const std::function<QString()> &sql);
    QVariantList fullRow(const QString &table, const QVariantMap &values) const;
    Status insertFull(const schema::Table &t, const QVariantList &row);

    Database &m_db;
    QString m_user;
    QString m_now;
    ChangeSet *m_journal;
    QHash<QString, QSqlQuery> m_queries;
    // Without a journal (bulk loads) inserts take the native fast path.
    QHash<QString, std::shared_ptr<Database::BulkInsert>> m_bulk;
};

} // namespace sema
