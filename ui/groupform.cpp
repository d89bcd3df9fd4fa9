#include "groupform.h"

#include "document.h"
#include "factpicker.h"
#include "grouppropsmodel.h"
#include "rangespinbox.h"

#include <QAction>
#include <QFontDatabase>
#include <QFontMetrics>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QStyledItemDelegate>
#include <QTableView>

#include <algorithm>
#include <utility>

namespace sema::ui {

namespace {

// The validity is 0..100 (DESIGN §3); the default spin box would allow any int. A
// number typed out of the range is refused, and the form says so.
class ValidityDelegate final : public QStyledItemDelegate
{
public:
    ValidityDelegate(GroupForm *form, QObject *parent)
        : QStyledItemDelegate(parent)
        , m_form(form)
    {}
    QWidget *
    createEditor(QWidget *parent, const QStyleOptionViewItem &, const QModelIndex &) const override
    {
        auto *spin = new RangeSpinBox(parent);
        spin->setRange(0, 100);
        spin->setAccelerated(true);
        spin->setFrame(false);
        QObject::connect(spin, &RangeSpinBox::refused, m_form, &GroupForm::refuse);
        return spin;
    }

private:
    GroupForm *m_form;
};

} // namespace

GroupForm::GroupForm(QWidget *parent)
    : ElementForm(
          QStringLiteral("group"), tr("What the situation is (up to 255 characters)"), parent)
    , m_filter(new QLineEdit(this))
    , m_table(new QTableView(this))
    , m_props(new GroupPropsModel(this))
    , m_sorted(new QSortFilterProxyModel(this))
    , m_bulkValidity(new RangeSpinBox(this))
    , m_bulkSet(new QPushButton(tr("Set for Selected"), this))
    , m_remove(new QPushButton(tr("Remove from Group"), this))
    , m_factPicker(new FactPicker(this))
{
    m_filter->setObjectName(QStringLiteral("groupFilter"));
    m_filter->setPlaceholderText(tr("Filter by predicate or term"));
    m_filter->setClearButtonEnabled(true);
    m_table->setObjectName(QStringLiteral("groupPropsTable"));
    m_bulkValidity->setObjectName(QStringLiteral("bulkValidity"));
    m_bulkValidity->setRange(0, 100);
    m_bulkValidity->setValue(100);
    m_bulkValidity->setToolTip(tr("100: a fact; 0: false; in between: an assumption"));

    auto *fields = new QFormLayout;
    fields->addRow(tr("&Name:"), nameEdit());
    fields->addRow(tr("&Description:"), descEdit());
    body()->addLayout(fields);

    auto *tools = new QHBoxLayout;
    tools->addWidget(m_filter, 1);
    auto *validityLabel = new QLabel(tr("&Validity:"), this);
    validityLabel->setBuddy(m_bulkValidity);
    tools->addWidget(validityLabel);
    tools->addWidget(m_bulkValidity);
    tools->addWidget(m_bulkSet);
    tools->addWidget(m_remove);
    body()->addLayout(tools);

    m_sorted->setSourceModel(m_props);
    m_sorted->setSortRole(GroupPropsModel::SortRole);
    m_sorted->setSortCaseSensitivity(Qt::CaseInsensitive);
    m_sorted->setSortLocaleAware(true);
    m_sorted->setFilterKeyColumn(GroupPropsModel::FactColumn);
    m_sorted->setFilterCaseSensitivity(Qt::CaseInsensitive);
    QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    mono.setStyleHint(QFont::Monospace);
    mono.setFixedPitch(true);
    m_table->setModel(m_sorted);
    m_table->setFont(mono);
    m_table->setItemDelegateForColumn(GroupPropsModel::ValidityColumn,
                                      new ValidityDelegate(this, m_table));
    m_table->setSortingEnabled(true);
    m_table->sortByColumn(-1, Qt::AscendingOrder);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                             QAbstractItemView::AnyKeyPressed);
    m_table->setWordWrap(false);
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 8);
    QHeaderView *header = m_table->horizontalHeader();
    header->setSectionResizeMode(GroupPropsModel::FactColumn, QHeaderView::Stretch);
    header->setFont(font());
    // Widths from the texts the columns can hold: ResizeToContents would measure every row
    // after each edit, seconds for a group of 200 000 facts.
    const QFontMetrics cells(mono), titles(header->font());
    const auto fit = [&](int column, const QStringList &values) {
        int width =
            titles.horizontalAdvance(m_props->headerData(column, Qt::Horizontal).toString()) + 28;
        for (const QString &v : values)
            width = std::max(width, cells.horizontalAdvance(v) + 40); // the spin box's arrows
        header->setSectionResizeMode(column, QHeaderView::Interactive);
        header->resizeSection(column, width);
    };
    fit(GroupPropsModel::ValidityColumn, {QStringLiteral("100")});
    fit(GroupPropsModel::MeaningColumn,
        {GroupPropsModel::meaning(100), GroupPropsModel::meaning(0), GroupPropsModel::meaning(50)});
    body()->addWidget(m_table, 1);
    m_factPicker->setObjectName(QStringLiteral("groupFactPicker"));
    m_factPicker->setAddText(tr("Add to Group"));
    m_factPicker->setToolTip(tr("A fact to add, with the validity chosen above"));
    body()->addWidget(m_factPicker);

    auto *del = new QAction(m_table);
    del->setShortcut(QKeySequence::Delete);
    del->setShortcutContext(Qt::WidgetShortcut);
    m_table->addAction(del);
    connect(del, &QAction::triggered, this, &GroupForm::removeSelected);

    connect(m_filter, &QLineEdit::textChanged, m_sorted,
            &QSortFilterProxyModel::setFilterFixedString);
    connect(m_bulkSet, &QPushButton::clicked, this,
            [this] { setSelectedValidity(m_bulkValidity->value()); });
    connect(m_remove, &QPushButton::clicked, this, &GroupForm::removeSelected);
    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &GroupForm::updateButtons);
    connect(m_props, &GroupPropsModel::editRefused, this, &GroupForm::showMessage);
    connect(m_bulkValidity, &RangeSpinBox::refused, this, &GroupForm::refuse);
    connect(m_factPicker, &FactPicker::factChosen, this,
            [this](Id predicate, const QList<Id> &terms) {
                // Refused: the fact stays as typed, to be corrected, and the reason in view.
                if (addFact(predicate, terms)) {
                    m_added = model().findProp(predicate, terms).value_or(0);
                    m_factPicker->nextFact();
                } else
                    revealMessage(m_factPicker);
            });
}

GroupForm::~GroupForm() = default;

void GroupForm::refresh()
{
    Document *doc = document();
    const std::optional<Group> g = doc ? doc->model().group(elementId()) : std::nullopt;
    setEnabled(g.has_value());
    if (!g) {
        m_props->setGroup(nullptr, 0);
        return;
    }
    m_factPicker->setDocument(doc);
    m_factPicker->setEnabled(!doc->isReadOnly());
    showNameAndDesc(g->name.isEmpty() ? QString::number(g->id) : g->name, g->desc);
    if (m_props->groupId() == g->id && m_props->rowCount() > 0)
        m_props->reload();
    else
        m_props->setGroup(doc, g->id);
    if (const Id added = std::exchange(m_added, 0))
        revealProp(added);
    updateButtons();
}

void GroupForm::revealProp(Id prop)
{
    // The new fact's row, selected and in view: what was just added is what the user
    // looks for (the table is sorted, so it may be anywhere).
    for (int r = 0; r < m_sorted->rowCount(); ++r) {
        const QModelIndex i = m_sorted->index(r, 0);
        if (i.data(GroupPropsModel::PropIdRole).toLongLong() == prop) {
            m_table->selectionModel()->select(i, QItemSelectionModel::ClearAndSelect |
                                                     QItemSelectionModel::Rows);
            m_table->scrollTo(i);
            return;
        }
    }
}

void GroupForm::refuse(const QString &message)
{
    showMessage(message);
    revealMessage(nullptr);
}

void GroupForm::clearInput()
{
    // A filter left from the last group would hide rows of this one; a validity or a
    // fact chosen for it would be added here.
    m_filter->clear();
    m_bulkValidity->setValue(100);
    m_factPicker->clear();
}

void GroupForm::updateButtons()
{
    const bool editable = document() && !document()->isReadOnly();
    const bool any = m_table->selectionModel()->hasSelection();
    m_bulkSet->setEnabled(editable && any);
    m_bulkValidity->setEnabled(editable);
    m_remove->setEnabled(editable && any);
}

bool GroupForm::focusPart(const check::Field &field)
{
    switch (field.part) {
    case check::Part::Member:
        for (int r = 0; r < m_props->rowCount(); ++r)
            if (m_props->propId(r) == field.index) {
                m_filter->clear();
                const QModelIndex i =
                    m_sorted->mapFromSource(m_props->index(r, GroupPropsModel::ValidityColumn));
                m_table->setCurrentIndex(i);
                m_table->scrollTo(i);
                m_table->setFocus();
                return true;
            }
        return false;
    default:
        return false;
    }
}

QList<Id> GroupForm::selectedProps() const
{
    QList<Id> props;
    for (const QModelIndex &i : m_table->selectionModel()->selectedRows())
        props << m_props->propId(m_sorted->mapToSource(i).row());
    return props;
}

bool GroupForm::setSelectedValidity(int validity)
{
    Document *doc = document();
    const QList<Id> props = selectedProps();
    if (!doc || props.isEmpty())
        return false;
    const Id group = elementId();
    return performEach(tr("Set validity of %n prop(s) in %1 to %2", nullptr, int(props.size()))
                           .arg(model().groupLabel(group))
                           .arg(validity),
                       props, [&](Id p) { return model().setValidity(group, p, validity); });
}

bool GroupForm::addFact(Id predicateId, const QList<Id> &terms)
{
    Document *doc = document();
    if (!doc || doc->isReadOnly())
        return false;
    const Id group = elementId();
    const int validity = m_bulkValidity->value();
    Model &m = model();
    return perform(
        m.edit(tr("Add %1 to %2 with validity %3")
                   .arg(m.propText(predicateId, terms), m.groupLabel(group))
                   .arg(validity),
               [&](Writer &) -> Result<Id> {
                   const Result<Id> prop = FactPicker::propFor(m, predicateId, terms);
                   if (!prop)
                       return Error{prop.error()};
                   if (m.validity(group, *prop))
                       return Error{tr("%1 is already in %2")
                                        .arg(m.propText(predicateId, terms), m.groupLabel(group))};
                   if (Result<Edit> e = m.setValidity(group, *prop, validity); !e)
                       return Error{e.error()};
                   return *prop;
               }));
}

bool GroupForm::removeSelected()
{
    Document *doc = document();
    const QList<Id> props = selectedProps();
    if (!doc || doc->isReadOnly() || props.isEmpty())
        return false;
    const Id group = elementId();
    return performEach(
        tr("Remove %n prop(s) from %1", nullptr, int(props.size())).arg(model().groupLabel(group)),
        props, [&](Id p) { return model().removeFromGroup(group, p); });
}

void GroupForm::applyName()
{
    Document *doc = document();
    const std::optional<Group> g = doc ? doc->model().group(elementId()) : std::nullopt;
    if (!g || doc->isReadOnly() || nameEdit()->text().trimmed() == g->name)
        return;
    perform(doc->model().updateGroup(g->id, nameEdit()->text().trimmed(), g->desc));
}

void GroupForm::applyDesc()
{
    Document *doc = document();
    const std::optional<Group> g = doc ? doc->model().group(elementId()) : std::nullopt;
    if (!g || doc->isReadOnly() || descEdit()->text() == g->desc)
        return;
    perform(doc->model().updateGroup(g->id, g->name, descEdit()->text()));
}

} // namespace sema::ui
