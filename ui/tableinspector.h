#pragma once

#include <QStringList>
#include <QVariantList>
#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QSqlQueryModel;
class QTableView;
class QTimer;

namespace sema {
class Database;
}

namespace sema::ui {

class RawTableProxy;

// The raw tables inspector: the robot's tables exactly as stored, read-only,
// through QtSql on the core's connection. The expert's view of what the robot
// will read; it never writes. One table at a time, filtered and sorted in SQL
// (prepared statements, bound values), fetched lazily so that a 1M-row table
// opens at once. The filter finds a text anywhere in a value in any case,
// Cyrillic too (SQLite's LIKE folds ASCII only; see tableinspector.cpp), or with
// a leading = a whole value through the index; Ctrl+F inside focuses it.
class TableInspector final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(TableInspector)

public:
    // The view's model answers this role with true for an SQL NULL, which it
    // displays as a greyed, italic "NULL" (an empty string stays empty).
    static constexpr int IsNullRole = Qt::UserRole + 1;
    // The table chooser's items: the table's name (also its currentData()) and row count.
    static constexpr int TableNameRole = Qt::UserRole;
    static constexpr int RowCountRole = Qt::UserRole + 2;

    explicit TableInspector(QWidget *parent = nullptr);
    ~TableInspector() override;

    // The database to inspect; nullptr empties the inspector. It must be set to
    // nullptr (or another database) before the database is destroyed: the view's
    // query lives on its connection.
    void setDatabase(const sema::Database *db);
    const sema::Database *database() const { return m_db; }
    // Reads the tables again after the model changed: the list and its counts,
    // the columns and the rows, keeping the table, column, filter, sort and,
    // where it still exists, the scroll position and the current cell.
    void refresh();
    // Shows a table of the file by its name; a name the file lacks does nothing.
    void showTable(const QString &table);
    QString currentTable() const { return m_table; }
    // Applies the filter now (the edit applies it by itself after a short pause).
    void applyFilter();

    // The rows that match the filter (COUNT(*) with the same WHERE), -1 on an error.
    qint64 matchingRows() const { return m_matching; }
    // The SQL of the shown rows, with ? for the bound values.
    QString currentSql() const { return m_sql; }

    QComboBox *tableChooser() const { return m_tables; }
    QComboBox *columnChooser() const { return m_columns; }
    QLineEdit *filterEdit() const { return m_filter; }
    QTableView *view() const { return m_view; }
    QLabel *statusLabel() const { return m_status; }

protected:
    bool event(QEvent *event) override;
    void hideEvent(QHideEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    struct Position
    {
        int top = -1; // the first visible row
        int row = -1; // the current cell
        int column = -1;
        int horizontal = 0;
    };
    struct Where
    {
        QString sql; // empty: every row
        QVariantList values;
    };
    void dropQuery();
    void fillTables();
    void fillColumns();
    void tableChosen();
    void sortRequested(int column, Qt::SortOrder order);
    void runQuery(const Position &keep);
    Position position() const;
    void restore(const Position &keep);
    void releaseRows();
    Where where() const;
    qint64 count(const QString &table, const Where &w, QString *error) const;
    void showStatus(const QString &error);

    const sema::Database *m_db = nullptr;
    QString m_table;
    QStringList m_tableColumns;
    QString m_sortColumn; // empty: the file's order
    Qt::SortOrder m_sortOrder = Qt::AscendingOrder;
    qint64 m_matching = 0;
    qint64 m_total = 0;
    QString m_sql;
    bool m_updating = false;
    bool m_released = false; // hidden: the rows are read when shown, from m_saved
    bool m_fitColumns = false;
    Position m_saved;
    QList<int> m_widths; // of the columns, kept across queries of one table

    QComboBox *m_tables;
    QComboBox *m_columns;
    QLineEdit *m_filter;
    QTableView *m_view;
    QLabel *m_status;
    QTimer *m_filterTimer;
    QSqlQueryModel *m_source;
    RawTableProxy *m_proxy;
};

} // namespace sema::ui
