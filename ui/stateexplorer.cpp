#include "stateexplorer.h"

#include "document.h"
#include "icons.h"
#include "planjob.h"
#include "reason/planformat.h"
#include "reason/stepper.h"
#include "reason/world.h"

#include <QCheckBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace sema::ui {

namespace {

constexpr int IndexRole = Qt::UserRole;
const QColor addedColor(0xdc, 0xf2, 0xdc);
const QColor removedColor(0xc0, 0x39, 0x2b);

QString typeName(RuleType t)
{
    switch (t) {
    case RuleType::Logic:
        return StateExplorer::tr("Logic");
    case RuleType::Action:
        return StateExplorer::tr("Action");
    case RuleType::Event:
        return StateExplorer::tr("Event");
    }
    return {};
}

} // namespace

StateExplorer::StateExplorer(QWidget *parent)
    : QWidget(parent)
    , m_summary(new QLabel(this))
    , m_filter(new QLineEdit(this))
    , m_showMap(new QCheckBox(this))
    , m_showUnchanged(new QCheckBox(this))
    , m_state(new QTreeWidget(this))
    , m_applicable(new QTreeWidget(this))
    , m_path(new QListWidget(this))
    , m_apply(new QPushButton(this))
    , m_back(new QPushButton(this))
    , m_next(new QPushButton(this))
    , m_reset(new QPushButton(this))
    , m_stateLabel(new QLabel(this))
    , m_applicableLabel(new QLabel(this))
    , m_pathLabel(new QLabel(this))
{
    m_state->setObjectName(QStringLiteral("explorerState"));
    m_applicable->setObjectName(QStringLiteral("explorerApplicable"));
    m_path->setObjectName(QStringLiteral("explorerPath"));
    m_state->setRootIsDecorated(false);
    m_state->setAlternatingRowColors(true);
    m_state->setColumnCount(3);
    m_state->setSortingEnabled(false);
    m_applicable->setColumnCount(3);
    m_applicable->setAlternatingRowColors(true);
    for (QTreeWidget *tree : {m_state, m_applicable}) {
        tree->header()->setStretchLastSection(false);
        tree->header()->setSectionResizeMode(0, QHeaderView::Stretch);
        tree->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
        tree->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    }
    m_summary->setWordWrap(true);

    auto *left = new QWidget(this);
    auto *leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(m_stateLabel);
    leftLayout->addWidget(m_state, 1);
    auto *right = new QWidget(this);
    auto *rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    rightLayout->addWidget(m_applicableLabel);
    rightLayout->addWidget(m_applicable, 3);
    rightLayout->addWidget(m_pathLabel);
    rightLayout->addWidget(m_path, 1);
    auto *splitter = new QSplitter(this);
    splitter->addWidget(left);
    splitter->addWidget(right);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 1);

    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_apply);
    buttons->addWidget(m_back);
    buttons->addWidget(m_next);
    buttons->addWidget(m_reset);
    buttons->addSpacing(12);
    buttons->addWidget(m_filter, 1);
    buttons->addWidget(m_showMap);
    buttons->addWidget(m_showUnchanged);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_summary);
    layout->addLayout(buttons);
    layout->addWidget(splitter, 1);

    connect(m_apply, &QPushButton::clicked, this, [this] {
        if (const QTreeWidgetItem *item = m_applicable->currentItem())
            applyRow(item->data(0, IndexRole).toInt());
    });
    connect(m_applicable, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem *item) {
        if (item->data(0, IndexRole).isValid())
            applyRow(item->data(0, IndexRole).toInt());
    });
    connect(m_applicable, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem *item) {
        m_apply->setEnabled(item && item->data(0, IndexRole).isValid());
    });
    m_filter->setClearButtonEnabled(true);
    m_filter->setObjectName(QStringLiteral("explorerFilter"));
    connect(m_filter, &QLineEdit::textChanged, this, &StateExplorer::display);
    connect(m_showMap, &QCheckBox::toggled, this, &StateExplorer::display);
    connect(m_showUnchanged, &QCheckBox::toggled, this, &StateExplorer::display);
    connect(m_back, &QPushButton::clicked, this, &StateExplorer::back);
    connect(m_next, &QPushButton::clicked, this, &StateExplorer::nextPlanStep);
    connect(m_reset, &QPushButton::clicked, this, &StateExplorer::reset);
    connect(m_state, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem *item) {
        if (m_world && item->data(0, IndexRole).isValid())
            Q_EMIT openRequested(
                factElement(*m_world, m_context, item->data(0, IndexRole).value<reason::FactId>()));
    });
    connect(m_path, &QListWidget::itemActivated, this, [this](QListWidgetItem *item) {
        Q_EMIT openRequested({check::Kind::Rule, item->data(IndexRole).toLongLong(), 0});
    });
    retranslate();
    display();
}

StateExplorer::~StateExplorer() = default;

void StateExplorer::setDocument(const Document *document)
{
    m_document = document;
    m_context.clear();
    m_plan.clear();
    rebuild();
}

void StateExplorer::setContext(const QList<Id> &context)
{
    if (context != m_context)
        m_plan.clear(); // the plan was for another context
    m_context = context;
    rebuild();
}

void StateExplorer::setPlan(const QList<std::pair<Id, QList<Id>>> &steps)
{
    m_plan = steps;
    display();
}

void StateExplorer::reset()
{
    rebuild();
}

void StateExplorer::rebuild()
{
    m_stepper.reset();
    m_world.reset();
    // Reading the whole model is for when the explorer is looked at.
    m_dirty = !isVisible();
    if (m_dirty) {
        display();
        return;
    }
    if (m_document) {
        m_world = std::make_unique<reason::World>(m_document->model());
        m_stepper = std::make_unique<reason::StateStepper>(*m_world, m_context);
    }
    display();
}

int StateExplorer::depth() const
{
    return m_stepper ? m_stepper->depth() : 0;
}

bool StateExplorer::applyRow(int row)
{
    if (!m_stepper)
        return false;
    const std::vector<reason::Applicable> all = m_stepper->applicable();
    if (row < 0 || row >= static_cast<int>(all.size()))
        return false;
    m_stepper->apply(all[static_cast<std::size_t>(row)].rule);
    display();
    return true;
}

bool StateExplorer::back()
{
    if (!m_stepper || !m_stepper->back())
        return false;
    display();
    return true;
}

// The plan's next step from where the state is: the step after the bindings
// applied so far, when they are the plan's own.
bool StateExplorer::nextPlanStep()
{
    if (!m_stepper)
        return false;
    if (!onPlan())
        return false;
    const int done = m_stepper->depth();
    const auto &[rule, terms] = m_plan[done];
    if (!m_stepper->apply(rule, terms))
        return false;
    display();
    return true;
}

bool StateExplorer::onPlan() const
{
    if (!m_stepper || m_stepper->depth() >= m_plan.size())
        return false;
    const std::vector<reason::GroundRule> path = m_stepper->path();
    for (std::size_t i = 0; i < path.size(); ++i)
        if (path[i].rule != m_plan[qsizetype(i)].first ||
            path[i].binding != m_plan[qsizetype(i)].second)
            return false;
    return true;
}

QStringList StateExplorer::stateTexts() const
{
    QStringList out;
    for (int i = 0; i < m_state->topLevelItemCount(); ++i)
        out << m_state->topLevelItem(i)->text(0);
    return out;
}

void StateExplorer::display()
{
    m_state->clear();
    m_applicable->clear();
    m_path->clear();
    const bool ready = m_stepper != nullptr;
    m_apply->setEnabled(false);
    m_back->setEnabled(ready && m_stepper->depth() > 0);
    m_next->setEnabled(onPlan());
    m_reset->setEnabled(ready);
    if (!ready) {
        m_summary->setText(tr("Open a model and choose a context to explore its states."));
        return;
    }
    const reason::PlanPrinter printer(*m_world, m_document->notationLanguage());
    const reason::Validities &state = m_stepper->state();
    const std::vector<reason::FactId> &added =
        m_stepper->depth() ? m_stepper->added() : std::vector<reason::FactId>();
    // The facts by their text, so that a state reads the same every time.
    // The map (certain facts nothing changes) is most of a state: shown on demand.
    const reason::Grounding &g = m_stepper->grounding();
    const QString filter = m_filter->text().trimmed();
    std::vector<std::pair<QString, reason::FactId>> facts;
    int hidden = 0;
    for (const auto &[f, v] : state) {
        QString text = printer.fact(f);
        if ((!m_showMap->isChecked() && g.isMap(m_world->facts(), f) &&
             !std::binary_search(added.begin(), added.end(), f)) ||
            (!filter.isEmpty() && !text.contains(filter, Qt::CaseInsensitive))) {
            ++hidden;
            continue;
        }
        facts.emplace_back(std::move(text), f);
    }
    const QCollator collator = Document::nameCollator();
    auto byText = [&](const auto &a, const auto &b) {
        return collator.compare(a.first, b.first) < 0;
    };
    std::sort(facts.begin(), facts.end(), byText);
    int derivedCount = 0;
    for (const auto &[text, f] : facts) {
        auto *item = new QTreeWidgetItem(m_state);
        item->setText(0, text);
        item->setData(0, IndexRole, f);
        item->setText(1, QString::number(reason::validityOf(state, f)));
        item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
        if (m_stepper->derived(f)) {
            ++derivedCount;
            item->setText(2, tr("derived"));
            QFont italic = item->font(0);
            italic.setItalic(true);
            item->setFont(0, italic);
        }
        if (std::binary_search(added.begin(), added.end(), f))
            for (int c = 0; c < 3; ++c)
                item->setBackground(c, addedColor);
    }
    if (m_stepper->depth() > 0) {
        std::vector<std::pair<QString, reason::FactId>> gone;
        for (reason::FactId f : m_stepper->removed())
            gone.emplace_back(printer.fact(f), f);
        std::sort(gone.begin(), gone.end(), byText);
        for (const auto &[text, f] : gone) {
            if (!filter.isEmpty() && !text.contains(filter, Qt::CaseInsensitive))
                continue;
            auto *item = new QTreeWidgetItem(m_state);
            item->setText(0, text);
            item->setText(1, QStringLiteral("—"));
            item->setText(2, tr("made false"));
            QFont struck = item->font(0);
            struck.setStrikeOut(true);
            item->setFont(0, struck);
            for (int c = 0; c < 3; ++c)
                item->setForeground(c, removedColor);
        }
    }

    const std::vector<reason::Applicable> all = m_stepper->applicable();
    // Actions first, then events, then Logic rules: what a user steps with.
    QTreeWidgetItem *heads[3] = {nullptr, nullptr, nullptr};
    for (const RuleType t : {RuleType::Action, RuleType::Event, RuleType::Logic}) {
        QTreeWidgetItem *head = new QTreeWidgetItem(m_applicable);
        heads[static_cast<int>(t) - 1] = head;
        head->setIcon(0, Icons::rule(static_cast<int>(t)));
        head->setFirstColumnSpanned(true);
        QFont bold = head->font(0);
        bold.setBold(true);
        head->setFont(0, bold);
    }
    int unchanged = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
        const reason::Applicable &a = all[i];
        const int slot = std::clamp(static_cast<int>(a.rule.type) - 1, 0, 2);
        const QString text = printer.action(a.rule.rule, a.rule.binding);
        if (!filter.isEmpty() && !text.contains(filter, Qt::CaseInsensitive))
            continue;
        // Whether applying it changes anything: a Logic rule whose effect holds already does not.
        const bool changes = std::any_of(a.rule.add.begin(), a.rule.add.end(),
                                         [&](reason::FactId f) {
                                             return reason::validityOf(state, f) < a.validity;
                                         }) ||
                             std::any_of(a.rule.del.begin(), a.rule.del.end(),
                                         [&](reason::FactId f) { return state.contains(f); });
        if (!changes && !m_showUnchanged->isChecked()) {
            ++unchanged;
            continue;
        }
        auto *item = new QTreeWidgetItem(heads[slot]);
        item->setText(0, text);
        item->setData(0, IndexRole, static_cast<int>(i));
        item->setText(1, QString::number(a.validity));
        item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
        QString note = changes ? QString() : tr("no change");
        if (a.rule.type == RuleType::Event && a.rule.probability >= 0)
            note = tr("probability %1%").arg(a.rule.probability) +
                   (note.isEmpty() ? QString() : QStringLiteral(", ") + note);
        item->setText(2, note);
        QStringList tip;
        for (reason::FactId f : a.rule.add)
            tip << QStringLiteral("+ ") + printer.fact(f);
        for (reason::FactId f : a.rule.del)
            tip << QStringLiteral("− ") + printer.fact(f);
        item->setToolTip(0, tip.join(QLatin1Char('\n')));
        if (!changes)
            item->setForeground(0, palette().color(QPalette::Disabled, QPalette::Text));
    }
    for (int s = 0; s < 3; ++s) {
        heads[s]->setText(
            0,
            QStringLiteral("%1 (%2)").arg(typeName(RuleType(s + 1))).arg(heads[s]->childCount()));
        heads[s]->setExpanded(true);
        heads[s]->setHidden(heads[s]->childCount() == 0);
    }

    const std::vector<reason::GroundRule> path = m_stepper->path();
    for (std::size_t i = 0; i < path.size(); ++i) {
        auto *item = new QListWidgetItem(
            QStringLiteral("%1. %2").arg(i + 1).arg(printer.action(path[i].rule, path[i].binding)),
            m_path);
        item->setData(IndexRole, path[i].rule);
    }
    m_summary->setText(
        tr("%n fact(s) hold, %1 of them derived; %2 binding(s) apply.", nullptr, int(state.size()))
            .arg(derivedCount)
            .arg(all.size()) +
        (hidden || unchanged ? QLatin1Char(' ') + tr("Hidden: %1 fact(s) (the map, or the filter), "
                                                     "%2 binding(s) that change nothing.")
                                                      .arg(hidden)
                                                      .arg(unchanged)
                             : QString()) +
        (m_stepper->depth() ? QLatin1Char(' ') + tr("After %n step(s) applied by hand: what they "
                                                    "changed is highlighted.",
                                                    nullptr, m_stepper->depth())
                            : QString()));
}

void StateExplorer::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    if (m_dirty)
        rebuild();
}

void StateExplorer::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        display();
    }
    QWidget::changeEvent(event);
}

void StateExplorer::retranslate()
{
    m_state->setHeaderLabels({tr("Fact"), tr("Validity"), tr("How")});
    m_applicable->setHeaderLabels({tr("Binding"), tr("Validity"), tr("Note")});
    m_stateLabel->setText(tr("State (double-click a fact to open it)"));
    m_applicableLabel->setText(tr("Applicable bindings (double-click or Enter applies one)"));
    m_pathLabel->setText(tr("Applied so far"));
    m_apply->setText(tr("&Apply"));
    m_apply->setToolTip(tr("Apply the selected binding: step the state forward"));
    m_back->setText(tr("&Back"));
    m_back->setToolTip(tr("Undo the last binding applied here (Alt+Backspace)"));
    m_next->setText(tr("&Next Plan Step"));
    m_next->setToolTip(tr("Apply the plan's next step (F11)"));
    m_reset->setText(tr("&Reset"));
    m_reset->setToolTip(tr("Start again from the context's state"));
    // After setText, which sets the mnemonic as the shortcut.
    m_back->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Backspace));
    m_next->setShortcut(QKeySequence(Qt::Key_F11));
    m_filter->setPlaceholderText(tr("Filter facts and bindings"));
    m_showMap->setText(tr("Show the &map"));
    m_showMap->setToolTip(tr("Also show the certain facts that nothing changes (walls, doors' "
                             "places, classification)"));
    m_showUnchanged->setText(tr("Show bindings that change no&thing"));
}

} // namespace sema::ui
