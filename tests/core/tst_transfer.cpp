// A model between a file and a team server (issue 9): sema-cli push and pull,
// all or nothing, never over a model without --force, never over anything that
// is not a Sema model; the robot export from the server equals the export of
// the same model pulled to a file. Runs against the test cluster only
// (tst_transfer@postgresql).
#include "export/robotexport.h"
#include "model/history.h"
#include "model/model.h"
#include "store/database.h"
#include "store/transfer.h"
#include "testutil.h"
#include "util/text.h"

#include <QFile>
#include <QRegularExpression>
#include <QSqlQuery>
#include <QTest>

using namespace sema;

namespace {

// A robot file's rows without the moment of the export (RecDate).
QString robotRows(const QString &path)
{
    QString rows = test::snapshotFile(path);
    rows.replace(QRegularExpression(QStringLiteral("\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\dZ")),
                 QStringLiteral("DATE"));
    return rows;
}

} // namespace

class TestTransfer : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString sampleRows() const { return test::snapshotFile(QStringLiteral(SEMA_SAMPLE_DB)); }

private Q_SLOTS:
    void initTestCase()
    {
        if (!test::onServer())
            QSKIP("needs SEMA_TEST_SERVER (ctest runs it as tst_transfer@postgresql)");
    }
    void pushThenPullGivesTheSameModel();
    void robotExportFromTheServerEqualsTheFilesOne();
    void nothingIsReplacedWithoutForce();
    void aForcedPushIsSeenByOpenClients();
    void onlyASemaModelIsReplaced();
    void pullRefusesAFileInUse();
    void cliContract();
};

void TestTransfer::pushThenPullGivesTheSameModel()
{
    const QString server = test::sampleCopy(m_dir); // a push
    auto db = Database::open(server, Database::Mode::ReadOnly);
    QVERIFY2(db, qPrintable(db.error()));
    QCOMPARE(test::snapshot(**db), sampleRows());
    const QString file = m_dir.filePath(L("вернулась.db"));
    Result<CopyReport> pulled = copyModel(**db, file, L("tester"), false);
    QVERIFY2(pulled, qPrintable(pulled.error()));
    QCOMPARE(pulled->tables, 22); // the model's 20 and its history's 2
    QCOMPARE(test::snapshotFile(file), sampleRows());
    // The history travels with the model, entry for entry.
    auto back = Database::open(file, Database::Mode::ReadOnly);
    QVERIFY(back);
    const auto listed = [](const Database &d) {
        QStringList out;
        const QList<history::Entry> entries = history::entries(d).value();
        for (const history::Entry &e : entries)
            out << QStringLiteral("%1 %2 %3 %4 %5")
                       .arg(e.id)
                       .arg(e.user, e.date, e.description)
                       .arg(e.rows);
        return out;
    };
    QVERIFY(!listed(**db).isEmpty());
    QCOMPARE(listed(**back), listed(**db));
    // Read once, as sema-cli check would: that does not keep a later pull out.
    QVERIFY(copyModel(**db, file, L("tester"), true));
}

void TestTransfer::robotExportFromTheServerEqualsTheFilesOne()
{
    const QString server = test::sampleCopy(m_dir);
    auto db = Database::open(server, Database::Mode::ReadOnly);
    QVERIFY(db);
    const QString pulled = m_dir.filePath(L("pulled.db"));
    QVERIFY(copyModel(**db, pulled, L("tester"), false));
    auto file = Database::open(pulled, Database::Mode::ReadOnly);
    QVERIFY(file);
    const QString fromServer = m_dir.filePath(L("robot-server.db"));
    const QString fromFile = m_dir.filePath(L("robot-file.db"));
    Model serverModel(**db), fileModel(**file);
    QVERIFY(exportRobotDatabase(serverModel, fromServer, L("tester")));
    QVERIFY(exportRobotDatabase(fileModel, fromFile, L("tester")));
    const QString rows = robotRows(fromServer);
    QVERIFY(rows.contains(L("Холодильник")));
    QCOMPARE(rows, robotRows(fromFile));
}

void TestTransfer::nothingIsReplacedWithoutForce()
{
    const QString server = test::sampleCopy(m_dir);
    Database::discard(m_dir.filePath(L("empty.db")));
    test::Fixture empty; // a file or server model with only Терм and ЭТО
    Result<CopyReport> refused = copyModel(*empty.db, server, L("tester"), false);
    QVERIFY(!refused);
    QVERIFY2(refused.error().contains(L("already exists; add --force")),
             qPrintable(refused.error()));
    auto db = Database::open(server, Database::Mode::ReadOnly);
    QCOMPARE(test::snapshot(**db), sampleRows());
    QVERIFY(copyModel(*empty.db, server, L("tester"), true));
    auto again = Database::open(server, Database::Mode::ReadOnly);
    QCOMPARE(test::snapshot(**again), test::snapshot(*empty.db));
}

void TestTransfer::aForcedPushIsSeenByOpenClients()
{
    const QString server = test::sampleCopy(m_dir);
    auto open = Database::open(server, Database::Mode::ReadWrite);
    QVERIFY(open);
    const qint64 seen = (*open)->dataVersion();
    test::Fixture empty;
    QVERIFY(copyModel(*empty.db, server, L("tester"), true));
    QVERIFY((*open)->dataVersion() != seen);
    // The open client reads the model now there.
    Model model(**open);
    QCOMPARE(model.stats().terms, qint64(1));
}

void TestTransfer::onlyASemaModelIsReplaced()
{
    const QString server = test::sampleCopy(m_dir);
    auto db = Database::open(server, Database::Mode::ReadWrite);
    QVERIFY(db);
    // Someone else's schema by the same server, and a view on the model's table.
    QVERIFY((*db)->exec(L("CREATE SCHEMA \"чужая\"")));
    QVERIFY((*db)->exec(L("CREATE TABLE \"чужая\".customers (id int)")));
    Result<ServerLocation> where = parseServerLocation(server);
    ServerLocation other = where.value();
    other.model = L("чужая");
    test::Fixture empty;
    Result<CopyReport> r = copyModel(*empty.db, other.display(), L("tester"), true);
    QVERIFY(!r);
    QVERIFY2(r.error().contains(L("is not a Sema model; it was not replaced")),
             qPrintable(r.error()));
    QSqlQuery q((*db)->sql());
    QVERIFY(q.exec(L("SELECT count(*) FROM \"чужая\".customers")));

    QVERIFY((*db)->exec(L("CREATE VIEW \"чужая\".names AS SELECT Name FROM Terms")));
    r = copyModel(*empty.db, server, L("tester"), true);
    QVERIFY(!r);
    QVERIFY2(r.error().contains(L("depend on the model's tables")), qPrintable(r.error()));
    QCOMPARE(test::snapshot(**db), sampleRows());
    QVERIFY((*db)->exec(L("DROP SCHEMA \"чужая\" CASCADE")));
}

void TestTransfer::pullRefusesAFileInUse()
{
    const QString server = test::sampleCopy(m_dir);
    auto db = Database::open(server, Database::Mode::ReadOnly);
    const QString file = m_dir.filePath(L("открыта.db"));
    QVERIFY(copyModel(**db, file, L("tester"), false));
    auto inUse = Database::open(file, Database::Mode::ReadWrite); // an editor has it open
    QVERIFY(inUse);
    Model(**inUse).createTerm(L("Новый-терм"));
    Result<CopyReport> r = copyModel(**db, file, L("tester"), true);
    QVERIFY(!r);
    QVERIFY2(r.error().contains(L("is open in another program")), qPrintable(r.error()));
    QVERIFY(Model(**inUse).termId(L("Новый-терм")));
    inUse.value().reset();
    QVERIFY(copyModel(**db, file, L("tester"), true));
    QCOMPARE(test::snapshotFile(file), sampleRows());
}

void TestTransfer::cliContract()
{
    const QString server = test::newLocation(m_dir, {});
    QString out, err;
    QCOMPARE(test::runCli({L("push"), QStringLiteral(SEMA_SAMPLE_DB), server}, &out, &err), 0);
    QVERIFY2(out.contains(L("pushed")) && out.contains(L("rows of 22 tables")), qPrintable(out));
    QCOMPARE(test::runCli({L("push"), QStringLiteral(SEMA_SAMPLE_DB), server}, &out, &err), 2);
    QVERIFY2(err.contains(L("already exists; add --force")), qPrintable(err));
    QCOMPARE(test::runCli({L("push"), QStringLiteral(SEMA_SAMPLE_DB), server, L("--force")}), 0);
    const QString file = m_dir.filePath(L("cli.db"));
    QCOMPARE(test::runCli({L("pull"), server, file}, &out, &err), 0);
    QCOMPARE(test::snapshotFile(file), sampleRows());
    // The wrong way round, and a file for a server.
    QCOMPARE(test::runCli({L("push"), server, file}, &out, &err), 2);
    QVERIFY2(err.contains(L("push copies a model file to a server")), qPrintable(err));
    QCOMPARE(test::runCli({L("pull"), file, m_dir.filePath(L("x.db"))}, &out, &err), 2);
    QVERIFY2(err.contains(L("pull copies a model from a server")), qPrintable(err));
    // Every read command takes the connection where it takes a file.
    QCOMPARE(test::runCli({L("check"), server}, &out, &err), 0);
    QVERIFY2(out.contains(L("0 error(s), 1 warning(s)")), qPrintable(out));
    QString fileDump;
    QCOMPARE(test::runCli({L("dump"), server}, &out, &err), 0);
    QCOMPARE(test::runCli({L("dump"), file}, &fileDump, &err), 0);
    QCOMPARE(out, fileDump);
}

QTEST_GUILESS_MAIN(TestTransfer)
#include "tst_transfer.moc"
