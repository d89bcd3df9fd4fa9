#include "detailsview.h"

#include "document.h"
#include "elementtext.h"
#include "grouppropsmodel.h"
#include "icons.h"

#include <QFontDatabase>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QTextDocument>
#include <QVBoxLayout>

namespace sema::ui {

namespace {

QIcon iconOf(const Document &doc, const ElementRef &e)
{
    switch (e.kind) {
    case ElementKind::Term:
        return doc.subclasses(e.id).isEmpty() ? Icons::constantTerm() : Icons::typeTerm();
    case ElementKind::Predicate:
        return Icons::predicate();
    case ElementKind::Group:
        return Icons::group();
    case ElementKind::Rule:
        if (std::optional<Rule> r = doc.model().rule(e.id))
            return Icons::rule(r->typeId);
        return Icons::rules();
    case ElementKind::Script:
        return Icons::script();
    case ElementKind::Task:
        return Icons::task();
    case ElementKind::None:
        break;
    }
    return {};
}

} // namespace

DetailsView::DetailsView(QWidget *parent)
    : QWidget(parent)
    , m_icon(new QLabel(this))
    , m_title(new QLabel(this))
    , m_subtitle(new QLabel(this))
    , m_splitter(new QSplitter(Qt::Vertical, this))
    , m_text(new QPlainTextEdit(m_splitter))
    , m_table(new QTableView(m_splitter))
    , m_props(new GroupPropsModel(this))
    , m_sortedProps(new QSortFilterProxyModel(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(12, 10, 12, 12);
    layout->setSpacing(8);

    auto *header = new QHBoxLayout;
    header->setSpacing(10);
    m_icon->setFixedSize(32, 32);
    header->addWidget(m_icon, 0, Qt::AlignTop);
    auto *titles = new QVBoxLayout;
    titles->setSpacing(2);
    QFont titleFont = m_title->font();
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.35);
    titleFont.setBold(true);
    m_title->setFont(titleFont);
    m_title->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_subtitle->setForegroundRole(QPalette::PlaceholderText);
    m_subtitle->setTextInteractionFlags(Qt::TextSelectableByMouse);
    titles->addWidget(m_title);
    titles->addWidget(m_subtitle);
    header->addLayout(titles, 1);
    layout->addLayout(header);

    QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    // The offscreen and minimal platforms hand back a generic family; ask for a
    // fixed-pitch face explicitly so the notation's columns line up everywhere.
    mono.setStyleHint(QFont::Monospace);
    mono.setFixedPitch(true);
    m_text->setFont(mono);
    m_text->setReadOnly(true);
    m_text->setLineWrapMode(QPlainTextEdit::NoWrap);
    m_text->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
    m_text->setObjectName(QStringLiteral("notationText"));
    m_text->document()->setDocumentMargin(8);

    m_sortedProps->setSourceModel(m_props);
    m_sortedProps->setSortRole(GroupPropsModel::SortRole);
    m_sortedProps->setSortCaseSensitivity(Qt::CaseInsensitive);
    m_sortedProps->setSortLocaleAware(true);
    m_table->setModel(m_sortedProps);
    m_table->setObjectName(QStringLiteral("groupPropsTable"));
    m_table->setFont(mono);
    m_table->setSortingEnabled(true);
    m_table->sortByColumn(-1, Qt::AscendingOrder);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setAlternatingRowColors(true);
    m_table->setWordWrap(false);
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_table->horizontalHeader()->setSectionResizeMode(GroupPropsModel::FactColumn,
                                                      QHeaderView::Stretch);
    m_table->horizontalHeader()->setSectionResizeMode(GroupPropsModel::ValidityColumn,
                                                      QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(GroupPropsModel::MeaningColumn,
                                                      QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setFont(font());
    m_table->hide();

    m_splitter->setChildrenCollapsible(false);
    m_splitter->setStretchFactor(0, 0);
    m_splitter->setStretchFactor(1, 1);
    layout->addWidget(m_splitter, 1);
}

DetailsView::~DetailsView() = default;

void DetailsView::setDocument(const Document *document)
{
    m_document = document;
    m_element = {};
    m_props->setGroup(nullptr, 0);
    m_text->clear();
}

void DetailsView::showElement(const ElementRef &element)
{
    m_element = element;
    refresh();
}

void DetailsView::refresh()
{
    if (!m_document || m_element.isNull()) {
        m_title->clear();
        m_subtitle->clear();
        m_icon->clear();
        m_text->clear();
        m_table->hide();
        return;
    }
    const ElementText text(*m_document);
    m_icon->setPixmap(iconOf(*m_document, m_element).pixmap(32, 32));
    m_title->setText(text.title(m_element));
    m_subtitle->setText(text.subtitle(m_element));
    m_text->setPlainText(text.text(m_element));

    const bool isGroup = m_element.kind == ElementKind::Group;
    m_props->setGroup(isGroup ? m_document : nullptr, m_element.id);
    m_table->setVisible(isGroup);
    if (isGroup) {
        // The group's own text is a line or two; the table gets the room.
        const int textHeight = m_text->fontMetrics().lineSpacing() * 4 + 12;
        m_splitter->setSizes({textHeight, std::max(100, m_splitter->height() - textHeight)});
    }
}

} // namespace sema::ui
