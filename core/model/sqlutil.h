#pragma once

#include "store/database.h"
#include "store/schema.h"

#include <QSqlError>
#include <QSqlQuery>
#include <QVariantList>

namespace sema {

// Runs a read query with bound values; reads of a model that the store has
// opened can only fail on a broken file, which the caller reports.
inline QSqlQuery runQuery(const Database &db, const QString &sql, const QVariantList &binds = {})
{
    QSqlQuery q(db.sql());
    q.setForwardOnly(true);
    q.prepare(sql);
    for (int i = 0; i < binds.size(); ++i)
        q.bindValue(i, binds[i]);
    if (!q.exec())
        qWarning("sema: query failed: %s: %s", qPrintable(sql), qPrintable(q.lastError().text()));
    return q;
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
