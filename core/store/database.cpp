#include "database.h"

#include "schema.h"
#include "sqlitenative.h"

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QScopeGuard>
#include <QSqlDriver>
#include <QSqlError>
#include <QSqlQuery>
#include <QUrl>
#include <QVariant>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <sqlite3.h>

namespace sema {

using namespace native;

namespace {

std::atomic<int> connectionCounter{0};

} // namespace

Error sqlError(const QString &path, const QSqlError &e)
{
    QString text = e.databaseText().trimmed();
    // PostgreSQL's own prefix, and QPSQL's SQLSTATE line; the path says where already.
    if (text.startsWith(QLatin1String("ERROR:")))
        text = text.mid(6).trimmed();
    static const QRegularExpression sqlState(QStringLiteral("\\n\\([0-9A-Z]{5}\\)$"));
    text.remove(sqlState);
    if (text.isEmpty())
        text = e.text().trimmed(); // a connection lost says nothing of its own
    if (text.isEmpty())
        text = QStringLiteral("the database did not answer");
    return Error{QStringLiteral("%1: %2").arg(path, text)};
}

Database::Database(QString path, Mode mode)
    : m_path(std::move(path))
    , m_connection(QStringLiteral("sema-db-%1").arg(connectionCounter++))
    , m_mode(mode)
{}

Database::~Database()
{
    {
        // Not sql(): a connection the server has ended is not opened again to be closed.
        QSqlDatabase db = QSqlDatabase::database(m_connection, false);
        if (db.isOpen()) {
            if (m_inTransaction)
                QSqlQuery(db).exec(QStringLiteral("ROLLBACK"));
            db.close();
        }
    }
    QSqlDatabase::removeDatabase(m_connection);
}

Status Database::connect()
{
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), m_connection);
    if (!db.isValid())
        return Error{QStringLiteral("the Qt SQLite driver (QSQLITE) is not available")};
    QString options = QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1").arg(BusyTimeoutMs);
    if (m_mode == Mode::ReadOnly)
        options += QStringLiteral(";QSQLITE_OPEN_READONLY");
    // A WAL model in a folder the user may not write can only be read without its
    // -shm file as an immutable file (SQLite then takes no locks and reads no
    // -wal): the one way to read a model someone shared read-only, and right only
    // while no -wal holds changes the file itself does not have yet.
    const QFileInfo info(m_path);
    const QFileInfo shm(m_path + QStringLiteral("-shm"));
    const QFileInfo wal(m_path + QStringLiteral("-wal"));
    if (m_mode == Mode::ReadOnly && !QFileInfo(info.absolutePath()).isWritable() &&
        !(shm.exists() && shm.isWritable())) {
        if (wal.exists() && wal.size() > 0)
            return Error{QStringLiteral("%1: cannot be read here: its last changes are still in "
                                        "%2, and SQLite would need to write %3 in a folder you "
                                        "may not write; ask its owner to close it, or copy the "
                                        "three files to a folder of your own")
                             .arg(m_path, wal.fileName(), shm.fileName())};
        QUrl url = QUrl::fromLocalFile(info.absoluteFilePath());
        url.setQuery(QStringLiteral("immutable=1"));
        db.setDatabaseName(url.toString(QUrl::FullyEncoded));
        options += QStringLiteral(";QSQLITE_OPEN_URI");
    } else {
        db.setDatabaseName(native::path(m_path));
    }
    db.setConnectOptions(options);
    if (!db.open())
        return sqlError(m_path, db.lastError());
    return configure();
}

namespace {

// Set by the GUI thread, read by any connection's thread while it waits.
std::mutex waitNoticeMutex;
std::function<void(const QString &)> waitNotice;

// SQLite's busy timeout, plus one notice when a wait has lasted 100 ms: a
// writer that has to wait for another program says so instead of hanging
// silently (and a wait of a few milliseconds, common under contention, says nothing).
int waitWhileBusy(void *database, int attempt)
{
    constexpr int StepMs = 20;
    if (attempt == 100 / StepMs) {
        const std::function<void(const QString &)> notice = Database::waitNoticeFunction();
        if (notice)
            notice(static_cast<const Database *>(database)->path());
    }
    if (attempt * StepMs >= Database::BusyTimeoutMs)
        return 0;
    sqlite3_sleep(StepMs);
    return 1;
}

} // namespace

std::function<void(const QString &path)> Database::waitNoticeFunction()
{
    const std::lock_guard lock(waitNoticeMutex);
    return waitNotice;
}

void Database::setWaitNotice(std::function<void(const QString &path)> notice)
{
    const std::lock_guard lock(waitNoticeMutex);
    waitNotice = std::move(notice);
}

Status Database::configure()
{
    QSqlDatabase db = sql();
    if (sqlite3 *h = handle(db)) {
        // Nothing stored in a file from elsewhere (triggers, views, schema tricks) may run
        // with more than plain SQL rights.
        sqlite3_db_config(h, SQLITE_DBCONFIG_DEFENSIVE, 1, nullptr);
        sqlite3_db_config(h, SQLITE_DBCONFIG_TRUSTED_SCHEMA, 0, nullptr);
        sqlite3_busy_handler(h, waitWhileBusy, this);
    }
    if (Status s = exec(QString::fromLatin1(CacheSizePragma)); !s)
        return s;
    return exec(QStringLiteral("PRAGMA foreign_keys = OFF"));
}

QSqlDatabase Database::sql() const
{
    QSqlDatabase db = QSqlDatabase::database(m_connection, false);
    // The driver closes a connection the server has ended; reopening it changes
    // the connection, not the model this object stands for.
    if (m_server && !db.isOpen() && !m_inTransaction && db.isValid())
        const_cast<Database *>(this)->reconnectServer();
    return db;
}

Status Database::exec(const QString &statement)
{
    QSqlQuery q(sql());
    if (!q.exec(statement))
        return sqlError(m_path, q.lastError());
    return {};
}

Result<std::unique_ptr<Database>>
Database::create(const QString &path, const QString &user, Seed seed, Journal journal)
{
    if (isServerLocation(path)) {
        Result<ServerLocation> where = parseServerLocation(path);
        if (!where)
            return Error{where.error()};
        return createOnServer(where.value(), user, seed);
    }
    if (QFileInfo::exists(path))
        return Error{QStringLiteral("%1: already exists; init makes a new model and never "
                                    "overwrites a file")
                         .arg(path)};
    std::unique_ptr<Database> d(new Database(path, Mode::ReadWrite));
    if (Status s = d->connect(); !s) {
        d.reset();
        QFile::remove(path);
        return Error{s.error()};
    }
    auto fail = [&](const QString &message) -> Result<std::unique_ptr<Database>> {
        d.reset();
        QFile::remove(path);
        QFile::remove(path + QStringLiteral("-wal"));
        QFile::remove(path + QStringLiteral("-shm"));
        return Error{message};
    };
    // Larger pages: fewer B-tree levels and splits on 1M-row tables (a bulk load: -20%).
    if (Status s = d->exec(QStringLiteral("PRAGMA page_size = 16384")); !s)
        return fail(s.error());
    if (Status s =
            d->exec(journal == Journal::Wal ? QStringLiteral("PRAGMA journal_mode = WAL")
                                            : QStringLiteral("PRAGMA journal_mode = DELETE"));
        !s)
        return fail(s.error());
    if (Status s = d->begin(); !s)
        return fail(s.error());
    QStringList statements = creationStatements(schema::Dialect::SQLite, seed);
    statements << QStringLiteral("PRAGMA application_id = %1").arg(schema::ApplicationId)
               << QStringLiteral("PRAGMA user_version = %1").arg(schema::Version);
    for (const QString &s : statements) {
        if (Status st = d->exec(s); !st)
            return fail(st.error());
    }
    if (Status s = d->stampSeedRows(user); !s)
        return fail(s.error());
    if (Status s = d->commit(); !s)
        return fail(s.error());
    if (Status s = d->readSchema(); !s)
        return fail(s.error());
    return d;
}

Status Database::stampSeedRows(const QString &user)
{
    QSqlQuery stamp(sql());
    const QString now = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    for (const char *t : {"Terms", "Predicates", "PredicateTerms"}) {
        stamp.prepare(
            QStringLiteral("UPDATE %1 SET RecDate = ?, RecUser = ?").arg(QString::fromLatin1(t)));
        stamp.addBindValue(now);
        stamp.addBindValue(user);
        if (!stamp.exec())
            return sqlError(m_path, stamp.lastError());
    }
    return {};
}

Result<std::unique_ptr<Database>> Database::open(const QString &path, Mode mode)
{
    if (isServerLocation(path)) {
        Result<ServerLocation> where = parseServerLocation(path);
        if (!where)
            return Error{where.error()};
        return openOnServer(where.value(), mode);
    }
    QFileInfo info(path);
    if (!info.exists())
        return Error{QStringLiteral("%1: no such file").arg(path)};
    if (!info.isFile())
        return Error{QStringLiteral("%1: not a file").arg(path)};
    {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            return Error{QStringLiteral("%1: cannot read: %2").arg(path, f.errorString())};
        const QByteArray header = f.read(16);
        if (header.isEmpty())
            return Error{QStringLiteral("%1: empty file, not a Sema model").arg(path)};
        if (header != QByteArray("SQLite format 3\0", 16))
            return Error{QStringLiteral("%1: not an SQLite database (expected a Sema model or "
                                        "an RB-2 robot database)")
                             .arg(path)};
    }
    if (mode == Mode::ReadWrite && !info.isWritable())
        return Error{QStringLiteral("%1: the file is read-only").arg(path)};
    std::unique_ptr<Database> d(new Database(path, mode));
    if (Status s = d->connect(); !s)
        return Error{s.error()};
    if (Status s = d->readSchema(); !s)
        return Error{s.error()};
    if (Status s = d->migrateIfOlder(); !s)
        return Error{s.error()};
    return d;
}

QStringList Database::creationStatements(schema::Dialect dialect, Seed seed)
{
    QStringList out;
    for (const QString &ddl : schema::createStatements(dialect))
        // The robot gets the model, not the record of how it was made.
        if (seed != Seed::ServiceRowsOnly || !ddl.startsWith(QLatin1String("CREATE TABLE History")))
            out << ddl;
    for (const QString &row : schema::seedStatements())
        if (seed == Seed::EmptyModel ||
            (seed == Seed::ServiceRowsOnly && row.contains(QLatin1String("Types VALUES"))))
            out << row;
    return out;
}

Status Database::migrateIfOlder()
{
    if (m_mode != Mode::ReadWrite || !isOlderSema())
        return {};
    Result<QString> r = upgrade();
    // On a server only the schema's owner may add tables to it: an editor keeps
    // working on the model as it is (without a history) until the owner opens it.
    if (!r && !m_server)
        return Error{r.error()};
    return {};
}

Status Database::readSchema()
{
    m_columns.clear();
    QSqlQuery q(sql());
    if (!q.exec(QStringLiteral("SELECT name FROM sqlite_master WHERE type = 'table'")))
        return sqlError(m_path, q.lastError());
    QStringList names;
    while (q.next())
        names << q.value(0).toString();
    m_storedTables = names;
    for (const QString &name : std::as_const(names)) {
        QSqlQuery info(sql());
        // table_info takes an identifier, not a value; the name comes from sqlite_master.
        QString quoted = name;
        quoted.replace(QLatin1Char('"'), QStringLiteral("\"\""));
        if (!info.exec(QStringLiteral("PRAGMA table_info(\"%1\")").arg(quoted)))
            return sqlError(m_path, info.lastError());
        QStringList cols;
        while (info.next())
            cols << info.value(1).toString();
        m_columns.insert(name, cols);
    }
    m_planted.clear();
    QSqlQuery planted(sql());
    if (!planted.exec(QStringLiteral("SELECT name, type FROM sqlite_master WHERE type IN "
                                     "('trigger', 'view') ORDER BY name")))
        return sqlError(m_path, planted.lastError());
    while (planted.next())
        m_planted << QStringLiteral("%1 (%2)").arg(planted.value(0).toString(),
                                                   planted.value(1).toString());
    if (!m_planted.isEmpty() && m_mode == Mode::ReadWrite)
        return Error{QStringLiteral("%1: holds triggers or views that Sema does not make (%2); "
                                    "they would run on every edit, so the file can only be "
                                    "opened read-only")
                         .arg(m_path, m_planted.join(QStringLiteral(", ")))};
    if (!m_columns.contains(QStringLiteral("Terms")))
        return Error{QStringLiteral("%1: an SQLite database, but not a Sema model or RB-2 robot "
                                    "database (it has no Terms table)")
                         .arg(m_path)};
    QSqlQuery p(sql());
    if (!p.exec(QStringLiteral("PRAGMA application_id")) || !p.next())
        return sqlError(m_path, p.lastError());
    const int appId = p.value(0).toInt();
    if (!p.exec(QStringLiteral("PRAGMA user_version")) || !p.next())
        return sqlError(m_path, p.lastError());
    return checkFlavour(appId, p.value(0).toInt());
}

Status Database::checkFlavour(int appId, int version)
{
    if (appId == schema::ApplicationId) {
        if (version > schema::Version)
            return Error{QStringLiteral("%1: made by a newer Sema (schema version %2; this "
                                        "version reads up to %3)")
                             .arg(m_path)
                             .arg(version)
                             .arg(schema::Version)};
        // Version 0: an early Sema file without the audit and extension columns.
        m_flavour = version >= 1 ? Flavour::Sema : Flavour::Paper;
        m_schemaVersion = version;
    } else if (appId == 0) {
        m_flavour = Flavour::Paper;
    } else {
        return Error{QStringLiteral("%1: an SQLite database of another application "
                                    "(application_id %2), not a Sema model")
                         .arg(m_path)
                         .arg(appId)};
    }
    return {};
}

bool Database::hasColumn(const QString &table, const QString &column) const
{
    return m_columns.value(table).contains(column, Qt::CaseInsensitive);
}

QString Database::live(const QString &table, const QString &alias) const
{
    if (!hasColumn(table, QStringLiteral("Deleted")))
        return QStringLiteral("TRUE");
    return (alias.isEmpty() ? QString() : alias + QLatin1Char('.')) + QStringLiteral("Deleted = 0");
}

Status Database::beginSnapshot()
{
    if (m_inTransaction)
        return Error{QStringLiteral("%1: a transaction is already open").arg(m_path)};
    // SQLite's snapshot starts at the first read of a deferred transaction.
    if (Status s = exec(m_server ? QStringLiteral("BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY")
                                 : QStringLiteral("BEGIN"));
        !s)
        return s;
    m_inTransaction = true;
    return {};
}

Status Database::begin()
{
    if (m_inTransaction)
        return Error{QStringLiteral("%1: a transaction is already open").arg(m_path)};
    if (m_server)
        return beginOnServer();
    QSqlQuery q(sql());
    if (!q.exec(QStringLiteral("BEGIN IMMEDIATE"))) {
        const QSqlError e = q.lastError();
        if (e.nativeErrorCode() == QLatin1String("5"))
            return Error{QStringLiteral("%1: the model is in use by another program (it is "
                                        "being written); try again")
                             .arg(m_path)};
        return sqlError(m_path, e);
    }
    m_inTransaction = true;
    return {};
}

Status Database::commit()
{
    if (m_server)
        return commitOnServer();
    QSqlQuery q(sql());
    if (!q.exec(QStringLiteral("COMMIT"))) {
        Error e = sqlError(m_path, q.lastError());
        rollback();
        return e;
    }
    m_inTransaction = false;
    return {};
}

void Database::rollback()
{
    if (!m_inTransaction)
        return;
    // The transaction is gone with a lost connection: nothing to open again for.
    QSqlQuery(QSqlDatabase::database(m_connection, false)).exec(QStringLiteral("ROLLBACK"));
    m_inTransaction = false;
}

qint64 Database::dataVersion()
{
    if (m_server)
        return serverDataVersion();
    QSqlQuery q(sql());
    if (q.exec(QStringLiteral("PRAGMA data_version")) && q.next())
        return q.value(0).toLongLong();
    return -1;
}

Result<bool> Database::exists(const QString &location)
{
    if (!isServerLocation(location))
        return QFileInfo::exists(location);
    Result<ServerLocation> where = parseServerLocation(location);
    if (!where)
        return Error{where.error()};
    return existsOnServer(where.value());
}

Status Database::replace(const QString &staging, const QString &target)
{
    if (isServerLocation(target)) {
        Result<ServerLocation> from = parseServerLocation(staging);
        Result<ServerLocation> to = parseServerLocation(target);
        if (!from || !to)
            return Error{from ? to.error() : from.error()};
        return replaceOnServer(from.value(), to.value());
    }
    // A model file being written (or not closed cleanly) has a -wal holding
    // changes beside it: renaming over it would leave that log to the new file,
    // whose next open would replay it onto the wrong pages, and the program
    // writing it would go on writing to a file nobody sees.
    const QFileInfo wal(target + QStringLiteral("-wal"));
    if (wal.exists() && wal.size() > 0)
        return Error{QStringLiteral("%1: is open in another program, or was not closed cleanly "
                                    "(%2 holds changes); close it, or open and close it once, "
                                    "then try again")
                         .arg(target, wal.fileName())};
    // rename(2) replaces the target atomically; QFile::rename would refuse an existing file.
    if (std::rename(QFile::encodeName(staging).constData(),
                    QFile::encodeName(native::path(target)).constData()) != 0)
        return Error{QStringLiteral("%1: cannot write: %2")
                         .arg(target, QString::fromLocal8Bit(strerror(errno)))};
    // An empty log and the shared-memory index a reader left belong to the old file.
    QFile::remove(target + QStringLiteral("-wal"));
    QFile::remove(target + QStringLiteral("-shm"));
    return {};
}

void Database::discard(const QString &location)
{
    if (isServerLocation(location)) {
        if (Result<ServerLocation> where = parseServerLocation(location))
            discardOnServer(where.value());
        return;
    }
    for (const char *suffix : {"", "-wal", "-shm", "-journal"})
        QFile::remove(location + QString::fromLatin1(suffix));
}

} // namespace sema
