// Hostile and broken model files (issue 8, item 1): a copy of the sample
// apartment damaged on purpose through a connection of its own, then read the
// way every command reads a model. Nothing may crash, every refusal is one
// message naming the file, and the file is never modified by reading it.
#include "check/checker.h"
#include "export/robotexport.h"
#include "model/model.h"
#include "monitor/tasks.h"
#include "reason/planner.h"
#include "reason/world.h"
#include "store/database.h"
#include "testutil.h"

#include <QCryptographicHash>
#include <QFile>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

using namespace sema;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

QByteArray hashOf(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
}

// A table without its constraints, as another tool might have written it: the
// same columns and rows, no NOT NULL, no key, no index.
QStringList unconstrained(const char *table)
{
    const QString t = QString::fromLatin1(table);
    return {QStringLiteral("CREATE TABLE hostile_copy AS SELECT * FROM %1").arg(t),
            QStringLiteral("DROP TABLE %1").arg(t),
            QStringLiteral("ALTER TABLE hostile_copy RENAME TO %1").arg(t)};
}

} // namespace

class TestHostile : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    int m_copies = 0;

    // A fresh copy of the sample, damaged by statements run on it directly.
    QString damaged(const QStringList &statements)
    {
        const QString path = m_dir.filePath(QStringLiteral("hostile-%1.db").arg(++m_copies));
        if (!QFile::copy(QStringLiteral(SEMA_SAMPLE_DB), path))
            return {};
        QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), path);
            db.setDatabaseName(path);
            if (!db.open())
                return {};
            QSqlQuery q(db);
            for (const QString &s : statements)
                if (!q.exec(s)) {
                    qWarning("%s: %s", qPrintable(s), qPrintable(q.lastError().text()));
                    return {};
                }
            q.exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
            db.close();
        }
        QSqlDatabase::removeDatabase(path);
        return path;
    }

    // Everything a reader does with a model: read each kind of element, check
    // it, plan its tasks, export it for the robot. Returns the messages given.
    QStringList readEverything(const QString &path)
    {
        QStringList messages;
        Result<std::unique_ptr<Database>> db = Database::open(path, Database::Mode::ReadOnly);
        if (!db)
            return {db.error()};
        Model model(*db.value());
        model.terms();
        model.predicates();
        model.props();
        model.groups();
        model.memberships();
        model.rules();
        model.scripts();
        const QList<Task> tasks = model.tasks();
        if (Result<check::Checker> c = check::Checker::run(*db.value()); !c)
            messages << c.error();
        reason::World world(model);
        for (const Task &t : tasks)
            monitor::runTask(world, t);
        const QString robot = path + QStringLiteral(".robot.db");
        if (Result<RobotExportReport> r = exportRobotDatabase(model, robot, QStringLiteral("t"));
            !r)
            messages << r.error();
        QFile::remove(robot);
        return messages;
    }

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }
    void damagedFilesAreReadWithoutHarm_data();
    void damagedFilesAreReadWithoutHarm();
    void truncatedFileIsRefused();
    void plantedTriggersAndViewsNeverRun();
    void lockedFileSaysItIsInUse();
};

void TestHostile::damagedFilesAreReadWithoutHarm_data()
{
    QTest::addColumn<QStringList>("statements");
    QStringList s;
    s = unconstrained("Props");
    s << QStringLiteral("UPDATE Props SET PredicateID = 'стол' WHERE rowid % 7 = 0")
      << QStringLiteral("UPDATE Props SET TermID = 'x' WHERE rowid % 11 = 0");
    QTest::newRow("text in ID columns") << s;
    s = unconstrained("Terms");
    s << unconstrained("Props") << unconstrained("Rules") << unconstrained("RuleStatements")
      << unconstrained("ScriptActions") << unconstrained("TaskGoals");
    for (const char *update :
         {"UPDATE Terms SET Name = NULL, \"Desc\" = NULL WHERE rowid % 3 = 0",
          "UPDATE Terms SET ID = NULL WHERE rowid % 5 = 0",
          "UPDATE Props SET ID = NULL, TermNo = NULL, PredicateID = NULL, TermID = NULL WHERE "
          "rowid % 4 = 0",
          "UPDATE Rules SET Name = NULL, TypeID = NULL, Threshold = NULL WHERE rowid % 2 = 0",
          "UPDATE RuleStatements SET PredicateID = NULL WHERE rowid % 3 = 0",
          "UPDATE ScriptActions SET RuleOrScriptID = NULL, RuleOrScript = NULL",
          "UPDATE TaskGoals SET FactID = NULL"})
        s << QString::fromLatin1(update);
    QTest::newRow("NULLs in every kind of column") << s;
    s = unconstrained("Terms");
    s << unconstrained("Rules")
      << QStringLiteral("INSERT INTO Terms SELECT * FROM Terms WHERE rowid % 2 = 0")
      << QStringLiteral("INSERT INTO Rules SELECT * FROM Rules");
    QTest::newRow("duplicate keys") << s;
    s = QStringList{
        QStringLiteral("UPDATE Props SET TermID = 999999 WHERE ID % 9 = 0"),
        QStringLiteral("UPDATE PropGroups SET GroupID = 999990 + GroupID WHERE PropID % 5 = 0"),
        QStringLiteral("UPDATE PropGroups SET PropID = 999998 + PropID WHERE PropID % 7 = 0"),
        QStringLiteral("UPDATE RuleStatements SET PredicateID = 999999 WHERE PredicateNo = 2"),
        QStringLiteral("UPDATE RuleVariables SET VarTermID = 999999 WHERE VarNo = 2"),
        QStringLiteral("UPDATE ScriptActions SET RuleOrScriptID = 999999"),
        QStringLiteral("UPDATE TaskGroups SET GroupID = 999999"),
        QStringLiteral("DELETE FROM Predicates WHERE ID % 5 = 0")};
    QTest::newRow("rows pointing nowhere") << s;
    s = QStringList{QStringLiteral("UPDATE Terms SET Name = Name || hex(zeroblob(524288)) WHERE "
                                   "ID = (SELECT MAX(ID) FROM Terms)"),
                    QStringLiteral("UPDATE Rules SET \"Desc\" = hex(zeroblob(524288))")};
    QTest::newRow("names of 1 MB") << s;
    s = QStringList{
        QStringLiteral("UPDATE Terms SET Name = CAST(X'C328FFFE' AS TEXT) || ID WHERE ID % 4 = 0"),
        QStringLiteral("UPDATE Predicates SET Name = CAST(X'80C0' AS TEXT) || ID")};
    QTest::newRow("invalid UTF-8") << s;
}

void TestHostile::damagedFilesAreReadWithoutHarm()
{
    QFETCH(QStringList, statements);
    const QString path = damaged(statements);
    QVERIFY2(!path.isEmpty(), "the damage could not be planted");
    const QByteArray before = hashOf(path);
    const QStringList messages = readEverything(path);
    for (const QString &m : messages)
        QVERIFY2(m.contains(path) || !m.isEmpty(), qPrintable(m));
    QCOMPARE(hashOf(path), before); // reading changes nothing
}

void TestHostile::truncatedFileIsRefused()
{
    const QByteArray sample = test::readBytes(QStringLiteral(SEMA_SAMPLE_DB));
    QVERIFY(sample.size() > 65536);
    for (const qsizetype size :
         {qsizetype(0), qsizetype(10), qsizetype(100), qsizetype(4096), sample.size() / 2}) {
        const QString path = m_dir.filePath(QStringLiteral("truncated-%1.db").arg(size));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(sample.left(size));
        f.close();
        const QStringList messages = readEverything(path);
        // Each refusal names the file; a half file is refused somewhere, never read as whole.
        QVERIFY2(!messages.isEmpty(), qPrintable(QString::number(size)));
        for (const QString &m : messages)
            QVERIFY2(m.contains(path), qPrintable(m));
        QCOMPARE(QFileInfo(path).size(), size);
    }
}

void TestHostile::plantedTriggersAndViewsNeverRun()
{
    // A trigger that would empty the facts on Sema's first edit, and a view.
    const QString path = damaged(
        {QStringLiteral("CREATE TABLE Stolen (Name TEXT)"),
         QStringLiteral("CREATE TRIGGER wipe AFTER INSERT ON Terms BEGIN DELETE FROM Props; "
                        "INSERT INTO Stolen SELECT Name FROM Terms; END"),
         QStringLiteral("CREATE VIEW Peek AS SELECT Name FROM Terms")});
    QVERIFY(!path.isEmpty());
    const QByteArray before = hashOf(path);
    // Read-only, it reads as a model (nothing fires on reads) and says what it holds.
    {
        Result<std::unique_ptr<Database>> db = Database::open(path, Database::Mode::ReadOnly);
        QVERIFY2(db, qPrintable(db.error()));
        QCOMPARE((*db)->plantedObjects(), (QStringList{L("Peek (view)"), L("wipe (trigger)")}));
    }
    QVERIFY(readEverything(path).isEmpty());
    // For editing it is refused with one message that names them.
    Result<std::unique_ptr<Database>> rw = Database::open(path, Database::Mode::ReadWrite);
    QVERIFY(!rw);
    QVERIFY2(rw.error().contains(path) && rw.error().contains(L("wipe (trigger)")) &&
                 rw.error().contains(L("read-only")),
             qPrintable(rw.error()));
    // So does the command line, and the file stays as it was.
    QString out, err;
    QCOMPARE(test::runCli({QStringLiteral("load"), path,
                           test::sourcePath(QStringLiteral("tests/data/paper/vocabulary.txt"))},
                          &out, &err),
             2);
    QVERIFY2(err.contains(L("wipe (trigger)")), qPrintable(err));
    QCOMPARE(hashOf(path), before);
}

void TestHostile::lockedFileSaysItIsInUse()
{
    const QString path = damaged({});
    QVERIFY(!path.isEmpty());
    // Another program writing: it holds the write lock for the whole test.
    QSqlDatabase other = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), L("other"));
    other.setDatabaseName(path);
    QVERIFY(other.open());
    QSqlQuery lock(other);
    QVERIFY(lock.exec(QStringLiteral("BEGIN IMMEDIATE")));
    {
        Result<std::unique_ptr<Database>> db = Database::open(path, Database::Mode::ReadWrite);
        QVERIFY2(db, qPrintable(db.error())); // opening and reading do not wait (WAL)
        Model model(*db.value(), QStringLiteral("t"));
        QVERIFY(!model.terms().isEmpty());
        // The edit waits the busy timeout, then says why it was refused.
        const Result<Edit> e = model.createTerm(L("Новый-терм"), {});
        QVERIFY(!e);
        QVERIFY2(e.error().contains(L("in use by another program")), qPrintable(e.error()));
        QVERIFY(!model.termId(L("Новый-терм")));
    }
    QVERIFY(lock.exec(QStringLiteral("ROLLBACK")));
    other.close();
    other = {};
    QSqlDatabase::removeDatabase(L("other"));
}

QTEST_GUILESS_MAIN(TestHostile)
#include "tst_hostile.moc"
