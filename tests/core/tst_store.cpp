#include "model/model.h"
#include "store/database.h"
#include "store/schema.h"
#include "testutil.h"
#include "util/text.h"

#include <QFile>
#include <QSignalSpy>
#include <QSqlDriver>
#include <QSqlQuery>
#include <QTest>

using namespace sema;

class TestStore : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void createHasThePaperSchema();
    void createRefusesAnExistingFile();
    void openNeverCreatesAFile();
    void openRejectsWhatIsNotAModel_data();
    void openRejectsWhatIsNotAModel();
    void newerSchemaIsRefused();
    void liveNamesAreUnique();
    void reopenKeepsEveryEdit();
    void paperSchemaIsReadAsItIs();
    void paperSchemaUpgradeKeepsABackup();
    void readOnlyOpenRefusesEdits();
    void serverConnectionsReadBackAsWritten_data();
    void serverConnectionsReadBackAsWritten();
    void serverConnectionNeverShowsAPassword();
    void lostServerConnectionIsOpenedAgain();
};

static int pragma(const Database &db, const char *name)
{
    QSqlQuery q(db.sql());
    q.exec(QStringLiteral("PRAGMA %1").arg(QString::fromLatin1(name)));
    return q.next() ? q.value(0).toInt() : -1;
}

void TestStore::createHasThePaperSchema()
{
    test::Fixture f;
    // Every table and column of DESIGN §2 exists, in the file as created.
    for (const schema::Table &t : schema::tables()) {
        QVERIFY2(f.db->hasTable(t.name), qPrintable(t.name));
        for (const QString &c : t.columns)
            QVERIFY2(f.db->hasColumn(t.name, c), qPrintable(t.name + QLatin1Char('.') + c));
    }
    QSqlQuery q(f.db->sql());
    if (f.db->isServer()) {
        // On a server the marks a file keeps in PRAGMAs are rows of sema_meta.
        QVERIFY(q.exec(QStringLiteral("SELECT value FROM sema_meta WHERE key IN "
                                      "('application_id', 'user_version') ORDER BY key")));
        QVERIFY(q.next());
        QCOMPARE(q.value(0).toInt(), schema::ApplicationId);
        QVERIFY(q.next());
        QCOMPARE(q.value(0).toInt(), schema::Version);
    } else {
        QCOMPARE(pragma(*f.db, "application_id"), schema::ApplicationId);
        QCOMPARE(pragma(*f.db, "user_version"), schema::Version);
        q.exec(QStringLiteral("PRAGMA journal_mode"));
        QVERIFY(q.next());
        QCOMPARE(q.value(0).toString(), QStringLiteral("wal"));
    }
    // Service rows with the fixed IDs.
    QCOMPARE(f.model->predicateTypeName(1), QStringLiteral("Свойство"));
    QCOMPARE(f.model->predicateTypeName(2), QStringLiteral("Классификация"));
    QCOMPARE(f.model->predicateTypeName(5), QStringLiteral("Принадлежность"));
    q.exec(QStringLiteral("SELECT Name FROM RuleTypes ORDER BY ID"));
    QStringList ruleTypes;
    while (q.next())
        ruleTypes << q.value(0).toString();
    QCOMPARE(ruleTypes, (QStringList{QStringLiteral("Логика"), QStringLiteral("Действие"),
                                     QStringLiteral("Событие")}));
    q.exec(QStringLiteral("SELECT Name FROM RuleStatementTypes ORDER BY ID"));
    QStringList sections;
    while (q.next())
        sections << q.value(0).toString();
    QCOMPARE(sections, (QStringList{QStringLiteral("Предусловие"), QStringLiteral("Эффект+"),
                                    QStringLiteral("Эффект-")}));
    // The root term and ЭТО(Терм, Терм).
    QCOMPARE(f.model->term(RootTermId)->name, QStringLiteral("Терм"));
    const Predicate eto = *f.model->predicate(ClassificationPredicateId);
    QCOMPARE(eto.name, QStringLiteral("ЭТО"));
    QCOMPARE(eto.typeId, int(PredicateType::Classification));
    QCOMPARE(eto.slots, (QList<Id>{RootTermId, RootTermId}));
    q.exec(QStringLiteral("SELECT RecUser FROM Terms WHERE ID = 1"));
    QVERIFY(q.next());
    QCOMPARE(q.value(0).toString(), QStringLiteral("tester"));
}

void TestStore::createRefusesAnExistingFile()
{
    test::Fixture f;
    auto again = Database::create(f.path, QStringLiteral("tester"));
    QVERIFY(!again);
    QVERIFY(again.error().contains(QStringLiteral("already exists")));
}

void TestStore::openNeverCreatesAFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("missing.db"));
    for (auto mode : {Database::Mode::ReadOnly, Database::Mode::ReadWrite}) {
        auto db = Database::open(path, mode);
        QVERIFY(!db);
        QVERIFY(db.error().contains(QStringLiteral("no such file")));
        QVERIFY(!QFile::exists(path));
    }
}

void TestStore::openRejectsWhatIsNotAModel_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("message");
    QTest::newRow("empty") << QByteArray() << QStringLiteral("empty file");
    QTest::newRow("text") << QByteArray("Термы: Стол\n")
                          << QStringLiteral("not an SQLite database");
    QTest::newRow("random") << QByteArray(4096, '\x7f') << QStringLiteral("not an SQLite database");
}

void TestStore::openRejectsWhatIsNotAModel()
{
    QFETCH(QByteArray, content);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.db"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(content);
    f.close();
    auto db = Database::open(path, Database::Mode::ReadOnly);
    QVERIFY(!db);
    QVERIFY2(db.error().contains(message), qPrintable(db.error()));
    QCOMPARE(test::readBytes(path), content);
}

void TestStore::newerSchemaIsRefused()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("new.db"));
    {
        auto db = Database::create(path, QStringLiteral("t"));
        QVERIFY(db);
        QVERIFY(db.value()->exec(QStringLiteral("PRAGMA user_version = 99")));
    }
    auto db = Database::open(path, Database::Mode::ReadOnly);
    QVERIFY(!db);
    QVERIFY2(db.error().contains(QStringLiteral("newer Sema")), qPrintable(db.error()));
}

void TestStore::liveNamesAreUnique()
{
    test::Fixture f;
    QVERIFY(f.model->createTerm(QStringLiteral("Стол")));
    auto dup = f.model->createTerm(QStringLiteral("Стол"));
    QVERIFY(!dup);
    QVERIFY(dup.error().contains(QStringLiteral("already exists")));
    // A deleted term frees its name; the index is partial on live rows.
    const Id id = *f.model->termId(QStringLiteral("Стол"));
    QVERIFY(f.model->deleteTerm(id));
    QVERIFY(f.model->createTerm(QStringLiteral("Стол")));
    QSqlQuery q(f.db->sql());
    QVERIFY(!q.exec(QStringLiteral("UPDATE Terms SET Deleted = 0 WHERE ID = %1").arg(id)));
}

void TestStore::reopenKeepsEveryEdit()
{
    test::Fixture f;
    QVERIFY(f.model->createTerm(QStringLiteral("Комната"), QStringLiteral("Жилая комната")));
    const QString before = test::snapshot(*f.db);
    f.model.reset();
    f.db.reset();
    auto db = Database::open(f.path, Database::Mode::ReadWrite);
    QVERIFY2(db, qPrintable(db.error()));
    QCOMPARE(db.value()->flavour(), Database::Flavour::Sema);
    QCOMPARE(test::snapshot(*db.value()), before);
    Model m(*db.value());
    QCOMPARE(m.term(*m.termId(QStringLiteral("Комната")))->desc, QStringLiteral("Жилая комната"));
}

void TestStore::paperSchemaIsReadAsItIs()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("robot.db"));
    test::writePaperSchemaDatabase(path);
    const QByteArray before = test::readBytes(path);
    {
        auto db = Database::open(path, Database::Mode::ReadOnly);
        QVERIFY2(db, qPrintable(db.error()));
        QCOMPARE(db.value()->flavour(), Database::Flavour::Paper);
        Model m(*db.value());
        QCOMPARE(m.terms().size(), 6); // the deleted one is not read
        QCOMPARE(m.termId(QStringLiteral("Старый-стул")), std::nullopt);
        // Groups are named by ID: there is no Groups table.
        const QList<Group> groups = m.groups();
        QCOMPARE(groups.size(), 2);
        QCOMPARE(m.groupLabel(7), QStringLiteral("7"));
        QCOMPARE(m.groupId(QStringLiteral("8")), std::optional<Id>(8));
        QCOMPARE(*m.validity(8, 35), 60);
        const Id wardrobe = *m.termId(QStringLiteral("Шкаф-Платяной"));
        QVERIFY(m.fits(wardrobe, *m.termId(QStringLiteral("Мебель"))));
        QCOMPARE(m.superclasses(wardrobe), QList<Id>{*m.termId(QStringLiteral("Шкаф"))});
        const Rule r = *m.rule(40);
        QCOMPARE(r.params.size(), 2);
        QCOMPARE(r.section(Section::Precondition).size(), 1);
        QCOMPARE(r.threshold, std::nullopt);
        QCOMPARE(r.effectiveThreshold(), DefaultThreshold);
        // Edits are refused until it is made a Sema model.
        auto edit = m.createTerm(QStringLiteral("Стул"));
        QVERIFY(!edit);
    }
    QCOMPARE(test::readBytes(path), before);
}

void TestStore::paperSchemaUpgradeKeepsABackup()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("robot.db"));
    test::writePaperSchemaDatabase(path);
    const QString original = test::snapshotFile(path);
    auto db = Database::open(path, Database::Mode::ReadWrite);
    QVERIFY(db);
    Result<QString> backup = db.value()->upgrade();
    QVERIFY2(backup, qPrintable(backup.error()));
    // The backup (SQLite's backup API) holds every row of the original.
    QCOMPARE(test::snapshotFile(backup.value()), original);
    QCOMPARE(db.value()->flavour(), Database::Flavour::Sema);
    Model m(*db.value(), QStringLiteral("tester"));
    QCOMPARE(m.groupLabel(7), QStringLiteral("7"));
    QVERIFY(m.createTerm(QStringLiteral("Стул")));
    QVERIFY(
        m.addSuperclass(*m.termId(QStringLiteral("Стул")), *m.termId(QStringLiteral("Мебель"))));
    QVERIFY(m.fits(*m.termId(QStringLiteral("Стул")), 10));
    QCOMPARE(pragma(*db.value(), "application_id"), schema::ApplicationId);
}

void TestStore::readOnlyOpenRefusesEdits()
{
    test::Fixture f;
    QVERIFY(f.model->createTerm(QStringLiteral("Стол")));
    f.model.reset();
    f.db.reset();
    auto db = Database::open(f.path, Database::Mode::ReadOnly);
    QVERIFY(db);
    Model m(*db.value());
    auto e = m.createTerm(QStringLiteral("Стул"));
    QVERIFY(!e);
    QVERIFY2(e.error().contains(QStringLiteral("read-only")), qPrintable(e.error()));
}

void TestStore::serverConnectionsReadBackAsWritten_data()
{
    QTest::addColumn<QString>("connection");
    QTest::addColumn<QString>("model");
    QTest::addColumn<QString>("host");
    QTest::addColumn<QString>("user");
    QTest::newRow("default host and user") << L("postgresql:///sema?host=/run/postgresql&model=x")
                                           << L("x") << L("/run/postgresql") << QString();
    QTest::newRow("ipv6, port, encoded user and space")
        << L("postgresql://us%40er@[::1]:5433/db?model=my%20model&sslmode=require") << L("my model")
        << L("::1") << L("us@er");
    QTest::newRow("cyrillic and a literal percent")
        << L("postgres://иван@db.example.org/команда?model=квартира%2541") << L("квартира%41")
        << L("db.example.org") << L("иван");
    QTest::newRow("socket dir with a space")
        << L("postgresql://sema@/sema?host=/tmp/my%20sockets&port=54329&model=a%26b") << L("a&b")
        << L("/tmp/my sockets") << L("sema");
}

// A connection's display() is the model's path from then on (titles, recent
// files, every later open): it must read back as the same connection.
void TestStore::serverConnectionsReadBackAsWritten()
{
    QFETCH(QString, connection);
    QFETCH(QString, model);
    QFETCH(QString, host);
    QFETCH(QString, user);
    Result<ServerLocation> where = parseServerLocation(connection);
    QVERIFY2(where, qPrintable(where.error()));
    QCOMPARE(where->model, model);
    QCOMPARE(where->host, host);
    QCOMPARE(where->user, user);
    const QString shown = where->display();
    QVERIFY2(isServerLocation(shown), qPrintable(shown));
    Result<ServerLocation> again = parseServerLocation(shown);
    QVERIFY2(again, qPrintable(shown + L(": ") + again.error()));
    QCOMPARE(again->model, where->model);
    QCOMPARE(again->host, where->host);
    QCOMPARE(again->port, where->port);
    QCOMPARE(again->user, where->user);
    QCOMPARE(again->database, where->database);
    QCOMPARE(again->options, where->options);
    QCOMPARE(again->display(), shown);
}

void TestStore::serverConnectionNeverShowsAPassword()
{
    for (const QString &c : {L("postgresql://ivan:s3cr3t@host/db?model=m"),
                             L("postgresql://ivan:s3cr3t@host:99999/db?model=m"),
                             L("postgresql://ivan@host/db?model=m&password=s3cr3t"),
                             L("postgresql://ivan:s3cr3t@host/db?model=m&bogus=1")}) {
        Result<ServerLocation> where = parseServerLocation(c);
        QVERIFY(!where);
        QVERIFY2(!where.error().contains(L("s3cr3t")), qPrintable(where.error()));
        QVERIFY(!locationName(c).contains(L("s3cr3t")));
        Result<std::unique_ptr<Database>> db = Database::open(c, Database::Mode::ReadOnly);
        QVERIFY(!db);
        QVERIFY2(!db.error().contains(L("s3cr3t")), qPrintable(db.error()));
    }
    QVERIFY(parseServerLocation(L("postgresql://h/db?model=m"))
                ->display()
                .startsWith(L("postgresql://h/db?model=m")));
}

// A server restart (here: the server ending this client's session) costs at
// most the statement under way: the next look or edit connects again, with
// the model's search path and the subscription to its notifications.
void TestStore::lostServerConnectionIsOpenedAgain()
{
    if (!test::onServer())
        QSKIP("a server connection (tst_store@postgresql)");
    test::Fixture f;
    QVERIFY(f.db->listenForCommits());
    auto other = Database::open(f.path, Database::Mode::ReadWrite);
    QVERIFY2(other, qPrintable(other.error()));
    const auto dropSession = [&] {
        QSqlQuery pid(f.db->sql());
        QVERIFY(pid.exec(QStringLiteral("SELECT pg_backend_pid()")) && pid.next());
        QSqlQuery end((*other)->sql());
        const qint64 backend = pid.value(0).toLongLong();
        QVERIFY(end.exec(QStringLiteral("SELECT pg_terminate_backend(%1)").arg(backend)));
        QTRY_VERIFY(end.exec(QStringLiteral("SELECT count(*) FROM pg_stat_activity WHERE pid = %1")
                                 .arg(backend)) &&
                    end.next() && end.value(0).toInt() == 0);
    };
    dropSession();
    Result<Edit> created = f.model->createTerm(QStringLiteral("Стул"));
    QVERIFY2(created, qPrintable(created.error()));
    QVERIFY(f.model->termId(QStringLiteral("Стул")));

    dropSession();
    const qint64 seen = f.db->dataVersion();
    QVERIFY(seen >= 0);
    QSignalSpy notified(f.db->sql().driver(), &QSqlDriver::notification);
    Model maria(**other, QStringLiteral("Мария"));
    QVERIFY(maria.createTerm(QStringLiteral("Стол")));
    QTRY_VERIFY(!notified.isEmpty());
    QVERIFY(f.db->dataVersion() != seen);
    QVERIFY(f.model->termId(QStringLiteral("Стол")));

    // A plain read, the first statement after the drop, finds what is there.
    dropSession();
    QVERIFY(f.model->termId(QStringLiteral("Стул")));
    QCOMPARE(f.model->term(created->id)->name, QStringLiteral("Стул"));
}

QTEST_GUILESS_MAIN(TestStore)
#include "tst_store.moc"
