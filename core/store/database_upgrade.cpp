// Files from elsewhere made Sema models: a backup copy, then the paper schema
// (or an older Sema schema) brought up to the current one.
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

Status Database::backupTo(const QString &target) const
{
    if (QFileInfo::exists(target))
        return Error{QStringLiteral("%1: already exists").arg(target)};
    if (m_server)
        return Error{QStringLiteral("%1: a model on a server is copied to a file with "
                                    "sema-cli pull, not backed up")
                         .arg(m_path)};
    sqlite3 *src = handle(sql());
    if (!src)
        return Error{QStringLiteral("%1: no SQLite handle for a backup").arg(m_path)};
    sqlite3 *dst = nullptr;
    const QByteArray targetPath = QFile::encodeName(native::path(target));
    int rc = sqlite3_open_v2(targetPath.constData(), &dst,
                             SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
    if (rc == SQLITE_OK) {
        sqlite3_backup *b = sqlite3_backup_init(dst, "main", src, "main");
        if (b) {
            rc = sqlite3_backup_step(b, -1);
            sqlite3_backup_finish(b);
            rc = rc == SQLITE_DONE ? SQLITE_OK : rc;
        } else {
            rc = sqlite3_errcode(dst);
        }
    }
    const QString message = QString::fromUtf8(sqlite3_errstr(rc));
    sqlite3_close(dst);
    if (rc != SQLITE_OK) {
        QFile::remove(target);
        return Error{QStringLiteral("%1: backup failed: %2").arg(target, message)};
    }
    return {};
}

Result<QString> Database::upgrade()
{
    if (m_mode == Mode::ReadOnly)
        return Error{QStringLiteral("%1: opened read-only; cannot upgrade").arg(m_path)};
    if (m_flavour == Flavour::Sema && !isOlderSema())
        return QString();
    if (m_server && isOlderSema()) {
        if (Status s = upgradeOnServer(); !s)
            return Error{s.error()};
        return QString();
    }
    if (m_server)
        return Error{QStringLiteral("%1: made by an older Sema; pull it to a file, open that "
                                    "file to upgrade it, and push it back")
                         .arg(m_path)};
    const QString stamp =
        QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMddThhmmss"));
    QString backup = m_path + QStringLiteral(".before-sema-") + stamp;
    for (int n = 2; QFileInfo::exists(backup); ++n)
        backup = m_path + QStringLiteral(".before-sema-%1-%2").arg(stamp).arg(n);
    if (Status s = backupTo(backup); !s)
        return Error{s.error()};
    if (Status s = begin(); !s) {
        QFile::remove(backup); // nothing was upgraded: a retry makes its own
        return Error{s.error()};
    }
    if (isOlderSema()) {
        // Another program may have migrated it while this one was opening it.
        QSqlQuery v(sql());
        if (v.exec(QStringLiteral("PRAGMA user_version")) && v.next() &&
            v.value(0).toInt() == schema::Version) {
            rollback();
            QFile::remove(backup);
            if (Status s = readSchema(); !s)
                return Error{s.error()};
            return QString();
        }
    }
    auto fail = [&](const QString &message) -> Result<QString> {
        rollback();
        return Error{QStringLiteral("%1 (the file is unchanged; backup: %2)").arg(message, backup)};
    };
    const QStringList ddl = schema::createStatements();
    for (const schema::Table &t : schema::tables() + schema::historyTables()) {
        if (!hasTable(t.name)) {
            const QString prefix = QStringLiteral("CREATE TABLE ") + t.name + QLatin1Char(' ');
            for (const QString &s : ddl)
                if (s.startsWith(prefix))
                    if (Status st = exec(s); !st)
                        return fail(st.error());
            continue;
        }
        for (const QString &col : t.columns) {
            if (hasColumn(t.name, col))
                continue;
            QString type = QStringLiteral("INTEGER");
            if (col == QLatin1String("Deleted"))
                type = QStringLiteral("INTEGER NOT NULL DEFAULT 0");
            else if (col == QLatin1String("RecDate") || col == QLatin1String("RecUser") ||
                     col == QLatin1String("Name") || col == QLatin1String("VarName"))
                type = QStringLiteral("TEXT");
            else if (col == QLatin1String("Desc"))
                type = QStringLiteral("TEXT NOT NULL DEFAULT ''");
            if (Status st = exec(
                    QStringLiteral("ALTER TABLE %1 ADD COLUMN \"%2\" %3").arg(t.name, col, type));
                !st)
                return fail(st.error());
        }
    }
    // The paper has no Groups table: its groups are known only by ID.
    if (!hasTable(QStringLiteral("Groups")) && hasTable(QStringLiteral("PropGroups"))) {
        if (Status st = exec(QStringLiteral(
                "INSERT INTO Groups (ID, Name) SELECT DISTINCT GroupID, CAST(GroupID AS TEXT) "
                "FROM PropGroups"));
            !st)
            return fail(st.error());
    }
    for (const QString &s : ddl) {
        if (!s.startsWith(QLatin1String("CREATE UNIQUE INDEX")) &&
            !s.startsWith(QLatin1String("CREATE INDEX")))
            continue;
        QString ifNot = s;
        ifNot.replace(QLatin1String("INDEX "), QLatin1String("INDEX IF NOT EXISTS "));
        if (Status st = exec(ifNot); !st)
            return fail(QStringLiteral("cannot make it a Sema model: %1").arg(st.error()));
    }
    for (const QString &s : schema::seedStatements()) {
        if (!s.contains(QLatin1String("Types VALUES")))
            continue;
        QString orIgnore = s;
        orIgnore.replace(QLatin1String("INSERT INTO"), QLatin1String("INSERT OR IGNORE INTO"));
        if (Status st = exec(orIgnore); !st)
            return fail(st.error());
    }
    for (const QString &s :
         {QStringLiteral("PRAGMA application_id = %1").arg(schema::ApplicationId),
          QStringLiteral("PRAGMA user_version = %1").arg(schema::Version)})
        if (Status st = exec(s); !st)
            return fail(st.error());
    if (Status s = commit(); !s)
        return fail(s.error());
    exec(QStringLiteral("PRAGMA journal_mode = WAL"));
    if (Status s = readSchema(); !s)
        return Error{s.error()};
    return backup;
}

} // namespace sema
