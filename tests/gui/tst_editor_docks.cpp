// The editor's docks: the Problems dock following the edits (a double-click
// opens the element), the Graph dock following the element shown, and the
// docks' and the group form's models under QAbstractItemModelTester.
#include "classgraph.h"
#include "elementeditor.h"
#include "groupform.h"
#include "grouppropsmodel.h"
#include "problemsdock.h"
#include "problemsmodel.h"
#include "termform.h"
#include "termpicker.h"
#include "tst_editor.h"

#include <QAbstractItemModelTester>
#include <QListWidget>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTreeView>

#include <vector>

using namespace sema;
using namespace sema::ui;
using namespace editortest;

void TestEditor::problemsFollowEdits()
{
    QVERIFY(waitForChecks());
    // The paper's examples, as they are, have warnings (never-applicable rules, …) and no error.
    const QList<check::CheckId> baseline = problems();
    QCOMPARE(m_window->problems()->model()->count(check::Severity::Error), 0);
    QVERIFY(!baseline.contains(check::CheckId::PropSlotType));

    // Кабинет stops being a Комната: the props that put it in a Помещение slot are wrong.
    m_window->openElement({ElementKind::Term, termId("Кабинет")});
    TermForm *form = m_window->editor()->termForm();
    QListWidgetItem *room =
        form->superclassList()->findItems(L("Комната"), Qt::MatchExactly).value(0);
    QVERIFY(room);
    room->setSelected(true);
    form->removeSelectedSuperclasses();
    QTRY_VERIFY(problems().contains(check::CheckId::PropSlotType));
    ProblemsModel *pm = m_window->problems()->model();
    QVERIFY(pm->count(check::Severity::Error) > 0);
    int row = -1;
    for (int r = 0; r < pm->rowCount() && row < 0; ++r)
        if (pm->at(r).check == check::CheckId::PropSlotType)
            row = r;
    const QString message = pm->index(row, 0).data().toString();
    QVERIFY2(message.contains(L("Кабинет")), qPrintable(message));

    // Double-click opens the element: a prop opens in its group, on its row.
    QTreeView *view = m_window->problems()->view();
    const QModelIndex shownRow =
        qobject_cast<QSortFilterProxyModel *>(view->model())->mapFromSource(pm->index(row, 0));
    view->scrollTo(shownRow);
    // Qt 6.4's mouseDClick sends the double-click alone: press and release first, as a mouse does.
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->visualRect(shownRow).center());
    QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, view->visualRect(shownRow).center());
    QTRY_COMPARE(m_window->editor()->element().kind, ElementKind::Group);
    QTableView *table = m_window->editor()->groupForm()->propsTable();
    QTRY_VERIFY(table->hasFocus());
    QVERIFY(table->currentIndex().data().toString().isEmpty() ||
            table->model()
                ->index(table->currentIndex().row(), 0)
                .data()
                .toString()
                .contains(L("Кабинет")));

    // Fix it (classify Кабинет again): the errors go.
    m_window->openElement({ElementKind::Term, termId("Кабинет")});
    form->superclassPicker()->setFocus();
    form->superclassPicker()->setText(L("Комната"));
    QTest::keyClick(form->superclassPicker(), Qt::Key_Return);
    QTRY_COMPARE(problems(), baseline);
    // Undo brings the problem back; a full re-check agrees with the incremental one.
    QTest::keySequence(m_window.get(), QKeySequence::Undo);
    QTRY_VERIFY(problems().contains(check::CheckId::PropSlotType));
    const QList<check::CheckId> incremental = problems();
    action("undoAction")->trigger(); // back to the sample
    QTRY_COMPARE(problems(), baseline);
    m_window->problems()->startFullCheck(m_modelPath);
    QVERIFY(waitForChecks());
    QCOMPARE(problems(), baseline);
    QVERIFY(incremental.count(check::CheckId::PropSlotType) >= 1);
}

void TestEditor::graphFollowsElement()
{
    // A rule's parameter types, a predicate's slots; a group has no terms to draw.
    const Rule rule = *model().rule(*model().ruleId(L("Движение-РБ-из_в_через_")));
    m_window->openElement({ElementKind::Rule, rule.id});
    QList<Id> types;
    for (const RuleParam &p : rule.params)
        types << p.typeTermId;
    QCOMPARE(m_window->graph()->terms(), types);
    const Predicate at = *model().predicate(*model().predicateId(L("_НАХОДИТСЯ-В_")));
    m_window->openElement({ElementKind::Predicate, at.id});
    QCOMPARE(m_window->graph()->terms(), at.slots);
    m_window->openElement({ElementKind::Group, *model().groupId(L("Стационарная-модель"))});
    QVERIFY(m_window->graph()->terms().isEmpty());
    m_window->openElement({ElementKind::Term, termId("Шкаф")});
    QCOMPARE(m_window->graph()->terms(), QList<Id>{termId("Шкаф")});
}

void TestEditor::modelsPassTester()
{
    QVERIFY(waitForChecks());
    const QList<check::CheckId> baseline = problems();
    std::vector<std::unique_ptr<QAbstractItemModelTester>> testers;
    for (QAbstractItemModel *m : std::initializer_list<QAbstractItemModel *>{
             m_window->problems()->model(), m_window->problems()->proxy(),
             m_window->editor()->groupForm()->propsModel(),
             m_window->editor()->groupForm()->propsProxy()})
        testers.push_back(std::make_unique<QAbstractItemModelTester>(
            m, QAbstractItemModelTester::FailureReportingMode::QtTest));
    // Edits that add and remove rows in both.
    const Id group = *model().groupId(L("Стационарная-модель"));
    m_window->openElement({ElementKind::Group, group});
    m_window->openElement({ElementKind::Term, termId("Кабинет")});
    TermForm *form = m_window->editor()->termForm();
    form->superclassList()->findItems(L("Комната"), Qt::MatchExactly).value(0)->setSelected(true);
    form->removeSelectedSuperclasses();
    QTRY_VERIFY(problems().contains(check::CheckId::PropSlotType));
    m_window->openElement({ElementKind::Group, group});
    GroupForm *groupForm = m_window->editor()->groupForm();
    groupForm->propsTable()->selectRow(0);
    QVERIFY(groupForm->removeSelected());
    action("undoAction")->trigger();
    action("undoAction")->trigger();
    QTRY_COMPARE(problems(), baseline);
}
