// The rule form's parameters: one added and used in a statement, a new ?name
// typed into a slot declared as a parameter, renamed and retyped with their
// uses, and a type chosen in the completion popup or refused.
#include "namechooser.h"
#include "statementlist.h"
#include "termpicker.h"
#include "tst_ruleform.h"

#include <QComboBox>
#include <QListWidget>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolButton>

using namespace sema;
using namespace sema::ui;
using namespace ruleformtest;

void TestRuleForm::addedParamUsedInEffect()
{
    show("Движение-РБ-из_в_через_");
    const int before = undo()->count();
    m_form->tabs()->setCurrentIndex(RuleForm::ParamsTab);
    QTest::mouseClick(m_form->addParamButton(), Qt::LeftButton);
    Rule r = rule("Движение-РБ-из_в_через_");
    QCOMPARE(r.params.size(), 4);
    QCOMPARE(r.params[3], (RuleParam{RootTermId, L("?w")}));
    QCOMPARE(undo()->count(), before + 1);
    QCOMPARE(undo()->undoText(), L("Add parameter ?w to rule Движение-РБ-из_в_через_"));
    // The new row's type is focused, to be typed over.
    QTRY_COMPARE(m_form->paramTable()->rowCount(), 4);
    QTRY_VERIFY(m_form->paramTerm(3)->hasFocus());
    QCOMPARE(m_form->paramTerm(3)->text(), L("Терм"));
    // Type-terms are offered for a variable, not constants.
    const QStringList offered = completions(m_form->paramTerm(3));
    QVERIFY(offered.contains(L("Позиция")));
    QVERIFY(!offered.contains(L("Позиция-С")));
    enter(m_form->paramTerm(3), L("Позиция"));
    QCOMPARE(rule("Движение-РБ-из_в_через_").params[3], (RuleParam{termId("Позиция"), L("?w")}));
    QCOMPARE(undo()->count(), before + 2);
    QCOMPARE(undo()->undoText(), L("Make ?w of rule Движение-РБ-из_в_через_ a Позиция"));
    QTRY_COMPARE(m_form->paramTable()->item(3, RuleForm::UsesColumn)->text(), L("unused"));

    // Effect+: + asks for the predicate, then ?w in slot 1.
    m_form->tabs()->setCurrentIndex(RuleForm::EffectAddTab);
    StatementList *add = m_form->statementList(Section::EffectAdd);
    QCOMPARE(add->currentRow(), 0);
    QTest::mouseClick(add->addButton(), Qt::LeftButton);
    QTRY_VERIFY(add->newPredicateChooser()->lineEdit()->hasFocus());
    enter(add->newPredicateChooser()->lineEdit(), L("_НАХОДИТСЯ-В_"));
    // Slot 1 (Элемент-среды) takes a parameter that fits, ?z; slot 2 (Помещение) ?x.
    QTRY_COMPARE(rule("Движение-РБ-из_в_через_").section(Section::EffectAdd).size(), 2);
    Statement st = rule("Движение-РБ-из_в_через_").section(Section::EffectAdd)[1];
    QCOMPARE(st.predicateId, model().predicateId(L("_НАХОДИТСЯ-В_")).value_or(0));
    QCOMPARE(st.args[0], (Arg{true, L("?z"), termId("Дверь")}));
    QCOMPARE(st.args[1], (Arg{true, L("?x"), termId("Помещение")}));
    QCOMPARE(undo()->count(), before + 3);
    QCOMPARE(undo()->undoText(), L("Add a statement to Effect+ of rule Движение-РБ-из_в_через_"));
    QTRY_COMPARE(add->list()->count(), 2);
    QCOMPARE(add->currentRow(), 1);
    QTRY_COMPARE(add->list()->item(1)->text(), L("_НАХОДИТСЯ-В_(Дверь ?z, Помещение ?x)"));

    // ?w (Позиция) fits Элемент-среды and is offered; the rooms ?x, ?y are not.
    QComboBox *var = add->argCombo(0);
    QVERIFY(var->findText(L("?w")) >= 0);
    QCOMPARE(var->findText(L("?y")), -1);
    enter(var->lineEdit(), L("?w"));
    st = rule("Движение-РБ-из_в_через_").section(Section::EffectAdd)[1];
    QCOMPARE(st.args[0], (Arg{true, L("?w"), termId("Позиция")}));
    QCOMPARE(undo()->count(), before + 4);
    QTRY_COMPARE(add->list()->item(1)->text(), L("_НАХОДИТСЯ-В_(Позиция ?w, Помещение ?x)"));
    QTRY_COMPARE(m_form->paramTable()->item(3, RuleForm::UsesColumn)->text(), L("1"));

    // A new ?name typed into a slot is declared a parameter of the slot's type.
    enter(add->argCombo(1)->lineEdit(), L("?room"));
    r = rule("Движение-РБ-из_в_через_");
    QCOMPARE(r.params.size(), 5);
    QCOMPARE(r.params[4], (RuleParam{termId("Помещение"), L("?room")}));
    QCOMPARE(r.section(Section::EffectAdd)[1].args[1],
             (Arg{true, L("?room"), termId("Помещение")}));
    QCOMPARE(undo()->count(), before + 5);
    QCOMPARE(undo()->undoText(),
             L("Add parameter ?room to rule Движение-РБ-из_в_через_ and use it in Effect+"));
    QTRY_COMPARE(m_form->paramTable()->rowCount(), 5);
}

void TestRuleForm::paramRenamedAndRetyped()
{
    show("Движение-РБ-из_в_через_");
    const int before = undo()->count();
    // Renaming a variable renames its uses; "z" becomes "?door".
    enter(m_form->paramVariable(2), L("door"));
    Rule r = rule("Движение-РБ-из_в_через_");
    QCOMPARE(r.params[2].varName, L("?door"));
    QCOMPARE(r.section(Section::Precondition)[1].args[0].varName, L("?door"));
    QCOMPARE(undo()->undoText(), L("Rename variable ?z of rule Движение-РБ-из_в_через_ to ?door"));
    QTRY_COMPARE(m_form->paramVariable(2)->text(), L("?door"));

    // Emptying a used variable would leave its statements undeclared: refused.
    enter(m_form->paramVariable(2), QString());
    QVERIFY(message()->isVisible());
    QCOMPARE(m_form->paramVariable(2)->text(), L("?door"));
    QCOMPARE(undo()->count(), before + 1);

    // A new type: the statements write the variable with it.
    enter(m_form->paramTerm(0), L("Комната"));
    r = rule("Движение-РБ-из_в_через_");
    QCOMPARE(r.params[0].typeTermId, termId("Комната"));
    QCOMPARE(r.section(Section::Precondition)[0].args[0], (Arg{true, L("?x"), termId("Комната")}));
    QCOMPARE(undo()->count(), before + 2);
    // A constant is not a type: not offered for a variable.
    TermPicker *type = m_form->paramTerm(1);
    type->setFocus();
    type->selectAll();
    typeText(type, L("Кабинет"));
    QVERIFY(!type->term());
    QVERIFY(!completions(type).contains(L("Кабинет")));
    QVERIFY(completions(type).contains(L("Комната")));
    m_form->nameEdit()->setFocus(); // leaving the field commits it, or says why not
    QTRY_COMPARE(type->text(), L("Помещение"));
    QVERIFY(message()->isVisible());
    QCOMPARE(undo()->count(), before + 2);
}

void TestRuleForm::paramTypeChosenInPopup()
{
    // As a user types: a prefix, the completion list open, Enter on its first row; then
    // the same with a name that fits nothing. Either way one clear result, nothing else.
    show("Движение-РБ-из_в_через_");
    const int before = undo()->count();
    TermPicker *type = m_form->paramTerm(0);
    type->setFocus();
    QTRY_VERIFY(type->hasFocus());
    type->selectAll();
    typeText(type, L("Комн"));
    QCompleter *c = type->completer();
    QTRY_VERIFY(c->popup()->isVisible());
    QTest::keyClick(c->popup(), Qt::Key_Down);
    QTest::keyClick(c->popup(), Qt::Key_Return);
    QTRY_COMPARE(rule("Движение-РБ-из_в_через_").params[0].typeTermId, termId("Комната"));
    QCOMPARE(undo()->count(), before + 1);
    QTRY_COMPARE(m_form->paramTerm(0)->text(), L("Комната"));

    type = m_form->paramTerm(0);
    type->setFocus();
    type->selectAll();
    typeText(type, L("Нет-такого"));
    QTest::keyClick(type, Qt::Key_Return);
    QTRY_VERIFY(message()->isVisible());
    QCOMPARE(undo()->count(), before + 1);
    QTRY_COMPARE(m_form->paramTerm(0)->text(), L("Комната"));
    // And Tab away from a half-typed prefix with the list open.
    type = m_form->paramTerm(0);
    type->setFocus();
    type->selectAll();
    typeText(type, L("Поме"));
    QTest::keyClick(type, Qt::Key_Tab);
    QTRY_COMPARE(m_form->paramTerm(0)->text(), L("Комната"));
    QCOMPARE(undo()->count(), before + 1);
}
