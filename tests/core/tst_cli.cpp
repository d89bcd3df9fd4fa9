// sema-cli's contract (DESIGN §5): exit codes, one clear line on stderr, files never harmed.
#include "testutil.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlQuery>
#include <QTest>

#include <sqlite3.h>

using namespace sema;

class TestCli : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString path(const char *name) const { return m_dir.filePath(QString::fromUtf8(name)); }
    static void write(const QString &path, const QByteArray &bytes)
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(bytes);
    }
    static void oneLine(const QString &err, const QString &contains)
    {
        QCOMPARE(err.count(QLatin1Char('\n')), 1);
        QVERIFY2(err.startsWith(QStringLiteral("sema-cli: ")), qPrintable(err));
        QVERIFY2(err.contains(contains), qPrintable(err));
    }

private Q_SLOTS:
    void initLoadDumpStatsExport();
    void badUsage_data();
    void badUsage();
    void badModels_data();
    void badModels();
    void malformedTextGivesLineAndColumn();
    void readingCommandsNeverChangeTheFile();
    void paperSchemaFileIsReadAndUpgradedOnLoad();
    void robotExportIsCleanAndAtomic();
    void robotExportRefusesItsOwnInput();
    void everyPaperExampleLoadsDumpsAndExports();
    void checkReportsAndGatesTheExport();
};

void TestCli::initLoadDumpStatsExport()
{
    const QString db = path("apartment.db");
    QString out, err;
    QCOMPARE(test::runCli({QStringLiteral("init"), db}, &out, &err), 0);
    QCOMPARE(test::runCli({QStringLiteral("init"), db}, &out, &err), 2); // never overwrites
    oneLine(err, QStringLiteral("already exists"));
    const QString sample = test::sourcePath(QStringLiteral("samples/apartment.txt"));
    QCOMPARE(test::runCli({QStringLiteral("load"), db, sample}, &out, &err), 0);
    QVERIFY2(out.contains(QStringLiteral("added")), qPrintable(out));
    QCOMPARE(test::runCli({QStringLiteral("dump"), db}, &out, &err), 0);
    QVERIFY(out.contains(QStringLiteral("Группа: Стационарная-модель")));
    // The dump of a fresh model loaded from the dump is the same text.
    const QString dumpFile = path("dump.txt"), copy = path("copy.db");
    write(dumpFile, out.toUtf8());
    QCOMPARE(test::runCli({QStringLiteral("init"), copy}), 0);
    QCOMPARE(test::runCli({QStringLiteral("load"), copy, dumpFile}, nullptr, &err), 0);
    QString again;
    QCOMPARE(test::runCli({QStringLiteral("dump"), copy}, &again), 0);
    QCOMPARE(again, out);
    QCOMPARE(test::runCli({QStringLiteral("stats"), db}, &out), 0);
    QVERIFY(out.contains(QStringLiteral("terms:")));
    QCOMPARE(
        test::runCli({QStringLiteral("export"), db, QStringLiteral("--text"), path("export.txt")}),
        0);
    QCOMPARE(test::readText(path("export.txt")), again);
    QCOMPARE(
        test::runCli({QStringLiteral("dump"), db, QStringLiteral("--lang"), QStringLiteral("en")},
                     &out),
        0);
    QVERIFY(out.contains(QStringLiteral("Group: Стационарная-модель")));
}

void TestCli::badUsage_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("unknown command") << QStringList{QStringLiteral("frobnicate")}
                                     << QStringLiteral("unknown command 'frobnicate'");
    QTest::newRow("missing argument") << QStringList{QStringLiteral("load"), QStringLiteral("x.db")}
                                      << QStringLiteral("load takes two arguments");
    QTest::newRow("unknown option")
        << QStringList{QStringLiteral("dump"), QStringLiteral("--bogus")}
        << QStringLiteral("bogus");
    QTest::newRow("export target") << QStringList{QStringLiteral("export"), QStringLiteral("x.db")}
                                   << QStringLiteral("exactly one of --robot");
    QTest::newRow("check arguments")
        << QStringList{QStringLiteral("check")} << QStringLiteral("check takes one argument");
    QTest::newRow("language") << QStringList{QStringLiteral("dump"), QStringLiteral("x.db"),
                                             QStringLiteral("--lang"), QStringLiteral("fr")}
                              << QStringLiteral("--lang takes ru or en");
}

void TestCli::badUsage()
{
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    QString err;
    QCOMPARE(test::runCli(args, nullptr, &err), 2);
    oneLine(err, message);
}

void TestCli::badModels_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("message");
    QTest::newRow("missing") << QByteArray("-") << QStringLiteral("no such file");
    QTest::newRow("not sqlite") << QByteArray("hello, robot\n")
                                << QStringLiteral("not an SQLite database");
    QTest::newRow("empty") << QByteArray() << QStringLiteral("empty file");
}

void TestCli::badModels()
{
    QFETCH(QByteArray, content);
    QFETCH(QString, message);
    const QString file = path("bad.db");
    QFile::remove(file);
    if (content != "-")
        write(file, content);
    for (const char *command : {"dump", "stats", "check"}) {
        QString err;
        QCOMPARE(test::runCli({QString::fromLatin1(command), file}, nullptr, &err), 2);
        oneLine(err, message);
    }
    QString err;
    QCOMPARE(test::runCli({QStringLiteral("load"), file,
                           test::sourcePath(QStringLiteral("samples/apartment.txt"))},
                          nullptr, &err),
             2);
    oneLine(err, message);
    if (content == "-")
        QVERIFY(!QFile::exists(file));
    else
        QCOMPARE(test::readBytes(file), content);
}

void TestCli::malformedTextGivesLineAndColumn()
{
    const QString db = path("m.db"), text = path("broken.txt");
    QCOMPARE(test::runCli({QStringLiteral("init"), db}), 0);
    const QByteArray before = test::readBytes(db);
    write(text, "Термы:\n  Стол это Терм\nГруппа: Г\n  _НАХОДИТСЯ-В_(Стол Кабинет)\n");
    QString err;
    QCOMPARE(test::runCli({QStringLiteral("load"), db, text}, nullptr, &err), 1);
    oneLine(err, text + QStringLiteral(":4:22: found 'Кабинет', expected ',' or ')'"));
    write(text, "Термы:\n  Стол это Терм\nГруппа: Г\n  ЭТО(Стол, Мебель)\n");
    QCOMPARE(test::runCli({QStringLiteral("load"), db, text}, nullptr, &err), 1);
    oneLine(err, text + QStringLiteral(":4:13: unknown term 'Мебель'"));
    QString out;
    QCOMPARE(test::runCli({QStringLiteral("dump"), db}, &out), 0);
    QVERIFY(!out.contains(QStringLiteral("Стол")));
    QCOMPARE(test::runCli({QStringLiteral("load"), db, path("no-such.txt")}, nullptr, &err), 2);
    oneLine(err, QStringLiteral("no such file"));
    // Not SQLite-level garbage but a file that is not a model.
    const QString other = path("other.db");
    {
        auto created = Database::create(other, QStringLiteral("t"));
        QVERIFY(created);
        QVERIFY(created.value()->exec(QStringLiteral("DROP TABLE Terms")));
    }
    QCOMPARE(test::runCli({QStringLiteral("stats"), other}, nullptr, &err), 2);
    oneLine(err, QStringLiteral("not a Sema model"));
    Q_UNUSED(before);
}

void TestCli::readingCommandsNeverChangeTheFile()
{
    const QString db = path("ro.db");
    QCOMPARE(test::runCli({QStringLiteral("init"), db}), 0);
    QCOMPARE(test::runCli({QStringLiteral("load"), db,
                           test::sourcePath(QStringLiteral("samples/apartment.txt"))}),
             0);
    const QByteArray before = test::readBytes(db);
    QCOMPARE(test::runCli({QStringLiteral("dump"), db}), 0);
    QCOMPARE(test::runCli({QStringLiteral("stats"), db}), 0);
    QCOMPARE(test::runCli({QStringLiteral("check"), db}), 0);
    QCOMPARE(test::runCli({QStringLiteral("check"), db, QStringLiteral("--json")}), 0);
    QCOMPARE(test::runCli(
                 {QStringLiteral("export"), db, QStringLiteral("--robot"), path("ro-robot.db")}),
             0);
    QCOMPARE(test::runCli({QStringLiteral("export"), db, QStringLiteral("--text"), path("ro.txt")}),
             0);
    const QString task = QStringLiteral("В-кухню-утром");
    QCOMPARE(test::runCli({QStringLiteral("plan"), db, QStringLiteral("--task"), task}), 0);
    QCOMPARE(test::runCli({QStringLiteral("simulate"), db, QStringLiteral("--task"), task,
                           QStringLiteral("--runs"), QStringLiteral("20")}),
             0);
    QCOMPARE(test::runCli({QStringLiteral("test"), db}), 0);
    QCOMPARE(test::readBytes(db), before);
}

void TestCli::paperSchemaFileIsReadAndUpgradedOnLoad()
{
    const QString db = path("paper.db");
    QFile::remove(db);
    test::writePaperSchemaDatabase(db);
    const QByteArray before = test::readBytes(db);
    const QString snapshotBefore = test::snapshotFile(db);
    QString out, err;
    QCOMPARE(test::runCli({QStringLiteral("dump"), db}, &out, &err), 0);
    QVERIFY2(out.contains(QStringLiteral("Группа: 7")), qPrintable(out));
    QVERIFY(out.contains(QStringLiteral("Шкаф-Платяной это Шкаф")));
    QVERIFY(out.contains(QStringLiteral("Действие: Перенос")));
    QVERIFY(!out.contains(QStringLiteral("Старый-стул"))); // deleted
    QCOMPARE(test::runCli({QStringLiteral("stats"), db}, &out), 0);
    QVERIFY(out.contains(QStringLiteral("paper")));
    QCOMPARE(test::runCli(
                 {QStringLiteral("export"), db, QStringLiteral("--robot"), path("paper-robot.db")}),
             0);
    QCOMPARE(test::readBytes(db), before);
    // The dump loads into a fresh Sema model.
    write(path("paper.txt"),
          test::runCli({QStringLiteral("dump"), db}, &out) == 0 ? out.toUtf8() : QByteArray());
    QCOMPARE(test::runCli({QStringLiteral("init"), path("from-paper.db")}), 0);
    QCOMPARE(test::runCli({QStringLiteral("load"), path("from-paper.db"), path("paper.txt")},
                          nullptr, &err),
             0);
    // load into the paper file itself makes it a Sema model, after a backup.
    write(path("more.txt"), "Термы:\n  Стул это Мебель\n");
    QCOMPARE(test::runCli({QStringLiteral("load"), db, path("more.txt")}, &out, &err), 0);
    QVERIFY2(err.contains(QStringLiteral("upgraded")), qPrintable(err));
    const QString backup = err.section(QStringLiteral("kept as "), 1).trimmed();
    QCOMPARE(test::snapshotFile(backup), snapshotBefore);
    QCOMPARE(test::runCli({QStringLiteral("stats"), db}, &out), 0);
    QVERIFY(out.contains(QStringLiteral("schema:        Sema")));
}

void TestCli::robotExportIsCleanAndAtomic()
{
    const QString db = path("e.db"), robot = path("robot.db");
    QCOMPARE(test::runCli({QStringLiteral("init"), db}), 0);
    QCOMPARE(test::runCli({QStringLiteral("load"), db,
                           test::sourcePath(QStringLiteral("samples/apartment.txt"))}),
             0);
    QString original;
    QCOMPARE(test::runCli({QStringLiteral("dump"), db}, &original), 0);
    {
        // Delete a term in the model: the export must not carry it, and must recompute TermTypes.
        auto opened = Database::open(db, Database::Mode::ReadWrite);
        QVERIFY(opened);
        Model m(*opened.value(), QStringLiteral("t"));
        auto e = m.createTerm(QStringLiteral("Временный"));
        QVERIFY(e);
        QVERIFY(m.addSuperclass(e->id, RootTermId));
        QVERIFY(m.deleteTerm(e->id));
    }
    // A file that is not a database is never replaced; an old export is.
    write(robot, "notes, not a database");
    QString out, err;
    QCOMPARE(
        test::runCli({QStringLiteral("export"), db, QStringLiteral("--robot"), robot}, &out, &err),
        2);
    oneLine(err, QStringLiteral("not an SQLite database; not overwritten"));
    QCOMPARE(test::readBytes(robot), QByteArray("notes, not a database"));
    QFile::remove(robot);
    QCOMPARE(test::runCli({QStringLiteral("init"), robot}), 0);
    QCOMPARE(
        test::runCli({QStringLiteral("export"), db, QStringLiteral("--robot"), robot}, &out, &err),
        0);
    auto exported = Database::open(robot, Database::Mode::ReadOnly);
    QVERIFY2(exported, qPrintable(exported.error()));
    QSqlQuery q(exported.value()->sql());
    for (const char *t : {"Terms", "Props", "PropGroups", "Rules", "Predicates", "Scripts"}) {
        q.exec(QStringLiteral("SELECT COUNT(*) FROM %1 WHERE Deleted <> 0")
                   .arg(QString::fromLatin1(t)));
        QVERIFY(q.next());
        QCOMPARE(q.value(0).toInt(), 0);
    }
    q.exec(QStringLiteral("SELECT COUNT(*) FROM Terms WHERE Name = 'Временный'"));
    QVERIFY(q.next());
    QCOMPARE(q.value(0).toInt(), 0);
    q.exec(QStringLiteral("PRAGMA journal_mode"));
    QVERIFY(q.next());
    QCOMPARE(q.value(0).toString(), QStringLiteral("delete")); // one self-contained file
    QCOMPARE(test::runCli({QStringLiteral("dump"), robot}, &out), 0);
    QCOMPARE(out, original);
    QVERIFY(!QFile::exists(robot + QStringLiteral("-wal")));
    // The model's TermTypes and the export's agree.
    auto source = Database::open(db, Database::Mode::ReadOnly);
    QCOMPARE(Model(*source.value()).stats().termTypes, Model(*exported.value()).stats().termTypes);
    // A failed export leaves the old file in place and no temporary file behind.
    QCOMPARE(test::runCli(
                 {QStringLiteral("export"), db, QStringLiteral("--robot"), path("no-dir/robot.db")},
                 nullptr, &err),
             2);
    oneLine(err, QStringLiteral("no such directory"));
    const QStringList leftovers = QDir(m_dir.path()).entryList({QStringLiteral("*.tmp-*")});
    QVERIFY2(leftovers.isEmpty(), qPrintable(leftovers.join(QLatin1Char(' '))));
}

void TestCli::robotExportRefusesItsOwnInput()
{
    const QString db = path("self.db");
    QCOMPARE(test::runCli({QStringLiteral("init"), db}), 0);
    const QByteArray before = test::readBytes(db);
    QString err;
    QCOMPARE(
        test::runCli({QStringLiteral("export"), db, QStringLiteral("--robot"), db}, nullptr, &err),
        2);
    oneLine(err, QStringLiteral("is the model being exported"));
    QCOMPARE(
        test::runCli({QStringLiteral("export"), db, QStringLiteral("--text"), db}, nullptr, &err),
        2);
    QCOMPARE(test::readBytes(db), before);
}

void TestCli::everyPaperExampleLoadsDumpsAndExports()
{
    const QDir data(test::sourcePath(QStringLiteral("tests/data/paper")));
    const QString vocabulary = data.filePath(QStringLiteral("vocabulary.txt"));
    for (const QString &file : data.entryList({QStringLiteral("*.txt")}, QDir::Files, QDir::Name)) {
        if (file == QLatin1String("vocabulary.txt"))
            continue;
        const QString db = m_dir.filePath(file + QStringLiteral(".db")),
                      robot = m_dir.filePath(file + QStringLiteral(".robot.db"));
        QString out, err, exported;
        QCOMPARE(test::runCli({QStringLiteral("init"), db}), 0);
        QCOMPARE(test::runCli({QStringLiteral("load"), db, vocabulary}, &out, &err), 0);
        QVERIFY2(test::runCli({QStringLiteral("load"), db, data.filePath(file)}, &out, &err) == 0,
                 qPrintable(file + err));
        QCOMPARE(test::runCli({QStringLiteral("dump"), db}, &out), 0);
        QCOMPARE(test::runCli({QStringLiteral("export"), db, QStringLiteral("--robot"), robot},
                              nullptr, &err),
                 0);
        QCOMPARE(test::runCli({QStringLiteral("dump"), robot}, &exported), 0);
        QCOMPARE(exported, out);
    }
}

// What another tool could write into the file.
static void rawSql(const QString &path, const char *sql)
{
    sqlite3 *h = nullptr;
    QCOMPARE(sqlite3_open(QFile::encodeName(path).constData(), &h), SQLITE_OK);
    char *error = nullptr;
    const int rc = sqlite3_exec(h, sql, nullptr, nullptr, &error);
    const QString message = QString::fromUtf8(error ? error : "");
    sqlite3_free(error);
    sqlite3_close(h);
    QVERIFY2(rc == SQLITE_OK, qPrintable(message));
}

void TestCli::checkReportsAndGatesTheExport()
{
    const QString db = path("gate.db"), robot = path("gate-robot.db");
    QCOMPARE(test::runCli({QStringLiteral("init"), db}), 0);
    QCOMPARE(test::runCli({QStringLiteral("load"), db,
                           test::sourcePath(QStringLiteral("samples/apartment.txt"))}),
             0);
    QString out, err;
    QCOMPARE(test::runCli({QStringLiteral("check"), db}, &out, &err), 0);
    QVERIFY2(out.startsWith(QStringLiteral("warning rule.never-applicable Rules ")),
             qPrintable(out));
    QVERIFY2(out.endsWith(QStringLiteral(": 0 error(s), 1 warning(s)\n")), qPrintable(out));
    QVERIFY(err.isEmpty());
    QCOMPARE(
        test::runCli({QStringLiteral("check"), db, QStringLiteral("--lang"), QStringLiteral("ru")},
                     &out),
        0);
    QVERIFY2(out.contains(QString::fromUtf8("никогда не выполнится")), qPrintable(out));
    QVERIFY2(out.endsWith(QString::fromUtf8(": 0 ошибок, 1 предупреждение\n")), qPrintable(out));

    // A stale TermTypes is an error the export repairs: it does not block it.
    rawSql(db, "DELETE FROM TermTypes WHERE (TermTypeID, TermID) IN (SELECT TermTypeID, TermID "
               "FROM TermTypes LIMIT 1)");
    QCOMPARE(test::runCli({QStringLiteral("check"), db}, &out), 1);
    QVERIFY2(out.contains(QStringLiteral("error term.stale-closure Terms ")), qPrintable(out));
    QCOMPARE(test::runCli({QStringLiteral("export"), db, QStringLiteral("--robot"), robot}, nullptr,
                          &err),
             0);
    QVERIFY2(err.isEmpty(), qPrintable(err));
    QCOMPARE(test::runCli({QStringLiteral("check"), robot}, &out), 0);

    // A prop naming a term that does not exist blocks it, unless --force.
    QFile::remove(robot);
    rawSql(db, "UPDATE Props SET TermID = 999999 WHERE ID = (SELECT max(ID) FROM Props) AND "
               "TermNo = 1");
    QCOMPARE(test::runCli({QStringLiteral("check"), db, QStringLiteral("--json")}, &out), 1);
    const QJsonObject doc = QJsonDocument::fromJson(out.toUtf8()).object();
    QVERIFY(doc.value(QStringLiteral("errors")).toInt() >= 2); // with the stale TermTypes
    QStringList checks;
    for (const QJsonValue &d : doc.value(QStringLiteral("diagnostics")).toArray())
        checks << d.toObject().value(QStringLiteral("check")).toString();
    QVERIFY2(checks.contains(QStringLiteral("prop.missing-term")), qPrintable(checks.join(u' ')));
    QCOMPARE(test::runCli({QStringLiteral("export"), db, QStringLiteral("--robot"), robot}, nullptr,
                          &err),
             1);
    QVERIFY2(err.contains(QStringLiteral("error prop.missing-term Props ")), qPrintable(err));
    QVERIFY2(
        err.trimmed().endsWith(QStringLiteral("not exported (fix them, or export with --force)")),
        qPrintable(err));
    QVERIFY(!QFile::exists(robot));
    QCOMPARE(test::runCli({QStringLiteral("export"), db, QStringLiteral("--robot"), robot,
                           QStringLiteral("--force")}),
             0);
    QVERIFY(QFile::exists(robot));
}

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
