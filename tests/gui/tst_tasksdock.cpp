// The Tasks dock over a copy of the sample apartment, offscreen: the model's
// seven Tasks run on a worker thread and pass as `sema-cli test` says; an edit
// that breaks a plan turns its task failing with the reason, and undo turns it
// green again; an edit during a run cancels it; activation; the dock in the
// main window, with screenshots in English and Russian.
#include "document.h"
#include "mainwindow.h"
#include "model/model.h"
#include "monitor/tasks.h"
#include "plandebugger.h"
#include "plansetup.h"
#include "reason/world.h"
#include "store/database.h"
#include "tasksdock.h"
#include "threads.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDeadlineTimer>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QMenuBar>
#include <QProgressBar>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardItemModel>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTranslator>
#include <QTreeView>
#include <QUndoStack>

#include <memory>

using namespace sema;
using namespace sema::ui;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

// A Monte Carlo task of 100 runs in a Debug build under load.
constexpr int RunTimeoutMs = 120000;

// The rule only К-книжному-шкафу's one-step plan uses: a move within a room.
const char *const BreakingRule = "Движение-РБ-в_от_до-позиции_";
const char *const BrokenTask = "К-книжному-шкафу";

struct Expected
{
    QString name;
    bool passed = false;
    QString line; // describe()
};

// What the core says of each task of the file as it is now, run on this
// thread over a connection of its own: what the dock must show.
QList<Expected> runOnCore(const QString &path)
{
    QList<Expected> out;
    Result<std::unique_ptr<Database>> db = Database::open(path, Database::Mode::ReadOnly);
    if (!db) {
        qWarning("%s", qPrintable(db.error()));
        return out;
    }
    const Model model(*db.value());
    reason::World world(model);
    for (const Task &task : model.tasks()) {
        const monitor::TaskResult r = monitor::runTask(world, task);
        out.append({task.name, r.passed, monitor::describe(task, r)});
    }
    return out;
}

int taskThreads()
{
    return sematest::threadsNamed("sema-tasks");
}

} // namespace

class TestTasksDock final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();
    void cleanup();

    void runsEveryTaskLikeTheCore();
    void breakingEditFailsAndUndoPasses();
    void editsInQuickSuccession();
    void editDuringRunCancelsIt();
    void resultsQueuedBeforeAnEditAreDropped();
    void manualRunsWhenAutomaticIsOff();
    void activation();
    void mainWindowDock();
    void screenshots();

private:
    // Waits for the run in progress (or the one the debounce will start) to end.
    void waitForRun();
    QList<Expected> shown() const;
    Status deleteRule(const char *name);
    QString copyOfSample(const QString &name);

    QTemporaryDir m_dir;
    QList<Expected> m_baseline; // the sample's, run by the core
    QString m_path;
    std::unique_ptr<Document> m_document;
    std::unique_ptr<TasksWidget> m_widget;
    int m_copies = 0;
};

void TestTasksDock::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("SemaTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_tasksdock"));
    QVERIFY(m_dir.isValid());
    // Settings of this run only: the auto-run toggle and the window's layout.
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_dir.path());
    QSettings().clear();

    m_baseline = runOnCore(copyOfSample(QStringLiteral("baseline.db")));
    QCOMPARE(m_baseline.size(), 7);
    for (const Expected &e : std::as_const(m_baseline))
        QVERIFY2(e.passed, qPrintable(e.name + QStringLiteral(": ") + e.line));
}

QString TestTasksDock::copyOfSample(const QString &name)
{
    const QString path = m_dir.filePath(name);
    QFile::remove(path);
    if (!QFile::copy(QStringLiteral(SEMA_SAMPLE_DB), path))
        qWarning("cannot copy the sample to %s", qPrintable(path));
    QFile(path).setPermissions(QFile::ReadOwner | QFile::WriteOwner);
    return path;
}

void TestTasksDock::init()
{
    QSettings().remove(QStringLiteral("tasks/runAutomatically"));
    // A fresh copy for each test: one's edits never reach the next.
    m_path = copyOfSample(QStringLiteral("apartment-%1.db").arg(++m_copies));
    Result<std::unique_ptr<Document>> doc = Document::open(m_path);
    QVERIFY2(doc.ok(), qPrintable(doc.error()));
    m_document = std::move(doc).value();
    QVERIFY(!m_document->isReadOnly());
    m_widget = std::make_unique<TasksWidget>();
    m_widget->resize(1000, 300);
    m_widget->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_widget.get()));
}

void TestTasksDock::cleanup()
{
    m_widget.reset(); // joins its workers
    m_document.reset();
    // QThread::wait() returns when the run is over; the native thread is
    // detached and may take a moment more to leave /proc.
    QTRY_COMPARE_WITH_TIMEOUT(taskThreads(), 0, 2000);
}

void TestTasksDock::waitForRun()
{
    QTRY_VERIFY_WITH_TIMEOUT(!m_widget->isRunning() && m_widget->workerCount() == 0 &&
                                 !m_widget->progressBar()->isVisible() && !shown().isEmpty() &&
                                 shown().first().line.size() > 0,
                             RunTimeoutMs);
}

QList<Expected> TestTasksDock::shown() const
{
    QList<Expected> out;
    const QStandardItemModel *m = m_widget->model();
    for (int r = 0; r < m->rowCount(); ++r) {
        const auto state = TasksWidget::State(m->item(r)->data(TasksWidget::StateRole).toInt());
        out.append(
            {m->item(r, TasksWidget::TaskColumn)->text(), state == TasksWidget::State::Passed,
             state == TasksWidget::State::NotRun ? QString()
                                                 : m->item(r, TasksWidget::ResultColumn)->text()});
    }
    return out;
}

Status TestTasksDock::deleteRule(const char *name)
{
    const std::optional<Id> rule = m_document->model().ruleId(L(name));
    if (!rule)
        return Error{L("no rule ") + L(name)};
    return m_document->perform(m_document->model().deleteRule(*rule));
}

void TestTasksDock::runsEveryTaskLikeTheCore()
{
    QVERIFY(m_widget->runsAutomatically()); // the default
    QSignalSpy counts(m_widget.get(), &TasksWidget::countsChanged);
    QSignalSpy finished(m_widget.get(), &TasksWidget::runFinished);
    m_widget->setDocument(m_document.get());
    // The list at once, in the model's order, not run yet; the run has started.
    QCOMPARE(m_widget->model()->rowCount(), 7);
    QCOMPARE(m_widget->model()->item(0)->text(), m_baseline.first().name);
    QCOMPARE(m_widget->model()->item(0)->data(TasksWidget::StateRole).toInt(),
             int(TasksWidget::State::NotRun));
    QVERIFY(m_widget->isRunning());
    QVERIFY(m_widget->progressBar()->isVisible());

    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 1, RunTimeoutMs);
    QCOMPARE(finished.first().first().toBool(), true);
    waitForRun();
    const QList<Expected> rows = shown();
    QCOMPARE(rows.size(), m_baseline.size());
    for (int i = 0; i < rows.size(); ++i) {
        QCOMPARE(rows[i].name, m_baseline[i].name);
        QCOMPARE(rows[i].passed, true);
        QCOMPARE(rows[i].line, m_baseline[i].line);
        QVERIFY(!m_widget->model()->item(i)->data(TasksWidget::StaleRole).toBool());
        QVERIFY(!m_widget->model()->item(i, TasksWidget::TimeColumn)->text().isEmpty());
    }
    QCOMPARE(m_widget->summaryLabel()->text(), monitor::tally(7, 0));
    QCOMPARE(m_widget->passedCount(), 7);
    QCOMPARE(m_widget->failedCount(), 0);
    QVERIFY(!counts.isEmpty());
    QCOMPARE(counts.last().at(0).toInt(), 7);
    QCOMPARE(counts.last().at(1).toInt(), 0);
    QCOMPARE(m_widget->cancelledRuns(), 0);
}

void TestTasksDock::breakingEditFailsAndUndoPasses()
{
    QSignalSpy finished(m_widget.get(), &TasksWidget::runFinished);
    m_widget->setDocument(m_document.get());
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 1, RunTimeoutMs);

    const Status s = deleteRule(BreakingRule);
    QVERIFY2(s.ok(), qPrintable(s.error()));
    // At once: every result is from before the edit, shown greyed until replaced.
    QVERIFY(!m_widget->isRunning());
    for (int r = 0; r < m_widget->model()->rowCount(); ++r)
        QVERIFY(m_widget->model()->item(r)->data(TasksWidget::StaleRole).toBool());
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 2, RunTimeoutMs);
    waitForRun();

    const QList<Expected> broken = runOnCore(m_path);
    QCOMPARE(shown().size(), broken.size());
    int failed = 0;
    for (int i = 0; i < broken.size(); ++i) {
        QCOMPARE(shown()[i].name, broken[i].name);
        QCOMPARE(shown()[i].passed, broken[i].passed);
        QCOMPARE(shown()[i].line, broken[i].line);
        if (!broken[i].passed) {
            ++failed;
            QCOMPARE(broken[i].name, L(BrokenTask));
            // describe() gives the reason after the result.
            QVERIFY2(broken[i].line.contains(QStringLiteral(" — ")), qPrintable(broken[i].line));
            QCOMPARE(m_widget->model()->item(i)->data(TasksWidget::StateRole).toInt(),
                     int(TasksWidget::State::Failed));
        }
    }
    QCOMPARE(failed, 1);
    QCOMPARE(m_widget->failedCount(), 1);
    QCOMPARE(m_widget->summaryLabel()->text(), monitor::tally(6, 1));

    QSignalSpy counts(m_widget.get(), &TasksWidget::countsChanged);
    m_document->undoStack()->undo();
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 3, RunTimeoutMs);
    waitForRun();
    for (int i = 0; i < m_baseline.size(); ++i) {
        QCOMPARE(shown()[i].passed, true);
        QCOMPARE(shown()[i].line, m_baseline[i].line);
    }
    QCOMPARE(counts.last().at(0).toInt(), 7);
    QCOMPARE(counts.last().at(1).toInt(), 0);
}

void TestTasksDock::editsInQuickSuccession()
{
    QSignalSpy started(m_widget.get(), &TasksWidget::runStarted);
    QSignalSpy finished(m_widget.get(), &TasksWidget::runFinished);
    m_widget->setDocument(m_document.get());
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 1, RunTimeoutMs);
    QCOMPARE(started.size(), 1);

    // Two edits with no event between them (a burst): one run, after both.
    QVERIFY(deleteRule(BreakingRule).ok());
    m_document->undoStack()->undo();
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 2, RunTimeoutMs);
    QCOMPARE(started.size(), 2);
    QCOMPARE(m_widget->cancelledRuns(), 0);
    waitForRun();
    for (const Expected &e : shown())
        QVERIFY2(e.passed, qPrintable(e.name + QStringLiteral(": ") + e.line));
}

void TestTasksDock::editDuringRunCancelsIt()
{
    QSignalSpy finished(m_widget.get(), &TasksWidget::runFinished);
    m_widget->setDocument(m_document.get());
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 1, RunTimeoutMs);

    // The rule goes; the run that this starts is hardly begun when the undo
    // brings it back: that run is stale and must be cancelled, and its results
    // (К-книжному-шкафу failing) never shown.
    QSignalSpy started(m_widget.get(), &TasksWidget::runStarted);
    bool undone = false;
    const QMetaObject::Connection undo =
        connect(m_widget.get(), &TasksWidget::runStarted, this, [&] {
            if (undone)
                return;
            undone = true;
            QVERIFY(m_widget->isRunning());
            QCOMPARE(m_widget->workerCount(), 1);
            m_document->undoStack()->undo();
            QVERIFY(!m_widget->isRunning());
        });
    QVERIFY(deleteRule(BreakingRule).ok());
    QSignalSpy counts(m_widget.get(), &TasksWidget::countsChanged);
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 2, RunTimeoutMs);
    disconnect(undo);
    QVERIFY(undone);
    QCOMPARE(started.size(), 2); // the cancelled one, and the one after the undo
    QCOMPARE(m_widget->cancelledRuns(), 1);
    waitForRun();
    for (int i = 0; i < m_baseline.size(); ++i) {
        QCOMPARE(shown()[i].passed, true);
        QCOMPARE(shown()[i].line, m_baseline[i].line);
    }
    // The failing result of the cancelled run never reached the counts.
    for (const QList<QVariant> &c : std::as_const(counts))
        QCOMPARE(c.at(1).toInt(), 0);
}

void TestTasksDock::resultsQueuedBeforeAnEditAreDropped()
{
    QSignalSpy finished(m_widget.get(), &TasksWidget::runFinished);
    m_widget->setDocument(m_document.get());
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 1, RunTimeoutMs);

    // The run after the rule goes ends on its thread, every result posted but
    // none delivered (this thread takes no events meanwhile); then the undo:
    // those results are stale, and К-книжному-шкафу never shows failing.
    bool undone = false;
    const QMetaObject::Connection undo =
        connect(m_widget.get(), &TasksWidget::runStarted, this, [&] {
            if (undone)
                return;
            undone = true;
            // The worker names itself once it runs, so a thread that has just
            // started may not be counted yet: wait for none to be seen for 500 ms.
            QDeadlineTimer deadline(RunTimeoutMs);
            QElapsedTimer quiet;
            quiet.start();
            while (!deadline.hasExpired() && quiet.elapsed() < 500) {
                if (taskThreads() > 0)
                    quiet.restart();
                QThread::msleep(10);
            }
            QCOMPARE(taskThreads(), 0);
            QVERIFY(m_widget->isRunning()); // as far as the widget knows
            m_document->undoStack()->undo();
        });
    QSignalSpy counts(m_widget.get(), &TasksWidget::countsChanged);
    QVERIFY(deleteRule(BreakingRule).ok());
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 2, RunTimeoutMs);
    disconnect(undo);
    QVERIFY(undone);
    QCOMPARE(m_widget->cancelledRuns(), 1);
    waitForRun();
    QCOMPARE(m_widget->passedCount(), 7);
    for (const QList<QVariant> &c : std::as_const(counts))
        QCOMPARE(c.at(1).toInt(), 0);
}

void TestTasksDock::manualRunsWhenAutomaticIsOff()
{
    m_widget->setRunsAutomatically(false);
    QCOMPARE(QSettings().value(QStringLiteral("tasks/runAutomatically")).toBool(), false);
    QVERIFY(!TasksWidget().runsAutomatically()); // remembered
    QSignalSpy started(m_widget.get(), &TasksWidget::runStarted);
    QSignalSpy finished(m_widget.get(), &TasksWidget::runFinished);
    m_widget->setDocument(m_document.get());
    QVERIFY(!m_widget->isRunning());
    QCOMPARE(m_widget->model()->rowCount(), 7);
    QCOMPARE(m_widget->summaryLabel()->text(), TasksWidget::tr("Not run yet"));

    QVERIFY(m_widget->runAction()->isEnabled());
    m_widget->runAction()->trigger();
    QVERIFY(m_widget->isRunning());
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 1, RunTimeoutMs);
    QCOMPARE(m_widget->passedCount(), 7);

    // An edit greys the results and says they are out of date, and starts nothing.
    QVERIFY(deleteRule(BreakingRule).ok());
    QTest::qWait(2 * TasksWidget::DebounceMs);
    QVERIFY(!m_widget->isRunning());
    QCOMPARE(started.size(), 1);
    QVERIFY(m_widget->model()->item(0)->data(TasksWidget::StaleRole).toBool());
    QVERIFY2(
        m_widget->summaryLabel()->text().startsWith(monitor::tally(7, 0) + QStringLiteral(" · ")),
        qPrintable(m_widget->summaryLabel()->text()));
    // Turning it on brings the results up to date.
    m_widget->autoRunBox()->click();
    QVERIFY(m_widget->runsAutomatically());
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 2, RunTimeoutMs);
    QCOMPARE(m_widget->failedCount(), 1);
}

void TestTasksDock::activation()
{
    QSignalSpy finished(m_widget.get(), &TasksWidget::runFinished);
    m_widget->setDocument(m_document.get());
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 1, RunTimeoutMs);
    QSignalSpy activated(m_widget.get(), &TasksWidget::taskActivated);
    const Id task = *m_document->model().taskId(L("На-балкон-нельзя"));
    const int row = m_widget->rowOf(task);
    QVERIFY(row > 0);
    QTreeView *view = m_widget->view();
    view->setFocus();
    view->setCurrentIndex(m_widget->model()->index(row, TasksWidget::ResultColumn));
    QTest::keyClick(view, Qt::Key_Return);
    QCOMPARE(activated.size(), 1);
    QCOMPARE(activated.first().first().value<Id>(), task);

    // Closing the model empties the list and disables the action.
    m_widget->setDocument(nullptr);
    QCOMPARE(m_widget->model()->rowCount(), 0);
    QVERIFY(!m_widget->runAction()->isEnabled());
}

void TestTasksDock::mainWindowDock()
{
    m_widget.reset();
    m_document.reset();
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.loadFile(m_path).ok());
    auto *dock = w.findChild<QDockWidget *>(QStringLiteral("tasksDock"));
    QVERIFY(dock);
    QCOMPARE(dock->widget(), w.tasks());
    QCOMPARE(dock->windowTitle(), MainWindow::tr("Tasks"));
    auto *problems = w.findChild<QDockWidget *>(QStringLiteral("problemsDock"));
    QVERIFY(w.tabifiedDockWidgets(problems).contains(dock));
    QCOMPARE(w.dockWidgetArea(dock), Qt::BottomDockWidgetArea);
    QCOMPARE(w.tasks()->runAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_T));
    bool inMenu = false;
    for (QAction *menu : w.menuBar()->actions())
        if (menu->menu() && menu->menu()->actions().contains(w.tasks()->runAction()))
            inMenu = true;
    QVERIFY(inMenu);

    QSignalSpy finished(w.tasks(), &TasksWidget::runFinished);
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 1, RunTimeoutMs);
    const QList<QLabel *> counts = w.statusBar()->findChildren<QLabel *>();
    auto failing = [&] {
        for (const QLabel *l : std::as_const(counts))
            if (l->text() == MainWindow::tr("%n task(s) failing", nullptr, 1))
                return true;
        return false;
    };
    QVERIFY(!failing());
    const Id rule = *w.document()->model().ruleId(L(BreakingRule));
    QVERIFY(w.document()->perform(w.document()->model().deleteRule(rule)).ok());
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 2, RunTimeoutMs);
    QVERIFY(failing());

    const Id task = *w.document()->model().taskId(L(BrokenTask));
    Q_EMIT w.tasks()->view()->activated(
        w.tasks()->model()->index(w.tasks()->rowOf(task), TasksWidget::TaskColumn));
    QCOMPARE(w.currentElement(), (ElementRef{ElementKind::Task, task}));
    // A failing task also opens in the plan debugger, planning for it.
    QVERIFY(w.planDebugger()->isVisible());
    QCOMPARE(w.planDebugger()->setup()->task(), task);
    QTRY_VERIFY_WITH_TIMEOUT(w.planDebugger()->report().has_value(), RunTimeoutMs);
    w.closeFile();
    QCOMPARE(w.tasks()->model()->rowCount(), 0);
    QVERIFY(!failing());
}

void TestTasksDock::screenshots()
{
    m_widget.reset();
    m_document.reset();
    const QString dir = QStringLiteral(SEMA_SCREENSHOT_DIR);
    auto shoot = [&](const QString &name) {
        auto w = std::make_unique<MainWindow>();
        w->resize(1280, 800);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        QVERIFY(w->loadFile(copyOfSample(name + QStringLiteral(".db"))).ok());
        auto *dock = w->findChild<QDockWidget *>(QStringLiteral("tasksDock"));
        dock->raise();
        QSignalSpy finished(w->tasks(), &TasksWidget::runFinished);
        QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 1, RunTimeoutMs);
        // A failing task among the passing ones, opened from the dock.
        const Id rule = *w->document()->model().ruleId(L(BreakingRule));
        QVERIFY(w->document()->perform(w->document()->model().deleteRule(rule)).ok());
        QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 2, RunTimeoutMs);
        const Id task = *w->document()->model().taskId(L(BrokenTask));
        const QModelIndex row =
            w->tasks()->model()->index(w->tasks()->rowOf(task), TasksWidget::TaskColumn);
        w->tasks()->view()->setCurrentIndex(row);
        Q_EMIT w->tasks()->view()->activated(row);
        QApplication::processEvents();
        const QString file = dir + QLatin1Char('/') + name + QStringLiteral(".png");
        QVERIFY2(w->grab().save(file), qPrintable(file));
        qInfo("screenshot: %s", qPrintable(file));
        // Out of date: runs are manual, and the rule is back.
        w->tasks()->setRunsAutomatically(false);
        w->document()->undoStack()->undo();
        QVERIFY(w->tasks()->model()->item(0)->data(TasksWidget::StaleRole).toBool());
        QApplication::processEvents();
        const QString stale = dir + QLatin1Char('/') + name + QStringLiteral("_stale.png");
        QVERIFY2(dock->grab().save(stale), qPrintable(stale));
        qInfo("screenshot: %s", qPrintable(stale));
        w->tasks()->setRunsAutomatically(true);
    };
    shoot(QStringLiteral("tasksdock"));

    QTranslator ru;
    if (!ru.load(QStringLiteral(SEMA_QM_DIR "/sema_ru.qm")))
        QSKIP("sema_ru.qm is not built");
    QApplication::installTranslator(&ru);
    shoot(QStringLiteral("tasksdock_ru"));
    QApplication::removeTranslator(&ru);
}

QTEST_MAIN(TestTasksDock)
#include "tst_tasksdock.moc"
