#include "database.h"

#include "schema.h"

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

namespace {

std::atomic<int> connectionCounter{0};

QString nativePath(const QString &path)
{
    return QFileInfo(path).absoluteFilePath();
}

sqlite3 *nativeHandle(const QSqlDatabase &db)
{
    const QVariant v = db.driver()->handle();
    if (v.isValid() && qstrcmp(v.typeName(), "sqlite3*") == 0)
        return *static_cast<sqlite3 *const *>(v.data());
    return nullptr;
}

// A bulk load or a full read of a large model touches 1M-row B-trees; SQLite's
// 2 MB default cache makes that disk-bound. Memory is only taken when used.
const char *const CacheSizePragma = "PRAGMA cache_size = -262144";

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
        QSqlDatabase db = sql();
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
        db.setDatabaseName(nativePath(m_path));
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
    if (sqlite3 *h = nativeHandle(db)) {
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
    QStringList statements = schema::createStatements();
    for (const QString &row : schema::seedStatements())
        if (seed == Seed::EmptyModel ||
            (seed == Seed::ServiceRowsOnly && row.contains(QLatin1String("Types VALUES"))))
            statements << row;
    statements << QStringLiteral("PRAGMA application_id = %1").arg(schema::ApplicationId)
               << QStringLiteral("PRAGMA user_version = %1").arg(schema::Version);
    for (const QString &s : statements) {
        if (Status st = d->exec(s); !st)
            return fail(st.error());
    }
    QSqlQuery stamp(d->sql());
    const QString now = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    for (const char *t : {"Terms", "Predicates", "PredicateTerms"}) {
        stamp.prepare(
            QStringLiteral("UPDATE %1 SET RecDate = ?, RecUser = ?").arg(QString::fromLatin1(t)));
        stamp.addBindValue(now);
        stamp.addBindValue(user);
        if (!stamp.exec())
            return fail(sqlError(path, stamp.lastError()).message);
    }
    if (Status s = d->commit(); !s)
        return fail(s.error());
    if (Status s = d->readSchema(); !s)
        return fail(s.error());
    return d;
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
    return d;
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
        m_flavour = version == schema::Version ? Flavour::Sema : Flavour::Paper;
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
    QSqlQuery(sql()).exec(QStringLiteral("ROLLBACK"));
    m_inTransaction = false;
}

Status Database::backupTo(const QString &target) const
{
    if (QFileInfo::exists(target))
        return Error{QStringLiteral("%1: already exists").arg(target)};
    if (m_server)
        return Error{QStringLiteral("%1: a model on a server is copied to a file with "
                                    "sema-cli pull, not backed up")
                         .arg(m_path)};
    sqlite3 *src = nativeHandle(sql());
    if (!src)
        return Error{QStringLiteral("%1: no SQLite handle for a backup").arg(m_path)};
    sqlite3 *dst = nullptr;
    const QByteArray targetPath = QFile::encodeName(nativePath(target));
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

qint64 Database::dataVersion() const
{
    if (m_server)
        return serverDataVersion();
    QSqlQuery q(sql());
    if (q.exec(QStringLiteral("PRAGMA data_version")) && q.next())
        return q.value(0).toLongLong();
    return -1;
}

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
    sqlite3 *h = nativeHandle(db.sql());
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
    sqlite3 *h = nativeHandle(sql());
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

Result<QString> Database::upgrade()
{
    if (m_mode == Mode::ReadOnly)
        return Error{QStringLiteral("%1: opened read-only; cannot upgrade").arg(m_path)};
    if (m_flavour == Flavour::Sema)
        return QString();
    if (m_server)
        return Error{QStringLiteral("%1: made by an older Sema; pull it to a file, open that "
                                    "file to upgrade it, and push it back")
                         .arg(m_path)};
    const QString stamp =
        QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMddThhmmss"));
    const QString backup = m_path + QStringLiteral(".before-sema-") + stamp;
    if (Status s = backupTo(backup); !s)
        return Error{s.error()};
    if (Status s = begin(); !s)
        return Error{s.error()};
    auto fail = [&](const QString &message) -> Result<QString> {
        rollback();
        return Error{QStringLiteral("%1 (the file is unchanged; backup: %2)").arg(message, backup)};
    };
    const QStringList ddl = schema::createStatements();
    for (const schema::Table &t : schema::tables()) {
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
                    QFile::encodeName(nativePath(target)).constData()) != 0)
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
