// The PostgreSQL side of Database: a model is one schema of a server database,
// with the same tables and columns as a file (DESIGN §1). Only what PostgreSQL
// does differently from SQLite is here: connecting, reading the catalog, the
// per-model write lock, the commit counter and the schema-level copy steps.

#include "database.h"
#include "schema.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QScopedValueRollback>
#include <QSqlDriver>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>

namespace sema {

namespace {

// Service settings of a server model, in the place PRAGMA application_id and
// user_version take in a file; revision counts commits (dataVersion()).
const char *const MetaTable = "sema_meta";

// Names PostgreSQL folded to lower case, back to the schema's spelling.
QString schemaTableName(const QString &folded)
{
    for (const QList<schema::Table> *list : {&schema::tables(), &schema::historyTables()})
        for (const schema::Table &t : *list)
            if (t.name.compare(folded, Qt::CaseInsensitive) == 0)
                return t.name;
    return folded;
}

bool sameServer(const ServerLocation &a, const ServerLocation &b)
{
    return a.host == b.host && a.port == b.port && a.database == b.database && a.user == b.user;
}

} // namespace

QString Database::schemaName() const
{
    return schema::quoted(m_server->model);
}

namespace {

// A channel name is an identifier of at most 63 bytes; a model's name may be
// longer and in any script, so the channel is named by a hash of it.
QString channelOf(const QString &model)
{
    return QStringLiteral("sema_") +
           QString::fromLatin1(
               QCryptographicHash::hash(model.toUtf8(), QCryptographicHash::Sha1).toHex().left(20));
}

} // namespace

bool Database::listenForCommits()
{
    if (!m_server)
        return false;
    m_listening = sql().driver()->subscribeToNotification(channelOf(m_server->model));
    return m_listening;
}

bool Database::reconnectServer()
{
    if (!m_server || m_inTransaction || m_reconnecting || !m_connected)
        return false;
    // After a failed attempt the next waits a while: every query would
    // otherwise block on its own attempt while the server is away.
    if (!m_nextReconnect.hasExpired())
        return false;
    const QScopedValueRollback guard(m_reconnecting, true);
    QSqlDatabase db = QSqlDatabase::database(m_connection, false);
    if (db.isOpen() && QSqlQuery(db).exec(QStringLiteral("SELECT 1")))
        return false;
    db.close();
    if (!openServerConnection(db) || !configureSession()) {
        m_nextReconnect.setRemainingTime(ReconnectPauseMs);
        return false;
    }
    if (m_listening)
        listenForCommits();
    return true;
}

Status Database::connectServer()
{
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), m_connection);
    if (!db.isValid())
        return Error{QStringLiteral("%1: the Qt PostgreSQL driver (QPSQL) is not installed "
                                    "(Debian: libqt6sql6-psql)")
                         .arg(m_path)};
    const ServerLocation &s = *m_server;
    if (!s.host.isEmpty())
        db.setHostName(s.host);
    if (s.port > 0)
        db.setPort(s.port);
    if (!s.user.isEmpty())
        db.setUserName(s.user);
    if (!s.database.isEmpty())
        db.setDatabaseName(s.database);
    // libpq waits for ever for a host that does not answer.
    QString options = s.options;
    if (!options.contains(QLatin1String("connect_timeout=")))
        options += QLatin1String(options.isEmpty() ? "" : ";") +
                   QStringLiteral("connect_timeout=%1").arg(ConnectTimeoutS);
    db.setConnectOptions(options);
    if (Status opened = openServerConnection(db); !opened)
        return opened;
    m_connected = true;
    return configureSession();
}

Status Database::configureSession()
{
    const ServerLocation &s = *m_server;
    // Notices ("schema ... does not exist, skipping") are not for the user.
    QStringList settings{QStringLiteral("SET client_min_messages TO warning")};
    if (!s.model.isEmpty()) // none: a connection to the whole database (server-init)
        settings << QStringLiteral("SET search_path TO %1").arg(schemaName());
    if (m_mode == Mode::ReadOnly)
        settings << QStringLiteral("SET default_transaction_read_only TO on");
    for (const QString &statement : settings)
        if (Status s = exec(statement); !s)
            return s;
    return {};
}

Result<std::unique_ptr<Database>> Database::connectToServer(const ServerLocation &where, Mode mode)
{
    std::unique_ptr<Database> d(new Database(where.display(), mode));
    d->m_server = where;
    if (Status s = d->connectServer(); !s)
        return Error{s.error()};
    return d;
}

Result<std::unique_ptr<Database>> Database::openOnServer(const ServerLocation &where, Mode mode)
{
    Result<std::unique_ptr<Database>> connected = connectToServer(where, mode);
    if (!connected)
        return connected;
    std::unique_ptr<Database> d = std::move(connected).value();
    if (Status s = d->readServerSchema(); !s)
        return Error{s.error()};
    if (Status s = d->migrateIfOlder(); !s)
        return Error{s.error()};
    return d;
}

Status Database::upgradeOnServer()
{
    // The tables the model lacks, then the version, in one transaction under the
    // model's write lock; its commit tells the other clients, who read the schema
    // again (serverDataVersion) and so record their edits in the new history.
    if (Status s = begin(); !s)
        return s;
    if (Status s = readServerSchema(); !s || !isOlderSema()) {
        rollback(); // upgraded by another client meanwhile
        return s;
    }
    QStringList statements;
    for (const QList<schema::Table> *list : {&schema::tables(), &schema::historyTables()})
        for (const schema::Table &t : *list)
            if (!hasTable(t.name))
                for (const QString &ddl : schema::createStatements(schema::Dialect::PostgreSQL))
                    if (ddl.startsWith(QStringLiteral("CREATE TABLE %1 ").arg(t.name)) ||
                        ddl.contains(QStringLiteral(" ON %1(").arg(t.name)))
                        statements << ddl;
    // The new tables get the grants the model's tables have (sema-cli server-init),
    // so readers and editors keep their access.
    QSqlQuery grants(sql());
    grants.prepare(QStringLiteral(
        "SELECT DISTINCT grantee, privilege_type FROM information_schema.role_table_grants "
        "WHERE table_schema = ? AND table_name = 'terms' AND grantee <> current_user"));
    grants.addBindValue(m_server->model);
    if (grants.exec())
        while (grants.next())
            for (const schema::Table &t : schema::historyTables())
                if (!hasTable(t.name))
                    statements << QStringLiteral("GRANT %1 ON %2 TO %3")
                                      .arg(grants.value(1).toString(), t.name,
                                           grants.value(0).toString() == QLatin1String("PUBLIC")
                                               ? QStringLiteral("PUBLIC")
                                               : schema::quoted(grants.value(0).toString()));
    statements << QStringLiteral("UPDATE %1 SET value = %2 WHERE key = 'user_version'")
                      .arg(QString::fromLatin1(MetaTable))
                      .arg(schema::Version);
    for (const QString &st : std::as_const(statements))
        if (Status s = exec(st); !s) {
            rollback();
            return Error{QStringLiteral("%1 (the model is unchanged)").arg(s.error())};
        }
    if (Status s = commit(); !s)
        return s;
    return readServerSchema();
}

Status Database::readServerSchema()
{
    const QString model = m_server->model;
    QSqlQuery q(sql());
    q.prepare(QStringLiteral("SELECT 1 FROM pg_namespace WHERE nspname = ?"));
    q.addBindValue(model);
    if (!q.exec())
        return sqlError(m_path, q.lastError());
    if (!q.next())
        return Error{QStringLiteral("%1: there is no model “%2” on the server (sema-cli push "
                                    "MODEL.db %1 puts one there)")
                         .arg(m_path, model)};
    if (Status s = readServerPrivileges(); !s)
        return s;
    m_columns.clear();
    q.prepare(QStringLiteral("SELECT table_name, column_name FROM information_schema.columns "
                             "WHERE table_schema = ? ORDER BY table_name, ordinal_position"));
    q.addBindValue(model);
    if (!q.exec())
        return sqlError(m_path, q.lastError());
    m_storedTables.clear();
    while (q.next()) {
        const QString table = q.value(0).toString();
        if (m_storedTables.isEmpty() || m_storedTables.last() != table)
            m_storedTables << table;
        m_columns[schemaTableName(table)] << q.value(1).toString();
    }
    // Whatever runs by itself on a write (a trigger, a rule) or stands in for a
    // table (a view) is not Sema's: as in a file, such a model is only read.
    m_planted.clear();
    q.prepare(QStringLiteral(
        "SELECT t.tgname, 'trigger' FROM pg_trigger t JOIN pg_class c ON c.oid = t.tgrelid "
        "JOIN pg_namespace n ON n.oid = c.relnamespace WHERE n.nspname = ? AND NOT t.tgisinternal "
        "UNION ALL SELECT r.rulename, 'rule' FROM pg_rewrite r JOIN pg_class c ON c.oid = "
        "r.ev_class JOIN pg_namespace n ON n.oid = c.relnamespace WHERE n.nspname = ? AND "
        "r.rulename <> '_RETURN' "
        "UNION ALL SELECT c.relname, 'view' FROM pg_class c JOIN pg_namespace n ON n.oid = "
        "c.relnamespace WHERE n.nspname = ? AND c.relkind IN ('v', 'm') ORDER BY 1"));
    for (int i = 0; i < 3; ++i)
        q.addBindValue(model);
    if (!q.exec())
        return sqlError(m_path, q.lastError());
    while (q.next())
        m_planted << QStringLiteral("%1 (%2)").arg(q.value(0).toString(), q.value(1).toString());
    if (!m_planted.isEmpty() && m_mode == Mode::ReadWrite)
        return Error{QStringLiteral("%1: holds triggers, rules or views that Sema does not make "
                                    "(%2); they would run on every edit, so the model can only "
                                    "be opened read-only")
                         .arg(m_path, m_planted.join(QStringLiteral(", ")))};
    if (!m_columns.contains(QString::fromLatin1(MetaTable)) ||
        !m_columns.contains(QStringLiteral("Terms")))
        return Error{QStringLiteral("%1: the schema “%2” is not a Sema model (it has no %3 or "
                                    "Terms table)")
                         .arg(m_path, model, QString::fromLatin1(MetaTable))};
    int appId = 0, version = 0;
    if (!q.exec(QStringLiteral("SELECT key, value FROM %1").arg(QString::fromLatin1(MetaTable))))
        return sqlError(m_path, q.lastError());
    while (q.next()) {
        if (q.value(0).toString() == QLatin1String("application_id"))
            appId = q.value(1).toInt();
        else if (q.value(0).toString() == QLatin1String("user_version"))
            version = q.value(1).toInt();
    }
    m_seenServerVersion = version;
    return checkFlavour(appId, version);
}

Result<std::unique_ptr<Database>>
Database::createOnServer(const ServerLocation &where, const QString &user, Seed seed)
{
    Result<std::unique_ptr<Database>> connected = connectToServer(where, Mode::ReadWrite);
    if (!connected)
        return connected;
    std::unique_ptr<Database> d = std::move(connected).value();
    if (Status s = d->requireCreatePrivilege(); !s)
        return Error{s.error()};
    Result<bool> exists = existsOnServer(where);
    if (!exists)
        return Error{exists.error()};
    if (exists.value())
        return Error{QStringLiteral("%1: already exists; Sema makes a new model and never "
                                    "overwrites one")
                         .arg(d->m_path)};
    // One transaction: PostgreSQL's DDL is transactional, so a failure leaves no schema.
    if (Status s = d->exec(QStringLiteral("BEGIN")); !s)
        return Error{s.error()};
    d->m_inTransaction = true;
    QStringList statements{QStringLiteral("CREATE SCHEMA %1").arg(d->schemaName())};
    statements << creationStatements(schema::Dialect::PostgreSQL, seed);
    statements << QStringLiteral("CREATE TABLE %1 (key TEXT PRIMARY KEY, value BIGINT NOT NULL)")
                      .arg(QString::fromLatin1(MetaTable))
               << QStringLiteral("INSERT INTO %1 VALUES ('application_id', %2), "
                                 "('user_version', %3), ('revision', 0)")
                      .arg(QString::fromLatin1(MetaTable))
                      .arg(schema::ApplicationId)
                      .arg(schema::Version);
    for (const QString &s : statements) {
        if (Status st = d->exec(s); !st) {
            d->rollback();
            return Error{st.error()};
        }
    }
    if (Status s = d->stampSeedRows(user); !s) {
        d->rollback();
        return Error{s.error()};
    }
    if (Status s = d->exec(QStringLiteral("COMMIT")); !s) {
        d->rollback();
        return Error{s.error()};
    }
    d->m_inTransaction = false;
    if (Status s = d->readServerSchema(); !s)
        return Error{s.error()};
    return d;
}

Status Database::beginOnServer()
{
    // A reader never takes the write lock nor bumps the revision.
    if (m_mode == Mode::ReadOnly)
        return Error{QStringLiteral("%1: the model is open read-only").arg(m_path)};
    if (Status s = exec(QStringLiteral("BEGIN")); !s) {
        // Nothing has been done yet: after a server restart, once more.
        if (!reconnectServer())
            return s;
        if (Status again = exec(QStringLiteral("BEGIN")); !again)
            return again;
    }
    m_inTransaction = true;
    // One writer per model at a time, as SQLite's write lock gives a file: the
    // edits of a model are serialized, so each reads what the last one wrote.
    auto fail = [&](const Error &e) -> Status {
        rollback();
        return e;
    };
    if (Status s = exec(QStringLiteral("SET LOCAL lock_timeout = %1").arg(BusyTimeoutMs)); !s)
        return fail(Error{s.error()});
    const QString key = QStringLiteral("sema:") + m_server->model;
    QSqlQuery q(sql());
    q.prepare(QStringLiteral("SELECT pg_try_advisory_xact_lock(hashtext(?))"));
    q.addBindValue(key);
    if (!q.exec() || !q.next())
        return fail(sqlError(m_path, q.lastError()));
    if (q.value(0).toBool())
        return followUpgradeUnderLock();
    {
        std::function<void(const QString &)> notice = waitNoticeFunction();
        if (notice)
            notice(m_path);
    }
    q.prepare(QStringLiteral("SELECT pg_advisory_xact_lock(hashtext(?))"));
    q.addBindValue(key);
    if (!q.exec()) {
        const QSqlError e = q.lastError();
        if (e.nativeErrorCode() == QLatin1String("55P03"))
            return fail(Error{QStringLiteral("%1: the model is in use by another program (another "
                                             "client is writing it); try again")
                                  .arg(m_path)});
        return fail(sqlError(m_path, e));
    }
    return followUpgradeUnderLock();
}

Status Database::followUpgradeUnderLock()
{
    // Only a client that read the model as older asks: another client may have
    // upgraded it while this one waited, and its new tables (the history) are
    // this edit's too.
    if (!isOlderSema())
        return {};
    QSqlQuery v(sql());
    if (!v.exec(QStringLiteral("SELECT value FROM %1 WHERE key = 'user_version'")
                    .arg(QString::fromLatin1(MetaTable))) ||
        !v.next()) {
        Error e = sqlError(m_path, v.lastError());
        rollback();
        return e;
    }
    followServerVersion(v.value(0).toInt());
    return {};
}

void Database::followServerVersion(int userVersion)
{
    if (userVersion == m_seenServerVersion)
        return;
    m_seenServerVersion = userVersion; // once per version: a newer Sema's stays refused
    if (Status s = readServerSchema(); !s)
        qWarning("sema: %s", qPrintable(s.error()));
}

Status Database::commitOnServer()
{
    if (m_mode == Mode::ReadWrite) {
        if (Status s = exec(QStringLiteral("UPDATE %1 SET value = value + 1 WHERE key = 'revision'")
                                .arg(QString::fromLatin1(MetaTable)));
            !s) {
            rollback();
            return s;
        }
        // Delivered to every listener when the transaction commits, never before.
        QSqlQuery notify(sql());
        notify.prepare(QStringLiteral("SELECT pg_notify(?, '')"));
        notify.addBindValue(channelOf(m_server->model));
        if (!notify.exec()) {
            Error e = sqlError(m_path, notify.lastError());
            rollback();
            return e;
        }
    }
    if (Status s = exec(QStringLiteral("COMMIT")); !s) {
        rollback();
        return s;
    }
    m_inTransaction = false;
    if (m_mode == Mode::ReadWrite)
        ++m_ownCommits;
    return {};
}

qint64 Database::serverDataVersion()
{
    for (int attempt = 0; attempt < 2; ++attempt) {
        QSqlQuery q(sql());
        if (q.exec(QStringLiteral("SELECT key, value FROM %1 WHERE key IN ('revision', "
                                  "'user_version') ORDER BY key")
                       .arg(QString::fromLatin1(MetaTable))) &&
            q.next()) {
            const qint64 revision = q.value(1).toLongLong();
            // Another client upgraded the model: its new tables are this one's too.
            if (q.next() && !m_inTransaction)
                followServerVersion(q.value(1).toInt());
            return revision - m_ownCommits;
        }
        if (!reconnectServer())
            break;
    }
    return -1;
}

Status Database::scanServerTable(const QString &select,
                                 int columns,
                                 const std::function<void(const RowView &)> &row) const
{
    QSqlQuery q(sql());
    q.setForwardOnly(true);
    if (!q.exec(select))
        return sqlError(m_path, q.lastError());
    QVariantList values(columns);
    const VariantRow view(values);
    while (q.next()) {
        for (int i = 0; i < columns; ++i)
            values[i] = q.value(i);
        row(view);
    }
    if (q.lastError().isValid())
        return sqlError(m_path, q.lastError());
    return {};
}

Result<bool> Database::existsOnServer(const ServerLocation &where)
{
    Result<std::unique_ptr<Database>> d = connectToServer(where, Mode::ReadOnly);
    if (!d)
        return Error{d.error()};
    QSqlQuery q((*d)->sql());
    q.prepare(QStringLiteral("SELECT 1 FROM pg_namespace WHERE nspname = ?"));
    q.addBindValue(where.model);
    if (!q.exec())
        return sqlError((*d)->m_path, q.lastError());
    return q.next();
}

Status Database::replaceOnServer(const ServerLocation &staging, const ServerLocation &target)
{
    if (!sameServer(staging, target))
        return Error{QStringLiteral("%1: a model is only replaced by one on the same server")
                         .arg(target.display())};
    Result<std::unique_ptr<Database>> connected = connectToServer(target, Mode::ReadWrite);
    if (!connected)
        return Error{connected.error()};
    std::unique_ptr<Database> d = std::move(connected).value();
    // The open model's writers wait for this as for any edit, and its editors
    // are told (NOTIFY) and see a revision they have not seen.
    if (Status s = d->beginOnServer(); !s)
        return s;
    auto fail = [&](const Error &e) -> Status {
        d->rollback();
        return e;
    };
    const QString schema = schema::quoted(target.model);
    const QString meta = schema + QLatin1Char('.') + QString::fromLatin1(MetaTable);
    qint64 revision = 0;
    Result<bool> exists = existsOnServer(target);
    if (!exists)
        return fail(Error{exists.error()});
    if (exists.value()) {
        // Only a Sema model is replaced, and only its own tables go: a schema of
        // something else, or tables another schema's views depend on, stay.
        QSqlQuery q(d->sql());
        if (!q.exec(QStringLiteral("SELECT key, value FROM %1").arg(meta)))
            return fail(Error{QStringLiteral("%1: the schema “%2” is not a Sema model; it was not "
                                             "replaced")
                                  .arg(d->m_path, target.model)});
        int appId = 0;
        while (q.next()) {
            if (q.value(0).toString() == QLatin1String("application_id"))
                appId = q.value(1).toInt();
            else if (q.value(0).toString() == QLatin1String("revision"))
                revision = q.value(1).toLongLong();
        }
        if (appId != schema::ApplicationId)
            return fail(Error{QStringLiteral("%1: the schema “%2” is not a Sema model; it was not "
                                             "replaced")
                                  .arg(d->m_path, target.model)});
        QStringList tables;
        q.prepare(QStringLiteral("SELECT tablename FROM pg_tables WHERE schemaname = ?"));
        q.addBindValue(target.model);
        if (!q.exec())
            return fail(sqlError(d->m_path, q.lastError()));
        while (q.next())
            tables << schema + QLatin1Char('.') + schema::quoted(q.value(0).toString());
        if (!tables.isEmpty()) {
            QSqlQuery drop(d->sql());
            if (!drop.exec(QStringLiteral("DROP TABLE %1 RESTRICT")
                               .arg(tables.join(QStringLiteral(", "))))) {
                const QSqlError e = drop.lastError();
                if (e.nativeErrorCode() != QLatin1String("2BP01"))
                    return fail(sqlError(d->m_path, e));
                // Not PostgreSQL's hint (DROP … CASCADE would drop the others' views).
                const QString text = e.databaseText();
                const qsizetype at = text.indexOf(QLatin1String("DETAIL:"));
                const QString detail =
                    at < 0 ? QString()
                           : text.mid(at + 7).section(QLatin1Char('\n'), 0, 0).trimmed();
                return fail(Error{QStringLiteral("%1: other objects on the server depend on the "
                                                 "model's tables (%2); it was not replaced")
                                      .arg(d->m_path, detail)});
            }
        }
        if (Status s = d->exec(QStringLiteral("DROP SCHEMA %1 RESTRICT").arg(schema)); !s)
            return fail(Error{s.error()});
    }
    for (const QString &step :
         {QStringLiteral("ALTER SCHEMA %1 RENAME TO %2").arg(schema::quoted(staging.model), schema),
          QStringLiteral("UPDATE %1 SET value = value + %2 WHERE key = 'revision'")
              .arg(meta)
              .arg(revision + 1)})
        if (Status s = d->exec(step); !s)
            return fail(Error{s.error()});
    QSqlQuery notify(d->sql());
    notify.prepare(QStringLiteral("SELECT pg_notify(?, '')"));
    notify.addBindValue(channelOf(target.model));
    if (!notify.exec())
        return fail(sqlError(d->m_path, notify.lastError()));
    if (Status s = d->exec(QStringLiteral("COMMIT")); !s)
        return fail(Error{s.error()});
    d->m_inTransaction = false;
    return {};
}

void Database::discardOnServer(const ServerLocation &where)
{
    if (Result<std::unique_ptr<Database>> d = connectToServer(where, Mode::ReadWrite))
        (*d)->exec(
            QStringLiteral("DROP SCHEMA IF EXISTS %1 CASCADE").arg(schema::quoted(where.model)));
}

} // namespace sema
