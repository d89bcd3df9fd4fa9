#pragma once

#include "rowview.h"
#include "util/result.h"

#include <QHash>
#include <QSqlDatabase>
#include <QString>
#include <QVariantList>

#include <functional>
#include <memory>

struct sqlite3_stmt;

namespace sema {

// One open model file. The only owner of the QtSql connection and of the
// SQLite-native handle: every SQLite-only feature (defensive mode, the backup
// API, data_version, BEGIN IMMEDIATE) lives in database.cpp.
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

    ~Database();
    Database(const Database &) = delete;
    Database &operator=(const Database &) = delete;

    enum class Seed { EmptyModel, ServiceRowsOnly };
    enum class Journal { Wal, Rollback };
    // A new empty model at a path that must not exist yet: the schema, the
    // service rows and (EmptyModel) the root term Терм and the predicate ЭТО.
    // A robot export asks for the service rows only and a rollback journal, so
    // the robot gets one self-contained file.
    static Result<std::unique_ptr<Database>> create(const QString &path,
                                                    const QString &user,
                                                    Seed seed = Seed::EmptyModel,
                                                    Journal journal = Journal::Wal);
    // An existing model; never creates a file.
    static Result<std::unique_ptr<Database>> open(const QString &path, Mode mode);

    QSqlDatabase sql() const { return QSqlDatabase::database(m_connection, false); }
    const QString &path() const { return m_path; }
    Flavour flavour() const { return m_flavour; }
    bool isReadOnly() const { return m_mode == Mode::ReadOnly; }

    // Triggers and views in the file, which Sema never makes: "name (trigger)".
    // A trigger would run on Sema's own edits, so such a file opens read-only.
    const QStringList &plantedObjects() const { return m_planted; }

    bool hasTable(const QString &table) const { return m_columns.contains(table); }
    bool hasColumn(const QString &table, const QString &column) const;
    // SQL condition selecting live rows of a table, for tables without a
    // Deleted column (paper-schema files) always true.
    QString live(const QString &table, const QString &alias = {}) const;

    // Turns a paper-schema file (or an older Sema schema) into the current
    // Sema schema, after writing a backup copy next to it. Returns the backup path.
    Result<QString> upgrade();

    // One transaction per edit. BEGIN IMMEDIATE takes the write lock up front,
    // so a second writer waits (busy timeout) instead of failing half-way.
    Status begin();
    Status commit();
    void rollback();
    bool inTransaction() const { return m_inTransaction; }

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

    // SQLite's data_version: changes when another connection commits.
    qint64 dataVersion() const;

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
        bool isValid() const { return m_stmt != nullptr; }
        // Binds the values (in the order of columns) and inserts the row.
        Status insert(const QVariantList &values);

    private:
        const Database &m_db;
        ::sqlite3_stmt *m_stmt = nullptr;
        QVariantList m_bound; // bindings survive a reset: equal values are not bound again
    };

private:
    Database(QString path, Mode mode);
    Status connect();
    Status readSchema();
    Status configure();

    QString m_path;
    QString m_connection;
    Mode m_mode;
    Flavour m_flavour = Flavour::Sema;
    QHash<QString, QStringList> m_columns; // table -> columns, as in the file
    QStringList m_planted;
    bool m_inTransaction = false;
};

} // namespace sema
