// The script form: the paper's plan as it shows, its bound terms, facts, control
// flags and steps edited through the widgets, each edit one undo step.
#include "factlist.h"
#include "factpicker.h"
#include "namechooser.h"
#include "scriptform.h"
#include "scriptstepwidget.h"
#include "taskform.h"
#include "tst_forms.h"

#include <QCheckBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QToolButton>

using namespace sema;
using namespace sema::ui;
using namespace formstest;

void TestForms::scriptFormShowsThePlan()
{
    const Id plan = *model().scriptId(L("Движение-из-Комната-А-в-Комната-В"));
    auto *form = host<ScriptForm>(plan);
    QCOMPARE(form->nameEdit()->text(), L("Движение-из-Комната-А-в-Комната-В"));

    // Step 0: four facts, the last a control fact, printed as the notation prints them.
    FactList *pre = form->preconditionList();
    QCOMPARE(pre->count(), 4);
    QCOMPARE(pre->factLabel(0)->text(), L("РБ-НАХОДИТСЯ-НА_(Позиция-С)"));
    QCOMPARE(pre->factLabel(3)->text(), L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Х, Открыта)"));
    QVERIFY(!pre->controlBox(0)->isChecked());
    QVERIFY(pre->controlBox(3)->isChecked());

    QCOMPARE(form->stepCount(), 3);
    ScriptStepWidget *one = form->stepWidget(0);
    QCOMPARE(one->actionChooser()->text(), L("Движение-РБ-в_от_до_"));
    QCOMPARE(one->termCount(), 3);
    QCOMPARE(one->termPicker(0)->text(), L("Комната-А"));
    QCOMPARE(one->termPicker(1)->text(), L("Позиция-С"));
    QCOMPARE(one->termPicker(2)->text(), L("Дверь-Х"));
    QCOMPARE(one->termPicker(0)->placeholderText(), L("Помещение"));
    QCOMPARE(one->facts()->count(), 3);
    QCOMPARE(one->facts()->factLabel(0)->text(), L("РБ-НАХОДИТСЯ-У_(Дверь-Х)"));
    QVERIFY(one->facts()->controlBox(2)->isChecked());
    QVERIFY(!one->upButton()->isEnabled());

    ScriptStepWidget *two = form->stepWidget(1);
    QCOMPARE(two->actionChooser()->text(), L("Движение-РБ-из_в_через_"));
    QCOMPARE(two->termPicker(1)->text(), L("Комната-В"));
    QCOMPARE(two->facts()->factLabel(1)->text(), L("РБ-2-НАХОДИТСЯ-В_(Комната-В)"));

    ScriptStepWidget *three = form->stepWidget(2);
    QCOMPARE(three->actionChooser()->text(), L("Движение-в-Комната-В-до-Объект-Z"));
    QCOMPARE(three->termCount(), 0);
    QCOMPARE(three->facts()->count(), 0);
    QVERIFY(!three->downButton()->isEnabled());
    // The chooser offers Action rules and plans, not Event or Logic rules.
    NameChooser *chooser = three->actionChooser();
    QVERIFY(chooser->findText(L("Движение-РБ-в_от_до_")) >= 0);
    QVERIFY(chooser->findText(L("Движение-из-Комната-А-в-Комната-В")) >= 0);
    QCOMPARE(chooser->findText(L("Дверь_закрылась")), -1);
    QCOMPARE(chooser->findText(L("Остановка-из-за-близости-препятствия")), -1); // a reflex

    // A diagnostic's field: a step, a fact of a step, a fact of the precondition.
    QVERIFY(form->focusField({check::Part::Step, 3}));
    QTRY_VERIFY(three->actionChooser()->hasFocus());
    const Id door = model().script(plan)->steps[0].facts[0].propId;
    QVERIFY(form->focusField({check::Part::Condition, 1, door}));
    QTRY_VERIFY(one->facts()->controlBox(0)->hasFocus());
    QVERIFY(form->focusField(
        {check::Part::Condition, 0, model().script(plan)->precondition[2].propId}));
    QTRY_VERIFY(pre->controlBox(2)->hasFocus());
    QVERIFY(!form->focusField({check::Part::Condition, 2, door}));
    form->startRename();
    QTRY_VERIFY(form->nameEdit()->hasFocus());
    QCOMPARE(form->nameEdit()->selectedText(), form->nameEdit()->text());

    // → opens the rule.
    QSignalSpy open(form, &ElementForm::openElement);
    one->openButton()->click();
    QCOMPARE(open.count(), 1);
    QCOMPARE(open[0][0].value<ElementRef>(),
             (ElementRef{ElementKind::Rule, *model().ruleId(L("Движение-РБ-в_от_до_"))}));
}

void TestForms::scriptFormEditsTermsAndFacts()
{
    const Id plan = *model().scriptId(L("Движение-из-Комната-А-в-Комната-В"));
    auto *form = host<ScriptForm>(plan);
    int steps = undo()->index();

    // A bound term changed to another that fits the parameter's type.
    ScriptStepWidget *one = form->stepWidget(0);
    QVERIFY(!offered(one->termPicker(0)).contains(L("Дверь-Х")));
    enter(one->termPicker(0), L("Кабинет"));
    QCOMPARE(model().script(plan)->steps[0].terms[0], termId("Кабинет"));
    QCOMPARE(undo()->index(), steps + 1);
    QCOMPARE(undo()->text(steps), L("Change script Движение-из-Комната-А-в-Комната-В"));
    // One that does not fit: refused, with the picker's reason.
    enter(one->termPicker(2), L("Позиция-С"));
    QVERIFY(formMessage(form)->isVisible());
    QVERIFY(formMessage(form)->text().contains(L("Позиция-С")));
    QCOMPARE(model().script(plan)->steps[0].terms[2], termId("Дверь-Х"));
    QCOMPARE(undo()->index(), steps + 1);
    undo()->undo();
    QCOMPARE(model().script(plan)->steps[0].terms[0], termId("Комната-А"));
    QTRY_COMPARE(one->termPicker(0)->text(), L("Комната-А"));

    // A fact no prop states yet, added to step 2: the prop and the step in one undo step.
    const Script before = *model().script(plan);
    const Id robotIn = predicateId("РБ-НАХОДИТСЯ-В_");
    QVERIFY(!model().findProp(robotIn, {termId("Кабинет")}));
    ScriptStepWidget *two = form->stepWidget(1);
    FactPicker *picker = two->facts()->picker();
    steps = undo()->index();
    enter(picker->predicateChooser()->lineEdit(), L("РБ-НАХОДИТСЯ-В_"));
    QTRY_COMPARE(picker->slotPickers().size(), 1);
    QTRY_VERIFY(picker->slotPickers()[0]->hasFocus());
    enter(picker->slotPickers()[0], L("Кабинет"));
    const std::optional<Id> made = model().findProp(robotIn, {termId("Кабинет")});
    QVERIFY(made);
    QCOMPARE(model().script(plan)->steps[1].facts.size(), 3);
    QCOMPARE(model().script(plan)->steps[1].facts.last(), (ScriptFact{*made, false}));
    QCOMPARE(undo()->index(), steps + 1);
    QCOMPARE(undo()->text(steps), L("Change script Движение-из-Комната-А-в-Комната-В"));
    QTRY_COMPARE(two->facts()->count(), 3);
    QCOMPARE(two->facts()->factLabel(2)->text(), L("РБ-НАХОДИТСЯ-В_(Кабинет)"));
    // Ready for the next fact of the kind: the predicate kept, its slot empty and focused.
    QCOMPARE(picker->predicateChooser()->text(), L("РБ-НАХОДИТСЯ-В_"));
    QVERIFY(picker->slotPickers()[0]->text().isEmpty());
    QVERIFY(picker->slotPickers()[0]->hasFocus());
    // The same fact again: the model refuses a fact listed twice, and nothing is created.
    picker->setFact(robotIn, {termId("Кабинет")});
    picker->addButton()->click();
    QVERIFY2(formMessage(form)->text().contains(QStringLiteral("twice")),
             qPrintable(formMessage(form)->text()));
    QCOMPARE(undo()->index(), steps + 1);
    undo()->undo();
    QCOMPARE(*model().script(plan), before);
    QVERIFY(!model().findProp(robotIn, {termId("Кабинет")}));
    QTRY_COMPARE(two->facts()->count(), 2);

    // A fact already stated by a prop is reused.
    const int props = int(model().props().size());
    two->facts()->picker()->setFact(predicateId("_НАХОДИТСЯ-В_"),
                                    {termId("Объект-Z"), termId("Комната-В")});
    two->facts()->picker()->addButton()->click();
    QCOMPARE(model().script(plan)->steps[1].facts.size(), 3);
    QCOMPARE(model().props().size(), props);
    undo()->undo();

    // Toggle a control flag, in the precondition and in a step; remove a fact.
    QTRY_COMPARE(two->facts()->count(), 2);
    steps = undo()->index();
    form->preconditionList()->controlBox(1)->click();
    QVERIFY(model().script(plan)->precondition[1].control);
    two->facts()->controlBox(0)->click();
    QVERIFY(model().script(plan)->steps[1].facts[0].control);
    QTRY_VERIFY(two->facts()->controlBox(0)->isChecked());
    two->facts()->controlBox(0)->click();
    QVERIFY(!model().script(plan)->steps[1].facts[0].control);
    form->stepWidget(0)->facts()->removeButton(0)->click();
    QCOMPARE(model().script(plan)->steps[0].facts.size(), 2);
    QTRY_COMPARE(form->stepWidget(0)->facts()->count(), 2);
    QCOMPARE(undo()->index(), steps + 4);
    for (int i = 0; i < 4; ++i)
        undo()->undo();
    QCOMPARE(*model().script(plan), before);
    QTRY_COMPARE(form->stepWidget(0)->facts()->count(), 3);
    QTRY_VERIFY(!form->preconditionList()->controlBox(1)->isChecked());
}

void TestForms::scriptFormEditsSteps()
{
    const Id plan = *model().scriptId(L("Движение-из-Комната-А-в-Комната-В"));
    auto *form = host<ScriptForm>(plan);
    const Script before = *model().script(plan);
    const int steps = undo()->index();

    // Step 3, a sub-plan, becomes a rule step: its terms start as the parameters' types.
    const Id through = *model().ruleId(L("Движение-РБ-из_в_через_"));
    enter(form->stepWidget(2)->actionChooser()->lineEdit(), L("Движение-РБ-из_в_через_"));
    QTRY_VERIFY(!model().script(plan)->steps[2].isScript);
    ScriptStep three = model().script(plan)->steps[2];
    QCOMPARE(three.ruleOrScriptId, through);
    QCOMPARE(three.terms, (QList<Id>{termId("Помещение"), termId("Помещение"), termId("Дверь")}));
    QTRY_COMPARE(form->stepWidget(2)->termCount(), 3);
    QCOMPARE(form->stepWidget(2)->termPicker(2)->text(), L("Дверь"));
    // Step 2 takes the other rule: the terms that still fit are kept.
    enter(form->stepWidget(1)->actionChooser()->lineEdit(), L("Движение-РБ-в_от_до_"));
    QTRY_COMPARE(model().script(plan)->steps[1].ruleOrScriptId,
                 *model().ruleId(L("Движение-РБ-в_от_до_")));
    QCOMPARE(model().script(plan)->steps[1].terms,
             (QList<Id>{termId("Комната-А"), termId("Позиция"), termId("Дверь-Х")}));
    // A name of nothing: refused, the step unchanged.
    enter(form->stepWidget(1)->actionChooser()->lineEdit(), L("Прыжок"));
    QTRY_VERIFY(formMessage(form)->isVisible());
    QVERIFY(formMessage(form)->text().contains(L("Прыжок")));

    // Add a step, move it to the top, remove it.
    enter(form->newStepChooser()->lineEdit(), L("Движение-в-Комната-В-до-Объект-Z"));
    QCOMPARE(model().script(plan)->steps.size(), 4);
    QVERIFY(model().script(plan)->steps[3].isScript);
    QTRY_COMPARE(form->stepCount(), 4);
    for (int at = 3; at > 0; --at) {
        QTRY_VERIFY(form->stepWidget(at)->upButton()->isEnabled());
        form->stepWidget(at)->upButton()->click();
    }
    QVERIFY(model().script(plan)->steps[0].isScript);
    QTRY_COMPARE(form->stepWidget(0)->actionChooser()->text(),
                 L("Движение-в-Комната-В-до-Объект-Z"));
    QCOMPARE(form->stepWidget(0)->title(), QStringLiteral("Step 1"));
    form->stepWidget(0)->removeButton()->click();
    QCOMPARE(model().script(plan)->steps.size(), 3);
    QTRY_COMPARE(form->stepCount(), 3);

    // A fixed constant parameter is shown, not chosen.
    form->newStepChooser()->setText(L("Подъезд-к-препятствию"));
    form->addStepButton()->click();
    QTRY_COMPARE(form->stepCount(), 4);
    ScriptStepWidget *approach = form->stepWidget(3);
    QCOMPARE(approach->termCount(), 2);
    QVERIFY(approach->termPicker(0));
    QCOMPARE(approach->termPicker(0)->text(), L("Препятствие"));
    QVERIFY(!approach->termPicker(1));
    QCOMPARE(approach->fixedTerm(1)->text(), L("Мин-Дист"));
    QVERIFY(!approach->fixedTerm(1)->isEnabled());
    QCOMPARE(model().script(plan)->steps[3].terms,
             (QList<Id>{termId("Препятствие"), termId("Мин-Дист")}));
    enter(approach->termPicker(0), L("Стул-кухонный"));
    QCOMPARE(model().script(plan)->steps[3].terms[0], termId("Стул-кухонный"));
    QCOMPARE(undo()->index(), steps + 9);
    while (undo()->index() > steps)
        undo()->undo();
    QCOMPARE(*model().script(plan), before);
    QTRY_COMPARE(form->stepWidget(2)->termCount(), 0);
}

void TestForms::scriptAndTaskFormsForgetTheLastOnesInput()
{
    const Id plan = *model().scriptId(L("Движение-из-Комната-А-в-Комната-В"));
    Script copy = *model().script(plan);
    copy.id = 0;
    copy.name = L("Копия-плана");
    Result<Edit> created = model().createScript(copy);
    QVERIFY2(created.ok(), qPrintable(created.error()));
    const Id other = *model().scriptId(copy.name);

    // Half a fact in the precondition and in step 1, half a step: then another script.
    auto *form = host<ScriptForm>(plan);
    const QList<FactPicker *> pickers = {form->preconditionList()->picker(),
                                         form->stepWidget(0)->facts()->picker()};
    for (FactPicker *picker : pickers) {
        enter(picker->predicateChooser()->lineEdit(), L("НАХОДИТСЯ-В_"));
        QTRY_COMPARE(picker->slotPickers().size(), 2);
        picker->slotPickers()[0]->setFocus();
        typeText(picker->slotPickers()[0], L("Дверь"));
    }
    form->newStepChooser()->lineEdit()->setFocus();
    typeText(form->newStepChooser()->lineEdit(), L("Движение"));
    form->showElement(other);
    QCOMPARE(form->nameEdit()->text(), copy.name);
    for (FactPicker *picker : pickers) {
        QVERIFY(picker->predicateChooser()->text().isEmpty());
        QVERIFY(!picker->fact());
    }
    QVERIFY(form->newStepChooser()->text().isEmpty());

    // The same for a task: half a goal and half a group.
    Task task = *model().task(*model().taskId(L("В-комнату-В")));
    task.id = 0;
    task.name = L("Другая-задача");
    created = model().createTask(task);
    QVERIFY2(created.ok(), qPrintable(created.error()));
    auto *taskForm = host<TaskForm>(*model().taskId(L("В-комнату-В")));
    FactPicker *goal = taskForm->goalList()->picker();
    enter(goal->predicateChooser()->lineEdit(), L("РБ-НАХОДИТСЯ-В_"));
    QTRY_COMPARE(goal->slotPickers().size(), 1);
    goal->slotPickers()[0]->setFocus();
    typeText(goal->slotPickers()[0], L("Комната"));
    taskForm->groupChooser()->lineEdit()->setFocus();
    typeText(taskForm->groupChooser()->lineEdit(), L("Стац"));
    taskForm->showElement(*model().taskId(task.name));
    QCOMPARE(taskForm->nameEdit()->text(), task.name);
    QVERIFY(goal->predicateChooser()->text().isEmpty());
    QVERIFY(!goal->fact());
    QVERIFY(taskForm->groupChooser()->text().isEmpty());
}
