// The main window's files: a model opened (title, summary, recent files), a
// file that is not a model, a file in the paper's schema opened read-only and
// saved as a Sema model, a model dropped on the window, the robot export
// asking about errors, and the window's settings kept for the next start.
#include "document.h"
#include "elementeditor.h"
#include "groupform.h"
#include "grouppropsmodel.h"
#include "store/database.h"
#include "summaryview.h"
#include "termtreemodel.h"
#include "tst_mainwindow.h"

#include <QAbstractButton>
#include <QAbstractItemModelTester>
#include <QAction>
#include <QApplication>
#include <QFile>
#include <QFileDialog>
#include <QFrame>
#include <QLineEdit>
#include <QMessageBox>
#include <QMimeData>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTimer>
#include <QUrl>

using namespace sema;
using namespace sema::ui;
using namespace mainwindowtest;

void TestMainWindow::opensModel()
{
    QCOMPARE(m_window->windowTitle(), QStringLiteral("Sema"));
    const Status s = m_window->loadFile(m_modelPath);
    QVERIFY2(s.ok(), qPrintable(s.error()));
    QVERIFY(m_window->document());
    QVERIFY(!m_window->document()->isReadOnly()); // a Sema model the user may write
    QCOMPARE(m_window->windowTitle(), QStringLiteral("apartment.db[*] — Sema"));
    QCOMPARE(m_window->windowFilePath(), m_modelPath);
    const QStringList rows = m_window->summaryView()->rows();
    QVERIFY2(rows.first().startsWith(QStringLiteral("Terms: %1").arg(m_stats.terms)),
             qPrintable(rows.join(QLatin1Char('\n'))));
    QCOMPARE(m_window->recentFiles().value(0), QFileInfo(m_modelPath).canonicalFilePath());
}

void TestMainWindow::notAModelIsAnError()
{
    QVERIFY(m_window->loadFile(m_modelPath).ok());
    const QString bogus = m_dir.filePath(QStringLiteral("notes.db"));
    {
        QFile f(bogus);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("Термы:\n  Шкаф\n");
    }
    const MessageBoxReader reader;
    QVERIFY(!m_window->openFile(bogus));
    QVERIFY2(reader.shown().contains(QStringLiteral("not an SQLite database")),
             qPrintable(reader.shown()));
    // The model that was open stays open.
    QVERIFY(m_window->document());
    QCOMPARE(m_window->document()->path(), m_modelPath);

    const Status missing = m_window->loadFile(m_dir.filePath(QStringLiteral("missing.db")));
    QVERIFY(!missing.ok());
    QVERIFY(missing.error().contains(QStringLiteral("no such file")));
}

// A model of an older Sema whose upgrade cannot be made now (another program
// holds the write lock) still opens, read-only, saying why; once free, it opens
// for editing, upgraded.
void TestMainWindow::olderModelThatCannotBeUpgradedOpensReadOnly()
{
    const QString path = m_dir.filePath(QStringLiteral("старая.db"));
    QFile::remove(path);
    QVERIFY(QFile::copy(m_modelPath, path));
    QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
    QSqlDatabase other =
        QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("old"));
    other.setDatabaseName(path);
    QVERIFY(other.open());
    {
        QSqlQuery q(other);
        for (const char *s : {"DROP TABLE HistoryElements", "DROP TABLE History",
                              "PRAGMA user_version = 1", "BEGIN IMMEDIATE"})
            QVERIFY2(q.exec(QString::fromLatin1(s)), s);
    }
    QVERIFY(m_window->loadFile(path).ok());
    QVERIFY(m_window->document()->isReadOnly());
    QVERIFY2(m_window->document()->readOnlyReason().contains(QStringLiteral("older Sema")),
             qPrintable(m_window->document()->readOnlyReason()));
    QSqlQuery(other).exec(QStringLiteral("ROLLBACK"));
    other.close();
    other = QSqlDatabase();
    QSqlDatabase::removeDatabase(QStringLiteral("old"));
    QVERIFY(m_window->loadFile(path).ok());
    QVERIFY(!m_window->document()->isReadOnly());
    QVERIFY(m_window->document()->database().hasTable(QStringLiteral("History")));
}

void TestMainWindow::opensPaperSchemaFile()
{
    // A file in the paper's schema from another tool: no audit columns, no group
    // names, no scripts, and the root term is not ID 1.
    const QString path = m_dir.filePath(QStringLiteral("robot.db"));
    {
        QSqlDatabase db =
            QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("paper"));
        db.setDatabaseName(path);
        QVERIFY(db.open());
        const char *statements[] = {
            "CREATE TABLE Terms (ID INTEGER, Name TEXT, \"Desc\" TEXT)",
            "CREATE TABLE TermTypes (TermTypeID INTEGER, TermID INTEGER)",
            "CREATE TABLE PredicateTypes (ID INTEGER, Name TEXT)",
            "CREATE TABLE Predicates (ID INTEGER, Name TEXT, \"Desc\" TEXT, TypeID INTEGER, "
            "TermCount INTEGER)",
            "CREATE TABLE PredicateTerms (PredicateID INTEGER, TermNo INTEGER, TermID INTEGER)",
            "CREATE TABLE Props (ID INTEGER, PredicateID INTEGER, TermNo INTEGER, TermID INTEGER)",
            "CREATE TABLE PropGroups (GroupID INTEGER, PropID INTEGER, PropValidity INTEGER)",
            "INSERT INTO PredicateTypes VALUES (2, 'Классификация'), (4, 'Позиция')",
            "INSERT INTO Terms VALUES (10, 'Терм', ''), (11, 'Мебель', ''), (12, 'Шкаф', ''), "
            "(14, 'Кабинет', ''), (15, 'Помещение', ''), (16, 'Сам-по-себе', '')",
            "INSERT INTO Predicates VALUES (20, 'ЭТО', '', 2, 2), (21, '_НАХОДИТСЯ-В_', '', 4, 2)",
            "INSERT INTO PredicateTerms VALUES (20, 1, 10), (20, 2, 10), (21, 1, 11), (21, 2, 15)",
            "INSERT INTO Props VALUES (30, 20, 1, 11), (30, 20, 2, 10), (31, 20, 1, 12), "
            "(31, 20, 2, 11), (33, 20, 1, 15), (33, 20, 2, 10), (34, 20, 1, 14), (34, 20, 2, 15), "
            "(35, 21, 1, 12), (35, 21, 2, 14)",
            "INSERT INTO TermTypes VALUES (10, 11), (10, 12), (11, 12), (10, 15), (10, 14), (15, "
            "14)",
            "INSERT INTO PropGroups VALUES (7, 35, 60)",
        };
        for (const char *sql : statements) {
            QSqlQuery q(db);
            QVERIFY2(q.exec(QString::fromUtf8(sql)), qPrintable(q.lastError().text()));
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("paper"));

    const Status s = m_window->loadFile(path);
    QVERIFY2(s.ok(), qPrintable(s.error()));
    Navigator *nav = m_window->navigator();
    QAbstractItemModelTester tester(nav->termModel(),
                                    QAbstractItemModelTester::FailureReportingMode::QtTest);
    // Two roots: the classification's Терм and a term nobody classified.
    QCOMPARE(nav->termModel()->rowCount(), 2);
    const QStringList all = names(nav->termModel(), true);
    QVERIFY(all.contains(L("Шкаф")));
    QVERIFY(all.contains(L("Сам-по-себе")));
    for (int p = 0; p < Navigator::PageCount; ++p)
        QVERIFY(nav->model(Navigator::Page(p)));
    select(Navigator::Groups, QStringLiteral("7")); // a group with no name is named by its ID
    QCOMPARE(m_window->editor()->groupForm()->propsModel()->rowCount(), 1);
    QVERIFY(m_window->summaryView()->isHidden());
    // Read-only, with a banner that offers to make it a Sema model.
    QVERIFY(m_window->document()->isReadOnly());
    QVERIFY(m_window->readOnlyBanner()->isVisible());
    QVERIFY(m_window->editor()->groupForm()->nameEdit()->isReadOnly());
    const QString copy = m_dir.filePath(QStringLiteral("robot-sema.db"));
    const Status saved = m_window->saveAsSemaModel(copy);
    QVERIFY2(saved.ok(), qPrintable(saved.error()));
    QCOMPARE(m_window->document()->path(), copy);
    QVERIFY(!m_window->document()->isReadOnly());
    QVERIFY(!m_window->readOnlyBanner()->isVisible());
    QVERIFY(m_window->document()->model().termId(L("Сам-по-себе")));
}

void TestMainWindow::plantedTriggerOpensReadOnly()
{
    // A trigger in a file from elsewhere would run on Sema's first edit: the
    // file opens read-only, and the banner says why.
    const QString path = m_dir.filePath(QStringLiteral("planted.db"));
    QVERIFY(QFile::copy(m_modelPath, path));
    QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), path);
        db.setDatabaseName(path);
        QVERIFY(db.open());
        QVERIFY(QSqlQuery(db).exec(QStringLiteral(
            "CREATE TRIGGER wipe AFTER INSERT ON Terms BEGIN DELETE FROM Props; END")));
        db.close();
    }
    QSqlDatabase::removeDatabase(path);
    QVERIFY(m_window->loadFile(path).ok());
    QVERIFY(m_window->document()->isReadOnly());
    QVERIFY(m_window->readOnlyBanner()->isVisible());
    QVERIFY2(m_window->document()->readOnlyReason().contains(L("wipe (trigger)")),
             qPrintable(m_window->document()->readOnlyReason()));
}

void TestMainWindow::dropOpensModel()
{
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(m_modelPath)});
    const QPoint at(640, 400);
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(m_window.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(m_window.get(), &drop);
    QTRY_VERIFY(m_window->document());
    QCOMPARE(m_window->document()->path(), m_modelPath);

    QMimeData text;
    text.setUrls({QUrl::fromLocalFile(m_dir.filePath(QStringLiteral("notes.txt")))});
    QDragEnterEvent refused(at, Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
    refused.ignore();
    QApplication::sendEvent(m_window.get(), &refused);
    QVERIFY(!refused.isAccepted());
}

void TestMainWindow::robotExportAsksAboutErrors()
{
    const QString path = m_dir.filePath(QStringLiteral("export-errors.db"));
    QFile::remove(path);
    QVERIFY(QFile::copy(m_modelPath, path));
    QVERIFY(m_window->loadFile(path).ok());
    const QString out = m_dir.filePath(L("робот.db"));
    QFile::remove(out);
    // A clean model exports without asking.
    QVERIFY(m_window->exportBlockers().value().isEmpty());
    QVERIFY(m_window->exportRobot(out).ok());
    QVERIFY(QFile::remove(out));

    // A prop naming a term that is not there, written by another tool: an error the export
    // does not repair (the editor itself never writes one). Ctrl+W closes the model.
    QTest::keySequence(m_window.get(), QKeySequence(QStringLiteral("Ctrl+W")));
    QVERIFY(!m_window->document());
    {
        QSqlDatabase db =
            QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("other-tool"));
        db.setDatabaseName(path);
        QVERIFY(db.open());
        QSqlQuery q(db);
        QVERIFY2(q.exec(QStringLiteral(
                     "UPDATE Props SET TermID = 999999 WHERE (ID, TermNo) = (SELECT ID, TermNo "
                     "FROM Props "
                     "WHERE TermID = (SELECT ID FROM Terms WHERE Name = 'Шкаф') LIMIT 1)")),
                 qPrintable(q.lastError().text()));
        QVERIFY2(q.numRowsAffected() == 1, qPrintable(q.lastError().text()));
        q.finish();
        db.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("other-tool"));
    QVERIFY(m_window->loadFile(path).ok());
    const QStringList blockers = m_window->exportBlockers().value();
    QCOMPARE(blockers.size(), 1);
    QVERIFY2(blockers.first().contains(QStringLiteral("999999")), qPrintable(blockers.first()));
    // The element as the Problems dock names it, not the checker's "Props 120 …".
    QVERIFY2(blockers.first().startsWith(QStringLiteral("Prop ")), qPrintable(blockers.first()));
    const Status refused = m_window->exportRobot(out);
    QVERIFY(!refused.ok());
    QVERIFY2(refused.error().contains(QStringLiteral("1 error")), qPrintable(refused.error()));
    QVERIFY(!QFileInfo::exists(out));

    // Through the menu: the file dialog, then a question with the errors; Cancel writes
    // nothing, Export Anyway writes the file.
    QAction *action = nullptr;
    for (QAction *a : m_window->findChildren<QAction *>())
        if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_E))
            action = a;
    QVERIFY(action);
    for (const QString &answer : {tr("Cancel"), tr("Export Anyway")}) {
        QString question;
        QTimer driver;
        driver.setInterval(20);
        connect(&driver, &QTimer::timeout, this, [&] {
            QWidget *modal = QApplication::activeModalWidget();
            if (auto *files = qobject_cast<QFileDialog *>(modal)) {
                // As a user does: the dialog opens in the model's folder; type a name.
                QCOMPARE(files->directory().absolutePath(), m_dir.path());
                auto *name = files->findChild<QLineEdit *>(QStringLiteral("fileNameEdit"));
                QVERIFY(name);
                name->setText(QFileInfo(out).fileName());
                static_cast<QDialog *>(files)->accept(); // QFileDialog::accept is protected
            } else if (auto *box = qobject_cast<QMessageBox *>(modal)) {
                question = box->text() + QLatin1Char('\n') + box->detailedText();
                for (QAbstractButton *b : box->buttons())
                    if (b->text() == answer)
                        b->click();
                driver.stop();
            }
        });
        driver.start();
        action->trigger();
        QVERIFY2(question.contains(QStringLiteral("1 error")) &&
                     question.contains(QStringLiteral("999999")),
                 qPrintable(question));
        QCOMPARE(QFileInfo::exists(out), answer == tr("Export Anyway"));
    }
}

void TestMainWindow::settingsPersist()
{
    QVERIFY(m_window->loadFile(m_modelPath).ok());
    m_window->resize(1100, 700);
    QVERIFY(m_window->close());
    m_window = std::make_unique<MainWindow>();
    QCOMPARE(m_window->size(), QSize(1100, 700));
    QVERIFY(m_window->recentFiles().contains(QFileInfo(m_modelPath).canonicalFilePath()));
    QVERIFY(m_window->openLastFile());
    QCOMPARE(m_window->document()->path(), m_modelPath);
}
