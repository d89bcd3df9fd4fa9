#include "navigatorpage.h"

#include <QEvent>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QScrollBar>
#include <QSortFilterProxyModel>
#include <QTimer>
#include <QTreeView>
#include <QVBoxLayout>

#include <algorithm>
#include <functional>

namespace sema::ui {

namespace {

// Rows expanded to show what a filter matched: beyond this the user narrows the filter.
constexpr int MaxExpandedRows = 2000;
constexpr int FilterDelayMs = 150;

} // namespace

// The names filter: a row shows when its name contains the text or one below it
// does (recursive filtering); with a set of visible IDs, when its ID is in it.
class NavigatorPage::Proxy final : public QSortFilterProxyModel
{
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;

    void setFilter(const QString &text, std::optional<QSet<Id>> visible)
    {
        m_visible = std::move(visible);
        // Recursion only where the IDs are not known: the set already holds every
        // row above a match.
        setRecursiveFilteringEnabled(!m_visible);
        if (text == m_text) {
            invalidateFilter();
        } else {
            m_text = text;
            setFilterFixedString(text);
        }
    }

protected:
    bool filterAcceptsRow(int row, const QModelIndex &parent) const override
    {
        if (!m_visible || m_text.isEmpty())
            return QSortFilterProxyModel::filterAcceptsRow(row, parent);
        return m_visible->contains(
            sourceModel()->index(row, 0, parent).data(ElementIdRole).toLongLong());
    }

private:
    QString m_text;
    std::optional<QSet<Id>> m_visible;
};

NavigatorPage::NavigatorPage(const QString &placeholder, QWidget *parent)
    : QWidget(parent)
    , m_filter(new QLineEdit(this))
    , m_note(new QLabel(this))
    , m_view(new QTreeView(this))
    , m_proxy(new Proxy(this))
    , m_filterTimer(new QTimer(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 6, 4, 4);
    layout->setSpacing(4);

    m_filter->setPlaceholderText(placeholder);
    m_filter->setClearButtonEnabled(true);
    layout->addWidget(m_filter);

    m_note->setWordWrap(true);
    m_note->setForegroundRole(QPalette::PlaceholderText);
    m_note->hide();
    layout->addWidget(m_note);

    m_proxy->setFilterCaseSensitivity(Qt::CaseInsensitive);
    m_proxy->setFilterRole(ElementNameRole);
    m_proxy->setFilterKeyColumn(0);

    m_view->setModel(m_proxy);
    m_view->setHeaderHidden(true);
    m_view->setUniformRowHeights(true);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setAnimated(false);
    // Long names scroll sideways instead of being cut; the column is never narrower
    // than the view, so a selected row is highlighted across the whole width.
    m_view->header()->setStretchLastSection(false);
    m_view->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_view->viewport()->installEventFilter(this);
    layout->addWidget(m_view, 1);

    m_filterTimer->setSingleShot(true);
    m_filterTimer->setInterval(FilterDelayMs);
    connect(m_filterTimer, &QTimer::timeout, this, &NavigatorPage::applyFilter);
    connect(m_filter, &QLineEdit::textChanged, m_filterTimer, qOverload<>(&QTimer::start));
    // Enter (and Down) in the filter: go to the first match, in the list.
    connect(m_filter, &QLineEdit::returnPressed, this, &NavigatorPage::goToFirstMatch);
    m_filter->installEventFilter(this);
    connect(m_view->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex &current) { onCurrentChanged(current); });

    setFocusProxy(m_view);
}

NavigatorPage::~NavigatorPage() = default;

QSortFilterProxyModel *NavigatorPage::proxy() const
{
    return m_proxy;
}

bool NavigatorPage::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_filter && event->type() == QEvent::KeyPress &&
        static_cast<QKeyEvent *>(event)->key() == Qt::Key_Down) {
        goToFirstMatch();
        return true;
    }
    if (watched == m_view->viewport() && event->type() == QEvent::Resize)
        m_view->header()->setMinimumSectionSize(
            std::max(m_view->viewport()->width(), m_view->header()->defaultSectionSize() / 4));
    return QWidget::eventFilter(watched, event);
}

void NavigatorPage::setModel(QAbstractItemModel *model)
{
    m_source = model;
    m_proxy->setSourceModel(model);
    m_filter->clear();
    m_filterTimer->stop();
    m_note->hide();
    // Open the top level: the root term, the headings of grouped lists.
    if (model && m_proxy->rowCount() <= 12)
        for (int r = 0; r < m_proxy->rowCount(); ++r)
            m_view->expand(m_proxy->index(r, 0));
}

void NavigatorPage::setPrepareFilter(std::function<FilterPlan(const QString &)> prepare)
{
    m_prepare = std::move(prepare);
}

void NavigatorPage::applyFilter()
{
    m_filterTimer->stop();
    const QString text = m_filter->text().trimmed();
    m_applied = text;
    FilterPlan plan = m_prepare && !text.isEmpty() ? m_prepare(text) : FilterPlan{};
    m_note->setText(plan.note);
    m_note->setVisible(!plan.note.isEmpty());
    m_proxy->setFilter(text, std::move(plan.visible));
    if (text.isEmpty()) {
        m_view->collapseAll();
        if (m_proxy->rowCount() <= 12)
            for (int r = 0; r < m_proxy->rowCount(); ++r)
                m_view->expand(m_proxy->index(r, 0));
    } else {
        int budget = MaxExpandedRows;
        expandMatches({}, budget);
    }
    const QModelIndex current = m_view->currentIndex();
    if (current.isValid())
        m_view->scrollTo(current);
}

void NavigatorPage::goToFirstMatch()
{
    if (m_filterTimer->isActive() || m_filter->text().trimmed() != m_applied)
        applyFilter();
    const QString text = m_filter->text().trimmed();
    // The current row stays when it is still shown and matches; otherwise the first
    // row in the list whose name matches (headings and parents above it do not).
    const auto matches = [&](const QModelIndex &i) {
        return i.isValid() && i.data(ElementKindRole).toInt() != int(ElementKind::None) &&
               i.data(ElementNameRole).toString().contains(text, Qt::CaseInsensitive);
    };
    QModelIndex target = m_view->currentIndex();
    if (!matches(target)) {
        target = {};
        for (QModelIndex i = m_proxy->index(0, 0); i.isValid() && !target.isValid();
             i = m_view->indexBelow(i))
            if (matches(i))
                target = i;
    }
    if (!target.isValid())
        target = m_proxy->index(0, 0);
    m_view->setFocus(Qt::ShortcutFocusReason);
    if (target.isValid()) {
        m_view->setCurrentIndex(target);
        m_view->scrollTo(target);
    }
}

void NavigatorPage::expandMatches(const QModelIndex &parent, int &budget)
{
    // Only rows the filter kept that have kept children are opened: expanding an
    // unread row would read it, and its children are not matches anyway.
    const int rows = m_proxy->rowCount(parent);
    for (int r = 0; r < rows && budget > 0; ++r) {
        const QModelIndex i = m_proxy->index(r, 0, parent);
        if (m_proxy->rowCount(i) > 0) {
            m_view->expand(i);
            --budget;
            expandMatches(i, budget);
        }
    }
}

void NavigatorPage::onCurrentChanged(const QModelIndex &current)
{
    if (m_restoring)
        return;
    Q_EMIT elementActivated(
        current.isValid()
            ? ElementRef{static_cast<ElementKind>(current.data(ElementKindRole).toInt()),
                         current.data(ElementIdRole).toLongLong()}
            : ElementRef{});
}

ElementRef NavigatorPage::currentElement() const
{
    const QModelIndex current = m_view->currentIndex();
    if (!current.isValid())
        return {};
    return {static_cast<ElementKind>(current.data(ElementKindRole).toInt()),
            current.data(ElementIdRole).toLongLong()};
}

bool NavigatorPage::selectElement(const ElementRef &element, bool quietly)
{
    const QModelIndex i = findElement({}, element);
    if (!i.isValid())
        return false;
    m_restoring = quietly;
    m_view->setCurrentIndex(i);
    m_restoring = false;
    m_view->scrollTo(i);
    return true;
}

QModelIndex NavigatorPage::findElement(const QModelIndex &parent, const ElementRef &element) const
{
    // Only rows already read: a lazy tree is asked to read the path first.
    for (int r = 0; r < m_proxy->rowCount(parent); ++r) {
        const QModelIndex i = m_proxy->index(r, 0, parent);
        if (i.data(ElementKindRole).toInt() == int(element.kind) &&
            i.data(ElementIdRole).toLongLong() == element.id)
            return i;
        if (const QModelIndex below = findElement(i, element); below.isValid())
            return below;
    }
    return {};
}

QList<ElementRef> NavigatorPage::pathOf(QModelIndex index) const
{
    QList<ElementRef> path;
    for (; index.isValid(); index = index.parent()) {
        const auto kind = static_cast<ElementKind>(index.data(ElementKindRole).toInt());
        path.prepend(kind == ElementKind::None
                         ? ElementRef{kind, index.row()}
                         : ElementRef{kind, index.data(ElementIdRole).toLongLong()});
    }
    return path;
}

QModelIndex NavigatorPage::indexAt(const QList<ElementRef> &path)
{
    QModelIndex at;
    for (const ElementRef &step : path) {
        if (m_proxy->canFetchMore(at))
            m_proxy->fetchMore(at);
        QModelIndex next;
        for (int r = 0; r < m_proxy->rowCount(at) && !next.isValid(); ++r) {
            const QModelIndex i = m_proxy->index(r, 0, at);
            const auto kind = static_cast<ElementKind>(i.data(ElementKindRole).toInt());
            if (kind == step.kind &&
                (kind == ElementKind::None ? r == step.id
                                           : i.data(ElementIdRole).toLongLong() == step.id))
                next = i;
        }
        if (!next.isValid())
            return {};
        at = next;
    }
    return at;
}

NavigatorPage::ViewState NavigatorPage::saveState() const
{
    ViewState state;
    state.current = pathOf(m_view->currentIndex());
    state.scroll = m_view->verticalScrollBar()->value();
    const std::function<void(const QModelIndex &)> walk = [&](const QModelIndex &parent) {
        for (int r = 0; r < m_proxy->rowCount(parent); ++r) {
            const QModelIndex i = m_proxy->index(r, 0, parent);
            if (m_view->isExpanded(i)) {
                state.expanded << pathOf(i);
                walk(i);
            }
        }
    };
    walk({});
    return state;
}

bool NavigatorPage::restoreState(const ViewState &state, bool fallBack)
{
    for (const QList<ElementRef> &path : state.expanded)
        if (const QModelIndex i = indexAt(path); i.isValid())
            m_view->expand(i);
    m_view->verticalScrollBar()->setValue(state.scroll);
    QList<ElementRef> current = state.current;
    QModelIndex i = current.isEmpty() ? QModelIndex() : indexAt(current);
    const bool exact = i.isValid() || current.isEmpty();
    if (!exact && fallBack)
        while (!current.isEmpty() && !(i = indexAt(current)).isValid())
            current.removeLast();
    if (i.isValid()) {
        // The same element stays current: the editor need not hear of it.
        m_restoring = exact;
        m_view->setCurrentIndex(i);
        m_restoring = false;
    }
    return exact;
}

void NavigatorPage::clearSelection(bool quietly)
{
    m_restoring = quietly;
    m_view->selectionModel()->clearCurrentIndex();
    m_view->clearSelection();
    m_restoring = false;
}

} // namespace sema::ui
