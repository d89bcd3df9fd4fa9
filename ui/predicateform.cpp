#include "predicateform.h"

#include "document.h"
#include "formutil.h"
#include "notation/printer.h"
#include "termpicker.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>

#include <memory>

namespace sema::ui {

namespace {

// A slot holds a type-term: a term with subclasses. The set is read once per
// refresh, when a picker first needs it, from the classification props the
// document already holds (one query per term would be slow in a large model).
std::function<bool(Id)> typeTermsOnly(const Document *doc)
{
    auto types = std::make_shared<std::optional<QSet<Id>>>();
    return [doc, types](Id t) {
        if (!*types) {
            QSet<Id> set;
            const QList<Id> cls = doc->model().classificationPredicates();
            for (const Prop &p : doc->names().props())
                if (p.terms.size() == 2 && cls.contains(p.predicateId))
                    set.insert(p.terms[1]);
            *types = std::move(set);
        }
        return (*types)->contains(t);
    };
}

} // namespace

PredicateForm::PredicateForm(QWidget *parent)
    : ElementForm(
          QStringLiteral("predicate"), tr("What the predicate says (up to 255 characters)"), parent)
    , m_type(new QComboBox(this))
    , m_typeNote(form::caption(this))
    , m_slotRows(new QVBoxLayout)
    , m_noSlots(form::caption(this, tr("No slots yet: add the first one below.")))
    , m_newSlot(new TermPicker(this))
    , m_addSlot(new QPushButton(tr("Add Slot"), this))
    , m_usage(new QLabel(this))
{
    m_type->setObjectName(QStringLiteral("predicateType"));
    m_newSlot->setObjectName(QStringLiteral("newSlotPicker"));
    m_newSlot->setPlaceholderText(tr("Add a slot: type a type-term"));
    m_addSlot->setObjectName(QStringLiteral("addSlot"));
    m_usage->setObjectName(QStringLiteral("predicateUsage"));
    m_usage->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto *fields = new QFormLayout;
    fields->addRow(tr("&Name:"), nameEdit());
    fields->addRow(tr("&Description:"), descEdit());
    fields->addRow(tr("&Type:"), m_type);
    fields->addRow(QString(), m_typeNote);
    fields->addRow(tr("Used by:"), m_usage);
    body()->addLayout(fields);

    auto *slotsBox = new QGroupBox(tr("Slots (each holds a type-term)"), this);
    auto *slotsLayout = new QVBoxLayout(slotsBox);
    m_slotRows->setSpacing(2);
    slotsLayout->addLayout(m_slotRows);
    slotsLayout->addWidget(m_noSlots);
    auto *add = new QHBoxLayout;
    add->addWidget(m_newSlot, 1);
    add->addWidget(m_addSlot);
    slotsLayout->addLayout(add);
    slotsLayout->addWidget(form::caption(
        slotsBox, tr("A prop's term in slot N must be the slot's type-term or a term below it.")));
    body()->addWidget(slotsBox);
    body()->addStretch(1);

    connect(m_type, &QComboBox::activated, this, &PredicateForm::applyType);
    auto addTyped = [this] {
        if (std::optional<Id> t = m_newSlot->term())
            addSlot(*t);
        else
            showMessage(m_newSlot->problem());
    };
    connect(m_newSlot, &QLineEdit::returnPressed, this, addTyped);
    connect(m_addSlot, &QPushButton::clicked, this, addTyped);
}

PredicateForm::~PredicateForm() = default;

std::optional<Predicate> PredicateForm::current() const
{
    Document *doc = document();
    std::optional<Predicate> p = doc ? doc->model().predicate(elementId()) : std::nullopt;
    if (p && p->deleted)
        return std::nullopt;
    return p;
}

PredicateForm::Row PredicateForm::makeRow()
{
    Row r;
    r.widget = new QWidget(this);
    auto *h = new QHBoxLayout(r.widget);
    h->setContentsMargins(0, 0, 0, 0);
    h->setSpacing(4);
    r.number = new QLabel(r.widget);
    r.number->setMinimumWidth(r.number->fontMetrics().horizontalAdvance(QStringLiteral("99.")));
    r.number->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    r.picker = new TermPicker(r.widget);
    r.up = form::toolButton(r.widget, QStringLiteral("↑"), tr("Move this slot up"));
    r.down = form::toolButton(r.widget, QStringLiteral("↓"), tr("Move this slot down"));
    r.remove = form::toolButton(r.widget, QStringLiteral("✕"), tr("Remove this slot"));
    h->addWidget(r.number);
    h->addWidget(r.picker, 1);
    h->addWidget(r.up);
    h->addWidget(r.down);
    h->addWidget(r.remove);
    TermPicker *picker = r.picker;
    form::connectPicker(
        picker, this,
        [this, picker]() -> std::optional<Id> {
            const std::optional<Predicate> p = current();
            const int at = rowOf(picker);
            if (!p || at < 0 || at >= p->slots.size())
                return std::nullopt;
            return p->slots[at];
        },
        [this, picker](Id t) { setSlot(rowOf(picker), t); },
        [this](const QString &problem) { showMessage(problem); });
    connect(r.up, &QToolButton::clicked, this, [this, w = r.up] { moveSlot(rowOf(w), -1); });
    connect(r.down, &QToolButton::clicked, this, [this, w = r.down] { moveSlot(rowOf(w), 1); });
    connect(r.remove, &QToolButton::clicked, this, [this, w = r.remove] { removeSlot(rowOf(w)); });
    m_slotRows->addWidget(r.widget);
    return r;
}

int PredicateForm::rowOf(const QObject *widget) const
{
    for (int i = 0; i < m_rows.size(); ++i)
        if (m_rows[i].picker == widget || m_rows[i].up == widget || m_rows[i].down == widget ||
            m_rows[i].remove == widget)
            return i;
    return -1;
}

void PredicateForm::refresh()
{
    Document *doc = document();
    const std::optional<Predicate> p = current();
    setEnabled(p.has_value());
    if (!p)
        return;
    const bool editable = !doc->isReadOnly();
    showNameAndDesc(p->name, p->desc);

    {
        const QSignalBlocker blocker(m_type);
        m_type->clear();
        QHash<int, QString> types = doc->model().predicateTypes();
        // A paper-schema file may lack the service table: the five types are fixed (DESIGN §2).
        for (int id = 1; id <= 5; ++id)
            if (!types.contains(id))
                types.insert(id, doc->names().predicateType(id));
        QList<int> ids = types.keys();
        std::sort(ids.begin(), ids.end());
        for (int id : std::as_const(ids))
            m_type->addItem(types.value(id), id);
        if (m_type->findData(p->typeId) < 0)
            m_type->addItem(tr("Unknown type %1").arg(p->typeId), p->typeId);
        m_type->setCurrentIndex(m_type->findData(p->typeId));
        m_type->setEnabled(editable);
    }
    m_typeNote->setText(tr("Its props are classification edges: slot 1 is a subclass of slot 2."));
    m_typeNote->setVisible(p->typeId == int(PredicateType::Classification));

    while (m_rows.size() > p->slots.size()) {
        // Later: the row's own button may be what asked for this refresh.
        QWidget *gone = m_rows.takeLast().widget;
        gone->hide();
        gone->deleteLater();
    }
    while (m_rows.size() < p->slots.size())
        m_rows << makeRow();
    const std::function<bool(Id)> typesOnly = typeTermsOnly(doc);
    for (qsizetype i = 0; i < p->slots.size(); ++i) {
        const Row &r = m_rows[i];
        r.number->setText(QStringLiteral("%1.").arg(i + 1));
        r.picker->setCandidates(doc, RootTermId, typesOnly);
        if (r.picker->text() != doc->termName(p->slots[i]))
            r.picker->setTerm(p->slots[i]);
        r.picker->setReadOnly(!editable);
        r.picker->setToolTip(tr("Slot %1: a type-term").arg(i + 1));
        r.up->setEnabled(editable && i > 0);
        r.down->setEnabled(editable && i + 1 < p->slots.size());
        r.remove->setEnabled(editable);
    }
    m_noSlots->setVisible(p->slots.isEmpty());
    m_newSlot->setCandidates(doc, RootTermId, typesOnly);
    m_newSlot->setEnabled(editable);
    m_addSlot->setEnabled(editable);

    const int props = int(doc->propsOfPredicate(p->id).size());
    m_usage->setText(props == 0
                         ? tr("no props yet: any change is allowed")
                         : tr("%n prop(s): a change must keep them fitting", nullptr, props));
}

bool PredicateForm::focusPart(const check::Field &field)
{
    switch (field.part) {
    case check::Part::Type:
        m_type->setFocus();
        return true;
    case check::Part::Count:
        m_newSlot->setFocus();
        return true;
    case check::Part::Slot:
        if (TermPicker *t = slotPicker(int(field.index) - 1)) {
            t->setFocus();
            t->selectAll();
            form::ensureVisible(t);
            return true;
        }
        return false;
    default:
        return false;
    }
}

bool PredicateForm::change(const std::function<void(Predicate &)> &how)
{
    return changeElement(
        current(),
        [&](Predicate &p) {
            how(p);
            return true;
        },
        [&](const Predicate &p) { return model().updatePredicate(p); });
}

bool PredicateForm::setSlot(int slot, Id type)
{
    return change([&](Predicate &p) {
        if (slot >= 0 && slot < p.slots.size())
            p.slots[slot] = type;
    });
}

bool PredicateForm::addSlot(Id type)
{
    const bool ok = change([&](Predicate &p) { p.slots << type; });
    if (ok)
        m_newSlot->clear();
    return ok;
}

bool PredicateForm::removeSlot(int slot)
{
    return change([&](Predicate &p) {
        if (slot >= 0 && slot < p.slots.size())
            p.slots.removeAt(slot);
    });
}

bool PredicateForm::moveSlot(int slot, int delta)
{
    return change([&](Predicate &p) {
        const int to = slot + delta;
        if (slot >= 0 && slot < p.slots.size() && to >= 0 && to < p.slots.size())
            p.slots.swapItemsAt(slot, to);
    });
}

void PredicateForm::applyName()
{
    const QString name = nameEdit()->text().trimmed();
    change([&](Predicate &p) { p.name = name; });
}

void PredicateForm::applyDesc()
{
    const QString desc = descEdit()->text();
    change([&](Predicate &p) { p.desc = desc; });
}

void PredicateForm::applyType()
{
    const int type = m_type->currentData().toInt();
    change([&](Predicate &p) { p.typeId = type; });
}

} // namespace sema::ui
