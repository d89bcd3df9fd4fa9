// The group form: a refused fact stays as typed with the reason in view; what was
// typed for one group is gone when the next is shown; a validity typed out of
// 0..100 is refused, never taken as another number.
#include "factpicker.h"
#include "groupform.h"
#include "grouppropsmodel.h"
#include "namechooser.h"
#include "tst_forms.h"

#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QTableView>

using namespace sema;
using namespace sema::ui;
using namespace formstest;

namespace {

// Whether the widget is shown, whole, in the scroll area's viewport.
bool inView(QScrollArea *area, QWidget *widget)
{
    const QRect r(widget->mapTo(area->viewport(), QPoint(0, 0)), widget->size());
    return widget->isVisible() && area->viewport()->rect().contains(r);
}

} // namespace

void TestForms::groupFormKeepsARefusedFact()
{
    const Id group = *model().groupId(L("Стационарная-модель"));
    auto *form = host<GroupForm>(group);
    // A short editor: the form scrolls, and the picker is at its bottom.
    m_area->resize(600, form->minimumSizeHint().height() / 2);
    QTRY_VERIFY(m_area->verticalScrollBar()->maximum() > 0);
    FactPicker *picker = form->factPicker();
    const int steps = undo()->index();

    // A term that does not fit the slot: the picker says why under its fields, in view.
    enter(picker->predicateChooser()->lineEdit(), L("НАХОДИТСЯ-В_"));
    QTRY_COMPARE(picker->slotPickers().size(), 2);
    QList<TermPicker *> slots = picker->slotPickers();
    QTRY_VERIFY(slots[0]->hasFocus()); // Enter moved on to the first slot
    enter(slots[0], L("Стол-письменный"));
    QTRY_VERIFY(slots[1]->hasFocus());
    enter(slots[1], L("Стол-письменный"));
    QVERIFY(picker->problemLabel()->isVisible());
    QVERIFY2(picker->problemLabel()->text().contains(L("does not fit")),
             qPrintable(picker->problemLabel()->text()));
    QTRY_VERIFY(inView(m_area.get(), picker->problemLabel()));
    QCOMPARE(slots[1]->text(), L("Стол-письменный"));
    QCOMPARE(undo()->index(), steps);

    // A fact the group holds already: the model refuses it; the form's message says so,
    // scrolled into view, and the picker keeps the fact to be corrected.
    m_area->verticalScrollBar()->setValue(m_area->verticalScrollBar()->maximum());
    enter(slots[1], L("Кабинет"));
    QCOMPARE(undo()->index(), steps);
    QVERIFY(formMessage(form)->isVisible());
    QVERIFY2(formMessage(form)->text().contains(L("already in")),
             qPrintable(formMessage(form)->text()));
    QTRY_VERIFY(inView(m_area.get(), formMessage(form)));
    QApplication::processEvents(); // the document's change notice, if any
    QCOMPARE(picker->predicateChooser()->text(), L("НАХОДИТСЯ-В_"));
    QCOMPARE(picker->slotPickers().size(), 2);
    QCOMPARE(picker->slotPickers()[0]->text(), L("Стол-письменный"));
    QCOMPARE(picker->slotPickers()[1]->text(), L("Кабинет"));

    // Corrected, it is added, and the picker is ready for the next fact of the kind.
    enter(picker->slotPickers()[1], L("Комната-А"));
    QCOMPARE(undo()->index(), steps + 1);
    QTRY_VERIFY(!formMessage(form)->isVisible());
    QCOMPARE(picker->predicateChooser()->text(), L("НАХОДИТСЯ-В_"));
    QCOMPARE(picker->slotPickers().size(), 2);
    QVERIFY(picker->slotPickers()[0]->text().isEmpty());
    QVERIFY(picker->slotPickers()[1]->text().isEmpty());
    QVERIFY(picker->slotPickers()[0]->hasFocus());
    // Its row is selected, and in view.
    const Id added = *model().findProp(*model().predicateId(L("НАХОДИТСЯ-В_")),
                                       {termId("Стол-письменный"), termId("Комната-А")});
    QTRY_COMPARE(form->propsTable()->selectionModel()->selectedRows().size(), 1);
    const QModelIndex row = form->propsTable()->selectionModel()->selectedRows().first();
    QCOMPARE(row.data(GroupPropsModel::PropIdRole).toLongLong(), added);
    QVERIFY(form->propsTable()->viewport()->rect().intersects(form->propsTable()->visualRect(row)));

    // Another group: the picker is empty, with no slots left over.
    form->showElement(*model().groupId(L("Предположения")));
    QVERIFY(picker->predicateChooser()->text().isEmpty());
    QVERIFY(picker->slotPickers().isEmpty());
}

void TestForms::groupFormForgetsTheLastGroupsInput()
{
    const Id fixed = *model().groupId(L("Стационарная-модель"));
    const Id guesses = *model().groupId(L("Предположения"));
    auto *form = host<GroupForm>(fixed);
    const int all = form->propsProxy()->rowCount();
    QVERIFY(all > 3);

    // In the first group: a filter, a validity and half a fact, as a user types them.
    form->filterEdit()->setFocus();
    typeText(form->filterEdit(), L("кабинет"));
    QTRY_VERIFY(form->propsProxy()->rowCount() < all);
    QSpinBox *validity = form->bulkValidity();
    validity->setFocus();
    validity->selectAll();
    QTest::keyClicks(validity, QStringLiteral("40"));
    QTest::keyClick(validity, Qt::Key_Return);
    QCOMPARE(validity->value(), 40);
    FactPicker *picker = form->factPicker();
    enter(picker->predicateChooser()->lineEdit(), L("НАХОДИТСЯ-В_"));
    QTRY_COMPARE(picker->slotPickers().size(), 2);
    picker->slotPickers()[0]->setFocus();
    typeText(picker->slotPickers()[0], L("Стол"));

    // An edit of the same group keeps them: the user is still at work on it.
    enter(form->descEdit(), L("Факты"));
    QTRY_COMPARE(model().group(fixed)->desc, L("Факты"));
    QApplication::processEvents();
    QCOMPARE(form->filterEdit()->text(), L("кабинет"));
    QCOMPARE(validity->value(), 40);
    QCOMPARE(picker->slotPickers()[0]->text(), L("Стол"));

    // Another group: every row of it shown, the validity back to 100 (a fact), no fact.
    form->showElement(guesses);
    QVERIFY(form->filterEdit()->text().isEmpty());
    QCOMPARE(form->propsProxy()->rowCount(), form->propsModel()->rowCount());
    QCOMPARE(form->propsModel()->rowCount(), int(model().memberships(guesses).size()));
    QCOMPARE(validity->value(), 100);
    QVERIFY(picker->predicateChooser()->text().isEmpty());
    QVERIFY(!picker->fact());
    for (TermPicker *slot : picker->slotPickers())
        QVERIFY(slot->text().isEmpty());
}

void TestForms::validityTypedOutOfRangeIsRefused()
{
    const Id group = *model().groupId(L("Стационарная-модель"));
    auto *form = host<GroupForm>(group);
    QSpinBox *validity = form->bulkValidity();
    auto type = [](QSpinBox *box, const char *keys) {
        box->setFocus();
        box->selectAll();
        QTest::keyClicks(box, QLatin1String(keys));
    };
    type(validity, "70");
    QTest::keyClick(validity, Qt::Key_Return);
    QCOMPARE(validity->value(), 70);
    QVERIFY(!formMessage(form)->isVisible());

    // 150: every key is taken (QSpinBox would drop the 0 and show 15), then refused.
    type(validity, "150");
    QCOMPARE(validity->text(), QStringLiteral("150"));
    QTest::keyClick(validity, Qt::Key_Return);
    QCOMPARE(validity->value(), 70);
    QCOMPARE(validity->text(), QStringLiteral("70"));
    QVERIFY(formMessage(form)->isVisible());
    QVERIFY2(formMessage(form)->text().contains(QStringLiteral("150")) &&
                 formMessage(form)->text().contains(QStringLiteral("0 to 100")),
             qPrintable(formMessage(form)->text()));
    // -5 is not 5; leaving the field refuses it as Enter does.
    type(validity, "-5");
    QCOMPARE(validity->text(), QStringLiteral("-5"));
    form->filterEdit()->setFocus();
    QTRY_COMPARE(validity->text(), QStringLiteral("70"));
    QVERIFY2(formMessage(form)->text().contains(QStringLiteral("-5")),
             qPrintable(formMessage(form)->text()));
    QCOMPARE(validity->value(), 70);

    // In the table, a prop's validity: 150 changes nothing; 80 is set.
    QTableView *table = form->propsTable();
    const QModelIndex v = table->model()->index(0, GroupPropsModel::ValidityColumn);
    const Id prop = v.data(GroupPropsModel::PropIdRole).toLongLong();
    const std::optional<int> before = model().validity(group, prop);
    QVERIFY(before);
    const int steps = undo()->index();
    auto edit = [&](const char *keys) {
        table->setFocus();
        table->setCurrentIndex(v);
        table->edit(v);
        auto *editor = table->viewport()->findChild<QSpinBox *>();
        QVERIFY(editor);
        QTRY_VERIFY(editor->hasFocus());
        type(editor, keys);
        QTest::keyClick(editor, Qt::Key_Return);
        QTRY_VERIFY(!table->viewport()->findChild<QSpinBox *>() ||
                    !table->viewport()->findChild<QSpinBox *>()->isVisible());
    };
    edit("150");
    QCOMPARE(model().validity(group, prop), before);
    QCOMPARE(undo()->index(), steps);
    QVERIFY2(formMessage(form)->text().contains(QStringLiteral("150")),
             qPrintable(formMessage(form)->text()));
    edit("80");
    QCOMPARE(model().validity(group, prop), std::optional<int>(80));
    QCOMPARE(undo()->index(), steps + 1);
}
