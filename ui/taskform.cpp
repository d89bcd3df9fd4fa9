#include "taskform.h"

#include "document.h"
#include "factlist.h"
#include "factpicker.h"
#include "formutil.h"
#include "icons.h"
#include "namechooser.h"
#include "notation/printer.h"
#include "rangespinbox.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace sema::ui {

TaskForm::TaskForm(QWidget *parent)
    : ElementForm(QStringLiteral("task"), tr("What the task checks (up to 255 characters)"), parent)
    , m_context(new QListWidget(this))
    , m_group(new NameChooser(this))
    , m_addGroup(new QPushButton(tr("Add"), this))
    , m_up(new QPushButton(tr("Up"), this))
    , m_down(new QPushButton(tr("Down"), this))
    , m_removeGroup(new QPushButton(tr("Remove"), this))
    , m_goal(new FactList(this))
    , m_expect(new QComboBox(this))
    , m_maxSteps(
          limitSpin("taskMaxSteps", -1, 9999, tr("The plan may have at most this many steps")))
    , m_minValidity(limitSpin("taskMinValidity",
                              -1,
                              100,
                              tr("The plan's validity (the least validity it relies on) must be "
                                 "at least this")))
    , m_minSuccess(limitSpin("taskMinSuccess",
                             -1,
                             100,
                             tr("At least this percentage of simulated runs must reach the goal")))
    , m_runs(limitSpin("taskRuns", 0, 1000000, tr("How many runs the simulation makes")))
{
    m_context->setObjectName(QStringLiteral("taskContext"));
    m_group->setObjectName(QStringLiteral("taskGroupChooser"));
    m_group->setPlaceholderText(tr("Add a group: type its name"));
    m_goal->setObjectName(QStringLiteral("taskGoal"));
    m_goal->setControlShown(false);
    m_goal->setEmptyText(tr("No goal yet: add the facts the plan must make true."));
    m_goal->picker()->setAddText(tr("Add Goal"));
    m_expect->setObjectName(QStringLiteral("taskExpect"));
    m_expect->addItem(tr("a plan is found"), int(ExpectedOutcome::Plan));
    m_expect->addItem(tr("no plan exists"), int(ExpectedOutcome::NoPlan));
    m_minSuccess->setSuffix(QStringLiteral(" %"));

    auto *fields = new QFormLayout;
    fields->addRow(tr("&Name:"), nameEdit());
    fields->addRow(tr("&Description:"), descEdit());
    body()->addLayout(fields);

    auto *contextBox = new QGroupBox(tr("Context (later groups override earlier ones)"), this);
    auto *contextLayout = new QGridLayout(contextBox);
    m_context->setAlternatingRowColors(true);
    m_context->setIconSize(QSize(16, 16));
    m_context->setMaximumHeight(m_context->fontMetrics().height() * 6 + 10);
    contextLayout->addWidget(m_context, 0, 0, 4, 1);
    contextLayout->addWidget(m_up, 0, 1);
    contextLayout->addWidget(m_down, 1, 1);
    contextLayout->addWidget(m_removeGroup, 2, 1);
    contextLayout->setRowStretch(3, 1);
    auto *addRow = new QHBoxLayout;
    addRow->addWidget(m_group, 1);
    addRow->addWidget(m_addGroup);
    contextLayout->addLayout(addRow, 4, 0, 1, 2);
    body()->addWidget(contextBox);

    auto *goalBox = new QGroupBox(tr("Goal (facts the plan must make true)"), this);
    auto *goalLayout = new QVBoxLayout(goalBox);
    goalLayout->addWidget(m_goal);
    body()->addWidget(goalBox);

    auto *expectBox = new QGroupBox(tr("Expected outcome"), this);
    auto *grid = new QGridLayout(expectBox);
    auto label = [&](const QString &text, QWidget *buddy) {
        auto *l = new QLabel(text, expectBox);
        l->setBuddy(buddy);
        return l;
    };
    grid->addWidget(label(tr("&Expect:"), m_expect), 0, 0);
    grid->addWidget(m_expect, 0, 1, 1, 3);
    grid->addWidget(label(tr("Max &steps:"), m_maxSteps), 1, 0);
    grid->addWidget(m_maxSteps, 1, 1);
    grid->addWidget(label(tr("Min &validity:"), m_minValidity), 1, 2);
    grid->addWidget(m_minValidity, 1, 3);
    grid->addWidget(label(tr("Min su&ccess:"), m_minSuccess), 2, 0);
    grid->addWidget(m_minSuccess, 2, 1);
    grid->addWidget(label(tr("&Runs:"), m_runs), 2, 2);
    grid->addWidget(m_runs, 2, 3);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(3, 1);
    grid->addWidget(form::caption(expectBox, tr("“none”: the task sets no limit there.")), 3, 0, 1,
                    4);
    body()->addWidget(expectBox);
    body()->addStretch(1);

    auto addChosen = [this] {
        const QVariant key = m_group->key();
        if (!key.isValid()) {
            showMessage(m_group->text().trimmed().isEmpty()
                            ? tr("Choose the group to add to the context.")
                            : tr("There is no group “%1”.").arg(m_group->text().trimmed()));
            return;
        }
        if (addGroup(key.toLongLong()))
            m_group->setText({});
    };
    connect(m_addGroup, &QPushButton::clicked, this, addChosen);
    connect(m_group->lineEdit(), &QLineEdit::returnPressed, this, addChosen);
    connect(m_up, &QPushButton::clicked, this, [this] { moveGroup(m_context->currentRow(), -1); });
    connect(m_down, &QPushButton::clicked, this, [this] { moveGroup(m_context->currentRow(), 1); });
    connect(m_removeGroup, &QPushButton::clicked, this,
            [this] { removeGroup(m_context->currentRow()); });
    connect(m_context, &QListWidget::currentRowChanged, this, &TaskForm::updateButtons);
    connect(m_context, &QListWidget::itemActivated, this, [this](QListWidgetItem *item) {
        Q_EMIT openElement({ElementKind::Group, item->data(Qt::UserRole).toLongLong()});
    });
    connect(m_goal, &FactList::removeRequested, this, &TaskForm::removeGoal);
    connect(m_goal, &FactList::factChosen, this, [this](Id predicate, const QList<Id> &terms) {
        if (addGoal(predicate, terms))
            m_goal->picker()->nextFact();
    });
    connect(m_expect, &QComboBox::activated, this, [this] {
        const auto expect = ExpectedOutcome(m_expect->currentData().toInt());
        change([&](Task &t) {
            t.expect = expect;
            return true;
        });
    });
    connectLimit(m_maxSteps, &Task::maxSteps);
    connectLimit(m_minValidity, &Task::minValidity);
    connectLimit(m_minSuccess, &Task::minSuccess);
    connectLimit(m_runs, &Task::runs);
}

TaskForm::~TaskForm() = default;

QSpinBox *TaskForm::limitSpin(const char *name, int none, int max, const QString &toolTip)
{
    auto *spin = new RangeSpinBox(this);
    spin->setObjectName(QLatin1String(name));
    spin->setRange(none, max);
    spin->setSpecialValueText(tr("none"));
    spin->setToolTip(toolTip);
    // One edit when a value is committed (Enter, focus out, an arrow), not per key typed;
    // a number out of the range is refused, not made into another.
    connect(spin, &RangeSpinBox::refused, this, &TaskForm::showMessage);
    spin->setAccelerated(true);
    return spin;
}

void TaskForm::connectLimit(QSpinBox *spin, std::optional<int> Task::*field)
{
    connect(spin, &QSpinBox::valueChanged, this, [this, spin, field](int value) {
        const std::optional<int> limit =
            value == spin->minimum() ? std::nullopt : std::optional<int>(value);
        change([&](Task &t) {
            t.*field = limit;
            return true;
        });
    });
}

std::optional<Task> TaskForm::current() const
{
    Document *doc = document();
    std::optional<Task> t = doc ? doc->model().task(elementId()) : std::nullopt;
    if (t && t->deleted)
        return std::nullopt;
    return t;
}

void TaskForm::refresh()
{
    Document *doc = document();
    const std::optional<Task> t = current();
    setEnabled(t.has_value());
    if (!t)
        return;
    const bool editable = !doc->isReadOnly();
    showNameAndDesc(t->name, t->desc);

    const int row = m_context->currentRow();
    {
        const QSignalBlocker blocker(m_context);
        m_context->clear();
        for (qsizetype i = 0; i < t->context.size(); ++i) {
            const Id g = t->context[i];
            auto *item = new QListWidgetItem(
                Icons::group(), QStringLiteral("%1. %2").arg(i + 1).arg(doc->names().group(g)),
                m_context);
            item->setData(Qt::UserRole, g);
        }
        m_context->setCurrentRow(std::min(row, int(m_context->count()) - 1));
    }
    QList<NameChooser::Item> groups;
    for (const Group &g : doc->model().groups())
        if (!g.deleted && !t->context.contains(g.id))
            groups.append({doc->model().groupLabel(g.id), g.id, Icons::group(), g.desc});
    const QCollator collator = Document::nameCollator();
    std::sort(groups.begin(), groups.end(),
              [&](const auto &a, const auto &b) { return collator.compare(a.name, b.name) < 0; });
    m_group->setItems(groups);
    m_group->setEnabled(editable);
    m_addGroup->setEnabled(editable);

    QList<ScriptFact> goal;
    for (Id p : t->goal)
        goal.append({p, false});
    m_goal->setDocument(doc);
    m_goal->setFacts(goal);
    m_goal->setEditable(editable);

    {
        const QSignalBlocker blocker(m_expect);
        m_expect->setCurrentIndex(m_expect->findData(int(t->expect)));
    }
    m_expect->setEnabled(editable);
    const std::pair<QSpinBox *, std::optional<int>> limits[] = {{m_maxSteps, t->maxSteps},
                                                                {m_minValidity, t->minValidity},
                                                                {m_minSuccess, t->minSuccess},
                                                                {m_runs, t->runs}};
    for (const auto &[spin, value] : limits) {
        const QSignalBlocker blocker(spin);
        spin->setValue(value.value_or(spin->minimum()));
        spin->setReadOnly(!editable);
    }
    updateButtons();
}

void TaskForm::updateButtons()
{
    const bool editable = document() && !document()->isReadOnly();
    const int row = m_context->currentRow();
    m_up->setEnabled(editable && row > 0);
    m_down->setEnabled(editable && row >= 0 && row + 1 < m_context->count());
    m_removeGroup->setEnabled(editable && row >= 0);
}

bool TaskForm::focusPart(const check::Field &field)
{
    switch (field.part) {
    case check::Part::Context:
        if (field.index < 1 || field.index > m_context->count())
            return false;
        m_context->setCurrentRow(int(field.index) - 1);
        m_context->setFocus();
        form::ensureVisible(m_context);
        return true;
    case check::Part::Goal:
        return m_goal->focusRow(int(field.index) - 1);
    default:
        return false;
    }
}

bool TaskForm::change(const std::function<bool(Task &)> &how)
{
    return changeElement(current(), how, [&](const Task &t) { return model().updateTask(t); });
}

bool TaskForm::addGroup(Id group)
{
    return change([&](Task &t) {
        if (t.context.contains(group)) {
            showMessage(tr("%1 is already in the context.").arg(model().groupLabel(group)));
            return false;
        }
        t.context << group;
        return true;
    });
}

bool TaskForm::moveGroup(int position, int delta)
{
    const bool ok = change([&](Task &t) {
        const int to = position + delta;
        if (position < 0 || position >= t.context.size() || to < 0 || to >= t.context.size())
            return false;
        t.context.swapItemsAt(position, to);
        return true;
    });
    // The moved group stays selected, so it can be moved again.
    if (ok) {
        const QSignalBlocker blocker(m_context);
        m_context->setCurrentRow(position + delta);
    }
    return ok;
}

bool TaskForm::removeGroup(int position)
{
    return change([&](Task &t) {
        if (position < 0 || position >= t.context.size())
            return false;
        t.context.removeAt(position);
        return true;
    });
}

bool TaskForm::addGoal(Id predicate, const QList<Id> &terms)
{
    Document *doc = document();
    const std::optional<Task> old = current();
    if (!old || doc->isReadOnly())
        return false;
    Model &m = model();
    if (const std::optional<Id> existing = m.findProp(predicate, terms);
        existing && old->goal.contains(*existing)) {
        showMessage(tr("%1 is already a goal.").arg(doc->factText(*existing)));
        return false;
    }
    // A goal no prop states yet needs a new prop: both in one edit, one undo step.
    return perform(m.edit(Model::tr("Change task %1").arg(old->name), [&](Writer &) -> Result<Id> {
        const Result<Id> prop = FactPicker::propFor(m, predicate, terms);
        if (!prop)
            return Error{prop.error()};
        Task t = *old;
        t.goal << *prop;
        if (Result<Edit> e = m.updateTask(t); !e)
            return Error{e.error()};
        return t.id;
    }));
}

bool TaskForm::removeGoal(int row)
{
    return change([&](Task &t) {
        if (row < 0 || row >= t.goal.size())
            return false;
        t.goal.removeAt(row);
        return true;
    });
}

void TaskForm::clearInput()
{
    // A goal or a group half typed for the last task would be added to this one.
    m_goal->picker()->clear();
    m_group->setText({});
}

void TaskForm::applyName()
{
    const QString name = nameEdit()->text().trimmed();
    change([&](Task &t) {
        t.name = name;
        return true;
    });
}

void TaskForm::applyDesc()
{
    const QString desc = descEdit()->text();
    change([&](Task &t) {
        t.desc = desc;
        return true;
    });
}

} // namespace sema::ui
