// The Monitor and the simulated agent on small models written in the text
// notation: determinism by seed, Monte Carlo, events detected during a step
// and replanned around, Scripts first, injected faults and sensor readings.
#include "monitor/report.h"
#include "monitor/simulation.h"
#include "notation/apply.h"
#include "reason/planformat.h"
#include "reason/world.h"
#include "testutil.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <map>
#include <set>

using namespace sema;
using namespace sema::reason;
using test::fact;
using test::groups;
using namespace sema::monitor;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

// Two rooms joined by two doors: from П-Зал to П-Сад through Д1 or through Д2,
// three steps either way. The robot can open only Д2 (Д1 has no handle for
// it). A draught slams a door the robot stands at, but only where the context
// says there is one (_СКВОЗНЯК-У_).
const char *twoDoors = R"(
Термы:
  Место это Терм
  Помещение это Терм
  Дверь это Место
  Позиция это Место
  Состояние это Терм
  Открыта это Состояние
  Закрыта это Состояние
  Зал это Помещение
  Сад это Помещение
  Д1 это Дверь
  Д2 это Дверь
  П-Зал это Позиция
  П-Сад это Позиция
Предикаты:
  Позиция РБ-НА_(Место)
  Позиция РБ-В_(Помещение)
  Позиция _В_(Место, Помещение)
  Позиция _СОЕДИНЯЕТ_(Дверь, Помещение, Помещение)
  Состояние _СОСТОЯНИЕ_(Дверь, Состояние)
  Состояние _СКВОЗНЯК-У_(Дверь)
  Свойство _С-РУЧКОЙ_(Дверь)
Группа: Дом
  _В_(П-Зал, Зал)
  _В_(П-Сад, Сад)
  _В_(Д1, Зал)
  _В_(Д1, Сад)
  _В_(Д2, Зал)
  _В_(Д2, Сад)
  _СОЕДИНЯЕТ_(Д1, Зал, Сад)
  _СОЕДИНЯЕТ_(Д1, Сад, Зал)
  _СОЕДИНЯЕТ_(Д2, Зал, Сад)
  _СОЕДИНЯЕТ_(Д2, Сад, Зал)
  _С-РУЧКОЙ_(Д2)
Группа: Старт
  РБ-НА_(П-Зал)
  РБ-В_(Зал)
Группа: Открыто
  _СОСТОЯНИЕ_(Д1, Открыта)
  _СОСТОЯНИЕ_(Д2, Открыта)
Группа: Только-Д1
  _СОСТОЯНИЕ_(Д1, Открыта)
Группа: Неизвестно
  _СОСТОЯНИЕ_(Д1, Открыта) : 60
  _СОСТОЯНИЕ_(Д2, Открыта) : 60
Группа: Сквозняк-Д1
  _СКВОЗНЯК-У_(Д1)
Действие: Ехать
(Параметры: Помещение ?к, Место ?от, Место ?до)
(Предусловие: РБ-В_(Помещение ?к) РБ-НА_(Место ?от) _В_(Место ?от, Помещение ?к) _В_(Место ?до, Помещение ?к))
(Эффект+: РБ-НА_(Место ?до))
(Эффект-: РБ-НА_(Место ?от))
Действие: Пройти
(Параметры: Помещение ?из, Помещение ?в, Дверь ?д)
(Предусловие: РБ-В_(Помещение ?из) РБ-НА_(Дверь ?д) _СОЕДИНЯЕТ_(Дверь ?д, Помещение ?из, Помещение ?в) _СОСТОЯНИЕ_(Дверь ?д, Открыта))
(Эффект+: РБ-В_(Помещение ?в))
(Эффект-: РБ-В_(Помещение ?из))
Действие: Открыть
(Параметры: Дверь ?д)
(Предусловие: РБ-НА_(Дверь ?д) _С-РУЧКОЙ_(Дверь ?д) _СОСТОЯНИЕ_(Дверь ?д, Закрыта))
(Эффект+: _СОСТОЯНИЕ_(Дверь ?д, Открыта))
(Эффект-: _СОСТОЯНИЕ_(Дверь ?д, Закрыта))
Событие: Сквозняк-захлопнул
(Параметры: Дверь ?д)
(Предусловие: _СКВОЗНЯК-У_(Дверь ?д) РБ-НА_(Дверь ?д) _СОСТОЯНИЕ_(Дверь ?д, Открыта))
(Эффект+: _СОСТОЯНИЕ_(Дверь ?д, Закрыта))
(Эффект-: _СОСТОЯНИЕ_(Дверь ?д, Открыта))
(Вероятность: 100)
)";

// Any open door may close, now and then: every door's open fact is a control fact.
const char *rareClosing = R"(
Событие: Дверь-закрылась
(Параметры: Дверь ?д)
(Предусловие: _СОСТОЯНИЕ_(Дверь ?д, Открыта))
(Эффект+: _СОСТОЯНИЕ_(Дверь ?д, Закрыта))
(Эффект-: _СОСТОЯНИЕ_(Дверь ?д, Открыта))
(Вероятность: 1)
)";

// The route through Д2 as a stored Script, with its own control facts.
const char *scriptD2 = R"(
План: Через-Д2
(Предусловие:
  РБ-НА_(П-Зал)
  РБ-В_(Зал)
  _СОСТОЯНИЕ_(Д2, Открыта)*)
(1: Ехать(Зал, П-Зал, Д2)
  РБ-НА_(Д2)
  _СОСТОЯНИЕ_(Д2, Открыта)*)
(2: Пройти(Зал, Сад, Д2)
  РБ-В_(Сад))
(3: Ехать(Сад, Д2, П-Сад)
  РБ-НА_(П-Сад))
)";

QByteArray json(const Report &report, const RunResult &r)
{
    return QJsonDocument(report.json(r)).toJson();
}

// A run without its seed: what the seed decided.
QByteArray outcome(const Report &report, const RunResult &r)
{
    QJsonObject o = report.json(r);
    o.remove(L("seed"));
    return QJsonDocument(o).toJson();
}

QStringList actions(const World &world, const Plan &plan)
{
    QStringList out;
    const PlanPrinter printer(world);
    for (const PlanStep &s : plan.steps)
        out << printer.action(s);
    return out;
}

const PlanFact *listed(const std::vector<PlanFact> &list, FactId f)
{
    for (const PlanFact &pf : list)
        if (pf.fact == f)
            return &pf;
    return nullptr;
}

int count(const RunResult &r, TraceEntry::Kind kind)
{
    return static_cast<int>(std::count_if(r.trace.begin(), r.trace.end(),
                                          [&](const TraceEntry &e) { return e.kind == kind; }));
}

} // namespace

class TestMonitor : public QObject
{
    Q_OBJECT

private:
    // The first seed from 1 on whose run, as it is, has no failure.
    std::uint64_t quietSeed(Simulator &sim)
    {
        for (std::uint64_t s = 1; s < 1000; ++s)
            if (sim.run(s, {}, false).failures.empty())
                return s;
        qFatal("no quiet seed");
    }

private Q_SLOTS:
    void sameSeedSameRun();
    void monteCarloRunsAreSingleRuns();
    void traceRebuildsWorldAndBeliefs();
    void certainWorldNeverFails();
    void eventDuringStepIsDetectedAndReplanned();
    void scriptFirst();
    void faultsReproduceTheirFailure();
};

void TestMonitor::sameSeedSameRun()
{
    test::Fixture f;
    QVERIFY(f.load(L(twoDoors)));
    const auto context = groups(*f.model, {L("Дом"), L("Неизвестно"), L("Старт")});
    World world(*f.model);
    const std::vector<FactId> goal{fact(world, *f.model, L("РБ-НА_(П-Сад)"))};
    Simulator sim(world, context, goal);
    const Report report(world, sim);
    // The same file opened again, a second World and Simulator: nothing shared.
    auto db2 = Database::open(f.path, Database::Mode::ReadOnly);
    QVERIFY2(db2, qPrintable(db2.error()));
    const Model model2(*db2.value());
    World world2(model2);
    const std::vector<FactId> goal2{fact(world2, model2, L("РБ-НА_(П-Сад)"))};
    Simulator sim2(world2, context, goal2);
    const Report report2(world2, sim2);

    std::set<QByteArray> outcomes;
    std::set<RunResult::End> ends;
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        const RunResult a = sim.run(seed);
        const RunResult b = sim.run(seed); // again, with the plans now cached
        const RunResult c = sim2.run(seed);
        QCOMPARE(a.seed, seed);
        QVERIFY(!a.trace.empty());
        QCOMPARE(json(report, b), json(report, a));
        QCOMPARE(report.text(b), report.text(a));
        QCOMPARE(json(report2, c), json(report, a));
        QCOMPARE(report2.text(c), report.text(a));
        // The two doors are assumptions: the run says how they were drawn.
        QCOMPARE(count(a, TraceEntry::Kind::Assumption), 2);
        outcomes.insert(outcome(report, a));
        ends.insert(a.end);
    }
    // Different seeds draw different worlds: some runs go straight through,
    // some replan, some find both doors closed.
    QVERIFY2(outcomes.size() >= 3, qPrintable(QString::number(outcomes.size())));
    QVERIFY(ends.contains(RunResult::End::Reached));
    QVERIFY(ends.contains(RunResult::End::NoPlanAfterFailure));
}

void TestMonitor::monteCarloRunsAreSingleRuns()
{
    test::Fixture f;
    QVERIFY(f.load(L(twoDoors)));
    const auto context = groups(*f.model, {L("Дом"), L("Неизвестно"), L("Старт")});
    World world(*f.model);
    const FactId d1 = fact(world, *f.model, L("_СОСТОЯНИЕ_(Д1, Открыта)"));
    const FactId d2 = fact(world, *f.model, L("_СОСТОЯНИЕ_(Д2, Открыта)"));
    Simulator sim(world, context, {fact(world, *f.model, L("РБ-НА_(П-Сад)"))});

    // Monte Carlo over seeds 11..50 is the 40 single runs with those seeds.
    const std::uint64_t first = 11;
    const int runs = 40;
    int reached = 0, noPlan = 0, steps = 0, replans = 0;
    std::map<FactId, int> failures;
    for (int i = 0; i < runs; ++i) {
        const RunResult traced = sim.run(first + i);
        const RunResult quiet = sim.run(first + i, {}, false);
        QVERIFY(quiet.trace.empty());
        QCOMPARE(quiet.end, traced.end);
        QCOMPARE(quiet.steps, traced.steps);
        QCOMPARE(quiet.replans, traced.replans);
        QCOMPARE(quiet.failures.size(), traced.failures.size());
        reached += traced.reached();
        noPlan += traced.end == RunResult::End::NoPlanAfterFailure;
        steps += traced.steps;
        replans += traced.replans;
        for (const Failure &fl : traced.failures)
            ++failures[fl.fact];
    }
    int progressCalls = 0;
    const Statistics s = sim.monteCarlo(first, runs, {}, [&](int done, int total) {
        QCOMPARE(total, runs);
        QCOMPARE(done, ++progressCalls);
    });
    QCOMPARE(progressCalls, runs);
    QCOMPARE(s.runs, runs);
    QCOMPARE(s.firstSeed, first);
    QCOMPARE(s.reached, reached);
    QCOMPARE(s.noPlan, noPlan);
    QCOMPARE(s.replanLimit, 0);
    QCOMPARE(s.meanSteps, double(steps) / runs);
    QCOMPARE(s.meanReplans, double(replans) / runs);
    QCOMPARE(s.successRate(), double(reached) / runs);
    QVERIFY(reached > 0 && reached < runs);
    QCOMPARE(s.failures.size(), failures.size());
    for (const FailureCount &c : s.failures) {
        QCOMPARE(c.failures, failures[c.fact]);
        QVERIFY(c.fact == d1 || c.fact == d2);
        QCOMPARE(c.validity, 60);
    }
    for (std::size_t i = 1; i < s.failures.size(); ++i)
        QVERIFY(s.failures[i - 1].failures >= s.failures[i].failures);

    // Run k of a Monte Carlo from seed s is the single run with seed s.
    for (std::uint64_t seed : {3, 17, 29}) {
        const RunResult r = sim.run(seed);
        const Statistics one = sim.monteCarlo(seed, 1);
        QCOMPARE(one.runs, 1);
        QCOMPARE(one.reached, r.reached() ? 1 : 0);
        QCOMPARE(one.meanSteps, double(r.steps));
        QCOMPARE(one.meanReplans, double(r.replans));
        int total = 0;
        for (const FailureCount &c : one.failures)
            total += c.failures;
        QCOMPARE(total, int(r.failures.size()));
        if (!r.failures.empty())
            QCOMPARE(one.failures.front().fact, r.failures.front().fact);
    }
}

// What the plan debugger shows: the world and the Monitor's beliefs at any
// point of a trace, rebuilt from the drawn world, the start beliefs and the
// entries' diffs, agree with what the run saw.
void TestMonitor::traceRebuildsWorldAndBeliefs()
{
    test::Fixture f;
    QVERIFY(f.load(L(twoDoors) + L(rareClosing)));
    const auto context = groups(*f.model, {L("Дом"), L("Неизвестно"), L("Старт")});
    World world(*f.model);
    const FactId goal = fact(world, *f.model, L("РБ-НА_(П-Сад)"));
    const FactId hallPlace = fact(world, *f.model, L("_В_(П-Зал, Зал)"));
    Simulator sim(world, context, {goal});
    int checked = 0, stepsSeen = 0, failuresSeen = 0;
    std::set<RunResult::End> ends;
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        QVERIFY(sim.run(seed, {}, false).world.empty()); // nothing kept without a trace
        const RunResult r = sim.run(seed);
        ends.insert(r.end);
        QVERIFY(std::is_sorted(r.world.begin(), r.world.end()));
        std::set<FactId> truth(r.world.begin(), r.world.end());
        QVERIFY(truth.contains(hallPlace));
        std::map<FactId, int> belief;
        for (const auto &[fid, v] : sim.contextState())
            belief[fid] = v;
        for (const TraceEntry &e : r.trace) {
            for (FactId a : e.added)
                QVERIFY(truth.insert(a).second); // a diff adds only what was false
            for (FactId d : e.removed)
                QCOMPARE(truth.erase(d), std::size_t(1));
            for (const BeliefChange &c : e.beliefs) {
                QCOMPARE(belief.contains(c.fact) ? belief[c.fact] : 0, c.from);
                if (c.to > 0)
                    belief[c.fact] = c.to;
                else
                    belief.erase(c.fact);
            }
            switch (e.kind) {
            case TraceEntry::Kind::Check:
                QCOMPARE(truth.contains(e.fact), e.holds);
                ++checked;
                break;
            case TraceEntry::Kind::Failure:
                QVERIFY(!truth.contains(e.fact));
                ++failuresSeen;
                break;
            case TraceEntry::Kind::Reached:
                QVERIFY(truth.contains(goal));
                break;
            case TraceEntry::Kind::Step: {
                // What the Monitor predicts: Effect- false, Effect+ believed.
                const PlanStep &s =
                    r.plans[std::size_t(e.plan - 1)]->plan.steps[std::size_t(e.step - 1)];
                for (FactId d : s.del)
                    if (std::find(s.add.begin(), s.add.end(), d) == s.add.end())
                        QVERIFY(!belief.contains(d));
                for (FactId a : s.add)
                    QVERIFY(belief.contains(a));
                QVERIFY(!e.beliefs.empty());
                ++stepsSeen;
                break;
            }
            default:
                break;
            }
        }
    }
    QVERIFY(checked > 0 && stepsSeen > 0 && failuresSeen > 0);
    QVERIFY(ends.contains(RunResult::End::Reached));
}

void TestMonitor::certainWorldNeverFails()
{
    test::Fixture f;
    QVERIFY(f.load(L(twoDoors)));
    World world(*f.model);
    // Every fact 100; the draught's event exists but no door has a draught.
    Simulator sim(world, groups(*f.model, {L("Дом"), L("Открыто"), L("Старт")}),
                  {fact(world, *f.model, L("РБ-НА_(П-Сад)"))});
    QVERIFY(sim.warnings().isEmpty());
    const Statistics s = sim.monteCarlo(1, 200);
    QCOMPARE(s.runs, 200);
    QCOMPARE(s.reached, 200);
    QCOMPARE(s.successRate(), 1.0);
    QCOMPARE(s.meanReplans, 0.0);
    QCOMPARE(s.meanSteps, 3.0);
    QCOMPARE(s.noPlan, 0);
    QCOMPARE(s.replanLimit, 0);
    QVERIFY(s.failures.empty());
    QVERIFY(!s.cancelled);
    const RunResult r = sim.run(123);
    QVERIFY(r.reached());
    QCOMPARE(r.plans.size(), std::size_t(1));
    QCOMPARE(count(r, TraceEntry::Kind::Assumption), 0);
    QCOMPARE(count(r, TraceEntry::Kind::Event), 0);
    QCOMPARE(count(r, TraceEntry::Kind::Step), 3);
    QCOMPARE(r.trace.back().kind, TraceEntry::Kind::Reached);
    QVERIFY(Report(world, sim).text(r).endsWith(L("Goal reached: 3 step(s), 0 replan(s).\n")));
}

void TestMonitor::eventDuringStepIsDetectedAndReplanned()
{
    test::Fixture f;
    QVERIFY(f.load(L(twoDoors)));
    World world(*f.model);
    const FactId d1 = fact(world, *f.model, L("_СОСТОЯНИЕ_(Д1, Открыта)"));
    const FactId d1closed = fact(world, *f.model, L("_СОСТОЯНИЕ_(Д1, Закрыта)"));
    const Id draught = *f.model->ruleId(L("Сквозняк-захлопнул"));
    Simulator sim(world, groups(*f.model, {L("Дом"), L("Открыто"), L("Сквозняк-Д1"), L("Старт")}),
                  {fact(world, *f.model, L("РБ-НА_(П-Сад)"))});
    // The planner goes through Д1, the door's open fact under control while
    // the robot drives to it and through it.
    const Plan &first = sim.firstPlan()->plan;
    QCOMPARE(actions(world, first),
             (QStringList{L("Ехать(Зал, П-Зал, Д1)"), L("Пройти(Зал, Сад, Д1)"),
                          L("Ехать(Сад, Д1, П-Сад)")}));
    QVERIFY(listed(first.steps[0].facts, d1) && listed(first.steps[0].facts, d1)->control);

    for (std::uint64_t seed : {1, 2, 99}) { // probability 100: every seed alike
        const RunResult r = sim.run(seed);
        QVERIFY(r.reached());
        QCOMPARE(r.replans, 1);
        QCOMPARE(r.failures.size(), std::size_t(1));
        const Failure &fl = r.failures.front();
        QCOMPARE(fl.kind, FailureKind::Control);
        QCOMPARE(fl.when, Moment::During);
        QCOMPARE(fl.fact, d1);
        QCOMPARE(fl.plan, 1);
        QCOMPARE(fl.step, 2);
        QCOMPARE(fl.runStep, 2);
        // The event fires during step 2, then the check sees the door shut.
        auto at = [&](TraceEntry::Kind k) {
            return std::find_if(r.trace.begin(), r.trace.end(),
                                [&](const TraceEntry &e) { return e.kind == k; });
        };
        const auto event = at(TraceEntry::Kind::Event);
        const auto failure = at(TraceEntry::Kind::Failure);
        const auto belief = std::find_if(failure, r.trace.end(), [](const TraceEntry &e) {
            return e.kind == TraceEntry::Kind::Belief;
        });
        const auto replan = at(TraceEntry::Kind::Replan);
        QVERIFY(event != r.trace.end() && failure != r.trace.end() && belief != r.trace.end() &&
                replan != r.trace.end());
        QVERIFY(event < failure && failure < belief && belief < replan);
        QCOMPARE(event->rule, draught);
        QCOMPARE(event->step, 2);
        QCOMPARE(event->when, Moment::During);
        QCOMPARE(event->removed, std::vector<FactId>{d1});
        QCOMPARE(event->added, std::vector<FactId>{d1closed});
        // The Monitor explains the failure by the event and believes the door closed.
        QCOMPARE(belief->rule, draught);
        QCOMPARE(belief->fact, d1);
        bool open = false, closed = false;
        for (const BeliefChange &c : belief->beliefs) {
            open = open || (c.fact == d1 && c.from == 100 && c.to == 0);
            closed = closed || (c.fact == d1closed && c.from == 0 && c.to == 100);
        }
        QVERIFY(open && closed);
        QCOMPARE(replan->plan, 1);
        // Plan 2 goes round by the other door, from where the robot stopped.
        QCOMPARE(r.plans.size(), std::size_t(2));
        QCOMPARE(actions(world, r.plans[1]->plan),
                 (QStringList{L("Ехать(Зал, Д1, Д2)"), L("Пройти(Зал, Сад, Д2)"),
                              L("Ехать(Сад, Д2, П-Сад)")}));
        QCOMPARE(r.steps, 4);
        const QJsonObject o = Report(world, sim).json(r);
        QCOMPARE(o.value(L("reached")).toBool(), true);
        QCOMPARE(o.value(L("end")).toString(), L("reached"));
        QCOMPARE(o.value(L("failures"))[0][L("reason")].toString(), L("control"));
        QCOMPARE(o.value(L("failures"))[0][L("when")].toString(), L("during"));
        QCOMPARE(o.value(L("failures"))[0][L("fact")].toString(), L("_СОСТОЯНИЕ_(Д1, Открыта)"));
    }
    // The same Monte Carlo: every run replans once and arrives.
    const Statistics s = sim.monteCarlo(1, 20);
    QCOMPARE(s.reached, 20);
    QCOMPARE(s.meanReplans, 1.0);
    QCOMPARE(s.failures.size(), std::size_t(1));
    QCOMPARE(s.failures.front().fact, d1);
    QCOMPARE(s.failures.front().runs, 20);
    QCOMPARE(s.failures.front().unreached, 0);
}

void TestMonitor::scriptFirst()
{
    test::Fixture f;
    QVERIFY(f.load(L(twoDoors)));
    QVERIFY(f.load(L(scriptD2)));
    World world(*f.model);
    const Id script = *f.model->scriptId(L("Через-Д2"));
    const FactId d2 = fact(world, *f.model, L("_СОСТОЯНИЕ_(Д2, Открыта)"));
    const std::vector<FactId> goal{fact(world, *f.model, L("РБ-НА_(П-Сад)"))};
    const auto open = groups(*f.model, {L("Дом"), L("Открыто"), L("Старт")});
    const QStringList viaD2{L("Ехать(Зал, П-Зал, Д2)"), L("Пройти(Зал, Сад, Д2)"),
                            L("Ехать(Сад, Д2, П-Сад)")};

    // Without Scripts the planner goes through Д1, with no control facts (no events).
    MonitorOptions plannerOnly;
    plannerOnly.scriptsFirst = false;
    Simulator planned(world, open, goal, plannerOnly);
    const std::shared_ptr<const ChosenPlan> p = planned.firstPlan();
    QVERIFY(p->found());
    QCOMPARE(p->script, Id(0));
    QCOMPARE(p->plan.steps.size(), std::size_t(3));
    QVERIFY(actions(world, p->plan) != viaD2);
    for (const PlanStep &s : p->plan.steps)
        for (const PlanFact &pf : s.facts)
            QVERIFY(!pf.control);

    // With them, the Script of the same length comes first, with its own lists.
    Simulator sim(world, open, goal);
    const std::shared_ptr<const ChosenPlan> c = sim.firstPlan();
    QVERIFY(c->found());
    QCOMPARE(c->script, script);
    QCOMPARE(actions(world, c->plan), viaD2);
    QVERIFY(listed(c->plan.precondition, d2) && listed(c->plan.precondition, d2)->control);
    QVERIFY(listed(c->plan.steps[0].facts, d2) && listed(c->plan.steps[0].facts, d2)->control);
    QCOMPARE(c->plan.steps[1].facts.size(), std::size_t(1));
    QCOMPARE(c->plan.steps[1].facts[0].control, false);
    QCOMPARE(c->plan.steps[2].facts.size(), std::size_t(1));
    QCOMPARE(c->plan.validity, 100);
    // The agent does the Script and watches its control facts.
    const RunResult r = sim.run(1);
    QVERIFY(r.reached());
    QCOMPARE(r.plans.front()->script, script);
    int watched = 0;
    for (const TraceEntry &e : r.trace)
        watched += e.kind == TraceEntry::Kind::Check && e.when == Moment::During && e.fact == d2;
    QCOMPARE(watched, 2); // during steps 1 and 2
    const Report report(world, sim);
    const QJsonObject plan = report.json(r).value(L("plans"))[0].toObject();
    QCOMPARE(plan.value(L("source")).toString(), L("script"));
    QCOMPARE(plan.value(L("script")).toString(), L("Через-Д2"));
    QVERIFY2(report.text(r).contains(L("hands over the Script Через-Д2: 3 step(s)")),
             qPrintable(report.text(r)));

    // The Script's precondition does not hold (Д2 is not open): the planner's plan.
    Simulator closed(world, groups(*f.model, {L("Дом"), L("Только-Д1"), L("Старт")}), goal);
    const std::shared_ptr<const ChosenPlan> q = closed.firstPlan();
    QVERIFY(q->found());
    QCOMPARE(q->script, Id(0));
    QCOMPARE(actions(world, q->plan).first(), L("Ехать(Зал, П-Зал, Д1)"));
    // A goal the Script does not reach: the planner's.
    Simulator elsewhere(world, open, {fact(world, *f.model, L("РБ-НА_(Д1)"))});
    QCOMPARE(elsewhere.firstPlan()->script, Id(0));
    // A goal that holds already, and still does after the Script: no Script
    // achieves it, and the planner's plan has no step.
    Simulator already(world, open, {fact(world, *f.model, L("_СОСТОЯНИЕ_(Д1, Открыта)"))});
    QCOMPARE(already.firstPlan()->script, Id(0));
    QVERIFY(already.firstPlan()->found());
    QCOMPARE(already.firstPlan()->plan.steps.size(), std::size_t(0));
    QCOMPARE(already.run(1).steps, 0);
}

void TestMonitor::faultsReproduceTheirFailure()
{
    test::Fixture f;
    QVERIFY(f.load(L(twoDoors)));
    QVERIFY(f.load(L(rareClosing)));
    World world(*f.model);
    const FactId d1 = fact(world, *f.model, L("_СОСТОЯНИЕ_(Д1, Открыта)"));
    const FactId d1closed = fact(world, *f.model, L("_СОСТОЯНИЕ_(Д1, Закрыта)"));
    const FactId at1 = fact(world, *f.model, L("РБ-НА_(Д1)"));
    const FactId link = fact(world, *f.model, L("_СОЕДИНЯЕТ_(Д1, Зал, Сад)"));
    Simulator sim(world, groups(*f.model, {L("Дом"), L("Открыто"), L("Старт")}),
                  {fact(world, *f.model, L("РБ-НА_(П-Сад)"))});
    const Plan &plan = sim.firstPlan()->plan;
    QCOMPARE(actions(world, plan).at(1), L("Пройти(Зал, Сад, Д1)"));
    QVERIFY(listed(plan.steps[0].facts, d1)->control);
    QVERIFY(!listed(plan.steps[0].facts, at1)->control);
    QVERIFY(!sim.derived(d1));
    // A seed whose run has no event of its own: what fails is what was injected.
    const std::uint64_t seed = quietSeed(sim);

    struct Case
    {
        Injection in;
        FailureKind kind;
        Moment when;
        RunResult::End end;
    };
    using End = RunResult::End;
    const std::vector<Case> cases{
        {{2, Moment::During, d1}, FailureKind::Control, Moment::During, End::Reached},
        {{2, Moment::Before, d1}, FailureKind::Listed, Moment::Before, End::Reached},
        {{1, Moment::During, d1}, FailureKind::Control, Moment::During, End::Reached},
        // Not listed (it never changes), but the action needs it.
        {{2, Moment::Before, link}, FailureKind::Precondition, Moment::Before, End::Reached},
        // The robot is not where it believes: the Monitor knows of nowhere to start from.
        {{2, Moment::Before, at1}, FailureKind::Listed, Moment::Before, End::NoPlanAfterFailure},
    };
    for (const Case &c : cases) {
        const RunResult r = sim.run(seed, {c.in});
        QVERIFY(!r.failures.empty());
        const Failure &fl = r.failures.front();
        QCOMPARE(fl.kind, c.kind);
        QCOMPARE(fl.when, c.when);
        QCOMPARE(fl.fact, c.in.fact);
        QCOMPARE(fl.runStep, c.in.step);
        QCOMPARE(fl.step, c.in.step);
        QCOMPARE(fl.plan, 1);
        const auto fault = std::find_if(r.trace.begin(), r.trace.end(), [](const TraceEntry &e) {
            return e.kind == TraceEntry::Kind::Fault;
        });
        QVERIFY(fault != r.trace.end());
        QCOMPARE(fault->fact, c.in.fact);
        QCOMPARE(fault->runStep, c.in.step);
        QCOMPARE(fault->when, c.in.when);
        // A closed door, as Дверь-закрылась would leave it: not neither open nor closed.
        if (c.in.fact == d1)
            QCOMPARE(fault->added, std::vector<FactId>{d1closed});
        else
            QVERIFY(fault->added.empty());
        QCOMPARE(r.replans, 1);
        QCOMPARE(count(r, TraceEntry::Kind::Replan), 1);
        // The other door is still there: the Monitor gets round.
        QVERIFY2(r.end == c.end, qPrintable(Report(world, sim).text(r)));
        QVERIFY(r.unapplied.empty());
    }
    // A fault for a step the run never reaches is reported, not silently dropped.
    const RunResult late = sim.run(seed, {{9, Moment::Before, d1}});
    QVERIFY(late.reached());
    QCOMPARE(late.unapplied.size(), std::size_t{1});
    QCOMPARE(late.unapplied.front().step, 9);
    QVERIFY(Report(world, sim).text(late).contains(L("was never injected")));
    // No replan allowed: the fault ends the run.
    MonitorOptions none;
    none.maxReplans = 0;
    Simulator strict(world, sim.context(), sim.goals(), none);
    const RunResult r = strict.run(seed, {{2, Moment::During, d1}});
    QCOMPARE(r.end, RunResult::End::ReplanLimit);
    QCOMPARE(r.replans, 0);
    QCOMPARE(r.steps, 1);
    QCOMPARE(r.trace.back().kind, TraceEntry::Kind::Limit);
    const Statistics s = strict.monteCarlo(seed, 5, {{2, Moment::During, d1}});
    QCOMPARE(s.runs, 5);
    QCOMPARE(s.reached, 0);
    QCOMPARE(s.replanLimit, 5);
}

QTEST_GUILESS_MAIN(TestMonitor)
#include "tst_monitor.moc"
