#pragma once

#include "elementref.h"

#include <QWidget>

#include <functional>

class QAbstractItemModel;
class QLabel;
class QLineEdit;
class QModelIndex;
class QSortFilterProxyModel;
class QTimer;
class QTreeView;

namespace sema::ui {

// One list of the navigator: a filter line over a tree of elements. The
// filter matches the bare names (ElementNameRole) as you type, ignoring case
// in Cyrillic and Latin alike, and keeps the headings and parents of what
// matches (recursive filtering).
class NavigatorPage final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(NavigatorPage)

public:
    explicit NavigatorPage(const QString &placeholder, QWidget *parent = nullptr);
    ~NavigatorPage() override;

    // The page does not own the model.
    void setModel(QAbstractItemModel *model);
    QAbstractItemModel *sourceModel() const { return m_source; }
    QSortFilterProxyModel *proxy() const { return m_proxy; }
    QTreeView *view() const { return m_view; }
    QLineEdit *filterEdit() const { return m_filter; }

    // Called with the filter text before it is applied: a lazy model reads
    // what the filter must see (the term tree loads the paths to the matches).
    // It returns a note for the user, or an empty string.
    void setPrepareFilter(std::function<QString(const QString &)> prepare);
    // Applies the filter now, without waiting for the typing pause.
    void applyFilter();

    ElementRef currentElement() const;
    void clearSelection();

Q_SIGNALS:
    void elementActivated(const sema::ui::ElementRef &element);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void onCurrentChanged(const QModelIndex &current);
    void expandMatches(const QModelIndex &parent, int &budget);

    QLineEdit *m_filter;
    QLabel *m_note;
    QTreeView *m_view;
    QSortFilterProxyModel *m_proxy;
    QTimer *m_filterTimer;
    QAbstractItemModel *m_source = nullptr;
    std::function<QString(const QString &)> m_prepare;
};

} // namespace sema::ui
