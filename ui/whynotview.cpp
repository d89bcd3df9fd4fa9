#include "whynotview.h"

#include "document.h"
#include "icons.h"
#include "namechooser.h"
#include "notation/printer.h"
#include "planjob.h"
#include "reason/whynot.h"
#include "reason/world.h"

#include <QApplication>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace sema::ui {

namespace {

constexpr int RuleRole = Qt::UserRole;
constexpr int FactRole = Qt::UserRole + 1; // the check::ElementRef to open
const QColor holdsColor(0x2e, 0x7d, 0x32);
const QColor missingColor(0xc0, 0x39, 0x2b);
const QColor belowColor(0x9a, 0x67, 0x00);

QColor colorOf(reason::PreconditionVerdict::Kind k)
{
    switch (k) {
    case reason::PreconditionVerdict::Kind::Holds:
        return holdsColor;
    case reason::PreconditionVerdict::Kind::Missing:
        return missingColor;
    case reason::PreconditionVerdict::Kind::BelowThreshold:
        return belowColor;
    }
    return {};
}

} // namespace

WhyNotView::WhyNotView(QWidget *parent)
    : QWidget(parent)
    , m_rule(new NameChooser(this))
    , m_pinBox(new QWidget(this))
    , m_pinLayout(new QFormLayout(m_pinBox))
    , m_explain(new QPushButton(this))
    , m_explainGoals(new QPushButton(this))
    , m_ruleLabel(new QLabel(this))
    , m_hint(new QLabel(this))
    , m_summary(new QLabel(this))
    , m_result(new QTreeWidget(this))
{
    m_rule->setObjectName(QStringLiteral("whyRule"));
    m_result->setObjectName(QStringLiteral("whyResult"));
    m_result->setHeaderHidden(true);
    m_result->setColumnCount(1);
    m_result->setUniformRowHeights(true);
    m_ruleLabel->setBuddy(m_rule);
    m_hint->setWordWrap(true);
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_pinLayout->setContentsMargins(0, 0, 0, 0);

    auto *ruleRow = new QHBoxLayout;
    ruleRow->addWidget(m_ruleLabel);
    ruleRow->addWidget(m_rule, 1);
    ruleRow->addWidget(m_explain);
    ruleRow->addSpacing(12);
    ruleRow->addWidget(m_explainGoals);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(ruleRow);
    layout->addWidget(m_hint);
    layout->addWidget(m_pinBox);
    layout->addWidget(m_summary);
    layout->addWidget(m_result, 1);

    connect(m_rule, &NameChooser::keyChosen, this, [this] {
        showParameters();
        explainChosen();
    });
    connect(m_explain, &QPushButton::clicked, this, &WhyNotView::explainChosen);
    connect(m_explainGoals, &QPushButton::clicked, this, [this] { explainGoals(); });
    connect(m_result, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem *item) {
        if (const QVariant fact = item->data(0, FactRole); fact.isValid())
            Q_EMIT openRequested(fact.value<check::ElementRef>());
        else if (const Id rule = item->data(0, RuleRole).toLongLong())
            Q_EMIT openRequested({check::Kind::Rule, rule, 0});
    });
    retranslate();
}

WhyNotView::~WhyNotView() = default;

void WhyNotView::setDocument(const Document *document)
{
    m_document = document;
    m_result->clear();
    m_summary->clear();
    refresh();
}

void WhyNotView::setContext(const QList<Id> &context, const QList<reason::Fact> &goals)
{
    m_context = context;
    m_goals = goals;
    m_explainGoals->setEnabled(m_document && !goals.isEmpty());
}

void WhyNotView::refresh()
{
    QList<NameChooser::Item> rules;
    if (m_document)
        for (const Rule &r : m_document->model().rules())
            rules.append({r.name, r.id, Icons::rule(r.typeId), r.desc});
    const QCollator collator = Document::nameCollator();
    std::sort(rules.begin(), rules.end(),
              [&](const auto &a, const auto &b) { return collator.compare(a.name, b.name) < 0; });
    m_rule->setItems(rules);
    showParameters();
    setEnabled(m_document != nullptr);
}

// One term chooser per parameter of the chosen rule; a constant's is fixed.
void WhyNotView::showParameters()
{
    // The pins stay only for the rule they were made for.
    QList<Id> kept;
    if (m_pinnedRule == m_rule->key().toLongLong())
        for (NameChooser *pin : std::as_const(m_pins))
            kept << pin->key().toLongLong();
    m_pinnedRule = m_rule->key().toLongLong();
    while (m_pinLayout->rowCount() > 0)
        m_pinLayout->removeRow(0);
    m_pins.clear();
    const std::optional<Rule> rule = m_document && m_rule->key().isValid()
                                         ? m_document->model().rule(m_rule->key().toLongLong())
                                         : std::nullopt;
    m_pinBox->setVisible(rule.has_value());
    if (!rule)
        return;
    QList<NameChooser::Item> terms;
    for (Id t : m_document->termsByName())
        terms.append({m_document->termName(t), t, {}, {}});
    for (const RuleParam &p : rule->params) {
        auto *pin = new NameChooser(m_pinBox);
        pin->setItems(terms);
        if (p.isConstant()) {
            pin->setKey(p.typeTermId);
            pin->setEnabled(false);
        } else {
            pin->setPlaceholderText(tr("any %1").arg(m_document->termName(p.typeTermId)));
            if (kept.size() == rule->params.size())
                pin->setKey(kept[m_pins.size()] ? QVariant(kept[m_pins.size()]) : QVariant());
        }
        connect(pin, &NameChooser::keyChosen, this, &WhyNotView::explainChosen);
        m_pinLayout->addRow(
            p.isConstant()
                ? tr("%1 (constant):").arg(m_document->termName(p.typeTermId))
                : QStringLiteral("%1 %2:").arg(m_document->termName(p.typeTermId), p.varName),
            pin);
        m_pins << pin;
    }
}

bool WhyNotView::explainRule(Id rule, const QList<Id> &pins)
{
    if (!m_document || !m_document->model().rule(rule))
        return false;
    m_rule->setKey(rule);
    m_pins.clear(); // no pins kept from another rule
    showParameters();
    for (int i = 0; i < pins.size() && i < m_pins.size(); ++i)
        if (pins[i] && m_pins[i]->isEnabled())
            m_pins[i]->setKey(pins[i]);
    explainChosen();
    return true;
}

void WhyNotView::explainChosen()
{
    m_result->clear();
    if (!m_document || !m_rule->key().isValid()) {
        m_summary->setText(m_rule->text().trimmed().isEmpty()
                               ? QString()
                               : tr("There is no rule “%1”.").arg(m_rule->text().trimmed()));
        return;
    }
    QList<std::optional<Id>> fixed;
    for (NameChooser *pin : std::as_const(m_pins)) {
        if (!pin->isEnabled() || pin->text().trimmed().isEmpty()) {
            fixed << std::nullopt;
        } else if (pin->key().isValid()) {
            fixed << pin->key().toLongLong();
        } else {
            m_summary->setText(tr("There is no term “%1”.").arg(pin->text().trimmed()));
            return;
        }
    }
    QApplication::setOverrideCursor(Qt::WaitCursor);
    reason::World world(m_document->model());
    const Rule &rule = *world.rule(m_rule->key().toLongLong());
    const reason::Validities state = reason::plannerState(world, m_context);
    const reason::RuleExplanation e = reason::explainRule(world, rule, state, fixed);
    const reason::WhyPrinter printer(world, m_document->notationLanguage());
    const reason::PlanPrinter names(world, m_document->notationLanguage());
    QApplication::restoreOverrideCursor();
    if (!e.error.isEmpty()) {
        m_summary->setText(e.error);
        return;
    }
    QString summary = e.applies() ? tr("%1 applies here in %2 of %3 binding(s).")
                                  : tr("%1 applies in none of its %3 binding(s) here.%2");
    summary = e.applies() ? summary.arg(rule.name).arg(e.applying).arg(e.total)
                          : summary.arg(rule.name, QString()).arg(e.total);
    summary +=
        QLatin1Char(' ') + tr("Threshold %1. The most promising bindings first.").arg(e.threshold);
    if (e.truncated)
        summary +=
            QLatin1Char(' ') + tr("Only the first %1 bindings were judged.").arg(e.considered);
    m_summary->setText(summary);
    for (const reason::BindingExplanation &b : e.bindings) {
        auto *item = new QTreeWidgetItem(m_result);
        const QString action = names.action(rule.id, b.terms);
        item->setText(0, b.applies ? tr("%1: applies, validity %2").arg(action).arg(b.validity)
                                   : tr("%1: %n failure(s)", nullptr, b.failing()).arg(action));
        item->setIcon(0, Icons::rule(rule.typeId));
        item->setData(0, RuleRole, rule.id);
        item->setForeground(0, b.applies ? holdsColor : missingColor);
        for (const reason::TypeMismatch &m : b.mismatches) {
            auto *child = new QTreeWidgetItem(item);
            child->setText(0, printer.mismatch(rule, m));
            child->setForeground(0, missingColor);
        }
        for (const reason::PreconditionVerdict &v : b.preconditions) {
            auto *child = new QTreeWidgetItem(item);
            child->setText(0, printer.verdict(v));
            child->setForeground(0, colorOf(v.kind));
            child->setData(0, FactRole, QVariant::fromValue(factElement(world, m_context, v.fact)));
        }
        item->setExpanded(m_result->topLevelItemCount() <= 3);
    }
}

void WhyNotView::explainGoals()
{
    explainGoals(m_context, m_goals);
}

void WhyNotView::explainGoals(const QList<Id> &context, const QList<reason::Fact> &goalFacts)
{
    m_result->clear();
    if (!m_document || goalFacts.isEmpty()) {
        m_summary->setText(tr("Add a goal in the panel on the left first."));
        return;
    }
    QApplication::setOverrideCursor(Qt::WaitCursor);
    reason::World world(m_document->model());
    std::vector<reason::FactId> goals;
    for (const reason::Fact &f : goalFacts)
        goals.push_back(world.facts().intern(f));
    const reason::GoalExplanation e = reason::explainGoals(world, context, goals);
    const QStringList lines = reason::WhyPrinter(world, m_document->notationLanguage())
                                  .text(e)
                                  .split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QApplication::restoreOverrideCursor();
    m_summary->setText(e.reachable() ? tr("Every goal fact can be reached in this context.")
                                     : tr("Some goal facts can never hold in this context:"));
    // The printer indents each reason under what it explains: the tree follows.
    QList<QTreeWidgetItem *> parents;
    for (const QString &line : lines.mid(1)) {
        const qsizetype spaces = line.size() - QStringView(line).trimmed().size();
        const int depth = int(spaces / 2);
        while (parents.size() > depth)
            parents.removeLast();
        auto *item =
            parents.isEmpty() ? new QTreeWidgetItem(m_result) : new QTreeWidgetItem(parents.last());
        item->setText(0, line.trimmed());
        if (depth == 0) { // a goal's verdict
            QFont bold = item->font(0);
            bold.setBold(true);
            item->setFont(0, bold);
        }
        parents << item;
    }
    m_result->expandAll();
    if (!lines.isEmpty())
        m_summary->setText(m_summary->text() + QLatin1Char(' ') + lines.first());
}

QStringList WhyNotView::resultLines() const
{
    QStringList out;
    std::function<void(const QTreeWidgetItem *, int)> walk = [&](const QTreeWidgetItem *i, int d) {
        out << QString(2 * d, QLatin1Char(' ')) + i->text(0);
        for (int c = 0; c < i->childCount(); ++c)
            walk(i->child(c), d + 1);
    };
    for (int i = 0; i < m_result->topLevelItemCount(); ++i)
        walk(m_result->topLevelItem(i), 0);
    return out;
}

void WhyNotView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void WhyNotView::retranslate()
{
    m_ruleLabel->setText(tr("&Rule:"));
    m_rule->setPlaceholderText(tr("The rule you expected to apply"));
    m_explain->setText(tr("&Why Not?"));
    m_explain->setToolTip(tr("Judge each binding's preconditions in the context's state"));
    m_explainGoals->setText(tr("Why No &Plan?"));
    m_explainGoals->setToolTip(
        tr("Which goal facts can never hold in the context, and the earliest level of the others"));
    m_hint->setText(tr("Pin parameters to the terms you expected (leave a field empty for any "
                       "term of its type). Double-click a line to open its rule or fact."));
}

} // namespace sema::ui
