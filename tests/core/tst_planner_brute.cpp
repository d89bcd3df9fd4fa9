// The planner against an independent brute-force solver (issue 5, item 9).
//
// The solver (brute_solver.h) reads the model only through the Model API and
// searches whole states breadth-first for the fewest parallel steps and, among
// plans of that length, the highest validity. Random tiny models
// (brute_generator.h) and the issue's handcrafted cases are planned by both
// and compared; the planner's own plan is also replayed step by step in the
// solver's semantics.
#include "brute_generator.h"
#include "brute_solver.h"
#include "model/model.h"
#include "notation/loader.h"
#include "notation/parser.h"
#include "reason/planner.h"
#include "reason/world.h"
#include "testutil.h"

#include <QFile>
#include <QRandomGenerator>
#include <QTest>

#include <algorithm>
#include <initializer_list>

using namespace sema;
using namespace sema::brute;

namespace {

// ---------------- running both ----------------

// One model for every case: each case is loaded as one journalled edit and
// undone afterwards (creating a model file costs more than loading and
// planning a tiny model).
class Models
{
public:
    Models()
    {
        // A throwaway file: no need to wait for the disk on every load.
        if (const Status s = m_fixture.db->exec(QStringLiteral("PRAGMA synchronous = OFF")); !s)
            qFatal("%s", qPrintable(s.error()));
    }
    Model &model() { return *m_fixture.model; }
    bool isEmpty() const
    {
        const Model &m = *m_fixture.model;
        return m.terms().size() == 1 && m.predicates().size() == 1 && m.props().isEmpty() &&
               m.groups().isEmpty() && m.rules().isEmpty() && m.tasks().isEmpty();
    }

private:
    test::Fixture m_fixture;
};

Models *g_models = nullptr; // while the test runs

struct Case
{
    Model *model = nullptr;
    std::unique_ptr<reason::World> world;
    Problem problem;
    reason::PlanResult result;
    QString error;
    std::optional<Edit> edit;

    Case() = default;
    Case(const Case &) = delete;
    Case &operator=(const Case &) = delete;
    Case(Case &&) = default;
    ~Case()
    {
        world.reset();
        if (edit)
            if (const Status s = model->undo(*edit); !s)
                qFatal("cannot undo a case: %s", qPrintable(s.error()));
    }
};

// Loads the text into the empty model (undone when the case goes).
Case loadCase(const QString &text)
{
    Case c;
    if (!g_models->isEmpty())
        qFatal("the previous case was not undone");
    c.model = &g_models->model();
    auto doc = notation::parse(text, QStringLiteral("random.txt"));
    if (!doc) {
        c.error = doc.error();
        return c;
    }
    auto loaded = notation::load(*c.model, doc.value(), true);
    if (!loaded) {
        c.error = loaded.error();
        return c;
    }
    c.edit = loaded->edit;
    return c;
}

// Plans the goals in the context with the planner, and reads the problem for the solver.
void planCase(Case &c, const QList<Id> &context, const std::vector<Key> &goals)
{
    c.problem = readProblem(*c.model, context, goals);
    c.world = std::make_unique<reason::World>(*c.model);
    std::vector<reason::FactId> facts;
    for (const Key &k : goals)
        facts.push_back(
            c.world->facts().intern(k[0], std::span<const Id>(k.data() + 1, k.size() - 1)));
    reason::Planner planner(*c.world);
    c.result = planner.plan(context, facts);
}

// Plans a task of the loaded model (its context and goals).
void planTask(Case &c, const QString &taskName)
{
    const std::optional<Id> taskId = c.model->taskId(taskName);
    if (!taskId) {
        c.error = QStringLiteral("no task %1").arg(taskName);
        return;
    }
    const Task task = *c.model->task(*taskId);
    std::vector<Key> goals;
    for (Id propId : task.goal) {
        const Prop pr = *c.model->prop(propId);
        Key k{pr.predicateId};
        k.insert(k.end(), pr.terms.cbegin(), pr.terms.cend());
        goals.push_back(k);
    }
    planCase(c, task.context, goals);
}

// A fact written NAME(T1, ..., Tn), as the generator writes them.
std::optional<Key> resolve(const Model &m, const QString &fact)
{
    const qsizetype open = fact.indexOf(QLatin1Char('('));
    const std::optional<Id> pred = m.predicateId(fact.left(open));
    if (!pred)
        return std::nullopt;
    Key k{*pred};
    const QString args = fact.mid(open + 1, fact.size() - open - 2);
    for (const QString &t : args.split(QStringLiteral(", "))) {
        const std::optional<Id> id = m.termId(t);
        if (!id)
            return std::nullopt;
        k.push_back(*id);
    }
    return k;
}

// Goals for a random model: facts a random walk of a few parallel steps (in
// the solver's semantics) makes hold that did not at the start, so that most
// cases have a plan; sometimes one of the generator's own guesses instead,
// which often has none.
std::vector<Key> walkGoals(const Problem &p, quint32 seed, const std::vector<Key> &guesses)
{
    QRandomGenerator rng(seed ^ 0x9e3779b9u);
    // Half the walks take steps the planner's semantics has not, so that
    // the weaker semantics get cases where they differ.
    const Solver solver(p, rng.bounded(2) ? Semantics::Leveled : Semantics::Brief);
    std::string s = p.initialState(), out;
    int least = 100;
    for (int k = 1 + static_cast<int>(rng.bounded(3)); k > 0; --k) {
        std::vector<int> app;
        for (int a = 0; a < static_cast<int>(p.actions.size()); ++a)
            if (solver.applicable(s, a))
                app.push_back(a);
        std::shuffle(app.begin(), app.end(), rng);
        std::vector<int> chosen;
        for (int a : app) {
            if (!chosen.empty() && rng.bounded(100) < 50)
                continue;
            if (std::any_of(chosen.begin(), chosen.end(),
                            [&](int b) { return solver.interfere(a, b); }))
                continue;
            chosen.push_back(a);
            if (!solver.step(s, chosen, out, least))
                chosen.pop_back();
        }
        if (chosen.empty())
            break;
        solver.step(s, chosen, out, least);
        s = out;
    }
    std::vector<Key> reached;
    for (std::size_t f = 0; f < p.keys.size(); ++f)
        if (validityIn(s, static_cast<int>(f)) >= GoalThreshold &&
            (f >= p.initial.size() || p.initial[f] < GoalThreshold))
            reached.push_back(p.keys[f]);
    std::vector<Key> goals;
    for (int k = 1 + static_cast<int>(rng.bounded(3)); k > 0; --k) {
        const bool guess = reached.empty() || rng.bounded(100) < 20;
        const std::vector<Key> &from = guess ? guesses : reached;
        if (from.empty())
            continue;
        const Key &g = from[rng.bounded(static_cast<quint32>(from.size()))];
        if (std::find(goals.begin(), goals.end(), g) == goals.end())
            goals.push_back(g);
    }
    return goals;
}

QString outcomeText(const reason::PlanResult &r)
{
    switch (r.outcome) {
    case reason::PlanResult::Outcome::Found:
        return QStringLiteral("a plan of %1 parallel step(s), validity %2")
            .arg(r.plan.levels)
            .arg(r.plan.validity);
    case reason::PlanResult::Outcome::NoPlan:
        return QStringLiteral("no plan");
    case reason::PlanResult::Outcome::Cancelled:
        return QStringLiteral("cancelled");
    case reason::PlanResult::Outcome::LengthExceeded:
        return QStringLiteral("length exceeded");
    }
    return {};
}

QString answerText(const Answer &a)
{
    if (a.gaveUp)
        return QStringLiteral("gave up");
    return a.found ? QStringLiteral("a plan of %1 parallel step(s), validity %2")
                         .arg(a.levels)
                         .arg(a.validity)
                   : QStringLiteral("no plan");
}

// Empty when the planner's answer is the solver's and its plan replays; else why not.
QString compare(const Case &c, const Answer &a, Semantics sem)
{
    const reason::PlanResult &r = c.result;
    const bool found = r.outcome == reason::PlanResult::Outcome::Found;
    if (found != a.found || (found && (r.plan.levels != a.levels || r.plan.validity != a.validity)))
        return QStringLiteral("planner: %1; brute force (%2): %3")
            .arg(outcomeText(r), QLatin1String(semanticsName(sem)), answerText(a));
    if (found)
        if (const QString e = replay(*c.model, *c.world, c.problem, sem, r.plan); !e.isEmpty())
            return QStringLiteral("the planner's plan does not replay (%1): %2")
                .arg(QLatin1String(semanticsName(sem)), e);
    return {};
}

constexpr qint64 Budget = 10000; // step evaluations per instance: keeps each one tiny

struct Expected
{
    bool found = true;
    int levels = 0;
    int validity = 100;
};

// For a handcrafted case: empty when the planner and the solver (in the
// given semantics) both give the expected answer and the planner's plan
// replays; else what differs.
QString verdict(const Case &c, Expected e, Semantics sem = Semantics::Leveled)
{
    if (!c.error.isEmpty())
        return c.error;
    const Answer a = Solver(c.problem, sem).solve(1000000);
    const Answer want{e.found, e.found ? e.levels : 0, e.found ? e.validity : 0, false};
    const bool found = c.result.outcome == reason::PlanResult::Outcome::Found;
    QStringList out;
    if (found != e.found ||
        (found && (c.result.plan.levels != e.levels || c.result.plan.validity != e.validity)))
        out << QStringLiteral("the planner gives %1, expected %2")
                   .arg(outcomeText(c.result), answerText(want));
    if (a.gaveUp)
        out << QStringLiteral("the brute force (%1) gave up: too many states")
                   .arg(QLatin1String(semanticsName(sem)));
    else if (a.found != e.found || (a.found && (a.levels != e.levels || a.validity != e.validity)))
        out << QStringLiteral("the brute force (%1) gives %2, expected %3")
                   .arg(QLatin1String(semanticsName(sem)), answerText(a), answerText(want));
    if (found)
        if (const QString r = replay(*c.model, *c.world, c.problem, sem, c.result.plan);
            !r.isEmpty())
            out << QStringLiteral("the planner's plan does not replay: ") + r;
    if (!out.isEmpty() && found)
        out << QStringLiteral("the planner's plan:\n") + planText(*c.model, c.result.plan);
    return out.join(QLatin1Char('\n'));
}

// A saved task of the case and what it should give.
struct TaskCase
{
    const char *task;
    Expected expected;
};

// Plans each task: empty when every one gives what is expected, else a line
// per task that does not.
QString verdicts(Case &c, std::initializer_list<TaskCase> tasks)
{
    QStringList failures;
    for (const TaskCase &t : tasks) {
        planTask(c, QString::fromUtf8(t.task));
        if (const QString v = verdict(c, t.expected); !v.isEmpty())
            failures << QString::fromUtf8(t.task) + QStringLiteral(": ") + v;
    }
    return failures.join(QLatin1Char('\n'));
}

// Whether a step of the planner's plan binds the term.
bool planUses(const Case &c, const QString &term)
{
    const std::optional<Id> id = c.model->termId(term);
    for (const reason::PlanStep &st : c.result.plan.steps)
        if (id && st.terms.contains(*id))
            return true;
    return false;
}

// The apartment of the handcrafted cases: Прихожая leads to Кухня through
// Дверь-кухни, and round through Гостиная (Дверь-гостиной, then Дверь-купе);
// Окно-кухни also "connects" Прихожая and Кухня, but it is a window. Балкон
// has no way in. %1 is the groups, %2 the rule's threshold section, %3 the tasks.
QString apartment(const QString &groups, const QString &threshold, const QString &tasks)
{
    return QStringLiteral(R"(Предикаты:
  Позиция РБ-В_(Помещение) "Где РБ-2"
  Позиция _СОЕДИНЯЕТ_(Проём, Помещение, Помещение)
  Состояние _НАХОДИТСЯ-В-СОСТОЯНИИ_(Проём, Состояние-проёма)
Термы:
  Помещение это Терм
  Проём это Терм
  Дверь это Проём
  Окно это Проём
  Состояние-проёма это Терм
  Открыта это Состояние-проёма
  Прихожая это Помещение
  Гостиная это Помещение
  Кухня это Помещение
  Балкон это Помещение
  Дверь-кухни это Дверь
  Дверь-гостиной это Дверь
  Дверь-купе-кухни это Дверь
  Окно-кухни это Окно
Группа: Карта
  _СОЕДИНЯЕТ_(Дверь-кухни, Прихожая, Кухня)
  _СОЕДИНЯЕТ_(Дверь-гостиной, Прихожая, Гостиная)
  _СОЕДИНЯЕТ_(Дверь-купе-кухни, Гостиная, Кухня)
  _СОЕДИНЯЕТ_(Окно-кухни, Прихожая, Кухня)
Группа: Старт
  РБ-В_(Прихожая)
%1
Действие: Проезд-через_из_в_
(Параметры: Дверь ?д, Помещение ?из, Помещение ?в)
(Предусловие:
  РБ-В_(?из)
  _СОЕДИНЯЕТ_(?д, ?из, ?в)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(?д, Открыта))
(Эффект+: РБ-В_(?в))
(Эффект-: РБ-В_(?из))
%2
%3)")
        .arg(groups, threshold, tasks);
}

} // namespace

class TestPlannerBrute : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<Models> m_models;

private Q_SLOTS:
    void initTestCase()
    {
        m_models = std::make_unique<Models>();
        g_models = m_models.get();
    }
    void cleanupTestCase()
    {
        g_models = nullptr;
        m_models.reset();
    }
    void randomModels();
    void typingWindowIsNoDoor();
    void typingTwoParents();
    void thresholdBelowIsNotPassed();
    void shortestBeforeMostValid();
    void laterGroupOverrides();
    void unreachableGoalHasNoPlan();
    void goalsThatExcludeEachOther();
    void goalsAlreadyHold();
    void loweringWithinAStep();
    void parallelStepReadsTheStateBeforeIt();
    void sameFactAddedAtTwoValidities();
    void logicRuleOverChangingFacts();
    void sampleTasks();
};

void TestPlannerBrute::randomModels()
{
    // SEMA_PLANNER_BRUTE_CASES=N compares more cases (seeds 1, 2, ...), by hand.
    const int more = qEnvironmentVariableIntValue("SEMA_PLANNER_BRUTE_CASES");
    const int wanted = more > 0 ? more : 250;
    int compared = 0, tooBig = 0, found = 0, noPlan = 0, parallel = 0, seed = 0;
    int briefDiffs = 0, independentDiffs = 0, stepValidityDiffs = 0;
    QString firstBrief, firstIndependent;
    QStringList failures;
    QString firstText, firstOutcome; // the first failing case, to load again from its text
    while (compared < wanted && seed < 4 * wanted) {
        ++seed;
        Generator gen(static_cast<quint32>(seed));
        const QString model = gen.model();
        Case c = loadCase(model);
        QVERIFY2(c.error.isEmpty(),
                 qPrintable(QStringLiteral("seed %1: %2\n%3").arg(seed).arg(c.error, model)));
        const Model &m = *c.model;
        QList<Id> context;
        for (const QString &g : gen.context())
            context << *m.groupId(g);
        std::vector<Key> guesses;
        for (const QString &g : gen.goalCandidates())
            if (const std::optional<Key> k = resolve(m, g))
                guesses.push_back(*k);
        const std::vector<Key> goals =
            walkGoals(readProblem(m, context, {}), static_cast<quint32>(seed), guesses);
        QVERIFY(!goals.empty());
        planCase(c, context, goals);
        QVERIFY2(c.problem.error.isEmpty(), qPrintable(c.problem.error));

        const Answer leveled = Solver(c.problem, Semantics::Leveled).solve(Budget);
        if (leveled.gaveUp) {
            ++tooBig;
            continue;
        }
        ++compared;
        const bool planFound = c.result.outcome == reason::PlanResult::Outcome::Found;
        found += leveled.found;
        noPlan += !leveled.found;
        parallel += planFound &&
                    c.result.plan.steps.size() > static_cast<std::size_t>(c.result.plan.levels);
        // The whole case as one file: the model and the task the planner was given.
        QStringList goalText;
        for (const Key &k : goals)
            goalText << keyText(m, k);
        const QString text =
            model +
            QStringLiteral("Задача: Проверка\n(Контекст: %1)\n(Цель: %2)\n")
                .arg(gen.context().join(QStringLiteral(", ")), goalText.join(QLatin1Char(' ')));
        const QString where = QStringLiteral("seed %1\n%2planner's plan:\n%3\n")
                                  .arg(seed)
                                  .arg(text, planText(m, c.result.plan));
        const qsizetype failuresBefore = failures.size();
        if (const QString e = compare(c, leveled, Semantics::Leveled); !e.isEmpty())
            failures << QStringLiteral("%1\n%2").arg(e, where);
        if (planFound) {
            // Any plan of the planner is one in the weaker semantics too.
            for (Semantics s : {Semantics::Brief, Semantics::Independent})
                if (const QString e = replay(m, *c.world, c.problem, s, c.result.plan,
                                             s == Semantics::Brief ? &stepValidityDiffs : nullptr);
                    !e.isEmpty())
                    failures << QStringLiteral("%1 (%2)\n%3")
                                    .arg(e, QLatin1String(semanticsName(s)), where);
        }
        // Where the weaker semantics give another answer (a shorter or more
        // valid plan, never a worse one): counted and shown, not failed.
        for (Semantics s : {Semantics::Brief, Semantics::Independent}) {
            const Answer a = Solver(c.problem, s).solve(Budget);
            if (a.gaveUp)
                continue;
            const bool weaker = a.found >= leveled.found &&
                                (!leveled.found || a.levels < leveled.levels ||
                                 (a.levels == leveled.levels && a.validity >= leveled.validity));
            if (!weaker)
                failures << QStringLiteral("the %1 semantics gives %2, the leveled %3: the solver "
                                           "is wrong\n%4")
                                .arg(QLatin1String(semanticsName(s)), answerText(a),
                                     answerText(leveled), where);
            if (a.found != leveled.found || a.levels != leveled.levels ||
                a.validity != leveled.validity) {
                int &count = s == Semantics::Brief ? briefDiffs : independentDiffs;
                QString &first = s == Semantics::Brief ? firstBrief : firstIndependent;
                if (count++ == 0)
                    first = QStringLiteral("%1: %2 against the planner's %3\n%4")
                                .arg(QLatin1String(semanticsName(s)), answerText(a),
                                     outcomeText(c.result), where);
            }
        }
        if (firstText.isEmpty() && failures.size() > failuresBefore) {
            firstText = text;
            firstOutcome = outcomeText(c.result);
        }
    }
    if (!failures.isEmpty()) {
        // The printed text must be the whole case: loaded on its own, with its
        // task, it gives the planner's answer again.
        Case again = loadCase(firstText);
        planTask(again, QStringLiteral("Проверка"));
        failures[0] +=
            again.error.isEmpty() && outcomeText(again.result) == firstOutcome
                ? QStringLiteral("(the text alone gives the planner's answer again)")
                : QStringLiteral("(the text alone does NOT give the planner's answer "
                                 "again: %1)")
                      .arg(again.error.isEmpty() ? outcomeText(again.result) : again.error);
    }
    qInfo("%d random models compared (%d with a plan, %d with none, %d with a parallel step), "
          "%d too big skipped",
          compared, found, noPlan, parallel, tooBig);
    qInfo("differences with the weaker semantics: brief %d, independent %d; planner step "
          "validities not those before their parallel step: %d",
          briefDiffs, independentDiffs, stepValidityDiffs);
    if (!firstBrief.isEmpty())
        qInfo("first brief difference, %s", qPrintable(firstBrief));
    if (!firstIndependent.isEmpty())
        qInfo("first independent difference, %s", qPrintable(firstIndependent));
    for (const QString &f : std::as_const(failures))
        qWarning("%s", qPrintable(f));
    QVERIFY2(failures.isEmpty(), qPrintable(QStringLiteral("%1 mismatch(es), the first:\n%2")
                                                .arg(failures.size())
                                                .arg(failures.value(0))));
    QVERIFY2(compared >= 200,
             qPrintable(QStringLiteral("only %1 instances small enough").arg(compared)));
    // The cases must exercise what is compared.
    QVERIFY(found >= 100);
    QVERIFY(noPlan >= 20);
    QVERIFY(parallel >= 20);
}

// A parameter typed Дверь never binds Окно-кухни, though through the window
// the kitchen is one step away.
void TestPlannerBrute::typingWindowIsNoDoor()
{
    const QString text = apartment(QStringLiteral(R"(Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-купе-кухни, Открыта)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Окно-кухни, Открыта))"),
                                   {}, QStringLiteral(R"(Задача: В-кухню
(Контекст: Карта, Утро, Старт)
(Цель: РБ-В_(Кухня)))"));
    Case c = loadCase(text);
    planTask(c, QStringLiteral("В-кухню"));
    const QString v = verdict(c, {true, 2, 100});
    QVERIFY2(v.isEmpty(), qPrintable(v));
    QVERIFY(!planUses(c, QStringLiteral("Окно-кухни")));
    QVERIFY(planUses(c, QStringLiteral("Гостиная")));
}

// A term under two parent types binds as either: a French window that is
// also a door is passed, and the plan is one step.
void TestPlannerBrute::typingTwoParents()
{
    QString text = apartment(QStringLiteral(R"(Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-купе-кухни, Открыта)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Окно-кухни, Открыта))"),
                             {}, QStringLiteral(R"(Задача: В-кухню
(Контекст: Карта, Утро, Старт)
(Цель: РБ-В_(Кухня)))"));
    text.replace(QStringLiteral("Окно-кухни это Окно"),
                 QStringLiteral("Окно-кухни это Окно, Дверь"));
    Case c = loadCase(text);
    planTask(c, QStringLiteral("В-кухню"));
    const QString v = verdict(c, {true, 1, 100});
    QVERIFY2(v.isEmpty(), qPrintable(v));
    QVERIFY(planUses(c, QStringLiteral("Окно-кухни")));
}

// Дверь-кухни is open only as an assumption of 40, below the threshold 50:
// the robot goes round through Гостиная, and the plan is as valid as its
// least sure door, Дверь-купе-кухни at 70.
void TestPlannerBrute::thresholdBelowIsNotPassed()
{
    const QString groups = QStringLiteral(R"(Группа: Вечер
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта) : 40
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта) : 90
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-купе-кухни, Открыта) : 70)");
    const QString task = QStringLiteral(R"(Задача: В-кухню
(Контекст: Карта, Вечер, Старт)
(Цель: РБ-В_(Кухня)))");
    {
        Case c = loadCase(apartment(groups, {}, task));
        planTask(c, QStringLiteral("В-кухню"));
        const QString v = verdict(c, {true, 2, 70});
        QVERIFY2(v.isEmpty(), qPrintable(v));
        QVERIFY(!planUses(c, QStringLiteral("Дверь-кухни")));
        QCOMPARE(c.result.plan.steps.size(), 2u);
        QCOMPARE(c.result.plan.steps[0].validity, 90);
        QCOMPARE(c.result.plan.steps[1].validity, 70);
    }
    {
        // At threshold 80 the 70 of Дверь-купе-кухни is not enough either.
        Case c = loadCase(apartment(groups, QStringLiteral("(Порог: 80)"), task));
        planTask(c, QStringLiteral("В-кухню"));
        const QString v = verdict(c, {false});
        QVERIFY2(v.isEmpty(), qPrintable(v));
    }
}

// The shortest plan comes first, though a longer one is more valid: through
// Дверь-кухни at 50 rather than round at 70. At 40 with threshold 40 the
// robot can drive through it, but is then in Кухня only with validity 40,
// below what a goal needs (50).
void TestPlannerBrute::shortestBeforeMostValid()
{
    const QString groups = QStringLiteral(R"(Группа: Вечер
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта) : %1
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта) : 90
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-купе-кухни, Открыта) : 70)");
    const QString task = QStringLiteral(R"(Задача: В-кухню
(Контекст: Карта, Вечер, Старт)
(Цель: РБ-В_(Кухня)))");
    {
        Case c = loadCase(apartment(groups.arg(50), {}, task));
        planTask(c, QStringLiteral("В-кухню"));
        const QString v = verdict(c, {true, 1, 50});
        QVERIFY2(v.isEmpty(), qPrintable(v));
        QVERIFY(planUses(c, QStringLiteral("Дверь-кухни")));
    }
    {
        Case c = loadCase(apartment(groups.arg(40), QStringLiteral("(Порог: 40)"), task));
        planTask(c, QStringLiteral("В-кухню"));
        const QString v = verdict(c, {true, 2, 70});
        QVERIFY2(v.isEmpty(), qPrintable(v));
        QVERIFY(!planUses(c, QStringLiteral("Дверь-кухни")));
    }
}

// A later group of the context overrides an earlier one, down to false (0).
void TestPlannerBrute::laterGroupOverrides()
{
    Case c = loadCase(apartment(QStringLiteral(R"(Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта) : 90
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта) : 100
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-купе-кухни, Открыта) : 60
Группа: Вечер
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта) : 30
Группа: Ночь
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта) : 0
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-купе-кухни, Открыта) : 0)"),
                                {}, QStringLiteral(R"(Задача: Вечер-затем-утро
(Контекст: Карта, Вечер, Утро, Старт)
(Цель: РБ-В_(Кухня))
Задача: Утро-затем-вечер
(Контекст: Карта, Утро, Вечер, Старт)
(Цель: РБ-В_(Кухня))
Задача: Утро-затем-ночь
(Контекст: Карта, Утро, Ночь, Старт)
(Цель: РБ-В_(Кухня))
Задача: Ночь-затем-утро
(Контекст: Карта, Ночь, Утро, Старт)
(Цель: РБ-В_(Кухня)))")));
    QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
    const QString failures =
        verdicts(c, {
                        {"Вечер-затем-утро", {true, 1, 90}}, // Утро's 90 for Дверь-кухни wins
                        {"Утро-затем-вечер", {true, 2, 60}}, // Вечер's 30: round through Гостиная
                        {"Утро-затем-ночь", {false}}, // both ways to Кухня closed
                        {"Ночь-затем-утро", {true, 1, 90}},
                    });
    QVERIFY2(failures.isEmpty(), qPrintable(failures));
}

// No way leads to Балкон: no plan, and the planner names the goal as one
// that can never hold.
void TestPlannerBrute::unreachableGoalHasNoPlan()
{
    Case c = loadCase(apartment(QStringLiteral(R"(Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта))"),
                                {}, QStringLiteral(R"(Задача: На-балкон
(Контекст: Карта, Утро, Старт)
(Цель: РБ-В_(Балкон)))")));
    planTask(c, QStringLiteral("На-балкон"));
    const QString v = verdict(c, {false});
    QVERIFY2(v.isEmpty(), qPrintable(v));
    QCOMPARE(c.result.unreachable.size(), 1u);
    QVERIFY(!c.result.goalsConflict);
}

// Each goal can be reached, never both: the robot is in one room at a time.
void TestPlannerBrute::goalsThatExcludeEachOther()
{
    Case c = loadCase(apartment(QStringLiteral(R"(Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта))"),
                                {}, QStringLiteral(R"(Задача: Везде
(Контекст: Карта, Утро, Старт)
(Цель: РБ-В_(Кухня) РБ-В_(Гостиная)))")));
    planTask(c, QStringLiteral("Везде"));
    const QString v = verdict(c, {false});
    QVERIFY2(v.isEmpty(), qPrintable(v));
    QVERIFY(c.result.unreachable.empty());
    QVERIFY(c.result.goalsConflict);
}

// Goals that already hold need no step, and the plan is as valid as they
// are. Where РБ-2 is in Прихожая only with validity 40, it cannot drive from
// there (threshold 50).
void TestPlannerBrute::goalsAlreadyHold()
{
    Case c = loadCase(apartment(QStringLiteral(R"(Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта)
Группа: Где-то
  РБ-В_(Прихожая) : 70
Группа: Вряд-ли
  РБ-В_(Прихожая) : 40)"),
                                {}, QStringLiteral(R"(Задача: Уже-там
(Контекст: Карта, Утро, Старт)
(Цель: РБ-В_(Прихожая))
Задача: Наверное-там
(Контекст: Карта, Утро, Где-то)
(Цель: РБ-В_(Прихожая) _СОЕДИНЯЕТ_(Дверь-кухни, Прихожая, Кухня))
Задача: Вряд-ли-там
(Контекст: Карта, Утро, Вряд-ли)
(Цель: РБ-В_(Кухня)))")));
    QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
    const QString failures = verdicts(c, {
                                             {"Уже-там", {true, 0, 100}},
                                             {"Наверное-там", {true, 0, 70}},
                                             {"Вряд-ли-там", {false}},
                                         });
    QVERIFY2(failures.isEmpty(), qPrintable(failures));
}

// Two actions of one parallel step, one adding a fact another reads, at a
// lower validity than it had: done in that order, the second could not
// apply. The issue's semantics (preconditions read before the step) would
// allow the step; the planner does not, and neither does the solver's
// "independent" semantics: a parallel step must be valid in every order,
// since the robot does its actions one after another.
void TestPlannerBrute::loweringWithinAStep()
{
    Case c = loadCase(QStringLiteral(R"(Предикаты:
  Состояние _ЕСТЬ-НОЧНИК_(Комната)
  Состояние _ОСВЕЩЕНА_(Комната)
  Состояние _ВИДНА_(Дверь)
  Состояние _СФОТОГРАФИРОВАНА_(Дверь)
Термы:
  Комната это Терм
  Дверь это Терм
  Кухня это Комната
  Дверь-кухни это Дверь
Группа: Вечер
  _ЕСТЬ-НОЧНИК_(Кухня) : 60
  _ВИДНА_(Дверь-кухни) : 90
Действие: Включение-ночника_
(Параметры: Комната ?к)
(Предусловие: _ЕСТЬ-НОЧНИК_(?к))
(Эффект+: _ОСВЕЩЕНА_(?к) _ВИДНА_(Дверь-кухни))
Действие: Фотосъёмка_
(Параметры: Дверь ?д)
(Предусловие: _ВИДНА_(?д))
(Эффект+: _СФОТОГРАФИРОВАНА_(?д))
(Порог: 80)
Задача: Проверка
(Контекст: Вечер)
(Цель: _ОСВЕЩЕНА_(Кухня) _СФОТОГРАФИРОВАНА_(Дверь-кухни)))"));
    planTask(c, QStringLiteral("Проверка"));
    for (Semantics s : {Semantics::Leveled, Semantics::Independent}) {
        const QString v = verdict(c, {true, 2, 60}, s);
        QVERIFY2(v.isEmpty(), qPrintable(v));
    }
    const QString brief = verdict(c, {true, 1, 60}, Semantics::Brief);
    QVERIFY2(brief.contains(QStringLiteral("the planner gives a plan of 2")), qPrintable(brief));
    QVERIFY2(!brief.contains(QStringLiteral("brute force")), qPrintable(brief));
    // Фотосъёмка first: done second, it would read _ВИДНА_ at 60.
    QCOMPARE(c.result.plan.steps.size(), 2u);
    QCOMPARE(c.model->rule(c.result.plan.steps[0].rule)->name, QStringLiteral("Фотосъёмка_"));
}

// An action of a parallel step that adds a precondition of another action
// of the same step, at a higher validity than it had, does not make that
// precondition surer for the other: all the actions of a step apply in the
// state before it. Осмотр-двери_(Дверь-кухни) relies on _ВИДНА_ at 70, and
// so does the plan. With a second door seen at 90 the plan through it is
// the most valid one of one step.
void TestPlannerBrute::parallelStepReadsTheStateBeforeIt()
{
    const QString text = QStringLiteral(R"(Предикаты:
  Состояние _ОСВЕЩЕНА_(Комната)
  Состояние _ВИДНА_(Дверь)
  Состояние _ОСМОТРЕНА_(Комната)
Термы:
  Комната это Терм
  Дверь это Терм
  Кухня это Комната
  Дверь-кухни это Дверь
  %1
Группа: Вечер
  _ВИДНА_(Дверь-кухни) : 70
  %2
Действие: Включение-света_
(Параметры: Комната ?к)
(Эффект+: _ОСВЕЩЕНА_(?к) _ВИДНА_(Дверь-кухни))
Действие: Осмотр_через_
(Параметры: Комната ?к, Дверь ?д)
(Предусловие: _ВИДНА_(?д))
(Эффект+: _ОСМОТРЕНА_(?к))
Задача: Проверка
(Контекст: Вечер)
(Цель: _ОСВЕЩЕНА_(Кухня) _ОСМОТРЕНА_(Кухня)))");
    QStringList failures;
    {
        Case c = loadCase(text.arg(QString(), QString()));
        planTask(c, QStringLiteral("Проверка"));
        if (const QString v = verdict(c, {true, 1, 70}); !v.isEmpty())
            failures << QStringLiteral("one door: ") + v;
    }
    {
        Case c = loadCase(text.arg(QStringLiteral("Дверь-спальни это Дверь"),
                                   QStringLiteral("_ВИДНА_(Дверь-спальни) : 90")));
        planTask(c, QStringLiteral("Проверка"));
        if (const QString v = verdict(c, {true, 1, 90}); !v.isEmpty())
            failures << QStringLiteral("two doors: ") + v;
        else if (!planUses(c, QStringLiteral("Дверь-спальни")))
            failures << QStringLiteral("two doors: the plan does not go through Дверь-спальни");
    }
    QVERIFY2(failures.isEmpty(), qPrintable(failures.join(QLatin1Char('\n'))));
}

// Two actions that would give one fact different validities interfere: done
// one after the other, the fact ends with the validity of whichever ran last,
// so they are not independent and cannot share a parallel step
// (docs/planner.md). Открывание-двери_ (threshold 80, on a fact of 90) and
// Включение-света_ (on an assumption of 60) both mark the kitchen checked:
// two parallel steps, validity 60.
void TestPlannerBrute::sameFactAddedAtTwoValidities()
{
    Case c = loadCase(QStringLiteral(R"(Предикаты:
  Состояние _ЗАКРЫТА_(Дверь)
  Состояние _ОТКРЫТА_(Дверь)
  Состояние _СВЕТ-ВЫКЛЮЧЕН_(Комната)
  Состояние _СВЕТ-ВКЛЮЧЕН_(Комната)
  Состояние _ПРОВЕРЕНА_(Комната)
Термы:
  Комната это Терм
  Дверь это Терм
  Кухня это Комната
  Дверь-кухни это Дверь
Группа: Вечер
  _ЗАКРЫТА_(Дверь-кухни) : 90
  _СВЕТ-ВЫКЛЮЧЕН_(Кухня) : 60
Действие: Открывание-двери_
(Параметры: Дверь ?д)
(Предусловие: _ЗАКРЫТА_(?д))
(Эффект+: _ОТКРЫТА_(?д) _ПРОВЕРЕНА_(Кухня))
(Эффект-: _ЗАКРЫТА_(?д))
(Порог: 80)
Действие: Включение-света_
(Параметры: Комната ?к)
(Предусловие: _СВЕТ-ВЫКЛЮЧЕН_(?к))
(Эффект+: _СВЕТ-ВКЛЮЧЕН_(?к) _ПРОВЕРЕНА_(?к))
(Эффект-: _СВЕТ-ВЫКЛЮЧЕН_(?к))
Задача: Проверка
(Контекст: Вечер)
(Цель: _ОТКРЫТА_(Дверь-кухни) _СВЕТ-ВКЛЮЧЕН_(Кухня)))"));
    planTask(c, QStringLiteral("Проверка"));
    const QString v = verdict(c, {true, 2, 60}, Semantics::Leveled);
    QVERIFY2(v.isEmpty(), qPrintable(v));
}

// The state is always closed under the Logic rules (DESIGN §3), also under
// one that reads a fact actions change: once in Кухня, lit at 80, РБ-2 sees
// it. (The solver knows static Logic rules only: the planner is checked by
// hand here.)
void TestPlannerBrute::logicRuleOverChangingFacts()
{
    Case c = loadCase(QStringLiteral(R"(Предикаты:
  Позиция РБ-В_(Помещение)
  Позиция _СОЕДИНЯЕТ_(Помещение, Помещение)
  Состояние _ОСВЕЩЕНО_(Помещение)
  Состояние РБ-ВИДИТ_(Помещение)
Термы:
  Помещение это Терм
  Прихожая это Помещение
  Кухня это Помещение
Группа: Вечер
  РБ-В_(Прихожая)
  _СОЕДИНЯЕТ_(Прихожая, Кухня)
  _ОСВЕЩЕНО_(Кухня) : 80
Действие: Проезд_из_в_
(Параметры: Помещение ?из, Помещение ?в)
(Предусловие: РБ-В_(?из) _СОЕДИНЯЕТ_(?из, ?в))
(Эффект+: РБ-В_(?в))
(Эффект-: РБ-В_(?из))
Логика: Видимость
(Параметры: Помещение ?п)
(Предусловие: РБ-В_(?п) _ОСВЕЩЕНО_(?п))
(Эффект+: РБ-ВИДИТ_(?п))
Задача: Проверка
(Контекст: Вечер)
(Цель: РБ-ВИДИТ_(Кухня)))"));
    planTask(c, QStringLiteral("Проверка"));
    QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
    QVERIFY2(c.result.outcome == reason::PlanResult::Outcome::Found,
             qPrintable(outcomeText(c.result)));
    QCOMPARE(c.result.plan.levels, 1);
    QCOMPARE(c.result.plan.validity, 80);
}

// The sample apartment's own tasks, with the lengths and validities its
// comments work out by hand: the planner and the brute force agree on them.
void TestPlannerBrute::sampleTasks()
{
    QFile f(QStringLiteral(SEMA_SOURCE_DIR "/samples/apartment.txt"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    Case c = loadCase(QString::fromUtf8(f.readAll()));
    QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
    const QString failures = verdicts(c, {
                                             {"В-кухню-утром", {true, 3, 70}},
                                             {"В-кабинет-вечером", {true, 6, 70}},
                                             {"На-балкон-нельзя", {false, 0, 0}},
                                             {"Из-кабинета-на-кухню-на-сквозняке", {true, 7, 100}},
                                             {"Выключить-свет-в-спальне", {true, 6, 60}},
                                             {"На-зарядку-вечером", {true, 7, 70}},
                                             {"К-книжному-шкафу", {true, 1, 100}},
                                         });
    QVERIFY2(failures.isEmpty(), qPrintable(failures));
}

QTEST_GUILESS_MAIN(TestPlannerBrute)
#include "tst_planner_brute.moc"
