// The predicate, script and task forms and the fact picker on the paper's
// model, offscreen, through their real widgets: what each shows (names, never
// IDs), each edit as one undoable step with the model's description, refused
// edits saying why, and screenshots of each form at the editor's width.
#include "tst_forms.h"

#include "factlist.h"
#include "factpicker.h"
#include "namechooser.h"
#include "notation/loader.h"
#include "predicateform.h"
#include "scriptform.h"
#include "scriptstepwidget.h"
#include "store/database.h"
#include "taskform.h"

#include <QCheckBox>
#include <QComboBox>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QToolButton>

using namespace sema;
using namespace sema::ui;
using namespace formstest;

void TestForms::initTestCase()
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
    // An action with a fixed constant parameter (the paper's only one is a reflex,
    // which is never a plan step).
    QFile approach(m_dir.filePath(QStringLiteral("approach.txt")));
    QVERIFY(approach.open(QIODevice::WriteOnly));
    approach.write(R"(Действие: Подъезд-к-препятствию
(Параметры: Препятствие ?х, Мин-Дист)
(Предусловие: ДИСТАНЦИЯ-ОТ-РБ-ДО_<_(Препятствие ?х, Мин-Дист))
(Эффект+: ПЕРЕД-РБ-НАХОДИТСЯ_(Препятствие ?х))
)");
    approach.close();
    Result<notation::LoadReport> r = notation::loadFile(model, approach.fileName());
    QVERIFY2(r.ok(), qPrintable(r.error()));
    Task task;
    task.name = L("В-комнату-В");
    task.desc = L("Робот доезжает до комнаты В");
    task.context = {*model.groupId(L("Стационарная-модель"))};
    const std::optional<Id> inRoom =
        model.findProp(*model.predicateId(L("РБ-НАХОДИТСЯ-В_")), {*model.termId(L("Комната-В"))});
    QVERIFY(inRoom);
    task.goal = {*inRoom};
    task.maxSteps = 6;
    task.runs = 100;
    Result<Edit> created = model.createTask(task);
    QVERIFY2(created.ok(), qPrintable(created.error()));
}

void TestForms::init()
{
    const QString path = m_dir.filePath(QStringLiteral("apartment-%1.db").arg(++m_copies));
    QVERIFY(QFile::copy(m_template, path));
    Result<std::unique_ptr<Document>> doc = Document::open(path);
    QVERIFY2(doc.ok(), qPrintable(doc.error()));
    m_doc = std::move(doc.value());
    QVERIFY(!m_doc->isReadOnly());
}

void TestForms::cleanup()
{
    m_area.reset();
    m_doc.reset();
}

void TestForms::factPickerOffersFittingTerms()
{
    QWidget window;
    auto *picker = new FactPicker(&window);
    window.resize(560, 80);
    picker->resize(560, 80);
    picker->setDocument(m_doc.get());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy chosen(picker, &FactPicker::factChosen);

    // The predicate by name: its two slots appear, typed by the template.
    enter(picker->predicateChooser()->lineEdit(), L("_НАХОДИТСЯ-В_"));
    QCOMPARE(picker->predicate(), std::optional<Id>(predicateId("_НАХОДИТСЯ-В_")));
    QList<TermPicker *> slots = picker->slotPickers();
    QCOMPARE(slots.size(), 2);
    QCOMPARE(slots[0]->placeholderText(), L("Элемент-среды"));
    QCOMPARE(slots[1]->placeholderText(), L("Помещение"));
    QTRY_VERIFY(slots[0]->hasFocus()); // Enter moved on to the first slot

    // Each slot offers what fits it, and only that.
    const QStringList first = offered(slots[0]), second = offered(slots[1]);
    for (const char *fits : {"Дверь-Х", "Позиция-С", "Объект-Z", "Стол-письменный"})
        QVERIFY2(first.contains(L(fits)), fits);
    for (const char *not_ : {"Комната-А", "Кабинет", "Открыта", "Терм"})
        QVERIFY2(!first.contains(L(not_)), not_);
    QVERIFY(second.contains(L("Комната-А")) && second.contains(L("Кабинет")));
    QVERIFY(!second.contains(L("Дверь-Х")));

    // A term that does not fit is refused, and the picker says why.
    slots[0]->setText(L("Комната-А"));
    QVERIFY(!picker->fact());
    QVERIFY2(picker->problem().contains(L("Комната-А")), qPrintable(picker->problem()));
    picker->addButton()->click();
    QCOMPARE(chosen.count(), 0);
    QVERIFY(picker->problemLabel()->isVisibleTo(picker));

    // Enter goes slot to slot; in the last one it sends the fact.
    enter(slots[0], L("Дверь-Х"));
    QTRY_VERIFY(slots[1]->hasFocus());
    enter(slots[1], L("Комната-В"));
    QCOMPARE(chosen.count(), 1);
    QCOMPARE(chosen[0][0].value<Id>(), predicateId("_НАХОДИТСЯ-В_"));
    QCOMPARE(chosen[0][1].value<QList<Id>>(), (QList<Id>{termId("Дверь-Х"), termId("Комната-В")}));
    QVERIFY(!picker->problemLabel()->isVisibleTo(picker));

    // Another predicate: its own slots, its own types; setFact and clear.
    picker->setFact(predicateId("РБ-НАХОДИТСЯ-У_"), {termId("Дверь-Х")});
    QCOMPARE(picker->slotPickers().size(), 1);
    QCOMPARE(picker->fact()->second, QList<Id>{termId("Дверь-Х")});
    QVERIFY(!offered(picker->slotPickers()[0]).contains(L("Позиция-С")));
    picker->clear();
    QVERIFY(!picker->fact());
    QVERIFY(!picker->problem().isEmpty());
    // The chooser completes by any part of the name, ignoring case (Cyrillic too).
    QCompleter *completer = picker->predicateChooser()->completer();
    completer->setCompletionPrefix(L("находится-у"));
    QStringList completions;
    for (int r = 0; completer->setCurrentRow(r); ++r)
        completions << completer->currentCompletion();
    QVERIFY2(completions.contains(L("РБ-НАХОДИТСЯ-У_")), qPrintable(completions.join(u',')));
    QVERIFY(completions.contains(L("_НАХОДИТСЯ-У_")));

    // The helper finds the prop that states a fact, or makes it.
    const Id door = termId("Дверь-Х"), object = termId("Объект-Z"), room = termId("Комната-В");
    const Id in = predicateId("_НАХОДИТСЯ-В_");
    const std::optional<Id> existing = model().findProp(in, {object, room});
    QVERIFY(existing);
    const int props = int(model().props().size());
    QCOMPARE(FactPicker::propFor(model(), in, {object, room}).value(), *existing);
    QCOMPARE(model().props().size(), props);
    QVERIFY(!model().findProp(in, {door, termId("Кабинет")}));
    const Result<Id> made = FactPicker::propFor(model(), in, {door, termId("Кабинет")});
    QVERIFY2(made.ok(), qPrintable(made.error()));
    QCOMPARE(model().findProp(in, {door, termId("Кабинет")}), std::optional<Id>(made.value()));
}

void TestForms::predicateFormEdits()
{
    const Id greater = predicateId("_ИМЕЕТ_>_");
    QVERIFY(m_doc->propsOfPredicate(greater).isEmpty());
    auto *form = host<PredicateForm>(greater);
    QCOMPARE(form->nameEdit()->text(), L("_ИМЕЕТ_>_"));
    QCOMPARE(form->typeCombo()->currentText(), model().predicateTypeName(1));
    QCOMPARE(form->typeCombo()->count(), 5);
    QCOMPARE(form->slotCount(), 3);
    QCOMPARE(form->slotPicker(1)->text(), L("Признак"));
    QVERIFY(form->usageLabel()->text().contains(QStringLiteral("no props")));

    // Rename: the model's description in the history.
    const int steps = undo()->index();
    form->startRename();
    QCOMPARE(form->nameEdit()->selectedText(), L("_ИМЕЕТ_>_"));
    typeText(form->nameEdit(), L("_ИМЕЕТ_БОЛЬШЕ_"));
    QTest::keyClick(form->nameEdit(), Qt::Key_Return);
    QCOMPARE(model().predicate(greater)->name, L("_ИМЕЕТ_БОЛЬШЕ_"));
    QCOMPARE(undo()->index(), steps + 1);
    QCOMPARE(undo()->text(steps), L("Change predicate _ИМЕЕТ_>_"));

    // A slot is a type-term: a constant is not offered.
    QVERIFY(!offered(form->newSlotPicker()).contains(L("Комната-А")));
    QVERIFY(offered(form->newSlotPicker()).contains(L("Помещение")));
    enter(form->newSlotPicker(), L("Комната-А"));
    QVERIFY(formMessage(form)->isVisible());
    QCOMPARE(undo()->index(), steps + 1);

    // Add a slot, move it up, retype it, remove it: one step each.
    enter(form->newSlotPicker(), L("Помещение"));
    QCOMPARE(model().predicate(greater)->slots.size(), 4);
    QCOMPARE(model().predicate(greater)->slots.last(), termId("Помещение"));
    QTRY_COMPARE(form->slotCount(), 4);
    QVERIFY(form->newSlotPicker()->text().isEmpty());
    QVERIFY(!formMessage(form)->isVisible());
    form->moveUpButton(3)->click();
    QCOMPARE(model().predicate(greater)->slots.value(2), termId("Помещение"));
    QTRY_COMPARE(form->slotPicker(2)->text(), L("Помещение"));
    enter(form->slotPicker(2), L("Объект"));
    QCOMPARE(model().predicate(greater)->slots.value(2), termId("Объект"));
    QTRY_VERIFY(form->removeButton(2)->isEnabled());
    form->removeButton(2)->click();
    QCOMPARE(model().predicate(greater)->slots.size(), 3);
    QTRY_COMPARE(form->slotCount(), 3);
    QCOMPARE(undo()->index(), steps + 5);

    // The type: a Classification predicate needs two slots; the model says so.
    form->typeCombo()->setFocus();
    form->typeCombo()->setCurrentIndex(form->typeCombo()->findData(3));
    Q_EMIT form->typeCombo()->activated(form->typeCombo()->currentIndex());
    QCOMPARE(model().predicate(greater)->typeId, 3);
    QTRY_COMPARE(form->typeCombo()->currentData().toInt(), 3);

    // A diagnostic's field: the slot it names, the name selected for F2.
    QVERIFY(form->focusField({check::Part::Slot, 2}));
    QTRY_VERIFY(form->slotPicker(1)->hasFocus());
    QVERIFY(form->focusField({check::Part::Type}));
    QTRY_VERIFY(form->typeCombo()->hasFocus());
    QVERIFY(!form->focusField({check::Part::Slot, 9}));

    // Undo everything: the predicate as it was.
    for (int i = 0; i < 6; ++i)
        undo()->undo();
    QTRY_COMPARE(form->nameEdit()->text(), L("_ИМЕЕТ_>_"));
    QCOMPARE(model().predicate(greater)->slots.size(), 3);
    QCOMPARE(model().predicate(greater)->typeId, 1);
    QTRY_COMPARE(form->slotCount(), 3);
}

void TestForms::predicateFormRefusesBreakingChanges()
{
    const Id in = predicateId("_НАХОДИТСЯ-В_");
    auto *form = host<PredicateForm>(in);
    const Predicate before = *model().predicate(in);
    const int props = int(m_doc->propsOfPredicate(in).size());
    QVERIFY(props > 0);
    QVERIFY2(form->usageLabel()->text().contains(QString::number(props)),
             qPrintable(form->usageLabel()->text()));
    const int steps = undo()->index();

    // Narrowing slot 1 to Дверь would leave Объект-Z and the positions out: refused, said why.
    enter(form->slotPicker(0), L("Дверь"));
    QVERIFY(formMessage(form)->isVisible());
    QVERIFY2(formMessage(form)->text().contains(QStringLiteral("would not fit")),
             qPrintable(formMessage(form)->text()));
    QCOMPARE(*model().predicate(in), before);
    QCOMPARE(undo()->index(), steps);
    QCOMPARE(form->slotPicker(0)->text(), L("Элемент-среды")); // the form shows the model

    // A third slot: its props have two terms.
    enter(form->newSlotPicker(), L("Помещение"));
    QVERIFY2(formMessage(form)->text().contains(QStringLiteral("slots")),
             qPrintable(formMessage(form)->text()));
    QCOMPARE(*model().predicate(in), before);

    // Classification: its props would become classification edges.
    form->typeCombo()->setCurrentIndex(form->typeCombo()->findData(2));
    Q_EMIT form->typeCombo()->activated(form->typeCombo()->currentIndex());
    QVERIFY2(formMessage(form)->text().contains(QStringLiteral("classification")),
             qPrintable(formMessage(form)->text()));
    QCOMPARE(form->typeCombo()->currentData().toInt(), before.typeId);
    QCOMPARE(undo()->index(), steps);

    // Another type that keeps the props: chosen with the keyboard (Позиция → Принадлежность).
    form->typeCombo()->setFocus();
    QTest::keyClick(form->typeCombo(), Qt::Key_Down);
    QCOMPARE(model().predicate(in)->typeId, int(PredicateType::PartOf));
    QCOMPARE(undo()->index(), steps + 1);

    // Widening is allowed: Элемент-среды → Терм.
    enter(form->slotPicker(0), L("Терм"));
    QCOMPARE(model().predicate(in)->slots.value(0), RootTermId);
    QTRY_VERIFY(!formMessage(form)->isVisible());
}

void TestForms::taskFormEdits()
{
    const Id task = *model().taskId(L("В-комнату-В"));
    auto *form = host<TaskForm>(task);
    const Task before = *model().task(task);
    const int steps = undo()->index();
    QCOMPARE(form->nameEdit()->text(), L("В-комнату-В"));
    QCOMPARE(form->contextList()->count(), 1);
    QCOMPARE(form->contextList()->item(0)->text(), L("1. Стационарная-модель"));
    QCOMPARE(form->goalList()->count(), 1);
    QCOMPARE(form->goalList()->factLabel(0)->text(), L("РБ-НАХОДИТСЯ-В_(Комната-В)"));
    QVERIFY(!form->goalList()->controlBox(0)->isVisible());
    QCOMPARE(form->maxStepsSpin()->value(), 6);
    QCOMPARE(form->minValiditySpin()->text(), QStringLiteral("none"));
    QCOMPARE(form->runsSpin()->value(), 100);
    QVERIFY(form->focusField({check::Part::Goal, 1}));
    QTRY_VERIFY(form->goalList()->removeButton(0)->hasFocus());
    QVERIFY(form->focusField({check::Part::Context, 1}));
    QTRY_VERIFY(form->contextList()->hasFocus());
    QVERIFY(!form->focusField({check::Part::Context, 2}));
    // The chooser offers the groups not in the context yet.
    QCOMPARE(form->groupChooser()->findText(L("Стационарная-модель")), -1);
    QVERIFY(form->groupChooser()->findText(L("Предположения")) >= 0);

    // Add a group, then move it before the first: later groups override earlier ones.
    const Id fixed = *model().groupId(L("Стационарная-модель"));
    const Id guesses = *model().groupId(L("Предположения"));
    enter(form->groupChooser()->lineEdit(), L("Предположения"));
    QCOMPARE(model().task(task)->context, (QList<Id>{fixed, guesses}));
    QTRY_COMPARE(form->contextList()->count(), 2);
    QVERIFY(form->groupChooser()->text().isEmpty());
    form->contextList()->setCurrentRow(1);
    QVERIFY(form->moveUpButton()->isEnabled());
    form->moveUpButton()->click();
    QCOMPARE(model().task(task)->context, (QList<Id>{guesses, fixed}));
    QTRY_COMPARE(form->contextList()->item(0)->text(), L("1. Предположения"));
    QCOMPARE(form->contextList()->currentRow(), 0);

    // A goal fact no prop states yet: one step with its new prop.
    const Id in = predicateId("_НАХОДИТСЯ-В_");
    QVERIFY(!model().findProp(in, {termId("Объект-Z"), termId("Комната-А")}));
    FactPicker *picker = form->goalList()->picker();
    enter(picker->predicateChooser()->lineEdit(), L("_НАХОДИТСЯ-В_"));
    QTRY_COMPARE(picker->slotPickers().size(), 2);
    enter(picker->slotPickers()[0], L("Объект-Z"));
    enter(picker->slotPickers()[1], L("Комната-А"));
    const std::optional<Id> made = model().findProp(in, {termId("Объект-Z"), termId("Комната-А")});
    QVERIFY(made);
    QCOMPARE(model().task(task)->goal, (QList<Id>{before.goal[0], *made}));
    QCOMPARE(undo()->index(), steps + 3);
    QCOMPARE(undo()->text(steps + 2), L("Change task В-комнату-В"));
    QTRY_COMPARE(form->goalList()->count(), 2);

    // Limits: a value, and back to none; the outcome.
    QSpinBox *max = form->maxStepsSpin();
    max->setFocus();
    max->selectAll();
    QTest::keyClicks(max, QStringLiteral("4"));
    QTest::keyClick(max, Qt::Key_Return);
    QCOMPARE(model().task(task)->maxSteps, std::optional<int>(4));
    QSpinBox *success = form->minSuccessSpin();
    success->setFocus();
    QTest::keyClick(success, Qt::Key_Up);
    QCOMPARE(model().task(task)->minSuccess, std::optional<int>(0));
    QTRY_COMPARE(success->text(), QStringLiteral("0 %"));
    QTest::keyClick(success, Qt::Key_Down);
    QCOMPARE(model().task(task)->minSuccess, std::nullopt);
    form->expectCombo()->setCurrentIndex(1);
    Q_EMIT form->expectCombo()->activated(1);
    QCOMPARE(model().task(task)->expect, ExpectedOutcome::NoPlan);
    QCOMPARE(undo()->index(), steps + 7);

    // Remove the first group and the new goal; undo it all.
    QTRY_COMPARE(form->contextList()->count(), 2);
    form->contextList()->setCurrentRow(0);
    form->removeGroupButton()->click();
    QCOMPARE(model().task(task)->context, QList<Id>{fixed});
    QTRY_COMPARE(form->goalList()->count(), 2);
    form->goalList()->removeButton(1)->click();
    QCOMPARE(model().task(task)->goal, before.goal);
    while (undo()->index() > steps)
        undo()->undo();
    QCOMPARE(*model().task(task), before);
    QVERIFY(!model().findProp(in, {termId("Объект-Z"), termId("Комната-А")}));
    QTRY_COMPARE(form->contextList()->count(), 1);
    QTRY_COMPARE(form->maxStepsSpin()->value(), 6);
    QCOMPARE(form->expectCombo()->currentIndex(), 0);
}

void TestForms::screenshots()
{
    const auto shoot = [&](const QString &name) {
        // The editor gives a form about 580 pixels: none may need more.
        QVERIFY2(m_area->widget()->minimumSizeHint().width() <= 580,
                 qPrintable(QString::number(m_area->widget()->minimumSizeHint().width())));
        m_area->resize(600, 700);
        QApplication::processEvents();
        QTest::qWait(50);
        const QString file = QStringLiteral(SEMA_SCREENSHOT_DIR "/") + name;
        QVERIFY2(m_area->grab().save(file), qPrintable(file));
        qInfo("screenshot: %s", qPrintable(file));
    };
    host<PredicateForm>(predicateId("_НАХОДИТСЯ-В_"));
    shoot(QStringLiteral("form_predicate.png"));
    auto *script = host<ScriptForm>(*model().scriptId(L("Движение-из-Комната-А-в-Комната-В")));
    FactPicker *picker = script->stepWidget(1)->facts()->picker();
    picker->setFact(predicateId("_НАХОДИТСЯ-В_"), {termId("Дверь-Х")});
    shoot(QStringLiteral("form_script.png"));
    m_area->widget()->resize(600, m_area->widget()->sizeHint().height());
    const QString whole = QStringLiteral(SEMA_SCREENSHOT_DIR "/form_script_whole.png");
    QVERIFY(m_area->widget()->grab().save(whole));
    auto *task = host<TaskForm>(*model().taskId(L("В-комнату-В")));
    // The widest fact: three slots.
    task->goalList()->picker()->setFact(predicateId("_ИМЕЕТ_=_"),
                                        {termId("Кабинет"), termId("Длина")});
    shoot(QStringLiteral("form_task.png"));
}

QTEST_MAIN(TestForms)
