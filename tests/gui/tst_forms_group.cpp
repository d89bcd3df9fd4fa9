// The group form: a refused fact stays as typed with the reason in view.
#include "factpicker.h"
#include "groupform.h"
#include "namechooser.h"
#include "tst_forms.h"

#include <QPushButton>
#include <QSpinBox>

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

    // Corrected, it is added, and the picker is ready for the next fact.
    enter(picker->slotPickers()[1], L("Комната-А"));
    QCOMPARE(undo()->index(), steps + 1);
    QTRY_VERIFY(!formMessage(form)->isVisible());
    QVERIFY(picker->predicateChooser()->text().isEmpty());
}
