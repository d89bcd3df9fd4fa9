#pragma once

#include "elementref.h"
#include "model/types.h"

#include <QSet>
#include <QWidget>

#include <functional>
#include <optional>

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
    QSortFilterProxyModel *proxy() const;
    QTreeView *view() const { return m_view; }
    QLineEdit *filterEdit() const { return m_filter; }

    // What a page's own filter prepared for a text: a note for the user (or
    // empty), and the IDs of the rows to show when it knows them (the matches and
    // everything above them), which the proxy then looks up instead of matching
    // every row's name.
    struct FilterPlan
    {
        QString note;
        std::optional<QSet<Id>> visible;
    };
    // Called with the filter text before it is applied: a lazy model reads
    // what the filter must see (the term tree loads the paths to the matches).
    void setPrepareFilter(std::function<FilterPlan(const QString &)> prepare);
    // Applies the filter now, without waiting for the typing pause.
    void applyFilter();
    // Enter or Down in the filter: applies it, makes the first match current (or
    // keeps the current row if it matches) and moves the focus to the list.
    void goToFirstMatch();

    ElementRef currentElement() const;
    // No row current; quietly: the editor is not told (it keeps its element).
    void clearSelection(bool quietly = false);
    // Makes the first row showing the element current; false when no row shows it
    // (a lazy model must have read the row first).
    bool selectElement(const ElementRef &element, bool quietly = false);

    // What the user sees of the list, kept across a rebuild of its model after an edit.
    struct ViewState
    {
        QList<QList<ElementRef>> expanded; // paths from the top, headings by row
        QList<ElementRef> current;
        int scroll = 0;
    };
    ViewState saveState() const;
    // Returns false when the current row is not where it was (the element moved or
    // went away); with fallBack, the nearest surviving parent is made current then.
    bool restoreState(const ViewState &state, bool fallBack = true);

Q_SIGNALS:
    void elementActivated(const sema::ui::ElementRef &element);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void onCurrentChanged(const QModelIndex &current);
    QList<ElementRef> pathOf(QModelIndex index) const;
    // The row at the end of the path, reading lazy rows on the way; invalid when gone.
    QModelIndex indexAt(const QList<ElementRef> &path);
    QModelIndex findElement(const QModelIndex &parent, const ElementRef &element) const;
    void expandMatches(const QModelIndex &parent, int &budget);

    QLineEdit *m_filter;
    QLabel *m_note;
    QTreeView *m_view;
    class Proxy;
    Proxy *m_proxy;
    QTimer *m_filterTimer;
    QAbstractItemModel *m_source = nullptr;
    std::function<FilterPlan(const QString &)> m_prepare;
    bool m_restoring = false;
    QString m_applied; // the filter text last applied
};

} // namespace sema::ui
