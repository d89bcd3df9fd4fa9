#include "scriptform.h"

#include "document.h"
#include "factlist.h"
#include "factpicker.h"
#include "formutil.h"
#include "namechooser.h"
#include "scriptstepwidget.h"
#include "termpicker.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace sema::ui {

ScriptForm::ScriptForm(QWidget *parent)
    : ElementForm(
          QStringLiteral("script"), tr("What the plan achieves (up to 255 characters)"), parent)
    , m_precondition(new FactList(this))
    , m_stepsLayout(new QVBoxLayout)
    , m_newStep(new NameChooser(this))
    , m_addStep(new QPushButton(tr("Add Step"), this))
{
    m_precondition->setObjectName(QStringLiteral("scriptPrecondition"));
    m_precondition->setEmptyText(tr("No precondition: the plan may start anywhere."));
    m_newStep->setObjectName(QStringLiteral("newStep"));
    m_newStep->setPlaceholderText(tr("Add a step: an Action rule or a plan"));
    m_addStep->setObjectName(QStringLiteral("addStep"));

    auto *fields = new QFormLayout;
    fields->addRow(tr("&Name:"), nameEdit());
    fields->addRow(tr("&Description:"), descEdit());
    body()->addLayout(fields);

    auto *pre = new QGroupBox(tr("Precondition (step 0)"), this);
    auto *preLayout = new QVBoxLayout(pre);
    preLayout->addWidget(m_precondition);
    body()->addWidget(pre);

    m_stepsLayout->setSpacing(6);
    body()->addLayout(m_stepsLayout);
    auto *add = new QHBoxLayout;
    add->addWidget(m_newStep, 1);
    add->addWidget(m_addStep);
    body()->addLayout(add);
    body()->addWidget(form::caption(
        this, tr("A new step binds each parameter to its type: choose the terms it acts on.")));
    body()->addStretch(1);

    connectFacts(m_precondition, [] { return 0; });
    auto addChosen = [this] {
        const QVariant key = m_newStep->key();
        if (!key.isValid()) {
            showMessage(
                m_newStep->text().trimmed().isEmpty()
                    ? tr("Choose the new step's Action rule or plan.")
                    : tr("There is no Action rule or plan “%1”.").arg(m_newStep->text().trimmed()));
            return;
        }
        const auto [isScript, id] = ScriptStepWidget::action(key);
        if (addStep(isScript, id))
            m_newStep->setText({});
    };
    connect(m_addStep, &QPushButton::clicked, this, addChosen);
    connect(m_newStep->lineEdit(), &QLineEdit::returnPressed, this, addChosen);
}

ScriptForm::~ScriptForm() = default;

std::optional<Script> ScriptForm::current() const
{
    Document *doc = document();
    std::optional<Script> s = doc ? doc->model().script(elementId()) : std::nullopt;
    if (s && s->deleted)
        return std::nullopt;
    return s;
}

void ScriptForm::connectFacts(FactList *list, const std::function<int()> &stepNo)
{
    connect(list, &FactList::controlToggled, this,
            [this, stepNo](int row, bool on) { setControl(stepNo(), row, on); });
    connect(list, &FactList::removeRequested, this,
            [this, stepNo](int row) { removeFact(stepNo(), row); });
    connect(list, &FactList::factChosen, this,
            [this, list, stepNo](Id predicate, const QList<Id> &terms) {
                if (addFact(stepNo(), predicate, terms))
                    list->picker()->nextFact();
            });
}

ScriptStepWidget *ScriptForm::makeStep()
{
    auto *w = new ScriptStepWidget(this);
    auto index = [this, w] {
        return stepOf(w);
    };
    connect(w, &ScriptStepWidget::actionChosen, this,
            [this, index](bool isScript, Id id) { setAction(index(), isScript, id); });
    connect(w, &ScriptStepWidget::termChosen, this,
            [this, index](int param, Id term) { setStepTerm(index(), param, term); });
    connect(w, &ScriptStepWidget::moveRequested, this,
            [this, index](int delta) { moveStep(index(), delta); });
    connect(w, &ScriptStepWidget::removeRequested, this, [this, index] { removeStep(index()); });
    connect(w, &ScriptStepWidget::problem, this, &ScriptForm::showMessage);
    connect(w, &ScriptStepWidget::openRequested, this, [this](bool isScript, Id id) {
        Q_EMIT openElement({isScript ? ElementKind::Script : ElementKind::Rule, id});
    });
    connectFacts(w->facts(), [index] { return index() + 1; });
    m_stepsLayout->addWidget(w);
    return w;
}

int ScriptForm::stepOf(const QObject *widget) const
{
    return int(m_steps.indexOf(static_cast<ScriptStepWidget *>(const_cast<QObject *>(widget))));
}

void ScriptForm::refresh()
{
    Document *doc = document();
    const std::optional<Script> s = current();
    setEnabled(s.has_value());
    if (!s)
        return;
    const bool editable = !doc->isReadOnly();
    showNameAndDesc(s->name, s->desc);
    m_precondition->setDocument(doc);
    m_precondition->setFacts(s->precondition);
    m_precondition->setEditable(editable);

    while (m_steps.size() > s->steps.size()) {
        // Later: the step's own button may be what asked for this refresh.
        ScriptStepWidget *gone = m_steps.takeLast();
        gone->hide();
        gone->deleteLater();
    }
    while (m_steps.size() < s->steps.size())
        m_steps << makeStep();
    const QList<NameChooser::Item> actions = ScriptStepWidget::actionItems(*doc);
    for (qsizetype i = 0; i < s->steps.size(); ++i)
        m_steps[i]->setStep(doc, int(i + 1), int(s->steps.size()), s->steps[i], actions, editable);
    m_newStep->setItems(actions);
    m_newStep->setEnabled(editable);
    m_addStep->setEnabled(editable);
}

bool ScriptForm::focusPart(const check::Field &field)
{
    switch (field.part) {
    case check::Part::Count:
        m_newStep->setFocus();
        form::ensureVisible(m_newStep);
        return true;
    case check::Part::Step:
        if (ScriptStepWidget *w = stepWidget(int(field.index) - 1)) {
            w->actionChooser()->setFocus();
            form::ensureVisible(w);
            return true;
        }
        return false;
    case check::Part::Condition: {
        FactList *list = field.index == 0 ? m_precondition
                         : stepWidget(int(field.index) - 1)
                             ? stepWidget(int(field.index) - 1)->facts()
                             : nullptr;
        return list && list->focusProp(field.sub);
    }
    default:
        return false;
    }
}

bool ScriptForm::change(const std::function<bool(Script &)> &how)
{
    return changeElement(current(), how, [&](const Script &s) { return model().updateScript(s); });
}

QList<ScriptFact> *ScriptForm::factsOf(Script &script, int stepNo) const
{
    if (stepNo == 0)
        return &script.precondition;
    if (stepNo >= 1 && stepNo <= script.steps.size())
        return &script.steps[stepNo - 1].facts;
    return nullptr;
}

QList<Id> ScriptForm::bindTerms(const Rule &rule, const QList<Id> &old) const
{
    QList<Id> terms;
    for (qsizetype i = 0; i < rule.params.size(); ++i) {
        const RuleParam &p = rule.params[i];
        const Id was = old.value(i);
        terms << (!p.isConstant() && was && model().fits(was, p.typeTermId) ? was : p.typeTermId);
    }
    return terms;
}

bool ScriptForm::setAction(int step, bool isScript, Id id)
{
    const std::optional<Rule> rule = isScript ? std::nullopt : model().rule(id);
    return change([&](Script &s) {
        if (step < 0 || step >= s.steps.size())
            return false;
        ScriptStep &st = s.steps[step];
        st.terms = rule ? bindTerms(*rule, st.terms) : QList<Id>{};
        st.isScript = isScript;
        st.ruleOrScriptId = id;
        return true;
    });
}

bool ScriptForm::setStepTerm(int step, int param, Id term)
{
    return change([&](Script &s) {
        if (step < 0 || step >= s.steps.size() || param < 0 || param >= s.steps[step].terms.size())
            return false;
        s.steps[step].terms[param] = term;
        return true;
    });
}

bool ScriptForm::addStep(bool isScript, Id id)
{
    const std::optional<Rule> rule = isScript ? std::nullopt : model().rule(id);
    return change([&](Script &s) {
        ScriptStep st;
        st.isScript = isScript;
        st.ruleOrScriptId = id;
        if (rule)
            st.terms = bindTerms(*rule, {});
        s.steps << st;
        return true;
    });
}

bool ScriptForm::moveStep(int step, int delta)
{
    return change([&](Script &s) {
        const int to = step + delta;
        if (step < 0 || step >= s.steps.size() || to < 0 || to >= s.steps.size())
            return false;
        s.steps.swapItemsAt(step, to);
        return true;
    });
}

bool ScriptForm::removeStep(int step)
{
    return change([&](Script &s) {
        if (step < 0 || step >= s.steps.size())
            return false;
        s.steps.removeAt(step);
        return true;
    });
}

bool ScriptForm::setControl(int stepNo, int row, bool control)
{
    return change([&](Script &s) {
        QList<ScriptFact> *facts = factsOf(s, stepNo);
        if (!facts || row < 0 || row >= facts->size())
            return false;
        (*facts)[row].control = control;
        return true;
    });
}

bool ScriptForm::removeFact(int stepNo, int row)
{
    return change([&](Script &s) {
        QList<ScriptFact> *facts = factsOf(s, stepNo);
        if (!facts || row < 0 || row >= facts->size())
            return false;
        facts->removeAt(row);
        return true;
    });
}

bool ScriptForm::addFact(int stepNo, Id predicate, const QList<Id> &terms)
{
    Document *doc = document();
    const std::optional<Script> old = current();
    if (!old || doc->isReadOnly())
        return false;
    Script s = *old;
    if (QList<ScriptFact> *facts = factsOf(s, stepNo); !facts)
        return false;
    Model &m = model();
    // A fact no prop states yet needs a new prop: both in one edit, one undo step,
    // described as the model describes the script's change.
    return perform(
        m.edit(Model::tr("Change script %1").arg(old->name), [&](Writer &) -> Result<Id> {
            const Result<Id> prop = FactPicker::propFor(m, predicate, terms);
            if (!prop)
                return Error{prop.error()};
            factsOf(s, stepNo)->append({*prop, false});
            if (Result<Edit> e = m.updateScript(s); !e)
                return Error{e.error()};
            return s.id;
        }));
}

void ScriptForm::clearInput()
{
    // A fact or a step half typed for the last script would be added to this one.
    m_precondition->picker()->clear();
    for (ScriptStepWidget *step : std::as_const(m_steps))
        step->facts()->picker()->clear();
    m_newStep->setText({});
}

void ScriptForm::applyName()
{
    const QString name = nameEdit()->text().trimmed();
    change([&](Script &s) {
        s.name = name;
        return true;
    });
}

void ScriptForm::applyDesc()
{
    const QString desc = descEdit()->text();
    change([&](Script &s) {
        s.desc = desc;
        return true;
    });
}

} // namespace sema::ui
