// Roles on a team server (issue 9, item 5): sema-cli server-init makes a
// reader and an editor role; a reader browses, checks, plans and simulates but
// is told why an edit is refused; an editor edits; a password comes from the
// password file or a prompt and is never shown. Runs against the test cluster
// only (tst_roles@postgresql), in a database of its own, with login roles of
// its own that it drops again.
#include "check/checker.h"
#include "export/robotexport.h"
#include "model/history.h"
#include "model/model.h"
#include "store/database.h"
#include "store/transfer.h"
#include "testutil.h"
#include "util/text.h"

#include <QCoreApplication>
#include <QFile>
#include <QProcess>
#include <QScopeGuard>
#include <QSqlError>
#include <QSqlQuery>
#include <QTest>

using namespace sema;

class TestRoles : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    ServerLocation m_server;
    QString m_database, m_reader, m_editor, m_nobody, m_passwordUser;
    const QString m_password = L("Kennwort-7f3a");

    // postgresql://USER@/the test's database?host=…&model=MODEL
    QString connection(const QString &user, const QString &model = {}) const
    {
        ServerLocation s = m_server;
        s.user = user;
        s.database = m_database;
        s.model = model;
        return s.display();
    }
    // A statement as the cluster's superuser, in database (the test's by default).
    bool admin(const QString &sql, const QString &database = {})
    {
        const QString name = L("roles-admin-") + (database.isEmpty() ? m_database : database);
        QSqlDatabase db = QSqlDatabase::database(name, false);
        if (!db.isValid()) {
            db = QSqlDatabase::addDatabase(L("QPSQL"), name);
            db.setHostName(m_server.host);
            db.setPort(m_server.port);
            db.setUserName(m_server.user);
            db.setDatabaseName(database.isEmpty() ? m_database : database);
        }
        if (!db.isOpen() && !db.open()) {
            qWarning("%s", qPrintable(db.lastError().text()));
            return false;
        }
        QSqlQuery q(db);
        if (!q.exec(sql))
            qWarning("%s: %s", qPrintable(sql), qPrintable(q.lastError().text()));
        return q.isActive();
    }
    QVariant adminValue(const QString &sql)
    {
        admin(L("SELECT 1"));
        QSqlQuery q(QSqlDatabase::database(L("roles-admin-") + m_database));
        return q.exec(sql) && q.next() ? q.value(0) : QVariant();
    }
    qint64 revision(const QString &model)
    {
        return adminValue(QStringLiteral("SELECT value FROM \"%1\".sema_meta WHERE key = "
                                         "'revision'")
                              .arg(model))
            .toLongLong();
    }
    void push(const QString &model)
    {
        auto sample = Database::open(QStringLiteral(SEMA_SAMPLE_DB), Database::Mode::ReadOnly);
        QVERIFY(sample);
        Result<CopyReport> pushed =
            copyModel(**sample, connection(m_server.user, model), L("tester"), false);
        QVERIFY2(pushed, qPrintable(pushed.error()));
    }
    int cli(const QStringList &args,
            QString *out,
            QString *err,
            const QString &passwordFile = L("/nonexistent/pgpass"))
    {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(L("PGPASSFILE"), passwordFile);
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(SEMA_CLI), args);
        p.closeWriteChannel();
        if (!p.waitForFinished(120000))
            return -1;
        *out = QString::fromUtf8(p.readAllStandardOutput());
        *err = QString::fromUtf8(p.readAllStandardError());
        return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    }

private Q_SLOTS:
    void initTestCase();
    void cleanupTestCase();
    void serverInitMakesTheRolesOnce();
    void aReaderBrowsesChecksAndPlans();
    void aReaderIsToldWhyAnEditIsRefused();
    void anEditorEdits();
    void aRoleWithoutGrantsIsToldSo();
    void anUpgradedModelKeepsItsReaders();
    void aPasswordComesFromThePasswordFile();
    void aPasswordComesFromThePromptAndIsNeverShown();
};

void TestRoles::initTestCase()
{
    if (!test::onServer())
        QSKIP("needs SEMA_TEST_SERVER (ctest runs it as tst_roles@postgresql)");
    Result<ServerLocation> server =
        parseServerLocation(qEnvironmentVariable("SEMA_TEST_SERVER"), ModelName::Optional);
    QVERIFY2(server, qPrintable(server.error()));
    m_server = *server;
    // No ~/.pgpass of the machine's user answers for the test's roles.
    qputenv("PGPASSFILE", "/nonexistent/pgpass");
    const QString tag = QStringLiteral("roles%1").arg(QCoreApplication::applicationPid());
    m_database = tag;
    m_reader = tag + L("_reader");
    m_editor = tag + L("_editor");
    m_nobody = tag + L("_nobody");
    m_passwordUser = tag + L("_pw");
    QVERIFY(admin(L("CREATE DATABASE ") + m_database, m_server.database));
    for (const QString &role : {m_reader, m_editor, m_nobody})
        QVERIFY(admin(QStringLiteral("CREATE ROLE %1 LOGIN").arg(role), m_server.database));
    QVERIFY(admin(QStringLiteral("CREATE ROLE %1 LOGIN PASSWORD '%2' IN ROLE sema_password")
                      .arg(m_passwordUser, m_password),
                  m_server.database));
    push(L("before"));
    // Holds a sema_meta, but not Sema's: never granted.
    QVERIFY(admin(L("CREATE SCHEMA other")));
    QVERIFY(admin(L("CREATE TABLE other.sema_meta (key TEXT, value BIGINT)")));
}

void TestRoles::cleanupTestCase()
{
    if (m_database.isEmpty())
        return;
    QSqlDatabase::database(L("roles-admin-") + m_database, false).close();
    QSqlDatabase::removeDatabase(L("roles-admin-") + m_database);
    admin(QStringLiteral("DROP DATABASE IF EXISTS %1 WITH (FORCE)").arg(m_database),
          m_server.database);
    for (const QString &role : {m_reader, m_editor, m_nobody, m_passwordUser})
        admin(QStringLiteral("DROP ROLE IF EXISTS %1").arg(role), m_server.database);
    // Theirs were only in the dropped database; the next run makes them again.
    admin(L("DROP ROLE IF EXISTS sema_editor, sema_reader"), m_server.database);
}

void TestRoles::serverInitMakesTheRolesOnce()
{
    QString out, err;
    const QStringList init{L("server-init"), connection(m_server.user),
                           L("--reader"),    m_reader,
                           L("--reader"),    m_passwordUser,
                           L("--editor"),    m_editor};
    QCOMPARE(cli(init, &out, &err), 0);
    QVERIFY2(err.isEmpty(), qPrintable(err));
    for (const QString &line : QStringList{L("sema_editor is a member of sema_reader"),
                                           L("model before: sema_reader may read it, "
                                             "sema_editor edit it"),
                                           m_reader + L(" is a member of sema_reader"),
                                           m_editor + L(" is a member of sema_editor"),
                                           L("granted CONNECT on database ") + m_database})
        QVERIFY2(out.contains(line), qPrintable(out));
    QVERIFY2(!out.contains(L("other")), qPrintable(out));
    QCOMPARE(adminValue(L("SELECT has_schema_privilege('sema_reader', 'other', 'USAGE')")).toBool(),
             false);
    // Again: nothing new, nothing refused.
    QCOMPARE(cli(init, &out, &err), 0);
    QVERIFY2(out.contains(L("role sema_reader exists")) && out.contains(L("role sema_editor "
                                                                          "exists")),
             qPrintable(out));
    QCOMPARE(adminValue(L("SELECT count(*) FROM pg_roles WHERE rolname IN ('sema_reader', "
                          "'sema_editor') AND NOT rolcanlogin"))
                 .toInt(),
             2);
    // A model made after server-init, by the same user, is covered as well.
    push(L("after"));
    // A model is not a database: server-init names no model.
    QCOMPARE(cli({L("server-init"), L("/tmp/model.db")}, &out, &err), 2);
}

void TestRoles::aReaderBrowsesChecksAndPlans()
{
    QString out, err;
    for (const QString &model : {L("before"), L("after")}) {
        const QString at = connection(m_reader, model);
        auto db = Database::open(at, Database::Mode::ReadOnly);
        QVERIFY2(db, qPrintable(db.error()));
        Model m(**db, m_reader);
        QVERIFY(m.termId(L("Холодильник")));
        Result<check::Checker> checked = check::Checker::run(**db);
        QVERIFY2(checked, qPrintable(checked.error()));
        QCOMPARE(cli({L("check"), at}, &out, &err), 0);
        QCOMPARE(cli({L("plan"), at, L("--task"), L("В-кухню-утром")}, &out, &err), 0);
        QCOMPARE(cli({L("simulate"), at, L("--task"), L("В-кухню-утром")}, &out, &err), 0);
        QCOMPARE(cli({L("pull"), at, m_dir.filePath(model + L(".db"))}, &out, &err), 0);
    }
}

void TestRoles::aReaderIsToldWhyAnEditIsRefused()
{
    for (const QString &model : {L("before"), L("after")}) {
        const QString at = connection(m_reader, model);
        const qint64 was = revision(model);
        // Asked to write, it opens for reading, with the reason.
        auto db = Database::open(at, Database::Mode::ReadWrite);
        QVERIFY2(db, qPrintable(db.error()));
        QVERIFY((*db)->isReadOnly());
        QVERIFY(!(*db)->mayWrite());
        QCOMPARE((*db)->serverRole(), m_reader);
        const QString reason = QStringLiteral("You (%1) may only read the model “%2” on localhost: "
                                              "your role has no privilege to write it (ask the "
                                              "server's administrator for sema_editor)")
                                   .arg(m_reader, model);
        QCOMPARE(Model::readOnlyReason(**db), reason);
        Model m(**db, m_reader);
        Result<Edit> edit = m.createTerm(L("Новый-терм"));
        QVERIFY(!edit);
        QCOMPARE(edit.error(), reason);
        // No write lock tried, no transaction left open, no commit counted.
        QVERIFY(!(*db)->inTransaction());
        QVERIFY(!(*db)->begin());
        db.value().reset();

        const QString text = m_dir.filePath(L("new.txt"));
        QVERIFY(writeTextFile(text, L("Терм: Новый-терм\n")));
        QString out, err;
        QCOMPARE(cli({L("load"), at, text}, &out, &err), 2);
        QCOMPARE(err.trimmed(), L("sema-cli: ") + reason + L("; nothing was loaded"));
        QVERIFY(!err.contains(L("permission denied")));
        QCOMPARE(revision(model), was);
        // Nor may a reader replace the model, or make one.
        QCOMPARE(cli({L("push"), QStringLiteral(SEMA_SAMPLE_DB), at, L("--force")}, &out, &err), 2);
        QVERIFY2(err.contains(L("may not make models in the database")), qPrintable(err));
        QCOMPARE(revision(model), was);
    }
}

void TestRoles::anEditorEdits()
{
    for (const QString &model : {L("before"), L("after")}) {
        const QString at = connection(m_editor, model);
        const qint64 was = revision(model);
        auto db = Database::open(at, Database::Mode::ReadWrite);
        QVERIFY2(db, qPrintable(db.error()));
        QVERIFY(!(*db)->isReadOnly());
        QVERIFY((*db)->mayWrite());
        QCOMPARE(Model::readOnlyReason(**db), QString());
        Model m(**db, m_editor);
        Result<Edit> edit = m.createTerm(L("Терм-редактора"));
        QVERIFY2(edit, qPrintable(edit.error()));
        QVERIFY(m.undo(*edit));
        db.value().reset();
        const QString text = m_dir.filePath(L("editor.txt"));
        QVERIFY(writeTextFile(text, L("Терм: Загружен-редактором\n")));
        QString out, err;
        QCOMPARE(cli({L("load"), at, text}, &out, &err), 0);
        QCOMPARE(revision(model), was + 3);
    }
    // Editors edit the models there are; new ones come from the models' owner.
    QString out, err;
    QCOMPARE(cli({L("push"), QStringLiteral(SEMA_SAMPLE_DB), connection(m_editor, L("mine"))}, &out,
                 &err),
             2);
    QVERIFY2(err.contains(L("you (") + m_editor + L(") may not make models in the database ")),
             qPrintable(err));
}

void TestRoles::aRoleWithoutGrantsIsToldSo()
{
    auto db = Database::open(connection(m_nobody, L("before")), Database::Mode::ReadOnly);
    QVERIFY(!db);
    QVERIFY2(db.error().contains(L("you (") + m_nobody +
                                 L(") may not read this model: your role has no privilege on it "
                                   "(ask the server's administrator for sema_reader)")),
             qPrintable(db.error()));
}

// A model made before the history (schema version 1), upgraded when its owner
// opens it: the new tables carry the model's grants, so its readers still read.
void TestRoles::anUpgradedModelKeepsItsReaders()
{
    // Without the default privileges server-init gave, only the grants the
    // upgrade copies from the model's tables let the roles at the new ones.
    const QStringList defaults{L("SELECT ON TABLES TO sema_reader"),
                               L("SELECT, INSERT, UPDATE, DELETE ON TABLES TO sema_editor")};
    for (const QString &grant : defaults)
        QVERIFY(admin(L("ALTER DEFAULT PRIVILEGES REVOKE ") +
                      QString(grant).replace(L(" TO "), L(" FROM "))));
    const auto restore = qScopeGuard([&] {
        for (const QString &grant : defaults)
            admin(L("ALTER DEFAULT PRIVILEGES GRANT ") + grant);
    });
    QVERIFY(admin(L("DROP TABLE before.historyelements, before.history")));
    QVERIFY(admin(L("UPDATE before.sema_meta SET value = 1 WHERE key = 'user_version'")));
    {
        auto owner =
            Database::open(connection(m_server.user, L("before")), Database::Mode::ReadWrite);
        QVERIFY2(owner, qPrintable(owner.error()));
        QVERIFY(history::isKept(**owner));
    }
    auto reader = Database::open(connection(m_reader, L("before")), Database::Mode::ReadOnly);
    QVERIFY2(reader, qPrintable(reader.error()));
    QVERIFY(!(*reader)->isOlderSema());
    Result<QList<history::Entry>> entries = history::entries(**reader);
    QVERIFY2(entries, qPrintable(entries.error()));
    auto editor = Database::open(connection(m_editor, L("before")), Database::Mode::ReadWrite);
    QVERIFY2(editor, qPrintable(editor.error()));
    Model m(**editor, m_editor);
    Result<Edit> made = m.createTerm(L("Табурет"));
    QVERIFY2(made, qPrintable(made.error()));
    QVERIFY(made->historyId > 0);
    QVERIFY(m.undo(*made));
}

void TestRoles::aPasswordComesFromThePasswordFile()
{
    const QString at = connection(m_passwordUser, L("before"));
    QString out, err;
    // No terminal (a pipe), no password file: one clear message.
    QCOMPARE(cli({L("stats"), at}, &out, &err), 2);
    QVERIFY2(err.contains(L("the server asks for a password, and none was given; put it in "
                            "~/.pgpass (or the file PGPASSFILE names)")),
             qPrintable(err));
    QCOMPARE(err.count(QLatin1Char('\n')), 1);
    const QString file = m_dir.filePath(L("pgpass"));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QStringLiteral("*:*:*:%1:%2\n").arg(m_passwordUser, m_password).toUtf8());
    f.close();
    QVERIFY(f.setPermissions(QFile::ReadOwner | QFile::WriteOwner));
    QCOMPARE(cli({L("stats"), at}, &out, &err, file), 0);
    QVERIFY2(out.contains(L("terms:")), qPrintable(out));
    QVERIFY(!out.contains(m_password) && !err.contains(m_password));
}

void TestRoles::aPasswordComesFromThePromptAndIsNeverShown()
{
    const QString at = connection(m_passwordUser, L("before"));
    // Without a prompt: the message names the password file.
    Database::setPasswordPrompt({});
    auto refused = Database::open(at, Database::Mode::ReadOnly);
    QVERIFY(!refused);
    QVERIFY2(refused.error().contains(L("~/.pgpass")), qPrintable(refused.error()));

    // Only wrong passwords: refused, and the wrong text is in no message.
    const QString wrong = L("falsch-91c2");
    int asked = 0;
    Database::setPasswordPrompt([&](const QString &connection, bool) -> std::optional<QString> {
        ++asked;
        if (connection != at)
            qWarning("asked for %s", qPrintable(connection));
        return wrong;
    });
    refused = Database::open(at, Database::Mode::ReadOnly);
    QVERIFY(!refused);
    QCOMPARE(asked, 3);
    QVERIFY2(refused.error().contains(L("password authentication failed")),
             qPrintable(refused.error()));
    QVERIFY(!refused.error().contains(wrong));

    // A wrong password, then the right one: asked again, then connected.
    QList<bool> again;
    Database::setPasswordPrompt([&](const QString &, bool retry) -> std::optional<QString> {
        again << retry;
        return again.size() == 1 ? wrong : m_password;
    });
    auto db = Database::open(at, Database::Mode::ReadWrite);
    QVERIFY2(db, qPrintable(db.error()));
    QCOMPARE(again, (QList<bool>{false, true}));
    QVERIFY((*db)->isReadOnly()); // a reader
    QVERIFY(!Model::readOnlyReason(**db).contains(m_password));
    // The session's other connections use it without asking.
    auto second = Database::open(at, Database::Mode::ReadOnly);
    QVERIFY2(second, qPrintable(second.error()));
    QCOMPARE(again.size(), 2);
    Database::setPasswordPrompt({});
}

QTEST_GUILESS_MAIN(TestRoles)
#include "tst_roles.moc"
