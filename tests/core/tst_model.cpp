#include "model/model.h"
#include "store/database.h"
#include "store/writer.h"
#include "testutil.h"

#include <QSqlQuery>
#include <QTest>

using namespace sema;

namespace {

const char *baseModel = R"(
Предикаты:
  Позиция _НАХОДИТСЯ-В_(Объект, Помещение)
  Состояние _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь, Состояние-двери)
  Свойство _РАВЕН_(Терм, Терм)
Термы:
  Объект это Терм
  Мебель это Объект
  Шкаф это Мебель
  Шкаф-Платяной это Шкаф
  Стол это Мебель
  Стол-письменный это Стол
  Помещение это Терм
  Кабинет это Помещение
  Спальня это Помещение
  Дверь это Объект
  Дверь-Кабинет это Дверь
  Окно это Объект
  Состояние-двери это Терм
  Открыта это Состояние-двери
  Закрыта это Состояние-двери
  Мин-Дист это Терм
  40 это Терм
Группа: Стационарная-модель
  _НАХОДИТСЯ-В_(Стол-письменный, Кабинет)
Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Кабинет, Открыта) : 70
)";

} // namespace

class TestModel : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<test::Fixture> f;
    Id id(const char *name) { return *f->model->termId(QString::fromUtf8(name)); }
    Id pred(const char *name) { return *f->model->predicateId(QString::fromUtf8(name)); }
    // Applies an edit, then checks that undo restores the database exactly and redo re-applies it.
    void revertsExactly(const std::function<Result<Edit>()> &op);

private Q_SLOTS:
    void init();
    void termEdits();
    void termDeleteCascadesAndRestores();
    void termDeleteRefusedWhileUsed();
    void superclassEdits();
    void cycleIsRefused();
    void predicateEdits();
    void propEdits();
    void propSlotsMustFit();
    void groupEdits();
    void ruleEdits();
    void scriptEdits();
    void taskEdits();
    void auditColumnsAreStamped();
    void failedEditChangesNothing();
    void nestedEditsAreOneStep();
    void failedNestedEditRollsBackAll();
    void editOnStaleDataIsRefused();
};

void TestModel::init()
{
    f = std::make_unique<test::Fixture>();
    QVERIFY(f->load(QString::fromUtf8(baseModel)));
}

void TestModel::revertsExactly(const std::function<Result<Edit>()> &op)
{
    const QString before = test::snapshot(*f->db);
    Result<Edit> e = op();
    QVERIFY2(e, qPrintable(e.error()));
    const QString after = test::snapshot(*f->db);
    QVERIFY(before != after);
    QVERIFY(!e->description.isEmpty());
    QVERIFY(f->model->undo(*e));
    QCOMPARE(test::snapshot(*f->db), before);
    QVERIFY(f->model->redo(*e));
    QCOMPARE(test::snapshot(*f->db), after);
}

void TestModel::termEdits()
{
    revertsExactly(
        [&] { return f->model->createTerm(QStringLiteral("Кресло"), QStringLiteral("Мягкое")); });
    QCOMPARE(f->model->term(id("Кресло"))->desc, QStringLiteral("Мягкое"));
    revertsExactly(
        [&] { return f->model->renameTerm(id("Кресло"), QStringLiteral("Кресло-офисное")); });
    QVERIFY(f->model->termId(QStringLiteral("Кресло-офисное")));
    revertsExactly([&] {
        return f->model->describeTerm(id("Кресло-офисное"), QStringLiteral("Офисное кресло"));
    });
    auto tooLong = f->model->describeTerm(id("Стол"), QString(256, QLatin1Char('x')));
    QVERIFY(!tooLong);
    QVERIFY(tooLong.error().contains(QStringLiteral("255")));
    auto clash = f->model->renameTerm(id("Стол"), QStringLiteral("Шкаф"));
    QVERIFY(!clash);
    QVERIFY(clash.error().contains(QStringLiteral("already exists")));
    QVERIFY(!f->model->createTerm(QStringLiteral("  ")));
    QVERIFY(!f->model->deleteTerm(RootTermId));
}

void TestModel::termDeleteCascadesAndRestores()
{
    const Id table = id("Стол-письменный");
    revertsExactly([&] { return f->model->deleteTerm(table); });
    QVERIFY(f->model->term(table)->deleted);
    QVERIFY(!f->model->termId(QStringLiteral("Стол-письменный")));
    // Its props and its classification went with it.
    QVERIFY(!f->model->findProp(pred("_НАХОДИТСЯ-В_"), {table, id("Кабинет")}));
    QVERIFY(!f->model->ancestors(table).contains(id("Мебель")));
    QVERIFY(!f->model->descendants(id("Стол")).contains(table));
    revertsExactly([&] { return f->model->restoreTerm(table); });
    QVERIFY(f->model->findProp(pred("_НАХОДИТСЯ-В_"), {table, id("Кабинет")}));
    QVERIFY(f->model->fits(table, id("Мебель")));
}

void TestModel::termDeleteRefusedWhileUsed()
{
    auto e = f->model->deleteTerm(id("Помещение")); // a slot of _НАХОДИТСЯ-В_
    QVERIFY(!e);
    QVERIFY2(e.error().contains(QStringLiteral("_НАХОДИТСЯ-В_")), qPrintable(e.error()));
}

void TestModel::superclassEdits()
{
    const Id window = id("Окно"), furniture = id("Мебель");
    QVERIFY(!f->model->fits(window, furniture));
    revertsExactly([&] { return f->model->addSuperclass(window, furniture); });
    QVERIFY(f->model->fits(window, furniture));
    QCOMPARE(f->model->superclasses(window).size(), 2);
    revertsExactly([&] { return f->model->removeSuperclass(window, furniture); });
    QVERIFY(!f->model->fits(window, furniture));
    QVERIFY(f->model->fits(window, id("Объект")));
    // Into a group, as the sample keeps its classification in Стационарная-модель.
    const Id group = *f->model->groupId(QStringLiteral("Стационарная-модель"));
    Result<Edit> e = f->model->addSuperclass(window, furniture, group);
    QVERIFY(e);
    QCOMPARE(f->model->validity(group, e->id), std::optional<int>(100));
    QVERIFY(!f->model->addSuperclass(window, furniture)); // already there
    QVERIFY(!f->model->removeSuperclass(window, id("Стол")));
}

void TestModel::cycleIsRefused()
{
    auto e = f->model->addSuperclass(id("Мебель"), id("Шкаф-Платяной"));
    QVERIFY(!e);
    QVERIFY2(e.error().contains(QStringLiteral("cycle")), qPrintable(e.error()));
    QVERIFY2(e.error().contains(QStringLiteral("Шкаф")), qPrintable(e.error()));
    QVERIFY(!f->model->addSuperclass(id("Шкаф"), id("Шкаф")));
}

void TestModel::predicateEdits()
{
    Predicate p;
    p.name = QStringLiteral("НАХОДИТСЯ-ОКОЛО");
    p.typeId = int(PredicateType::Position);
    p.slots = {id("Объект"), id("Объект")};
    revertsExactly([&] { return f->model->createPredicate(p); });
    Predicate q = *f->model->predicate(pred("НАХОДИТСЯ-ОКОЛО"));
    QCOMPARE(q.slots, p.slots);
    q.slots = {id("Мебель"), id("Объект")};
    q.desc = QStringLiteral("Рядом");
    revertsExactly([&] { return f->model->updatePredicate(q); });
    QCOMPARE(f->model->predicate(q.id)->slots.first(), id("Мебель"));
    // A slot change that props would not fit is refused.
    Predicate r = *f->model->predicate(pred("_НАХОДИТСЯ-В_"));
    r.slots = {id("Шкаф"), id("Помещение")};
    auto e = f->model->updatePredicate(r);
    QVERIFY(!e);
    QVERIFY2(e.error().contains(QStringLiteral("Стол-письменный")), qPrintable(e.error()));
    Predicate bad = p;
    bad.name = QStringLiteral("ЭТО-2");
    bad.typeId = int(PredicateType::Classification);
    bad.slots = {id("Терм")};
    QVERIFY(!f->model->createPredicate(bad));
    revertsExactly([&] { return f->model->deletePredicate(q.id); });
    revertsExactly([&] { return f->model->restorePredicate(q.id); });
}

void TestModel::propEdits()
{
    const Id in = pred("_НАХОДИТСЯ-В_");
    revertsExactly([&] { return f->model->createProp(in, {id("Шкаф-Платяной"), id("Спальня")}); });
    const Id p = *f->model->findProp(in, {id("Шкаф-Платяной"), id("Спальня")});
    revertsExactly([&] { return f->model->setPropTerms(p, {id("Шкаф-Платяной"), id("Кабинет")}); });
    QCOMPARE(f->model->prop(p)->terms.last(), id("Кабинет"));
    revertsExactly([&] { return f->model->deleteProp(p); });
    revertsExactly([&] { return f->model->restoreProp(p); });
    QVERIFY(!f->model->createProp(in, {id("Шкаф-Платяной"), id("Кабинет")})); // duplicate
}

void TestModel::propSlotsMustFit()
{
    const Id state = pred("_НАХОДИТСЯ-В-СОСТОЯНИИ_");
    auto e = f->model->createProp(state, {id("Окно"), id("Открыта")}); // a window is not a door
    QVERIFY(!e);
    QVERIFY2(e.error().contains(QStringLiteral("does not fit slot 1")), qPrintable(e.error()));
    QVERIFY(!f->model->createProp(state, {id("Дверь-Кабинет")}));
}

void TestModel::groupEdits()
{
    revertsExactly([&] {
        return f->model->createGroup(QStringLiteral("Вечер"), QStringLiteral("После 18:00"));
    });
    const Id evening = *f->model->groupId(QStringLiteral("Вечер"));
    const Id open =
        *f->model->findProp(pred("_НАХОДИТСЯ-В-СОСТОЯНИИ_"), {id("Дверь-Кабинет"), id("Открыта")});
    revertsExactly([&] { return f->model->setValidity(evening, open, 30); });
    QCOMPARE(f->model->validity(evening, open), std::optional<int>(30));
    revertsExactly([&] { return f->model->setValidity(evening, open, 80); });
    revertsExactly([&] { return f->model->removeFromGroup(evening, open); });
    QCOMPARE(f->model->validity(evening, open), std::nullopt);
    revertsExactly(
        [&] { return f->model->setValidity(evening, open, 10); }); // back after a soft delete
    QVERIFY(!f->model->setValidity(evening, open, 101));
    revertsExactly(
        [&] { return f->model->updateGroup(evening, QStringLiteral("Ночь"), QString()); });
    revertsExactly([&] { return f->model->deleteGroup(evening); });
    revertsExactly([&] { return f->model->restoreGroup(evening); });
}

void TestModel::ruleEdits()
{
    Rule r;
    r.name = QStringLiteral("Остановка-из-за-близости-препятствия");
    r.typeId = int(RuleType::Action);
    r.params = {{id("Объект"), QStringLiteral("?х")}, {id("Мин-Дист"), QString()}};
    Statement st;
    st.predicateId = pred("_РАВЕН_");
    st.args = {{false, {}, id("Мин-Дист")}, {false, {}, id("40")}};
    r.section(Section::Precondition) << st;
    r.threshold = 60;
    revertsExactly([&] { return f->model->createRule(r); });
    Rule stored = *f->model->rule(*f->model->ruleId(r.name));
    QVERIFY(stored.params[1].isConstant());
    QCOMPARE(stored.section(Section::Precondition), r.section(Section::Precondition));
    QCOMPARE(stored.threshold, std::optional<int>(60));
    stored.probability = 20;
    stored.threshold.reset();
    Statement eff;
    eff.predicateId = pred("_НАХОДИТСЯ-В_");
    eff.args = {{true, QStringLiteral("?х"), id("Объект")}, {false, {}, id("Кабинет")}};
    stored.section(Section::EffectAdd) << eff;
    revertsExactly([&] { return f->model->updateRule(stored); });
    QCOMPARE(f->model->rule(stored.id)->section(Section::EffectAdd).size(), 1);
    QCOMPARE(f->model->rule(stored.id)->effectiveThreshold(), DefaultThreshold);
    Rule bad = r;
    bad.name = QStringLiteral("Плохое");
    bad.threshold = 150;
    QVERIFY(!f->model->createRule(bad));
    revertsExactly([&] { return f->model->deleteRule(stored.id); });
    revertsExactly([&] { return f->model->restoreRule(stored.id); });
}

void TestModel::scriptEdits()
{
    Rule move;
    move.name = QStringLiteral("Переместить");
    move.params = {{id("Объект"), QStringLiteral("?o")}};
    QVERIFY(f->model->createRule(move));
    const Id ruleId = *f->model->ruleId(move.name);
    const Id open =
        *f->model->findProp(pred("_НАХОДИТСЯ-В-СОСТОЯНИИ_"), {id("Дверь-Кабинет"), id("Открыта")});
    const Id table =
        *f->model->findProp(pred("_НАХОДИТСЯ-В_"), {id("Стол-письменный"), id("Кабинет")});
    Script s;
    s.name = QStringLiteral("Сценарий-1");
    s.precondition = {{open, true}, {table, false}};
    ScriptStep step;
    step.ruleOrScriptId = ruleId;
    step.terms = {id("Шкаф")};
    step.facts = {{table, false}, {open, true}};
    s.steps = {step};
    revertsExactly([&] { return f->model->createScript(s); });
    Script stored = *f->model->script(*f->model->scriptId(s.name));
    QCOMPARE(stored.precondition, s.precondition);
    QCOMPARE(stored.steps, s.steps); // fact order kept (FactNo), not FactID order
    ScriptStep sub;
    sub.isScript = true;
    sub.ruleOrScriptId = stored.id;
    Script outer;
    outer.name = QStringLiteral("Сценарий-2");
    outer.steps = {sub};
    revertsExactly([&] { return f->model->createScript(outer); });
    stored.steps << step;
    revertsExactly([&] { return f->model->updateScript(stored); });
    QCOMPARE(f->model->script(stored.id)->steps.size(), 2);
    QVERIFY(!f->model->deleteScript(stored.id)); // a step of Сценарий-2
    QVERIFY(!f->model->deleteProp(open));        // a fact of both scripts
    revertsExactly(
        [&] { return f->model->deleteScript(*f->model->scriptId(QStringLiteral("Сценарий-2"))); });
}

void TestModel::taskEdits()
{
    const Id open =
        *f->model->findProp(pred("_НАХОДИТСЯ-В-СОСТОЯНИИ_"), {id("Дверь-Кабинет"), id("Открыта")});
    Task t;
    t.name = QStringLiteral("Дверь-открыта");
    t.context = {*f->model->groupId(QStringLiteral("Стационарная-модель")),
                 *f->model->groupId(QStringLiteral("Утро"))};
    t.goal = {open};
    t.maxSteps = 3;
    t.minSuccess = 90;
    t.runs = 100;
    revertsExactly([&] { return f->model->createTask(t); });
    Task stored = *f->model->task(*f->model->taskId(t.name));
    QCOMPARE(stored.context, t.context);
    QCOMPARE(stored.goal, t.goal);
    stored.expect = ExpectedOutcome::NoPlan;
    stored.context.removeLast();
    revertsExactly([&] { return f->model->updateTask(stored); });
    QCOMPARE(f->model->task(stored.id)->context.size(), 1);
    QVERIFY(!f->model->deleteGroup(stored.context.first())); // the task's context
    revertsExactly([&] { return f->model->deleteTask(stored.id); });
}

void TestModel::auditColumnsAreStamped()
{
    f->model->setUser(QStringLiteral("инженер"));
    QVERIFY(f->model->createTerm(QStringLiteral("Кресло")));
    QSqlQuery q(f->db->sql());
    q.exec(QStringLiteral("SELECT RecUser, RecDate, Deleted FROM Terms WHERE Name = 'Кресло'"));
    QVERIFY(q.next());
    QCOMPARE(q.value(0).toString(), QStringLiteral("инженер"));
    const QDateTime stamp = QDateTime::fromString(q.value(1).toString(), Qt::ISODate);
    QVERIFY(stamp.isValid());
    QCOMPARE(stamp.timeSpec(), Qt::UTC);
    QVERIFY(qAbs(stamp.secsTo(QDateTime::currentDateTimeUtc())) < 60);
    QCOMPARE(q.value(2).toInt(), 0);
}

void TestModel::failedEditChangesNothing()
{
    const QString before = test::snapshot(*f->db);
    // Fails half-way: the ЭТО prop is written, then the closure finds the cycle.
    QVERIFY(!f->model->addSuperclass(id("Объект"), id("Шкаф")));
    QCOMPARE(test::snapshot(*f->db), before);
    QVERIFY(!f->db->inTransaction());
}

void TestModel::nestedEditsAreOneStep()
{
    // A macro of the editor: a new term, classified, with a fact, as one undoable step.
    revertsExactly([&] {
        return f->model->edit(QStringLiteral("Add Кресло"), [&](Writer &) -> Result<Id> {
            Result<Edit> created = f->model->createTerm(QStringLiteral("Кресло"));
            if (!created)
                return Error{created.error()};
            // Its rows are in the outer edit's journal, not in its own.
            if (!created->changes.isEmpty())
                return Error{QStringLiteral("a nested edit kept its own journal")};
            if (Result<Edit> e = f->model->addSuperclass(created->id, id("Мебель")); !e)
                return Error{e.error()};
            if (Result<Edit> e =
                    f->model->createProp(pred("_НАХОДИТСЯ-В_"), {created->id, id("Кабинет")});
                !e)
                return Error{e.error()};
            return created->id;
        });
    });
    QVERIFY(f->model->fits(id("Кресло"), id("Объект")));
    QVERIFY(!f->db->inTransaction());
}

void TestModel::failedNestedEditRollsBackAll()
{
    const QString before = test::snapshot(*f->db);
    Result<Edit> e = f->model->edit(QStringLiteral("Broken macro"), [&](Writer &) -> Result<Id> {
        if (Result<Edit> c = f->model->createTerm(QStringLiteral("Кресло")); !c)
            return Error{c.error()};
        // Refused (a cycle): the term created above must go too.
        if (Result<Edit> c = f->model->addSuperclass(id("Мебель"), id("Шкаф")); !c)
            return Error{c.error()};
        return Id(0);
    });
    QVERIFY(!e);
    QVERIFY2(e.error().contains(QStringLiteral("cycle")), qPrintable(e.error()));
    QCOMPARE(test::snapshot(*f->db), before);
    QVERIFY(!f->db->inTransaction());
    QVERIFY(f->model->createTerm(QStringLiteral("Кресло"))); // the model still edits
}

// Two clients of one model (a second connection: another editor, on the same
// file or server model). One began renaming a term; the other renamed it first.
void TestModel::editOnStaleDataIsRefused()
{
    auto other = Database::open(f->path, Database::Mode::ReadWrite);
    QVERIFY2(other, qPrintable(other.error()));
    Model maria(**other, QStringLiteral("Мария"));
    const Id stol = id("Стол");
    const Model::Basis seen = f->model->basisOf(QStringLiteral("Terms"), stol);
    QCOMPARE(seen.row.value(1).toString(), QStringLiteral("Стол"));

    QVERIFY(maria.renameTerm(stol, QStringLiteral("Стол-кухонный")));
    f->model->expectBasis(seen);
    Result<Edit> mine = f->model->renameTerm(stol, QStringLiteral("Стол-обеденный"));
    QVERIFY(!mine);
    QVERIFY2(
        mine.error().contains(QStringLiteral("row Terms %1 was changed by Мария at").arg(stol)) &&
            mine.error().contains(QStringLiteral("nothing was changed")),
        qPrintable(mine.error()));
    // Nothing is lost: Мария's name stands, the refused edit left no trace.
    QCOMPARE(f->model->term(stol)->name, QStringLiteral("Стол-кухонный"));
    QVERIFY(!f->db->inTransaction());
    // The expectation held for that one edit only; based on what is there now, it works.
    QVERIFY(f->model->describeTerm(stol, QStringLiteral("Кухонный стол")));
    f->model->expectBasis(f->model->basisOf(QStringLiteral("Terms"), stol));
    QVERIFY(f->model->renameTerm(stol, QStringLiteral("Стол-обеденный")));
    QCOMPARE(maria.term(stol)->name, QStringLiteral("Стол-обеденный"));
    // A basis of a row nobody else touched holds.
    const Id shkaf = id("Шкаф");
    f->model->expectBasis(f->model->basisOf(QStringLiteral("Terms"), shkaf));
    QVERIFY(f->model->renameTerm(shkaf, QStringLiteral("Шкаф-платяной")));
}

QTEST_GUILESS_MAIN(TestModel)
#include "tst_model.moc"
