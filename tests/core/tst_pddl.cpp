// export --pddl: the files parse as STRIPS PDDL, every name is declared and
// valid, and the planning problem is Sema's (its plans simulate to the goal;
// thresholds are kept where they make a difference).
#include "export/pddl.h"
#include "pddlreader.h"
#include "reason/planner.h"
#include "reason/world.h"
#include "testutil.h"

#include <QDir>
#include <QFile>
#include <QTest>

using namespace sema;
namespace tp = sema::test::pddl;

namespace {

// Sema's plan step by step in the PDDL: each step as the highest copy of its
// action that applies (a higher copy leaves a superset of the facts).
QString simulate(const pddl::Export &e, const tp::Task &t, const reason::Plan &plan)
{
    tp::State s = tp::initialState(t);
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        const reason::PlanStep &step = plan.steps[i];
        const QStringList params = e.parameters.value(step.rule);
        QStringList objects;
        for (qsizetype k = 0; k < params.size(); ++k)
            if (!params[k].isEmpty())
                objects << e.objects.value(step.terms[k]);
        const QStringList names = e.actions.value(step.rule);
        bool done = false;
        for (qsizetype l = names.size() - 1; l >= 0 && !done; --l)
            done = !names[l].isEmpty() && tp::apply(t, names[l], objects, s);
        if (!done)
            return QStringLiteral("step %1 (%2 %3) does not apply")
                .arg(i + 1)
                .arg(names.value(0), objects.join(QLatin1Char(' ')));
    }
    return tp::holds(t, s, t.goal) ? QString() : QStringLiteral("the goal does not hold");
}

tp::Task readExport(const pddl::Export &e)
{
    QStringList errors;
    std::optional<tp::Task> t = tp::read(e.domain, e.problem, errors);
    if (!errors.isEmpty() || !t)
        qWarning("%s", qPrintable(errors.join(QLatin1Char('\n'))));
    [&] {
        QVERIFY2(errors.isEmpty(), qPrintable(errors.value(0)));
        QVERIFY(t.has_value());
    }();
    return t.value_or(tp::Task{});
}

// Three rooms: А–Б–В through doors open for sure, and a short cut А–В
// through a door open with validity `shortcut`. Pressing the button in В
// needs threshold 80; Нажатие_ has a fixed constant parameter.
QString rooms(int shortcut)
{
    return QStringLiteral(R"(
Предикаты:
  Позиция РБ-В_(Комната)
  Позиция _ВЕДЁТ_(Дверь, Комната, Комната)
  Состояние _ОТКРЫТА_(Дверь)
  Состояние _НАЖАТА_(Кнопка)
  Позиция _КНОПКА-В_(Кнопка, Комната)
Термы:
  Комната это Терм
  Дверь это Терм
  Кнопка это Терм
  А это Комната
  Б это Комната
  В это Комната
  Д-АБ это Дверь
  Д-БВ это Дверь
  Д-АВ это Дверь
  Кнопка-В это Кнопка
Группа: Карта
  _ВЕДЁТ_(Д-АБ, А, Б)
  _ВЕДЁТ_(Д-БВ, Б, В)
  _ВЕДЁТ_(Д-АВ, А, В)
  _КНОПКА-В_(Кнопка-В, В)
  _ОТКРЫТА_(Д-АБ)
  _ОТКРЫТА_(Д-БВ)
  _ОТКРЫТА_(Д-АВ) : %1
  РБ-В_(А)
Действие: Проезд_из_в_
(Параметры: Дверь ?д, Комната ?из, Комната ?в)
(Предусловие: РБ-В_(?из) _ВЕДЁТ_(?д, ?из, ?в) _ОТКРЫТА_(?д))
(Эффект+: РБ-В_(?в))
(Эффект-: РБ-В_(?из))
Действие: Нажатие_
(Параметры: Кнопка-В, Комната ?м)
(Предусловие: РБ-В_(?м) _КНОПКА-В_(Кнопка-В, ?м))
(Эффект+: _НАЖАТА_(Кнопка-В))
(Порог: 80)
Событие: Дверь-захлопнулась
(Параметры: Дверь ?д)
(Предусловие: _ОТКРЫТА_(?д))
(Эффект-: _ОТКРЫТА_(?д))
(Вероятность: 5)
)")
        .arg(shortcut);
}

} // namespace

class TestPddl : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString sample() const { return m_dir.filePath(QStringLiteral("apartment.db")); }

private Q_SLOTS:
    void initTestCase();
    void identifiers();
    void everySampleTaskExportsSemasProblem();
    void namesAreUniqueStableAndAscii();
    void thresholdsThatMatterAreKept();
    void oneLevelWhenThresholdsChangeNothing();
    void cliWritesBothFilesAtomically();
    void cliBadUsage();
};

void TestPddl::initTestCase()
{
    QVERIFY(m_dir.isValid());
    QVERIFY(QFile::copy(QStringLiteral(SEMA_SAMPLE_DB), sample()));
}

void TestPddl::identifiers()
{
    const QString t = QStringLiteral("t");
    QCOMPARE(pddl::identifier(QStringLiteral("_ИМЕЕТ_=_"), t), QStringLiteral("imeet_eq"));
    QCOMPARE(pddl::identifier(QStringLiteral("ДИСТАНЦИЯ-ОТ-РБ-ДО_<_"), t),
             QStringLiteral("distantsiya-ot-rb-do_lt"));
    QCOMPARE(pddl::identifier(QStringLiteral("Щётка-Объём"), t), QStringLiteral("shchetka-obem"));
    QCOMPARE(pddl::identifier(QStringLiteral("40"), t), QStringLiteral("t-40"));
    QCOMPARE(pddl::identifier(QStringLiteral("2.2-метра"), t), QStringLiteral("t-2_2-metra"));
    QCOMPARE(pddl::identifier(QStringLiteral("?от"), QStringLiteral("v")), QStringLiteral("ot"));
    QCOMPARE(pddl::identifier(QStringLiteral("Café a<b"), t), QStringLiteral("cafe_a_lt_b"));
    QCOMPARE(pddl::identifier(QStringLiteral("_"), t), QStringLiteral("t"));
}

void TestPddl::everySampleTaskExportsSemasProblem()
{
    auto db = Database::open(sample(), Database::Mode::ReadOnly);
    QVERIFY2(db, qPrintable(db.error()));
    Model model(*db.value());
    reason::World world(model);
    const QList<Task> tasks = model.tasks();
    QVERIFY(tasks.size() >= 7);
    int planned = 0, unsolvable = 0, multiLevel = 0;
    for (const Task &task : tasks) {
        const std::vector<reason::FactId> goals = *world.taskGoals(task);
        const pddl::Export e =
            pddl::exportPddl(world, {task.context, goals, QStringLiteral("apartment"), task.name});
        QVERIFY2(e.warnings.isEmpty(), qPrintable(e.warnings.value(0)));
        const tp::Task t = readExport(e);
        if (QTest::currentTestFailed())
            QFAIL(qPrintable(task.name));
        QCOMPARE(t.goal.size(), static_cast<qsizetype>(goals.size()));
        QVERIFY(!t.actions.isEmpty());
        multiLevel += e.levels.size() > 1 ? 1 : 0;
        // The left-out rules are named with why.
        QVERIFY(e.domain.contains(QStringLiteral("; left out: Событие: Дверь_закрылась")));
        QVERIFY(e.domain.contains(QStringLiteral(
            "; left out: Действие: Остановка-из-за-близости-препятствия — a reflex")));

        reason::Planner planner(world);
        const reason::PlanResult r = planner.plan(task.context, goals);
        if (task.expect == ExpectedOutcome::Plan) {
            QVERIFY2(r.outcome == reason::PlanResult::Outcome::Found, qPrintable(task.name));
            const QString failure = simulate(e, t, r.plan);
            QVERIFY2(failure.isEmpty(), qPrintable(task.name + QStringLiteral(": ") + failure));
            ++planned;
        } else {
            QVERIFY2(r.outcome == reason::PlanResult::Outcome::NoPlan, qPrintable(task.name));
            // Not even the delete relaxation of the PDDL reaches the goal.
            const tp::State reach = tp::relaxedClosure(t);
            QVERIFY2(!tp::holds(t, reach, t.goal), qPrintable(task.name));
            ++unsolvable;
        }
    }
    QCOMPARE(unsolvable, 1);
    QCOMPARE(planned, static_cast<int>(tasks.size()) - 1);
    QVERIFY(multiLevel > 0); // Вечер holds facts at 50, below the threshold 60 of Открывание-двери_
}

void TestPddl::namesAreUniqueStableAndAscii()
{
    auto db = Database::open(sample(), Database::Mode::ReadOnly);
    QVERIFY(db);
    Model model(*db.value());
    reason::World world(model);
    const Task morning = *model.task(*model.taskId(QStringLiteral("В-кухню-утром")));
    const Task evening = *model.task(*model.taskId(QStringLiteral("В-кабинет-вечером")));
    auto exportOf = [&](const Task &task) {
        const std::vector<reason::FactId> goals = *world.taskGoals(task);
        return pddl::exportPddl(world, {task.context, goals, QStringLiteral("apartment"), {}});
    };
    const pddl::Export a = exportOf(morning), b = exportOf(evening);
    QCOMPARE(exportOf(morning).domain, a.domain); // deterministic
    QCOMPARE(exportOf(morning).problem, a.problem);
    QCOMPARE(a.objects, b.objects); // a term's name does not depend on the context
    QCOMPARE(a.objects.size(), model.terms().size());
    QSet<QString> objects, predicates, actions;
    static const QRegularExpression name(QStringLiteral("^[a-z][a-z0-9_-]*$"));
    for (const QString &o : a.objects) {
        QVERIFY2(name.match(o).hasMatch(), qPrintable(o));
        objects.insert(o);
    }
    QCOMPARE(objects.size(), a.objects.size());
    qsizetype declared = 0;
    for (const QStringList &names : b.predicates)
        for (const QString &p : names) {
            QVERIFY2(name.match(p).hasMatch(), qPrintable(p));
            predicates.insert(p);
            ++declared;
        }
    for (const QString &p : b.typePredicates) {
        predicates.insert(p);
        ++declared;
    }
    QCOMPARE(predicates.size(), declared);
    for (const QStringList &names : b.actions)
        for (const QString &n : names)
            if (!n.isEmpty())
                actions.insert(n);
    QCOMPARE(static_cast<qsizetype>(actions.size()), b.actionCount);
    // Sample names that would collide or are not PDDL: all made distinct.
    QCOMPARE(a.objects.value(*model.termId(QStringLiteral("40"))), QStringLiteral("t-40"));
    QCOMPARE(a.predicates.value(*model.predicateId(QStringLiteral("_ИМЕЕТ_=_"))),
             QStringList{QStringLiteral("imeet_eq")});
    QCOMPARE(b.predicates.value(*model.predicateId(QStringLiteral("РБ-НАХОДИТСЯ-У_"))),
             (QStringList{QStringLiteral("rb-nakhoditsya-u-v50"),
                          QStringLiteral("rb-nakhoditsya-u-v60")}));
    // The originals are in the comments.
    QVERIFY(a.problem.contains(QStringLiteral("    pozitsiya-kukhnya-kholodilnik ; "
                                              "Позиция-Кухня-Холодильник\n")));
    QVERIFY(a.domain.contains(QStringLiteral("; _ИМЕЕТ_=_(Терм, Признак, Значение)")));
}

void TestPddl::thresholdsThatMatterAreKept()
{
    test::Fixture f;
    QVERIFY(f.load(rooms(60)));
    reason::World world(*f.model);
    const QList<Id> context{*f.model->groupId(QStringLiteral("Карта"))};
    const reason::FactId goal =
        world.facts().intern(*f.model->predicateId(QStringLiteral("_НАЖАТА_")),
                             std::vector<Id>{*f.model->termId(QStringLiteral("Кнопка-В"))});
    const pddl::Export e = pddl::exportPddl(world, {context, {goal}, QStringLiteral("rooms"), {}});
    QCOMPARE(e.levels, (std::vector<int>{60, 80}));
    const tp::Task t = readExport(e);
    if (QTest::currentTestFailed())
        return;
    // The fixed parameter is a constant, not an object.
    QCOMPARE(t.constants, QStringList{QStringLiteral("knopka-v")});
    QVERIFY(!t.objects.contains(QStringLiteral("knopka-v")));
    QCOMPARE(e.parameters.value(*f.model->ruleId(QStringLiteral("Нажатие_"))),
             (QStringList{QString(), QStringLiteral("?m")}));
    // Нажатие_ needs 80: only its copy at 80 exists.
    QCOMPARE(e.actions.value(*f.model->ruleId(QStringLiteral("Нажатие_"))),
             (QStringList{QString(), QStringLiteral("nazhatie-v80")}));

    reason::Planner planner(world);
    const reason::PlanResult r = planner.plan(context, {goal});
    QVERIFY(r.outcome == reason::PlanResult::Outcome::Found);
    // Through the short cut the robot is in В only with validity 60: Sema goes round.
    QCOMPARE(r.plan.steps.size(), std::size_t(3));
    QCOMPARE(simulate(e, t, r.plan), QString());
    // The PDDL refuses the short cut as Sema does, and its shortest plan is as long.
    tp::State s = tp::initialState(t);
    QVERIFY(tp::apply(t, QStringLiteral("proezd_iz_v-v60"),
                      {QStringLiteral("d-av"), QStringLiteral("a"), QStringLiteral("v")}, s));
    QVERIFY(!tp::apply(t, QStringLiteral("nazhatie-v80"), {QStringLiteral("v")}, s));
    QCOMPARE(tp::shortestPlan(t, 10000), 3);
    QVERIFY(e.domain.contains(QStringLiteral("; left out: Событие: Дверь-захлопнулась")));
}

void TestPddl::oneLevelWhenThresholdsChangeNothing()
{
    test::Fixture f;
    QVERIFY(f.load(rooms(90)));
    reason::World world(*f.model);
    const QList<Id> context{*f.model->groupId(QStringLiteral("Карта"))};
    const reason::FactId goal =
        world.facts().intern(*f.model->predicateId(QStringLiteral("_НАЖАТА_")),
                             std::vector<Id>{*f.model->termId(QStringLiteral("Кнопка-В"))});
    const pddl::Export e = pddl::exportPddl(world, {context, {goal}, QStringLiteral("rooms"), {}});
    QCOMPARE(e.levels, std::vector<int>{90});
    const tp::Task t = readExport(e);
    if (QTest::currentTestFailed())
        return;
    QVERIFY(t.actions.contains(QStringLiteral("nazhatie")));
    QVERIFY(t.arity.contains(QStringLiteral("rb-v")));
    reason::Planner planner(world);
    const reason::PlanResult r = planner.plan(context, {goal});
    QVERIFY(r.outcome == reason::PlanResult::Outcome::Found);
    QCOMPARE(r.plan.steps.size(), std::size_t(2));
    QCOMPARE(simulate(e, t, r.plan), QString());
    QCOMPARE(tp::shortestPlan(t, 10000), 2);
    // The fact at 90 is kept and says so.
    QVERIFY(e.problem.contains(QStringLiteral("(otkryta d-av) ; validity 90")));
}

void TestPddl::cliWritesBothFilesAtomically()
{
    const QString dir = m_dir.filePath(QStringLiteral("out/pddl"));
    const QByteArray before = test::readBytes(sample());
    QString out, err;
    QCOMPARE(test::runCli({QStringLiteral("export"), sample(), QStringLiteral("--pddl"), dir,
                           QStringLiteral("--task"), QStringLiteral("В-кабинет-вечером")},
                          &out, &err),
             0);
    QVERIFY2(err.isEmpty(), qPrintable(err));
    QVERIFY2(out.contains(QStringLiteral("validity levels 50, 60")), qPrintable(out));
    QCOMPARE(test::readBytes(sample()), before); // read-only
    QCOMPARE(QDir(dir).entryList(QDir::Files | QDir::Hidden),
             (QStringList{QStringLiteral("domain.pddl"), QStringLiteral("problem.pddl"),
                          QStringLiteral("sema.plan")}));
    // Sema's plan in PDDL plan syntax, at the levels its steps reach (60 for
    // the opening's threshold), for VAL or another planner's tools.
    const QStringList plan = test::readText(QDir(dir).filePath(QStringLiteral("sema.plan")))
                                 .split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(plan.size(), 6);
    QCOMPARE(plan[3], QStringLiteral("(otkryvanie-dveri-v60 dver-kabineta)"));
    QVERIFY(out.contains(QStringLiteral("sema.plan (6 steps)")));
    const QString domain = test::readText(QDir(dir).filePath(QStringLiteral("domain.pddl")));
    QVERIFY(domain.contains(QStringLiteral("(define (domain apartment)")));
    // Again with --context and --goal over the old files: replaced.
    QCOMPARE(test::runCli({QStringLiteral("export"), sample(), QStringLiteral("--pddl"), dir,
                           QStringLiteral("--context"),
                           QStringLiteral("Стационарная-модель,Проветривание,Старт-Док"),
                           QStringLiteral("--goal"),
                           QStringLiteral("РБ-НАХОДИТСЯ-НА_(Позиция-Кухня-Стол)")},
                          &out, &err),
             0);
    const QString problem = test::readText(QDir(dir).filePath(QStringLiteral("problem.pddl")));
    QVERIFY(problem.contains(QStringLiteral("(define (problem goal)")));
    QVERIFY(problem.contains(QStringLiteral("(rb-nakhoditsya-na pozitsiya-kukhnya-stol)")));
    QCOMPARE(QDir(dir).entryList(QDir::Files | QDir::Hidden).size(), 3);
    // A problem Sema finds no plan for leaves no plan of another problem behind.
    QCOMPARE(test::runCli({QStringLiteral("export"), sample(), QStringLiteral("--pddl"), dir,
                           QStringLiteral("--task"), QStringLiteral("На-балкон-нельзя")},
                          &out, &err),
             0);
    QVERIFY2(out.contains(QStringLiteral("Sema finds no plan")), qPrintable(out));
    QCOMPARE(QDir(dir).entryList(QDir::Files | QDir::Hidden).size(), 2);
}

void TestPddl::cliBadUsage()
{
    const QString file = m_dir.filePath(QStringLiteral("a-file"));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.close();
    const QString task = QStringLiteral("В-кухню-утром");
    const struct
    {
        QStringList args;
        QString message;
    } cases[] = {
        {{QStringLiteral("--pddl"), m_dir.filePath(QStringLiteral("x"))},
         QStringLiteral("export --pddl needs --context G1,G2 (or --task NAME)")},
        {{QStringLiteral("--pddl"), m_dir.filePath(QStringLiteral("x")),
          QStringLiteral("--context"), QStringLiteral("Утро")},
         QStringLiteral("export --pddl needs at least one --goal")},
        {{QStringLiteral("--pddl"), file, QStringLiteral("--task"), task},
         QStringLiteral("exists and is not a directory")},
        {{QStringLiteral("--pddl"), m_dir.filePath(QStringLiteral("x")), QStringLiteral("--task"),
          QStringLiteral("Нет-такой")},
         QStringLiteral("--task: no task 'Нет-такой'")},
        {{QStringLiteral("--pddl"), m_dir.filePath(QStringLiteral("x")), QStringLiteral("--text"),
          file},
         QStringLiteral("exactly one of")},
    };
    for (const auto &c : cases) {
        QString err;
        QCOMPARE(
            test::runCli(QStringList{QStringLiteral("export"), sample()} + c.args, nullptr, &err),
            2);
        QCOMPARE(err.count(QLatin1Char('\n')), 1);
        QVERIFY2(err.startsWith(QStringLiteral("sema-cli: ")) && err.contains(c.message),
                 qPrintable(err));
    }
    QVERIFY(!QFileInfo::exists(m_dir.filePath(QStringLiteral("x"))));
}

QTEST_GUILESS_MAIN(TestPddl)
#include "tst_pddl.moc"
