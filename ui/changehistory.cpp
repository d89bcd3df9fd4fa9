#include "changehistory.h"

#include "document.h"
#include "model/history.h"
#include "model/model.h"
#include "store/database.h"

#include <QAction>
#include <QCheckBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QShowEvent>
#include <QStandardItemModel>
#include <QToolButton>
#include <QTreeView>
#include <QVBoxLayout>

namespace sema::ui {

ChangeHistoryWidget::ChangeHistoryWidget(QWidget *parent)
    : QWidget(parent)
    , m_elementOnly(new QCheckBox(this))
    , m_summary(new QLabel(this))
    , m_revertAction(new QAction(this))
    , m_revertButton(new QToolButton(this))
    , m_view(new QTreeView(this))
    , m_model(new QStandardItemModel(0, ColumnCount, this))
{
    m_elementOnly->setObjectName(QStringLiteral("historyElementOnly"));
    m_summary->setObjectName(QStringLiteral("historySummary"));
    m_view->setObjectName(QStringLiteral("historyView"));
    m_revertAction->setObjectName(QStringLiteral("revertChange"));
    m_revertButton->setDefaultAction(m_revertAction);
    m_revertButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
    m_view->setModel(m_model);
    m_view->setRootIsDecorated(false);
    m_view->setUniformRowHeights(true);
    m_view->setAlternatingRowColors(true);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setContextMenuPolicy(Qt::ActionsContextMenu);
    m_view->addAction(m_revertAction);
    m_view->header()->setStretchLastSection(false);
    m_view->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_view->header()->setSectionResizeMode(WhatColumn, QHeaderView::Stretch);

    auto *bar = new QHBoxLayout;
    bar->addWidget(m_elementOnly);
    bar->addWidget(m_summary, 1);
    bar->addWidget(m_revertButton);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(bar);
    layout->addWidget(m_view);

    connect(m_elementOnly, &QCheckBox::toggled, this, &ChangeHistoryWidget::refresh);
    connect(m_view->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &ChangeHistoryWidget::updateActions);
    connect(m_revertAction, &QAction::triggered, this, [this] {
        if (const qint64 entry = selectedEntry())
            Q_EMIT revertRequested(entry);
    });
    retranslate();
    updateActions();
}

void ChangeHistoryWidget::setDocument(Document *document)
{
    m_document = document;
    m_element = {};
    refresh();
}

void ChangeHistoryWidget::setElement(const ElementRef &element)
{
    if (element == m_element)
        return;
    m_element = element;
    if (elementOnly())
        refresh();
}

bool ChangeHistoryWidget::elementOnly() const
{
    return m_elementOnly->isChecked();
}

void ChangeHistoryWidget::setElementOnly(bool on)
{
    m_elementOnly->setChecked(on);
}

qint64 ChangeHistoryWidget::selectedEntry() const
{
    const QModelIndex current = m_view->currentIndex();
    if (!current.isValid())
        return 0;
    return m_model->index(current.row(), NumberColumn).data(EntryIdRole).toLongLong();
}

void ChangeHistoryWidget::showEvent(QShowEvent *event)
{
    if (m_stale)
        refresh();
    QWidget::showEvent(event);
}

void ChangeHistoryWidget::refresh()
{
    // Hidden (a tab behind the Graph), it reads the history when next shown.
    m_stale = !isVisible();
    if (m_stale && m_document)
        return;
    const qint64 selected = selectedEntry();
    m_model->removeRows(0, m_model->rowCount());
    std::optional<history::ElementKey> key;
    if (elementOnly() && !m_element.isNull())
        key = history::ElementKey{tableOf(m_element.kind), m_element.id};
    if (!m_document || (elementOnly() && m_element.isNull())) {
        m_summary->setText(m_document ? tr("No element shown.") : QString());
        updateActions();
        return;
    }
    const Database &db = m_document->database();
    if (!history::isKept(db)) {
        m_summary->setText(tr("This database keeps no change history."));
        updateActions();
        return;
    }
    Result<QList<history::Entry>> entries = history::entries(db, key, Shown);
    // Counted only when there are more than are shown.
    Result<qint64> total = entries && entries->size() < Shown
                               ? Result<qint64>(qint64(entries->size()))
                               : history::count(db, key);
    if (!entries || !total) {
        m_summary->setText(entries ? total.error() : entries.error());
        updateActions();
        return;
    }
    const QLocale locale;
    for (const history::Entry &e : entries.value()) {
        QString what = e.description;
        if (e.kind == history::Kind::Undo)
            what = tr("Undo: %1").arg(what);
        else if (e.kind == history::Kind::Redo)
            what = tr("Redo: %1").arg(what);
        QList<QStandardItem *> row(ColumnCount);
        row[NumberColumn] = new QStandardItem(QStringLiteral("#%1").arg(e.id));
        row[WhatColumn] = new QStandardItem(what);
        row[UserColumn] = new QStandardItem(e.user);
        row[DateColumn] = new QStandardItem(history::localDate(e.date));
        row[NumberColumn]->setData(e.id, EntryIdRole);
        row[NumberColumn]->setData(e.revertible, RevertibleRole);
        row[WhatColumn]->setToolTip(
            e.revertible ? what
                         : tr("%1\nA bulk load: recorded without its rows, so it cannot be "
                              "reverted.")
                               .arg(what));
        if (!e.revertible)
            for (QStandardItem *item : row)
                item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
        m_model->appendRow(row);
    }
    const qint64 count = total.value();
    m_summary->setText(count > entries->size()
                           ? tr("Latest %1 of %2 changes")
                                 .arg(locale.toString(entries->size()), locale.toString(count))
                           : tr("%n change(s)", nullptr, int(count)));
    for (int r = 0; r < m_model->rowCount(); ++r)
        if (m_model->item(r, NumberColumn)->data(EntryIdRole).toLongLong() == selected)
            m_view->setCurrentIndex(m_model->index(r, NumberColumn));
    updateActions();
}

void ChangeHistoryWidget::updateActions()
{
    const QModelIndex current = m_view->currentIndex();
    const bool revertible =
        current.isValid() &&
        m_model->index(current.row(), NumberColumn).data(RevertibleRole).toBool();
    m_revertAction->setEnabled(m_document && !m_document->isReadOnly() && revertible);
}

void ChangeHistoryWidget::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void ChangeHistoryWidget::retranslate()
{
    m_elementOnly->setText(tr("Current element only"));
    m_elementOnly->setToolTip(tr("Show only the changes of the element shown in the editor"));
    m_revertAction->setText(tr("Revert Change"));
    m_revertAction->setToolTip(tr("Undo the selected change as a new edit; refused if a later "
                                  "change touched the same rows"));
    m_model->setHorizontalHeaderLabels({tr("#"), tr("What"), tr("Who"), tr("When")});
    refresh();
}

} // namespace sema::ui
