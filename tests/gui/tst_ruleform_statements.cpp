// The rule form's statements: a constant picked among the terms that fit its
// slot, statements removed and moved, a new statement waiting for its
// predicate, a predicate changed keeping the arguments that fit, typing that
// stays with its statement, and Tab through the slots.
#include "namechooser.h"
#include "statementlist.h"
#include "termpicker.h"
#include "tst_ruleform.h"

#include <QApplication>
#include <QComboBox>
#include <QListWidget>
#include <QTabWidget>
#include <QToolButton>

#include <algorithm>

using namespace sema;
using namespace sema::ui;
using namespace ruleformtest;

void TestRuleForm::constantChangedThroughSlotPicker()
{
    show("Движение-РБ-из_в_через_");
    StatementList *pre = m_form->statementList(Section::Precondition);
    pre->setCurrentRow(4);
    TermPicker *picker = pre->argPicker(1);
    QVERIFY(picker);
    QCOMPARE(pre->argCombo(1)->currentText(), L("constant"));
    QCOMPARE(picker->text(), L("Открыта"));
    QVERIFY(picker->isEnabled());
    const int before = undo()->count();

    // Slot 2 of _НАХОДИТСЯ-В-СОСТОЯНИИ_ is Состояние-двери: its states are offered, a room is not.
    picker->setFocus();
    const QStringList offered = completions(picker);
    QVERIFY2(offered.contains(L("Закрыта")), qPrintable(offered.join(u',')));
    QVERIFY(!offered.contains(L("Кабинет")));

    enter(picker, L("Закрыта"));
    Rule r = rule("Движение-РБ-из_в_через_");
    QCOMPARE(r.section(Section::Precondition)[4].args[1], (Arg{false, {}, termId("Закрыта")}));
    QCOMPARE(undo()->count(), before + 1);
    QCOMPARE(undo()->undoText(),
             L("Change a statement in Precondition of rule Движение-РБ-из_в_через_"));
    QTRY_COMPARE(pre->list()->item(4)->text(), L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?z, Закрыта)"));

    // A term that does not fit the slot names no candidate, and Enter says why;
    // the field and the model keep the constant.
    picker = pre->argPicker(1);
    picker->setFocus();
    picker->selectAll();
    typeText(picker, L("Кабинет"));
    QVERIFY(!picker->term());
    QVERIFY2(picker->problem().contains(L("does not fit")), qPrintable(picker->problem()));
    QTest::keyClick(picker, Qt::Key_Return);
    QVERIFY(message()->isVisible());
    QVERIFY2(message()->text().contains(L("Кабинет")), qPrintable(message()->text()));
    QCOMPARE(picker->text(), L("Закрыта"));
    QCOMPARE(rule("Движение-РБ-из_в_через_"), r);
    QCOMPARE(undo()->count(), before + 1);
}

void TestRuleForm::statementRemovedAndMoved()
{
    show("Движение-РБ-из_в_через_");
    StatementList *pre = m_form->statementList(Section::Precondition);
    m_form->tabs()->setCurrentIndex(RuleForm::PreconditionTab);
    const QList<Statement> old = rule("Движение-РБ-из_в_через_").section(Section::Precondition);
    const int before = undo()->count();
    pre->setCurrentRow(1);
    QTest::mouseClick(pre->removeButton(), Qt::LeftButton);
    QList<Statement> expected = old;
    expected.removeAt(1);
    QCOMPARE(rule("Движение-РБ-из_в_через_").section(Section::Precondition), expected);
    QCOMPARE(undo()->count(), before + 1);
    QCOMPARE(undo()->undoText(),
             L("Remove a statement from Precondition of rule Движение-РБ-из_в_через_"));
    QTRY_COMPARE(pre->list()->count(), 4);
    QCOMPARE(m_form->tabs()->tabText(RuleForm::PreconditionTab), L("Precondition (4)"));

    // Down moves the selected statement and the selection follows it.
    QCOMPARE(pre->currentRow(), 1);
    QTest::mouseClick(pre->downButton(), Qt::LeftButton);
    expected.move(1, 2);
    QCOMPARE(rule("Движение-РБ-из_в_через_").section(Section::Precondition), expected);
    QTRY_COMPARE(pre->list()->currentRow(), 2);
    QCOMPARE(pre->list()->item(2)->text(), L("_НАХОДИТСЯ-В_(Дверь ?z, Помещение ?x)"));

    // Del on the list removes too; undo brings the statements back.
    pre->list()->setFocus();
    QTest::keyClick(pre->list(), Qt::Key_Delete);
    QCOMPARE(rule("Движение-РБ-из_в_через_").section(Section::Precondition).size(), 3);
    undo()->undo();
    undo()->undo();
    undo()->undo();
    QCOMPARE(rule("Движение-РБ-из_в_через_").section(Section::Precondition), old);
    QTRY_COMPARE(pre->list()->count(), 5);
}

void TestRuleForm::newStatementWaitsForItsPredicate()
{
    show("Движение-РБ-из_в_через_");
    m_form->tabs()->setCurrentIndex(RuleForm::PreconditionTab);
    StatementList *pre = m_form->statementList(Section::Precondition);
    const Rule before = rule("Движение-РБ-из_в_через_");
    const int steps = undo()->count();
    pre->setCurrentRow(1);

    // + saves nothing: it asks for the predicate, empty, with the focus.
    QTest::mouseClick(pre->addButton(), Qt::LeftButton);
    NameChooser *chooser = pre->newPredicateChooser();
    QVERIFY(chooser->isVisible());
    QVERIFY(chooser->text().isEmpty());
    QTRY_VERIFY(chooser->lineEdit()->hasFocus());
    QApplication::processEvents();
    QCOMPARE(rule("Движение-РБ-из_в_через_"), before);
    QCOMPARE(undo()->count(), steps);
    QCOMPARE(pre->list()->count(), 5);

    // Esc gives up, and nothing was added.
    typeText(chooser->lineEdit(), L("РБ-НАХ"));
    if (QCompleter *c = chooser->completer(); c->popup()->isVisible())
        c->popup()->hide();
    QTest::keyClick(chooser->lineEdit(), Qt::Key_Escape);
    QVERIFY(!chooser->isVisible());
    QCOMPARE(rule("Движение-РБ-из_в_через_"), before);
    QCOMPARE(undo()->count(), steps);

    // A name of no predicate is refused and stays, to be corrected.
    QTest::mouseClick(pre->addButton(), Qt::LeftButton);
    QVERIFY(chooser->text().isEmpty());
    enter(chooser->lineEdit(), L("НЕТ-ТАКОГО"));
    QTRY_VERIFY(message()->isVisible());
    QVERIFY2(message()->text().contains(L("НЕТ-ТАКОГО")), qPrintable(message()->text()));
    QVERIFY(chooser->isVisible());
    QCOMPARE(chooser->text(), L("НЕТ-ТАКОГО"));
    QCOMPARE(undo()->count(), steps);

    // The predicate chosen: one step, the statement after the selected one, its slots
    // filled with parameters that fit (?z is the only Дверь).
    enter(chooser->lineEdit(), L("РБ-НАХОДИТСЯ-У_"));
    QTRY_COMPARE(undo()->count(), steps + 1);
    const QList<Statement> statements =
        rule("Движение-РБ-из_в_через_").section(Section::Precondition);
    QCOMPARE(statements.size(), 6);
    QCOMPARE(statements[2], (Statement{*model().predicateId(L("РБ-НАХОДИТСЯ-У_")),
                                       {Arg{true, L("?z"), termId("Дверь")}}}));
    QVERIFY(!chooser->isVisible());
    QTRY_COMPARE(pre->list()->count(), 6);
    QCOMPARE(pre->currentRow(), 2);
    QCOMPARE(pre->predicateCombo()->currentText(), L("РБ-НАХОДИТСЯ-У_"));
}

void TestRuleForm::predicateChangeKeepsFittingArgs()
{
    show("Движение-РБ-из_в_через_");
    m_form->tabs()->setCurrentIndex(RuleForm::PreconditionTab);
    StatementList *pre = m_form->statementList(Section::Precondition);
    // _НАХОДИТСЯ-В_(Дверь ?z, Помещение ?y) → РБ-НАХОДИТСЯ-В_(Помещение): ?y fits the
    // one slot, though not in its old place; it stays (not ?x, the first Помещение).
    pre->setCurrentRow(3);
    QCOMPARE(pre->list()->item(3)->text(), L("_НАХОДИТСЯ-В_(Дверь ?z, Помещение ?y)"));
    enter(pre->predicateCombo()->lineEdit(), L("РБ-НАХОДИТСЯ-В_"));
    Statement st = rule("Движение-РБ-из_в_через_").section(Section::Precondition)[3];
    QCOMPARE(st.args, (QList<Arg>{Arg{true, L("?y"), termId("Помещение")}}));
    QTRY_COMPARE(pre->list()->item(3)->text(), L("РБ-НАХОДИТСЯ-В_(Помещение ?y)"));

    // And back: ?y keeps its slot; the Элемент-среды slot gets the parameter that fits, ?z.
    enter(pre->predicateCombo()->lineEdit(), L("_НАХОДИТСЯ-В_"));
    st = rule("Движение-РБ-из_в_через_").section(Section::Precondition)[3];
    QCOMPARE(st.args, (QList<Arg>{Arg{true, L("?z"), termId("Дверь")},
                                  Arg{true, L("?y"), termId("Помещение")}}));

    // A constant that fits the new slot stays too: Открыта, in another predicate of doors.
    pre->setCurrentRow(4);
    enter(pre->predicateCombo()->lineEdit(), L("НАХОДИТСЯ-В-СОСТОЯНИИ_"));
    st = rule("Движение-РБ-из_в_через_").section(Section::Precondition)[4];
    QCOMPARE(st.args,
             (QList<Arg>{Arg{true, L("?z"), termId("Дверь")}, Arg{false, {}, termId("Открыта")}}));
}

void TestRuleForm::typingStaysWithItsStatement()
{
    show("Движение-РБ-из_в_через_");
    m_form->tabs()->setCurrentIndex(RuleForm::PreconditionTab);
    StatementList *pre = m_form->statementList(Section::Precondition);
    const Rule before = rule("Движение-РБ-из_в_через_");
    // Rows 3 and 4 have the same predicate: half a name typed in row 3's is not row 4's.
    pre->setCurrentRow(2);
    QLineEdit *predicate = pre->predicateCombo()->lineEdit();
    predicate->setFocus();
    predicate->selectAll();
    typeText(predicate, L("_НАХ"));
    if (QCompleter *c = pre->predicateCombo()->completer(); c->popup()->isVisible())
        c->popup()->hide();
    QTest::mouseClick(pre->list()->viewport(), Qt::LeftButton, {},
                      pre->list()->visualItemRect(pre->list()->item(3)).center());
    QTRY_COMPARE(pre->currentRow(), 3);
    QTRY_COMPARE(pre->predicateCombo()->currentText(), L("_НАХОДИТСЯ-В_"));
    QCOMPARE(rule("Движение-РБ-из_в_через_"), before);

    // A constant half typed, then another statement shown: the picker shows that one's.
    pre->setCurrentRow(4);
    TermPicker *picker = pre->argPicker(1);
    picker->setFocus();
    picker->selectAll();
    typeText(picker, L("Закр"));
    if (QCompleter *c = picker->completer(); c->popup()->isVisible())
        c->popup()->hide();
    pre->setCurrentRow(2);
    QCOMPARE(pre->argPicker(1)->text(), L("Помещение"));
    pre->setCurrentRow(4);
    QCOMPARE(pre->argPicker(1)->text(), L("Открыта"));
    QCOMPARE(rule("Движение-РБ-из_в_через_"), before);
}

void TestRuleForm::tabWalksTheSlots()
{
    show("Движение-РБ-из_в_через_");
    m_form->tabs()->setCurrentIndex(RuleForm::PreconditionTab);
    StatementList *pre = m_form->statementList(Section::Precondition);
    // The statement with the most slots.
    const QList<Statement> statements =
        rule("Движение-РБ-из_в_через_").section(Section::Precondition);
    const auto widest =
        std::max_element(statements.begin(), statements.end(),
                         [](auto &a, auto &b) { return a.args.size() < b.args.size(); });
    QVERIFY(widest->args.size() >= 2);
    pre->setCurrentRow(int(widest - statements.begin()));
    // Every field of the statement one can type in, in the order it is laid out.
    QList<QWidget *> expected{pre->predicateCombo()};
    for (int slot = 1;; ++slot) {
        auto *var = pre->findChild<QWidget *>(QStringLiteral("argVar%1").arg(slot));
        auto *term = pre->findChild<QWidget *>(QStringLiteral("argTerm%1").arg(slot));
        if (!var || !var->isVisible())
            break;
        expected << var;
        if (term->isVisible() && term->isEnabled())
            expected << term;
    }
    QVERIFY(expected.size() >= 3);
    pre->predicateCombo()->setFocus();
    QTRY_VERIFY(pre->predicateCombo()->hasFocus());
    for (int i = 1; i < expected.size(); ++i) {
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
        QWidget *at = QApplication::focusWidget();
        while (at && !expected.contains(at) && at->parentWidget() &&
               expected.contains(at->parentWidget()))
            at = at->parentWidget(); // a combo's line edit
        QVERIFY2(
            at == expected[i],
            qPrintable(
                QStringLiteral("Tab %1 reached %2").arg(i).arg(at ? at->objectName() : QString())));
    }
}
