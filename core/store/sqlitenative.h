#pragma once

// The SQLite-native pieces the database*.cpp files share (private to core/store).

#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlDriver>
#include <QVariant>

#include <sqlite3.h>

namespace sema::native {

inline QString path(const QString &path)
{
    return QFileInfo(path).absoluteFilePath();
}

// The driver's sqlite3*; null on a server connection.
inline sqlite3 *handle(const QSqlDatabase &db)
{
    const QVariant v = db.driver()->handle();
    if (v.isValid() && qstrcmp(v.typeName(), "sqlite3*") == 0)
        return *static_cast<sqlite3 *const *>(v.data());
    return nullptr;
}

// A bulk load or a full read of a large model touches 1M-row B-trees; SQLite's
// 2 MB default cache makes that disk-bound. Memory is only taken when used.
inline const char *const CacheSizePragma = "PRAGMA cache_size = -262144";

} // namespace sema::native
