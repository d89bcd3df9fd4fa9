// The raw tables inspector over the sample model, offscreen: the table list and
// its counts, the rows as stored, the filter (Cyrillic in any case, wildcards and
// SQL in the text taken literally), sorting in SQL, read-only cells, NULL, lazy
// reading, refresh after another connection wrote, and a screenshot.
#include "model/model.h"
#include "notation/loader.h"
#include "store/database.h"
#include "store/schema.h"
#include "tableinspector.h"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QSet>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QVBoxLayout>

#include <memory>

using namespace sema;
using namespace sema::ui;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

const char *const OddTable = "Odd \"name\".x"; // a quote, a dot and a space

QString quoted(const QString &name)
{
    return QLatin1Char('"') + QString(name).replace(QLatin1Char('"'), QStringLiteral("\"\"")) +
           QLatin1Char('"');
}

void fetchAll(QAbstractItemModel *m)
{
    while (m->canFetchMore({}))
        m->fetchMore({});
}

int columnOf(QAbstractItemModel *m, const QString &name)
{
    for (int c = 0; c < m->columnCount(); ++c)
        if (m->headerData(c, Qt::Horizontal).toString() == name)
            return c;
    return -1;
}

QStringList columnText(QAbstractItemModel *m, int column)
{
    fetchAll(m);
    QStringList out;
    for (int r = 0; r < m->rowCount(); ++r)
        out << m->index(r, column).data().toString();
    return out;
}

} // namespace

class TestTableInspector final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();
    void cleanup();
    void cleanupTestCase();

    void listsTablesWithCounts();
    void showsTermsAsStored();
    void filterIgnoresCaseInCyrillic();
    void filterTakesWildcardsLiterally();
    void filterIsNotSql();
    void filterWaitsForPause();
    void sortsByHeader();
    void cellsAreReadOnly();
    void nullIsShownAsNull();
    void readsLazily();
    void refreshShowsOtherConnectionsRows();
    void passesModelTester();
    void ctrlFFocusesFilter();
    void noDatabase();
    void screenshots();

private:
    qint64 sqlCount(const QString &table) const;
    QList<QSqlRecord> allRows(const QString &table) const;
    void write(const QStringList &statements) const;
    void filter(const QString &text, const QString &column = {});
    QAbstractItemModel *model() const { return m_inspector->view()->model(); }

    QTemporaryDir m_dir;
    QString m_path;
    std::unique_ptr<Database> m_db;
    std::unique_ptr<TableInspector> m_inspector;
};

void TestTableInspector::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_path = m_dir.filePath(QStringLiteral("apartment.db"));
    {
        Result<std::unique_ptr<Database>> db = Database::create(m_path, QStringLiteral("test"));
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
    }
    // Tables a file from elsewhere may have besides the robot's: an awkward name with
    // NULLs, and one big enough to be read in chunks.
    write({QStringLiteral("CREATE TABLE %1 (\"x y\" TEXT, ID INTEGER)").arg(quoted(L(OddTable))),
           QStringLiteral("INSERT INTO %1 VALUES (NULL, 1), ('Ёлка', 2), ('', 3)")
               .arg(quoted(L(OddTable))),
           QStringLiteral("CREATE TABLE Bulk (n INTEGER, label TEXT)"),
           L("INSERT INTO Bulk WITH RECURSIVE c(n) AS (SELECT 1 UNION ALL SELECT n + 1 FROM c "
             "WHERE n < 5000) SELECT n, 'строка-' || n FROM c")});
    // Read-write, as the editor will open it: DROP TABLE in the filter could run if
    // the filter were SQL.
    Result<std::unique_ptr<Database>> db = Database::open(m_path, Database::Mode::ReadWrite);
    QVERIFY2(db.ok(), qPrintable(db.error()));
    m_db = std::move(db.value());
}

void TestTableInspector::init()
{
    m_inspector = std::make_unique<TableInspector>();
    m_inspector->resize(1000, 560);
    m_inspector->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_inspector.get()));
    m_inspector->setDatabase(m_db.get());
}

void TestTableInspector::cleanup()
{
    m_inspector.reset();
}

void TestTableInspector::cleanupTestCase()
{
    m_db.reset();
}

qint64 TestTableInspector::sqlCount(const QString &table) const
{
    QSqlQuery q(m_db->sql());
    if (!q.exec(QStringLiteral("SELECT COUNT(*) FROM ") + quoted(table)) || !q.next())
        return -1;
    return q.value(0).toLongLong();
}

QList<QSqlRecord> TestTableInspector::allRows(const QString &table) const
{
    QList<QSqlRecord> out;
    QSqlQuery q(m_db->sql());
    q.exec(QStringLiteral("SELECT * FROM ") + quoted(table));
    while (q.next())
        out << q.record();
    return out;
}

// Another writer: a second connection to the same model.
void TestTableInspector::write(const QStringList &statements) const
{
    Result<std::unique_ptr<Database>> db = Database::open(m_path, Database::Mode::ReadWrite);
    QVERIFY2(db, qPrintable(db.error()));
    for (const QString &sql : statements) {
        const Status s = (*db)->exec(sql);
        QVERIFY2(s, qPrintable(sql + QLatin1Char(' ') + s.error()));
    }
}

void TestTableInspector::filter(const QString &text, const QString &column)
{
    QComboBox *columns = m_inspector->columnChooser();
    columns->setCurrentIndex(column.isEmpty() ? 0 : columns->findData(column));
    m_inspector->filterEdit()->setText(text);
    m_inspector->applyFilter();
}

void TestTableInspector::listsTablesWithCounts()
{
    QComboBox *tables = m_inspector->tableChooser();
    QStringList listed;
    for (int i = 0; i < tables->count(); ++i) {
        const QString name = tables->itemData(i, TableInspector::TableNameRole).toString();
        if (name.isEmpty())
            continue; // the separator between the robot's tables and the others
        listed << name;
        const qint64 rows = sqlCount(name);
        QCOMPARE(tables->itemData(i, TableInspector::RowCountRole).toLongLong(), rows);
        QCOMPARE(tables->itemText(i),
                 QStringLiteral("%1 (%2)").arg(name, QLocale().toString(rows)));
    }
    QStringList robot;
    for (const schema::Table &t : schema::tables())
        if (m_db->hasTable(t.name))
            robot << t.name;
    QVERIFY(robot.contains(QStringLiteral("Props")));
    QVERIFY(robot.contains(QStringLiteral("RuleStatements")));
    QCOMPARE(listed.mid(0, robot.size()), robot);
    QCOMPARE(listed.mid(robot.size()),
             (QStringList{QStringLiteral("Bulk"), QStringLiteral("History"),
                          QStringLiteral("HistoryElements"), L(OddTable)})); // the others, by name
    QVERIFY(sqlCount(QStringLiteral("Props")) > 0);
    QCOMPARE(m_inspector->currentTable(), QStringLiteral("Terms"));
}

void TestTableInspector::showsTermsAsStored()
{
    m_inspector->showTable(QStringLiteral("Terms"));
    QStringList fileColumns;
    QSqlQuery info(m_db->sql());
    QVERIFY(info.exec(QStringLiteral("PRAGMA table_info(Terms)")));
    while (info.next())
        fileColumns << info.value(1).toString();
    QStringList shownColumns;
    for (int c = 0; c < model()->columnCount(); ++c)
        shownColumns << model()->headerData(c, Qt::Horizontal).toString();
    QCOMPARE(shownColumns, fileColumns);

    const qint64 rows = sqlCount(QStringLiteral("Terms"));
    fetchAll(model());
    QCOMPARE(model()->rowCount(), int(rows));
    QCOMPARE(m_inspector->matchingRows(), rows);
    QVERIFY2(
        m_inspector->statusLabel()->text().startsWith(QString::number(rows) + QLatin1Char(' ')),
        qPrintable(m_inspector->statusLabel()->text()));

    // Every row, value for value, as a plain query reads it.
    QHash<qint64, QSqlRecord> stored;
    for (const QSqlRecord &r : allRows(QStringLiteral("Terms")))
        stored.insert(r.value(0).toLongLong(), r);
    for (int r = 0; r < model()->rowCount(); ++r) {
        const QSqlRecord &expected = stored.value(model()->index(r, 0).data().toLongLong());
        QVERIFY(!expected.isEmpty());
        for (int c = 0; c < fileColumns.size(); ++c)
            QCOMPARE(model()->index(r, c).data(Qt::EditRole), expected.value(c));
    }
    QVERIFY(columnText(model(), columnOf(model(), QStringLiteral("Name"))).contains(L("Шкаф")));
}

void TestTableInspector::filterIgnoresCaseInCyrillic()
{
    m_inspector->showTable(QStringLiteral("Terms"));
    const QList<QSqlRecord> rows = allRows(QStringLiteral("Terms"));
    // The names are stored as "Шкаф-Платяной", "Объект-Z"; the filter is typed otherwise.
    for (const QString &text : {L("платяной"), L("ШКАФ"), L("оБъЕкТ-z"), L("комната")}) {
        for (const QString &column : {QString(), QStringLiteral("Name")}) {
            filter(text, column);
            QSet<qint64> expected;
            for (const QSqlRecord &r : rows)
                for (int c = 0; c < r.count(); ++c)
                    if ((column.isEmpty() || r.fieldName(c) == column) &&
                        r.value(c).toString().contains(text, Qt::CaseInsensitive))
                        expected.insert(r.value(0).toLongLong());
            QVERIFY2(!expected.isEmpty(), qPrintable(text));
            QSet<qint64> shown;
            for (const QString &id : columnText(model(), 0))
                shown.insert(id.toLongLong());
            QCOMPARE(shown, expected);
            QCOMPARE(m_inspector->matchingRows(), qint64(expected.size()));
        }
    }
    // =value is a whole value, and an ID matches that ID only.
    QSqlQuery q(m_db->sql());
    QVERIFY(q.exec(L("SELECT ID FROM Terms WHERE Name = 'Шкаф'")) && q.next());
    const QString id = q.value(0).toString();
    filter(QLatin1Char('=') + id, QStringLiteral("ID"));
    QCOMPARE(columnText(model(), 0), QStringList{id});
    QCOMPARE(columnText(model(), columnOf(model(), QStringLiteral("Name"))),
             QStringList{L("Шкаф")});
    filter(L("= Шкаф"), QStringLiteral("Name"));
    QCOMPARE(model()->rowCount(), 1);
}

void TestTableInspector::filterTakesWildcardsLiterally()
{
    m_inspector->showTable(QStringLiteral("Predicates"));
    const QList<QSqlRecord> rows = allRows(QStringLiteral("Predicates"));
    for (const QString &text :
         {QStringLiteral("_"), QStringLiteral("*"), QStringLiteral("?"), QStringLiteral("["),
          QStringLiteral("%"), L("_ИМЕЕТ_>"), L("имеет =_"), QStringLiteral("§5")}) {
        filter(text);
        int expected = 0;
        for (const QSqlRecord &r : rows) {
            bool match = false;
            for (int c = 0; c < r.count(); ++c)
                match = match || r.value(c).toString().contains(text, Qt::CaseInsensitive);
            expected += match;
        }
        fetchAll(model());
        QVERIFY2(model()->rowCount() == expected,
                 qPrintable(QStringLiteral("%1: %2 shown, %3 expected")
                                .arg(text)
                                .arg(model()->rowCount())
                                .arg(expected)));
    }
}

void TestTableInspector::filterIsNotSql()
{
    m_inspector->showTable(QStringLiteral("Terms"));
    const qint64 before = sqlCount(QStringLiteral("Terms"));
    for (const QString &text :
         {QStringLiteral("'); DROP TABLE Terms;--"), QStringLiteral("=1; DROP TABLE Terms;--"),
          QStringLiteral("\" OR 1=1 --")}) {
        for (const QString &column : {QString(), QStringLiteral("Name"), QStringLiteral("ID")}) {
            filter(text, column);
            QCOMPARE(model()->rowCount(), 0);
            QCOMPARE(m_inspector->matchingRows(), qint64(0));
            QVERIFY(!m_inspector->currentSql().contains(QStringLiteral("DROP")));
        }
    }
    QVERIFY(m_db->sql().tables().contains(QStringLiteral("Terms")));
    QCOMPARE(sqlCount(QStringLiteral("Terms")), before);
}

void TestTableInspector::filterWaitsForPause()
{
    m_inspector->showTable(QStringLiteral("Terms"));
    const qint64 all = m_inspector->matchingRows();
    for (const QChar c : L("шкаф")) // typed: keyClicks() takes ASCII only
        for (QTest::KeyAction a : {QTest::Press, QTest::Release})
            QTest::sendKeyEvent(a, m_inspector->filterEdit(), Qt::Key_unknown, QString(c),
                                Qt::NoModifier);
    QCOMPARE(m_inspector->filterEdit()->text(), L("шкаф"));
    QCOMPARE(m_inspector->matchingRows(), all); // not yet: the filter waits for a pause
    QTRY_VERIFY(m_inspector->matchingRows() < all);
    QVERIFY(m_inspector->matchingRows() > 0);
    QVERIFY(m_inspector->statusLabel()->text().contains(QLocale().toString(all)));

    m_inspector->filterEdit()->setText(L("стол"));
    QTest::keyClick(m_inspector->filterEdit(), Qt::Key_Return); // Enter: at once
    const QStringList names = columnText(model(), columnOf(model(), QStringLiteral("Name")));
    QVERIFY(names.contains(L("Стол")));
    QVERIFY(!names.contains(L("Шкаф")));
}

void TestTableInspector::sortsByHeader()
{
    m_inspector->showTable(QStringLiteral("Terms"));
    const int name = columnOf(model(), QStringLiteral("Name"));
    QHeaderView *header = m_inspector->view()->horizontalHeader();
    auto click = [&](int section) {
        QTest::mouseClick(
            header->viewport(), Qt::LeftButton, {},
            QPoint(header->sectionViewportPosition(section) + 10, header->height() / 2));
    };
    auto sqlOrder = [&](Qt::SortOrder order) {
        QStringList out;
        QSqlQuery q(m_db->sql());
        q.exec(QStringLiteral("SELECT Name FROM Terms ORDER BY Name ") +
               (order == Qt::AscendingOrder ? QStringLiteral("ASC") : QStringLiteral("DESC")));
        while (q.next())
            out << q.value(0).toString();
        return out;
    };
    m_inspector->view()->setColumnWidth(name, 234); // the user's width survives the queries
    click(name);
    QCOMPARE(header->sortIndicatorSection(), name);
    QCOMPARE(m_inspector->view()->columnWidth(name), 234);
    const Qt::SortOrder first = header->sortIndicatorOrder();
    QVERIFY(m_inspector->currentSql().contains(QStringLiteral("ORDER BY \"Name\"")));
    QCOMPARE(columnText(model(), name), sqlOrder(first));
    click(name);
    QVERIFY(header->sortIndicatorOrder() != first);
    QCOMPARE(columnText(model(), name), sqlOrder(header->sortIndicatorOrder()));
    click(name); // the third click: the file's order again
    QCOMPARE(header->sortIndicatorSection(), -1);
    QVERIFY(!m_inspector->currentSql().contains(QStringLiteral("ORDER BY")));

    // Numbers sort as numbers.
    m_inspector->view()->sortByColumn(0, Qt::DescendingOrder);
    const QStringList ids = columnText(model(), 0);
    QVERIFY(ids.size() > 10);
    for (int i = 1; i < ids.size(); ++i)
        QVERIFY(ids[i - 1].toLongLong() > ids[i].toLongLong());
    // The sort survives a filter.
    filter(L("шкаф"));
    QCOMPARE(header->sortIndicatorSection(), 0);
    QVERIFY(m_inspector->currentSql().endsWith(QStringLiteral("ORDER BY \"ID\" DESC")));
    QCOMPARE(m_inspector->view()->columnWidth(name), 234);
}

void TestTableInspector::cellsAreReadOnly()
{
    m_inspector->showTable(QStringLiteral("Terms"));
    QTableView *view = m_inspector->view();
    QCOMPARE(view->editTriggers(), QAbstractItemView::NoEditTriggers);
    const QModelIndex cell = model()->index(1, columnOf(model(), QStringLiteral("Name")));
    const QString before = cell.data().toString();
    for (int c = 0; c < model()->columnCount(); ++c) {
        const Qt::ItemFlags flags = model()->index(0, c).flags();
        QVERIFY(!(flags & Qt::ItemIsEditable));
        QVERIFY(flags & Qt::ItemIsSelectable);
    }
    QVERIFY(!model()->setData(cell, QStringLiteral("changed")));
    view->setCurrentIndex(cell);
    QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, view->visualRect(cell).center());
    QTest::keyClick(view, Qt::Key_F2);
    QVERIFY(!qobject_cast<QLineEdit *>(QApplication::focusWidget()));
    QCOMPARE(cell.data().toString(), before);
}

void TestTableInspector::nullIsShownAsNull()
{
    m_inspector->showTable(L(OddTable));
    QCOMPARE(m_inspector->currentTable(), L(OddTable));
    QCOMPARE(model()->columnCount(), 2);
    QCOMPARE(model()->headerData(0, Qt::Horizontal).toString(), QStringLiteral("x y"));
    QCOMPARE(model()->rowCount(), 3);
    const QModelIndex null = model()->index(0, 0), text = model()->index(1, 0),
                      empty = model()->index(2, 0);
    QCOMPARE(null.data().toString(), QStringLiteral("NULL"));
    QVERIFY(null.data(TableInspector::IsNullRole).toBool());
    QVERIFY(null.data(Qt::EditRole).isNull());
    QVERIFY(null.data(Qt::FontRole).value<QFont>().italic());
    QVERIFY(null.data(Qt::ForegroundRole).isValid());
    QCOMPARE(text.data().toString(), L("Ёлка"));
    QVERIFY(!text.data(TableInspector::IsNullRole).toBool());
    QCOMPARE(empty.data().toString(), QString()); // an empty text is not NULL
    QVERIFY(!empty.data(TableInspector::IsNullRole).toBool());
    QVERIFY(!empty.data(Qt::ForegroundRole).isValid());
    // Numbers are right-aligned and shown as stored, without group separators.
    QVERIFY(model()->index(0, 1).data(Qt::TextAlignmentRole).toInt() & Qt::AlignRight);

    filter(L("ёЛ")); // Ё folds too
    QCOMPARE(columnText(model(), 0), QStringList{L("Ёлка")});
    filter(QStringLiteral("NULL")); // NULL has no text
    QCOMPARE(model()->rowCount(), 0);
    filter(QStringLiteral("=2"), QStringLiteral("ID"));
    QCOMPARE(columnText(model(), 0), QStringList{L("Ёлка")});
}

void TestTableInspector::readsLazily()
{
    m_inspector->showTable(QStringLiteral("Bulk"));
    QCOMPARE(m_inspector->matchingRows(), qint64(5000));
    QVERIFY(m_inspector->statusLabel()->text().contains(QLocale().toString(5000)));
    const int first = model()->rowCount();
    QVERIFY2(first > 0 && first < 5000, qPrintable(QString::number(first)));
    QVERIFY(model()->canFetchMore({}));
    m_inspector->view()->scrollToBottom(); // the view asks for more at the bottom
    QTRY_VERIFY(model()->rowCount() > first);

    // Hidden, the inspector lets the half-read query go, and reads it again when shown.
    QTableView *view = m_inspector->view();
    view->scrollTo(model()->index(300, 0), QAbstractItemView::PositionAtTop);
    const int top = view->rowAt(0);
    QVERIFY(top > 200);
    m_inspector->hide();
    QCOMPARE(model()->rowCount(), 0);
    m_inspector->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_inspector.get()));
    QVERIFY(model()->rowCount() > top);
    QCOMPARE(view->rowAt(0), top);
}

void TestTableInspector::refreshShowsOtherConnectionsRows()
{
    QTableView *view = m_inspector->view();
    // A half-read table, filtered, sorted, scrolled down, a cell current.
    m_inspector->showTable(QStringLiteral("Bulk"));
    filter(L("СТРОКА-4"), QStringLiteral("label"));
    view->sortByColumn(0, Qt::DescendingOrder);
    QCOMPARE(m_inspector->matchingRows(), qint64(1111)); // 4, 40-49, 400-499, 4000-4999
    QVERIFY(model()->canFetchMore({}));
    while (model()->rowCount() < 400)
        model()->fetchMore({});
    view->scrollTo(model()->index(300, 0), QAbstractItemView::PositionAtTop);
    view->setCurrentIndex(model()->index(305, 1));
    const int top = view->rowAt(0);

    write({L("INSERT INTO Bulk VALUES (9999, 'строка-4-новая')"),
           L("INSERT INTO Terms (ID, Name) VALUES (99999, 'Новый-терм')")});
    m_inspector->refresh();
    QCOMPARE(m_inspector->currentTable(), QStringLiteral("Bulk"));
    QCOMPARE(m_inspector->filterEdit()->text(), L("СТРОКА-4"));
    QCOMPARE(m_inspector->columnChooser()->currentData().toString(), QStringLiteral("label"));
    QCOMPARE(view->horizontalHeader()->sortIndicatorSection(), 0);
    QCOMPARE(view->horizontalHeader()->sortIndicatorOrder(), Qt::DescendingOrder);
    QCOMPARE(m_inspector->matchingRows(), qint64(1112));
    QCOMPARE(model()->index(0, 0).data().toString(), QStringLiteral("9999"));
    QCOMPARE(view->rowAt(0), top);
    QCOMPARE(view->currentIndex().row(), 305);
    QComboBox *tables = m_inspector->tableChooser();
    QCOMPARE(tables->currentData(TableInspector::RowCountRole).toLongLong(), qint64(5001));

    // The new term, its RecDate and RecUser NULL, in a robot table.
    m_inspector->showTable(QStringLiteral("Terms"));
    filter(L("новый-терм"), QStringLiteral("Name"));
    QCOMPARE(model()->rowCount(), 1);
    QCOMPARE(model()->index(0, 0).data().toString(), QStringLiteral("99999"));
    const int recUser = columnOf(model(), QStringLiteral("RecUser"));
    QVERIFY(model()->index(0, recUser).data(TableInspector::IsNullRole).toBool());
    QVERIFY(!model()
                 ->index(0, columnOf(model(), QStringLiteral("Desc")))
                 .data(TableInspector::IsNullRole)
                 .toBool());

    write({QStringLiteral("DELETE FROM Bulk WHERE n = 9999"),
           QStringLiteral("DELETE FROM Terms WHERE ID = 99999")});
    m_inspector->refresh();
    QCOMPARE(model()->rowCount(), 0);
}

void TestTableInspector::passesModelTester()
{
    QAbstractItemModelTester tester(model(),
                                    QAbstractItemModelTester::FailureReportingMode::QtTest);
    // The tester's own fetchMore() runs inside its modelReset handler, before it marks
    // the reset done, and reports the rows it fetched as inserted during a reset (Qt
    // 6.4). The fetching here is the view's and the test's, which the tester checks.
    tester.setUseFetchMore(false);
    QComboBox *tables = m_inspector->tableChooser();
    for (int i = 0; i < tables->count(); ++i) {
        if (tables->itemData(i, TableInspector::TableNameRole).toString().isEmpty())
            continue;
        tables->setCurrentIndex(i);
        for (int r = 0; r < std::min(model()->rowCount(), 20); ++r)
            for (int c = 0; c < model()->columnCount(); ++c)
                for (int role : {int(Qt::DisplayRole), int(Qt::ToolTipRole), int(Qt::FontRole),
                                 int(Qt::ForegroundRole), int(Qt::TextAlignmentRole)})
                    model()->index(r, c).data(role);
    }
    m_inspector->showTable(QStringLiteral("Props"));
    filter(QStringLiteral("1"));
    m_inspector->view()->sortByColumn(1, Qt::AscendingOrder);
    m_inspector->refresh();
    m_inspector->showTable(QStringLiteral("Bulk"));
    m_inspector->view()->scrollToBottom();
    fetchAll(model());
    m_inspector->refresh();
    m_inspector->setDatabase(nullptr);
    m_inspector->setDatabase(m_db.get());
}

void TestTableInspector::ctrlFFocusesFilter()
{
    // Inside a window that has its own Ctrl+F (the main window's Find in Navigator).
    QWidget window;
    auto *layout = new QVBoxLayout(&window);
    auto *outside = new QLineEdit(&window);
    auto *inspector = new TableInspector(&window);
    layout->addWidget(outside);
    layout->addWidget(inspector);
    QAction windowFind(&window);
    windowFind.setShortcut(QKeySequence::Find);
    window.addAction(&windowFind);
    int windowFinds = 0;
    connect(&windowFind, &QAction::triggered, this, [&] { ++windowFinds; });
    window.resize(800, 500);
    window.show();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    inspector->setDatabase(m_db.get());

    for (QWidget *w : {static_cast<QWidget *>(inspector->view()),
                       static_cast<QWidget *>(inspector->tableChooser()),
                       static_cast<QWidget *>(inspector->columnChooser())}) {
        w->setFocus();
        QVERIFY(w->hasFocus());
        QTest::keyClick(w, Qt::Key_F, Qt::ControlModifier);
        QVERIFY2(inspector->filterEdit()->hasFocus(), w->metaObject()->className());
    }
    QCOMPARE(windowFinds, 0);
    outside->setFocus();
    QTest::keyClick(outside, Qt::Key_F, Qt::ControlModifier);
    QCOMPARE(windowFinds, 1); // elsewhere the window's own Find still works
    inspector->setDatabase(nullptr);
}

void TestTableInspector::noDatabase()
{
    m_inspector->setDatabase(nullptr);
    QCOMPARE(m_inspector->tableChooser()->count(), 0);
    QCOMPARE(model()->rowCount(), 0);
    QCOMPARE(model()->columnCount(), 0);
    QVERIFY(!m_inspector->filterEdit()->isEnabled());
    QVERIFY(!m_inspector->statusLabel()->text().isEmpty());
    m_inspector->refresh(); // nothing to do
    m_inspector->setDatabase(m_db.get());
    QCOMPARE(m_inspector->currentTable(), QStringLiteral("Terms"));
    QVERIFY(model()->rowCount() > 0);
}

void TestTableInspector::screenshots()
{
    const QString dir = QStringLiteral(SEMA_SCREENSHOT_DIR);
    auto shoot = [&](const QString &name) {
        QApplication::processEvents();
        const QString file = dir + QLatin1Char('/') + name;
        QVERIFY2(m_inspector->grab().save(file), qPrintable(file));
        qInfo("screenshot: %s", qPrintable(file));
    };
    m_inspector->showTable(QStringLiteral("Terms"));
    m_inspector->view()->sortByColumn(columnOf(model(), QStringLiteral("Name")),
                                      Qt::AscendingOrder);
    filter(L("ШКАФ"));
    m_inspector->view()->setCurrentIndex(model()->index(1, 1));
    shoot(QStringLiteral("tableinspector.png"));
    filter({});
    m_inspector->showTable(L(OddTable));
    shoot(QStringLiteral("tableinspector_null.png"));
}

QTEST_MAIN(TestTableInspector)
#include "tst_tableinspector.moc"
