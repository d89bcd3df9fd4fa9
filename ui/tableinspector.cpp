#include "tableinspector.h"

#include "store/database.h"
#include "store/schema.h"

#include <QComboBox>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QHideEvent>
#include <QIdentityProxyModel>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPalette>
#include <QScopedValueRollback>
#include <QScrollBar>
#include <QSqlDriver>
#include <QSqlError>
#include <QSqlQuery>
#include <QSqlQueryModel>
#include <QSqlRecord>
#include <QTableView>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <functional>

namespace sema::ui {

namespace {

// Table and column names come only from the file's own schema, never from what
// the user types, and are quoted the standard way (SQLite and PostgreSQL alike),
// so a name with a quote, a dot or a space still names exactly one table.
QString quoted(const QString &identifier)
{
    QString s = identifier;
    s.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + s + QLatin1Char('"');
}

// "Contains, in any case" on SQLite without registering a function (the native
// handle belongs to core/store): SQLite's LIKE and lower() fold ASCII only, and
// filtering a 1M-row table on the Qt side is out of the question. GLOB is
// case-sensitive but reads UTF-8 character classes, so every letter becomes the
// class of its case forms ("Шк" -> "*[шШ][кК]*") and GLOB's own wildcards become
// one-character classes. The pattern is a bound value: the text never becomes SQL.
QString caseInsensitiveGlob(const QString &text)
{
    QString out = QStringLiteral("*");
    for (const uint code : text.toUcs4()) {
        const char32_t c = code;
        QList<char32_t> forms{c};
        for (char32_t f :
             {QChar::toLower(c), QChar::toUpper(c), QChar::toTitleCase(c), QChar::toCaseFolded(c)})
            if (!forms.contains(f))
                forms << f;
        if (forms.size() == 1 && c != U'*' && c != U'?' && c != U'[') {
            out += QString::fromUcs4(&c, 1);
            continue;
        }
        out += QLatin1Char('[');
        for (char32_t f : std::as_const(forms))
            out += QString::fromUcs4(&f, 1);
        out += QLatin1Char(']');
    }
    return out + QLatin1Char('*');
}

// The same for a server (PostgreSQL's ILIKE folds Unicode): LIKE's wildcards escaped.
QString likePattern(const QString &text)
{
    QString s = text;
    s.replace(QLatin1Char('\\'), QStringLiteral("\\\\"))
        .replace(QLatin1Char('%'), QStringLiteral("\\%"))
        .replace(QLatin1Char('_'), QStringLiteral("\\_"));
    return QLatin1Char('%') + s + QLatin1Char('%');
}

QString itemText(const QString &table, qint64 rows)
{
    return QStringLiteral("%1 (%2)").arg(table,
                                         rows < 0 ? QStringLiteral("?") : QLocale().toString(rows));
}

} // namespace

// The rows as stored: a value shows as its own text (an ID is "1234", not the
// locale's "1,234"), an SQL NULL as a greyed "NULL" unlike an empty string, and
// nothing is editable. Sorting is asked of the inspector, which sorts in SQL.
class RawTableProxy final : public QIdentityProxyModel
{
public:
    using QIdentityProxyModel::QIdentityProxyModel;
    std::function<void(int, Qt::SortOrder)> sortHandler;

    Qt::ItemFlags flags(const QModelIndex &index) const override
    {
        return QIdentityProxyModel::flags(index) & ~Qt::ItemIsEditable;
    }
    bool setData(const QModelIndex &, const QVariant &, int) override { return false; }
    void sort(int column, Qt::SortOrder order) override
    {
        if (sortHandler)
            sortHandler(column, order);
    }
    QVariant data(const QModelIndex &index, int role) const override;
};

QVariant RawTableProxy::data(const QModelIndex &index, int role) const
{
    if (!index.isValid())
        return {};
    if (role != Qt::DisplayRole && role != Qt::EditRole && role != Qt::ToolTipRole &&
        role != Qt::ForegroundRole && role != Qt::FontRole && role != Qt::TextAlignmentRole &&
        role != TableInspector::IsNullRole)
        return QIdentityProxyModel::data(index, role);
    // QSqlQueryModel answers Display and Edit only; every other role derives from the value.
    const QVariant v = QIdentityProxyModel::data(index, Qt::DisplayRole);
    const bool isNull = v.isNull();
    const bool isBlob = v.typeId() == QMetaType::QByteArray;
    const bool isNumber = v.typeId() == QMetaType::LongLong || v.typeId() == QMetaType::Double ||
                          v.typeId() == QMetaType::Int;
    switch (role) {
    case TableInspector::IsNullRole:
        return isNull;
    case Qt::EditRole:
        return v;
    case Qt::DisplayRole:
        if (isNull)
            return TableInspector::tr("NULL", "an SQL NULL in a table cell");
        if (isBlob)
            return TableInspector::tr("BLOB, %n byte(s)", nullptr, int(v.toByteArray().size()));
        return v.toString();
    case Qt::ToolTipRole:
        if (isNull)
            return TableInspector::tr("NULL: no value (unlike an empty text)");
        // Long texts are cut in the cell; the tooltip has them whole.
        return !isBlob && v.toString().size() > 32 ? QVariant(v.toString()) : QVariant();
    case Qt::ForegroundRole:
        return isNull ? QVariant(QGuiApplication::palette().color(QPalette::PlaceholderText))
                      : QVariant();
    case Qt::FontRole:
        if (isNull) {
            QFont italic = QGuiApplication::font();
            italic.setItalic(true);
            return italic;
        }
        return {};
    case Qt::TextAlignmentRole:
        return isNumber ? QVariant(int(Qt::AlignRight | Qt::AlignVCenter)) : QVariant();
    }
    return {};
}

TableInspector::TableInspector(QWidget *parent)
    : QWidget(parent)
    , m_tables(new QComboBox(this))
    , m_columns(new QComboBox(this))
    , m_filter(new QLineEdit(this))
    , m_view(new QTableView(this))
    , m_status(new QLabel(this))
    , m_filterTimer(new QTimer(this))
    , m_source(new QSqlQueryModel(this))
    , m_proxy(new RawTableProxy(this))
{
    auto *layout = new QVBoxLayout(this);
    auto *bar = new QHBoxLayout;
    auto *tableLabel = new QLabel(tr("&Table:"), this);
    tableLabel->setBuddy(m_tables);
    auto *columnLabel = new QLabel(tr("C&olumn:"), this);
    columnLabel->setBuddy(m_columns);
    m_tables->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    m_tables->setToolTip(tr("The tables of the file with their row counts: the robot's "
                            "tables first, then any others"));
    m_columns->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    m_filter->setClearButtonEnabled(true);
    m_filter->setPlaceholderText(tr("Filter: contains, any case; =value for an exact match"));
    m_filter->setToolTip(tr("Shows the rows whose chosen column (or any column) contains the "
                            "text, ignoring case. Start with = to match a whole value, e.g. =12 "
                            "for an ID. NULL has no text and never matches. (Ctrl+F)"));
    auto *reload = new QToolButton(this);
    reload->setText(tr("Refresh"));
    reload->setToolTip(tr("Read the tables again"));
    bar->addWidget(tableLabel);
    bar->addWidget(m_tables);
    bar->addSpacing(8);
    bar->addWidget(columnLabel);
    bar->addWidget(m_columns);
    bar->addWidget(m_filter, 1);
    bar->addWidget(reload);
    layout->addLayout(bar);
    layout->addWidget(m_view, 1);
    layout->addWidget(m_status);

    m_proxy->setSourceModel(m_source);
    m_proxy->sortHandler = [this](int column, Qt::SortOrder order) {
        sortRequested(column, order);
    };
    m_view->setModel(m_proxy);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setAlternatingRowColors(true);
    m_view->setWordWrap(false);
    // Fixed row heights: the view never measures a million rows.
    m_view->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_view->verticalHeader()->setDefaultSectionSize(m_view->fontMetrics().height() + 6);
    QHeaderView *header = m_view->horizontalHeader();
    header->setHighlightSections(false);
    header->setStretchLastSection(true);
    // Ascending, descending, then the file's own order again.
    header->setSortIndicatorClearable(true);
    header->setSortIndicator(-1, Qt::AscendingOrder);
    {
        const QScopedValueRollback guard(m_updating, true);
        m_view->setSortingEnabled(true); // sorts by the indicator at once: nothing to sort yet
    }
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);

    m_filterTimer->setSingleShot(true);
    m_filterTimer->setInterval(200);
    connect(m_filterTimer, &QTimer::timeout, this, &TableInspector::applyFilter);
    connect(m_filter, &QLineEdit::textChanged, this, [this] {
        if (!m_updating)
            m_filterTimer->start();
    });
    connect(m_filter, &QLineEdit::returnPressed, this, &TableInspector::applyFilter);
    connect(m_tables, &QComboBox::currentIndexChanged, this, &TableInspector::tableChosen);
    connect(m_columns, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_updating && !m_filter->text().isEmpty())
            applyFilter();
    });
    connect(reload, &QToolButton::clicked, this, &TableInspector::refresh);
    setDatabase(nullptr);
}

TableInspector::~TableInspector() = default;

void TableInspector::setDatabase(const sema::Database *db)
{
    m_filterTimer->stop();
    dropQuery();
    m_db = db;
    m_released = false;
    m_tables->setEnabled(db != nullptr);
    m_columns->setEnabled(db != nullptr);
    m_filter->setEnabled(db != nullptr);
    fillTables(); // keeps the table shown before when the new file has it
    m_table.clear();
    tableChosen();
}

void TableInspector::showTable(const QString &table)
{
    const int i = m_tables->findData(table, TableNameRole);
    if (i >= 0 && i != m_tables->currentIndex())
        m_tables->setCurrentIndex(i); // tableChosen() follows
}

void TableInspector::applyFilter()
{
    m_filterTimer->stop();
    runQuery({});
}

void TableInspector::refresh()
{
    if (!m_db)
        return;
    const Position keep = m_released ? m_saved : position();
    // The old statement goes first: while it is half read, its read transaction
    // would show every new query (and the counts) the old snapshot.
    releaseRows();
    const QString table = m_table;
    fillTables();
    if (m_tables->currentData(TableNameRole).toString() != table) {
        tableChosen(); // the table is gone
        return;
    }
    fillColumns();
    if (!m_tableColumns.contains(m_sortColumn))
        m_sortColumn.clear();
    {
        const QScopedValueRollback guard(m_updating, true);
        m_view->horizontalHeader()->setSortIndicator(
            m_sortColumn.isEmpty() ? -1 : int(m_tableColumns.indexOf(m_sortColumn)), m_sortOrder);
    }
    runQuery(keep);
}

void TableInspector::fillTables()
{
    const QScopedValueRollback guard(m_updating, true);
    m_tables->clear();
    if (!m_db)
        return;
    // Not QSqlDatabase::tables(): on a server it lists every schema's tables.
    QStringList others = m_db->storedTableNames();
    QStringList robot;
    for (const schema::Table &t : schema::tables()) {
        const auto it = std::find_if(others.begin(), others.end(), [&](const QString &name) {
            return name.compare(t.name, Qt::CaseInsensitive) == 0; // SQLite's names ignore case
        });
        if (it != others.end()) {
            robot << *it;
            others.erase(it);
        }
    }
    std::sort(others.begin(), others.end(), [](const QString &a, const QString &b) {
        return a.compare(b, Qt::CaseInsensitive) < 0;
    });
    auto add = [&](const QString &name) {
        QString error;
        const qint64 rows = count(name, {}, &error);
        m_tables->addItem(itemText(name, rows));
        m_tables->setItemData(m_tables->count() - 1, name, TableNameRole);
        m_tables->setItemData(m_tables->count() - 1, rows, RowCountRole);
    };
    for (const QString &name : std::as_const(robot))
        add(name);
    if (!robot.isEmpty() && !others.isEmpty())
        m_tables->insertSeparator(m_tables->count());
    for (const QString &name : std::as_const(others))
        add(name);
    const int i = m_tables->findData(m_table, TableNameRole);
    m_tables->setCurrentIndex(i >= 0 ? i : 0);
}

void TableInspector::fillColumns()
{
    const QScopedValueRollback guard(m_updating, true);
    const QString chosen = m_columns->currentData().toString();
    m_columns->clear();
    m_tableColumns.clear();
    m_columns->addItem(tr("All columns"), QString());
    if (!m_db || m_table.isEmpty())
        return;
    // The columns as the query will return them, in the file's order.
    QSqlQuery q(m_db->sql());
    if (q.exec(QStringLiteral("SELECT * FROM %1 WHERE 1 = 0").arg(quoted(m_table)))) {
        const QSqlRecord record = q.record();
        for (int i = 0; i < record.count(); ++i)
            m_tableColumns << record.fieldName(i);
    }
    for (const QString &c : std::as_const(m_tableColumns))
        m_columns->addItem(c, c);
    const int i = chosen.isEmpty() ? 0 : m_columns->findData(chosen);
    m_columns->setCurrentIndex(std::max(i, 0));
}

void TableInspector::tableChosen()
{
    if (m_updating)
        return;
    m_table = m_tables->currentData(TableNameRole).toString();
    m_sortColumn.clear();
    m_sortOrder = Qt::AscendingOrder;
    {
        const QScopedValueRollback guard(m_updating, true);
        m_view->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);
    }
    fillColumns();
    m_fitColumns = true;
    runQuery({});
}

void TableInspector::sortRequested(int column, Qt::SortOrder order)
{
    if (m_updating)
        return;
    const QString name = column >= 0 ? m_tableColumns.value(column) : QString();
    if (name == m_sortColumn && (name.isEmpty() || order == m_sortOrder))
        return;
    m_sortColumn = name;
    m_sortOrder = order;
    runQuery({});
}

TableInspector::Where TableInspector::where() const
{
    const QString text = m_filter->text();
    if (!m_db || text.isEmpty())
        return {};
    const QString chosen = m_columns->currentData().toString();
    const QStringList columns = chosen.isEmpty() ? m_tableColumns : QStringList{chosen};
    const bool sqlite = m_db->sql().driver()->dbmsType() == QSqlDriver::SQLite;
    Where w;
    QStringList terms;
    if (text.startsWith(QLatin1Char('='))) {
        // A whole value: "=12" finds ID 12 and not 112, through the table's index. A
        // column with no declared type (a file from elsewhere) may hold 12 or '12', so
        // a number is asked both ways.
        const QString value = text.mid(1).trimmed();
        bool isNumber = false;
        const qlonglong number = value.toLongLong(&isNumber);
        for (const QString &c : columns) {
            if (sqlite && isNumber) {
                terms << quoted(c) + QStringLiteral(" IN (?, ?)");
                w.values << number << value;
            } else {
                terms << (sqlite ? quoted(c) : QStringLiteral("CAST(%1 AS TEXT)").arg(quoted(c))) +
                             QStringLiteral(" = ?");
                w.values << value;
            }
        }
    } else {
        const QString pattern = sqlite ? caseInsensitiveGlob(text) : likePattern(text);
        for (const QString &c : columns) {
            terms << (sqlite ? quoted(c) + QStringLiteral(" GLOB ?")
                             // The database's own collation: Sema's columns compare as "C",
                             // whose ILIKE folds ASCII only.
                             : QStringLiteral(
                                   "CAST(%1 AS TEXT) COLLATE \"default\" ILIKE ? ESCAPE '\\'")
                                   .arg(quoted(c)));
            w.values << pattern;
        }
    }
    if (!terms.isEmpty())
        w.sql = QLatin1Char('(') + terms.join(QStringLiteral(" OR ")) + QLatin1Char(')');
    return w;
}

qint64 TableInspector::count(const QString &table, const Where &w, QString *error) const
{
    QSqlQuery q(m_db->sql());
    q.setForwardOnly(true);
    QString sql = QStringLiteral("SELECT COUNT(*) FROM ") + quoted(table);
    if (!w.sql.isEmpty())
        sql += QStringLiteral(" WHERE ") + w.sql;
    bool ok = q.prepare(sql);
    for (const QVariant &v : w.values)
        q.addBindValue(v);
    ok = ok && q.exec() && q.next();
    if (!ok) {
        *error = q.lastError().text();
        return -1;
    }
    return q.value(0).toLongLong();
}

TableInspector::Position TableInspector::position() const
{
    Position p;
    if (m_source->rowCount() == 0)
        return p;
    p.top = m_view->rowAt(0);
    p.row = m_view->currentIndex().row();
    p.column = m_view->currentIndex().column();
    p.horizontal = m_view->horizontalScrollBar()->value();
    return p;
}

void TableInspector::runQuery(const Position &keep)
{
    releaseRows(); // before anything else reads: see refresh()
    m_sql.clear();
    m_matching = m_total = 0;
    if (!m_db || m_table.isEmpty()) {
        m_released = false;
        showStatus({});
        return;
    }
    const Where w = where();
    QString sql = QStringLiteral("SELECT * FROM ") + quoted(m_table);
    if (!w.sql.isEmpty())
        sql += QStringLiteral(" WHERE ") + w.sql;
    if (!m_sortColumn.isEmpty())
        sql +=
            QStringLiteral(" ORDER BY ") + quoted(m_sortColumn) +
            (m_sortOrder == Qt::DescendingOrder ? QStringLiteral(" DESC") : QStringLiteral(" ASC"));
    m_sql = sql;
    QString error;
    m_matching = count(m_table, w, &error);
    m_total = w.sql.isEmpty() ? m_matching : count(m_table, {}, &error);
    if (const int i = m_tables->currentIndex(); i >= 0 && m_total >= 0) {
        m_tables->setItemText(i, itemText(m_table, m_total));
        m_tables->setItemData(i, m_total, RowCountRole);
    }
    if (!error.isEmpty()) {
        showStatus(error);
        return;
    }
    // A half-read query holds a read transaction on the core's connection (in a
    // rollback-journal file nobody else can write meanwhile), so a hidden inspector
    // only counts; it reads the rows when it is shown.
    if (!isVisible()) {
        m_released = true;
        m_saved = keep;
        showStatus({});
        return;
    }
    m_released = false;
    QSqlQuery q(m_db->sql());
    bool ok = q.prepare(sql);
    for (const QVariant &v : w.values)
        q.addBindValue(v);
    if (!ok || !q.exec()) {
        m_matching = -1;
        showStatus(q.lastError().text());
        return;
    }
    // QSqlQueryModel reads the first rows now and more as the view scrolls down.
    m_source->setQuery(std::move(q));
    if (m_fitColumns && (m_source->rowCount() > 0 || w.sql.isEmpty())) {
        // A new table: its columns as wide as the first rows need, within reason.
        m_fitColumns = false;
        m_view->resizeColumnsToContents();
        const int widest = std::max(160, m_view->width() / 3);
        for (int c = 0; c < m_source->columnCount(); ++c)
            m_view->setColumnWidth(c, std::min(m_view->columnWidth(c), widest));
    } else if (!m_fitColumns && m_widths.size() == m_source->columnCount()) {
        for (int c = 0; c < m_widths.size(); ++c)
            m_view->setColumnWidth(c, m_widths[c]);
    }
    restore(keep);
    showStatus({});
}

void TableInspector::releaseRows()
{
    // An empty model has no columns, and the header forgets their widths with them:
    // the next query of the same table gets the user's widths back.
    if (m_source->columnCount() > 0) {
        m_widths.clear();
        for (int c = 0; c < m_source->columnCount(); ++c)
            m_widths << m_view->columnWidth(c);
    }
    dropQuery();
}

void TableInspector::dropQuery()
{
    // QSqlQueryModel::clear() keeps a query made by the connection's driver, and a later
    // clear() calls that driver even after the connection is gone (a closed model): the
    // model gets a query that belongs to no connection instead.
    m_source->setQuery(QSqlQuery(QSqlDatabase()));
}

void TableInspector::restore(const Position &keep)
{
    if (keep.top < 0 && keep.row < 0)
        return;
    // Enough rows read to fill the view from the old top row down.
    const int page =
        m_view->viewport()->height() / std::max(1, m_view->verticalHeader()->defaultSectionSize());
    const int needed = std::max(keep.top + page, keep.row);
    while (needed >= m_source->rowCount() && m_source->canFetchMore())
        m_source->fetchMore();
    m_view->doItemsLayout(); // the scroll range follows the rows read so far
    const int rows = m_proxy->rowCount();
    if (keep.row >= 0 && keep.row < rows && keep.column < m_proxy->columnCount())
        m_view->selectionModel()->setCurrentIndex(m_proxy->index(keep.row, keep.column),
                                                  QItemSelectionModel::ClearAndSelect);
    if (keep.top >= 0 && keep.top < rows)
        m_view->scrollTo(m_proxy->index(keep.top, 0), QAbstractItemView::PositionAtTop);
    m_view->horizontalScrollBar()->setValue(keep.horizontal);
}

void TableInspector::showStatus(const QString &error)
{
    QString text;
    if (!error.isEmpty())
        text = tr("Cannot read %1: %2").arg(m_table, error);
    else if (!m_db)
        text = tr("No model is open.");
    else if (m_table.isEmpty())
        text = tr("The file has no tables.");
    else if (m_filter->text().isEmpty())
        text = tr("%Ln row(s)", nullptr, int(m_total));
    else
        text = tr("%Ln row(s) of %1", nullptr, int(m_matching)).arg(QLocale().toString(m_total));
    m_status->setText(text);
    m_status->setToolTip(m_sql);
}

bool TableInspector::event(QEvent *event)
{
    // Ctrl+F inside the inspector focuses its filter. A QShortcut with
    // Qt::WidgetWithChildrenShortcut would be ambiguous with the main window's own
    // Ctrl+F (Find in Navigator), and Qt fires neither of two ambiguous shortcuts.
    // Claiming the key here, before shortcuts are matched, leaves the window's one
    // working everywhere else; acting here rather than on the key press that follows
    // works from any child, even a combo box that takes every key press for itself.
    if (event->type() == QEvent::ShortcutOverride &&
        static_cast<QKeyEvent *>(event)->matches(QKeySequence::Find)) {
        event->accept();
        m_filter->setFocus(Qt::ShortcutFocusReason);
        m_filter->selectAll();
        return true;
    }
    return QWidget::event(event);
}

void TableInspector::hideEvent(QHideEvent *event)
{
    QWidget::hideEvent(event);
    // A minimised window comes back as it was; a hidden dock or tab lets its
    // half-read query go (see runQuery) and reads it again when shown.
    if (!event->spontaneous() && m_source->canFetchMore()) {
        m_saved = position();
        releaseRows();
        m_released = true;
    }
}

void TableInspector::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    if (m_released)
        runQuery(m_saved);
}

} // namespace sema::ui
