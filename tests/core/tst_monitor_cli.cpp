// The Monitor on the sample apartment, in-process and through sema-cli
// simulate and sema-cli test: events and replanning on the draught task,
// injected faults and sensor readings, the model's Tasks, and exit codes.
#include "monitor/report.h"
#include "monitor/simulation.h"
#include "notation/apply.h"
#include "reason/world.h"
#include "testutil.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace sema;
using namespace sema::reason;
using namespace sema::monitor;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

const QString draught = L("Из-кабинета-на-кухню-на-сквозняке");
const QString studyDoorOpen = L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кабинета, Открыта)");

QJsonObject parse(const QString &out)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(out.toUtf8(), &error);
    if (error.error != QJsonParseError::NoError)
        qWarning("not JSON: %s\n%s", qPrintable(error.errorString()), qPrintable(out));
    return doc.object();
}

// The trace entries of a simulate --json run of one kind.
QList<QJsonObject> entries(const QJsonObject &run, const QString &kind)
{
    QList<QJsonObject> out;
    for (const QJsonValue &v : run.value(L("trace")).toArray())
        if (v[L("kind")].toString() == kind)
            out << v.toObject();
    return out;
}

} // namespace

class TestMonitorCli : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_db;
    std::unique_ptr<Database> m_sampleDb;
    std::unique_ptr<Model> m_sample;

    FactId fact(World &w, const QString &text)
    {
        Result<std::pair<Id, QList<Id>>> f = notation::resolveFact(*m_sample, text);
        if (!f)
            qFatal("%s: %s", qPrintable(text), qPrintable(f.error()));
        return w.facts().intern(f->first, {f->second.cbegin(), f->second.cend()});
    }
    int simulate(const QStringList &args, QString *out, QString *err = nullptr)
    {
        return test::runCli(QStringList{L("simulate"), m_db} + args, out, err);
    }

private Q_SLOTS:
    void initTestCase();
    void draughtEventIsReplannedAround();
    void injectedFaultThroughCli();
    void sensorReadingFiresReflex();
    void scriptsOnTheSample();
    void sampleTasks();
    void failingTaskFailsTest();
    void exitCodes();
};

void TestMonitorCli::initTestCase()
{
    m_db = m_dir.filePath(QStringLiteral("apartment.db"));
    QVERIFY(QFile::copy(QStringLiteral(SEMA_SAMPLE_DB), m_db));
    auto db = Database::open(m_db, Database::Mode::ReadOnly);
    QVERIFY2(db, qPrintable(db.error()));
    m_sampleDb = std::move(db).value();
    m_sample = std::make_unique<Model>(*m_sampleDb);
}

void TestMonitorCli::draughtEventIsReplannedAround()
{
    // Seed 6: the draught slams Дверь-коридора while the robot passes it
    // (step 4); the Monitor believes it closed, and the new plan opens it.
    QString out, err;
    const QStringList seed6{L("--task"), draught, L("--seed"), L("6")};
    QCOMPARE(simulate(seed6 + QStringList{L("--json")}, &out, &err), 0);
    const QJsonObject run = parse(out);
    QCOMPARE(run.value(L("seed")).toInt(), 6);
    QCOMPARE(run.value(L("reached")).toBool(), true);
    QCOMPARE(run.value(L("end")).toString(), L("reached"));
    const QJsonObject failure = run.value(L("failures"))[0].toObject();
    QCOMPARE(failure.value(L("when")).toString(), L("during"));
    QCOMPARE(failure.value(L("reason")).toString(), L("control"));
    QCOMPARE(failure.value(L("plan")).toInt(), 1);
    const QString door = failure.value(L("fact")).toString();
    QVERIFY2(door.startsWith(L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-")) && door.endsWith(L("Открыта)")),
             qPrintable(door));
    // The event that did it, during that very step, and then a replan.
    bool closedIt = false;
    for (const QJsonObject &e : entries(run, L("event")))
        closedIt = closedIt || (e.value(L("when")).toString() == L("during") &&
                                e.value(L("step")) == failure.value(L("step")) &&
                                e.value(L("action")).toString() == L("Дверь_закрылась") &&
                                e.value(L("removed")).toArray().contains(door));
    QVERIFY2(closedIt, qPrintable(out));
    QCOMPARE(entries(run, L("replan")).size(), run.value(L("replans")).toInt());
    QVERIFY(run.value(L("replans")).toInt() >= 1);
    const QList<QJsonObject> beliefs = entries(run, L("belief"));
    QVERIFY(std::any_of(beliefs.begin(), beliefs.end(), [&](const QJsonObject &b) {
        return b.value(L("fact")).toString() == door &&
               b.value(L("explained_by")).toString() == L("Дверь_закрылась");
    }));
    QVERIFY(run.value(L("plans")).toArray().size() >= 2);
    QCOMPARE(run.value(L("trace")).toArray().last()[L("kind")].toString(), L("reached"));

    // The same run as text; the same seed gives the same bytes, run after run.
    QString text, again;
    QCOMPARE(simulate(seed6, &text), 0);
    QCOMPARE(simulate(seed6, &again), 0);
    QCOMPARE(again, text);
    QVERIFY2(text.contains(L("event Дверь_закрылась(")) &&
                 text.contains(L("UNFORESEEN SITUATION: control fact ")) &&
                 text.contains(L("replan 1 from what the Monitor believes")) &&
                 text.contains(L("Goal reached:")),
             qPrintable(text));
    QString json2;
    QCOMPARE(simulate(seed6 + QStringList{L("--json")}, &json2), 0);
    QCOMPARE(json2, out);

    // Monte Carlo: DESIGN §5's fields; exit 0 only when every run arrived.
    const int code = simulate({L("--task"), draught, L("--runs"), L("50"), L("--json")}, &out);
    const QJsonObject mc = parse(out);
    QCOMPARE(mc.value(L("runs")).toInt(), 50);
    const int reached = mc.value(L("reached")).toInt();
    QVERIFY(reached >= 40 && reached <= 50);
    QCOMPARE(mc.value(L("success_rate")).toDouble(), reached / 50.0);
    QCOMPARE(code, reached == 50 ? 0 : 4);
    QVERIFY(mc.value(L("mean_replans")).toDouble() > 0); // the draught does slam doors
    QCOMPARE(mc.value(L("plan"))[L("length")].toInt(), 7);
}

void TestMonitorCli::injectedFaultThroughCli()
{
    QString out, err;
    const QString inject = L("2@during:") + studyDoorOpen;
    QCOMPARE(simulate({L("--task"), draught, L("--inject"), inject, L("--json")}, &out, &err), 0);
    const QJsonObject run = parse(out);
    const QJsonObject failure = run.value(L("failures"))[0].toObject();
    QCOMPARE(failure.value(L("step")).toInt(), 2);
    QCOMPARE(failure.value(L("run_step")).toInt(), 2);
    QCOMPARE(failure.value(L("when")).toString(), L("during"));
    QCOMPARE(failure.value(L("fact")).toString(), studyDoorOpen);
    QCOMPARE(failure.value(L("reason")).toString(), L("control"));
    const QList<QJsonObject> faults = entries(run, L("fault"));
    QCOMPARE(faults.size(), 1);
    QCOMPARE(faults[0].value(L("fact")).toString(), studyDoorOpen);
    // The door is shut, as the Monitor then believes, and it opens it.
    QVERIFY(faults[0]
                .value(L("added"))
                .toArray()
                .contains(L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кабинета, Закрыта)")));
    QVERIFY(!entries(run, L("replan")).isEmpty());
    QCOMPARE(run.value(L("plans"))[1][L("steps")][0][L("action")].toString(),
             L("Открывание-двери_"));
    QCOMPARE(run.value(L("reached")).toBool(), true);

    // Before step 2 the door is a listed fact.
    QCOMPARE(
        simulate({L("--task"), draught, L("--inject"), L("2:") + studyDoorOpen, L("--json")}, &out),
        0);
    QCOMPARE(parse(out).value(L("failures"))[0][L("reason")].toString(), L("listed"));
    QCOMPARE(parse(out).value(L("failures"))[0][L("when")].toString(), L("before"));

    // Bad --inject text: exit 2, one line that names the option and the problem.
    const QList<std::pair<QString, QString>> bad{
        {L("2@soon:") + studyDoorOpen, L("'before' or 'during'")},
        {L("x:") + studyDoorOpen, L("the step is a number from 1")},
        {L("0:") + studyDoorOpen, L("the step is a number from 1")},
        {studyDoorOpen, L("expected STEP:FACT")},
        {L("2:_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кабинета, Открытттта)"), L("Открытттта")},
    };
    for (const auto &[text, why] : bad) {
        QCOMPARE(simulate({L("--task"), draught, L("--inject"), text}, &out, &err), 2);
        QVERIFY(out.isEmpty());
        QCOMPARE(err.count(QLatin1Char('\n')), 1);
        QVERIFY2(err.startsWith(L("sema-cli: --inject '") + text + L("': ")) && err.contains(why),
                 qPrintable(err));
    }
}

void TestMonitorCli::sensorReadingFiresReflex()
{
    World world(*m_sample);
    const Task task = *m_sample->task(*m_sample->taskId(draught));
    const std::vector<FactId> goal = *world.taskGoals(task);
    Simulator sim(world, task.context, goal);
    const FactId ahead = fact(world, L("ПЕРЕД-РБ-НАХОДИТСЯ_(Кот-Барсик)"));
    const FactId near = fact(world, L("ДИСТАНЦИЯ-ОТ-РБ-ДО_<_(Кот-Барсик, Мин-Дист)"));
    const Id reflex = *m_sample->ruleId(L("Остановка-из-за-близости-препятствия"));
    const QList<Id> terms{*m_sample->termId(L("Кот-Барсик")), *m_sample->termId(L("Мин-Дист"))};
    const std::uint64_t seed = 6; // a run with a replan: the reading comes first
    const RunResult plain = sim.run(seed);

    std::vector<Injection> readings{{3, Moment::During, ahead, true},
                                    {3, Moment::During, near, true}};
    const RunResult r = sim.run(seed, readings);
    QVERIFY(r.reached());
    int reflexes = 0, sensed = 0;
    for (const TraceEntry &e : r.trace) {
        sensed += e.kind == TraceEntry::Kind::Reading;
        if (e.kind != TraceEntry::Kind::Reflex)
            continue;
        ++reflexes;
        QCOMPARE(e.rule, reflex);
        QCOMPARE(e.terms, terms);
        QCOMPARE(e.runStep, 3);
        QCOMPARE(e.when, Moment::During);
    }
    QCOMPARE(sensed, 2);
    QCOMPARE(reflexes, 1); // the reading is gone after that moment
    // The robot stops and goes on: the run is otherwise the one without it.
    QCOMPARE(r.steps, plain.steps);
    QCOMPARE(r.replans, plain.replans);
    QCOMPARE(r.failures.size(), plain.failures.size());
    // One reading without the other: nothing to react to.
    const RunResult half = sim.run(seed, {{3, Moment::During, ahead, true}});
    QVERIFY(std::none_of(half.trace.begin(), half.trace.end(),
                         [](const TraceEntry &e) { return e.kind == TraceEntry::Kind::Reflex; }));

    // The same through --sense.
    QString out, err;
    QCOMPARE(
        simulate({L("--task"), draught, L("--sense"), L("2@during:ПЕРЕД-РБ-НАХОДИТСЯ_(Кот-Барсик)"),
                  L("--sense"), L("2@during:ДИСТАНЦИЯ-ОТ-РБ-ДО_<_(Кот-Барсик, Мин-Дист)")},
                 &out, &err),
        0);
    QVERIFY2(out.contains(L("[plan 1, step 2, during] reflex "
                            "Остановка-из-за-близости-препятствия(Кот-Барсик, Мин-Дист) fires")),
             qPrintable(out));
    // A fault cannot make a derived fact false: ЭТО(Кот-Барсик, Препятствие)
    // follows from Кот-Барсик это Животное, Животное это Препятствие.
    const FactId derived = fact(world, L("ЭТО(Кот-Барсик, Препятствие)"));
    QVERIFY(sim.derived(derived));
    QVERIFY(!sim.derived(fact(world, studyDoorOpen)));
    QCOMPARE(simulate({L("--task"), draught, L("--inject"), L("1:ЭТО(Кот-Барсик, Препятствие)")},
                      &out, &err),
             2);
    QVERIFY2(err.contains(L("a derived fact holds wherever what it is derived from does")),
             qPrintable(err));
}

void TestMonitorCli::scriptsOnTheSample()
{
    // В-кухню-утром is the paper's Script; --no-scripts asks the planner.
    QString out;
    QCOMPARE(simulate({L("--task"), L("В-кухню-утром"), L("--seed"), L("1"), L("--json")}, &out),
             0);
    QJsonObject plan = parse(out).value(L("plans"))[0].toObject();
    QCOMPARE(plan.value(L("source")).toString(), L("script"));
    QCOMPARE(plan.value(L("script")).toString(), L("Движение-из-Прихожая-в-Кухня"));
    QCOMPARE(plan.value(L("steps")).toArray().size(), 3);
    QCOMPARE(simulate({L("--task"), L("В-кухню-утром"), L("--seed"), L("1"), L("--json"),
                       L("--no-scripts")},
                      &out),
             0);
    plan = parse(out).value(L("plans"))[0].toObject();
    QCOMPARE(plan.value(L("source")).toString(), L("planner"));
    QVERIFY(!plan.contains(L("script")));
}

void TestMonitorCli::sampleTasks()
{
    QString out, err;
    QCOMPARE(test::runCli({L("test"), m_db}, &out, &err), 0);
    const int tasks = static_cast<int>(m_sample->tasks().size());
    QCOMPARE(tasks, 7);
    QVERIFY2(out.endsWith(QStringLiteral("%1 passed, 0 failed\n").arg(tasks)), qPrintable(out));
    for (const Task &t : m_sample->tasks())
        QVERIFY2(out.contains(L("PASS ") + t.name + L(": ")), qPrintable(t.name));
    QVERIFY(out.contains(L("PASS На-балкон-нельзя: no plan, as expected")));
    QVERIFY(out.contains(L("PASS ") + draught + L(": plan of 7 step(s), validity 100, success ")));
    QCOMPARE(test::runCli({L("test"), m_db, L("--json")}, &out, &err), 0);
    const QJsonObject o = parse(out);
    QCOMPARE(o.value(L("passed")).toInt(), tasks);
    QCOMPARE(o.value(L("failed")).toInt(), 0);
    QCOMPARE(o.value(L("tasks")).toArray().size(), tasks);
}

void TestMonitorCli::failingTaskFailsTest()
{
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("apartment.db"));
    QVERIFY(QFile::copy(QStringLiteral(SEMA_SAMPLE_DB), db));
    QFile::setPermissions(db, QFile::ReadOwner | QFile::WriteOwner);
    QString out, err;
    auto load = [&](const char *text) {
        const QString file = dir.filePath(QStringLiteral("задача.txt"));
        QFile f(file);
        if (!f.open(QIODevice::WriteOnly))
            return -1;
        f.write(text);
        f.close();
        return test::runCli({L("load"), db, file}, &out, &err);
    };
    // The kitchen is three steps from the dock: one step is never enough.
    QCOMPARE(load(R"(
Задача: На-кухню-за-шаг "Три шага за один не сделать"
(Контекст: Стационарная-модель, Утро, Старт-Док)
(Цель: РБ-НАХОДИТСЯ-НА_(Позиция-Кухня-Холодильник))
(Ожидание: план)
(Макс-шагов: 1)
)"),
             0);
    QCOMPARE(test::runCli({L("test"), db}, &out, &err), 1);
    QVERIFY2(
        out.contains(L("FAIL На-кухню-за-шаг: plan of 3 step(s), validity 70 — expected at most "
                       "1 step(s), the plan has 3\n")),
        qPrintable(out));
    QCOMPARE(out.count(L("FAIL ")), 1);
    QVERIFY2(out.endsWith(L("7 passed, 1 failed\n")), qPrintable(out));
    // In the morning the bedroom light is off at 80, and nothing in the
    // model turns it off when it is not: about one world in five fails.
    QCOMPARE(load(R"(
Задача: Свет-в-спальне-уже-выключен "Утром свет в спальне скорее выключен"
(Контекст: Стационарная-модель, Утро, Старт-Док)
(Цель: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Освещение-спальни, Выключено))
(Ожидание: план)
(Мин-успех: 99)
(Прогонов: 50)
)"),
             0);
    QCOMPARE(test::runCli({L("test"), db}, &out, &err), 1);
    QVERIFY2(
        out.contains(L("FAIL Свет-в-спальне-уже-выключен: plan of 0 step(s), validity 80, "
                       "success ")) &&
            out.contains(L("of 50 runs — expected success in at least 99% of 50 runs, got ")) &&
            out.contains(L("most often false: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Освещение-спальни, "
                           "Выключено)\n")),
        qPrintable(out));
    QVERIFY2(out.endsWith(L("7 passed, 2 failed\n")), qPrintable(out));
    QCOMPARE(test::runCli({L("test"), db, L("--json")}, &out, &err), 1);
    const QJsonObject o = parse(out);
    QCOMPARE(o.value(L("failed")).toInt(), 2);
    for (const QJsonValue &t : o.value(L("tasks")).toArray()) {
        const QString name = t[L("name")].toString();
        const bool ours = name == L("На-кухню-за-шаг") || name == L("Свет-в-спальне-уже-выключен");
        QCOMPARE(t[L("passed")].toBool(), !ours);
        QCOMPARE(t[L("problems")].toArray().isEmpty(), !ours);
    }
}

void TestMonitorCli::exitCodes()
{
    QString out, err;
    // No plan at all: 3, with one line saying so.
    QCOMPARE(simulate({L("--task"), L("На-балкон-нельзя")}, &out, &err), 3);
    QVERIFY2(err.contains(L("no plan")), qPrintable(err));
    QVERIFY(out.contains(L("РБ-НАХОДИТСЯ-НА_(Позиция-Балкон-Сушилка) can never hold")));
    QCOMPARE(simulate({L("--task"), L("На-балкон-нельзя"), L("--runs"), L("3")}, &out, &err), 3);
    // A fault that needs a replan, and no replan allowed: 4.
    const QStringList forced{L("--task"), draught,       L("--max-replans"),
                             L("0"),      L("--inject"), L("2@during:") + studyDoorOpen};
    QCOMPARE(simulate(forced + QStringList{L("--json")}, &out, &err), 4);
    const QJsonObject run = parse(out);
    QCOMPARE(run.value(L("reached")).toBool(), false);
    QCOMPARE(run.value(L("end")).toString(), L("replan-limit"));
    QCOMPARE(run.value(L("replans")).toInt(), 0);
    QCOMPARE(run.value(L("steps")).toInt(), 1);
    QCOMPARE(run.value(L("trace")).toArray().last()[L("kind")].toString(), L("replan-limit"));
    QCOMPARE(simulate(forced + QStringList{L("--runs"), L("4"), L("--json")}, &out, &err), 4);
    QCOMPARE(parse(out).value(L("reached")).toInt(), 0);
    QCOMPARE(parse(out).value(L("replan_limit")).toInt(), 4);
    // Bad numbers: 2.
    QCOMPARE(simulate({L("--task"), draught, L("--runs"), L("0")}, &out, &err), 2);
    QVERIFY2(err.contains(L("--runs takes a number from 1")), qPrintable(err));
    QCOMPARE(simulate({L("--task"), draught, L("--max-replans"), L("-1")}, &out, &err), 2);
    QCOMPARE(simulate({L("--task"), L("Нет-такой")}, &out, &err), 2);
}

QTEST_GUILESS_MAIN(TestMonitorCli)
#include "tst_monitor_cli.moc"
