#pragma once

#include "location.h"
#include "rowview.h"
#include "schema.h"
#include "util/result.h"

#include <QDeadlineTimer>
#include <QHash>
#include <QSqlDatabase>
#include <QString>
#include <QVariantList>

#include <functional>
#include <memory>
#include <optional>

class QSqlError;
class QSqlQuery;
struct sqlite3_stmt;

namespace sema {

// A failed statement as one message: where, then the database's own words.
Error sqlError(const QString &where, const QSqlError &e);

// One open model: an SQLite file, or a schema on a PostgreSQL server when the
// location is a connection (location.h). The only owner of the QtSql
// connection and of the SQLite-native handle: every SQLite-only feature
// (defensive mode, the backup API, data_version, BEGIN IMMEDIATE, native bulk
// statements) lives in database.cpp, database_bulk.cpp and database_upgrade.cpp,
// every PostgreSQL-only one in database_server.cpp. Everything else in Sema
// writes SQL that both accept.
class Database final
{
public:
    enum class Mode { ReadOnly, ReadWrite };
    // Sema: made by Sema (application_id). Paper: the paper's schema written by
    // another tool, read as it is and never modified unless upgraded.
    enum class Flavour { Sema, Paper };

    // How long an edit waits for another program's write to finish before it is
    // refused as "in use by another program".
    static constexpr int BusyTimeoutMs = 5000;
    // Called (on the waiting connection's thread) when a statement starts to wait
    // for another program's lock: sema-cli says so on stderr, the editor in its
    // status bar. Set once, before connections are opened.
    static void setWaitNotice(std::function<void(const QString &path)> notice);
    static std::function<void(const QString &path)> waitNoticeFunction();
    // Asked, on the connecting thread, when a server wants a password that
    // libpq's password file does not hold (again: the last one was refused):
    // the password, or nothing to give up. The editor asks in a dialog, sema-cli
    // on the terminal. A password given is kept in memory only, for the session's
    // other connections to that server as that user; it is never shown or saved.
    using PasswordPrompt =
        std::function<std::optional<QString>(const QString &connection, bool again)>;
    static void setPasswordPrompt(PasswordPrompt prompt);

    // The server's roles of a team (sema-cli server-init, docs/server.md): a
    // reader may read every model of the database, an editor also edit it.
    static constexpr const char ReaderRole[] = "sema_reader";
    static constexpr const char EditorRole[] = "sema_editor";
    // Makes the two roles when they are missing and grants them every Sema
    // model of the connection's database, and the models its user makes later;
    // makes readers and editors of existing login roles. All or nothing; one
    // line per step taken.
    static Result<QStringList> initServerRoles(const QString &connection,
                                               const QStringList &readers,
                                               const QStringList &editors);

    ~Database();
    Database(const Database &) = delete;
    Database &operator=(const Database &) = delete;

    // Nothing: the bare tables, for a copy of a whole model (transfer.h).
    enum class Seed { EmptyModel, ServiceRowsOnly, Nothing };
    enum class Journal { Wal, Rollback };
    // A new empty model at a location (a path or a connection) that must not
    // exist yet: the schema, the service rows and (EmptyModel) the root term Терм
    // and the predicate ЭТО. A robot export asks for the service rows only (and
    // no change history) and a rollback journal, so the robot gets one
    // self-contained file.
    static Result<std::unique_ptr<Database>> create(const QString &path,
                                                    const QString &user,
                                                    Seed seed = Seed::EmptyModel,
                                                    Journal journal = Journal::Wal);
    // An existing model; never creates a file or a schema.
    static Result<std::unique_ptr<Database>> open(const QString &location, Mode mode);

    // Whether a model is at the location; an error when the server cannot be asked.
    static Result<bool> exists(const QString &location);
    // Replaces the model at target with the one at staging, in one step: a
    // rename(2) of files, or one transaction dropping the old schema and renaming
    // the new one. Both locations are of one kind, on one server.
    static Status replace(const QString &staging, const QString &target);
    // Removes a model that must not stay (a half-made copy): its files, or its schema.
    static void discard(const QString &location);

    // On a server a connection the server dropped is opened again here, at its
    // next use outside a transaction (reconnectServer()).
    QSqlDatabase sql() const;
    // The file's path, or the connection without secrets: what messages name.
    const QString &path() const { return m_path; }
    bool isServer() const { return m_server.has_value(); }
    schema::Dialect dialect() const
    {
        return m_server ? schema::Dialect::PostgreSQL : schema::Dialect::SQLite;
    }
    Flavour flavour() const { return m_flavour; }
    // Made by an older Sema (schema::Version): read as it is, migrated when it
    // is opened for writing (upgrade()).
    bool isOlderSema() const
    {
        return m_flavour == Flavour::Sema && m_schemaVersion < schema::Version;
    }
    bool isReadOnly() const { return m_mode == Mode::ReadOnly; }
    // On a server: the role the server knows this connection as, and whether it
    // may write every table of the model. A model opened ReadWrite by a role
    // that may not is open ReadOnly instead, so that no edit (nor its write
    // lock) is ever tried; Model::readOnlyReason says why.
    const QString &serverRole() const { return m_serverRole; }
    bool mayWrite() const { return m_mayWrite; }

    // Triggers and views in the file, which Sema never makes: "name (trigger)".
    // A trigger would run on Sema's own edits, so such a file opens read-only.
    const QStringList &plantedObjects() const { return m_planted; }

    bool hasTable(const QString &table) const { return m_columns.contains(table); }
    // Every table of the model as the database spells it (a server folds the
    // schema's names to lower case), for statements on tables Sema does not know.
    const QStringList &storedTableNames() const { return m_storedTables; }
    bool hasColumn(const QString &table, const QString &column) const;
    // SQL condition selecting live rows of a table, for tables without a
    // Deleted column (paper-schema files) always true.
    QString live(const QString &table, const QString &alias = {}) const;

    // An inner join that keeps the tables in the order written: SQLite's CROSS
    // JOIN (its one join-order hint); a plain JOIN on a server, which has no such
    // hint and takes no ON clause after CROSS JOIN.
    QString orderedJoin() const
    {
        return m_server ? QStringLiteral("JOIN") : QStringLiteral("CROSS JOIN");
    }

    // Turns a paper-schema file (or an older Sema schema) into the current
    // Sema schema, after writing a backup copy next to it. Returns the backup path
    // (empty when there was nothing to do, or on a server, whose DDL is one
    // transaction: a failed upgrade leaves the model as it was).
    Result<QString> upgrade();

    // One transaction per edit. BEGIN IMMEDIATE takes the write lock up front,
    // so a second writer waits (busy timeout) instead of failing half-way.
    Status begin();
    Status commit();
    void rollback();
    bool inTransaction() const { return m_inTransaction; }
    // A read-only transaction in which every read sees one moment of the model,
    // whatever other clients commit meanwhile (a whole-model copy); ended by rollback().
    Status beginSnapshot();

    // Copies the whole database to a new file with SQLite's backup API.
    Status backupTo(const QString &target) const;

    // Runs one statement; on failure returns the driver's message.
    Status exec(const QString &sql);

    // Reads every row of a table in the layout of schema::Table::columns; a
    // column the file lacks (paper schema) reads as NULL, Deleted as 0, and a
    // missing table has no rows. Columns named in skip read as NULL without being
    // fetched (a scan that needs no audit columns). The checker's full read.
    Status scanTable(const QString &table,
                     const std::function<void(const RowView &)> &row,
                     const QStringList &skip = {}) const;

    // Changes when another connection commits: SQLite's data_version; on a
    // server, the model's commit count less this connection's own commits.
    // On a server a connection the server dropped (a restart) is opened again
    // here, so a window's once-a-second look also brings it back.
    qint64 dataVersion();
    // On a server every commit also sends a PostgreSQL notification on the
    // model's channel. This subscribes the connection's driver to it: its
    // QSqlDriver::notification signal then fires (on this connection's thread,
    // from its event loop) when another client commits. False for a file, whose
    // other writers are seen only by asking dataVersion().
    bool listenForCommits();

    // The fast path of bulk loads (a text load, a robot export): one native
    // prepared INSERT, values bound without QVariant conversions. Same SQL,
    // same values as an ordinary insert; only the per-row overhead differs.
    class BulkInsert final
    {
    public:
        BulkInsert(const Database &db, const QString &table, const QStringList &columns);
        ~BulkInsert();
        BulkInsert(const BulkInsert &) = delete;
        BulkInsert &operator=(const BulkInsert &) = delete;
        bool isValid() const { return m_stmt != nullptr || m_query != nullptr; }
        // Binds the values (in the order of columns) and inserts the row.
        Status insert(const QVariantList &values);

    private:
        const Database &m_db;
        ::sqlite3_stmt *m_stmt = nullptr;
        std::unique_ptr<QSqlQuery> m_query; // on a server: one prepared INSERT
        QVariantList m_bound; // bindings survive a reset: equal values are not bound again
    };

private:
    Database(QString path, Mode mode);
    Status connect();
    Status readSchema();
    Status configure();
    Status checkFlavour(int applicationId, int version);
    // An older Sema's model opened for writing is brought up to date at once.
    Status migrateIfOlder();
    // The tables and rows of a new model (create()).
    static QStringList creationStatements(schema::Dialect dialect, Seed seed);
    // RecDate and RecUser of the rows a new model starts with.
    Status stampSeedRows(const QString &user);

    // database_server.cpp
    static Result<bool> existsOnServer(const ServerLocation &where);
    static Status replaceOnServer(const ServerLocation &staging, const ServerLocation &target);
    static void discardOnServer(const ServerLocation &where);
    static Result<std::unique_ptr<Database>>
    createOnServer(const ServerLocation &where, const QString &user, Seed seed);
    static Result<std::unique_ptr<Database>> openOnServer(const ServerLocation &where, Mode mode);
    // A connection to the server, the model's schema first in the search path;
    // reads nothing of the model (it may not exist yet).
    static Result<std::unique_ptr<Database>> connectToServer(const ServerLocation &where,
                                                             Mode mode);
    Status connectServer();
    Status readServerSchema();
    Status upgradeOnServer();
    Status beginOnServer();
    Status commitOnServer();
    qint64 serverDataVersion();
    Status followUpgradeUnderLock();
    // Reads the schema again when the model's version differs from the one last seen.
    void followServerVersion(int userVersion);
    // The session settings of a server connection (search path, read-only, …).
    Status configureSession();
    // A connection the server has dropped (a restart, an idle timeout), opened
    // again outside a transaction with its session and its subscription; false
    // when it was not lost or cannot be opened now.
    bool reconnectServer();
    Status scanServerTable(const QString &select,
                           int columns,
                           const std::function<void(const RowView &)> &row) const;
    // The model's schema as an SQL identifier.
    QString schemaName() const;

    // database_access.cpp
    // Opens the connection, asking for a password (setPasswordPrompt) when the
    // server wants one that libpq's password file does not hold.
    Status openServerConnection(QSqlDatabase &db);
    // Whether the role may read the model (an error when not) and write it.
    Status readServerPrivileges();
    Status requireCreatePrivilege();

    QString m_path;
    std::optional<ServerLocation> m_server;
    qint64 m_ownCommits = 0;
    QString m_connection;
    Mode m_mode;
    Flavour m_flavour = Flavour::Sema;
    int m_schemaVersion = schema::Version;
    int m_seenServerVersion = schema::Version; // sema_meta's user_version, as last read
    QHash<QString, QStringList> m_columns;     // table (the schema's spelling) -> columns
    QStringList m_storedTables;
    QStringList m_planted;
    bool m_inTransaction = false;
    bool m_listening = false; // subscribed to the model's notifications
    bool m_reconnecting = false;
    QDeadlineTimer m_nextReconnect; // expired: a lost connection may be opened again now
    static constexpr int ReconnectPauseMs = 3000;
    static constexpr int ConnectTimeoutS = 10; // unless the connection names connect_timeout
    bool m_connected = false;                  // once: only a lost connection is opened again
    QString m_serverRole;
    bool m_mayWrite = true;
};

} // namespace sema
