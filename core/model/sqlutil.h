#pragma once

#include "store/database.h"
#include "store/schema.h"

#include <QSqlDriver>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariantList>

namespace sema {

// Runs a read query with bound values; reads of a model that the store has
// opened can only fail on a broken file, which the caller reports.
inline QSqlQuery runQuery(const Database &db, const QString &sql, const QVariantList &binds = {})
{
    for (int attempt = 0;; ++attempt) {
        QSqlQuery q(db.sql());
        q.setForwardOnly(true);
        q.prepare(sql);
        for (int i = 0; i < binds.size(); ++i)
            q.bindValue(i, binds[i]);
        if (q.exec())
            return q;
        // A server that has ended the connection fails the first statement after
        // it; outside a transaction that one runs again on the connection sql()
        // opens anew.
        if (attempt == 0 && db.isServer() && !db.inTransaction() && !q.driver()->isOpen() &&
            db.sql().isOpen())
            continue;
        qWarning("sema: query failed: %s: %s", qPrintable(sql), qPrintable(q.lastError().text()));
        return q;
    }
}

// A column of a table, or a stand-in when a paper-schema file lacks it.
inline QString column(const Database &db,
                      const QString &table,
                      const QString &name,
                      const QString &fallback = QStringLiteral("NULL"))
{
    return db.hasColumn(table, name) ? schema::sqlName(name) : fallback;
}

} // namespace sema
