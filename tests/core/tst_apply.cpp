#include "model/model.h"
#include "notation/apply.h"
#include "notation/printer.h"
#include "store/database.h"
#include "testutil.h"

#include <QTest>

using namespace sema;
using namespace sema::notation;

namespace {

// Classification in the term list, except Кресло's: its edge is in a group.
const char *baseModel = R"(
Предикаты:
  Позиция _НАХОДИТСЯ-В_(Объект, Помещение) "Объект находится в помещении"
  Состояние _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь, Состояние-двери)
  Позиция РБ-НАХОДИТСЯ-В_(Помещение)
Термы:
  Объект это Терм
  Мебель это Объект
  Шкаф это Мебель "Шкаф любого назначения"
  Шкаф-Платяной это Шкаф
  Стол это Мебель
  Стол-письменный это Стол
  Кресло
  Помещение это Терм
  Кабинет это Помещение
  Спальня это Помещение
  Дверь это Объект
  Дверь-Кабинет это Дверь
  Окно это Объект
  Состояние-двери это Терм
  Открыта это Состояние-двери
  Закрыта это Состояние-двери
Группа: Стационарная-модель "Постоянная часть среды"
  Кресло это Мебель
  _НАХОДИТСЯ-В_(Стол-письменный, Кабинет)
Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Кабинет, Закрыта) : 70
  РБ-НАХОДИТСЯ-В_(Спальня)
Действие: Открывание-двери
(Параметры: Дверь ?д)
(Предусловие: _НАХОДИТСЯ-В-СОСТОЯНИИ_(?д, Закрыта))
(Эффект+: _НАХОДИТСЯ-В-СОСТОЯНИИ_(?д, Открыта))
(Эффект-: _НАХОДИТСЯ-В-СОСТОЯНИИ_(?д, Закрыта))
Действие: Переход
(Параметры: Помещение ?из, Помещение ?в, Дверь ?д)
(Предусловие: РБ-НАХОДИТСЯ-В_(?из) _НАХОДИТСЯ-В-СОСТОЯНИИ_(?д, Открыта))
(Эффект+: РБ-НАХОДИТСЯ-В_(?в))
(Эффект-: РБ-НАХОДИТСЯ-В_(?из))
(Порог: 60)
План: В-кабинет
(Предусловие: РБ-НАХОДИТСЯ-В_(Спальня))
(1: Открывание-двери(Дверь-Кабинет)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Кабинет, Открыта)*)
(2: Переход(Спальня, Кабинет, Дверь-Кабинет)
  РБ-НАХОДИТСЯ-В_(Кабинет))
Задача: Утром-в-кабинет "Робот доезжает до кабинета"
(Контекст: Стационарная-модель, Утро)
(Цель: РБ-НАХОДИТСЯ-В_(Кабинет))
(Ожидание: план)
(Макс-шагов: 4)
)";

using Type = ElementType;

QString u(const char *utf8)
{
    return QString::fromUtf8(utf8);
}

} // namespace

class TestApply : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<test::Fixture> f;
    Model &m() { return *f->model; }
    Id term(const char *name) { return *m().termId(u(name)); }
    Id pred(const char *name) { return *m().predicateId(u(name)); }
    Id group(const char *name) { return *m().groupId(u(name)); }
    Id rule(const char *name) { return *m().ruleId(u(name)); }
    Id script(const char *name) { return *m().scriptId(u(name)); }
    Id task(const char *name) { return *m().taskId(u(name)); }
    Id prop(const char *predicate, const QList<Id> &terms)
    {
        return m().findProp(pred(predicate), terms).value_or(0);
    }
    QString print(ElementType type, Id id, Language lang = Language::Russian);
    // Applies text; checks that it changed the model, that undo restores the
    // database exactly and that redo re-applies it.
    Edit appliesExactly(ElementType type, Id id, const QString &text);
    // Applies text that must fail; checks that nothing changed, that the error is
    // placed at line:column, and that checkDefinition says the same.
    void failsAt(ElementType type,
                 Id id,
                 const QString &text,
                 int line,
                 int column,
                 const QString &contains);

private Q_SLOTS:
    void init();
    void printedTextChangesNothing();
    void entriesAreTheDumpsEntries();
    void termEdits();
    void termSuperclassesAreReplaced();
    void termEdgeInAGroupStaysTheGroups();
    void predicateEdits();
    void groupMemberships();
    void ruleEdits();
    void scriptEdits();
    void taskEdits();
    void creation();
    void englishKeywords();
    void errors();
    void checkWritesNothing();
    void errorPositions();
};

void TestApply::init()
{
    f = std::make_unique<test::Fixture>();
    QVERIFY(f->load(u(baseModel)));
}

QString TestApply::print(ElementType type, Id id, Language lang)
{
    const Printer p(m(), lang);
    switch (type) {
    case Type::Term:
        return p.term(id);
    case Type::Predicate:
        return p.predicate(id);
    case Type::Group:
        return p.group(id);
    case Type::Rule:
        return p.rule(*m().rule(id));
    case Type::Script:
        return p.script(*m().script(id));
    case Type::Task:
        return p.task(*m().task(id));
    }
    return {};
}

Edit TestApply::appliesExactly(ElementType type, Id id, const QString &text)
{
    const QString before = test::snapshot(*f->db);
    Result<Edit> e = applyDefinition(m(), type, id, text);
    [&] {
        QVERIFY2(e, qPrintable(e.error()));
        QVERIFY(!e->changes.isEmpty());
        QVERIFY(!e->description.isEmpty());
        QVERIFY(!f->db->inTransaction());
        if (id)
            QCOMPARE(e->id, id);
        const QString after = test::snapshot(*f->db);
        QVERIFY(before != after);
        QVERIFY(m().undo(*e));
        QCOMPARE(test::snapshot(*f->db), before);
        QVERIFY(m().redo(*e));
        QCOMPARE(test::snapshot(*f->db), after);
    }();
    return e ? e.value() : Edit{};
}

void TestApply::failsAt(
    ElementType type, Id id, const QString &text, int line, int column, const QString &contains)
{
    const QString before = test::snapshot(*f->db);
    const Status checked = checkDefinition(m(), type, id, text);
    Result<Edit> e = applyDefinition(m(), type, id, text);
    QVERIFY(!e);
    QCOMPARE(test::snapshot(*f->db), before);
    QVERIFY(!f->db->inTransaction());
    QVERIFY2(e.error().contains(contains), qPrintable(e.error()));
    const std::optional<TextPosition> at = errorPosition(e.error());
    QVERIFY2(at, qPrintable(e.error()));
    QCOMPARE(at->line, line);
    QCOMPARE(at->column, column);
    QVERIFY(!checked);
    QCOMPARE(checked.error(), e.error());
}

// Every element of the model, printed in either language, applies as no change.
void TestApply::printedTextChangesNothing()
{
    QList<std::pair<Type, Id>> all;
    for (const Term &t : m().terms())
        all.append({Type::Term, t.id});
    for (const Predicate &p : m().predicates())
        all.append({Type::Predicate, p.id});
    for (const Group &g : m().groups())
        all.append({Type::Group, g.id});
    for (const Rule &r : m().rules())
        all.append({Type::Rule, r.id});
    for (const Script &s : m().scripts())
        all.append({Type::Script, s.id});
    for (const Task &t : m().tasks())
        all.append({Type::Task, t.id});
    const QString before = test::snapshot(*f->db);
    for (Language lang : {Language::Russian, Language::English})
        for (const auto &[type, id] : std::as_const(all)) {
            const QString text = print(type, id, lang);
            QVERIFY(!text.isEmpty());
            const Status checked = checkDefinition(m(), type, id, text);
            QVERIFY2(checked, qPrintable(text + checked.error()));
            Result<Edit> e = applyDefinition(m(), type, id, text);
            QVERIFY2(e, qPrintable(text + e.error()));
            QVERIFY2(e->changes.isEmpty(), qPrintable(text));
            QCOMPARE(e->id, id);
        }
    QCOMPARE(test::snapshot(*f->db), before);
}

// One way of printing: each element's text is its part of the dump.
void TestApply::entriesAreTheDumpsEntries()
{
    const Printer p(m());
    const QString dump = p.model();
    QCOMPARE(p.term(term("Шкаф")), u("Термы:\n  Шкаф это Мебель \"Шкаф любого назначения\"\n"));
    QCOMPARE(p.term(term("Кресло")), u("Термы:\n  Кресло\n"));
    QCOMPARE(p.predicate(pred("_НАХОДИТСЯ-В_")),
             u("Предикаты:\n  Позиция _НАХОДИТСЯ-В_(Объект, Помещение) "
               "\"Объект находится в помещении\"\n"));
    const QString morning = p.group(group("Утро"));
    QCOMPARE(morning, u("Группа: Утро\n"
                        "  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Кабинет, Закрыта) : 70\n"
                        "  РБ-НАХОДИТСЯ-В_(Спальня)\n"));
    QVERIFY(dump.contains(morning));
    const QString fixed = p.group(group("Стационарная-модель"));
    QVERIFY(fixed.contains(u("\n  Кресло это Мебель\n")));
    QVERIFY(dump.contains(fixed));
    for (const Term &t : m().terms())
        QVERIFY(dump.contains(p.term(t.id).section(QLatin1Char('\n'), 1)));
    QVERIFY(p.term(987654).isEmpty());
}

void TestApply::termEdits()
{
    const Id wardrobe = term("Шкаф");
    QCOMPARE(appliesExactly(Type::Term, wardrobe, u("Термы:\n  Шкаф это Мебель \"Любой шкаф\"\n"))
                 .description,
             u("Describe term Шкаф"));
    QCOMPARE(m().term(wardrobe)->desc, u("Любой шкаф"));
    // No description in the text: none in the model.
    appliesExactly(Type::Term, wardrobe, u("Термы:\n  Шкаф это Мебель\n"));
    QCOMPARE(m().term(wardrobe)->desc, QString());
    // Renamed, its old name names nothing, even in its own text.
    failsAt(Type::Term, wardrobe, u("Термы:\n  Шкаф2 это Шкаф\n"), 2, 13, u("unknown term 'Шкаф'"));
    // A rename keeps the ID: the rule and the script that name Дверь-Кабинет follow it.
    const Id door = term("Дверь-Кабинет");
    const Edit renamed =
        appliesExactly(Type::Term, door, u("Термы:\n  Дверь-Кабинета это Дверь\n"));
    QCOMPARE(renamed.description, u("Rename term Дверь-Кабинет to Дверь-Кабинета"));
    QCOMPARE(m().termId(u("Дверь-Кабинета")), std::optional<Id>(door));
    QVERIFY(!m().termId(u("Дверь-Кабинет")));
    QVERIFY(
        print(Type::Script, script("В-кабинет")).contains(u("Открывание-двери(Дверь-Кабинета)")));
    QVERIFY(print(Type::Group, group("Утро")).contains(u("(Дверь-Кабинета, Закрыта) : 70")));
    // Several changes at once are one step, described by the element.
    const Edit both =
        appliesExactly(Type::Term, door, u("Термы:\n  Дверь-К это Дверь \"Дверь\"\n"));
    QCOMPARE(both.description, u("Change term Дверь-Кабинета"));
}

void TestApply::termSuperclassesAreReplaced()
{
    const Id robe = term("Шкаф-Платяной");
    const Edit e = appliesExactly(Type::Term, robe, u("Термы:\n  Шкаф-Платяной это Стол, Окно\n"));
    QCOMPARE(e.description, u("Change term Шкаф-Платяной"));
    QList<Id> supers = m().superclasses(robe);
    std::sort(supers.begin(), supers.end());
    QList<Id> expected{term("Стол"), term("Окно")};
    std::sort(expected.begin(), expected.end());
    QCOMPARE(supers, expected);
    // TermTypes follows: below Стол and Окно, no longer below Шкаф.
    QVERIFY(m().fits(robe, term("Стол")));
    QVERIFY(m().fits(robe, term("Окно")));
    QVERIFY(m().fits(robe, term("Мебель")));
    QVERIFY(m().fits(robe, term("Объект")));
    QVERIFY(!m().fits(robe, term("Шкаф")));
    QVERIFY(!m().descendants(term("Шкаф")).contains(robe));
    // Dropping every superclass.
    appliesExactly(Type::Term, robe, u("Термы:\n  Шкаф-Платяной\n"));
    QVERIFY(m().superclasses(robe).isEmpty());
    QVERIFY(m().ancestors(robe).isEmpty());
    // A classification cycle is refused at the superclass that makes it.
    failsAt(Type::Term, term("Мебель"), u("Термы:\n  Мебель это Объект,\n    Стол-письменный\n"), 3,
            5, u("classification cycle: Мебель → Стол → Стол-письменный → Мебель"));
}

void TestApply::termEdgeInAGroupStaysTheGroups()
{
    const Id chair = term("Кресло");
    // The entry lists no superclass: its edge is printed (and edited) by its group.
    appliesExactly(Type::Term, chair, u("Термы:\n  Кресло \"Мягкое\"\n"));
    QCOMPARE(m().superclasses(chair), QList<Id>{term("Мебель")});
    // Listing the group's edge changes nothing.
    const QString before = test::snapshot(*f->db);
    auto e = applyDefinition(m(), Type::Term, chair, u("Термы:\n  Кресло это Мебель \"Мягкое\"\n"));
    QVERIFY2(e, qPrintable(e.error()));
    QVERIFY(e->changes.isEmpty());
    QCOMPARE(test::snapshot(*f->db), before);
    // An edge in no group is added beside it.
    appliesExactly(Type::Term, chair, u("Термы:\n  Кресло это Окно \"Мягкое\"\n"));
    QCOMPARE(Printer(m()).term(chair), u("Термы:\n  Кресло это Окно \"Мягкое\"\n"));
    QVERIFY(m().fits(chair, term("Мебель")));
    QVERIFY(m().fits(chair, term("Окно")));
}

void TestApply::predicateEdits()
{
    const Id in = pred("_НАХОДИТСЯ-В_");
    appliesExactly(Type::Predicate, in,
                   u("Предикаты:\n  Позиция _НАХОДИТСЯ-ВНУТРИ_(Объект, Помещение)\n"));
    const std::optional<Predicate> p = m().predicate(in);
    QCOMPARE(p->name, u("_НАХОДИТСЯ-ВНУТРИ_"));
    QCOMPARE(p->desc, QString());
    QCOMPARE(m().predicateId(u("_НАХОДИТСЯ-ВНУТРИ_")), std::optional<Id>(in));
    QVERIFY(print(Type::Group, group("Стационарная-модель"))
                .contains(u("_НАХОДИТСЯ-ВНУТРИ_(Стол-письменный, Кабинет)")));
    // Used by a rule: the rule follows the rename.
    const Id state = pred("_НАХОДИТСЯ-В-СОСТОЯНИИ_");
    appliesExactly(Type::Predicate, state,
                   u("Предикаты:\n  Свойство СОСТОЯНИЕ(Дверь, Состояние-двери) \"Дверь\"\n"));
    QCOMPARE(m().predicate(state)->typeId, int(PredicateType::Property));
    QVERIFY(print(Type::Rule, rule("Открывание-двери"))
                .contains(u("(Предусловие: СОСТОЯНИЕ(Дверь ?д, Закрыта))")));
}

void TestApply::groupMemberships()
{
    const Id morning = group("Утро");
    const Id door = term("Дверь-Кабинет");
    const Id closed = prop("_НАХОДИТСЯ-В-СОСТОЯНИИ_", {door, term("Закрыта")});
    const Id inBedroom = prop("РБ-НАХОДИТСЯ-В_", {term("Спальня")});
    QVERIFY(closed && inBedroom);
    const qsizetype props = m().props().size();
    // A validity changes, a fact leaves, a new fact (and its prop) and a new edge come in.
    const Edit e = appliesExactly(Type::Group, morning,
                                  u("Группа: Утро \"Утро буднего дня\"\n"
                                    "  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Кабинет, Закрыта) : 40\n"
                                    "  _НАХОДИТСЯ-В_(Шкаф, Спальня) : 90\n"
                                    "  Окно это Мебель\n"));
    QCOMPARE(e.description, u("Change group Утро"));
    QCOMPARE(m().group(morning)->desc, u("Утро буднего дня"));
    QCOMPARE(m().validity(morning, closed), std::optional<int>(40));
    QVERIFY(!m().validity(morning, inBedroom));
    QVERIFY(m().prop(inBedroom) && !m().prop(inBedroom)->deleted); // out of the group, not deleted
    const Id wardrobe = prop("_НАХОДИТСЯ-В_", {term("Шкаф"), term("Спальня")});
    QVERIFY(wardrobe);
    QCOMPARE(m().validity(morning, wardrobe), std::optional<int>(90));
    QVERIFY(m().fits(term("Окно"), term("Мебель")));
    QCOMPARE(m().props().size(), props + 2);
    QCOMPARE(m().memberships(morning).size(), 3);
    // One change alone is described as that change.
    const Edit one = appliesExactly(Type::Group, morning,
                                    u("Группа: Утро \"Утро буднего дня\"\n"
                                      "  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Кабинет, Закрыта) : 40\n"
                                      "  _НАХОДИТСЯ-В_(Шкаф, Спальня)\n"
                                      "  Окно это Мебель\n"));
    QCOMPARE(one.description, u("Set validity of _НАХОДИТСЯ-В_(Шкаф, Спальня) in Утро to 100"));
    // Order in the text does not matter; a rename keeps the ID (the task's context follows).
    appliesExactly(Type::Group, morning,
                   u("Группа: Утро-будни\n  Окно это Мебель\n"
                     "  _НАХОДИТСЯ-В_(Шкаф, Спальня)\n"
                     "  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Кабинет, Закрыта) : 40\n"));
    QCOMPARE(m().groupId(u("Утро-будни")), std::optional<Id>(morning));
    QVERIFY(print(Type::Task, task("Утром-в-кабинет"))
                .contains(u("(Контекст: Стационарная-модель, Утро-будни)")));
    // The same fact twice with two validities.
    failsAt(Type::Group, morning,
            u("Группа: Утро-будни\n  Окно это Мебель : 50\n"
              "  Окно это Мебель : 60\n"),
            3, 3, u("already in group 'Утро-будни' at line 2 with validity 50"));
    // Two new edges that make a cycle together: only the write finds it, at the
    // second edge, and changes nothing.
    const QString cycle = u("Группа: Утро-будни\n  Окно это Шкаф\n  Шкаф это Окно\n");
    QVERIFY(checkDefinition(m(), Type::Group, morning, cycle));
    const QString before = test::snapshot(*f->db);
    auto refused = applyDefinition(m(), Type::Group, morning, cycle);
    QVERIFY(!refused);
    QVERIFY2(refused.error().startsWith(QStringLiteral("3:3: ")) &&
                 refused.error().contains(QStringLiteral("classification cycle")),
             qPrintable(refused.error()));
    QCOMPARE(test::snapshot(*f->db), before);
    QVERIFY(!f->db->inTransaction());
    // A new fact must fit its predicate's slots (the model's check).
    failsAt(Type::Group, morning, u("Группа: Утро-будни\n  _НАХОДИТСЯ-В_(Кабинет, Спальня)\n"), 2,
            3, u("'Кабинет' does not fit slot 1"));
}

void TestApply::ruleEdits()
{
    const Id open = rule("Открывание-двери");
    const Edit e = appliesExactly(Type::Rule, open,
                                  u("Действие: Открывание-двери\n"
                                    "(Параметры: Дверь ?д)\n"
                                    "(Предусловие: _НАХОДИТСЯ-В-СОСТОЯНИИ_(?д, "
                                    "Закрыта) РБ-НАХОДИТСЯ-В_(Кабинет))\n"
                                    "(Эффект+: _НАХОДИТСЯ-В-СОСТОЯНИИ_(?д, Открыта))\n"
                                    "(Порог: 70)\n"
                                    "(Описание: \"Робот открывает дверь\")\n"));
    QCOMPARE(e.description, u("Change rule Открывание-двери"));
    const Rule r = *m().rule(open);
    QCOMPARE(r.threshold, std::optional<int>(70));
    QCOMPARE(r.desc, u("Робот открывает дверь"));
    QCOMPARE(r.section(Section::Precondition).size(), 2);
    QVERIFY(r.section(Section::EffectDel).isEmpty());
    // Renamed: the script's step refers to it by ID.
    QString text = Printer(m()).rule(r);
    text.replace(u("Открывание-двери"), u("Открыть-дверь"));
    appliesExactly(Type::Rule, open, text);
    QCOMPARE(m().ruleId(u("Открыть-дверь")), std::optional<Id>(open));
    QVERIFY(
        print(Type::Script, script("В-кабинет")).contains(u("(1: Открыть-дверь(Дверь-Кабинет)")));
    // The type may change (Логика here).
    text.replace(u("Действие:"), u("Логика:"));
    appliesExactly(Type::Rule, open, text);
    QCOMPARE(m().rule(open)->typeId, int(RuleType::Logic));
}

void TestApply::scriptEdits()
{
    const Id plan = script("В-кабинет");
    const qsizetype props = m().props().size();
    const Edit e = appliesExactly(Type::Script, plan,
                                  u("План: В-кабинет-утром\n"
                                    "(Описание: \"Из спальни в кабинет\")\n"
                                    "(Предусловие: РБ-НАХОДИТСЯ-В_(Спальня) "
                                    "_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Кабинет, Закрыта)*)\n"
                                    "(1: Открывание-двери(Дверь-Кабинет)\n"
                                    "  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Кабинет, Открыта)*)\n"
                                    "(2: Переход(Спальня, Кабинет, Дверь-Кабинет)\n"
                                    "  РБ-НАХОДИТСЯ-В_(Кабинет)\n"
                                    "  _НАХОДИТСЯ-В_(Шкаф, Кабинет))\n"
                                    "(3: План: В-кабинет-утром)\n"));
    QCOMPARE(e.description, u("Change script В-кабинет"));
    const Script s = *m().script(plan);
    QCOMPARE(s.name, u("В-кабинет-утром"));
    QCOMPARE(s.precondition.size(), 2);
    QVERIFY(s.precondition[1].control);
    QCOMPARE(s.steps.size(), 3);
    // Its own new name names it; a fact no prop had made one.
    QVERIFY(s.steps[2].isScript);
    QCOMPARE(s.steps[2].ruleOrScriptId, plan);
    QCOMPARE(m().props().size(), props + 1);
    QVERIFY(prop("_НАХОДИТСЯ-В_", {term("Шкаф"), term("Кабинет")}));
    // A fact listed twice in one step: the model refuses it, here at the second.
    failsAt(Type::Script, plan,
            u("План: В-кабинет\n(Предусловие: РБ-НАХОДИТСЯ-В_(Спальня)\n"
              "  РБ-НАХОДИТСЯ-В_(Спальня))\n"),
            3, 3, u("is listed twice"));
    // An action called with the wrong number of terms (the loader's message).
    failsAt(Type::Script, plan, u("План: В-кабинет\n(1: Переход(Спальня, Кабинет))\n"), 2, 5,
            u("Переход takes 3 term(s) (its parameters), found 2"));
}

void TestApply::taskEdits()
{
    const Id goal = task("Утром-в-кабинет");
    const qsizetype props = m().props().size();
    appliesExactly(Type::Task, goal,
                   u("Задача: Утром-в-кабинет\n"
                     "(Контекст: Утро, Стационарная-модель)\n"
                     "(Цель: РБ-НАХОДИТСЯ-В_(Кабинет) "
                     "_НАХОДИТСЯ-В_(Кресло, Кабинет))\n"
                     "(Ожидание: нет-плана)\n"));
    const Task t = *m().task(goal);
    QCOMPARE(t.desc, QString());
    QCOMPARE(t.context.first(), group("Утро"));
    QCOMPARE(t.goal.size(), 2);
    QCOMPARE(t.expect, ExpectedOutcome::NoPlan);
    QVERIFY(!t.maxSteps);
    QCOMPARE(m().props().size(), props + 1);
    failsAt(Type::Task, goal, u("Задача: Утром-в-кабинет\n(Контекст: Вечер)\n"), 2, 12,
            u("unknown group 'Вечер'"));
}

void TestApply::creation()
{
    const Edit t = appliesExactly(Type::Term, 0, u("Термы:\n  Диван это Мебель \"Мягкий\"\n"));
    QCOMPARE(t.description, u("Create term Диван"));
    QCOMPARE(m().termId(u("Диван")), std::optional<Id>(t.id));
    QVERIFY(m().fits(t.id, term("Объект")));

    const Edit p =
        appliesExactly(Type::Predicate, 0, u("Предикаты:\n  Свойство _ЦВЕТ_(Мебель, Терм)\n"));
    QCOMPARE(p.description, u("Create predicate _ЦВЕТ_"));
    QCOMPARE(m().predicate(p.id)->slots, (QList<Id>{term("Мебель"), RootTermId}));

    const Edit g = appliesExactly(Type::Group, 0,
                                  u("Группа: Вечер \"После работы\"\n"
                                    "  _ЦВЕТ_(Диван, Открыта) : 30\n"
                                    "  РБ-НАХОДИТСЯ-В_(Спальня)\n"));
    QCOMPARE(g.description, u("Create group Вечер"));
    QCOMPARE(m().memberships(g.id).size(), 2);

    const Edit r = appliesExactly(Type::Rule, 0,
                                  u("Событие: Дверь-захлопнулась\n"
                                    "(Параметры: Дверь ?д)\n"
                                    "(Предусловие: _НАХОДИТСЯ-В-СОСТОЯНИИ_(?д, "
                                    "Открыта))\n"
                                    "(Эффект+: _НАХОДИТСЯ-В-СОСТОЯНИИ_(?д, "
                                    "Закрыта))\n"
                                    "(Вероятность: 10)\n"));
    QCOMPARE(r.description, u("Create rule Дверь-захлопнулась"));
    QCOMPARE(m().rule(r.id)->probability, std::optional<int>(10));

    const Edit s = appliesExactly(Type::Script, 0,
                                  u("План: Туда-и-обратно\n"
                                    "(1: План: В-кабинет)\n"
                                    "(2: Переход(Кабинет, Спальня, Дверь-Кабинет)\n"
                                    "  РБ-НАХОДИТСЯ-В_(Спальня))\n"
                                    "(3: План: Туда-и-обратно)\n"));
    QCOMPARE(m().script(s.id)->steps[2].ruleOrScriptId, s.id);

    const Edit k = appliesExactly(Type::Task, 0,
                                  u("Задача: Вечером-в-спальню\n"
                                    "(Контекст: Стационарная-модель, Вечер)\n"
                                    "(Цель: РБ-НАХОДИТСЯ-В_(Спальня))\n"));
    QCOMPARE(m().task(k.id)->context.size(), 2);

    // A name that is taken.
    failsAt(Type::Term, 0, u("Термы:\n  Шкаф\n"), 2, 3, u("a term named 'Шкаф' already exists"));
}

void TestApply::englishKeywords()
{
    const Id open = rule("Открывание-двери");
    appliesExactly(Type::Rule, open,
                   u("Action: Открывание-двери\n"
                     "(Parameters: Дверь ?д)\n"
                     "(Precondition: _НАХОДИТСЯ-В-СОСТОЯНИИ_(?д, Закрыта))\n"
                     "(Effect+: _НАХОДИТСЯ-В-СОСТОЯНИИ_(?д, Открыта))\n"
                     "(Threshold: 80)\n"));
    QCOMPARE(m().rule(open)->threshold, std::optional<int>(80));
    appliesExactly(Type::Term, term("Окно"), u("Terms:\n  Окно is Объект \"Окно в стене\"\n"));
    appliesExactly(Type::Group, 0, u("Group: Ночь\n  Окно is Мебель : 10\n"));
    // Printed in English, read back unchanged.
    const QString text = print(Type::Predicate, pred("_НАХОДИТСЯ-В_"), Language::English);
    QVERIFY2(text.startsWith(QStringLiteral("Predicates:\n  Position ")), qPrintable(text));
    auto e = applyDefinition(m(), Type::Predicate, pred("_НАХОДИТСЯ-В_"), text);
    QVERIFY2(e && e->changes.isEmpty(), qPrintable(e.error()));
}

void TestApply::errors()
{
    const Id open = rule("Открывание-двери");
    const QString rule = print(Type::Rule, open);
    // Two elements.
    failsAt(Type::Rule, open, rule + u("Действие: Ещё-одно\n(Параметры: Дверь ?д)\n"), 6, 11,
            QStringLiteral("expected exactly one rule here, found 2 rules"));
    failsAt(Type::Term, term("Шкаф"), u("Термы:\n  Шкаф это Мебель\n  Стол это Мебель\n"), 3, 3,
            QStringLiteral("expected exactly one term here, found 2 terms"));
    failsAt(Type::Rule, open, QStringLiteral("# пусто\n"), 1, 1,
            QStringLiteral("expected exactly one rule here, found none"));
    // The wrong kind of element, also beside the right one.
    failsAt(Type::Rule, open, u("Термы:\n  Шкаф это Мебель\n"), 2, 3,
            QStringLiteral("found a term definition, expected a rule"));
    failsAt(Type::Term, term("Шкаф"), u("Термы:\n  Шкаф\nГруппа: Утро\n"), 3, 9,
            QStringLiteral("found a group, expected a term definition"));
    // An unknown name, where it is.
    QString misspelt = rule;
    misspelt.replace(u("?д, Открыта"), u("?д, Открытта"));
    failsAt(Type::Rule, open, misspelt, 4, 45,
            u("unknown term 'Открытта' (expected a term defined in the model)"));
    failsAt(Type::Term, term("Шкаф"), u("Термы:\n  Шкаф это Мебелль\n"), 2, 12,
            u("unknown term 'Мебелль'"));
    // A parse error.
    failsAt(Type::Rule, open, u("Действие: Открывание-двери\n(Параметры: Дверь ?д\n(Условие: )\n"),
            3, 2, u("found 'Условие', expected a rule section"));
    // Refused by checkRule: at the rule's name.
    QString clash = rule;
    clash.replace(u("Открывание-двери"), u("Переход"));
    failsAt(Type::Rule, open, clash, 1, 11, u("a rule named 'Переход' already exists"));
    failsAt(Type::Rule, open,
            rule + QStringLiteral("(Описание: \"%1\")\n").arg(QString(300, QChar(0x0416))), 1, 11,
            QStringLiteral("has 300 characters (at most 255)"));
    // An element that is not there.
    auto gone = applyDefinition(m(), Type::Rule, 999, rule);
    QVERIFY(!gone);
    QCOMPARE(gone.error(), QStringLiteral("no rule with ID 999"));
    QVERIFY(!errorPosition(gone.error()));
}

void TestApply::checkWritesNothing()
{
    const Id open = rule("Открывание-двери");
    QString text = print(Type::Rule, open);
    text.replace(QStringLiteral("?д, Закрыта"), QStringLiteral("?д, Открыта"));
    const QString members = u("Группа: Утро\n  _НАХОДИТСЯ-В_(Окно, Кабинет)\n");
    const QString before = test::snapshot(*f->db);
    // Another connection holds the write lock: checks neither wait for it nor need it.
    auto other = Database::open(f->path, Database::Mode::ReadWrite);
    QVERIFY2(other, qPrintable(other.error()));
    QVERIFY(other.value()->begin());
    QVERIFY(checkDefinition(m(), Type::Rule, open, text));
    QVERIFY(checkDefinition(m(), Type::Group, group("Утро"), members));
    QVERIFY(checkDefinition(m(), Type::Term, 0, u("Термы:\n  Диван\n")));
    QVERIFY(!f->db->inTransaction());
    other.value()->rollback();
    QCOMPARE(test::snapshot(*f->db), before);
    // A read-only model is checked just the same.
    auto readOnly = Database::open(f->path, Database::Mode::ReadOnly);
    QVERIFY2(readOnly, qPrintable(readOnly.error()));
    const Model reader(*readOnly.value());
    QVERIFY(checkDefinition(reader, Type::Rule, open, text));
    const Status bad = checkDefinition(reader, Type::Rule, open,
                                       QString(text).replace(u("Открыта"), u("Отркыта")));
    QVERIFY(!bad);
    QVERIFY2(bad.error().startsWith(QStringLiteral("3:49: unknown term")), qPrintable(bad.error()));
    QCOMPARE(test::snapshot(*f->db), before);
}

void TestApply::errorPositions()
{
    auto at = errorPosition(u("3:14: unknown term 'Шкафф'"));
    QVERIFY(at);
    QCOMPARE(at->line, 3);
    QCOMPARE(at->column, 14);
    QCOMPARE(at->message, u("unknown term 'Шкафф'"));
    at = errorPosition(QStringLiteral("C:/models/kitchen.txt:12:31: found ')', expected a term"));
    QVERIFY(at);
    QCOMPARE(at->line, 12);
    QCOMPARE(at->column, 31);
    QCOMPARE(at->message, QStringLiteral("found ')', expected a term"));
    QVERIFY(!errorPosition(QStringLiteral("no rule with ID 3")));
    QVERIFY(!errorPosition(QString()));
}

QTEST_GUILESS_MAIN(TestApply)
#include "tst_apply.moc"
