#include "termform.h"

#include "document.h"
#include "icons.h"
#include "notation/printer.h"
#include "termpicker.h"

#include <QAction>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QListWidget>
#include <QSet>
#include <QToolButton>

#include <algorithm>

namespace sema::ui {

namespace {

constexpr int MaxVolumeShown = 500;

QSet<Id> asSet(const QList<Id> &ids)
{
    return QSet<Id>(ids.cbegin(), ids.cend());
}

} // namespace

TermForm::TermForm(QWidget *parent)
    : ElementForm(QStringLiteral("term"), tr("What the term means (up to 255 characters)"), parent)
    , m_supers(new QListWidget(this))
    , m_subs(new QListWidget(this))
    , m_superPicker(new TermPicker(this))
    , m_subPicker(new TermPicker(this))
    , m_addSuper(new QToolButton(this))
    , m_removeSuper(new QToolButton(this))
    , m_addSub(new QToolButton(this))
    , m_removeSub(new QToolButton(this))
    , m_volume(new QListWidget(this))
{
    m_supers->setObjectName(QStringLiteral("superclasses"));
    m_subs->setObjectName(QStringLiteral("subclasses"));
    m_superPicker->setObjectName(QStringLiteral("superclassPicker"));
    m_subPicker->setObjectName(QStringLiteral("subclassPicker"));
    m_volume->setObjectName(QStringLiteral("termVolume"));
    m_superPicker->setPlaceholderText(tr("Add a superclass…"));
    m_subPicker->setPlaceholderText(tr("Add a subclass…"));
    // Compact + and − buttons: the two lists share the form's width.
    for (QToolButton *b : {m_addSuper, m_addSub}) {
        b->setText(QStringLiteral("+"));
        b->setToolTip(tr("Add the term typed on the left (Enter)"));
    }
    for (QToolButton *b : {m_removeSuper, m_removeSub}) {
        b->setText(QStringLiteral("−"));
        b->setToolTip(tr("Remove the selected terms (Del)"));
    }
    m_addSuper->setObjectName(QStringLiteral("addSuperclass"));
    m_removeSuper->setObjectName(QStringLiteral("removeSuperclass"));
    m_addSub->setObjectName(QStringLiteral("addSubclass"));
    m_removeSub->setObjectName(QStringLiteral("removeSubclass"));

    auto *fields = new QFormLayout;
    fields->addRow(tr("&Name:"), nameEdit());
    fields->addRow(tr("&Description:"), descEdit());
    body()->addLayout(fields);

    auto *classes = new QHBoxLayout;
    auto *superBox = new QGroupBox(tr("Superclasses (это)"), this);
    superBox->setLayout(new QVBoxLayout);
    superBox->layout()->addWidget(termListBox(m_supers, m_superPicker, m_addSuper, m_removeSuper));
    auto *subBox = new QGroupBox(tr("Subclasses"), this);
    subBox->setLayout(new QVBoxLayout);
    subBox->layout()->addWidget(termListBox(m_subs, m_subPicker, m_addSub, m_removeSub));
    classes->addWidget(superBox);
    classes->addWidget(subBox);
    body()->addLayout(classes, 2);

    auto *volumeBox = new QGroupBox(tr("Where it is used (its volume)"), this);
    volumeBox->setLayout(new QVBoxLayout);
    volumeBox->layout()->addWidget(m_volume);
    m_volume->setAlternatingRowColors(true);
    body()->addWidget(volumeBox, 3);

    connect(m_superPicker, &TermPicker::termChosen, this, &TermForm::addSuperclass);
    connect(m_subPicker, &TermPicker::termChosen, this, &TermForm::addSubclass);
    connect(m_addSuper, &QToolButton::clicked, this, [this] {
        if (std::optional<Id> t = m_superPicker->term())
            addSuperclass(*t);
        else
            showMessage(m_superPicker->problem());
    });
    connect(m_addSub, &QToolButton::clicked, this, [this] {
        if (std::optional<Id> t = m_subPicker->term())
            addSubclass(*t);
        else
            showMessage(m_subPicker->problem());
    });
    connect(m_removeSuper, &QToolButton::clicked, this, &TermForm::removeSelectedSuperclasses);
    connect(m_removeSub, &QToolButton::clicked, this, &TermForm::removeSelectedSubclasses);
    for (QListWidget *list : {m_supers, m_subs})
        connect(list, &QListWidget::itemActivated, this, [this](QListWidgetItem *item) {
            Q_EMIT openElement({ElementKind::Term, item->data(Qt::UserRole).toLongLong()});
        });
}

TermForm::~TermForm() = default;

QWidget *
TermForm::termListBox(QListWidget *list, TermPicker *picker, QToolButton *add, QToolButton *remove)
{
    auto *box = new QWidget(this);
    auto *layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    list->setSelectionMode(QAbstractItemView::ExtendedSelection);
    layout->addWidget(list, 1);
    auto *row = new QHBoxLayout;
    row->addWidget(picker, 1);
    row->addWidget(add);
    row->addWidget(remove);
    layout->addLayout(row);
    // Del on a selected superclass or subclass removes it (undoable).
    auto *del = new QAction(list);
    del->setShortcut(QKeySequence::Delete);
    del->setShortcutContext(Qt::WidgetShortcut);
    list->addAction(del);
    connect(del, &QAction::triggered, remove, &QToolButton::click);
    connect(list, &QListWidget::itemSelectionChanged, remove,
            [list, remove] { remove->setEnabled(!list->selectedItems().isEmpty()); });
    return box;
}

void TermForm::fillTerms(QListWidget *list, const QList<Id> &terms) const
{
    list->clear();
    for (Id t : terms) {
        auto *item = new QListWidgetItem(!document()->hasSubclasses(t) ? Icons::constantTerm()
                                                                       : Icons::typeTerm(),
                                         document()->termName(t), list);
        item->setData(Qt::UserRole, t);
    }
}

void TermForm::refresh()
{
    Document *doc = document();
    const std::optional<Term> t = doc ? doc->model().term(elementId()) : std::nullopt;
    setEnabled(t.has_value());
    if (!t)
        return;
    const bool editable = !doc->isReadOnly();
    showNameAndDesc(t->name, t->desc);

    const QList<Id> supers = doc->superclasses(t->id);
    const QList<Id> subs = doc->subclasses(t->id);
    fillTerms(m_supers, supers);
    fillTerms(m_subs, subs);
    // A superclass must not be the term or below it (a cycle); a subclass must not be above it.
    const Id self = t->id;
    const QSet<Id> below = asSet(doc->model().descendants(self));
    const QSet<Id> above = asSet(doc->ancestors(self));
    const QSet<Id> superSet = asSet(supers), subSet = asSet(subs);
    m_superPicker->setCandidates(
        doc, 0, [=](Id c) { return c != self && !below.contains(c) && !superSet.contains(c); });
    m_subPicker->setCandidates(doc, 0, [=](Id c) {
        return c != self && c != RootTermId && !above.contains(c) && !subSet.contains(c);
    });
    for (QWidget *w :
         std::initializer_list<QWidget *>{m_superPicker, m_subPicker, m_addSuper, m_addSub})
        w->setEnabled(editable);
    m_removeSuper->setEnabled(editable && !m_supers->selectedItems().isEmpty());
    m_removeSub->setEnabled(editable && !m_subs->selectedItems().isEmpty());

    m_volume->clear();
    const QList<Id> props = doc->propsOfTerm(self);
    for (qsizetype i = 0; i < std::min<qsizetype>(props.size(), MaxVolumeShown); ++i) {
        QStringList groups;
        for (const Membership &m : doc->membershipsOfProp(props[i]))
            groups << QStringLiteral("%1: %2").arg(doc->names().group(m.groupId)).arg(m.validity);
        auto *item = new QListWidgetItem(doc->factText(props[i]), m_volume);
        item->setToolTip(groups.isEmpty() ? tr("In no group")
                                          : tr("In %1").arg(groups.join(QStringLiteral(", "))));
    }
    if (props.size() > MaxVolumeShown)
        new QListWidgetItem(tr("… and %n more", nullptr, int(props.size() - MaxVolumeShown)),
                            m_volume);
    if (props.isEmpty())
        new QListWidgetItem(tr("No prop names this term."), m_volume);
}

bool TermForm::focusPart(const check::Field &field)
{
    switch (field.part) {
    case check::Part::TermTypes:
        m_supers->setFocus();
        return true;
    default:
        return false;
    }
}

void TermForm::applyName()
{
    Document *doc = document();
    if (!doc || doc->isReadOnly())
        return;
    const QString name = nameEdit()->text().trimmed();
    if (name == doc->termName(elementId()))
        return;
    perform(doc->model().renameTerm(elementId(), name));
}

void TermForm::applyDesc()
{
    Document *doc = document();
    if (!doc || doc->isReadOnly())
        return;
    const std::optional<Term> t = doc->model().term(elementId());
    if (!t || t->desc == descEdit()->text())
        return;
    perform(doc->model().describeTerm(elementId(), descEdit()->text()));
}

void TermForm::addSuperclass(Id parent)
{
    if (Document *doc = document(); doc && perform(doc->model().addSuperclass(elementId(), parent)))
        m_superPicker->clear();
}

void TermForm::addSubclass(Id child)
{
    if (Document *doc = document(); doc && perform(doc->model().addSuperclass(child, elementId())))
        m_subPicker->clear();
}

void TermForm::removeSelectedSuperclasses()
{
    removeLinks(m_supers, true);
}

void TermForm::removeSelectedSubclasses()
{
    removeLinks(m_subs, false);
}

void TermForm::removeLinks(QListWidget *list, bool superclasses)
{
    Document *doc = document();
    const QList<QListWidgetItem *> items = list->selectedItems();
    if (!doc || doc->isReadOnly() || items.isEmpty())
        return;
    const Id self = elementId();
    QList<std::pair<Id, Id>> links; // child, parent
    for (QListWidgetItem *item : items) {
        const Id other = item->data(Qt::UserRole).toLongLong();
        links << (superclasses ? std::pair{self, other} : std::pair{other, self});
    }
    // Several at once: one undoable step.
    const QString what = superclasses
                             ? tr("Remove %n superclass(es) of %1", nullptr, int(links.size()))
                             : tr("Remove %n subclass(es) of %1", nullptr, int(links.size()));
    performEach(what.arg(doc->termName(self)), links, [&](const std::pair<Id, Id> &link) {
        return model().removeSuperclass(link.first, link.second);
    });
}

} // namespace sema::ui
