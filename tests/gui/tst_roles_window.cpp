// The window and a server model the user may only read (issue 9, item 5): the
// banner says why; the password the server asks for is asked in a dialog, and
// is in no setting afterwards. Runs against the test cluster only
// (tst_roles_window@postgresql).
#include "document.h"
#include "mainwindow.h"
#include "store/database.h"
#include "store/transfer.h"
#include "util/text.h"

#include <QApplication>
#include <QDirIterator>
#include <QInputDialog>
#include <QLabel>
#include <QSettings>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

using namespace sema;
using namespace sema::ui;

class TestRolesWindow : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_model, m_reader, m_passwordUser;
    const QString m_password = L("Passwort-c41d");
    std::unique_ptr<Database> m_admin;

    QString connection(const QString &user) const
    {
        Result<ServerLocation> s = parseServerLocation(m_model);
        ServerLocation where = *s;
        where.user = user;
        return where.display();
    }

private Q_SLOTS:
    void initTestCase();
    void cleanupTestCase();
    void theBannerSaysWhyAReaderMayOnlyRead();
    void aPasswordIsAskedAndNotKept();
};

void TestRolesWindow::initTestCase()
{
    if (!qEnvironmentVariableIsSet("SEMA_TEST_SERVER"))
        QSKIP("needs SEMA_TEST_SERVER (ctest runs it as tst_roles_window@postgresql)");
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(L("SemaTest"));
    QCoreApplication::setApplicationName(L("tst_roles_window"));
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_dir.path());
    qputenv("PGPASSFILE", "/nonexistent/pgpass");
    const QString tag = QStringLiteral("rolesgui%1").arg(QCoreApplication::applicationPid());
    m_model = qEnvironmentVariable("SEMA_TEST_SERVER") + L("&model=") + tag;
    m_reader = tag + L("_reader");
    m_passwordUser = tag + L("_pw");
    auto sample = Database::open(QStringLiteral(SEMA_SAMPLE_DB), Database::Mode::ReadOnly);
    QVERIFY(sample);
    Result<CopyReport> pushed = copyModel(**sample, m_model, L("tester"), false);
    QVERIFY2(pushed, qPrintable(pushed.error()));
    auto admin = Database::open(m_model, Database::Mode::ReadWrite);
    QVERIFY2(admin, qPrintable(admin.error()));
    m_admin = std::move(admin).value();
    // The grants server-init gives a reader, on this model only.
    for (const QString &statement :
         {QStringLiteral("CREATE ROLE %1 LOGIN").arg(m_reader),
          QStringLiteral("CREATE ROLE %1 LOGIN PASSWORD '%2' IN ROLE sema_password")
              .arg(m_passwordUser, m_password),
          QStringLiteral("GRANT USAGE ON SCHEMA %1 TO %2, %3").arg(tag, m_reader, m_passwordUser),
          QStringLiteral("GRANT SELECT ON ALL TABLES IN SCHEMA %1 TO %2, %3")
              .arg(tag, m_reader, m_passwordUser)})
        QVERIFY2(m_admin->exec(statement), qPrintable(statement));
}

void TestRolesWindow::cleanupTestCase()
{
    if (!m_admin)
        return;
    for (const QString &role : {m_reader, m_passwordUser})
        for (const char *drop : {"DROP OWNED BY %1", "DROP ROLE %1"})
            m_admin->exec(QString::fromLatin1(drop).arg(role));
    m_admin.reset();
    Database::discard(m_model);
}

void TestRolesWindow::theBannerSaysWhyAReaderMayOnlyRead()
{
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const Status opened = window.loadFile(connection(m_reader));
    QVERIFY2(opened, qPrintable(opened.error()));
    QVERIFY(window.document()->isReadOnly());
    QVERIFY(window.readOnlyBanner()->isVisible());
    const QString reason =
        QStringLiteral("You (%1) may only read the model “%2” on localhost: your role has no "
                       "privilege to write it (ask the server's administrator for sema_editor).")
            .arg(m_reader, parseServerLocation(m_model)->model);
    QCOMPARE(window.document()->readOnlyReason(), reason);
    bool shown = false;
    for (const QLabel *label : window.readOnlyBanner()->findChildren<QLabel *>())
        shown = shown || label->text() == reason;
    QVERIFY(shown);
}

void TestRolesWindow::aPasswordIsAskedAndNotKept()
{
    QStringList asked;
    bool hidden = false;
    const QString wrong = L("не-тот-пароль");
    {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        // The dialog the connection opens: typed into, as a user would; first a
        // wrong password, which the server refuses, then the right one.
        QTimer answer;
        connect(&answer, &QTimer::timeout, this, [&] {
            auto *dialog = qobject_cast<QInputDialog *>(QApplication::activeModalWidget());
            if (!dialog)
                return;
            asked << dialog->labelText();
            hidden = dialog->textEchoMode() == QLineEdit::Password;
            dialog->setTextValue(asked.size() == 1 ? wrong : m_password);
            dialog->accept();
        });
        answer.start(20);
        const Status opened = window.loadFile(connection(m_passwordUser));
        answer.stop();
        QVERIFY2(opened, qPrintable(opened.error()));
        QVERIFY(window.document()->isReadOnly());
        for (const QString &secret : {m_password, wrong})
            QVERIFY(!window.document()->readOnlyReason().contains(secret) &&
                    !window.statusBar()->currentMessage().contains(secret));
    }
    QCOMPARE(asked, (QStringList{L("The server asks for a password. Password for ") +
                                     connection(m_passwordUser) + L(":"),
                                 L("The server refused the password. Password for ") +
                                     connection(m_passwordUser) + L(":")}));
    QVERIFY(hidden);
    // The window has saved its settings (recent files among them): no password there.
    QSettings().sync();
    int files = 0;
    for (QDirIterator it(m_dir.path(), QDir::Files, QDirIterator::Subdirectories); it.hasNext();) {
        QFile f(it.next());
        QVERIFY(f.open(QIODevice::ReadOnly));
        ++files;
        const QByteArray content = f.readAll();
        QVERIFY2(!content.contains(m_password.toUtf8()) && !content.contains(wrong.toUtf8()),
                 qPrintable(f.fileName()));
    }
    QVERIFY(files > 0);
}

QTEST_MAIN(TestRolesWindow)
#include "tst_roles_window.moc"
