// The main window on a model another program writes at the same time
// (issue 8, item 3): sema-cli or a second editor commits, the window notices
// within a second (SQLite's data_version), shows the file as it is now and keeps
// what the user was typing; an undo that would throw the other program's change
// away is refused and says whose change it was.
#include "changehistory.h"
#include "document.h"
#include "elementeditor.h"
#include "elementform.h"
#include "navigatorpage.h"
#include "notationpane.h"
#include "store/database.h"
#include "store/transfer.h"
#include "tst_mainwindow.h"
#include "typing.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProcess>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QSqlDriver>
#include <QStandardItemModel>
#include <QStatusBar>
#include <QTimer>
#include <QTreeView>
#include <QUndoStack>

using namespace sema;
using namespace sema::ui;
using namespace mainwindowtest;

namespace {

// A copy of the sample of this test's own: the other program writes to it. With
// SEMA_TEST_SERVER set (tst_mainwindow@postgresql) it is a model on that server.
QString sharedCopy(const QTemporaryDir &dir, const QString &sample)
{
    if (qEnvironmentVariableIsSet("SEMA_TEST_SERVER")) {
        static int counter = 0;
        const QString location =
            qEnvironmentVariable("SEMA_TEST_SERVER") +
            L("&model=общая-%1-%2").arg(QCoreApplication::applicationPid()).arg(++counter);
        auto from = Database::open(sample, Database::Mode::ReadOnly);
        if (!from)
            qFatal("%s", qPrintable(from.error()));
        if (Result<CopyReport> r = copyModel(**from, location, L("Иван"), false); !r)
            qFatal("%s", qPrintable(r.error()));
        return location;
    }
    const QString path = dir.filePath(L("общая-модель.db"));
    QFile::remove(path);
    if (!QFile::copy(sample, path))
        qFatal("cannot copy the sample");
    QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
    return path;
}

// sema-cli, another program, loads notation text into the model; its exit code.
int loadWithCli(const QTemporaryDir &dir, const QString &location, const QString &notation)
{
    const QString text = dir.filePath(L("загрузка.txt"));
    QFile f(text);
    if (!f.open(QIODevice::WriteOnly))
        return -1;
    f.write(notation.toUtf8());
    f.close();
    QProcess cli;
    cli.start(QStringLiteral(SEMA_CLI), {QStringLiteral("load"), location, text});
    return cli.waitForFinished(30000) ? cli.exitCode() : -1;
}

} // namespace

void TestMainWindow::anotherProgramsEditIsShown()
{
    const QString path = sharedCopy(m_dir, m_modelPath);
    QVERIFY(m_window->loadFile(path).ok());
    m_window->openElement(
        {ElementKind::Term, m_window->document()->model().termId(L("Стол")).value()});
    auto *name = m_window->editor()->findChild<QLineEdit *>(QStringLiteral("termName"));
    QVERIFY(name);
    QTRY_COMPARE(name->text(), L("Стол"));
    // The user is renaming Стол, not yet applied, when sema-cli loads a new term.
    name->setFocus();
    name->selectAll();
    sematest::typeText(name, L("Стол-обеденный"));

    QCOMPARE(
        loadWithCli(m_dir, path, L("Термы:\n  Полка-книжная это Мебель \"Полка в кабинете\"\n")),
        0);

    // Within a second or so the navigator has it, and the status bar says why.
    QTRY_VERIFY_WITH_TIMEOUT(names(m_window->navigator()->page(Navigator::Terms)->proxy(), true)
                                 .contains(L("Полка-книжная")),
                             5000);
    QVERIFY2(m_window->statusBar()->currentMessage().contains(L("Another program")),
             qPrintable(m_window->statusBar()->currentMessage()));
    QVERIFY(m_window->document()->termNames().values().contains(L("Полка-книжная")));
    m_window->grab().save(QStringLiteral(SEMA_SCREENSHOT_DIR "/shared_edit.png"));
    // What the user typed is still there, and Enter applies it.
    QCOMPARE(name->text(), L("Стол-обеденный"));
    QTest::keyClick(name, Qt::Key_Return);
    QTRY_VERIFY(m_window->document()->model().termId(L("Стол-обеденный")).has_value());
}

void TestMainWindow::anotherProgramsEditKeepsTypedNotation()
{
    const QString path = sharedCopy(m_dir, m_modelPath);
    QVERIFY(m_window->loadFile(path).ok());
    m_window->openElement(
        {ElementKind::Term, m_window->document()->model().termId(L("Стул")).value()});
    NotationPane *pane = m_window->editor()->notationPane();
    QTRY_VERIFY(pane->editor()->toPlainText().contains(L("Стул")));
    pane->editor()->moveCursor(QTextCursor::End);
    sematest::typeText(pane->editor(), L(" # черновик"));
    const QString typed = pane->editor()->toPlainText();

    // Another editor changes the same term's description.
    auto other = Database::open(path, Database::Mode::ReadWrite);
    QVERIFY2(other, qPrintable(other.error()));
    Model otherModel(**other, L("Мария"));
    const Id stul = otherModel.termId(L("Стул")).value();
    QVERIFY(otherModel.describeTerm(stul, L("Стул на кухне")));

    QTRY_COMPARE_WITH_TIMEOUT(m_window->document()->model().term(stul)->desc, L("Стул на кухне"),
                              5000);
    QTRY_VERIFY_WITH_TIMEOUT(m_window->statusBar()->currentMessage().contains(L("Another program")),
                             5000);
    QCOMPARE(pane->editor()->toPlainText(), typed);
    QVERIFY2(pane->statusText().contains(L("changed elsewhere")), qPrintable(pane->statusText()));
}

void TestMainWindow::undoOfAnotherProgramsChangeIsRefused()
{
    const QString path = sharedCopy(m_dir, m_modelPath);
    QVERIFY(m_window->loadFile(path).ok());
    Document *doc = m_window->document();
    const Id stol = doc->model().termId(L("Стол")).value();
    QVERIFY(doc->perform(doc->model().renameTerm(stol, L("Стол-переименованный"))));
    QCOMPARE(doc->undoStack()->count(), 1);

    auto other = Database::open(path, Database::Mode::ReadWrite);
    QVERIFY(other);
    Model otherModel(**other, L("Мария"));
    QVERIFY(otherModel.renameTerm(stol, L("Стол-кухонный")));
    QTRY_COMPARE_WITH_TIMEOUT(doc->termName(stol), L("Стол-кухонный"), 5000);

    const MessageBoxReader reader;
    doc->undoStack()->undo();
    QTRY_VERIFY(!reader.shown().isEmpty());
    QVERIFY2(reader.shown().contains(L("Мария")) && reader.shown().contains(L("cannot undo")),
             qPrintable(reader.shown()));
    // Мария's name stands; the refused step has left the stack.
    QCOMPARE(doc->model().term(stol)->name, L("Стол-кухонный"));
    QCOMPARE(doc->undoStack()->count(), 0);
}

// The whole flow: two windows and sema-cli on one model. Each edit is
// seen by the other window; on a server through PostgreSQL's notifications.
void TestMainWindow::twoWindowsAndTheCliShareOneModel()
{
    const QString location = sharedCopy(m_dir, m_modelPath);
    QVERIFY(m_window->loadFile(location).ok());
    MainWindow second;
    second.resize(1280, 800);
    second.show();
    QVERIFY(QTest::qWaitForWindowExposed(&second));
    QVERIFY(second.loadFile(location).ok());
    QVERIFY(!m_window->document()->isReadOnly());
    QVERIFY(!second.document()->isReadOnly());
    const bool server = second.document()->database().isServer();
    QCOMPARE(server, qEnvironmentVariableIsSet("SEMA_TEST_SERVER"));
    std::unique_ptr<QSignalSpy> announced;
    if (server) {
        QVERIFY(m_window->windowTitle().contains(L(" on localhost")));
        announced = std::make_unique<QSignalSpy>(m_window->document()->database().sql().driver(),
                                                 &QSqlDriver::notification);
    }

    // The second window renames a term; the first shows it.
    Document *doc2 = second.document();
    const Id stul = doc2->model().termId(L("Стул")).value();
    QVERIFY(doc2->perform(doc2->model().renameTerm(stul, L("Стул-венский"))));
    QTRY_COMPARE_WITH_TIMEOUT(m_window->document()->termName(stul), L("Стул-венский"), 5000);
    if (server) {
        QVERIFY(!announced->isEmpty());
        QCOMPARE(announced->first().at(1).value<QSqlDriver::NotificationSource>(),
                 QSqlDriver::OtherSource);
    }
    // The first window's own edit reaches the second one.
    Document *doc1 = m_window->document();
    QVERIFY(doc1->perform(doc1->model().describeTerm(stul, L("Гнутый стул"))));
    QTRY_COMPARE_WITH_TIMEOUT(doc2->model().term(stul)->desc, L("Гнутый стул"), 5000);

    // sema-cli, a third client, adds a term: both windows list it.
    QCOMPARE(loadWithCli(m_dir, location, L("Термы:\n  Полка-для-обуви это Мебель \"У двери\"\n")),
             0);
    for (MainWindow *w : {m_window.get(), &second})
        QTRY_VERIFY_WITH_TIMEOUT(names(w->navigator()->page(Navigator::Terms)->proxy(), true)
                                     .contains(L("Полка-для-обуви")),
                                 5000);
    if (server)
        m_window->grab().save(QStringLiteral(SEMA_SCREENSHOT_DIR "/server_two_windows.png"));
}

// Two engineers rename one term: the second, who began typing before the first
// one's rename arrived, is refused with a message naming the first; nothing is
// lost (her name stands, his text stays in the field), and Enter again applies
// his name now that he has seen hers.
void TestMainWindow::renameOnStaleDataIsRefused()
{
    const QString location = sharedCopy(m_dir, m_modelPath);
    QVERIFY(m_window->loadFile(location).ok());
    const Id stul = m_window->document()->model().termId(L("Стул")).value();
    m_window->openElement({ElementKind::Term, stul});
    auto *name = m_window->editor()->findChild<QLineEdit *>(QStringLiteral("termName"));
    QVERIFY(name);
    QTRY_COMPARE(name->text(), L("Стул"));
    name->setFocus();
    name->selectAll();
    sematest::typeText(name, L("Стул-офисный"));

    auto other = Database::open(location, Database::Mode::ReadWrite);
    QVERIFY2(other, qPrintable(other.error()));
    Model maria(**other, L("Мария"));
    const Result<Edit> hers = maria.renameTerm(stul, L("Стул-складной"));
    QVERIFY2(hers, qPrintable(hers.error()));
    QTRY_COMPARE_WITH_TIMEOUT(m_window->document()->termName(stul), L("Стул-складной"), 5000);
    QCOMPARE(name->text(), L("Стул-офисный"));

    QTest::keyClick(name, Qt::Key_Return);
    // The message line of the term's form (every form has one).
    QWidget *form = name;
    while (form && !qobject_cast<ElementForm *>(form))
        form = form->parentWidget();
    QVERIFY(form);
    auto *message = form->findChild<QLabel *>(QStringLiteral("formMessage"));
    QVERIFY(message);
    QTRY_VERIFY(message->isVisible());
    QVERIFY2(message->text().startsWith(L("Cannot make “Rename term Стул-складной to "
                                          "Стул-офисный”: row Terms")) &&
                 message->text().contains(L("changed by Мария")),
             qPrintable(message->text()));
    QCOMPARE(maria.term(stul)->name, L("Стул-складной"));
    QCOMPARE(name->text(), L("Стул-офисный"));
    if (m_window->document()->database().isServer())
        m_window->grab().save(QStringLiteral(SEMA_SCREENSHOT_DIR "/server_stale_rename.png"));

    QTest::keyClick(name, Qt::Key_Return);
    QTRY_COMPARE(maria.term(stul)->name, L("Стул-офисный"));
    QVERIFY(!message->isVisible());
}

// Another program holds the model's write lock: an edit waits for it (up to
// Database::BusyTimeoutMs), and the window of that model says so while it does;
// then the edit is refused as the model being in use, changing nothing.
void TestMainWindow::waitForAnotherWriterIsShown()
{
    const QString location = sharedCopy(m_dir, m_modelPath);
    QVERIFY(m_window->loadFile(location).ok());
    Document *doc = m_window->document();
    const Id stul = doc->model().termId(L("Стул")).value();
    auto other = Database::open(location, Database::Mode::ReadWrite);
    QVERIFY2(other, qPrintable(other.error()));
    QVERIFY((*other)->begin());
    QSignalSpy messages(m_window->statusBar(), &QStatusBar::messageChanged);
    const Result<Edit> waited = doc->model().renameTerm(stul, L("Стул-офисный"));
    (*other)->rollback();
    QVERIFY(!waited);
    QVERIFY2(waited.error().contains(L("in use by another program")), qPrintable(waited.error()));
    bool told = false;
    for (const QList<QVariant> &m : std::as_const(messages))
        told = told || m.value(0).toString() ==
                           L("Waiting: %1 is being written by another program…").arg(doc->path());
    QVERIFY(told);
    QCOMPARE(doc->model().term(stul)->name, L("Стул"));
}

// The text pane on stale data: an Apply is held to the element's whole text as
// the pane printed it, inside the edit's transaction. Refused when another
// editor has changed the element since (here before this window has heard of
// it, and a fact of a group, which leaves the group's own row alone), naming
// her change; nothing is lost, and Apply again applies the text.
void TestMainWindow::notationApplyOnStaleDataIsRefused()
{
    const QString location = sharedCopy(m_dir, m_modelPath);
    QVERIFY(m_window->loadFile(location).ok());
    Document *doc = m_window->document();
    const Id stul = doc->model().termId(L("Стул")).value();
    m_window->openElement({ElementKind::Term, stul});
    NotationPane *pane = m_window->editor()->notationPane();
    QTRY_VERIFY2(pane->editor()->toPlainText().contains(L("  Стул это Мебель\n")),
                 qPrintable(pane->editor()->toPlainText()));
    QString text = pane->editor()->toPlainText();
    text.replace(L("  Стул это Мебель\n"), L("  Стул это Мебель \"Стул из текста\"\n"));
    pane->editor()->setPlainText(text);

    auto other = Database::open(location, Database::Mode::ReadWrite);
    QVERIFY2(other, qPrintable(other.error()));
    Model maria(**other, L("Мария"));
    QVERIFY(maria.describeTerm(stul, L("Стул на кухне")));
    // No event has run: the window has not heard of her edit yet.
    QVERIFY(!pane->apply());
    QVERIFY2(pane->statusText().startsWith(L("Мария changed the element at ")) &&
                 pane->statusText().contains(L("(“Describe term Стул”)")) &&
                 pane->statusText().contains(L("nothing was changed")),
             qPrintable(pane->statusText()));
    QCOMPARE(maria.term(stul)->desc, L("Стул на кухне"));
    QCOMPARE(pane->editor()->toPlainText(), text);
    // Her edit arriving now does not hide the refusal that told of it.
    QTRY_COMPARE_WITH_TIMEOUT(doc->model().term(stul)->desc, L("Стул на кухне"), 5000);
    QTest::qWait(200);
    QVERIFY2(pane->statusText().startsWith(L("Мария changed")), qPrintable(pane->statusText()));
    QVERIFY(pane->apply());
    QCOMPARE(maria.term(stul)->desc, L("Стул из текста"));

    // A group's text covers its facts: she changes one validity, not the group's row.
    const std::optional<Id> guesses = doc->model().groupId(L("Предположения"));
    QVERIFY(guesses);
    m_window->openElement({ElementKind::Group, *guesses});
    QTRY_VERIFY2(pane->editor()->toPlainText().contains(L("Дверь-Х, Открыта) : 70")),
                 qPrintable(pane->editor()->toPlainText()));
    text = pane->editor()->toPlainText();
    text.replace(L("Дверь-Х, Открыта) : 70"), L("Дверь-Х, Открыта) : 75"));
    pane->editor()->setPlainText(text);
    const Membership door = [&] {
        for (const Membership &m : maria.memberships(*guesses))
            if (m.validity == 30)
                return m;
        return Membership{};
    }();
    QVERIFY(door.propId);
    QVERIFY(maria.setValidity(*guesses, door.propId, 35));
    QTRY_VERIFY_WITH_TIMEOUT(pane->statusText().contains(L("changed elsewhere")), 5000);
    QVERIFY(!pane->apply());
    QVERIFY2(pane->statusText().startsWith(L("Мария changed")), qPrintable(pane->statusText()));
    QCOMPARE(maria.validity(*guesses, door.propId), 35);
    if (m_window->document()->database().isServer())
        m_window->grab().save(QStringLiteral(SEMA_SCREENSHOT_DIR "/server_stale_notation.png"));
    QVERIFY(pane->apply());
    QCOMPARE(maria.validity(*guesses, door.propId), 30); // the text was his to apply
}

// The Change History dock: every client's edits with who and when, of the model
// or of the element shown; an old change reverted as a new, undoable edit, and a
// revert of rows changed since refused with whose change it was.
void TestMainWindow::changeHistoryShowsWhoAndReverts()
{
    const QString location = sharedCopy(m_dir, m_modelPath);
    QVERIFY(m_window->loadFile(location).ok());
    Document *doc = m_window->document();
    doc->model().setUser(L("Иван"));
    ChangeHistoryWidget *history = m_window->changeHistory();
    auto *dock = qobject_cast<QDockWidget *>(history->parentWidget());
    QVERIFY(dock);
    dock->show();
    dock->raise();
    const Id stul = doc->model().termId(L("Стул")).value();
    const Id stol = doc->model().termId(L("Стол")).value();
    m_window->openElement({ElementKind::Term, stul});
    QVERIFY(doc->perform(doc->model().renameTerm(stul, L("Стул-офисный"))));

    auto other = Database::open(location, Database::Mode::ReadWrite);
    QVERIFY2(other, qPrintable(other.error()));
    Model maria(**other, L("Мария"));
    QVERIFY(maria.renameTerm(stol, L("Стол-обеденный")));
    // Hers arrives as another client's commit, on top.
    const auto cell = [&](int row, int column) {
        return history->model()->index(row, column).data().toString();
    };
    QTRY_COMPARE_WITH_TIMEOUT(cell(0, ChangeHistoryWidget::UserColumn), L("Мария"), 5000);
    QCOMPARE(cell(0, ChangeHistoryWidget::WhatColumn), L("Rename term Стол to Стол-обеденный"));
    QCOMPARE(cell(1, ChangeHistoryWidget::UserColumn), L("Иван"));
    QCOMPARE(cell(1, ChangeHistoryWidget::WhatColumn), L("Rename term Стул to Стул-офисный"));

    // Only the term shown: his rename; the sample's bulk import names no element.
    history->setElementOnly(true);
    QCOMPARE(history->model()->rowCount(), 1);
    QCOMPARE(cell(0, ChangeHistoryWidget::WhatColumn), L("Rename term Стул to Стул-офисный"));
    QVERIFY(!history->revertAction()->isEnabled());
    history->view()->setCurrentIndex(history->model()->index(0, 0));
    QVERIFY(history->revertAction()->isEnabled());
    if (doc->database().isServer())
        m_window->grab().save(QStringLiteral(SEMA_SCREENSHOT_DIR "/server_change_history.png"));
    history->revertAction()->trigger();
    QCOMPARE(doc->model().term(stul)->name, L("Стул"));
    QCOMPARE(doc->undoStack()->undoText(), L("Revert “Rename term Стул to Стул-офисный”"));
    QTRY_COMPARE(history->model()->rowCount(), 2);
    QCOMPARE(cell(0, ChangeHistoryWidget::WhatColumn),
             L("Revert “Rename term Стул to Стул-офисный”"));
    QTRY_COMPARE_WITH_TIMEOUT(maria.term(stul)->name, L("Стул"), 5000);

    // The rename again: its row has changed since (the revert), so it is refused.
    history->view()->setCurrentIndex(history->model()->index(1, 0));
    const MessageBoxReader reader;
    history->revertAction()->trigger();
    QTRY_VERIFY(!reader.shown().isEmpty());
    QVERIFY2(reader.shown().contains(L("was not reverted")) &&
                 reader.shown().contains(L("changed by Иван")),
             qPrintable(reader.shown()));
    QCOMPARE(doc->model().term(stul)->name, L("Стул"));

    // Undo of the revert is an ordinary undo, and recorded too.
    doc->undoStack()->undo();
    QCOMPARE(doc->model().term(stul)->name, L("Стул-офисный"));
    QTRY_COMPARE(history->model()->rowCount(), 3);
    QCOMPARE(cell(0, ChangeHistoryWidget::WhatColumn),
             L("Undo: Revert “Rename term Стул to Стул-офисный”"));
    history->setElementOnly(false);
    if (!doc->database().isServer())
        m_window->grab().save(QStringLiteral(SEMA_SCREENSHOT_DIR "/change_history.png"));
}
