#include "summaryview.h"

#include "document.h"
#include "icons.h"
#include "store/database.h"
#include "store/location.h"

#include <QDir>
#include <QFileInfo>
#include <QFrame>
#include <QGridLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

namespace sema::ui {

SummaryView::SummaryView(QWidget *parent)
    : QWidget(parent)
    , m_icon(new QLabel(this))
    , m_title(new QLabel(this))
    , m_path(new QLabel(this))
    , m_schema(new QLabel(this))
    , m_counts(new QFrame(this))
    , m_grid(new QGridLayout(m_counts))
    , m_hint(new QLabel(this))
    , m_open(new QPushButton(tr("Open Model…"), this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(32, 28, 32, 24);
    layout->setSpacing(6);

    auto *header = new QHBoxLayout;
    header->setSpacing(16);
    m_icon->setPixmap(Icons::app().pixmap(56, 56));
    m_icon->setFixedSize(56, 56);
    header->addWidget(m_icon, 0, Qt::AlignTop);
    auto *titles = new QVBoxLayout;
    titles->setSpacing(4);
    QFont titleFont = m_title->font();
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.8);
    titleFont.setBold(true);
    m_title->setFont(titleFont);
    m_path->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_path->setForegroundRole(QPalette::PlaceholderText);
    m_path->setWordWrap(true);
    m_schema->setWordWrap(true);
    titles->addWidget(m_title);
    titles->addWidget(m_path);
    titles->addWidget(m_schema);
    header->addLayout(titles, 1);
    layout->addLayout(header);
    layout->addSpacing(18);

    m_grid->setContentsMargins(0, 0, 0, 0);
    m_grid->setHorizontalSpacing(24);
    m_grid->setVerticalSpacing(8);
    m_grid->setColumnStretch(3, 1);
    layout->addWidget(m_counts);
    layout->addSpacing(18);

    m_hint->setWordWrap(true);
    m_hint->setForegroundRole(QPalette::PlaceholderText);
    layout->addWidget(m_hint);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_open);
    buttons->addStretch(1);
    layout->addLayout(buttons);
    layout->addStretch(1);

    connect(m_open, &QPushButton::clicked, this, &SummaryView::openRequested);
    setDocument(nullptr);
}

SummaryView::~SummaryView() = default;

void SummaryView::clearRows()
{
    while (QLayoutItem *item = m_grid->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    m_rows.clear();
}

void SummaryView::addRow(const QString &label, const QString &value, const QString &detail)
{
    const int row = int(m_rows.size());
    auto *l = new QLabel(label, m_counts);
    auto *v = new QLabel(value, m_counts);
    QFont bold = v->font();
    bold.setBold(true);
    v->setFont(bold);
    v->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    auto *d = new QLabel(detail, m_counts);
    d->setForegroundRole(QPalette::PlaceholderText);
    m_grid->addWidget(l, row, 0);
    m_grid->addWidget(v, row, 1);
    m_grid->addWidget(d, row, 2);
    m_rows << (detail.isEmpty() ? QStringLiteral("%1: %2").arg(label, value)
                                : QStringLiteral("%1: %2 (%3)").arg(label, value, detail));
}

QStringList SummaryView::rows() const
{
    return m_rows;
}

void SummaryView::setDocument(const Document *document)
{
    m_document = document;
    refresh();
}

void SummaryView::refresh()
{
    m_stale = true;
    if (isVisible())
        fill();
}

void SummaryView::showEvent(QShowEvent *event)
{
    if (m_stale)
        fill();
    QWidget::showEvent(event);
}

void SummaryView::fill()
{
    m_stale = false;
    const Document *document = m_document;
    clearRows();
    if (!document) {
        m_title->setText(tr("No model open"));
        m_path->setText(tr("Sema shows the semantic model of the RB-2 service robot."));
        m_schema->clear();
        m_counts->hide();
        m_hint->setText(tr("Open a model file (File ▸ Open…, Ctrl+O), pick one from File ▸ "
                           "Recent Files, or drop a .db file onto this window."));
        m_open->show();
        return;
    }
    const QLocale locale;
    auto num = [&](qint64 n) {
        return locale.toString(n);
    };
    const Stats s = document->model().stats();

    m_title->setText(document->fileName());
    m_path->setText(isServerLocation(document->path())
                        ? document->path()
                        : QDir::toNativeSeparators(QFileInfo(document->path()).absoluteFilePath()));
    m_schema->setText(document->isReadOnly()
                          ? tr("Schema: %1. Read-only: %2")
                                .arg(document->flavourText(), document->readOnlyReason())
                      : document->database().isServer()
                          ? tr("Schema: %1, on a server the team shares. Every edit is saved "
                               "there as you make it, and others' edits appear here as they "
                               "make them; Undo takes yours back.")
                                .arg(document->flavourText())
                          : tr("Schema: %1. Every edit is saved to the file as you make it; "
                               "Undo takes it back.")
                                .arg(document->flavourText()));

    addRow(tr("Terms"), num(s.terms),
           tr("%1 type-terms, %2 constant-terms")
               .arg(num(s.typeTerms), num(std::max<qint64>(0, s.terms - s.typeTerms))));
    addRow(tr("Classification pairs"), num(s.termTypes), tr("TermTypes: ancestor and descendant"));
    addRow(tr("Predicates"), num(s.predicates));
    addRow(tr("Props"), num(s.props), tr("%1 slot rows").arg(num(s.propRows)));
    addRow(tr("Groups"), num(s.groups), tr("%1 props with a validity").arg(num(s.memberships)));
    addRow(
        tr("Rules"), num(s.rules[0] + s.rules[1] + s.rules[2]),
        tr("%1 logic, %2 action, %3 event").arg(num(s.rules[0]), num(s.rules[1]), num(s.rules[2])));
    addRow(tr("Scripts"), num(s.scripts));
    addRow(tr("Tasks"), num(s.tasks));
    if (s.deleted > 0)
        addRow(tr("Deleted terms"), num(s.deleted), tr("kept for the history"));
    m_counts->show();
    m_hint->setText(
        tr("Select an element in the navigator to edit it, or create one with Edit ▸ New."));
    m_open->hide();
}

} // namespace sema::ui
