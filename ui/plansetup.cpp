#include "plansetup.h"

#include "document.h"
#include "factpicker.h"
#include "icons.h"
#include "notation/printer.h"

#include <QComboBox>
#include <QEvent>
#include <QKeyEvent>
#include <QLabel>
#include <QListWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace sema::ui {

namespace {
constexpr int GroupRole = Qt::UserRole;
}

PlanSetup::PlanSetup(QWidget *parent)
    : QWidget(parent)
    , m_tasks(new QComboBox(this))
    , m_context(new QListWidget(this))
    , m_goals(new QListWidget(this))
    , m_removeGoal(new QToolButton(this))
    , m_picker(new FactPicker(this))
    , m_taskLabel(new QLabel(this))
    , m_contextLabel(new QLabel(this))
    , m_goalLabel(new QLabel(this))
{
    m_tasks->setObjectName(QStringLiteral("planTask"));
    m_context->setObjectName(QStringLiteral("planContext"));
    m_goals->setObjectName(QStringLiteral("planGoals"));
    m_picker->setObjectName(QStringLiteral("planGoalPicker"));
    m_context->setDragDropMode(QAbstractItemView::InternalMove);
    m_context->setDefaultDropAction(Qt::MoveAction);
    m_context->setIconSize(QSize(16, 16));
    m_context->installEventFilter(this);
    m_goals->installEventFilter(this);
    m_goals->setWordWrap(true);
    m_removeGoal->setIcon(style()->standardIcon(QStyle::SP_DialogDiscardButton));
    m_taskLabel->setBuddy(m_tasks);
    m_contextLabel->setBuddy(m_context);
    m_goalLabel->setBuddy(m_goals);
    m_contextLabel->setWordWrap(true);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_taskLabel);
    layout->addWidget(m_tasks);
    layout->addSpacing(6);
    layout->addWidget(m_contextLabel);
    layout->addWidget(m_context, 2);
    layout->addSpacing(6);
    auto *goalHeader = new QHBoxLayout;
    goalHeader->addWidget(m_goalLabel, 1);
    goalHeader->addWidget(m_removeGoal);
    layout->addLayout(goalHeader);
    layout->addWidget(m_goals, 1);
    layout->addWidget(m_picker);

    connect(m_tasks, &QComboBox::activated, this,
            [this](int index) { loadTask(m_tasks->itemData(index).toLongLong()); });
    connect(m_context, &QListWidget::itemChanged, this, [this] { Q_EMIT changed(); });
    // A drop reorders the rows: the context's order changed.
    connect(m_context->model(), &QAbstractItemModel::rowsMoved, this, [this] { Q_EMIT changed(); });
    connect(m_removeGoal, &QToolButton::clicked, this,
            [this] { removeGoal(m_goals->currentRow()); });
    connect(m_goals, &QListWidget::currentRowChanged, this,
            [this](int row) { m_removeGoal->setEnabled(row >= 0); });
    connect(m_picker, &FactPicker::factChosen, this, [this](Id predicate, const QList<Id> &terms) {
        addGoal({predicate, terms});
        m_picker->nextFact();
    });
    m_removeGoal->setEnabled(false);
    retranslate();
}

PlanSetup::~PlanSetup() = default;

void PlanSetup::setDocument(const Document *document)
{
    m_document = document;
    m_task = 0;
    m_goalFacts.clear();
    m_goals->clear();
    m_picker->clear();
    fillGroups({}, {});
    refresh();
}

void PlanSetup::refresh()
{
    m_picker->setDocument(m_document);
    fillTasks();
    fillGroups(context(), [this] {
        QList<Id> order;
        for (int i = 0; i < m_context->count(); ++i)
            order << m_context->item(i)->data(GroupRole).toLongLong();
        return order;
    }());
    setGoals(m_goalFacts); // names may have changed
    setEnabled(m_document != nullptr);
}

void PlanSetup::fillTasks()
{
    const QSignalBlocker blocker(m_tasks);
    m_tasks->clear();
    m_tasks->addItem(tr("(none: choose by hand)"), Id(0));
    if (!m_document)
        return;
    QList<Task> tasks = m_document->model().tasks();
    const QCollator collator = Document::nameCollator();
    std::sort(tasks.begin(), tasks.end(),
              [&](const Task &a, const Task &b) { return collator.compare(a.name, b.name) < 0; });
    for (const Task &t : tasks) {
        m_tasks->addItem(Icons::task(), t.name, t.id);
        m_tasks->setItemData(m_tasks->count() - 1, t.desc, Qt::ToolTipRole);
    }
    if (m_tasks->findData(m_task) < 0) // deleted, or its creation undone
        m_task = 0;
    m_tasks->setCurrentIndex(std::max(0, m_tasks->findData(m_task)));
}

// Every group, the checked ones first in their order, then the others as the
// rows were (new groups by name at the end).
void PlanSetup::fillGroups(const QList<Id> &checked, const QList<Id> &order)
{
    const QSignalBlocker blocker(m_context);
    m_context->clear();
    if (!m_document)
        return;
    QList<Group> groups = m_document->model().groups();
    groups.removeIf([](const Group &g) { return g.deleted; });
    const QCollator collator = Document::nameCollator();
    auto rank = [&](Id g) {
        if (const qsizetype i = checked.indexOf(g); i >= 0)
            return i;
        if (const qsizetype i = order.indexOf(g); i >= 0)
            return checked.size() + i;
        return checked.size() + order.size();
    };
    std::stable_sort(groups.begin(), groups.end(), [&](const Group &a, const Group &b) {
        const qsizetype ra = rank(a.id), rb = rank(b.id);
        if (ra != rb)
            return ra < rb;
        return collator.compare(a.name, b.name) < 0;
    });
    for (const Group &g : groups) {
        auto *item =
            new QListWidgetItem(Icons::group(), m_document->model().groupLabel(g.id), m_context);
        item->setData(GroupRole, g.id);
        item->setToolTip(g.desc);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable |
                       Qt::ItemIsDragEnabled);
        item->setCheckState(checked.contains(g.id) ? Qt::Checked : Qt::Unchecked);
    }
}

QList<Id> PlanSetup::context() const
{
    QList<Id> out;
    for (int i = 0; i < m_context->count(); ++i)
        if (m_context->item(i)->checkState() == Qt::Checked)
            out << m_context->item(i)->data(GroupRole).toLongLong();
    return out;
}

void PlanSetup::setContext(const QList<Id> &groups)
{
    fillGroups(groups, {});
    Q_EMIT changed();
}

QList<reason::Fact> PlanSetup::goals() const
{
    return m_goalFacts;
}

void PlanSetup::setGoals(const QList<reason::Fact> &goals)
{
    m_goalFacts = goals;
    const int row = m_goals->currentRow();
    m_goals->clear();
    if (m_document)
        for (const reason::Fact &f : goals)
            m_goals->addItem(m_document->names().fact(f.predicate, f.terms));
    m_goals->setCurrentRow(std::min(row, int(m_goals->count()) - 1));
    m_removeGoal->setEnabled(m_goals->currentRow() >= 0);
}

void PlanSetup::addGoal(const reason::Fact &goal)
{
    if (m_goalFacts.contains(goal))
        return;
    m_goalFacts << goal;
    setGoals(m_goalFacts);
    Q_EMIT changed();
}

void PlanSetup::removeGoal(int row)
{
    if (row < 0 || row >= m_goalFacts.size())
        return;
    m_goalFacts.removeAt(row);
    setGoals(m_goalFacts);
    Q_EMIT changed();
}

bool PlanSetup::loadTask(Id task)
{
    m_task = 0;
    const std::optional<Task> t =
        task && m_document ? m_document->model().task(task) : std::optional<Task>();
    if (!t) {
        m_tasks->setCurrentIndex(0);
        return false;
    }
    m_task = task;
    m_tasks->setCurrentIndex(std::max(0, m_tasks->findData(task)));
    fillGroups(t->context, {});
    QList<reason::Fact> goals;
    for (Id prop : t->goal)
        if (const std::optional<Prop> p = m_document->model().prop(prop))
            goals.append({p->predicateId, p->terms});
    setGoals(goals);
    Q_EMIT changed();
    return true;
}

QString PlanSetup::planName() const
{
    const std::optional<Task> t =
        m_task && m_document ? m_document->model().task(m_task) : std::nullopt;
    return t ? t->name : QString();
}

void PlanSetup::moveCurrentGroup(int delta)
{
    const int row = m_context->currentRow();
    const int to = row + delta;
    if (row < 0 || to < 0 || to >= m_context->count())
        return;
    {
        const QSignalBlocker blocker(m_context);
        QListWidgetItem *item = m_context->takeItem(row);
        m_context->insertItem(to, item);
        m_context->setCurrentRow(to);
    }
    Q_EMIT changed();
}

bool PlanSetup::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() == QEvent::KeyPress) {
        const auto *key = static_cast<QKeyEvent *>(event);
        if (watched == m_context && key->modifiers() == Qt::AltModifier &&
            (key->key() == Qt::Key_Up || key->key() == Qt::Key_Down)) {
            moveCurrentGroup(key->key() == Qt::Key_Up ? -1 : 1);
            return true;
        }
        if (watched == m_goals && key->key() == Qt::Key_Delete) {
            removeGoal(m_goals->currentRow());
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

void PlanSetup::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void PlanSetup::retranslate()
{
    m_taskLabel->setText(tr("&Task:"));
    m_contextLabel->setText(tr("&Context: check the groups, drag them (or Alt+Up, Alt+Down) into "
                               "order; later groups override earlier ones"));
    m_goalLabel->setText(tr("&Goal:"));
    m_removeGoal->setToolTip(tr("Remove the selected goal fact (Delete)"));
    m_picker->setAddText(tr("Add Goal"));
    if (m_tasks->count() > 0)
        m_tasks->setItemText(0, tr("(none: choose by hand)"));
}

} // namespace sema::ui
