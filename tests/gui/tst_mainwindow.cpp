// The main window over a real model, offscreen: the navigator's trees, the
// filter, the details, English notation, and a screenshot of the window in
// English and in Russian.
#include "tst_mainwindow.h"

#include "document.h"
#include "elementeditor.h"
#include "groupform.h"
#include "grouppropsmodel.h"
#include "navigatorpage.h"
#include "notation/loader.h"
#include "notationpane.h"
#include "store/database.h"
#include "summaryview.h"
#include "termform.h"
#include "termtreemodel.h"
#include "typing.h"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QApplication>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QSettings>
#include <QSortFilterProxyModel>
#include <QStandardPaths>
#include <QTableView>
#include <QTranslator>
#include <QTreeView>

#include <vector>

using namespace sema;
using namespace sema::ui;
using namespace mainwindowtest;

namespace {

using sematest::typeText;

QModelIndex findName(QAbstractItemModel *m, const QString &name)
{
    QModelIndex found;
    visit(
        m, {},
        [&](const QModelIndex &i) {
            if (!found.isValid() && i.data(ElementNameRole).toString() == name)
                found = i;
        },
        false);
    return found;
}

} // namespace

void TestMainWindow::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("SemaTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_mainwindow"));
    // Settings of this run only: another run at the same time (ctest -j, a second
    // build) must not see this one's recent files.
    QVERIFY(m_dir.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_dir.path());
    QSettings().clear();

    QVERIFY(m_dir.isValid());
    m_modelPath = m_dir.filePath(QStringLiteral("apartment.db"));
    Result<std::unique_ptr<Database>> db = Database::create(m_modelPath, QStringLiteral("test"));
    QVERIFY2(db.ok(), qPrintable(db.error()));
    Model model(*db.value(), QStringLiteral("test"));
    const QString data = QStringLiteral(SEMA_PAPER_DATA_DIR);
    for (const char *file :
         {"vocabulary.txt", "classification.txt", "facts.txt", "inheritance_type.txt",
          "action_door_to_position.txt", "event_door_closed.txt", "plan_room_a_to_b.txt"}) {
        Result<notation::LoadReport> r =
            notation::loadFile(model, data + QLatin1Char('/') + QLatin1String(file));
        QVERIFY2(r.ok(), qPrintable(r.error()));
    }
    m_stats = model.stats();
}

void TestMainWindow::init()
{
    m_window = std::make_unique<MainWindow>();
    m_window->resize(1280, 800);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
}

void TestMainWindow::cleanup()
{
    m_window.reset();
}

void TestMainWindow::select(Navigator::Page page, const QString &name)
{
    Navigator *nav = m_window->navigator();
    nav->setCurrentPage(page);
    NavigatorPage *p = nav->page(page);
    const QModelIndex i = findName(p->proxy(), name);
    QVERIFY2(i.isValid(), qPrintable(name));
    p->view()->setCurrentIndex(i);
}

void TestMainWindow::termTreeIsLazy()
{
    QVERIFY(m_window->loadFile(m_modelPath).ok());
    TermTreeModel *terms = m_window->navigator()->termModel();
    QVERIFY(terms);
    // The root Терм is the only top-level term of a Sema model; it is open, so its
    // children are read, but nothing deeper is until it is expanded.
    QCOMPARE(terms->rowCount(), 1);
    const QModelIndex root = terms->index(0, 0);
    QCOMPARE(root.data(ElementNameRole).toString(), L("Терм"));
    if (terms->canFetchMore(root))
        terms->fetchMore(root);
    const Model &model = m_window->document()->model();
    const std::optional<Id> wardrobe = model.termId(L("Шкаф-Платяной"));
    QVERIFY(wardrobe);
    QVERIFY(terms->indexesOf(*wardrobe).isEmpty());
    const QModelIndexList environment = terms->indexesOf(*model.termId(L("Элемент-среды")));
    QCOMPARE(environment.size(), 1);
    QVERIFY(terms->hasChildren(environment.first()));
    QVERIFY(terms->canFetchMore(environment.first()));
    QCOMPARE(terms->rowCount(environment.first()), 0);
    // Counts are shown, and Type- and Constant-terms are told apart.
    QVERIFY(root.data().toString().startsWith(L("Терм (")));
    QVERIFY(root.data(TermTreeModel::IsTypeRole).toBool());
}

void TestMainWindow::termWithTwoParentsAppearsTwice()
{
    QVERIFY(m_window->loadFile(m_modelPath).ok());
    TermTreeModel *terms = m_window->navigator()->termModel();
    QAbstractItemModelTester tester(terms, QAbstractItemModelTester::FailureReportingMode::QtTest);
    const QStringList all = names(terms, true);
    // Черный это Цвет, Значение: one term, two places in the tree.
    QCOMPARE(all.count(L("Черный")), 2);
    QCOMPARE(all.count(L("4-метра")), 2);
    // Мебель это Препятствие (vocabulary) and Мебель это Терм (classification.txt):
    // everything below Мебель is shown under both.
    QCOMPARE(all.count(L("Мебель")), 2);
    QCOMPARE(all.count(L("Шкаф-Платяной")), 2);
    const std::optional<Id> black = m_window->document()->model().termId(L("Черный"));
    QVERIFY(black);
    QStringList parents;
    for (const QModelIndex &i : terms->indexesOf(*black)) {
        parents << i.parent().data(ElementNameRole).toString();
        QVERIFY(!i.data(TermTreeModel::IsTypeRole).toBool());
        QCOMPARE(i.data(), QVariant(L("Черный"))); // a constant: no count
    }
    parents.sort();
    QCOMPARE(parents, (QStringList{L("Значение"), L("Цвет")}));
}

void TestMainWindow::filterIgnoresCase()
{
    QVERIFY(m_window->loadFile(m_modelPath).ok());
    NavigatorPage *page = m_window->navigator()->page(Navigator::Terms);
    QAbstractItemModelTester tester(page->proxy(),
                                    QAbstractItemModelTester::FailureReportingMode::QtTest);
    // The filter reads the paths to its matches: Шкаф-Платяной is three levels below
    // anything read when the model opened.
    page->filterEdit()->setText(L("шкаф"));
    page->applyFilter();
    const QStringList shown = names(page->proxy());
    QVERIFY2(shown.contains(L("Шкаф-Платяной")), qPrintable(shown.join(QLatin1Char(' '))));
    QVERIFY(shown.contains(L("Шкаф")));
    QVERIFY(shown.contains(L("Мебель"))); // a parent of a match stays
    QVERIFY(!shown.contains(L("Стол")));
    QVERIFY(page->view()->isExpanded(findName(page->proxy(), L("Мебель"))));

    // Upper case typed, lower case in the model; Latin and Cyrillic in one name.
    page->filterEdit()->setText(L("ОБЪЕКТ-z"));
    page->applyFilter();
    QVERIFY(names(page->proxy()).contains(L("Объект-Z")));

    // From the keyboard: type, Down goes to the first match in the list, Enter
    // (typed before the pause) applies the filter and goes there too.
    for (const int key : {int(Qt::Key_Down), int(Qt::Key_Return)}) {
        page->filterEdit()->setFocus();
        page->filterEdit()->clear();
        typeText(page->filterEdit(), L("платян"));
        QTest::keyClick(page->filterEdit(), Qt::Key(key));
        QVERIFY(page->view()->hasFocus());
        QCOMPARE(page->currentElement(),
                 (ElementRef{ElementKind::Term,
                             *m_window->document()->model().termId(L("Шкаф-Платяной"))}));
        QCOMPARE(m_window->currentElement(), page->currentElement());
    }

    page->filterEdit()->clear();
    page->applyFilter();
    QCOMPARE(page->proxy()->rowCount(), 1);
}

void TestMainWindow::everyModelPassesTester()
{
    QVERIFY(m_window->loadFile(m_modelPath).ok());
    Navigator *nav = m_window->navigator();
    std::vector<std::unique_ptr<QAbstractItemModelTester>> testers;
    auto test = [&](QAbstractItemModel *m) {
        QVERIFY(m);
        testers.push_back(std::make_unique<QAbstractItemModelTester>(
            m, QAbstractItemModelTester::FailureReportingMode::QtTest));
    };
    for (int p = 0; p < Navigator::PageCount; ++p) {
        test(nav->model(Navigator::Page(p)));
        test(nav->page(Navigator::Page(p))->proxy());
    }
    test(m_window->editor()->groupForm()->propsModel());
    test(m_window->editor()->groupForm()->propsTable()->model());
    // Exercise them: read everything, filter, select a group.
    for (int p = 0; p < Navigator::PageCount; ++p) {
        NavigatorPage *page = nav->page(Navigator::Page(p));
        names(page->proxy(), true);
        page->filterEdit()->setText(L("а"));
        page->applyFilter();
        names(page->proxy(), true);
        page->filterEdit()->clear();
        page->applyFilter();
    }
    select(Navigator::Groups, L("Стационарная-модель"));
    QVERIFY(m_window->editor()->groupForm()->propsModel()->rowCount() > 0);
    m_window->editor()->groupForm()->propsTable()->sortByColumn(GroupPropsModel::ValidityColumn,
                                                                Qt::DescendingOrder);
}

void TestMainWindow::selectionShowsNotation()
{
    QVERIFY(m_window->loadFile(m_modelPath).ok());
    QPlainTextEdit *text = m_window->editor()->notationPane()->editor();
    QVERIFY(text->font().fixedPitch() || QFontInfo(text->font()).fixedPitch());

    select(Navigator::Rules, L("Движение-РБ-из_в_через_"));
    QVERIFY(m_window->editor()->isVisible());
    QVERIFY(!text->isReadOnly()); // a Sema model the user may write: the text is editable
    const QString rule = text->toPlainText();
    QVERIFY2(rule.startsWith(L("Действие: Движение-РБ-из_в_через_\n(Параметры: ")),
             qPrintable(rule));
    QVERIFY(rule.contains(L("(Эффект+: РБ-НАХОДИТСЯ-В_(Помещение ?y))")));

    select(Navigator::Terms, L("Терм"));
    m_window->navigator()->page(Navigator::Terms)->filterEdit()->setText(L("Шкаф-Платяной"));
    m_window->navigator()->page(Navigator::Terms)->applyFilter();
    select(Navigator::Terms, L("Шкаф-Платяной"));
    const QString term = text->toPlainText();
    QVERIFY2(term.contains(L("Шкаф-Платяной это Шкаф")), qPrintable(term));
    TermForm *form = m_window->editor()->termForm();
    QVERIFY(form->isVisible());
    QCOMPARE(form->nameEdit()->text(), L("Шкаф-Платяной"));
    QCOMPARE(form->superclassList()->count(), 1);
    QCOMPARE(form->superclassList()->item(0)->text(), L("Шкаф"));
    QCOMPARE(form->subclassList()->count(), 0);
    QVERIFY(
        !form->volumeList()->findItems(L("ЭТО(Шкаф-Платяной, Шкаф)"), Qt::MatchContains).isEmpty());

    select(Navigator::Predicates, L("_НАХОДИТСЯ-В_"));
    QVERIFY(text->toPlainText().contains(
        L("Позиция _НАХОДИТСЯ-В_(Элемент-среды, Помещение) \"§5.2, §6")));

    select(Navigator::Scripts, L("Движение-в-Комната-В-до-Объект-Z"));
    QVERIFY(text->toPlainText().startsWith(L("План: Движение-в-Комната-В-до-Объект-Z")));

    // Selecting nothing shows the summary again.
    m_window->navigator()->page(Navigator::Scripts)->clearSelection();
    QVERIFY(m_window->summaryView()->isVisible());
}

void TestMainWindow::groupShowsPropsTable()
{
    QVERIFY(m_window->loadFile(m_modelPath).ok());
    select(Navigator::Groups, L("Стационарная-модель"));
    QTableView *table = m_window->editor()->groupForm()->propsTable();
    QVERIFY(table->isVisible());
    const std::optional<Id> g = m_window->document()->model().groupId(L("Стационарная-модель"));
    QVERIFY(g);
    QCOMPARE(table->model()->rowCount(), int(m_window->document()->model().memberships(*g).size()));
    QCOMPARE(table->model()->columnCount(), int(GroupPropsModel::ColumnCount));
    QVERIFY(m_window->editor()->notationPane()->editor()->toPlainText().startsWith(
        L("Группа: Стационарная-модель")));
}

void TestMainWindow::englishNotation()
{
    QVERIFY(m_window->loadFile(m_modelPath).ok());
    select(Navigator::Rules, L("Движение-РБ-из_в_через_"));
    auto *english = m_window->findChild<QAction *>(QStringLiteral("englishNotationAction"));
    QVERIFY(english);
    english->setChecked(true);
    QPlainTextEdit *text = m_window->editor()->notationPane()->editor();
    QVERIFY2(text->toPlainText().startsWith(L("Action: Движение-РБ-из_в_через_\n(Parameters: ")),
             qPrintable(text->toPlainText()));
    english->setChecked(false);
    QVERIFY(text->toPlainText().startsWith(L("Действие: ")));
}

void TestMainWindow::screenshots()
{
    const QString dir = QStringLiteral(SEMA_SCREENSHOT_DIR);
    auto shoot = [&](MainWindow &w, const QString &name) {
        w.resize(1280, 800);
        QApplication::processEvents();
        const QString file = dir + QLatin1Char('/') + name;
        QVERIFY2(w.grab().save(file), qPrintable(file));
        qInfo("screenshot: %s", qPrintable(file));
    };

    m_window->resize(1280, 800);
    QVERIFY(m_window->loadFile(m_modelPath).ok());
    shoot(*m_window, QStringLiteral("mainwindow_summary.png"));
    select(Navigator::Rules, L("Движение-РБ-из_в_через_"));
    shoot(*m_window, QStringLiteral("mainwindow.png"));

    // The same window in Russian, when the translations are built.
    QTranslator ru;
    if (!ru.load(QStringLiteral(SEMA_QM_DIR "/sema_ru.qm")))
        QSKIP("sema_ru.qm is not built");
    QApplication::installTranslator(&ru);
    m_window = std::make_unique<MainWindow>();
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    QVERIFY(m_window->loadFile(m_modelPath).ok());
    m_window->navigator()->page(Navigator::Terms)->filterEdit()->setText(L("шкаф"));
    m_window->navigator()->page(Navigator::Terms)->applyFilter();
    select(Navigator::Terms, L("Шкаф"));
    QVERIFY(m_window->editor()->termForm()->subclassList()->count() > 0);
    shoot(*m_window, QStringLiteral("mainwindow_ru.png"));
    select(Navigator::Groups, L("Стационарная-модель"));
    QVERIFY(m_window->editor()->groupForm()->propsTable()->isVisible());
    shoot(*m_window, QStringLiteral("mainwindow_ru_group.png"));
    m_window.reset();
    QApplication::removeTranslator(&ru);
}

QTEST_MAIN(TestMainWindow)
