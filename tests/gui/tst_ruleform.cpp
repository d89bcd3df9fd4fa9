// The rule form on the paper's rules, offscreen, through its real widgets:
// what it shows, each kind of edit as one undoable step of the model, pickers
// that offer only what fits a slot, refused edits, undo, and a screenshot.
// This file: what the form shows, the threshold, the probability of an event,
// the type, a refused rename, focusing a part, and the screenshots.
#include "tst_ruleform.h"

#include "notation/loader.h"
#include "statementlist.h"
#include "store/database.h"
#include "termpicker.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QListWidget>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QWheelEvent>

using namespace sema;
using namespace sema::ui;
using namespace ruleformtest;

void TestRuleForm::initTestCase()
{
    QVERIFY(m_dir.isValid());
    // The main window's settings (tst_ruleform_window.cpp): of this run only.
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("SemaTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_ruleform"));
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_dir.path());
    QSettings().clear();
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
    // The field keeps what was typed, for the user to correct.
    QCOMPARE(m_form->nameEdit()->text(), L("Движение-РБ-в_от_до_"));

    // The next edit that succeeds clears the message, and the form shows the model.
    enter(m_form->descEdit(), L("Через открытую дверь"));
    QCOMPARE(rule("Движение-РБ-из_в_через_").desc, L("Через открытую дверь"));
    QTRY_VERIFY(!message()->isVisible());
    QTRY_COMPARE(m_form->nameEdit()->text(), L("Движение-РБ-из_в_через_"));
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
