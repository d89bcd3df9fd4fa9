// The editor's text pane: a rule edited in the notation and applied with
// Ctrl+Enter, errors underlined on their line, Tab indenting, and a new rule
// written in the text.
#include "elementeditor.h"
#include "navigator.h"
#include "notationhighlighter.h"
#include "notationpane.h"
#include "tst_editor.h"

#include <QTextBlock>
#include <QTextLayout>

using namespace sema;
using namespace sema::ui;
using namespace editortest;

void TestEditor::ruleEditedInTextPane()
{
    QVERIFY(waitForChecks());
    const Id rule = *model().ruleId(L("Дверь_закрылась"));
    m_window->openElement({ElementKind::Rule, rule});
    NotationPane *pane = m_window->editor()->notationPane();
    NotationEdit *edit = pane->editor();
    const QString printed = edit->toPlainText();
    QVERIFY2(printed.contains(L("Закрота")), qPrintable(printed));

    // Fix the paper's misprint in the text and apply it with Ctrl+Enter.
    QString fixed = printed;
    fixed.replace(L("Закрота"), L("Закрыта"));
    edit->setFocus();
    edit->selectAll();
    typeText(edit, fixed);
    QVERIFY(pane->isModified());
    QTest::keyClick(edit, Qt::Key_Return, Qt::ControlModifier);
    QTRY_VERIFY(!pane->isModified());
    const std::optional<Rule> r = model().rule(rule);
    QVERIFY(r);
    QCOMPARE(r->section(Section::EffectAdd).value(0).args.value(1).termId, termId("Закрыта"));
    QCOMPARE(undo()->text(undo()->count() - 1), L("Change rule Дверь_закрылась"));

    // A constant that does not fit its slot: applied (the text is valid notation), and the
    // Problems dock says what is wrong; the fix clears it.
    QString wrong = edit->toPlainText();
    wrong.replace(L("(Дверь-Х, Открыта))\n(Эффект+"), L("(Дверь-Х, Кабинет))\n(Эффект+"));
    QVERIFY(wrong != edit->toPlainText());
    edit->setPlainText(wrong);
    QVERIFY(pane->apply());
    QTRY_VERIFY(problems().contains(check::CheckId::RuleConstantSlotType));
    QTest::keySequence(m_window.get(), QKeySequence::Undo);
    QTRY_VERIFY(!problems().contains(check::CheckId::RuleConstantSlotType));
    QTRY_VERIFY(edit->toPlainText().contains(L("(Дверь-Х, Открыта)")));
}

void TestEditor::textPaneUnderlinesErrors()
{
    const Id rule = *model().ruleId(L("Дверь_закрылась"));
    m_window->openElement({ElementKind::Rule, rule});
    NotationPane *pane = m_window->editor()->notationPane();
    NotationEdit *edit = pane->editor();
    QString text = edit->toPlainText();
    text.replace(L("Открыта"), L("Открытая-настежь"));
    edit->setPlainText(text);
    pane->checkNow();
    // An unknown term: underlined on its line, the message under the text; nothing applied.
    QVERIFY(edit->highlighter()->errorLine() > 0);
    QVERIFY2(edit->errorMessage().contains(L("Открытая-настежь")),
             qPrintable(edit->errorMessage()));
    QVERIFY(pane->statusText().contains(L("unknown term")));
    const int steps = undo()->count();
    QVERIFY(!pane->apply());
    QCOMPARE(undo()->count(), steps);
    const QTextBlock bad =
        edit->document()->findBlockByNumber(edit->highlighter()->errorLine() - 1);
    QVERIFY(bad.text().contains(L("Открытая-настежь")));
    bool underlined = false;
    for (const QTextLayout::FormatRange &f : bad.layout()->formats())
        underlined = underlined || f.format.underlineStyle() == QTextCharFormat::WaveUnderline;
    QVERIFY(underlined);

    // Revert brings back the model's text and clears the error.
    pane->revert();
    QVERIFY(!pane->isModified());
    QCOMPARE(edit->highlighter()->errorLine(), 0);
}

void TestEditor::textPaneTabIndents()
{
    m_window->openElement({ElementKind::Rule, *model().ruleId(L("Дверь_закрылась"))});
    NotationEdit *edit = m_window->editor()->notationPane()->editor();
    edit->setFocus();
    QTRY_VERIFY(edit->hasFocus());
    edit->setPlainText(L("Правило:\nа\nб\nв\n"));
    // Tab: spaces to the next indent stop, never a tab character.
    QTextCursor c(edit->document()->findBlockByNumber(1));
    edit->setTextCursor(c);
    QTest::keyClick(edit, Qt::Key_Tab);
    QCOMPARE(edit->toPlainText(), L("Правило:\n  а\nб\nв\n"));
    // Lines selected: each indented, one undo step; Shift+Tab takes it back.
    c = QTextCursor(edit->document()->findBlockByNumber(1));
    c.setPosition(edit->document()->findBlockByNumber(3).position(), QTextCursor::KeepAnchor);
    edit->setTextCursor(c); // lines 2 and 3; line 4 starts where the selection ends
    QTest::keyClick(edit, Qt::Key_Tab);
    QCOMPARE(edit->toPlainText(), L("Правило:\n    а\n  б\nв\n"));
    QTest::keyClick(edit, Qt::Key_Backtab, Qt::ShiftModifier);
    QCOMPARE(edit->toPlainText(), L("Правило:\n  а\nб\nв\n"));
    edit->undo();
    QCOMPARE(edit->toPlainText(), L("Правило:\n    а\n  б\nв\n"));
    // Ctrl+Tab leaves the text.
    QTest::keyClick(edit, Qt::Key_Tab, Qt::ControlModifier);
    QTRY_VERIFY(!edit->hasFocus());
    QCOMPARE(edit->toPlainText(), L("Правило:\n    а\n  б\nв\n"));
}

void TestEditor::newRuleWrittenInText()
{
    action("newEventRuleAction")->trigger();
    NotationPane *pane = m_window->editor()->notationPane();
    NotationEdit *edit = pane->editor();
    QVERIFY(pane->isNew());
    QTRY_VERIFY(edit->hasFocus());
    QString text = edit->toPlainText();
    QVERIFY2(text.startsWith(L("Событие: Новое-событие")), qPrintable(text));
    // The user writes the event: a door that is open may close.
    text = L("Событие: Дверь-захлопнулась\n(Параметры: Дверь ?d)\n"
             "(Предусловие: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?d, Открыта))\n"
             "(Эффект+: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?d, Закрыта))\n"
             "(Эффект-: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?d, Открыта))\n(Вероятность: 10)\n");
    edit->setPlainText(text);
    pane->checkNow();
    QCOMPARE(edit->highlighter()->errorLine(), 0);
    QTest::keyClick(edit, Qt::Key_Return, Qt::ControlModifier);
    const std::optional<Id> created = model().ruleId(L("Дверь-захлопнулась"));
    QVERIFY(created);
    QCOMPARE(model().rule(*created)->probability, std::optional<int>(10));
    QCOMPARE(undo()->text(undo()->count() - 1), L("Create rule Дверь-захлопнулась"));
    // It is shown as any rule is, and listed in the navigator.
    QTRY_COMPARE(m_window->editor()->element(), (ElementRef{ElementKind::Rule, *created}));
    QVERIFY(!pane->isNew());
    QCOMPARE(m_window->navigator()->currentElement(), (ElementRef{ElementKind::Rule, *created}));
    action("undoAction")->trigger();
    QTRY_VERIFY(!model().ruleId(L("Дверь-захлопнулась")));
}
