// What an edit makes the editor read again, on the sample apartment through the
// main window: each edit drops only the caches of the parts it touched
// (Document::partsOf), the navigator reads again only the lists that show them,
// and the summary counts only once it is shown. Every view must still show the
// model as it is after the edit, its undo and its redo.
#include "document.h"
#include "elementeditor.h"
#include "factpicker.h"
#include "groupform.h"
#include "grouppropsmodel.h"
#include "mainwindow.h"
#include "model/model.h"
#include "navigator.h"
#include "navigatorpage.h"
#include "notation/loader.h"
#include "notationpane.h"
#include "store/database.h"
#include "summaryview.h"
#include "termform.h"
#include "termtreemodel.h"
#include "typing.h"

#include <QAction>
#include <QApplication>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSortFilterProxyModel>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeView>
#include <QUndoStack>

#include <memory>

using namespace sema;
using namespace sema::ui;
using Part = Document::Part;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

// The navigator row texts of a flat page (groups), as shown.
QStringList rowTexts(NavigatorPage *page)
{
    QStringList out;
    QAbstractItemModel *m = page->view()->model();
    for (int r = 0; r < m->rowCount(); ++r)
        out << m->index(r, 0).data().toString();
    return out;
}

} // namespace

class TestRefresh final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();
    void cleanup();

    void partsOfEachKindOfEdit();
    void validityLeavesTheTermTreeAlone();
    void classifyingFactReadsTheTreeAgain();
    void summaryCountsOnceShown();
    void newTermsFollowTheNavigator();
    void undoneCreationLeavesTheEditor();
    void hugeGroupIsEditedInItsTable();

private:
    Document &doc() const { return *m_window->document(); }
    Model &model() const { return doc().model(); }
    Id termId(const char *name) const { return model().termId(L(name)).value_or(0); }
    Id groupId(const char *name) const { return model().groupId(L(name)).value_or(0); }

    QTemporaryDir m_dir;
    int m_copies = 0;
    std::unique_ptr<MainWindow> m_window;
};

void TestRefresh::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(m_dir.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_dir.path());
    QSettings().clear();
}

void TestRefresh::init()
{
    const QString path = m_dir.filePath(QStringLiteral("apartment-%1.db").arg(++m_copies));
    QVERIFY(QFile::copy(QStringLiteral(SEMA_SAMPLE_DB), path));
    QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
    m_window = std::make_unique<MainWindow>();
    m_window->resize(1280, 800);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    const Status s = m_window->loadFile(path);
    QVERIFY2(s.ok(), qPrintable(s.error()));
    QVERIFY(!doc().isReadOnly());
}

void TestRefresh::cleanup()
{
    m_window.reset();
}

void TestRefresh::partsOfEachKindOfEdit()
{
    const Id door = termId("Дверь-кабинета");
    const Id morning = groupId("Утро");
    const Id open = *model().findProp(*model().predicateId(L("_НАХОДИТСЯ-В-СОСТОЯНИИ_")),
                                      {door, termId("Открыта")});

    Result<Edit> rename = model().renameTerm(door, L("Дверь-кабинета-2"));
    QVERIFY2(rename.ok(), qPrintable(rename.error()));
    QCOMPARE(doc().partsOf(rename->changes), Part::TermNames | Part::Classification);

    Result<Edit> validity = model().setValidity(morning, open, 55);
    QVERIFY2(validity.ok(), qPrintable(validity.error()));
    QCOMPARE(doc().partsOf(validity->changes), Document::Parts(Part::Memberships));

    // A superclass is a prop of the classification predicate: the tree changes.
    Result<Edit> superclass = model().addSuperclass(door, termId("Мебель"));
    QVERIFY2(superclass.ok(), qPrintable(superclass.error()));
    QVERIFY(doc().partsOf(superclass->changes) & Part::Classification);

    // An ordinary fact is not.
    Result<Edit> fact =
        model().setValidity(morning,
                            *model().findProp(*model().predicateId(L("_НАХОДИТСЯ-В-СОСТОЯНИИ_")),
                                              {termId("Дверь-кухни"), termId("Открыта")}),
                            75);
    QVERIFY2(fact.ok(), qPrintable(fact.error()));
    QVERIFY(!(doc().partsOf(fact->changes) & Part::Classification));

    // A row of a table the document does not know: everything is read again.
    ChangeSet unknown;
    unknown.rows << RowChange{};
    QCOMPARE(doc().partsOf(unknown), Document::Parts(Part::Everything));
}

void TestRefresh::validityLeavesTheTermTreeAlone()
{
    Navigator *nav = m_window->navigator();
    QVERIFY(nav->model(Navigator::Terms));
    QVERIFY(nav->model(Navigator::Groups));
    TermTreeModel *tree = nav->termModel();
    const Id morning = groupId("Утро");
    const int members = int(model().memberships(morning).size());
    const QString title = L("Утро (%1)").arg(members);
    QVERIFY2(rowTexts(nav->page(Navigator::Groups)).contains(title),
             qPrintable(rowTexts(nav->page(Navigator::Groups)).join(L(", "))));

    // A validity set in the table: the form shows it, the term tree is the same one.
    m_window->openElement({ElementKind::Group, morning});
    GroupForm *form = m_window->editor()->groupForm();
    QAbstractItemModel *shown = form->propsTable()->model();
    const Id prop = shown->index(0, 0).data(GroupPropsModel::PropIdRole).toLongLong();
    QVERIFY(shown->setData(shown->index(0, GroupPropsModel::ValidityColumn), 55));
    QTRY_COMPARE(shown->index(0, GroupPropsModel::ValidityColumn).data().toInt(), 55);
    QCOMPARE(doc().membershipsOfProp(prop).value(0).validity, 55);
    QCOMPARE(nav->termModel(), tree);

    // A new fact in the group: the group's count follows, the tree is still the same.
    const Id inRoom = *model().predicateId(L("_НАХОДИТСЯ-В_"));
    const QList<Id> where{termId("Стол-письменный"), termId("Спальня")};
    QVERIFY(!model().findProp(inRoom, where));
    form->factPicker()->setFact(inRoom, where);
    QVERIFY2(form->factPicker()->fact(), qPrintable(form->factPicker()->problem()));
    QTest::mouseClick(form->factPicker()->addButton(), Qt::LeftButton);
    const QString more = L("Утро (%1)").arg(members + 1);
    QTRY_VERIFY(rowTexts(nav->page(Navigator::Groups)).contains(more));
    QCOMPARE(nav->termModel(), tree);
    const Id added = *model().findProp(inRoom, where);
    QCOMPARE(doc().propsOfTerm(termId("Спальня")).contains(added), true);
    doc().undoStack()->undo();
    QTRY_VERIFY(rowTexts(nav->page(Navigator::Groups)).contains(title));
    QVERIFY(!doc().propsOfTerm(termId("Спальня")).contains(added));

    // A rename is in the tree: that list is read again, with the new name.
    const Id door = termId("Дверь-кабинета");
    QVERIFY(doc().perform(model().renameTerm(door, L("Дверь-в-кабинет"))));
    QTRY_VERIFY(nav->termModel() != tree);
    const QList<Id> above = doc().ancestors(door);
    nav->termModel()->fetchWhere(QSet<Id>(above.begin(), above.end()) + QSet<Id>{door});
    const QModelIndexList rows = nav->termModel()->indexesOf(door);
    QVERIFY(!rows.isEmpty());
    QVERIFY(rows.first().data().toString().startsWith(L("Дверь-в-кабинет")));
    QCOMPARE(doc().termName(door), L("Дверь-в-кабинет"));
}

void TestRefresh::classifyingFactReadsTheTreeAgain()
{
    // ЭТО(Дверь-кабинета, Мебель) added as a fact of a group is a superclass.
    const Id door = termId("Дверь-кабинета");
    const Id furniture = termId("Мебель");
    QVERIFY(!doc().superclasses(door).contains(furniture));
    const QList<Id> under = doc().subclasses(furniture);
    Navigator *nav = m_window->navigator();
    QVERIFY(nav->model(Navigator::Terms));
    TermTreeModel *before = nav->termModel();
    m_window->openElement({ElementKind::Group, groupId("Стационарная-модель")});
    GroupForm *form = m_window->editor()->groupForm();
    const Id isA = model().classificationPredicates().value(0);
    form->factPicker()->setFact(isA, {door, furniture});
    QVERIFY2(form->factPicker()->fact(), qPrintable(form->factPicker()->problem()));
    QTest::mouseClick(form->factPicker()->addButton(), Qt::LeftButton);
    QTRY_VERIFY(doc().superclasses(door).contains(furniture));
    QVERIFY(doc().subclasses(furniture).contains(door));
    QTRY_VERIFY(nav->termModel() != before);
    const QList<Id> above = doc().ancestors(door);
    nav->termModel()->fetchWhere(QSet<Id>(above.begin(), above.end()) + QSet<Id>{door});
    QCOMPARE(nav->termModel()->indexesOf(door).size(), int(doc().superclasses(door).size()));

    doc().undoStack()->undo();
    QTRY_VERIFY(!doc().superclasses(door).contains(furniture));
    QCOMPARE(doc().subclasses(furniture), under);
}

void TestRefresh::summaryCountsOnceShown()
{
    SummaryView *summary = m_window->summaryView();
    QVERIFY(summary->isVisible());
    const QString groups = L("Groups: %1").arg(model().groups().size());
    auto hasRow = [&](const QString &start) {
        for (const QString &row : summary->rows())
            if (row.startsWith(start))
                return true;
        return false;
    };
    QVERIFY2(hasRow(groups), qPrintable(summary->rows().join(L("\n"))));

    // An edit while an element is shown, then nothing selected: the summary is right.
    m_window->openElement({ElementKind::Group, groupId("Утро")});
    QTRY_VERIFY(!summary->isVisible());
    QVERIFY(doc().perform(model().createGroup(L("Ночь"))));
    QApplication::processEvents();
    m_window->navigator()->page(Navigator::Groups)->clearSelection();
    QTRY_VERIFY(summary->isVisible());
    QVERIFY2(hasRow(L("Groups: %1").arg(model().groups().size())),
             qPrintable(summary->rows().join(L("\n"))));
    QVERIFY(!hasRow(groups));
}

void TestRefresh::newTermsFollowTheNavigator()
{
    // Select Позиция, New Term, type its name: the navigator shows the new term.
    Navigator *nav = m_window->navigator();
    const Id position = termId("Позиция");
    QVERIFY(nav->selectElement({ElementKind::Term, position}));
    QTRY_COMPARE(m_window->currentElement(), (ElementRef{ElementKind::Term, position}));
    auto newTerm = [&](const QString &name) -> Id {
        m_window->findChild<QAction *>(QStringLiteral("newTermAction"))->trigger();
        QLineEdit *edit = m_window->editor()->termForm()->nameEdit();
        if (!QTest::qWaitFor([&] { return edit->hasFocus(); }))
            return 0;
        sematest::typeText(edit, name);
        QTest::keyClick(edit, Qt::Key_Return);
        if (!QTest::qWaitFor([&] { return model().termId(name).has_value(); }))
            return 0;
        return *model().termId(name);
    };
    const Id first = newTerm(L("Позиция-у-окна"));
    QVERIFY(first);
    QCOMPARE(doc().superclasses(first), QList<Id>{position});
    QTRY_COMPARE(nav->currentElement(), (ElementRef{ElementKind::Term, first}));
    QCOMPARE(m_window->currentElement(), (ElementRef{ElementKind::Term, first}));

    // Back to Позиция by a click on its row, then another new term: under Позиция again.
    NavigatorPage *page = nav->page(Navigator::Terms);
    auto clickRow = [&](Id term) {
        const QModelIndexList rows = nav->termModel()->indexesOf(term);
        QVERIFY(!rows.isEmpty());
        const QModelIndex row = page->proxy()->mapFromSource(rows.first());
        QVERIFY(row.isValid());
        page->view()->scrollTo(row);
        QTest::mouseClick(page->view()->viewport(), Qt::LeftButton, {},
                          page->view()->visualRect(row).center());
        QTRY_COMPARE(m_window->currentElement(), (ElementRef{ElementKind::Term, term}));
    };
    clickRow(position);
    const Id second = newTerm(L("Позиция-у-двери"));
    QVERIFY(second);
    QCOMPARE(doc().superclasses(second), QList<Id>{position});

    // Under a filter the new term's first name does not match: no other row stays
    // current meanwhile, and once named to match, its row is current.
    page->filterEdit()->setFocus();
    sematest::typeText(page->filterEdit(), L("позиция"));
    page->applyFilter();
    clickRow(position);
    m_window->findChild<QAction *>(QStringLiteral("newTermAction"))->trigger();
    const ElementRef unnamed = m_window->currentElement();
    QVERIFY(unnamed.id != position);
    QTRY_VERIFY(nav->currentElement() != (ElementRef{ElementKind::Term, position}));
    QLineEdit *name = m_window->editor()->termForm()->nameEdit();
    QTRY_VERIFY(name->hasFocus());
    sematest::typeText(name, L("Позиция-у-шкафа"));
    QTest::keyClick(name, Qt::Key_Return);
    QTRY_COMPARE(doc().termName(unnamed.id), L("Позиция-у-шкафа"));
    QTRY_COMPARE(nav->currentElement(), unnamed);
    clickRow(position);
    const Id fourth = newTerm(L("Позиция-у-кровати"));
    QVERIFY(fourth);
    QCOMPARE(doc().superclasses(fourth), QList<Id>{position});
}

void TestRefresh::undoneCreationLeavesTheEditor()
{
    m_window->findChild<QAction *>(QStringLiteral("newTermAction"))->trigger();
    const ElementRef created = m_window->currentElement();
    QCOMPARE(created.kind, ElementKind::Term);
    QVERIFY(model().term(created.id));
    doc().undoStack()->undo();
    // The term is gone: the editor shows where it was, not what is no longer there.
    QTRY_VERIFY(!model().term(created.id));
    QTRY_COMPARE(m_window->currentElement(), (ElementRef{ElementKind::Term, RootTermId}));
    QCOMPARE(m_window->navigator()->currentElement(), m_window->currentElement());

    // Under a filter that hides the parent: nothing is left to show.
    NavigatorPage *page = m_window->navigator()->page(Navigator::Terms);
    page->filterEdit()->setText(L("Стол-"));
    page->applyFilter();
    doc().undoStack()->redo();
    QTRY_VERIFY(model().term(created.id));
    m_window->openElement(created);
    QTRY_COMPARE(m_window->currentElement(), created);
    doc().undoStack()->undo();
    QTRY_VERIFY(m_window->summaryView()->isVisible());
    QCOMPARE(m_window->currentElement(), ElementRef{});
    // Back in the history: the term is not there to go back to.
    m_window->goBack();
    QVERIFY(m_window->currentElement() != created);
    doc().undoStack()->redo();
    QVERIFY(model().term(created.id));
}

void TestRefresh::hugeGroupIsEditedInItsTable()
{
    // 5 001 facts in one group: more than the text pane shows.
    const QString path = m_dir.filePath(QStringLiteral("huge.txt"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    QString text = L("Термы:\n");
    for (int i = 1; i <= 5001; ++i)
        text += L("  Коробка-%1 это Объект\n").arg(i);
    text += L("Группа: Склад \"Коробки в кабинете\"\n");
    for (int i = 1; i <= 5001; ++i)
        text += L("  _НАХОДИТСЯ-В_(Коробка-%1, Кабинет) : 90\n").arg(i);
    file.write(text.toUtf8());
    file.close();
    const QString modelPath = doc().path();
    m_window->closeFile();
    {
        Result<std::unique_ptr<Database>> db = Database::open(modelPath, Database::Mode::ReadWrite);
        QVERIFY2(db.ok(), qPrintable(db.error()));
        Model m(*db.value());
        Result<notation::LoadReport> r = notation::loadFile(m, path);
        QVERIFY2(r.ok(), qPrintable(r.error()));
    }
    QVERIFY(m_window->loadFile(modelPath).ok());
    const Id store = groupId("Склад");
    m_window->openElement({ElementKind::Group, store});
    QPlainTextEdit *pane = m_window->editor()->notationPane()->editor();
    // The text pane says where to edit them, and takes no text.
    QVERIFY2(pane->toPlainText().startsWith(L("# Склад has 5001 fact")),
             qPrintable(pane->toPlainText()));
    QVERIFY(pane->isReadOnly());
    // The table has them all, and a validity set there is one step.
    GroupForm *form = m_window->editor()->groupForm();
    QAbstractItemModel *shown = form->propsTable()->model();
    QCOMPARE(shown->rowCount(), 5001);
    QVERIFY(shown->setData(shown->index(0, GroupPropsModel::ValidityColumn), 40));
    QTRY_COMPARE(shown->index(0, GroupPropsModel::ValidityColumn).data().toInt(), 40);
    QVERIFY(pane->toPlainText().startsWith(L("# Склад has 5001 fact")));
    // One fact fewer: the text is back, and editable.
    const Id first = shown->index(0, 0).data(GroupPropsModel::PropIdRole).toLongLong();
    QVERIFY(doc().perform(model().removeFromGroup(store, first)));
    QTRY_VERIFY(pane->toPlainText().startsWith(L("Группа: Склад")));
    QVERIFY(!pane->isReadOnly());
    QCOMPARE(pane->toPlainText().count(QLatin1Char('\n')), 5001);
}

QTEST_MAIN(TestRefresh)
#include "tst_refresh.moc"
