// The plan debugger's Simulation view on the sample apartment, offscreen: a
// run on a worker thread stepped through (the door slams, the agent stops,
// the Monitor replans on a new lane), the state panel, Monte Carlo against
// the core's own numbers, cancelling, the JSON export, and screenshots in
// English and Russian.
#include "model/model.h"
#include "monitor/report.h"
#include "monitor/simulation.h"
#include "montecarlochart.h"
#include "reason/world.h"
#include "simtimeline.h"
#include "simulationmodels.h"
#include "simulationview.h"
#include "store/database.h"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QFile>
#include <QJsonDocument>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>
#include <QTreeView>

#include <memory>

using namespace sema;
using namespace sema::ui;
using sim::Kind;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

constexpr int RunTimeoutMs = 60000;
const char *TaskName = "Из-кабинета-на-кухню-на-сквозняке";
const char *DoorOpen = "_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-коридора, Открыта)";
const char *DoorClosed = "_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-коридора, Закрыта)";

int find(const sim::Run &run, Kind kind, int from = 0)
{
    for (int i = from; i < run.entries.size(); ++i)
        if (run.entries[i].kind == kind)
            return i;
    return -1;
}

} // namespace

class TestSimulation final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void runToAReplan();
    void stepAndContinue();
    void statePanelFollowsTheCursor();
    void selectingMovesTheCursor();
    void assumptionsAndDoubts();
    void exportTrace();
    void monteCarloAgreesWithTheCore();
    void cancelMonteCarlo();
    void destroyedWhileRunning();
    void screenshots();

private:
    // The view with the task's request, after Run with the seed has finished.
    std::unique_ptr<SimulationView> ranView(int seed);
    std::unique_ptr<SimulationView>
    ranView(const QList<Id> &context, const QList<reason::Fact> &goals, int seed);
    void shoot(SimulationView &view, const QString &name);
    void read(const char *task, QList<Id> &context, QList<reason::Fact> &goals);

    QTemporaryDir m_dir;
    QString m_path;
    QList<Id> m_context;
    QList<reason::Fact> m_goals;
    QList<Id> m_morningContext;
    QList<reason::Fact> m_morningGoals;
};

// A task's context and goal as the plan panel passes them: groups, and the
// goal props' facts.
void TestSimulation::read(const char *name, QList<Id> &context, QList<reason::Fact> &goals)
{
    auto db = Database::open(m_path, Database::Mode::ReadOnly);
    QVERIFY2(db, qPrintable(db.error()));
    const Model model(*db.value());
    const std::optional<Id> id = model.taskId(L(name));
    QVERIFY(id);
    const std::optional<Task> task = model.task(*id);
    QVERIFY(task);
    context = task->context;
    goals.clear();
    for (Id prop : task->goal) {
        const std::optional<Prop> p = model.prop(prop);
        QVERIFY(p);
        goals.append({p->predicateId, p->terms});
    }
    QVERIFY(!context.isEmpty() && !goals.isEmpty());
}

void TestSimulation::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_path = m_dir.filePath(QStringLiteral("apartment.db"));
    QVERIFY(QFile::copy(QStringLiteral(SEMA_SAMPLE_DB), m_path));
    QFile::setPermissions(m_path, QFile::ReadOwner | QFile::WriteOwner);
    read(TaskName, m_context, m_goals);
    read("В-кухню-утром", m_morningContext, m_morningGoals);
}

std::unique_ptr<SimulationView> TestSimulation::ranView(int seed)
{
    return ranView(m_context, m_goals, seed);
}

std::unique_ptr<SimulationView>
TestSimulation::ranView(const QList<Id> &context, const QList<reason::Fact> &goals, int seed)
{
    auto view = std::make_unique<SimulationView>();
    view->resize(1200, 760);
    view->show();
    view->activateWindow();
    [&] {
        QVERIFY(QTest::qWaitForWindowActive(view.get()));
    }();
    view->setRequest(m_path, context, goals);
    view->seedSpin()->setValue(seed);
    view->runAction()->trigger();
    [&] {
        QTRY_VERIFY_WITH_TIMEOUT(!view->isRunning() && view->currentRun(), RunTimeoutMs);
    }();
    return view;
}

void TestSimulation::shoot(SimulationView &view, const QString &name)
{
    QApplication::processEvents();
    const QString file = QStringLiteral(SEMA_SCREENSHOT_DIR "/") + name;
    QVERIFY2(view.grab().save(file), qPrintable(file));
    qInfo("screenshot: %s", qPrintable(file));
}

void TestSimulation::runToAReplan()
{
    const auto view = ranView(6);
    QAbstractItemModelTester traceTester(view->traceModel());
    QAbstractItemModelTester stateTester(view->stateModel());
    const sim::Run &run = *view->currentRun();
    QCOMPARE(run.seed, quint64(6));
    // Shown from the start: every door is open for sure in this context, so
    // nothing is drawn, and the first moment is the plan handed over.
    QCOMPARE(view->cursor(), sim::momentEnd(run, 0));
    QCOMPARE(run.entries[view->cursor()].kind, Kind::Plan);
    QVERIFY(view->stepAction()->isEnabled());

    view->runToEndAction()->trigger();
    QCOMPARE(view->cursor(), int(run.entries.size()) - 1);
    QVERIFY(!view->stepAction()->isEnabled());
    // The draught slams the corridor door while the robot goes through it:
    // a failure during step 4, a replan, and the goal reached by the second plan.
    const int failure = find(run, Kind::Failure);
    QVERIFY(failure >= 0);
    const sim::Entry &f = run.entries[failure];
    QCOMPARE(f.when, monitor::Moment::During);
    QCOMPARE(f.runStep, 4);
    QVERIFY2(run.factTexts[f.fact].contains(L("Дверь-коридора")),
             qPrintable(run.factTexts[f.fact]));
    const int replan = find(run, Kind::Replan, failure);
    QVERIFY(replan > failure);
    QVERIFY(run.replans >= 1);
    QVERIFY(run.reached());
    QCOMPARE(run.entries.back().kind, Kind::Reached);
    QVERIFY(view->statusLabel()->text().contains(run.endText));

    // The timeline: a second lane for the plan after the replan, starting
    // right of where the first failed; markers for the failure and the replan.
    SimTimeline *timeline = view->timeline();
    QCOMPARE(timeline->laneCount(), int(run.plans.size()));
    QVERIFY(timeline->laneCount() >= 2);
    QCOMPARE(timeline->laneOf(failure), 0);
    const int second = find(run, Kind::Plan, replan);
    QVERIFY(second > replan);
    QCOMPARE(timeline->laneOf(second), 1);
    QVERIFY(!timeline->markerRect(failure).isNull());
    QVERIFY(!timeline->markerRect(replan).isNull());
    QVERIFY(timeline->entryPoint(second).x() > timeline->markerRect(failure).center().x());
    QVERIFY(timeline->entryPoint(second).y() > timeline->markerRect(failure).bottom());
    QCOMPARE(timeline->laneOf(int(run.entries.size()) - 1), timeline->laneCount() - 1);
    // Clicking the failure's marker puts the cursor there.
    view->restart();
    QTest::mouseClick(timeline, Qt::LeftButton, {},
                      timeline->markerRect(failure).center().toPoint());
    QCOMPARE(view->cursor(), failure);
    QCOMPARE(timeline->cursor(), failure);
}

void TestSimulation::stepAndContinue()
{
    const auto view = ranView(6);
    const sim::Run &run = *view->currentRun();
    const int start = view->cursor();
    // Step reveals the next moment whole: the checks before step 1.
    QTest::keyClick(view->traceView(), Qt::Key_F10);
    const int one = view->cursor();
    QCOMPARE(one, sim::momentEnd(run, start + 1));
    QVERIFY(one > start + 1);
    QCOMPARE(sim::momentStart(run, one), start + 1);
    QCOMPARE(run.entries[start + 1].kind, Kind::Check);
    QCOMPARE(run.entries[one].step, 1);
    QCOMPARE(run.entries[one].when, monitor::Moment::Before);
    QVERIFY(view->traceModel()->index(one, 0).data(sim::TraceModel::RevealedRole).toBool());
    QVERIFY(!view->traceModel()->index(one + 1, 0).data(sim::TraceModel::RevealedRole).toBool());
    view->step();
    QCOMPARE(view->cursor(), sim::momentEnd(run, one + 1));
    QCOMPARE(sim::momentStart(run, view->cursor()), one + 1);
    // Continue stops at the first event, reflex, fault or failure ahead.
    view->continueRun();
    const int stop = view->cursor();
    QVERIFY(sim::isMarked(run.entries[stop].kind));
    for (int i = one + 1; i < stop; ++i)
        QVERIFY(!sim::isMarked(run.entries[i].kind));
    view->restart();
    QCOMPARE(view->cursor(), start);
    QVERIFY(view->stepAction()->isEnabled());
}

void TestSimulation::statePanelFollowsTheCursor()
{
    const auto view = ranView(6);
    const sim::Run &run = *view->currentRun();
    const int open = int(run.factTexts.indexOf(L(DoorOpen)));
    QVERIFY(open >= 0);
    int slam = -1;
    for (int i = 0; i < run.entries.size() && slam < 0; ++i)
        if (run.entries[i].kind == Kind::Event && run.entries[i].removed.contains(open))
            slam = i;
    QVERIFY2(slam >= 0, "no event closes the corridor door in this run");
    const sim::StateModel *state = view->stateModel();
    const auto row = [&](const char *fact) {
        return state->rowOf(L(fact));
    };
    const auto at = [&](int r, int role) {
        return state->index(r, 0).data(role);
    };

    view->setCursor(slam - 1);
    QVERIFY(row(DoorOpen) >= 0);
    QVERIFY(at(row(DoorOpen), sim::StateModel::WorldRole).toBool());
    // After the event the door is closed: open is no longer true (struck out
    // as what this moment removed), closed is, marked added.
    view->setCursor(slam);
    const int r = row(DoorOpen);
    QVERIFY(r < 0 || !at(r, sim::StateModel::WorldRole).toBool());
    if (r >= 0)
        QCOMPARE(at(r, sim::StateModel::ChangeRole).toInt(), int(sim::StateModel::Removed));
    QVERIFY(row(DoorClosed) >= 0);
    QVERIFY(at(row(DoorClosed), sim::StateModel::WorldRole).toBool());
    QCOMPARE(at(row(DoorClosed), sim::StateModel::ChangeRole).toInt(), int(sim::StateModel::Added));
    QVERIFY(state->index(row(DoorClosed), 0).data(Qt::FontRole).value<QFont>().bold());
    // The Monitor still believes the door open: it has not looked yet.
    QVERIFY(at(row(DoorOpen), sim::StateModel::BeliefRole).toInt() > 0);
    // After the replan it believes it closed.
    view->setCursor(find(run, Kind::Replan));
    QCOMPARE(at(row(DoorOpen), sim::StateModel::WorldRole).toBool(), false);
    QVERIFY(row(DoorOpen) < 0 || at(row(DoorOpen), sim::StateModel::BeliefRole).toInt() == 0);
    QCOMPARE(at(row(DoorClosed), sim::StateModel::BeliefRole).toInt(), 100);
}

void TestSimulation::selectingMovesTheCursor()
{
    const auto view = ranView(6);
    const sim::Run &run = *view->currentRun();
    const int target = find(run, Kind::Failure);
    view->traceView()->setCurrentIndex(view->traceModel()->index(target, 1));
    QCOMPARE(view->cursor(), target);
    QCOMPARE(view->timeline()->cursor(), target);
    QVERIFY(view->statusLabel()->text().contains(run.entries[target].place));
}

// A morning: the doors are assumptions. Seed 2 draws the kitchen door
// closed; the Monitor believes it open at 70 until the agent looks.
void TestSimulation::assumptionsAndDoubts()
{
    const auto view = ranView(m_morningContext, m_morningGoals, 2);
    const sim::Run &run = *view->currentRun();
    // The first moment is the draw, one entry per assumption.
    QCOMPARE(run.entries.front().kind, Kind::Assumption);
    QCOMPARE(view->cursor(), sim::momentEnd(run, 0));
    QCOMPARE(run.entries[view->cursor() + 1].kind, Kind::Plan);
    const char *kitchen = "_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта)";
    const sim::StateModel *state = view->stateModel();
    int r = state->rowOf(L(kitchen));
    QVERIFY(r >= 0);
    QCOMPARE(state->index(r, 0).data(sim::StateModel::WorldRole).toBool(), false);
    QCOMPARE(state->index(r, 0).data(sim::StateModel::BeliefRole).toInt(), 70);
    QCOMPARE(state->index(r, sim::StateModel::MonitorColumn).data().toString(), L("70"));
    // "Only changes and doubts" keeps it and drops what the Monitor is sure of.
    const QAbstractItemModel *shown = view->stateView()->model();
    const int all = shown->rowCount();
    view->findChild<QCheckBox *>(QStringLiteral("differences"))->setChecked(true);
    QVERIFY(shown->rowCount() < all);
    QVERIFY(
        shown->match(shown->index(0, 0), Qt::DisplayRole, L(kitchen), 1, Qt::MatchExactly).size() ==
        1);
    for (int i = 0; i < shown->rowCount(); ++i)
        QVERIFY(shown->index(i, 0).data(sim::StateModel::DifferenceRole).toBool());

    // The agent finds the door closed before step 1 and the Monitor replans.
    view->continueRun();
    const sim::Entry &failure = run.entries[view->cursor()];
    QCOMPARE(failure.kind, Kind::Failure);
    QCOMPARE(failure.when, monitor::Moment::Before);
    QCOMPARE(failure.step, 1);
    QCOMPARE(run.factTexts[failure.fact], L(kitchen));
    view->setCursor(find(run, Kind::Replan));
    r = state->rowOf(L(kitchen));
    QVERIFY(r < 0 || state->index(r, 0).data(sim::StateModel::BeliefRole).toInt() == 0);
    QCOMPARE(view->timeline()->laneCount(), 2);
    QVERIFY(run.reached());
    shoot(*view, QStringLiteral("simulation_assumptions.png"));
}

void TestSimulation::exportTrace()
{
    const auto view = ranView(6);
    const QString file = m_dir.filePath(QStringLiteral("trace.json"));
    QVERIFY(view->exportTrace(file).ok());
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
    QCOMPARE(error.error, QJsonParseError::NoError);
    // The same as the core's Report::json of the same run.
    auto db = Database::open(m_path, Database::Mode::ReadOnly);
    QVERIFY(db);
    const Model model(*db.value());
    reason::World world(model);
    std::vector<reason::FactId> goals;
    for (const reason::Fact &g : m_goals)
        goals.push_back(world.facts().intern(g));
    monitor::Simulator simulator(world, m_context, goals);
    const monitor::Report report(world, simulator);
    const monitor::RunResult core = simulator.run(6);
    QCOMPARE(doc.object(), report.json(core));
    // Copy Trace: the text report, as `sema-cli simulate` prints it.
    view->copyAction()->trigger();
    QCOMPARE(QGuiApplication::clipboard()->text(), report.text(core));
    QCOMPARE(doc.object().value(L("seed")).toInt(), 6);
    QVERIFY(!view->exportTrace(m_dir.filePath(QStringLiteral("no/such/dir/trace.json"))).ok());
}

void TestSimulation::monteCarloAgreesWithTheCore()
{
    auto view = std::make_unique<SimulationView>();
    view->setRequest(m_path, m_context, m_goals);
    QCOMPARE(view->runsSpin()->value(), 100);
    QCOMPARE(view->seedSpin()->value(), 1);
    view->runsSpin()->setValue(50);
    QTest::mouseClick(view->monteCarloButton(), Qt::LeftButton);
    QVERIFY(view->isMonteCarloRunning());
    QCOMPARE(view->tabs()->currentIndex(), 1);
    QTRY_VERIFY_WITH_TIMEOUT(!view->isMonteCarloRunning(), RunTimeoutMs);
    const std::optional<sim::Stats> &shown = view->chart()->stats();
    QVERIFY(shown);
    // What `sema-cli simulate --runs 50` computes: the core Simulator from seed 1.
    auto db = Database::open(m_path, Database::Mode::ReadOnly);
    QVERIFY(db);
    const Model model(*db.value());
    reason::World world(model);
    std::vector<reason::FactId> goals;
    for (const reason::Fact &g : m_goals)
        goals.push_back(world.facts().intern(g));
    monitor::Simulator simulator(world, m_context, goals);
    const monitor::Statistics s = simulator.monteCarlo(1, 50);
    QCOMPARE(shown->runs, 50);
    QCOMPARE(shown->reached, s.reached);
    QCOMPARE(shown->successRate(), s.successRate());
    // The draught slams doors: runs fail on them and replan (and still arrive).
    QVERIFY(!s.failures.empty());
    QVERIFY(s.meanReplans > 0);
    QCOMPARE(shown->meanReplans, s.meanReplans);
    QCOMPARE(shown->failures.size(), qsizetype(s.failures.size()));
    const reason::PlanPrinter printer(world);
    for (qsizetype i = 0; i < shown->failures.size(); ++i) {
        QCOMPARE(shown->failures[i].text, printer.fact(s.failures[std::size_t(i)].fact));
        QCOMPARE(shown->failures[i].failures, s.failures[std::size_t(i)].failures);
    }
    QVERIFY(!shown->cancelled);
    QVERIFY(view->chart()->headline().contains(QString::number(100.0 * s.successRate(), 'f', 1) +
                                               QLatin1Char('%')));
    QVERIFY(!view->progressBar()->isVisibleTo(view.get()));
}

void TestSimulation::cancelMonteCarlo()
{
    auto view = std::make_unique<SimulationView>();
    view->setRequest(m_path, m_context, m_goals);
    view->runsSpin()->setValue(view->runsSpin()->maximum());
    view->startMonteCarlo();
    QVERIFY(view->cancelButton()->isVisibleTo(view.get()));
    QTest::mouseClick(view->cancelButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!view->isMonteCarloRunning(), RunTimeoutMs);
    const std::optional<sim::Stats> &shown = view->chart()->stats();
    QVERIFY(shown);
    QVERIFY(shown->cancelled);
    QVERIFY(shown->runs < view->runsSpin()->maximum());
    QCOMPARE(shown->requested, view->runsSpin()->maximum());
    QCOMPARE(view->workerCount(), 0);
    QVERIFY(view->monteCarloButton()->isEnabled());
}

void TestSimulation::destroyedWhileRunning()
{
    auto view = std::make_unique<SimulationView>();
    view->setRequest(m_path, m_context, m_goals);
    view->runsSpin()->setValue(view->runsSpin()->maximum());
    view->startMonteCarlo();
    view->run();
    QCOMPARE(view->workerCount(), 2);
    view.reset(); // cancels and joins both; nothing they post arrives
    QApplication::processEvents();
    // A new request cancels what ran for the old one.
    auto other = std::make_unique<SimulationView>();
    other->setRequest(m_path, m_context, m_goals);
    other->run();
    other->setRequest(m_path, m_context, m_goals.mid(0, 0));
    QVERIFY(!other->isRunning());
    QTRY_COMPARE_WITH_TIMEOUT(other->workerCount(), 0, RunTimeoutMs);
    QVERIFY(!other->currentRun());
}

void TestSimulation::screenshots()
{
    const auto take = [&](const QString &suffix) {
        const auto view = ranView(6);
        const sim::Run &run = *view->currentRun();
        // At the failure: the door closed in the world, the Monitor not yet aware.
        view->setCursor(find(run, Kind::Failure));
        shoot(*view, QStringLiteral("simulation_run%1.png").arg(suffix));
        view->runToEnd();
        shoot(*view, QStringLiteral("simulation_end%1.png").arg(suffix));
        // As narrow as a docked panel: the timeline scrolls instead of squeezing.
        view->resize(760, 560);
        QApplication::processEvents();
        QVERIFY(view->timeline()->width() >= view->timeline()->minimumSizeHint().width());
        shoot(*view, QStringLiteral("simulation_narrow%1.png").arg(suffix));
        view->resize(1200, 760);
        view->runsSpin()->setValue(100);
        view->startMonteCarlo();
        QTRY_VERIFY_WITH_TIMEOUT(!view->isMonteCarloRunning(), RunTimeoutMs);
        shoot(*view, QStringLiteral("simulation_montecarlo%1.png").arg(suffix));
        // Turning the bedroom light off at night: some runs find no plan.
        QList<Id> context;
        QList<reason::Fact> goals;
        read("Выключить-свет-в-спальне", context, goals);
        view->setRequest(m_path, context, goals);
        view->seedSpin()->setValue(1);
        view->startMonteCarlo();
        QTRY_VERIFY_WITH_TIMEOUT(!view->isMonteCarloRunning(), RunTimeoutMs);
        QVERIFY(view->chart()->stats()->noPlan > 0);
        QVERIFY(view->chart()->stats()->reached > 0);
        shoot(*view, QStringLiteral("simulation_montecarlo_light%1.png").arg(suffix));
    };
    take(QString());
    QTranslator ru;
    if (!ru.load(QStringLiteral(SEMA_QM_DIR "/sema_ru.qm")))
        QSKIP("sema_ru.qm is not built");
    QApplication::installTranslator(&ru);
    take(QStringLiteral("_ru"));

    // A language change prints the shown run again, the cursor where it was.
    QApplication::removeTranslator(&ru);
    const auto view = ranView(6);
    const int at = find(*view->currentRun(), Kind::Failure);
    view->setCursor(at);
    const QString english = view->currentRun()->entries[at].place;
    QApplication::installTranslator(&ru);
    QTRY_VERIFY_WITH_TIMEOUT(!view->isRunning() && view->currentRun()->entries[at].place != english,
                             RunTimeoutMs);
    QCOMPARE(view->cursor(), at);
    QApplication::removeTranslator(&ru);
}

QTEST_MAIN(TestSimulation)
#include "tst_simulation.moc"
