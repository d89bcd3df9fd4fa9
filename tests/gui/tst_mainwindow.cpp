// The main window over a real model, offscreen: the navigator's trees, the
// filter, the details, errors for a file that is not a model, settings, and a
// screenshot of the window in English and in Russian.
#include "document.h"
#include "elementeditor.h"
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

#include <QAbstractButton>
#include <QAbstractItemModelTester>
#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QFrame>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QSettings>
#include <QSortFilterProxyModel>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QTranslator>
#include <QTreeView>
#include <QUrl>

#include <functional>
#include <memory>

using namespace sema;
using namespace sema::ui;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

using sematest::typeText;

// Every row of a model, depth first, reading lazy children as it goes.
void visit(QAbstractItemModel *m,
           const QModelIndex &parent,
           const std::function<void(const QModelIndex &)> &f,
           bool fetch)
{
    if (fetch && m->canFetchMore(parent))
        m->fetchMore(parent);
    for (int r = 0; r < m->rowCount(parent); ++r) {
        const QModelIndex i = m->index(r, 0, parent);
        f(i);
        visit(m, i, f, fetch);
    }
}

QStringList names(QAbstractItemModel *m, bool fetch = false)
{
    QStringList out;
    visit(
        m, {}, [&](const QModelIndex &i) { out << i.data(ElementNameRole).toString(); }, fetch);
    out.removeAll(QString());
    return out;
}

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

class TestMainWindow final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();
    void cleanup();

    void opensModel();
    void termTreeIsLazy();
    void termWithTwoParentsAppearsTwice();
    void filterIgnoresCase();
    void everyModelPassesTester();
    void selectionShowsNotation();
    void groupShowsPropsTable();
    void notAModelIsAnError();
    void opensPaperSchemaFile();
    void dropOpensModel();
    void robotExportAsksAboutErrors();
    void settingsPersist();
    void englishNotation();
    void screenshots();

private:
    void select(Navigator::Page page, const QString &name);

    QTemporaryDir m_dir;
    QString m_modelPath;
    Stats m_stats;
    std::unique_ptr<MainWindow> m_window;
};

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

void TestMainWindow::opensModel()
{
    QCOMPARE(m_window->windowTitle(), QStringLiteral("Sema"));
    const Status s = m_window->loadFile(m_modelPath);
    QVERIFY2(s.ok(), qPrintable(s.error()));
    QVERIFY(m_window->document());
    QVERIFY(!m_window->document()->isReadOnly()); // a Sema model the user may write
    QCOMPARE(m_window->windowTitle(), QStringLiteral("apartment.db[*] — Sema"));
    QCOMPARE(m_window->windowFilePath(), m_modelPath);
    const QStringList rows = m_window->summaryView()->rows();
    QVERIFY2(rows.first().startsWith(QStringLiteral("Terms: %1").arg(m_stats.terms)),
             qPrintable(rows.join(QLatin1Char('\n'))));
    QCOMPARE(m_window->recentFiles().value(0), QFileInfo(m_modelPath).canonicalFilePath());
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

void TestMainWindow::notAModelIsAnError()
{
    QVERIFY(m_window->loadFile(m_modelPath).ok());
    const QString bogus = m_dir.filePath(QStringLiteral("notes.db"));
    {
        QFile f(bogus);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("Термы:\n  Шкаф\n");
    }
    QString shown;
    QTimer closer;
    closer.setInterval(20);
    connect(&closer, &QTimer::timeout, this, [&] {
        auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
        if (!box)
            return;
        shown = box->text() + QLatin1Char('\n') + box->informativeText();
        box->accept();
        closer.stop();
    });
    closer.start();
    QVERIFY(!m_window->openFile(bogus));
    QVERIFY2(shown.contains(QStringLiteral("not an SQLite database")), qPrintable(shown));
    // The model that was open stays open.
    QVERIFY(m_window->document());
    QCOMPARE(m_window->document()->path(), m_modelPath);

    const Status missing = m_window->loadFile(m_dir.filePath(QStringLiteral("missing.db")));
    QVERIFY(!missing.ok());
    QVERIFY(missing.error().contains(QStringLiteral("no such file")));
}

void TestMainWindow::opensPaperSchemaFile()
{
    // A file in the paper's schema from another tool: no audit columns, no group
    // names, no scripts, and the root term is not ID 1.
    const QString path = m_dir.filePath(QStringLiteral("robot.db"));
    {
        QSqlDatabase db =
            QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("paper"));
        db.setDatabaseName(path);
        QVERIFY(db.open());
        const char *statements[] = {
            "CREATE TABLE Terms (ID INTEGER, Name TEXT, \"Desc\" TEXT)",
            "CREATE TABLE TermTypes (TermTypeID INTEGER, TermID INTEGER)",
            "CREATE TABLE PredicateTypes (ID INTEGER, Name TEXT)",
            "CREATE TABLE Predicates (ID INTEGER, Name TEXT, \"Desc\" TEXT, TypeID INTEGER, "
            "TermCount INTEGER)",
            "CREATE TABLE PredicateTerms (PredicateID INTEGER, TermNo INTEGER, TermID INTEGER)",
            "CREATE TABLE Props (ID INTEGER, PredicateID INTEGER, TermNo INTEGER, TermID INTEGER)",
            "CREATE TABLE PropGroups (GroupID INTEGER, PropID INTEGER, PropValidity INTEGER)",
            "INSERT INTO PredicateTypes VALUES (2, 'Классификация'), (4, 'Позиция')",
            "INSERT INTO Terms VALUES (10, 'Терм', ''), (11, 'Мебель', ''), (12, 'Шкаф', ''), "
            "(14, 'Кабинет', ''), (15, 'Помещение', ''), (16, 'Сам-по-себе', '')",
            "INSERT INTO Predicates VALUES (20, 'ЭТО', '', 2, 2), (21, '_НАХОДИТСЯ-В_', '', 4, 2)",
            "INSERT INTO PredicateTerms VALUES (20, 1, 10), (20, 2, 10), (21, 1, 11), (21, 2, 15)",
            "INSERT INTO Props VALUES (30, 20, 1, 11), (30, 20, 2, 10), (31, 20, 1, 12), "
            "(31, 20, 2, 11), (33, 20, 1, 15), (33, 20, 2, 10), (34, 20, 1, 14), (34, 20, 2, 15), "
            "(35, 21, 1, 12), (35, 21, 2, 14)",
            "INSERT INTO TermTypes VALUES (10, 11), (10, 12), (11, 12), (10, 15), (10, 14), (15, "
            "14)",
            "INSERT INTO PropGroups VALUES (7, 35, 60)",
        };
        for (const char *sql : statements) {
            QSqlQuery q(db);
            QVERIFY2(q.exec(QString::fromUtf8(sql)), qPrintable(q.lastError().text()));
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("paper"));

    const Status s = m_window->loadFile(path);
    QVERIFY2(s.ok(), qPrintable(s.error()));
    Navigator *nav = m_window->navigator();
    QAbstractItemModelTester tester(nav->termModel(),
                                    QAbstractItemModelTester::FailureReportingMode::QtTest);
    // Two roots: the classification's Терм and a term nobody classified.
    QCOMPARE(nav->termModel()->rowCount(), 2);
    const QStringList all = names(nav->termModel(), true);
    QVERIFY(all.contains(L("Шкаф")));
    QVERIFY(all.contains(L("Сам-по-себе")));
    for (int p = 0; p < Navigator::PageCount; ++p)
        QVERIFY(nav->model(Navigator::Page(p)));
    select(Navigator::Groups, QStringLiteral("7")); // a group with no name is named by its ID
    QCOMPARE(m_window->editor()->groupForm()->propsModel()->rowCount(), 1);
    QVERIFY(m_window->summaryView()->isHidden());
    // Read-only, with a banner that offers to make it a Sema model.
    QVERIFY(m_window->document()->isReadOnly());
    QVERIFY(m_window->readOnlyBanner()->isVisible());
    QVERIFY(m_window->editor()->groupForm()->nameEdit()->isReadOnly());
    const QString copy = m_dir.filePath(QStringLiteral("robot-sema.db"));
    const Status saved = m_window->saveAsSemaModel(copy);
    QVERIFY2(saved.ok(), qPrintable(saved.error()));
    QCOMPARE(m_window->document()->path(), copy);
    QVERIFY(!m_window->document()->isReadOnly());
    QVERIFY(!m_window->readOnlyBanner()->isVisible());
    QVERIFY(m_window->document()->model().termId(L("Сам-по-себе")));
}

void TestMainWindow::dropOpensModel()
{
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(m_modelPath)});
    const QPoint at(640, 400);
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(m_window.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(m_window.get(), &drop);
    QTRY_VERIFY(m_window->document());
    QCOMPARE(m_window->document()->path(), m_modelPath);

    QMimeData text;
    text.setUrls({QUrl::fromLocalFile(m_dir.filePath(QStringLiteral("notes.txt")))});
    QDragEnterEvent refused(at, Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
    refused.ignore();
    QApplication::sendEvent(m_window.get(), &refused);
    QVERIFY(!refused.isAccepted());
}

void TestMainWindow::robotExportAsksAboutErrors()
{
    const QString path = m_dir.filePath(QStringLiteral("export-errors.db"));
    QFile::remove(path);
    QVERIFY(QFile::copy(m_modelPath, path));
    QVERIFY(m_window->loadFile(path).ok());
    const QString out = m_dir.filePath(L("робот.db"));
    QFile::remove(out);
    // A clean model exports without asking.
    QVERIFY(m_window->exportBlockers().value().isEmpty());
    QVERIFY(m_window->exportRobot(out).ok());
    QVERIFY(QFile::remove(out));

    // A prop naming a term that is not there, written by another tool: an error the export
    // does not repair (the editor itself never writes one).
    m_window->closeFile();
    {
        QSqlDatabase db =
            QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("other-tool"));
        db.setDatabaseName(path);
        QVERIFY(db.open());
        QSqlQuery q(db);
        QVERIFY2(q.exec(QStringLiteral(
                     "UPDATE Props SET TermID = 999999 WHERE (ID, TermNo) = (SELECT ID, TermNo "
                     "FROM Props "
                     "WHERE TermID = (SELECT ID FROM Terms WHERE Name = 'Шкаф') LIMIT 1)")),
                 qPrintable(q.lastError().text()));
        QVERIFY2(q.numRowsAffected() == 1, qPrintable(q.lastError().text()));
        q.finish();
        db.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("other-tool"));
    QVERIFY(m_window->loadFile(path).ok());
    const QStringList blockers = m_window->exportBlockers().value();
    QCOMPARE(blockers.size(), 1);
    QVERIFY2(blockers.first().contains(QStringLiteral("999999")), qPrintable(blockers.first()));
    const Status refused = m_window->exportRobot(out);
    QVERIFY(!refused.ok());
    QVERIFY2(refused.error().contains(QStringLiteral("1 error")), qPrintable(refused.error()));
    QVERIFY(!QFileInfo::exists(out));

    // Through the menu: the file dialog, then a question with the errors; Cancel writes
    // nothing, Export Anyway writes the file.
    QAction *action = nullptr;
    for (QAction *a : m_window->findChildren<QAction *>())
        if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_E))
            action = a;
    QVERIFY(action);
    for (const QString &answer : {tr("Cancel"), tr("Export Anyway")}) {
        QString question;
        QTimer driver;
        driver.setInterval(20);
        connect(&driver, &QTimer::timeout, this, [&] {
            QWidget *modal = QApplication::activeModalWidget();
            if (auto *files = qobject_cast<QFileDialog *>(modal)) {
                // As a user does: the dialog opens in the model's folder; type a name.
                QCOMPARE(files->directory().absolutePath(), m_dir.path());
                auto *name = files->findChild<QLineEdit *>(QStringLiteral("fileNameEdit"));
                QVERIFY(name);
                name->setText(QFileInfo(out).fileName());
                static_cast<QDialog *>(files)->accept(); // QFileDialog::accept is protected
            } else if (auto *box = qobject_cast<QMessageBox *>(modal)) {
                question = box->text() + QLatin1Char('\n') + box->detailedText();
                for (QAbstractButton *b : box->buttons())
                    if (b->text() == answer)
                        b->click();
                driver.stop();
            }
        });
        driver.start();
        action->trigger();
        QVERIFY2(question.contains(QStringLiteral("1 error")) &&
                     question.contains(QStringLiteral("999999")),
                 qPrintable(question));
        QCOMPARE(QFileInfo::exists(out), answer == tr("Export Anyway"));
    }
}

void TestMainWindow::settingsPersist()
{
    QVERIFY(m_window->loadFile(m_modelPath).ok());
    m_window->resize(1100, 700);
    QVERIFY(m_window->close());
    m_window = std::make_unique<MainWindow>();
    QCOMPARE(m_window->size(), QSize(1100, 700));
    QVERIFY(m_window->recentFiles().contains(QFileInfo(m_modelPath).canonicalFilePath()));
    QVERIFY(m_window->openLastFile());
    QCOMPARE(m_window->document()->path(), m_modelPath);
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
#include "tst_mainwindow.moc"
