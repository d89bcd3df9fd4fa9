#include "scriptstepwidget.h"

#include "document.h"
#include "factlist.h"
#include "formutil.h"
#include "icons.h"
#include "termpicker.h"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace sema::ui {

namespace {

constexpr int TermColumns = 3;

void dropLater(QWidget *w)
{
    if (!w)
        return;
    w->hide();
    w->deleteLater();
}

} // namespace

ScriptStepWidget::ScriptStepWidget(QWidget *parent)
    : QGroupBox(parent)
    , m_action(new NameChooser(this))
    , m_open(form::toolButton(this, QStringLiteral("→"), tr("Open this rule or plan")))
    , m_up(form::toolButton(this, QStringLiteral("↑"), tr("Move this step up")))
    , m_down(form::toolButton(this, QStringLiteral("↓"), tr("Move this step down")))
    , m_remove(form::toolButton(this, QStringLiteral("✕"), tr("Remove this step")))
    , m_termGrid(new QGridLayout)
    , m_subPlanNote(form::caption(this, tr("A sub-plan: it runs its own steps here.")))
    , m_factsCaption(form::caption(this, tr("Checked after the step:")))
    , m_facts(new FactList(this))
{
    m_action->setObjectName(QStringLiteral("stepAction"));
    m_action->setPlaceholderText(tr("An Action rule or a plan: type its name"));
    m_action->setToolTip(tr("What the step does: an Action rule applied to terms, or a sub-plan"));
    m_facts->setEmptyText(tr("Nothing is checked after this step."));

    auto *layout = new QVBoxLayout(this);
    layout->setSpacing(4);
    auto *header = new QHBoxLayout;
    header->setSpacing(2);
    header->addWidget(m_action, 1);
    header->addWidget(m_open);
    header->addSpacing(6);
    header->addWidget(m_up);
    header->addWidget(m_down);
    header->addWidget(m_remove);
    layout->addLayout(header);
    m_termGrid->setHorizontalSpacing(6);
    m_termGrid->setVerticalSpacing(0);
    layout->addLayout(m_termGrid);
    layout->addWidget(m_subPlanNote);
    layout->addWidget(m_factsCaption);
    layout->addWidget(m_facts);

    connect(m_action, &NameChooser::keyChosen, this, &ScriptStepWidget::commitAction);
    connect(m_action->lineEdit(), &QLineEdit::editingFinished, this, [this] {
        // Leaving the chooser is not choosing: a changed action rebinds the terms.
        if (!m_action->hasFocus() &&
            action(m_action->key()) != std::pair{m_step.isScript, m_step.ruleOrScriptId})
            m_action->setKey(actionKey(m_step.isScript, m_step.ruleOrScriptId));
    });
    connect(m_open, &QToolButton::clicked, this,
            [this] { Q_EMIT openRequested(m_step.isScript, m_step.ruleOrScriptId); });
    connect(m_up, &QToolButton::clicked, this, [this] { Q_EMIT moveRequested(-1); });
    connect(m_down, &QToolButton::clicked, this, [this] { Q_EMIT moveRequested(1); });
    connect(m_remove, &QToolButton::clicked, this, &ScriptStepWidget::removeRequested);
}

ScriptStepWidget::~ScriptStepWidget() = default;

QVariant ScriptStepWidget::actionKey(bool isScript, Id id)
{
    // IDs are positive: a script is keyed by its negated ID.
    return QVariant::fromValue<qint64>(isScript ? -id : id);
}

std::pair<bool, Id> ScriptStepWidget::action(const QVariant &key)
{
    if (!key.isValid())
        return {false, 0};
    const qint64 k = key.toLongLong();
    return {k < 0, k < 0 ? -k : k};
}

QList<NameChooser::Item> ScriptStepWidget::actionItems(const Document &document)
{
    const QCollator collator = Document::nameCollator();
    auto byName = [&](const NameChooser::Item &a, const NameChooser::Item &b) {
        return collator.compare(a.name, b.name) < 0;
    };
    QList<NameChooser::Item> rules, scripts;
    for (const Rule &r : document.model().rules()) {
        // A reflex (an Action with no effects) is fired by the Monitor, never a plan step.
        if (r.typeId != int(RuleType::Action) || r.deleted ||
            (r.section(Section::EffectAdd).isEmpty() && r.section(Section::EffectDel).isEmpty()))
            continue;
        QStringList params;
        for (const RuleParam &p : r.params)
            params << (p.isConstant()
                           ? document.termName(p.typeTermId)
                           : document.termName(p.typeTermId) + QLatin1Char(' ') + p.varName);
        QString tip = tr("Action %1(%2)").arg(r.name, params.join(QStringLiteral(", ")));
        if (!r.desc.isEmpty())
            tip += QLatin1Char('\n') + r.desc;
        rules.append({r.name, actionKey(false, r.id), Icons::rule(r.typeId), tip});
    }
    for (const Script &s : document.model().scripts()) {
        if (s.deleted)
            continue;
        QString tip = tr("Plan %1, %n step(s)", nullptr, int(s.steps.size())).arg(s.name);
        if (!s.desc.isEmpty())
            tip += QLatin1Char('\n') + s.desc;
        scripts.append({s.name, actionKey(true, s.id), Icons::script(), tip});
    }
    std::sort(rules.begin(), rules.end(), byName);
    std::sort(scripts.begin(), scripts.end(), byName);
    return rules + scripts;
}

void ScriptStepWidget::commitAction()
{
    const QVariant key = m_action->key();
    if (!key.isValid()) {
        Q_EMIT problem(tr("There is no Action rule or plan “%1”.").arg(m_action->text().trimmed()));
        return;
    }
    const auto [isScript, id] = action(key);
    if (isScript != m_step.isScript || id != m_step.ruleOrScriptId)
        Q_EMIT actionChosen(isScript, id);
}

void ScriptStepWidget::setStep(const Document *document,
                               int number,
                               int count,
                               const ScriptStep &step,
                               const QList<NameChooser::Item> &actions,
                               bool editable)
{
    m_number = number;
    m_step = step;
    setTitle(tr("Step %1").arg(number));
    QList<NameChooser::Item> items = actions;
    const QVariant key = actionKey(step.isScript, step.ruleOrScriptId);
    // A step may name what the list does not offer (a reflex, a Logic rule in a file
    // from elsewhere): it is still shown by its name.
    if (std::none_of(items.cbegin(), items.cend(), [&](const auto &i) { return i.key == key; })) {
        const Model &m = document->model();
        QString name;
        if (step.isScript) {
            if (const std::optional<Script> sc = m.script(step.ruleOrScriptId))
                name = sc->name;
        } else if (const std::optional<Rule> r = m.rule(step.ruleOrScriptId)) {
            name = r->name;
        }
        if (!name.isEmpty())
            items.append({name, key, step.isScript ? Icons::script() : Icons::rules(), {}});
    }
    m_action->setItems(items);
    if (!m_action->hasFocus() ||
        action(m_action->key()) == std::pair{step.isScript, step.ruleOrScriptId})
        m_action->setKey(key);
    if (m_action->text().isEmpty() && !m_action->hasFocus())
        m_action->setText(tr("(a rule or plan that no longer exists)"));
    m_action->setEnabled(editable);
    m_up->setEnabled(editable && number > 1);
    m_down->setEnabled(editable && number < count);
    m_remove->setEnabled(editable);

    const std::optional<Rule> rule =
        step.isScript ? std::nullopt : document->model().rule(step.ruleOrScriptId);
    m_open->setEnabled(step.isScript ? document->model().script(step.ruleOrScriptId).has_value()
                                     : rule.has_value());
    m_subPlanNote->setVisible(step.isScript);
    rebuildTerms(document, rule.value_or(Rule{}));
    for (qsizetype i = 0; i < m_terms.size(); ++i) {
        const Param &p = m_terms[i];
        const Id t = step.terms.value(i);
        const QString name = t ? document->termName(t) : QString();
        if (p.picker) {
            if (p.picker->text() != name)
                p.picker->setText(name);
            p.picker->setReadOnly(!editable);
        } else if (p.fixed) {
            p.fixed->setText(name);
        }
    }
    m_facts->setDocument(document);
    m_facts->setFacts(step.facts);
    m_factsCaption->setVisible(!step.facts.isEmpty());
    m_facts->setEditable(editable);
}

void ScriptStepWidget::rebuildTerms(const Document *document, const Rule &rule)
{
    if (rule.id == m_termsFor && rule.params == m_termsParams) {
        // The same parameters: only what fits them may have changed.
        for (qsizetype i = 0; i < m_terms.size(); ++i)
            if (m_terms[i].picker)
                m_terms[i].picker->setCandidates(document, rule.params[i].typeTermId);
        return;
    }
    for (const Param &p : std::as_const(m_terms)) {
        dropLater(p.caption);
        dropLater(p.picker);
        dropLater(p.fixed);
    }
    m_terms.clear();
    m_termsFor = rule.id;
    m_termsParams = rule.params;
    for (qsizetype i = 0; i < rule.params.size(); ++i) {
        const RuleParam &rp = rule.params[i];
        const QString type = document->termName(rp.typeTermId);
        Param p;
        p.caption =
            form::caption(this, rp.isConstant() ? tr("fixed constant")
                                                : QStringLiteral("%1 %2").arg(rp.varName, type));
        p.caption->setWordWrap(false);
        if (rp.isConstant()) {
            p.fixed = new QLineEdit(this);
            p.fixed->setReadOnly(true);
            p.fixed->setEnabled(false);
            p.fixed->setToolTip(tr("A fixed constant parameter of the rule: always %1").arg(type));
        } else {
            p.picker = new TermPicker(this);
            p.picker->setObjectName(QStringLiteral("stepTerm%1").arg(i + 1));
            p.picker->setCandidates(document, rp.typeTermId);
            p.picker->setPlaceholderText(type);
            p.picker->setToolTip(tr("%1: %2 or a term below it").arg(rp.varName, type));
            p.picker->setMinimumWidth(90);
            const int param = int(i);
            form::connectPicker(
                p.picker, this,
                [this, param]() -> std::optional<Id> {
                    if (param < m_step.terms.size())
                        return m_step.terms[param];
                    return std::nullopt;
                },
                [this, param](Id t) { Q_EMIT termChosen(param, t); },
                [this](const QString &message) { Q_EMIT problem(message); });
        }
        const int row = int(i / TermColumns) * 2, column = int(i % TermColumns);
        m_termGrid->addWidget(p.caption, row, column);
        m_termGrid->addWidget(p.picker ? static_cast<QWidget *>(p.picker) : p.fixed, row + 1,
                              column);
        m_terms << p;
    }
    for (int c = 0; c < TermColumns; ++c)
        m_termGrid->setColumnStretch(c, 1);
}

} // namespace sema::ui
