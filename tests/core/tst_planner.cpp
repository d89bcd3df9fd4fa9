// The planner on the sample apartment and on the paper's §6 example: plans,
// validities, control facts, the paper's format, validate, and the CLI.
#include "export/plandot.h"
#include "notation/apply.h"
#include "notation/loader.h"
#include "reason/graphplan.h"
#include "reason/planformat.h"
#include "reason/planner.h"
#include "reason/stepper.h"
#include "reason/validate.h"
#include "reason/world.h"
#include "testutil.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTest>

using namespace sema;
using namespace sema::reason;
using test::fact;
using test::groups;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

// The world of the paper's plan (§6): its vocabulary, and the facts the
// plan's precondition names, with the map facts its two rules need.
const char *paperWorld = R"(
Группа: План-статьи
  РБ-НАХОДИТСЯ-НА_(Позиция-С)
  РБ-НАХОДИТСЯ-В_(Комната-А)
  _НАХОДИТСЯ-В_(Позиция-С, Комната-А)
  _НАХОДИТСЯ-В_(Дверь-Х, Комната-А)
  _НАХОДИТСЯ-В_(Дверь-Х, Комната-В)
  _НАХОДИТСЯ-В_(Объект-Z, Комната-В)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Х, Открыта) : 70
)";

// The paper's event as the sample writes it: the paper's own (§6) deletes
// «Открота», a typo, so it threatens nothing.
const char *doorEvent = R"(
Событие: Дверь-закрылась
(Параметры: Дверь ?д)
(Предусловие: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?д, Открыта))
(Эффект+: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?д, Закрыта))
(Эффект-: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?д, Открыта))
(Вероятность: 5)
)";

// The robot's room is not stored: a Logic rule derives it from its position,
// and actions change the position. Комната-2 lies between 1 and 3.
const char *derivedRoom = R"(
Термы:
  Место это Терм
  Помещение это Место
  Позиция это Место
  Дверь это Терм
  Состояние это Терм
  Открыта это Состояние
  Комната-1 это Помещение
  Комната-2 это Помещение
  Комната-3 это Помещение
  П1 это Позиция
  П2а это Позиция
  П2б это Позиция
  П3 это Позиция
  Д12 это Дверь
  Д23 это Дверь
Предикаты:
  Позиция РБ-НА_(Позиция)
  Позиция РБ-В_(Помещение)
  Позиция _В_(Позиция, Помещение)
  Позиция _У-ДВЕРИ_(Позиция, Дверь)
  Состояние _СОСТОЯНИЕ_(Дверь, Состояние)
Группа: Мир
  _В_(П1, Комната-1)
  _В_(П2а, Комната-2)
  _В_(П2б, Комната-2)
  _В_(П3, Комната-3)
  _У-ДВЕРИ_(П1, Д12)
  _У-ДВЕРИ_(П2а, Д12)
  _У-ДВЕРИ_(П2б, Д23)
  _У-ДВЕРИ_(П3, Д23)
  _СОСТОЯНИЕ_(Д12, Открыта) : 90
  _СОСТОЯНИЕ_(Д23, Открыта) : 80
  РБ-НА_(П1)
Логика: Комната-робота
(Параметры: Позиция ?п, Помещение ?к)
(Предусловие: РБ-НА_(Позиция ?п) _В_(Позиция ?п, Помещение ?к))
(Эффект+: РБ-В_(Помещение ?к))
Действие: По-комнате
(Параметры: Помещение ?к, Позиция ?от, Позиция ?до)
(Предусловие: РБ-В_(Помещение ?к) РБ-НА_(Позиция ?от) _В_(Позиция ?до, Помещение ?к))
(Эффект+: РБ-НА_(Позиция ?до))
(Эффект-: РБ-НА_(Позиция ?от))
Действие: Через-дверь
(Параметры: Позиция ?от, Позиция ?до, Дверь ?д)
(Предусловие: РБ-НА_(Позиция ?от) _У-ДВЕРИ_(Позиция ?от, Дверь ?д) _У-ДВЕРИ_(Позиция ?до, Дверь ?д) _СОСТОЯНИЕ_(Дверь ?д, Открыта))
(Эффект+: РБ-НА_(Позиция ?до))
(Эффект-: РБ-НА_(Позиция ?от))
)";

} // namespace

class TestPlanner : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::unique_ptr<Database> m_sampleDb;
    std::unique_ptr<Model> m_sample;

    bool loadPaper(test::Fixture &f)
    {
        const Result<QString> vocabulary = notation::readTextFile(
            test::sourcePath(QStringLiteral("tests/data/paper/vocabulary.txt")));
        return vocabulary && f.load(*vocabulary) && f.load(L(paperWorld));
    }

private Q_SLOTS:
    void initTestCase();
    void sampleTasks_data();
    void sampleTasks();
    void sampleTaskPlansValidate();
    void paperPlanWithControlFacts();
    void paperEventWithItsTyposThreatensNothing();
    void factOnlyAnEventChangesIsStillChecked();
    void controlFactIsWatchedUntilItIsUsed();
    void paperPlanAsPrintedFailsAtStep2();
    void validateSaysWhy();
    void derivedFactsAreReDerived();
    void stateStepperAppliesAndGoesBack();
    void planAndPlanningGraphAsDot();
    void noPlanIsProvedWhenGoalsAreReachableOneByOne();
    void cliContract();
};

void TestPlanner::initTestCase()
{
    const QString copy = test::sampleCopy(m_dir, QStringLiteral("apartment.db"));
    auto db = Database::open(copy, Database::Mode::ReadOnly);
    QVERIFY2(db, qPrintable(db.error()));
    m_sampleDb = std::move(db).value();
    m_sample = std::make_unique<Model>(*m_sampleDb);
}

void TestPlanner::sampleTasks_data()
{
    QTest::addColumn<QString>("task");
    QTest::addColumn<int>("steps"); // -1: no plan
    QTest::addColumn<int>("validity");
    // The lengths and validities samples/apartment.txt works out by hand.
    QTest::newRow("kitchen-morning") << L("В-кухню-утром") << 3 << 70;
    QTest::newRow("study-evening") << L("В-кабинет-вечером") << 6 << 70;
    QTest::newRow("balcony") << L("На-балкон-нельзя") << -1 << 0;
    QTest::newRow("draught") << L("Из-кабинета-на-кухню-на-сквозняке") << 7 << 100;
    QTest::newRow("bedroom-light") << L("Выключить-свет-в-спальне") << 6 << 60;
    QTest::newRow("charge-evening") << L("На-зарядку-вечером") << 7 << 70;
    QTest::newRow("bookcase") << L("К-книжному-шкафу") << 1 << 100;
}

void TestPlanner::sampleTasks()
{
    QFETCH(QString, task);
    QFETCH(int, steps);
    QFETCH(int, validity);
    World world(*m_sample);
    const Task t = *m_sample->task(*m_sample->taskId(task));
    const std::vector<FactId> goals = *world.taskGoals(t);
    Planner planner(world);
    const PlanResult r = planner.plan(t.context, goals);
    QVERIFY(r.groundActions > 0);
    if (steps < 0) {
        QCOMPARE(r.outcome, PlanResult::Outcome::NoPlan);
        QCOMPARE(r.unreachable.size(), std::size_t(1));
        QCOMPARE(PlanPrinter(world).fact(r.unreachable.front()),
                 L("РБ-НАХОДИТСЯ-НА_(Позиция-Балкон-Сушилка)"));
        return;
    }
    QCOMPARE(r.outcome, PlanResult::Outcome::Found);
    QCOMPARE(int(r.plan.steps.size()), steps);
    QCOMPARE(r.plan.levels, steps); // one robot: no two steps in parallel
    QCOMPARE(r.plan.validity, validity);
    QVERIFY(r.plan.steps.size() <= std::size_t(t.maxSteps.value_or(1000)));
    QVERIFY(r.plan.validity >= t.minValidity.value_or(0));
    // Each step's validity is what its preconditions have; none below its rule's threshold.
    for (const PlanStep &s : r.plan.steps)
        QVERIFY(s.validity >= world.rule(s.rule)->effectiveThreshold());
}

void TestPlanner::sampleTaskPlansValidate()
{
    // Every plan the planner prints loads back through validate, and is valid.
    for (const Task &t : m_sample->tasks()) {
        if (t.expect == ExpectedOutcome::NoPlan)
            continue;
        World world(*m_sample);
        const std::vector<FactId> goals = *world.taskGoals(t);
        Planner planner(world);
        const PlanResult r = planner.plan(t.context, goals);
        QCOMPARE(r.outcome, PlanResult::Outcome::Found);
        const QString text = PlanPrinter(world).text(r.plan, t.name);
        Result<PlanValidation> v = validatePlan(world, t.context, text);
        QVERIFY2(v, qPrintable(v.error()));
        QVERIFY2(v->valid,
                 qPrintable(t.name + L(": ") +
                            (v->problems.isEmpty() ? QString() : v->problems[0].message)));
        QCOMPARE(v->plan.validity, r.plan.validity);
        QCOMPARE(v->plan.steps.size(), r.plan.steps.size());
    }
}

void TestPlanner::paperPlanWithControlFacts()
{
    test::Fixture f;
    QVERIFY(loadPaper(f));
    QVERIFY(f.load(L(doorEvent)));
    World world(*f.model);
    Planner planner(world);
    const PlanResult r = planner.plan(groups(*f.model, {L("План-статьи")}),
                                      {fact(world, *f.model, L("РБ-НАХОДИТСЯ-В_(Комната-В)"))});
    QCOMPARE(r.outcome, PlanResult::Outcome::Found);
    // The paper's two first steps, with the door a control fact during steps
    // 1 and 2 and not after (§6); its validity is the door's 70.
    QCOMPARE(PlanPrinter(world).text(r.plan, L("Движение-из-Комната-А-в-Комната-В")),
             L("План: Движение-из-Комната-А-в-Комната-В\n"
               "(Предусловие:\n"
               "  РБ-НАХОДИТСЯ-В_(Комната-А)\n"
               "  РБ-НАХОДИТСЯ-НА_(Позиция-С)\n"
               "  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Х, Открыта)*)\n"
               "(1: Движение-РБ-в_от_до_(Комната-А, Позиция-С, Дверь-Х)\n"
               "  РБ-НАХОДИТСЯ-В_(Комната-А)\n"
               "  РБ-НАХОДИТСЯ-У_(Дверь-Х)\n"
               "  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Х, Открыта)*)\n"
               "(2: Движение-РБ-из_в_через_(Комната-А, Комната-В, Дверь-Х)\n"
               "  РБ-НАХОДИТСЯ-В_(Комната-В))\n"));
    QCOMPARE(r.plan.validity, 70);
    QCOMPARE(r.plan.steps[1].validity, 70);
    QCOMPARE(r.plan.steps[0].validity, 100);
    // The English keywords print the same plan.
    QVERIFY(PlanPrinter(world, notation::Language::English)
                .text(r.plan, L("P"))
                .startsWith(L("Plan: P\n(Precondition:\n")));
}

void TestPlanner::paperEventWithItsTyposThreatensNothing()
{
    test::Fixture f;
    QVERIFY(loadPaper(f));
    const Result<QString> event = notation::readTextFile(
        test::sourcePath(QStringLiteral("tests/data/paper/event_door_closed.txt")));
    QVERIFY(event && f.load(*event));
    World world(*f.model);
    Planner planner(world);
    const PlanResult r = planner.plan(groups(*f.model, {L("План-статьи")}),
                                      {fact(world, *f.model, L("РБ-НАХОДИТСЯ-В_(Комната-В)"))});
    QCOMPARE(r.outcome, PlanResult::Outcome::Found);
    QCOMPARE(r.groundEvents, 1);
    // The event deletes «Открота», not «Открыта»: nothing is a control fact.
    for (const PlanFact &pf : r.plan.precondition)
        QVERIFY(!pf.control);
    for (const PlanStep &s : r.plan.steps)
        for (const PlanFact &pf : s.facts)
            QVERIFY(!pf.control);
}

void TestPlanner::factOnlyAnEventChangesIsStillChecked()
{
    // The door certainly open, and no action that opens or closes doors: for
    // the planner the door is map, but the event can still close it.
    test::Fixture f;
    QVERIFY(loadPaper(f));
    QVERIFY(f.load(L("Группа: Дверь-настежь\n  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Х, Открыта)\n")));
    const QList<Id> context = groups(*f.model, {L("План-статьи"), L("Дверь-настежь")});
    auto doorChecks = [&](World &world) {
        Planner planner(world);
        const PlanResult r =
            planner.plan(context, {fact(world, *f.model, L("РБ-НАХОДИТСЯ-В_(Комната-В)"))});
        QStringList out;
        for (const PlanFact &pf : r.plan.precondition)
            if (PlanPrinter(world).fact(pf.fact).contains(L("Дверь-Х, Открыта")))
                out << (pf.control ? L("precondition*") : L("precondition"));
        for (const PlanStep &st : r.plan.steps)
            for (const PlanFact &pf : st.facts)
                if (PlanPrinter(world).fact(pf.fact).contains(L("Дверь-Х, Открыта")))
                    out << (pf.control ? L("step*") : L("step"));
        return out;
    };
    {
        World world(*f.model);
        QCOMPARE(doorChecks(world), QStringList{}); // nothing can change it: not worth checking
    }
    QVERIFY(f.load(L(doorEvent)));
    World world(*f.model);
    QCOMPARE(doorChecks(world), (QStringList{L("precondition*"), L("step*")}));
}

void TestPlanner::controlFactIsWatchedUntilItIsUsed()
{
    // The draught plan passes the kitchen door at step 6: a draught can shut it
    // at any time, so every list up to the one before step 6 watches it, and
    // none after it.
    World world(*m_sample);
    const Task t = *m_sample->task(*m_sample->taskId(L("Из-кабинета-на-кухню-на-сквозняке")));
    const std::vector<FactId> goals = *world.taskGoals(t);
    Planner planner(world);
    const PlanResult r = planner.plan(t.context, goals);
    QCOMPARE(r.outcome, PlanResult::Outcome::Found);
    QCOMPARE(PlanPrinter(world).action(r.plan.steps[5]),
             L("Движение-РБ-из_в_через_(Прихожая, Кухня, Дверь-кухни)"));
    const FactId door = fact(world, *m_sample, L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта)"));
    auto watched = [&](const std::vector<PlanFact> &list) {
        return std::any_of(list.begin(), list.end(),
                           [&](const PlanFact &pf) { return pf.fact == door && pf.control; });
    };
    QVERIFY(watched(r.plan.precondition));
    for (int i = 0; i < 5; ++i)
        QVERIFY2(watched(r.plan.steps[i].facts), qPrintable(QString::number(i + 1)));
    for (int i = 5; i < 7; ++i)
        QVERIFY(std::none_of(r.plan.steps[i].facts.begin(), r.plan.steps[i].facts.end(),
                             [&](const PlanFact &pf) { return pf.fact == door; }));
}

void TestPlanner::paperPlanAsPrintedFailsAtStep2()
{
    test::Fixture f;
    QVERIFY(loadPaper(f));
    World world(*f.model);
    const Result<QString> text = notation::readTextFile(
        test::sourcePath(QStringLiteral("tests/data/paper/plan_room_a_to_b.txt")));
    QVERIFY(text);
    Result<PlanValidation> v =
        validatePlan(world, groups(*f.model, {L("План-статьи")}), *text, L("plan.txt"));
    QVERIFY2(v, qPrintable(v.error()));
    QVERIFY(!v->valid);
    // Step 2 lists РБ-2-НАХОДИТСЯ-У_, which no action makes true.
    QCOMPARE(v->problems.size(), 2);
    QCOMPARE(v->problems[0].step, 2);
    QVERIFY2(v->problems[0].message.contains(L("РБ-2-НАХОДИТСЯ-У_(Дверь-Х)")),
             qPrintable(v->problems[0].message));
    QCOMPARE(v->problems[0].line, 27);
    // With the paper's spelling fixed, the plan is valid up to its sub-plan.
    QString fixed = *text;
    fixed.replace(L("РБ-2-НАХОДИТСЯ"), L("РБ-НАХОДИТСЯ"));
    v = validatePlan(world, groups(*f.model, {L("План-статьи")}), fixed);
    QVERIFY2(v && v->valid, qPrintable(v ? v->problems.value(0).message : v.error()));
    QCOMPARE(v->plan.steps.size(), std::size_t(2)); // the sub-plan has no steps
    QCOMPARE(v->plan.validity, 70);
}

void TestPlanner::validateSaysWhy()
{
    World world(*m_sample);
    const QList<Id> evening =
        groups(*m_sample, {L("Стационарная-модель"), L("Вечер"), L("Старт-Док")});
    const QList<Id> morning =
        groups(*m_sample, {L("Стационарная-модель"), L("Утро"), L("Старт-Док")});
    const QString plan = L("План: П\n(Предусловие: РБ-НАХОДИТСЯ-НА_(Позиция-Прихожая-Док))\n"
                           "(1: Движение-РБ-в_от_до_(Прихожая, Позиция-Прихожая-Док, "
                           "Дверь-коридора))\n"
                           "(2: Движение-РБ-из_в_через_(Прихожая, Коридор, Дверь-коридора))\n"
                           "(3: Движение-РБ-в_от-двери_до-двери_(Коридор, Дверь-коридора, "
                           "Дверь-кабинета))\n"
                           "(4: Движение-РБ-из_в_через_(Коридор, Кабинет, Дверь-кабинета))\n");
    // In the morning the study's door is open (80): valid, validity 80.
    Result<PlanValidation> v = validatePlan(world, morning, plan);
    QVERIFY(v && v->valid);
    QCOMPARE(v->plan.validity, 80);
    // In the evening it is open at 30, below the threshold 50: both numbers.
    v = validatePlan(world, evening, plan);
    QVERIFY(v && !v->valid);
    QCOMPARE(v->problems.size(), 1);
    QCOMPARE(v->problems[0].step, 4);
    QVERIFY2(v->problems[0].message.contains(L("validity 30, below the rule's threshold 50")),
             qPrintable(v->problems[0].message));
    // A window is not a door.
    QString window = plan;
    window.replace(L("Дверь-коридора))\n(2"), L("Окно-кухни))\n(2"));
    v = validatePlan(world, morning, window);
    QVERIFY(v && !v->valid);
    QCOMPARE(v->problems[0].step, 1);
    QVERIFY2(v->problems[0].message.contains(L("Окно-кухни does not fit parameter ?до")),
             qPrintable(v->problems[0].message));
    // Passing the same door twice: the first pass left the corridor.
    QString twice = plan;
    twice.replace(L("(3: Движение-РБ-в_от-двери_до-двери_(Коридор, Дверь-коридора, "
                    "Дверь-кабинета))"),
                  L("(3: Движение-РБ-из_в_через_(Прихожая, Коридор, Дверь-коридора))"));
    v = validatePlan(world, morning, twice);
    QVERIFY(v && !v->valid);
    QCOMPARE(v->problems[0].step, 3);
    QVERIFY2(v->problems[0].message.contains(L("РБ-НАХОДИТСЯ-В_(Прихожая)")) &&
                 v->problems[0].message.contains(L("step 2 made it false")),
             qPrintable(v->problems[0].message));
    // Not a plan at all: an error, not a problem.
    QVERIFY(!validatePlan(world, morning, L("Термы:\n  А это Терм\n")));
}

void TestPlanner::derivedFactsAreReDerived()
{
    test::Fixture f;
    QVERIFY(f.load(L(derivedRoom)));
    World world(*f.model);
    Planner planner(world);
    const QList<Id> context = groups(*f.model, {L("Мир")});
    // A derived goal: the robot is in Комната-3 once it stands on П3.
    PlanResult r = planner.plan(context, {fact(world, *f.model, L("РБ-В_(Комната-3)"))});
    QCOMPARE(r.outcome, PlanResult::Outcome::Found);
    QVERIFY(r.groundDerivations > 0);
    QCOMPARE(r.plan.levels, 3); // П1 → П2а (door), П2а → П2б (room), П2б → П3 (door)
    QCOMPARE(r.plan.validity, 80);
    const PlanPrinter printer(world);
    QCOMPARE(printer.action(r.plan.steps[1]), L("По-комнате(Комната-2, П2а, П2б)"));
    // Step 2 needs the derived РБ-В_(Комната-2): it is listed after step 1.
    QStringList after1;
    for (const PlanFact &pf : r.plan.steps[0].facts)
        after1 << printer.fact(pf.fact);
    QVERIFY2(after1.contains(L("РБ-В_(Комната-2)")), qPrintable(after1.join(L("; "))));
    // The plan validates; moving by room in Комната-1 after leaving it does not:
    // the derived fact went away with the position it came from.
    const QString text = printer.text(r.plan, L("П"));
    Result<PlanValidation> v = validatePlan(world, context, text);
    QVERIFY2(v && v->valid, qPrintable(v ? v->problems.value(0).message : v.error()));
    v = validatePlan(world, context,
                     L("План: П\n(Предусловие: )\n(1: Через-дверь(П1, П2а, Д12))\n"
                       "(2: По-комнате(Комната-1, П2а, П1))\n"));
    QVERIFY(v && !v->valid);
    QCOMPARE(v->problems[0].step, 2);
    QVERIFY2(v->problems[0].message.contains(L("РБ-В_(Комната-1)")),
             qPrintable(v->problems[0].message));
}

void TestPlanner::stateStepperAppliesAndGoesBack()
{
    test::Fixture f;
    QVERIFY(f.load(L(derivedRoom)));
    World world(*f.model);
    const QList<Id> context = groups(*f.model, {L("Мир")});
    StateStepper stepper(world, context);
    const PlanPrinter printer(world);
    const FactId room1 = fact(world, *f.model, L("РБ-В_(Комната-1)"));
    const FactId room2 = fact(world, *f.model, L("РБ-В_(Комната-2)"));
    const FactId atP1 = fact(world, *f.model, L("РБ-НА_(П1)"));
    // The robot's room is derived, its position is the context's.
    QCOMPARE(validityOf(stepper.state(), room1), 100);
    QVERIFY(stepper.derived(room1));
    QVERIFY(!stepper.derived(atP1));
    // What applies at П1: the derivation of its room, and the door to П2а (at
    // the door's 90), never the door to П3.
    QStringList actions;
    int doorValidity = 0;
    for (const Applicable &a : stepper.applicable()) {
        actions << printer.action(a.rule.rule, a.rule.binding);
        if (printer.action(a.rule.rule, a.rule.binding) == L("Через-дверь(П1, П2а, Д12)"))
            doorValidity = a.validity;
    }
    QVERIFY2(actions.contains(L("Комната-робота(П1, Комната-1)")),
             qPrintable(actions.join(L("; "))));
    QVERIFY2(actions.contains(L("Через-дверь(П1, П2а, Д12)")), qPrintable(actions.join(L("; "))));
    QVERIFY(!actions.contains(L("Через-дверь(П2б, П3, Д23)")));
    QCOMPARE(doorValidity, 90);
    // Through the door: at П2а with validity 90, in Комната-2 by derivation, no
    // longer in Комната-1.
    QVERIFY(stepper.apply(
        *f.model->ruleId(L("Через-дверь")),
        {*f.model->termId(L("П1")), *f.model->termId(L("П2а")), *f.model->termId(L("Д12"))}));
    QCOMPARE(stepper.depth(), 1);
    const FactId atP2a = fact(world, *f.model, L("РБ-НА_(П2а)"));
    QCOMPARE(validityOf(stepper.state(), atP2a), 90);
    QCOMPARE(validityOf(stepper.state(), room2), 90);
    QVERIFY(stepper.derived(room2));
    QVERIFY(!stepper.derived(atP2a));
    QVERIFY(!stepper.state().contains(room1));
    QVERIFY(std::find(stepper.removed().begin(), stepper.removed().end(), room1) !=
            stepper.removed().end());
    QVERIFY(std::find(stepper.added().begin(), stepper.added().end(), room2) !=
            stepper.added().end());
    QCOMPARE(stepper.path().size(), std::size_t(1));
    // And back to where it started.
    QVERIFY(stepper.back());
    QVERIFY(!stepper.back());
    QCOMPARE(validityOf(stepper.state(), room1), 100);
    QVERIFY(!stepper.state().contains(atP2a));
    // A rule that cannot be bound to the terms given changes nothing.
    QVERIFY(!stepper.apply(*f.model->ruleId(L("Через-дверь")), {}));
    QCOMPARE(stepper.depth(), 0);
}

void TestPlanner::planAndPlanningGraphAsDot()
{
    test::Fixture f;
    QVERIFY(loadPaper(f));
    QVERIFY(f.load(L(doorEvent)));
    World world(*f.model);
    Planner planner(world);
    const std::vector<FactId> goals{fact(world, *f.model, L("РБ-НАХОДИТСЯ-В_(Комната-В)"))};
    const PlanResult r = planner.plan(groups(*f.model, {L("План-статьи")}), goals);
    QCOMPARE(r.outcome, PlanResult::Outcome::Found);
    const QList<Id> context = groups(*f.model, {L("План-статьи")});
    const PlanGraph planGraph = planDot(world, planner.grounding(), r.plan, goals, context);
    const QString dot = QString::fromUtf8(planGraph.graph.dot);
    for (const char *id : {"step-1", "step-2", "goal", "event-0"})
        QVERIFY2(planGraph.graph.nodeIds.contains(L(id)), id);
    QCOMPARE(planGraph.graph.nodeIds.size(), planGraph.nodes.size());
    // The door comes from the context's group through a fact node to step 2,
    // a control link, in red, with the event that threatens it beside it.
    const QString group = QStringLiteral("group-%1").arg(context[0]);
    QCOMPARE(planGraph.nodes.value(group).kind, PlanNode::Kind::Group);
    QCOMPARE(planGraph.nodes.value(L("step-2")).kind, PlanNode::Kind::Step);
    QCOMPARE(planGraph.nodes.value(L("step-2")).id, r.plan.steps[1].rule);
    const FactId door = fact(world, *f.model, L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Х, Открыта)"));
    const QString doorNode = QStringLiteral("fact-%1-%2").arg(group).arg(door);
    QCOMPARE(planGraph.nodes.value(doorNode).kind, PlanNode::Kind::Fact);
    QCOMPARE(planGraph.nodes.value(doorNode).fact, door);
    QVERIFY2(dot.contains(QStringLiteral("\"%1\" -> \"%2\" [arrowhead=none]").arg(group, doorNode)),
             qPrintable(dot));
    QVERIFY2(
        dot.contains(
            QStringLiteral("\"%1\" -> \"step-2\" [label=\"*\", color=\"#c0392b\"").arg(doorNode)),
        qPrintable(dot));
    QVERIFY2(dot.contains(QStringLiteral("\"event-0\" -> \"%1\"").arg(doorNode)), qPrintable(dot));
    QVERIFY2(dot.contains(QStringLiteral("{ rank=same; \"event-0\"; \"%1\"; }").arg(doorNode)),
             qPrintable(dot));
    QCOMPARE(planGraph.nodes.value(L("event-0")).kind, PlanNode::Kind::Event);
    QVERIFY2(dot.contains(L("Дверь-закрылась(Дверь-Х)\\nprobability 5%")), qPrintable(dot));
    // Step 1 supplies step 2 the position at the door.
    const FactId atDoor = fact(world, *f.model, L("РБ-НАХОДИТСЯ-У_(Дверь-Х)"));
    QVERIFY2(dot.contains(QStringLiteral("\"step-1\" -> \"fact-step-1-%1\"").arg(atDoor)),
             qPrintable(dot));
    QVERIFY2(dot.contains(QStringLiteral("\"fact-step-1-%1\" -> \"step-2\";").arg(atDoor)),
             qPrintable(dot));
    const FactId inB = fact(world, *f.model, L("РБ-НАХОДИТСЯ-В_(Комната-В)"));
    QVERIFY2(dot.contains(QStringLiteral("\"fact-step-2-%1\" -> \"goal\";").arg(inB)),
             qPrintable(dot));
    // Every edge joins two drawn nodes: no node Graphviz would make up.
    static const QRegularExpression planEdge(QStringLiteral("\"([^\"]+)\" -> \"([^\"]+)\""));
    for (auto it = planEdge.globalMatch(dot); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        QVERIFY2(planGraph.nodes.contains(m.captured(1)) && planGraph.nodes.contains(m.captured(2)),
                 qPrintable(m.captured(0)));
    }
    // The planning graph: three fact levels, the plan's actions in bold.
    QVERIFY(r.graph);
    const DotGraph pg = planningGraphDot(world, planner.grounding(), *r.graph, &r.plan);
    const QString pgDot = QString::fromUtf8(pg.dot);
    for (const char *cluster :
         {"cluster-f-0", "cluster-a-0", "cluster-f-1", "cluster-a-1", "cluster-f-2"})
        QVERIFY2(pgDot.contains(L(cluster)), cluster);
    QVERIFY(!pgDot.contains(L("cluster-f-3")));
    QVERIFY2(pgDot.contains(L("Движение-РБ-из_в_через_(Комната-А, Комната-В, Дверь-Х)\", "
                              "style=\"rounded,bold,filled\"")),
             qPrintable(pgDot));
    // Every edge joins two drawn nodes: no node Graphviz would make up.
    static const QRegularExpression edge(QStringLiteral("\"([^\"]+)\" -> \"([^\"]+)\""));
    for (auto it = edge.globalMatch(pgDot); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        QVERIFY2(pg.nodeIds.contains(m.captured(1)) && pg.nodeIds.contains(m.captured(2)),
                 qPrintable(m.captured(0)));
    }
    // Each level counts what it holds; the goal appears at the plan's last level.
    static const QRegularExpression level(QStringLiteral("Facts, level 2: (\\d+) of (\\d+) shown"));
    const QRegularExpressionMatch counts = level.match(pgDot);
    QVERIFY2(counts.hasMatch(), qPrintable(pgDot));
    QVERIFY(counts.captured(1).toInt() <= counts.captured(2).toInt());
    QVERIFY2(pgDot.contains(L("Facts, level 2: %1 of %2 shown\\nthe goals first appear")
                                .arg(counts.captured(1), counts.captured(2))),
             qPrintable(pgDot));
    QVERIFY(!pgDot.contains(L("constraint=false")));
    // Mutexes on demand: in room А and in room В never hold together, so
    // there is no plan for both, and the graph shows why.
    const std::vector<FactId> both{inB, fact(world, *f.model, L("РБ-НАХОДИТСЯ-В_(Комната-А)"))};
    const PlanResult none = planner.plan(context, both);
    QCOMPARE(none.outcome, PlanResult::Outcome::NoPlan);
    QVERIFY(none.graph);
    PlanningGraphView withMutexes;
    withMutexes.mutexes = true;
    const QString mutexDot = QString::fromUtf8(
        planningGraphDot(world, planner.grounding(), *none.graph, nullptr, withMutexes).dot);
    const int top = none.graph->graph->levelsBuilt();
    const QString
        a = QStringLiteral("f-%1-%2").arg(top),
        mutexEdge = QStringLiteral(
            "\"%1\" -> \"%2\" [dir=none, style=dashed, color=\"#c0392b\", constraint=false]");
    const int inBx = int(std::find(none.graph->fluent.begin(), none.graph->fluent.end(), inB) -
                         none.graph->fluent.begin()) *
                     int(none.graph->levels.size());
    const int inAx = int(std::find(none.graph->fluent.begin(), none.graph->fluent.end(), both[1]) -
                         none.graph->fluent.begin()) *
                     int(none.graph->levels.size());
    QVERIFY2(
        mutexDot.contains(mutexEdge.arg(a.arg(std::min(inAx, inBx)), a.arg(std::max(inAx, inBx)))),
        qPrintable(mutexDot));
    QVERIFY(
        !QString::fromUtf8(planningGraphDot(world, planner.grounding(), *none.graph, nullptr).dot)
             .contains(L("style=dashed, color=\"#c0392b\"")));
}

void TestPlanner::noPlanIsProvedWhenGoalsAreReachableOneByOne()
{
    // Three things for two shelves: any two fit, all three never do. No two
    // goals are mutex, so only the search can tell.
    test::Fixture f;
    QVERIFY(f.load(L(R"(
Термы:
  Вещь это Терм
  Полка это Терм
  Книга-1 это Вещь
  Книга-2 это Вещь
  Книга-3 это Вещь
  Полка-1 это Полка
  Полка-2 это Полка
Предикаты:
  Состояние _СВОБОДНА_(Полка)
  Позиция _НА_(Вещь, Полка)
Группа: Старт
  _СВОБОДНА_(Полка-1)
  _СВОБОДНА_(Полка-2)
Действие: Поставить
(Параметры: Вещь ?в, Полка ?п)
(Предусловие: _СВОБОДНА_(Полка ?п))
(Эффект+: _НА_(Вещь ?в, Полка ?п))
(Эффект-: _СВОБОДНА_(Полка ?п))
)")));
    World world(*f.model);
    Planner planner(world);
    const QList<Id> context = groups(*f.model, {L("Старт")});
    PlanResult r = planner.plan(context, {fact(world, *f.model, L("_НА_(Книга-1, Полка-1)")),
                                          fact(world, *f.model, L("_НА_(Книга-2, Полка-2)"))});
    QCOMPARE(r.outcome, PlanResult::Outcome::Found);
    QCOMPARE(r.plan.levels, 1); // both at once
    r = planner.plan(context, {fact(world, *f.model, L("_НА_(Книга-1, Полка-1)")),
                               fact(world, *f.model, L("_НА_(Книга-2, Полка-2)")),
                               fact(world, *f.model, L("_НА_(Книга-3, Полка-1)"))});
    QCOMPARE(r.outcome, PlanResult::Outcome::NoPlan);
    QVERIFY(r.unreachable.empty());
    QVERIFY(r.goalsConflict);
    QVERIFY(r.levelOff >= 0);
}

void TestPlanner::cliContract()
{
    const QString db = m_sampleDb->path();
    QString out, err;
    const QStringList kitchen{L("plan"),      db,
                              L("--context"), L("Стационарная-модель,Утро,Старт-Док"),
                              L("--goal"),    L("РБ-НАХОДИТСЯ-НА_(Позиция-Кухня-Холодильник)")};
    QCOMPARE(test::runCli(kitchen, &out, &err), 0);
    QVERIFY2(out.contains(L("(3: Движение-РБ-в_от-двери_до-позиции_(Кухня, Дверь-кухни, "
                            "Позиция-Кухня-Холодильник)")),
             qPrintable(out));
    // The printed plan is valid, through the CLI too.
    const QString planFile = m_dir.filePath(QStringLiteral("план.txt"));
    QFile pf(planFile);
    QVERIFY(pf.open(QIODevice::WriteOnly));
    pf.write(out.toUtf8());
    pf.close();
    QCOMPARE(test::runCli({L("validate"), db, planFile, L("--context"),
                           L("Стационарная-модель,Утро,Старт-Док")},
                          &out, &err),
             0);
    QVERIFY2(out.contains(L("valid: 3 step(s), validity 70")), qPrintable(out));
    QCOMPARE(test::runCli({L("validate"), db, planFile, L("--context"),
                           L("Стационарная-модель,Вечер,Старт-Док")},
                          &out, &err),
             0); // the kitchen door is open at 80 in the evening
    QCOMPARE(test::runCli(
                 {L("validate"), db, planFile, L("--context"), L("Стационарная-модель,Старт-Док")},
                 &out, &err),
             1); // no door state at all
    QVERIFY2(out.contains(L(":6:3: precondition: the plan checks _НАХОДИТСЯ-В-СОСТОЯНИИ_"
                            "(Дверь-кухни, Открыта) here, but it is false at this point")),
             qPrintable(out));

    // The plan and its planning graph drawn by Graphviz, in-process.
    const QString svg = m_dir.filePath(QStringLiteral("план.svg"));
    const QString graphSvg = m_dir.filePath(QStringLiteral("граф.svg"));
    QCOMPARE(test::runCli(kitchen + QStringList{L("--svg"), svg, L("--graph-svg"), graphSvg}, &out,
                          &err),
             0);
    for (const QString &file : {svg, graphSvg}) {
        const QString text = QString::fromUtf8(test::readBytes(file));
        // Graphviz writes '-' as "&#45;" in SVG text.
        QVERIFY2(text.contains(L("<svg")) && text.contains(L("Движение&#45;РБ&#45;из_в_через_")),
                 qPrintable(file));
    }
    QVERIFY(QString::fromUtf8(test::readBytes(svg)).contains(L("<title>step&#45;3</title>")));
    QCOMPARE(test::runCli({L("plan"), db, L("--task"), L("На-балкон-нельзя"), L("--svg"), svg},
                          &out, &err),
             3);

    // JSON: DESIGN §5's fields.
    QCOMPARE(test::runCli(kitchen + QStringList{L("--json")}, &out, &err), 0);
    const QJsonObject o = QJsonDocument::fromJson(out.toUtf8()).object();
    QCOMPARE(o.value(L("found")).toBool(), true);
    QCOMPARE(o.value(L("length")).toInt(), 3);
    QCOMPARE(o.value(L("validity")).toInt(), 70);
    const QJsonArray pre = o.value(L("precondition")).toArray();
    QCOMPARE(pre.size(), 3);
    QCOMPARE(pre[2].toObject().value(L("fact")).toString(),
             L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта)"));
    QCOMPARE(pre[2].toObject().value(L("control")).toBool(), true);
    const QJsonArray steps = o.value(L("steps")).toArray();
    QCOMPARE(steps.size(), 3);
    QCOMPARE(steps[0].toObject().value(L("no")).toInt(), 1);
    QCOMPARE(steps[0].toObject().value(L("action")).toString(), L("Движение-РБ-в_от_до_"));
    QCOMPARE(steps[0].toObject().value(L("terms")).toArray().size(), 3);
    QVERIFY(steps[0].toObject().value(L("facts")).toArray().size() > 0);

    // No plan: exit 3, the unreachable goal named.
    QCOMPARE(test::runCli({L("plan"), db, L("--task"), L("На-балкон-нельзя")}, &out, &err), 3);
    QVERIFY2(err.contains(L("РБ-НАХОДИТСЯ-НА_(Позиция-Балкон-Сушилка) can never hold")),
             qPrintable(err));
    // A malformed goal: exit 2, the column of the offending character.
    QCOMPARE(test::runCli({L("plan"), db, L("--context"), L("Утро"), L("--goal"),
                           L("РБ-НАХОДИТСЯ-НА_(Позиция-Кухня")},
                          &out, &err),
             2);
    QVERIFY2(err.contains(L("column")), qPrintable(err));
    QCOMPARE(test::runCli({L("plan"), db, L("--context"), L("Утро"), L("--goal"),
                           L("РБ-НАХОДИТСЯ-НА_(Позиция-Кухнн)")},
                          &out, &err),
             2);
    QVERIFY2(err.contains(L("column 18")) && err.contains(L("Позиция-Кухнн")), qPrintable(err));
    // Groups by numeric ID work as names do; an unknown group is named.
    QCOMPARE(test::runCli({L("plan"), db, L("--context"), L("Нет-такой"), L("--goal"),
                           L("РБ-НАХОДИТСЯ-НА_(Позиция-Кухня-Холодильник)")},
                          &out, &err),
             2);
    QVERIFY2(err.contains(L("no group 'Нет-такой'")), qPrintable(err));
    const QString ids = QStringLiteral("%1,%2,%3")
                            .arg(*m_sample->groupId(L("Стационарная-модель")))
                            .arg(*m_sample->groupId(L("Утро")))
                            .arg(*m_sample->groupId(L("Старт-Док")));
    QCOMPARE(test::runCli({L("plan"), db, L("--context"), ids, L("--goal"),
                           L("РБ-НАХОДИТСЯ-НА_(Позиция-Кухня-Холодильник)"), L("--json")},
                          &out, &err),
             0);
    QCOMPARE(QJsonDocument::fromJson(out.toUtf8()).object().value(L("validity")).toInt(), 70);
}

QTEST_GUILESS_MAIN(TestPlanner)
#include "tst_planner.moc"
