// The plan debugger over the sample apartment, offscreen: plan a task, the
// plan's graph and a click on it, the planning graph with mutexes, the state
// explorer, saving the plan as a Script and undoing it, screenshots in both
// languages.
#include "document.h"
#include "mainwindow.h"
#include "plandebugger.h"
#include "plansetup.h"
#include "simulationdata.h"
#include "simulationview.h"
#include "stateexplorer.h"
#include "svggraphview.h"
#include "whynotview.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QPlainTextEdit>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>
#include <QTreeWidget>
#include <QUndoStack>

using namespace sema;
using namespace sema::ui;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

} // namespace

class TestPlanDebugger : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_path;
    std::unique_ptr<MainWindow> m_window;

    PlanDebugger *debugger() const { return m_window->planDebugger(); }
    Id taskId(const char *name) const
    {
        return m_window->document()->model().taskId(L(name)).value_or(0);
    }
    bool planTask(const char *name)
    {
        QSignalSpy finished(debugger(), &PlanDebugger::planFinished);
        m_window->showPlanDebugger(taskId(name));
        return finished.wait(30000) && !debugger()->isPlanning();
    }
    void shoot(QWidget *w, const QString &name)
    {
        QApplication::processEvents();
        const QString file = QStringLiteral(SEMA_SCREENSHOT_DIR "/") + name;
        QVERIFY2(w->grab().save(file), qPrintable(file));
        qInfo("screenshot: %s", qPrintable(file));
    }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_dir.path());
        m_path = m_dir.filePath(L("квартира.db")); // a Cyrillic path
    }
    void init()
    {
        // Each test on the sample as shipped: no test sees another's edits.
        for (const char *suffix : {"", "-wal", "-shm"})
            QFile::remove(m_path + QLatin1String(suffix));
        QVERIFY(QFile::copy(QStringLiteral(SEMA_SAMPLE_DB), m_path));
        QFile::setPermissions(m_path, QFile::ReadOwner | QFile::WriteOwner);
        m_window = std::make_unique<MainWindow>();
        m_window->show();
        QVERIFY(m_window->loadFile(m_path).ok());
    }
    void cleanup() { m_window.reset(); }

    void planATask();
    void planGraphOpensElements();
    void planningGraphWithMutexes();
    void editsWhilePlanningMakeThePlanStale();
    void noPlanSaysWhy();
    void whyNotForABlockedDoor();
    void simulateToAReplan();
    void handMadeGoalAndCancel();
    void stateExplorerSteps();
    void saveAsScriptAndUndo();
    void saveAsTask();
    void aNewUsersStory();
    void screenshots();
};

void TestPlanDebugger::planATask()
{
    QVERIFY(planTask("В-кабинет-вечером"));
    PlanDebugger *d = debugger();
    QVERIFY(d->isVisible());
    QVERIFY(d->report() && d->report()->found());
    // The context and goal came from the task.
    QCOMPARE(d->setup()->context().size(), 3);
    QCOMPARE(d->setup()->goalList()->count(), 1);
    // The plan in the paper's notation, with its control facts marked.
    const QString text = d->planText()->toPlainText();
    QVERIFY2(text.startsWith(L("План: В-кабинет-вечером")), qPrintable(text));
    QVERIFY2(text.contains(L("*")), qPrintable(text));
    QVERIFY2(text.contains(L("Открывание-двери_")), qPrintable(text));
    const int length = d->report()->length;
    QVERIFY(length > 0);
    QVERIFY2(d->statusLabel()->text().contains(QString::number(d->report()->validity)),
             qPrintable(d->statusLabel()->text()));
    QVERIFY2(d->statusLabel()->text().contains(QStringLiteral("%1 step").arg(length)),
             qPrintable(d->statusLabel()->text()));
    // Copy puts the same text on the clipboard.
    d->copyPlan();
    QCOMPARE(QApplication::clipboard()->text(), text);
}

void TestPlanDebugger::planGraphOpensElements()
{
    QVERIFY(planTask("В-кабинет-вечером"));
    PlanDebugger *d = debugger();
    d->tabs()->setCurrentIndex(PlanDebugger::PlanGraphTab);
    SvgGraphView *view = d->planGraphView();
    QVERIFY(view->hasGraph());
    // Ctrl+= zooms the graph that has the focus (each view has its own keys).
    view->setFocus();
    const qreal fitted = view->zoom();
    QTest::keyClick(view, Qt::Key_Equal, Qt::ControlModifier);
    QVERIFY(view->zoom() > fitted);
    // Clicking the first step opens its rule in the editor.
    QSignalSpy opened(d, &PlanDebugger::openRequested);
    view->fitToView();
    QApplication::processEvents();
    const QRectF step = view->nodeRect(QStringLiteral("step-1"));
    QVERIFY(!step.isEmpty());
    const QPoint at = view->mapFromScene(step.center());
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at);
    QCOMPARE(opened.size(), 1);
    QCOMPARE(m_window->currentElement().kind, ElementKind::Rule);
    QCOMPARE(m_window->currentElement().id, d->report()->steps[0].rule);
    // A group node opens the group.
    const QString group =
        QStringLiteral("group-%1").arg(*m_window->document()->model().groupId(L("Вечер")));
    const QRectF g = view->nodeRect(group);
    QVERIFY2(!g.isEmpty(), qPrintable(group));
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(g.center()));
    QCOMPARE(m_window->currentElement().kind, ElementKind::Group);
    // A step's menu opens its terms and asks "Why not?" of its binding.
    std::unique_ptr<QMenu> menu(d->nodeMenu(QStringLiteral("step-1"), false, d));
    QVERIFY(menu);
    QStringList texts;
    for (QAction *a : menu->actions())
        texts << a->text();
    const QString first = m_window->document()->termName(d->report()->steps[0].terms[0]);
    QVERIFY2(texts.contains(L("Open term ") + first), qPrintable(texts.join(L("; "))));
    menu->actions()[1]->trigger(); // Why Not? for the step
    QCOMPARE(d->tabs()->currentIndex(), int(PlanDebugger::WhyNotTab));
    QVERIFY2(d->whyNot()->resultLines().value(0).contains(L("applies")),
             qPrintable(d->whyNot()->resultLines().join(L("\n"))));
    QVERIFY(!d->nodeMenu(QStringLiteral("goal"), false, d));
}

void TestPlanDebugger::planningGraphWithMutexes()
{
    QVERIFY(planTask("В-кабинет-вечером"));
    PlanDebugger *d = debugger();
    d->tabs()->setCurrentIndex(PlanDebugger::PlanningGraphTab);
    QVERIFY(d->planningGraphView()->hasGraph());
    const QByteArray plain = d->planningGraphView()->svg();
    QVERIFY(plain.contains("the goals first appear"));
    d->mutexBox()->setChecked(true);
    QVERIFY(d->planningGraphView()->svg() != plain);
    QVERIFY(d->planningGraphView()->svg().contains("#c0392b"));
}

void TestPlanDebugger::editsWhilePlanningMakeThePlanStale()
{
    QVERIFY(planTask("В-кабинет-вечером"));
    PlanDebugger *d = debugger();
    Document *doc = m_window->document();
    // An edit made while it plans: the plan that comes is of the model before it.
    QSignalSpy finished(d, &PlanDebugger::planFinished);
    d->plan();
    const Model &m = doc->model();
    const Id door = *m.termId(L("Дверь-кабинета"));
    const Id open =
        *m.findProp(*m.predicateId(L("_НАХОДИТСЯ-В-СОСТОЯНИИ_")), {door, *m.termId(L("Открыта"))});
    QVERIFY(doc->perform(doc->model().setValidity(*m.groupId(L("Вечер")), open, 40)).ok());
    QVERIFY(finished.wait(30000));
    QTRY_VERIFY(d->statusLabel()->text().contains(L("model changed")));
    QVERIFY(!d->saveScriptAction()->isEnabled());
    // Saving a Script is an edit, but not one that makes the plan stale.
    QVERIFY(finished.size() == 1);
    d->plan();
    QVERIFY(finished.wait(30000));
    QVERIFY(d->saveAsScript(L("План-1")).ok());
    QApplication::processEvents();
    QTRY_VERIFY(d->setup()->taskCombo()->count() > 0);
    QVERIFY(!d->statusLabel()->text().contains(L("model changed")));
    QVERIFY(d->saveScriptAction()->isEnabled());
    // The task deleted: the plan is no longer named after it.
    QVERIFY(doc->perform(doc->model().deleteTask(taskId("В-кабинет-вечером"))).ok());
    QTRY_COMPARE(d->setup()->task(), Id(0));
    QVERIFY(d->setup()->planName().isEmpty());
}

void TestPlanDebugger::noPlanSaysWhy()
{
    QVERIFY(planTask("На-балкон-нельзя"));
    PlanDebugger *d = debugger();
    QVERIFY(d->report() && !d->report()->found());
    QVERIFY2(d->statusLabel()->text().startsWith(L("No plan")),
             qPrintable(d->statusLabel()->text()));
    QVERIFY(!d->saveScriptAction()->isEnabled());
    QVERIFY(!d->saveAsScript().ok());
    // The Why Not? tab was filled at once: the goal can never hold, and why.
    const QStringList lines = d->whyNot()->resultLines();
    QVERIFY2(!lines.isEmpty() && lines[0].contains(L("unreachable")),
             qPrintable(lines.join(L("\n"))));
    QVERIFY2(lines.join(L("\n")).contains(L("Дверь-балконная")), qPrintable(lines.join(L("\n"))));
}

void TestPlanDebugger::whyNotForABlockedDoor()
{
    // In the evening the study's door is open only as an assumption of 30:
    // passing it needs 50.
    QVERIFY(planTask("В-кабинет-вечером"));
    PlanDebugger *d = debugger();
    d->tabs()->setCurrentIndex(PlanDebugger::WhyNotTab);
    const Model &m = m_window->document()->model();
    const Id rule = *m.ruleId(L("Движение-РБ-из_в_через_"));
    const Id door = *m.termId(L("Дверь-кабинета"));
    const std::optional<Rule> r = m.rule(rule);
    QList<Id> pins(r->params.size(), 0);
    pins.back() = door; // ?z, the door
    QVERIFY(d->whyNot()->explainRule(rule, pins));
    const QString lines = d->whyNot()->resultLines().join(L("\n"));
    QVERIFY2(lines.contains(L("below the threshold: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кабинета, "
                              "Открыта) has validity 30 < threshold 50")),
             qPrintable(lines));
    QVERIFY2(d->whyNot()->summaryLabel()->text().contains(L("none")),
             qPrintable(d->whyNot()->summaryLabel()->text()));
    // A window pinned as the door does not fit the parameter's type.
    pins.back() = *m.termId(L("Окно-спальни"));
    QVERIFY(d->whyNot()->explainRule(rule, pins));
    QVERIFY2(d->whyNot()->resultLines().join(L("\n")).contains(L("type mismatch")),
             qPrintable(d->whyNot()->resultLines().join(L("\n"))));
    // Double-clicking a verdict opens the fact's prop (in its group).
    QTreeWidget *tree = d->whyNot()->resultTree();
    QTreeWidgetItem *first = tree->topLevelItem(0);
    QVERIFY(first);
    QSignalSpy opened(d, &PlanDebugger::openRequested);
    Q_EMIT tree->itemActivated(first, 0);
    QCOMPARE(opened.size(), 1);
    QCOMPARE(m_window->currentElement().kind, ElementKind::Rule);
}

void TestPlanDebugger::simulateToAReplan()
{
    QVERIFY(planTask("Из-кабинета-на-кухню-на-сквозняке"));
    PlanDebugger *d = debugger();
    d->tabs()->setCurrentIndex(PlanDebugger::SimulationTab);
    SimulationView *sim = d->simulation();
    QVERIFY(sim->hasRequest());
    sim->seedSpin()->setValue(6);
    QSignalSpy finished(sim, &SimulationView::runFinished);
    sim->runAction()->trigger();
    QVERIFY(finished.wait(30000));
    sim->runToEnd();
    const sim::Run *run = sim->currentRun();
    QVERIFY(run);
    QVERIFY(run->reached());
    QCOMPARE(run->replans, 1);
    QCOMPARE(run->plans.size(), 2);
}

void TestPlanDebugger::handMadeGoalAndCancel()
{
    m_window->showPlanDebugger();
    PlanDebugger *d = debugger();
    PlanSetup *setup = d->setup();
    QCOMPARE(setup->goalList()->count(), 0);
    // Nothing to plan for yet.
    d->plan();
    QVERIFY(!d->isPlanning());
    QVERIFY(d->statusLabel()->text().contains(L("goal")));
    // The draught task's context checked by hand, and its goal added.
    const Model &m = m_window->document()->model();
    const std::optional<Task> t = m.task(taskId("Из-кабинета-на-кухню-на-сквозняке"));
    QVERIFY(t);
    setup->setContext(t->context);
    QCOMPARE(setup->context(), t->context);
    const std::optional<Prop> goal = m.prop(t->goal[0]);
    setup->addGoal({goal->predicateId, goal->terms});
    setup->addGoal({goal->predicateId, goal->terms}); // once only
    QCOMPARE(setup->goalList()->count(), 1);
    // Plan, then cancel at once: the window says so and is ready again.
    d->plan();
    QVERIFY(d->isPlanning());
    QVERIFY(d->cancelAction()->isEnabled());
    d->cancel();
    QVERIFY(!d->isPlanning());
    QVERIFY(d->planAction()->isEnabled());
    QSignalSpy finished(d, &PlanDebugger::planFinished);
    d->planAction()->trigger();
    QVERIFY(finished.wait(30000));
    QVERIFY(d->report()->found());
    // Reordering the context (Alt+Down on the first checked group) changes it.
    setup->contextList()->setCurrentRow(0);
    QTest::keyClick(setup->contextList(), Qt::Key_Down, Qt::AltModifier);
    QCOMPARE(setup->context().value(1), t->context.value(0));
    // Delete removes the selected goal.
    setup->goalList()->setCurrentRow(0);
    QTest::keyClick(setup->goalList(), Qt::Key_Delete);
    QCOMPARE(setup->goals().size(), 0);
}

void TestPlanDebugger::stateExplorerSteps()
{
    QVERIFY(planTask("В-кабинет-вечером"));
    PlanDebugger *d = debugger();
    d->tabs()->setCurrentIndex(PlanDebugger::StateTab);
    StateExplorer *x = d->stateExplorer();
    QTRY_VERIFY(x->stateTree()->topLevelItemCount() > 0);
    const QStringList start = x->stateTexts();
    QVERIFY(start.contains(L("РБ-НАХОДИТСЯ-НА_(Док-станция)")) ||
            start.join(L(";")).contains(L("Док")));
    QVERIFY(x->applicableTree()->topLevelItemCount() > 0);
    // The plan's first step, by hand (F11): the state changes and the path says so.
    x->stateTree()->setFocus();
    QTest::keyClick(x->stateTree(), Qt::Key_F11);
    QTRY_COMPARE(x->depth(), 1); // a button's shortcut clicks it animated, a moment later
    QCOMPARE(x->pathList()->count(), 1);
    QVERIFY(x->stateTexts() != start);
    // Some row is highlighted as changed.
    bool highlighted = false;
    for (int i = 0; i < x->stateTree()->topLevelItemCount(); ++i)
        highlighted |= x->stateTree()->topLevelItem(i)->background(0).style() != Qt::NoBrush;
    QVERIFY(highlighted);
    QTest::keyClick(x->stateTree(), Qt::Key_Backspace, Qt::AltModifier);
    QTRY_COMPARE(x->depth(), 0);
    QCOMPARE(x->stateTexts(), start);
    QVERIFY(!x->back());
    // Applying an applicable binding from the list (row 0 of what applies).
    QVERIFY(x->applyRow(0));
    QCOMPARE(x->depth(), 1);
}

void TestPlanDebugger::saveAsScriptAndUndo()
{
    QVERIFY(planTask("В-кабинет-вечером"));
    PlanDebugger *d = debugger();
    Document *doc = m_window->document();
    const int scripts = int(doc->model().scripts().size());
    const QString name = L("План-из-отладчика");
    QVERIFY2(d->saveAsScript(name).ok(), "save");
    const std::optional<Id> id = doc->model().scriptId(name);
    QVERIFY(id);
    const std::optional<Script> s = doc->model().script(*id);
    QCOMPARE(int(s->steps.size()), d->report()->length);
    QCOMPARE(int(doc->model().scripts().size()), scripts + 1);
    // The same name again is refused, and nothing changes.
    QVERIFY(!d->saveAsScript(name).ok());
    QCOMPARE(int(doc->model().scripts().size()), scripts + 1);
    // One edit: one undo takes it away.
    QVERIFY(doc->undoStack()->canUndo());
    doc->undoStack()->undo();
    QVERIFY(!doc->model().scriptId(name));
    QCOMPARE(int(doc->model().scripts().size()), scripts);
}

void TestPlanDebugger::saveAsTask()
{
    QVERIFY(planTask("В-кабинет-вечером"));
    PlanDebugger *d = debugger();
    Document *doc = m_window->document();
    QVERIFY(d->saveAsTask(L("Задача-из-отладчика")).ok());
    const std::optional<Id> id = doc->model().taskId(L("Задача-из-отладчика"));
    QVERIFY(id);
    const Task original = *doc->model().task(taskId("В-кабинет-вечером"));
    QCOMPARE(doc->model().task(*id)->context, original.context);
    QCOMPARE(doc->model().task(*id)->goal, original.goal);
    // The new task is offered in the debugger's list after the edit.
    QTRY_VERIFY(d->setup()->taskCombo()->findText(L("Задача-из-отладчика")) >= 0);
    doc->undoStack()->undo();
    QVERIFY(!doc->model().taskId(L("Задача-из-отладчика")));
}

// The story: why will the robot not pass the study's door in the
// evening? Fix it, plan again, watch a run in which a door closes, save the plan.
void TestPlanDebugger::aNewUsersStory()
{
    QVERIFY(planTask("В-кабинет-вечером"));
    PlanDebugger *d = debugger();
    Document *doc = m_window->document();
    const Model &m = doc->model();
    // The plan opens the door first: 6 steps.
    QCOMPARE(d->report()->length, 6);
    QVERIFY(d->planText()->toPlainText().contains(L("Открывание-двери_(Дверь-кабинета)")));
    // Why not pass it as it is? Its being open is an assumption of 30, below 50.
    const Id pass = *m.ruleId(L("Движение-РБ-из_в_через_"));
    const Id door = *m.termId(L("Дверь-кабинета"));
    QList<Id> pins{*m.termId(L("Коридор")), *m.termId(L("Кабинет")), door};
    QVERIFY(d->whyNot()->explainRule(pass, pins));
    QVERIFY2(d->whyNot()->resultLines().join(L("\n")).contains(L("validity 30 < threshold 50")),
             qPrintable(d->whyNot()->resultLines().join(L("\n"))));
    // Double-clicking that verdict opens the evening's group, where the 30 is.
    QTreeWidget *tree = d->whyNot()->resultTree();
    QTreeWidgetItem *below = nullptr;
    for (int c = 0; c < tree->topLevelItem(0)->childCount(); ++c)
        if (tree->topLevelItem(0)->child(c)->text(0).contains(L("30 < threshold 50")))
            below = tree->topLevelItem(0)->child(c);
    QVERIFY(below);
    Q_EMIT tree->itemActivated(below, 0);
    QCOMPARE(m_window->currentElement(), (ElementRef{ElementKind::Group, *m.groupId(L("Вечер"))}));
    // The fix: in the evening that door is mostly left open (80), one undoable edit.
    const Id evening = *m.groupId(L("Вечер"));
    const Id open =
        *m.findProp(*m.predicateId(L("_НАХОДИТСЯ-В-СОСТОЯНИИ_")), {door, *m.termId(L("Открыта"))});
    const Id closed =
        *m.findProp(*m.predicateId(L("_НАХОДИТСЯ-В-СОСТОЯНИИ_")), {door, *m.termId(L("Закрыта"))});
    QVERIFY(doc->perform(doc->model().setValidity(evening, open, 80)).ok());
    QVERIFY(doc->perform(doc->model().setValidity(evening, closed, 20)).ok());
    QTRY_VERIFY(d->statusLabel()->text().contains(L("model changed")));
    QVERIFY(!d->saveScriptAction()->isEnabled()); // a stale plan is not saved
    // Plan again: straight through the door, 5 steps, validity 80.
    QSignalSpy finished(d, &PlanDebugger::planFinished);
    d->planAction()->trigger();
    QVERIFY(finished.wait(30000));
    QCOMPARE(d->report()->length, 5);
    QCOMPARE(d->report()->validity, 80);
    QVERIFY(!d->planText()->toPlainText().contains(L("Открывание-двери_")));
    // A simulated run in which the door turns out closed: the Monitor replans
    // (opens it) and still gets there.
    SimulationView *sim = d->simulation();
    bool replanned = false;
    for (int seed = 1; seed <= 40 && !replanned; ++seed) {
        sim->seedSpin()->setValue(seed);
        QSignalSpy ran(sim, &SimulationView::runFinished);
        sim->run();
        QVERIFY(ran.wait(30000));
        replanned = sim->currentRun()->replans > 0;
    }
    QVERIFY(replanned);
    sim->runToEnd();
    QVERIFY(sim->currentRun()->reached());
    // Save the new plan as a Script: one edit, undoable.
    QVERIFY(d->saveScriptAction()->isEnabled());
    QVERIFY(d->saveAsScript(L("В-кабинет-вечером-напрямую")).ok());
    const std::optional<Id> script = m.scriptId(L("В-кабинет-вечером-напрямую"));
    QVERIFY(script);
    QCOMPARE(int(m.script(*script)->steps.size()), 5);
    doc->undoStack()->undo();
    QVERIFY(!m.scriptId(L("В-кабинет-вечером-напрямую")));
}

void TestPlanDebugger::screenshots()
{
    for (const bool russian : {false, true}) {
        QTranslator ru;
        if (russian) {
            if (!ru.load(QStringLiteral(SEMA_QM_DIR "/sema_ru.qm")))
                QSKIP("sema_ru.qm is not built");
            QApplication::installTranslator(&ru);
            m_window = std::make_unique<MainWindow>();
            m_window->show();
            QVERIFY(m_window->loadFile(m_path).ok());
        }
        const QString lang = russian ? L("ru") : L("en");
        QVERIFY(planTask("В-кабинет-вечером"));
        PlanDebugger *d = debugger();
        d->resize(1280, 800);
        const Model &m = m_window->document()->model();
        const Id rule = *m.ruleId(L("Движение-РБ-из_в_через_"));
        QList<Id> pins(m.rule(rule)->params.size(), 0);
        pins.back() = *m.termId(L("Дверь-кабинета"));
        QVERIFY(d->whyNot()->explainRule(rule, pins));
        const char *names[] = {"plan", "plangraph", "planninggraph", "whynot", "state"};
        for (int tab = 0; tab < 5; ++tab) {
            d->tabs()->setCurrentIndex(tab);
            shoot(d, QStringLiteral("debugger_%1_%2.png").arg(QLatin1String(names[tab]), lang));
        }
        QVERIFY(planTask("Из-кабинета-на-кухню-на-сквозняке"));
        d->tabs()->setCurrentIndex(PlanDebugger::SimulationTab);
        d->simulation()->seedSpin()->setValue(6);
        QSignalSpy ran(d->simulation(), &SimulationView::runFinished);
        d->simulation()->run();
        QVERIFY(ran.wait(30000));
        d->simulation()->runToEnd();
        shoot(d, QStringLiteral("debugger_simulation_%1.png").arg(lang));
        if (russian)
            QApplication::removeTranslator(&ru);
    }
}

QTEST_MAIN(TestPlanDebugger)
#include "tst_plandebugger.moc"
