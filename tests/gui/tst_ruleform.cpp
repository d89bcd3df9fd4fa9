// The rule form on the paper's rules, offscreen, through its real widgets:
// what it shows, each kind of edit as one undoable step of the model, pickers
// that offer only what fits a slot, refused edits, undo, and a screenshot.
#include "document.h"
#include "model/model.h"
#include "namechooser.h"
#include "notation/loader.h"
#include "ruleform.h"
#include "statementlist.h"
#include "store/database.h"
#include "termpicker.h"
#include "typing.h"

#include <QAbstractItemView>
#include <QApplication>
#include <QComboBox>
#include <QCompleter>
#include <QDir>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>
#include <QWheelEvent>

#include <algorithm>
#include <memory>

using namespace sema;
using namespace sema::ui;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

using sematest::typeText;

// Replaces a line edit's text by typing, then presses Enter (with the completion
// popup closed, as after the user picked the name from it).
void enter(QLineEdit *edit, const QString &text)
{
    edit->setFocus();
    edit->selectAll();
    QTest::keyClick(edit, Qt::Key_Backspace);
    typeText(edit, text);
    if (QCompleter *c = edit->completer(); c && c->popup() && c->popup()->isVisible())
        c->popup()->hide();
    QTest::keyClick(edit, Qt::Key_Return);
}

QStringList completions(QLineEdit *edit)
{
    QStringList out;
    QAbstractItemModel *m = edit->completer()->model();
    for (int r = 0; r < m->rowCount(); ++r)
        out << m->index(r, 0).data().toString();
    return out;
}

} // namespace

class TestRuleForm final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();
    void cleanup();

    void showsParamsAndStatements();
    void thresholdEditedAndUndone();
    void constantChangedThroughSlotPicker();
    void addedParamUsedInEffect();
    void statementRemovedAndMoved();
    void newStatementWaitsForItsPredicate();
    void predicateChangeKeepsFittingArgs();
    void typingStaysWithItsStatement();
    void tabWalksTheSlots();
    void paramRenamedAndRetyped();
    void paramTypeChosenInPopup();
    void eventProbability();
    void typeSwitchedAndUndone();
    void refusedRenameChangesNothing();
    void focusFieldFindsTheParts();
    void screenshot();

private:
    Model &model() const { return m_doc->model(); }
    Id ruleId(const char *name) const { return model().ruleId(L(name)).value_or(0); }
    Id termId(const char *name) const { return model().termId(L(name)).value_or(0); }
    Rule rule(const char *name) const { return model().rule(ruleId(name)).value_or(Rule{}); }
    QUndoStack *undo() const { return m_doc->undoStack(); }
    QLabel *message() const { return m_form->findChild<QLabel *>(QStringLiteral("formMessage")); }
    void show(const char *rule);

    QTemporaryDir m_dir;
    QString m_template;
    int m_copies = 0;
    std::unique_ptr<Document> m_doc;
    std::unique_ptr<RuleForm> m_form;
};

void TestRuleForm::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_template = m_dir.filePath(QStringLiteral("template.db"));
    Result<std::unique_ptr<Database>> db = Database::create(m_template, QStringLiteral("test"));
    QVERIFY2(db.ok(), qPrintable(db.error()));
    Model model(*db.value(), QStringLiteral("test"));
    const QString data = QStringLiteral(SEMA_PAPER_DATA_DIR);
    for (const char *file : {"vocabulary.txt", "classification.txt", "facts.txt",
                             "inheritance_type.txt", "action_door_to_position.txt",
                             "event_door_closed.txt", "reflex_stop.txt", "plan_room_a_to_b.txt"}) {
        Result<notation::LoadReport> r =
            notation::loadFile(model, data + QLatin1Char('/') + QLatin1String(file));
        QVERIFY2(r.ok(), qPrintable(r.error()));
    }
}

void TestRuleForm::init()
{
    const QString path = m_dir.filePath(QStringLiteral("rules-%1.db").arg(++m_copies));
    QVERIFY(QFile::copy(m_template, path));
    Result<std::unique_ptr<Document>> doc = Document::open(path);
    QVERIFY2(doc.ok(), qPrintable(doc.error()));
    m_doc = std::move(doc.value());
    QVERIFY(!m_doc->isReadOnly());
    m_form = std::make_unique<RuleForm>();
    m_form->setDocument(m_doc.get());
    // As MainWindow does: the views read the model again after each change, once.
    connect(m_doc.get(), &Document::changed, m_form.get(), [this] {
        QMetaObject::invokeMethod(m_form.get(), &RuleForm::refresh, Qt::QueuedConnection);
    });
    m_form->resize(600, 700);
    m_form->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_form.get()));
    QApplication::setActiveWindow(m_form.get());
}

void TestRuleForm::cleanup()
{
    m_form.reset();
    m_doc.reset();
}

void TestRuleForm::show(const char *name)
{
    const Id id = ruleId(name);
    QVERIFY2(id, name);
    m_form->showElement(id);
}

void TestRuleForm::showsParamsAndStatements()
{
    show("Движение-РБ-из_в_через_");
    QCOMPARE(m_form->nameEdit()->text(), L("Движение-РБ-из_в_через_"));
    QCOMPARE(m_form->typeCombo()->currentData().toInt(), int(RuleType::Action));
    QCOMPARE(m_form->descEdit()->text(),
             L("Робот проезжает через открытую дверь ?z из ?x в ?y и остаётся у двери"));
    QCOMPARE(m_form->thresholdSpin()->value(), -1);
    QCOMPARE(m_form->thresholdSpin()->text(), L("default (50)"));
    QVERIFY(!m_form->probabilitySpin()->isEnabled());
    QVERIFY(!m_form->probabilityHint()->text().isEmpty());

    QCOMPARE(m_form->paramTable()->rowCount(), 3);
    const QStringList vars{L("?x"), L("?y"), L("?z")};
    const QStringList types{L("Помещение"), L("Помещение"), L("Дверь")};
    for (int r = 0; r < 3; ++r) {
        QCOMPARE(m_form->paramVariable(r)->text(), vars[r]);
        QCOMPARE(m_form->paramTerm(r)->text(), types[r]);
    }
    QCOMPARE(m_form->paramTable()->item(2, RuleForm::UsesColumn)->text(), L("4"));
    QCOMPARE(m_form->tabs()->tabText(RuleForm::ParamsTab), L("Parameters (3)"));
    QCOMPARE(m_form->tabs()->tabText(RuleForm::PreconditionTab), L("Precondition (5)"));

    StatementList *pre = m_form->statementList(Section::Precondition);
    QCOMPARE(pre->list()->count(), 5);
    QCOMPARE(pre->list()->item(0)->text(), L("РБ-НАХОДИТСЯ-В_(Помещение ?x)"));
    QCOMPARE(pre->list()->item(4)->text(), L("_НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?z, Открыта)"));
    QCOMPARE(m_form->statementList(Section::EffectAdd)->list()->item(0)->text(),
             L("РБ-НАХОДИТСЯ-В_(Помещение ?y)"));

    // The selected statement, taken apart: the predicate and each slot by name.
    pre->setCurrentRow(2);
    QCOMPARE(pre->predicateCombo()->currentText(), L("_НАХОДИТСЯ-В_"));
    QCOMPARE(pre->slotCount(), 2);
    QCOMPARE(pre->argCombo(0)->currentText(), L("?z"));
    QCOMPARE(pre->argPicker(0)->text(), L("Дверь"));
    QVERIFY(!pre->argPicker(0)->isEnabled()); // a parameter's type is set in Parameters
    QCOMPARE(pre->argCombo(1)->currentText(), L("?x"));
    // Slot 1 is Элемент-среды: only ?z (Дверь) fits of the parameters; slot 2 (Помещение): ?x, ?y.
    QCOMPARE(pre->argCombo(0)->findText(L("?x")), -1);
    QVERIFY(pre->argCombo(1)->findText(L("?y")) >= 0);
    QCOMPARE(pre->argCombo(1)->findText(L("?z")), -1);
}

void TestRuleForm::thresholdEditedAndUndone()
{
    show("Движение-РБ-из_в_через_");
    const int before = undo()->count();
    QSpinBox *spin = m_form->thresholdSpin();
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, QStringLiteral("60"));
    QTest::keyClick(spin, Qt::Key_Return);
    QCOMPARE(rule("Движение-РБ-из_в_через_").threshold, std::optional<int>(60));
    QCOMPARE(undo()->count(), before + 1);
    QCOMPARE(undo()->undoText(), L("Set the threshold of rule Движение-РБ-из_в_через_ to 60"));
    QVERIFY(!message()->isVisible());

    // 150 is refused, not taken as 15: the threshold stays 60, and the form says why.
    spin->selectAll();
    QTest::keyClicks(spin, QStringLiteral("150"));
    QTest::keyClick(spin, Qt::Key_Return);
    QCOMPARE(rule("Движение-РБ-из_в_через_").threshold, std::optional<int>(60));
    QCOMPARE(undo()->count(), before + 1);
    QCOMPARE(spin->value(), 60);
    QVERIFY(message()->isVisible());
    QVERIFY2(message()->text().contains(QStringLiteral("150")), qPrintable(message()->text()));

    undo()->undo();
    QCOMPARE(rule("Движение-РБ-из_в_через_").threshold, std::nullopt);
    QTRY_COMPARE(spin->value(), -1);
    QCOMPARE(spin->text(), L("default (50)"));
}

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

void TestRuleForm::eventProbability()
{
    show("Дверь_закрылась");
    QCOMPARE(m_form->typeCombo()->currentData().toInt(), int(RuleType::Event));
    QSpinBox *spin = m_form->probabilitySpin();
    QVERIFY(spin->isEnabled());
    QCOMPARE(spin->text(), L("none"));
    // The fixed constant parameter Дверь-Х: no variable, and the term a constant.
    QCOMPARE(m_form->paramTable()->rowCount(), 1);
    QCOMPARE(m_form->paramVariable(0)->text(), QString());
    QCOMPARE(m_form->paramVariable(0)->placeholderText(), L("fixed constant"));
    QCOMPARE(m_form->paramTerm(0)->text(), L("Дверь-Х"));
    QCOMPARE(m_form->statementList(Section::EffectAdd)->list()->item(0)->text(),
             L("НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-Х, Закрота)"));

    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, QStringLiteral("30"));
    QTest::keyClick(spin, Qt::Key_Return);
    QCOMPARE(rule("Дверь_закрылась").probability, std::optional<int>(30));
    QCOMPARE(undo()->undoText(), L("Set the probability of rule Дверь_закрылась to 30"));
    QTRY_VERIFY(m_form->probabilityHint()->text().isEmpty());
}

void TestRuleForm::typeSwitchedAndUndone()
{
    show("Движение-РБ-в_от_до_");
    QComboBox *type = m_form->typeCombo();
    QCOMPARE(type->currentData().toInt(), int(RuleType::Action));
    QVERIFY(!m_form->probabilitySpin()->isEnabled());
    // A wheel turned over the combo while scrolling the form changes nothing.
    m_form->nameEdit()->setFocus();
    QWheelEvent wheel(QPointF(5, 5), type->mapToGlobal(QPointF(5, 5)), {}, QPoint(0, -120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(type, &wheel);
    QCOMPARE(rule("Движение-РБ-в_от_до_").typeId, int(RuleType::Action));
    QCOMPARE(type->currentData().toInt(), int(RuleType::Action));
    type->setFocus();
    QTest::keyClick(type, Qt::Key_Down); // Action → Event
    QCOMPARE(rule("Движение-РБ-в_от_до_").typeId, int(RuleType::Event));
    QCOMPARE(undo()->undoText(), L("Make rule Движение-РБ-в_от_до_ of type Event"));
    QTRY_VERIFY(m_form->probabilitySpin()->isEnabled());

    undo()->undo();
    QCOMPARE(rule("Движение-РБ-в_от_до_").typeId, int(RuleType::Action));
    QTRY_COMPARE(type->currentData().toInt(), int(RuleType::Action));
    QTRY_VERIFY(!m_form->probabilitySpin()->isEnabled());
}

void TestRuleForm::refusedRenameChangesNothing()
{
    show("Движение-РБ-из_в_через_");
    const Rule before = rule("Движение-РБ-из_в_через_");
    const int count = undo()->count();
    enter(m_form->nameEdit(), L("Движение-РБ-в_от_до_"));
    QVERIFY(message()->isVisible());
    QVERIFY2(message()->text().contains(L("already exists")), qPrintable(message()->text()));
    QCOMPARE(rule("Движение-РБ-из_в_через_"), before);
    QCOMPARE(undo()->count(), count);
    QCOMPARE(m_form->nameEdit()->text(), L("Движение-РБ-из_в_через_"));

    // The next edit that succeeds clears the message.
    enter(m_form->descEdit(), L("Через открытую дверь"));
    QCOMPARE(rule("Движение-РБ-из_в_через_").desc, L("Через открытую дверь"));
    QVERIFY(!message()->isVisible());
}

void TestRuleForm::focusFieldFindsTheParts()
{
    show("Движение-РБ-из_в_через_");
    QVERIFY(m_form->focusField({check::Part::Param, 2, 0}));
    QCOMPARE(m_form->tabs()->currentIndex(), int(RuleForm::ParamsTab));
    QTRY_VERIFY(m_form->paramVariable(1)->hasFocus());
    QCOMPARE(m_form->paramTable()->currentRow(), 1);

    QVERIFY(m_form->focusField({check::Part::Statement, 1, 3}));
    QCOMPARE(m_form->tabs()->currentIndex(), int(RuleForm::PreconditionTab));
    StatementList *pre = m_form->statementList(Section::Precondition);
    QCOMPARE(pre->currentRow(), 2);
    QCOMPARE(pre->list()->currentRow(), 2);
    QTRY_VERIFY(pre->list()->hasFocus());

    QVERIFY(m_form->focusField({check::Part::Statement, 3, 1}));
    QCOMPARE(m_form->tabs()->currentIndex(), int(RuleForm::EffectDelTab));
    QVERIFY(!m_form->focusField({check::Part::Statement, 3, 9}));
    QVERIFY(!m_form->focusField({check::Part::Param, 7, 0}));

    QVERIFY(m_form->focusField({check::Part::Threshold, 0, 0}));
    QTRY_VERIFY(m_form->thresholdSpin()->hasFocus());
    m_form->startRename();
    QTRY_VERIFY(m_form->nameEdit()->hasFocus());
    QCOMPARE(m_form->nameEdit()->selectedText(), m_form->nameEdit()->text());
}

void TestRuleForm::screenshot()
{
    const QString dir = QStringLiteral(SEMA_SCREENSHOT_DIR);
    QVERIFY(QDir().mkpath(dir));
    show("Движение-РБ-из_в_через_");
    m_form->resize(600, 700);
    m_form->tabs()->setCurrentIndex(RuleForm::PreconditionTab);
    m_form->statementList(Section::Precondition)->setCurrentRow(4);
    QTest::qWait(50);
    QVERIFY(m_form->grab().save(dir + QStringLiteral("/ruleform.png")));

    // The dock's size: ~580 wide and short (the editor scrolls it).
    show("Остановка-из-за-близости-препятствия");
    m_form->tabs()->setCurrentIndex(RuleForm::ParamsTab);
    m_form->resize(580, m_form->minimumSizeHint().height());
    QTest::qWait(50);
    QVERIFY(m_form->grab().save(dir + QStringLiteral("/ruleform-params.png")));
    m_form->tabs()->setCurrentIndex(RuleForm::EffectAddTab);
    QTest::qWait(20);
    QVERIFY(m_form->grab().save(dir + QStringLiteral("/ruleform-empty.png")));
    show("Движение-в_от-двери_до-позиции_объекта_");
    m_form->tabs()->setCurrentIndex(RuleForm::PreconditionTab);
    m_form->statementList(Section::Precondition)->setCurrentRow(0);
    m_form->resize(580, m_form->minimumSizeHint().height());
    QTest::qWait(50);
    QVERIFY(m_form->grab().save(dir + QStringLiteral("/ruleform-dock.png")));
}

QTEST_MAIN(TestRuleForm)
#include "tst_ruleform.moc"
