// "Why not?" on the sample apartment: a rule's bindings with their failing
// preconditions (missing, below the threshold, a term of the wrong type),
// goals with their earliest level or the reason they are unreachable, the
// agreement with the planner, and sema-cli why.
#include "notation/apply.h"
#include "reason/grounding.h"
#include "reason/planner.h"
#include "reason/whynot.h"
#include "reason/world.h"
#include "testutil.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace sema;
using namespace sema::reason;
using test::fact;
using test::groups;
using Kind = PreconditionVerdict::Kind;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

const QString through = L("Движение-РБ-из_в_через_");

QJsonObject parse(const QString &out)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(out.toUtf8(), &error);
    if (error.error != QJsonParseError::NoError)
        qWarning("not JSON: %s\n%s", qPrintable(error.errorString()), qPrintable(out));
    return doc.object();
}

// The robot's room is derived from its position by a Logic rule over a fact
// actions change (as in tst_planner).
const char *derivedRoom = R"(
Термы:
  Место это Терм
  Помещение это Место
  Позиция это Место
  Комната-1 это Помещение
  Комната-2 это Помещение
  П1 это Позиция
  П2 это Позиция
Предикаты:
  Позиция РБ-НА_(Позиция)
  Позиция РБ-В_(Помещение)
  Позиция _В_(Позиция, Помещение)
Группа: Мир
  _В_(П1, Комната-1)
  _В_(П2, Комната-2)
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
)";

} // namespace

class TestWhyNot : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_db;
    std::unique_ptr<Database> m_sampleDb;
    std::unique_ptr<Model> m_sample;

    QList<Id> evening() const
    {
        return groups(*m_sample, {L("Стационарная-модель"), L("Вечер"), L("Старт-Док")});
    }
    const Rule &rule(const World &world, const QString &name) const
    {
        const Rule *r = world.rule(*m_sample->ruleId(name));
        if (!r)
            qFatal("no rule %s", qPrintable(name));
        return *r;
    }
    Id term(const QString &name) const { return *m_sample->termId(name); }
    int why(const QStringList &args, QString *out, QString *err = nullptr)
    {
        return test::runCli(QStringList{L("why"), m_db} + args, out, err);
    }

private Q_SLOTS:
    void initTestCase();
    void studyDoorIsBelowThresholdInTheEvening();
    void bindingsAreRankedAndCounted();
    void pinnedTermOfTheWrongType();
    void crossProductIsCapped();
    void derivedFactsAreJudgedInTheState();
    void balconyIsUnreachableAndWhy();
    void goalBelowTheGoalThreshold();
    void agreesWithThePlanner();
    void cliRule();
    void cliGoals();
    void cliUsage();
};

void TestWhyNot::initTestCase()
{
    m_db = m_dir.filePath(QStringLiteral("apartment.db"));
    QVERIFY(QFile::copy(QStringLiteral(SEMA_SAMPLE_DB), m_db));
    auto db = Database::open(m_db, Database::Mode::ReadOnly);
    QVERIFY2(db, qPrintable(db.error()));
    m_sampleDb = std::move(db).value();
    m_sample = std::make_unique<Model>(*m_sampleDb);
}

void TestWhyNot::studyDoorIsBelowThresholdInTheEvening()
{
    // В-кабинет-вечером: in the evening the study door is Открыта only at 30,
    // below the threshold 50 of passing through it (samples/apartment.txt).
    World world(*m_sample);
    const Rule &r = rule(world, through);
    const RuleExplanation e =
        explainRule(world, r, plannerState(world, evening()),
                    {term(L("Коридор")), term(L("Кабинет")), term(L("Дверь-кабинета"))});
    QVERIFY(e.error.isEmpty());
    QCOMPARE(e.total, qint64(1));
    QCOMPARE(e.considered, qint64(1));
    QCOMPARE(e.applying, qint64(0));
    QVERIFY(!e.truncated);
    QCOMPARE(e.bindings.size(), std::size_t(1));
    const BindingExplanation &b = e.bindings.front();
    QVERIFY(!b.applies);
    QVERIFY(b.mismatches.empty());
    QCOMPARE(b.preconditions.size(), std::size_t(5));
    const PlanPrinter printer(world);
    auto verdictOf = [&](const QString &f) {
        for (const PreconditionVerdict &v : b.preconditions)
            if (printer.fact(v.fact) == f)
                return v;
        qFatal("no precondition %s", qPrintable(f));
    };
    // The robot is in the hall at the dock: neither in the corridor nor at the door.
    QCOMPARE(verdictOf(L("РБ-НАХОДИТСЯ-В_(Коридор)")).kind, Kind::Missing);
    QCOMPARE(verdictOf(L("РБ-НАХОДИТСЯ-У_(Дверь-кабинета)")).kind, Kind::Missing);
    const PreconditionVerdict open =
        verdictOf(L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кабинета, Открыта)"));
    QCOMPARE(open.kind, Kind::BelowThreshold);
    QCOMPARE(open.validity, 30);
    QCOMPARE(open.threshold, 50);
    const PreconditionVerdict joins = verdictOf(L("_СОЕДИНЯЕТ_(Дверь-кабинета, Коридор, Кабинет)"));
    QCOMPARE(joins.kind, Kind::Holds);
    QCOMPARE(joins.validity, 100);
    QCOMPARE(b.failing(), 3);

    const QString text = WhyPrinter(world).text(r, e);
    QVERIFY2(text.contains(L("below the threshold: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кабинета, "
                             "Открыта) has validity 30 < threshold 50")) &&
                 text.contains(L("missing: РБ-НАХОДИТСЯ-У_(Дверь-кабинета) does not hold")) &&
                 text.contains(L("Движение-РБ-из_в_через_(Коридор, Кабинет, Дверь-кабинета): "
                                 "does not apply, 3 failure(s)")),
             qPrintable(text));

    // In the morning the door is Открыта 80: only the robot's place fails.
    const QList<Id> morning =
        groups(*m_sample, {L("Стационарная-модель"), L("Утро"), L("Старт-Док")});
    const RuleExplanation m =
        explainRule(world, r, plannerState(world, morning),
                    {term(L("Коридор")), term(L("Кабинет")), term(L("Дверь-кабинета"))});
    QCOMPARE(m.bindings.front().failing(), 2);
}

void TestWhyNot::bindingsAreRankedAndCounted()
{
    World world(*m_sample);
    const Validities state = plannerState(world, evening());
    // From the dock the robot can drive to any door of the hall: those bindings apply.
    const Rule &toDoor = rule(world, L("Движение-РБ-в_от_до_"));
    const RuleExplanation e = explainRule(world, toDoor, state);
    QVERIFY(e.applies());
    QCOMPARE(e.applying, qint64(applicable(world, {&toDoor}, state).size()));
    QCOMPARE(e.total, qint64(world.below(toDoor.params[0].typeTermId).size() *
                             world.below(toDoor.params[1].typeTermId).size() *
                             world.below(toDoor.params[2].typeTermId).size()));
    QCOMPARE(e.considered, e.total);
    QCOMPARE(e.bindings.size(), std::size_t(50));
    for (std::size_t i = 0; i < e.bindings.size(); ++i) {
        QCOMPARE(e.bindings[i].applies, qint64(i) < e.applying);
        if (i > 0)
            QVERIFY(e.bindings[i - 1].failing() <= e.bindings[i].failing());
    }
    const PlanPrinter printer(world);
    QStringList applying;
    for (qint64 i = 0; i < e.applying; ++i)
        applying << printer.action(toDoor.id, e.bindings[i].terms);
    QVERIFY2(applying.contains(
                 L("Движение-РБ-в_от_до_(Прихожая, Позиция-Прихожая-Док, Дверь-коридора)")),
             qPrintable(applying.join(L("; "))));
    QCOMPARE(e.bindings.front().validity, 100);

    // Pinning the door leaves the rooms free: still ranked, fewest failures first.
    const RuleExplanation pinned =
        explainRule(world, rule(world, through), state,
                    {std::nullopt, std::nullopt, term(L("Дверь-кабинета"))}, 5);
    QCOMPARE(pinned.bindings.size(), std::size_t(5));
    QCOMPARE(pinned.applying, qint64(0));
    for (const BindingExplanation &b : pinned.bindings)
        QCOMPARE(b.terms[2], term(L("Дверь-кабинета")));
    // Opening the study door needs the robot there; Закрыта 70 reaches the threshold 60.
    const RuleExplanation open =
        explainRule(world, rule(world, L("Открывание-двери_")), state, {term(L("Дверь-кабинета"))});
    QCOMPARE(open.bindings.size(), std::size_t(1));
    QCOMPARE(open.bindings.front().failing(), 1);
    QCOMPARE(open.bindings.front().preconditions[0].kind, Kind::Missing);
    QCOMPARE(open.bindings.front().preconditions[1].kind, Kind::Holds);
    QCOMPARE(open.bindings.front().preconditions[1].validity, 70);
    QCOMPARE(open.bindings.front().preconditions[1].threshold, 60);

    // A wrong number of pins is an error, not an explanation.
    QVERIFY(!explainRule(world, toDoor, state, {std::nullopt}).error.isEmpty());
}

void TestWhyNot::pinnedTermOfTheWrongType()
{
    World world(*m_sample);
    const Rule &r = rule(world, through);
    // A window is not a door: the binding is still judged, with the window.
    const RuleExplanation e =
        explainRule(world, r, plannerState(world, evening()),
                    {term(L("Прихожая")), term(L("Кухня")), term(L("Окно-кухни"))});
    QCOMPARE(e.bindings.size(), std::size_t(1));
    const BindingExplanation &b = e.bindings.front();
    QVERIFY(!b.applies);
    QCOMPARE(e.applying, qint64(0));
    QCOMPARE(b.mismatches.size(), std::size_t(1));
    QCOMPARE(b.mismatches[0].param, 2);
    QCOMPARE(b.mismatches[0].term, term(L("Окно-кухни")));
    QCOMPARE(b.mismatches[0].type, term(L("Дверь")));
    QVERIFY(!b.mismatches[0].constant);
    QCOMPARE(b.terms[2], term(L("Окно-кухни")));
    QCOMPARE(WhyPrinter(world).mismatch(r, b.mismatches[0]),
             L("type mismatch: Окно-кухни does not fit parameter ?д of Движение-РБ-из_в_через_ "
               "(expected a term below Дверь)"));

    // A constant parameter is its constant: another term is a mismatch too.
    const Rule &reflex = rule(world, L("Остановка-из-за-близости-препятствия"));
    const RuleExplanation c = explainRule(world, reflex, plannerState(world, evening()),
                                          {std::nullopt, term(L("Кухня"))}, 3);
    QVERIFY(!c.bindings.empty());
    QCOMPARE(c.bindings.front().mismatches.size(), std::size_t(1));
    QVERIFY(c.bindings.front().mismatches[0].constant);
    QCOMPARE(c.bindings.front().terms[1], term(L("Мин-Дист")));
}

void TestWhyNot::crossProductIsCapped()
{
    // Наследование-свойств ranges over every term four times: far more than
    // MaxEnumerated bindings. The count that applies stays exact.
    World world(*m_sample);
    const Rule &r = rule(world, L("Наследование-свойств"));
    const Validities state = plannerState(world, evening());
    const RuleExplanation e = explainRule(world, r, state, {}, 10);
    QVERIFY(e.truncated);
    QCOMPARE(e.considered, MaxEnumerated);
    QVERIFY(e.total > MaxEnumerated);
    QCOMPARE(e.applying, qint64(applicable(world, {&r}, state).size()));
    QVERIFY(e.applying > 0);
    QCOMPARE(e.bindings.size(), std::size_t(10));
    QVERIFY(e.bindings.front().applies);
    // A Logic rule's derived facts are in the state it is judged in.
    for (const BindingExplanation &b : e.bindings)
        if (b.applies)
            for (const auto &[f, v] : b.effects)
                QVERIFY(v >= b.validity);
    QVERIFY(WhyPrinter(world).text(r, e).contains(L("derives _ИМЕЕТ_=_(")));
}

void TestWhyNot::derivedFactsAreJudgedInTheState()
{
    test::Fixture f;
    QVERIFY(f.load(L(derivedRoom)));
    World world(*f.model);
    const Rule &r = *world.rule(*f.model->ruleId(L("По-комнате")));
    const QList<Id> context = groups(*f.model, {L("Мир")});
    const QList<std::optional<Id>> pins{*f.model->termId(L("Комната-1")), *f.model->termId(L("П1")),
                                        *f.model->termId(L("П1"))};
    // РБ-В_(Комната-1) is derived from РБ-НА_(П1): it holds where the planner starts.
    const RuleExplanation e = explainRule(world, r, plannerState(world, context), pins);
    QVERIFY(e.applies());
    QCOMPARE(e.bindings.front().preconditions[0].kind, Kind::Holds);
    // The context alone does not hold it.
    const RuleExplanation raw = explainRule(world, r, world.context(context), pins);
    QVERIFY(!raw.applies());
    QCOMPARE(raw.bindings.front().preconditions[0].kind, Kind::Missing);
    // A derived goal holds where its derivation does; the other room has no
    // way in, and the reason names the derivation and the map fact it lacks.
    const FactId room1 = fact(world, *f.model, L("РБ-В_(Комната-1)"));
    const FactId room2 = fact(world, *f.model, L("РБ-В_(Комната-2)"));
    const GoalExplanation g = explainGoals(world, context, {room1, room2});
    QCOMPARE(g.goals[0].kind, GoalVerdict::Kind::Holds);
    QCOMPARE(g.goals[1].kind, GoalVerdict::Kind::Unreachable);
    QVERIFY(!g.goals[1].groundReachable);
    const FactWhy *w = g.whyOf(room2);
    QVERIFY(w && !w->blockers.empty());
    const PlanPrinter printer(world);
    // Standing on П2 would do; П1 is not in Комната-2, which no step changes.
    QCOMPARE(printer.action(w->blockers[0].rule, w->blockers[0].terms),
             L("Комната-робота(П2, Комната-2)"));
    QCOMPARE(printer.fact(w->blockers[0].failing.at(0).fact), L("РБ-НА_(П2)"));
    const FactWhy *at2 = g.whyOf(fact(world, *f.model, L("РБ-НА_(П2)")));
    QVERIFY(at2 && !at2->blockers.empty());
    // Moving to П2 needs the robot in Комната-2 (back where we started, a
    // changing fact, so first) or П2 in Комната-1 (a map fact: the root cause).
    QCOMPARE(printer.action(at2->blockers[0].rule, at2->blockers[0].terms),
             L("По-комнате(Комната-2, П1, П2)"));
    QCOMPARE(printer.fact(at2->blockers[0].failing.at(0).fact), L("РБ-В_(Комната-2)"));
    QCOMPARE(printer.action(at2->blockers[1].rule, at2->blockers[1].terms),
             L("По-комнате(Комната-1, П1, П2)"));
    QCOMPARE(printer.fact(at2->blockers[1].failing.at(0).fact), L("_В_(П2, Комната-1)"));
    const QString text = WhyPrinter(world).text(g);
    QVERIFY2(text.contains(L("(explained above)")), qPrintable(text));
}

void TestWhyNot::balconyIsUnreachableAndWhy()
{
    World world(*m_sample);
    const Task t = *m_sample->task(*m_sample->taskId(L("На-балкон-нельзя")));
    const GoalExplanation e = explainGoals(world, t.context, *world.taskGoals(t));
    QVERIFY(!e.reachable());
    QCOMPARE(e.goals.size(), std::size_t(1));
    const GoalVerdict &g = e.goals.front();
    QCOMPARE(g.kind, GoalVerdict::Kind::Unreachable);
    QCOMPARE(g.level, -1);
    QCOMPARE(g.best, 0);
    QVERIFY(!g.groundReachable);
    QVERIFY(e.levelOff > 0);
    // The chain down to the root cause: the balcony door's handle.
    const PlanPrinter printer(world);
    const FactWhy *goal = e.whyOf(g.fact);
    QVERIFY(goal && !goal->noAdder && !goal->blockers.empty());
    QCOMPARE(printer.action(goal->blockers.front().rule, goal->blockers.front().terms),
             L("Движение-РБ-в_от-двери_до-позиции_(Балкон, Дверь-балконная, "
               "Позиция-Балкон-Сушилка)"));
    QCOMPARE(goal->blockers.front().failing.size(), std::size_t(1));
    QCOMPARE(printer.fact(goal->blockers.front().failing[0].fact), L("РБ-НАХОДИТСЯ-В_(Балкон)"));
    const FactWhy *open =
        e.whyOf(fact(world, *m_sample, L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-балконная, Открыта)")));
    QVERIFY(open && !open->blockers.empty());
    const Blocker &opening = open->blockers.front();
    QCOMPARE(printer.action(opening.rule, opening.terms), L("Открывание-двери_(Дверь-балконная)"));
    QCOMPARE(opening.failing.size(), std::size_t(1));
    QCOMPARE(opening.failing[0].kind, Kind::Missing);
    QCOMPARE(printer.fact(opening.failing[0].fact),
             L("_ИМЕЕТ_=_(Дверь-балконная, Ручка, Ручка-нажимная)"));

    const QString text = WhyPrinter(world).text(e);
    QVERIFY2(text.contains(L("РБ-НАХОДИТСЯ-НА_(Позиция-Балкон-Сушилка): unreachable: it never "
                             "holds")) &&
                 text.contains(L("missing: _ИМЕЕТ_=_(Дверь-балконная, Ручка, Ручка-нажимная): "
                                 "no group of the context holds it, and no action changes it")),
             qPrintable(text));
}

void TestWhyNot::goalBelowTheGoalThreshold()
{
    // In the morning the bedroom window is Открыто at 30, and no action opens
    // a window: the grounding reaches the fact (so the planner's unreachable
    // list is empty), but never at the goal threshold 50.
    World world(*m_sample);
    const QList<Id> morning =
        groups(*m_sample, {L("Стационарная-модель"), L("Утро"), L("Старт-Док")});
    const FactId window =
        fact(world, *m_sample, L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Окно-спальни, Открыто)"));
    const FactId here = fact(world, *m_sample, L("РБ-НАХОДИТСЯ-В_(Прихожая)"));
    const GoalExplanation e = explainGoals(world, morning, {here, window});
    QCOMPARE(e.goals[0].kind, GoalVerdict::Kind::Holds);
    QCOMPARE(e.goals[0].level, 0);
    QCOMPARE(e.goals[0].validity, 100);
    QCOMPARE(e.goals[1].kind, GoalVerdict::Kind::Unreachable);
    QCOMPARE(e.goals[1].validity, 30);
    QCOMPARE(e.goals[1].best, 30);
    QVERIFY(e.goals[1].groundReachable);
    QVERIFY(e.whyOf(window)->noAdder);
    Planner planner(world);
    const PlanResult r = planner.plan(morning, {here, window});
    QCOMPARE(r.outcome, PlanResult::Outcome::NoPlan);
    QVERIFY(r.unreachable.empty());
    QVERIFY(WhyPrinter(world).text(e).contains(
        L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Окно-спальни, Открыто): unreachable: it reaches at most "
          "validity 30 < 50")));

    // The robot stands on positions, not on doors: the rules that would put it
    // there take a Позиция, and say so.
    const FactId onDoor = fact(world, *m_sample, L("РБ-НАХОДИТСЯ-НА_(Дверь-кухни)"));
    const GoalExplanation d = explainGoals(world, morning, {onDoor});
    const FactWhy *w = d.whyOf(onDoor);
    QVERIFY(w && !w->noAdder);
    QCOMPARE(w->adders, qint64(0));
    QVERIFY(!w->blockers.empty());
    for (const Blocker &b : w->blockers) {
        QVERIFY(b.terms.isEmpty());
        QCOMPARE(b.mismatches.size(), std::size_t(1));
        QCOMPARE(b.mismatches[0].term, term(L("Дверь-кухни")));
        QCOMPARE(b.mismatches[0].type, term(L("Позиция")));
    }
}

void TestWhyNot::agreesWithThePlanner()
{
    // Every saved task: the goals the planner calls unreachable are exactly
    // those found unreachable here; with a plan, each goal's earliest level
    // is a lower bound on its parallel steps (the relaxed graph ignores
    // Effect- and mutexes), and on these tasks it is the plan's length.
    for (const Task &t : m_sample->tasks()) {
        World world(*m_sample);
        const std::vector<FactId> goals = *world.taskGoals(t);
        const GoalExplanation e = explainGoals(world, t.context, goals);
        Planner planner(world);
        const PlanResult r = planner.plan(t.context, goals);
        std::vector<FactId> unreachable;
        for (const GoalVerdict &g : e.goals)
            if (g.kind == GoalVerdict::Kind::Unreachable)
                unreachable.push_back(g.fact);
        QCOMPARE(unreachable, r.unreachable);
        QCOMPARE(e.reachable(), r.outcome == PlanResult::Outcome::Found);
        if (r.outcome != PlanResult::Outcome::Found)
            continue;
        int level = 0;
        for (const GoalVerdict &g : e.goals)
            level = std::max(level, g.level);
        QVERIFY2(level == r.plan.levels,
                 qPrintable(t.name + L(": level %1, plan %2").arg(level).arg(r.plan.levels)));
    }
}

void TestWhyNot::cliRule()
{
    const QStringList ctx{L("--context"), L("Стационарная-модель,Вечер,Старт-Док")};
    QString out, err;
    QCOMPARE(why(ctx + QStringList{L("--rule"), through, L("--bind"),
                                   L("Коридор,Кабинет,Дверь-кабинета")},
                 &out, &err),
             1);
    QVERIFY2(out.contains(L("Движение-РБ-из_в_через_ (threshold 50): applies in 0 of 1 "
                            "binding(s)")) &&
                 out.contains(L("has validity 30 < threshold 50")),
             qPrintable(out + err));
    QCOMPARE(why(ctx + QStringList{L("--rule"), through, L("--bind"),
                                   L("Коридор,Кабинет,Дверь-кабинета"), L("--json")},
                 &out),
             1);
    const QJsonObject o = parse(out);
    QCOMPARE(o.value(L("applies")).toBool(), false);
    QCOMPARE(o.value(L("total")).toInt(), 1);
    const QJsonObject b = o.value(L("bindings"))[0].toObject();
    QCOMPARE(b.value(L("action")).toString(),
             L("Движение-РБ-из_в_через_(Коридор, Кабинет, Дверь-кабинета)"));
    bool below = false;
    for (const QJsonValue &v : b.value(L("preconditions")).toArray())
        below = below ||
                (v[L("verdict")].toString() == L("below-threshold") &&
                 v[L("validity")].toInt() == 30 && v[L("threshold")].toInt() == 50 &&
                 v[L("fact")].toString() == L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кабинета, Открыта)"));
    QVERIFY2(below, qPrintable(out));
    // Free parameters: the hall's doors are within reach.
    QCOMPARE(why(ctx + QStringList{L("--rule"), L("Движение-РБ-в_от_до_"), L("--bind"),
                                   L("Прихожая,_,?"), L("--max-bindings"), L("3"), L("--json")},
                 &out),
             0);
    QCOMPARE(parse(out).value(L("bindings")).toArray().size(), 3);
    QVERIFY(parse(out).value(L("bindings"))[0][L("applies")].toBool());
    // A window for the door: a type mismatch, named.
    QCOMPARE(
        why(ctx + QStringList{L("--rule"), through, L("--bind"), L("Прихожая,Кухня,Окно-кухни")},
            &out),
        1);
    QVERIFY2(out.contains(L("Окно-кухни does not fit parameter ?д")), qPrintable(out));
    // --lang ru: the same verdicts (the messages' Russian is the translators' part).
    QCOMPARE(why(ctx + QStringList{L("--rule"), through, L("--bind"),
                                   L("Коридор,Кабинет,Дверь-кабинета"), L("--lang"), L("ru")},
                 &out),
             1);
    QVERIFY2(out.contains(L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кабинета, Открыта)")), qPrintable(out));
}

void TestWhyNot::cliGoals()
{
    QString out, err;
    QCOMPARE(why({L("--task"), L("На-балкон-нельзя")}, &out, &err), 1);
    QVERIFY2(out.contains(L("unreachable: it never holds")) &&
                 out.contains(L("Открывание-двери_(Дверь-балконная)")),
             qPrintable(out + err));
    QCOMPARE(why({L("--task"), L("На-балкон-нельзя"), L("--json")}, &out), 1);
    const QJsonObject o = parse(out);
    QCOMPARE(o.value(L("reachable")).toBool(), false);
    QCOMPARE(o.value(L("goals"))[0][L("verdict")].toString(), L("unreachable"));
    QVERIFY(o.value(L("why")).toArray().size() >= 3);
    QCOMPARE(why({L("--task"), L("В-кабинет-вечером"), L("--json")}, &out), 0);
    QCOMPARE(parse(out).value(L("goals"))[0][L("verdict")].toString(), L("reachable"));
    QCOMPARE(parse(out).value(L("goals"))[0][L("level")].toInt(), 6);
    QCOMPARE(why({L("--context"), L("Стационарная-модель,Утро,Старт-Док"), L("--goal"),
                  L("РБ-НАХОДИТСЯ-В_(Прихожая)")},
                 &out),
             0);
    QVERIFY2(out.contains(L("РБ-НАХОДИТСЯ-В_(Прихожая): holds already, validity 100")),
             qPrintable(out));
}

void TestWhyNot::cliUsage()
{
    const QStringList ctx{L("--context"), L("Стационарная-модель,Вечер,Старт-Док")};
    const QList<std::pair<QStringList, QString>> cases{
        {ctx + QStringList{L("--rule"), L("Полёт")}, L("--rule: no rule 'Полёт' in the model")},
        {ctx + QStringList{L("--rule"), through, L("--bind"), L("Коридор,Кабинет")},
         L("--bind: Движение-РБ-из_в_через_ takes 3 parameter(s) (Помещение ?из, Помещение ?в, "
           "Дверь ?д), --bind gives 2 term(s)")},
        {ctx + QStringList{L("--rule"), through, L("--bind"), L("Коридор,Чердак,_")},
         L("--bind: no term 'Чердак' in the model (term 2, for ?в of Движение-РБ-из_в_через_)")},
        {ctx + QStringList{L("--bind"), L("_,_,_")}, L("--bind pins the parameters of --rule")},
        {QStringList{L("--rule"), through}, L("why --rule needs --context G1,G2")},
        {QStringList{L("--rule"), through, L("--task"), L("На-балкон-нельзя")},
         L("give one of them")},
        {ctx, L("why needs --task NAME, --rule NAME or --goal 'FACT'")},
    };
    for (const auto &[args, message] : cases) {
        QString out, err;
        QCOMPARE(why(args, &out, &err), 2);
        QVERIFY2(err.startsWith(L("sema-cli: ")) && err.contains(message) &&
                     err.trimmed().count(QLatin1Char('\n')) == 0,
                 qPrintable(err));
    }
}

QTEST_GUILESS_MAIN(TestWhyNot)
#include "tst_whynot.moc"
