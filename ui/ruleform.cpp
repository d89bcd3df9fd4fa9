#include "ruleform.h"

#include "document.h"
#include "icons.h"
#include "rangespinbox.h"
#include "termpicker.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QSet>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace sema::ui {

namespace {

// The spin boxes' minimum stands for "no value of its own".
constexpr int NoValue = -1;

QToolButton *toolButton(QWidget *parent, const QString &tip)
{
    auto *b = new QToolButton(parent);
    b->setToolTip(tip);
    b->setFixedSize(26, 24);
    return b;
}

QWidget *page(QWidget *content, QWidget *parent)
{
    auto *w = new QWidget(parent);
    auto *layout = new QVBoxLayout(w);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addWidget(content);
    return w;
}

} // namespace

RuleForm::RuleForm(QWidget *parent)
    : ElementForm(QStringLiteral("rule"), tr("What the rule does (up to 255 characters)"), parent)
    , m_type(new QComboBox(this))
    , m_threshold(new RangeSpinBox(this))
    , m_probability(new RangeSpinBox(this))
    , m_probabilityHint(new QLabel(this))
    , m_tabs(new QTabWidget(this))
    , m_params(new QTableWidget(0, ParamColumnCount, this))
    , m_addParam(toolButton(this, tr("Add a parameter")))
    , m_removeParam(toolButton(this, tr("Remove the selected parameter")))
    , m_paramUp(toolButton(this, tr("Move the parameter up (plan steps give terms in this order)")))
    , m_paramDown(
          toolButton(this, tr("Move the parameter down (plan steps give terms in this order)")))
    , m_sections{new StatementList(this), new StatementList(this), new StatementList(this)}
{
    m_type->setObjectName(QStringLiteral("ruleType"));
    m_type->addItem(Icons::rule(int(RuleType::Logic)), tr("Logic"), int(RuleType::Logic));
    m_type->addItem(Icons::rule(int(RuleType::Action)), tr("Action"), int(RuleType::Action));
    m_type->addItem(Icons::rule(int(RuleType::Event)), tr("Event"), int(RuleType::Event));
    m_type->setItemData(0, tr("Derives facts from facts (Логика)"), Qt::ToolTipRole);
    m_type->setItemData(1, tr("What the robot can do: a plan step (Действие)"), Qt::ToolTipRole);
    m_type->setItemData(2, tr("What happens in the world, with a probability (Событие)"),
                        Qt::ToolTipRole);

    m_threshold->setObjectName(QStringLiteral("ruleThreshold"));
    m_threshold->setRange(NoValue, 100);
    m_threshold->setSpecialValueText(tr("default (%1)").arg(DefaultThreshold));
    m_threshold->setToolTip(tr("The least validity a precondition's facts need (0..100)"));
    m_probability->setObjectName(QStringLiteral("ruleProbability"));
    m_probability->setRange(NoValue, 100);
    m_probability->setSpecialValueText(tr("none"));
    m_probability->setToolTip(tr("How likely the event is to happen (0..100)"));
    m_probabilityHint->setObjectName(QStringLiteral("probabilityHint"));
    m_probabilityHint->setForegroundRole(QPalette::PlaceholderText);
    // Wrapped, not cut: in Russian it is longer than what a narrow pane leaves beside the spins.
    m_probabilityHint->setWordWrap(true);

    auto *fields = new QFormLayout;
    fields->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    auto *nameRow = new QHBoxLayout;
    nameRow->addWidget(nameEdit(), 1);
    auto *typeLabel = new QLabel(tr("&Type:"), this);
    typeLabel->setBuddy(m_type);
    nameRow->addSpacing(6);
    nameRow->addWidget(typeLabel);
    nameRow->addWidget(m_type);
    // Labels of their own: a row whose field is a layout gets a label with no buddy,
    // which would show the & of its shortcut.
    auto *nameLabel = new QLabel(tr("&Name:"), this);
    nameLabel->setBuddy(nameEdit());
    fields->addRow(nameLabel, nameRow);
    fields->addRow(tr("&Description:"), descEdit());
    auto *numbers = new QHBoxLayout;
    numbers->addWidget(m_threshold);
    numbers->addSpacing(12);
    auto *probabilityLabel = new QLabel(tr("&Probability:"), this);
    probabilityLabel->setBuddy(m_probability);
    numbers->addWidget(probabilityLabel);
    numbers->addWidget(m_probability);
    numbers->addWidget(m_probabilityHint, 1);
    auto *thresholdLabel = new QLabel(tr("T&hreshold:"), this);
    thresholdLabel->setBuddy(m_threshold);
    fields->addRow(thresholdLabel, numbers);
    body()->addLayout(fields);

    m_tabs->setObjectName(QStringLiteral("ruleTabs"));
    m_tabs->setDocumentMode(false);
    m_tabs->addTab(page(createParamsPage(), m_tabs), tr("Parameters"));
    const char *listNames[] = {"precondition", "effectAdd", "effectDel"};
    for (int s = 0; s < SectionCount; ++s) {
        m_sections[s]->setObjectName(QLatin1String(listNames[s]));
        m_tabs->addTab(page(m_sections[s], m_tabs), {});
        const Section section = Section(s + 1);
        connect(m_sections[s], &StatementList::editRequested, this,
                [this, section](const QList<Statement> &statements, StatementList::Change change) {
                    applyStatements(section, statements, change);
                });
        connect(m_sections[s], &StatementList::refused, this, &RuleForm::showMessage);
    }
    body()->addWidget(m_tabs);
    // A tall dock leaves its room under the form, not in a half-empty list.
    body()->addStretch(1);

    for (QWidget *w : std::initializer_list<QWidget *>{m_type, m_threshold, m_probability}) {
        w->setFocusPolicy(Qt::StrongFocus);
        w->installEventFilter(this);
    }
    connect(m_type, &QComboBox::activated, this, &RuleForm::applyType);
    connect(m_threshold, &QSpinBox::editingFinished, this, &RuleForm::applyThreshold);
    for (RangeSpinBox *spin : {m_threshold, m_probability})
        connect(spin, &RangeSpinBox::refused, this, &RuleForm::showMessage);
    connect(m_probability, &QSpinBox::editingFinished, this, &RuleForm::applyProbability);
    connect(m_addParam, &QToolButton::clicked, this, &RuleForm::addParam);
    connect(m_removeParam, &QToolButton::clicked, this, &RuleForm::removeCurrentParam);
    connect(m_paramUp, &QToolButton::clicked, this, [this] { moveCurrentParam(-1); });
    connect(m_paramDown, &QToolButton::clicked, this, [this] { moveCurrentParam(1); });
    connect(m_params, &QTableWidget::currentCellChanged, this, &RuleForm::updateParamButtons);
    updateParamButtons();
}

RuleForm::~RuleForm() = default; // ElementForm disconnects the fields first

std::optional<Rule> RuleForm::currentRule() const
{
    if (!document())
        return std::nullopt;
    std::optional<Rule> r = model().rule(elementId());
    if (r && r->deleted)
        return std::nullopt;
    return r;
}

QString RuleForm::sectionName(Section section) const
{
    switch (section) {
    case Section::Precondition:
        return tr("Precondition");
    case Section::EffectAdd:
        return tr("Effect+");
    case Section::EffectDel:
        return tr("Effect−");
    }
    return {};
}

void RuleForm::clearInput()
{
    // A statement being added belongs to the rule it was started in.
    for (StatementList *list : m_sections)
        list->cancelNewStatement();
}

void RuleForm::refresh()
{
    Document *doc = document();
    const std::optional<Rule> r = currentRule();
    setEnabled(r.has_value());
    if (!r)
        return;
    m_updating = true;
    const bool editable = !doc->isReadOnly();
    showNameAndDesc(r->name, r->desc);
    m_type->setCurrentIndex(m_type->findData(r->typeId));
    m_type->setEnabled(editable);
    m_threshold->setValue(r->threshold.value_or(NoValue));
    m_threshold->setReadOnly(!editable);
    m_probability->setValue(r->probability.value_or(NoValue));
    m_probability->setReadOnly(!editable);
    // A probability is for Event rules; one left on another rule stays editable to clear it.
    const bool event = r->typeId == int(RuleType::Event);
    m_probability->setEnabled(event || r->probability.has_value());
    m_probabilityHint->setText(
        !event ? (r->probability ? tr("only Event rules use one") : tr("for Event rules"))
        : !r->probability ? tr("needed to simulate the event")
                          : QString());

    fillParams(*r);

    QList<StatementVariable> vars;
    QSet<QString> names;
    for (const RuleParam &p : r->params)
        if (!p.isConstant()) {
            vars << StatementVariable{p.varName, p.typeTermId, true};
            names.insert(p.varName);
        }
    for (const QList<Statement> &section : r->sections)
        for (const Statement &st : section)
            for (const Arg &a : st.args)
                if (a.isVar && !names.contains(a.varName)) {
                    vars << StatementVariable{a.varName, a.termId, false};
                    names.insert(a.varName);
                }
    QList<Predicate> predicates = model().predicates();
    const QCollator collator = Document::nameCollator();
    std::sort(predicates.begin(), predicates.end(), [&](const Predicate &a, const Predicate &b) {
        return collator.compare(a.name, b.name) < 0;
    });
    for (int s = 0; s < SectionCount; ++s) {
        m_sections[s]->setPredicates(doc, predicates);
        m_sections[s]->setStatements(doc, r->sections[s], vars);
        m_sections[s]->setReadOnly(!editable);
    }
    updateTabTitles(*r);
    m_updating = false;

    if (m_focusParam >= 0 && m_focusParam < m_paramRows.size()) {
        m_tabs->setCurrentIndex(ParamsTab);
        m_params->setCurrentCell(m_focusParam, TermColumn);
        m_paramRows[m_focusParam].term->setFocus();
        m_paramRows[m_focusParam].term->selectAll();
    }
    m_focusParam = -1;
}

void RuleForm::updateTabTitles(const Rule &r)
{
    m_tabs->setTabText(ParamsTab, tr("Parameters (%1)").arg(r.params.size()));
    for (int s = 0; s < SectionCount; ++s)
        m_tabs->setTabText(
            s + 1, tr("%1 (%2)").arg(sectionName(Section(s + 1))).arg(r.sections[s].size()));
}

bool RuleForm::focusPart(const check::Field &field)
{
    switch (field.part) {
    case check::Part::Type:
        m_type->setFocus();
        return true;
    case check::Part::Threshold:
        m_threshold->setFocus();
        m_threshold->selectAll();
        return true;
    case check::Part::Probability:
        if (!m_probability->isEnabled()) {
            m_type->setFocus(); // the probability comes with the Event type
            return true;
        }
        m_probability->setFocus();
        m_probability->selectAll();
        return true;
    case check::Part::Count:
        m_tabs->setCurrentIndex(ParamsTab);
        m_params->setFocus();
        return true;
    case check::Part::Param: {
        const int row = int(field.index) - 1;
        if (row < 0 || row >= m_paramRows.size())
            return false;
        m_tabs->setCurrentIndex(ParamsTab);
        m_params->setCurrentCell(row, VariableColumn);
        QLineEdit *edit = m_paramRows[row].var->text().isEmpty()
                              ? static_cast<QLineEdit *>(m_paramRows[row].term)
                              : m_paramRows[row].var;
        edit->setFocus();
        edit->selectAll();
        return true;
    }
    case check::Part::Statement: {
        if (field.index < 1 || field.index > SectionCount)
            return false;
        StatementList *list = m_sections[field.index - 1];
        const int row = int(field.sub) - 1;
        if (row < 0 || row >= list->statements().size())
            return false;
        m_tabs->setCurrentIndex(int(field.index));
        list->setCurrentRow(row);
        list->list()->setFocus();
        return true;
    }
    default:
        return false;
    }
}

bool RuleForm::apply(const Rule &changed, const QString &what)
{
    Document *doc = document();
    const std::optional<Rule> old = currentRule();
    if (!doc || doc->isReadOnly() || !old || *old == changed)
        return false;
    // updateRule inside an edit of our own: the same change, with a history line
    // that says what it was rather than "Change rule X".
    return perform(model().edit(what, [&](Writer &) -> Result<Id> {
        Result<Edit> e = model().updateRule(changed);
        if (!e)
            return Error{e.error()};
        return changed.id;
    }));
}

void RuleForm::applyName()
{
    std::optional<Rule> r = currentRule();
    const QString name = nameEdit()->text().trimmed();
    if (!r || m_updating || name == r->name)
        return;
    const QString old = r->name;
    r->name = name;
    apply(*r, tr("Rename rule %1 to %2").arg(old, name));
}

void RuleForm::applyDesc()
{
    std::optional<Rule> r = currentRule();
    if (!r || m_updating || descEdit()->text() == r->desc)
        return;
    r->desc = descEdit()->text();
    apply(*r, tr("Describe rule %1").arg(r->name));
}

void RuleForm::applyType(int index)
{
    std::optional<Rule> r = currentRule();
    const int type = m_type->itemData(index).toInt();
    if (!r || m_updating || type == r->typeId)
        return;
    r->typeId = type;
    apply(*r, tr("Make rule %1 of type %2").arg(r->name, m_type->itemText(index)));
}

void RuleForm::applyThreshold()
{
    std::optional<Rule> r = currentRule();
    const int v = m_threshold->value();
    const std::optional<int> threshold = v == NoValue ? std::nullopt : std::optional<int>(v);
    if (!r || m_updating || threshold == r->threshold)
        return;
    r->threshold = threshold;
    apply(*r, threshold ? tr("Set the threshold of rule %1 to %2").arg(r->name).arg(v)
                        : tr("Reset the threshold of rule %1 to the default (%2)")
                              .arg(r->name)
                              .arg(DefaultThreshold));
}

void RuleForm::applyProbability()
{
    std::optional<Rule> r = currentRule();
    const int v = m_probability->value();
    const std::optional<int> probability = v == NoValue ? std::nullopt : std::optional<int>(v);
    if (!r || m_updating || probability == r->probability)
        return;
    r->probability = probability;
    apply(*r, probability ? tr("Set the probability of rule %1 to %2").arg(r->name).arg(v)
                          : tr("Remove the probability of rule %1").arg(r->name));
}

void RuleForm::applyStatements(Section section,
                               const QList<Statement> &statements,
                               StatementList::Change change)
{
    std::optional<Rule> r = currentRule();
    if (!r)
        return;
    // A variable new to the rule, typed into a slot, is declared a parameter of
    // the slot's type: an undeclared variable is an error (rule.undeclared-var).
    QSet<QString> known;
    for (const RuleParam &p : r->params)
        known.insert(p.varName);
    for (const QList<Statement> &s : r->sections)
        for (const Statement &st : s)
            for (const Arg &a : st.args)
                if (a.isVar)
                    known.insert(a.varName);
    QStringList declared;
    for (const Statement &st : statements)
        for (const Arg &a : st.args)
            if (a.isVar && !known.contains(a.varName)) {
                r->params << RuleParam{a.termId, a.varName};
                known.insert(a.varName);
                declared << a.varName;
            }
    r->section(section) = statements;
    const QString where = sectionName(section);
    QString what;
    if (!declared.isEmpty())
        what = tr("Add parameter %1 to rule %2 and use it in %3")
                   .arg(declared.join(QStringLiteral(", ")), r->name, where);
    else if (change == StatementList::Change::Add)
        what = tr("Add a statement to %1 of rule %2").arg(where, r->name);
    else if (change == StatementList::Change::Remove)
        what = tr("Remove a statement from %1 of rule %2").arg(where, r->name);
    else if (change == StatementList::Change::Move)
        what = tr("Move a statement in %1 of rule %2").arg(where, r->name);
    else
        what = tr("Change a statement in %1 of rule %2").arg(where, r->name);
    apply(*r, what);
}

} // namespace sema::ui
