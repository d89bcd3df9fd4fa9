// The rule form's parameters: the table of variables and their types, and the
// edits of its rows.
#include "document.h"
#include "ruleform.h"
#include "termpicker.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSet>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace sema::ui {

namespace {

int usesOf(const Rule &r, const RuleParam &p)
{
    int n = 0;
    for (const QList<Statement> &section : r.sections)
        for (const Statement &st : section)
            n += std::any_of(st.args.begin(), st.args.end(), [&](const Arg &a) {
                return p.isConstant() ? !a.isVar && a.termId == p.typeTermId
                                      : a.isVar && a.varName == p.varName;
            });
    return n;
}

void renameVariable(Rule &r, const QString &from, const QString &to)
{
    for (QList<Statement> &section : r.sections)
        for (Statement &st : section)
            for (Arg &a : st.args)
                if (a.isVar && a.varName == from)
                    a.varName = to;
}

void retypeVariable(Rule &r, const QString &name, Id type)
{
    for (QList<Statement> &section : r.sections)
        for (Statement &st : section)
            for (Arg &a : st.args)
                if (a.isVar && a.varName == name)
                    a.termId = type;
}

} // namespace

QWidget *RuleForm::createParamsPage()
{
    // The parameters: a table of always-open fields, as few rows as a rule has.
    m_params->setObjectName(QStringLiteral("ruleParams"));
    m_params->setHorizontalHeaderLabels({tr("Variable"), tr("Type or constant"), tr("Uses")});
    m_params->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_params->setSelectionMode(QAbstractItemView::SingleSelection);
    m_params->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_params->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    // As tall as its rows, but as wide as the pane, whatever its columns ask: their
    // hint grows with the stretched column, and would keep the form wider than the pane.
    m_params->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Expanding);
    m_params->setMinimumWidth(300);
    m_params->setWordWrap(false);
    m_params->verticalHeader()->setDefaultSectionSize(nameEdit()->sizeHint().height() + 2);
    m_params->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_params->verticalHeader()->setToolTip(tr("VarNo: the order plan steps give terms in"));
    QHeaderView *header = m_params->horizontalHeader();
    header->setSectionResizeMode(VariableColumn, QHeaderView::Interactive);
    header->setSectionResizeMode(TermColumn, QHeaderView::Stretch);
    header->setSectionResizeMode(UsesColumn, QHeaderView::ResizeToContents);
    header->resizeSection(VariableColumn, 110);
    m_addParam->setObjectName(QStringLiteral("addParam"));
    m_removeParam->setObjectName(QStringLiteral("removeParam"));
    m_paramUp->setObjectName(QStringLiteral("paramUp"));
    m_paramDown->setObjectName(QStringLiteral("paramDown"));
    m_addParam->setText(QStringLiteral("+"));
    m_removeParam->setText(QString(QChar(0x2212)));
    m_paramUp->setArrowType(Qt::UpArrow);
    m_paramDown->setArrowType(Qt::DownArrow);
    auto *params = new QWidget(this);
    auto *paramsLayout = new QHBoxLayout(params);
    paramsLayout->setContentsMargins(0, 0, 0, 0);
    paramsLayout->setSpacing(4);
    paramsLayout->addWidget(m_params, 1);
    auto *paramButtons = new QVBoxLayout;
    paramButtons->setSpacing(2);
    for (QToolButton *b : {m_addParam, m_removeParam, m_paramUp, m_paramDown})
        paramButtons->addWidget(b);
    paramButtons->addStretch(1);
    paramsLayout->addLayout(paramButtons);
    return params;
}

QLineEdit *RuleForm::paramVariable(int row) const
{
    return row >= 0 && row < m_paramRows.size() ? m_paramRows[row].var : nullptr;
}

TermPicker *RuleForm::paramTerm(int row) const
{
    return row >= 0 && row < m_paramRows.size() ? m_paramRows[row].term : nullptr;
}

void RuleForm::fillParams(const Rule &r)
{
    const Document *doc = document();
    const int n = int(r.params.size());
    if (m_paramRows.size() > n)
        m_paramRows.resize(n);
    m_params->setRowCount(n);
    const bool editable = !doc->isReadOnly();
    for (int row = 0; row < n; ++row) {
        if (row >= m_paramRows.size()) {
            ParamRow p{new QLineEdit(m_params), new TermPicker(m_params)};
            p.var->setObjectName(QStringLiteral("paramVar%1").arg(row + 1));
            p.term->setObjectName(QStringLiteral("paramTerm%1").arg(row + 1));
            p.var->setFrame(false);
            p.term->setFrame(false);
            p.term->setClearButtonEnabled(false);
            p.var->setPlaceholderText(tr("fixed constant"));
            p.var->setToolTip(tr("The variable, such as ?x; empty for a fixed constant"));
            for (QWidget *w : std::initializer_list<QWidget *>{p.var, p.term})
                w->installEventFilter(this);
            connect(p.var, &QLineEdit::editingFinished, this, [this, w = p.var] {
                if (!m_updating)
                    if (const int i = paramRowOf(w); i >= 0)
                        applyVariable(i);
            });
            connect(p.term, &QLineEdit::editingFinished, this, [this, w = p.term] {
                if (!m_updating)
                    if (const int i = paramRowOf(w); i >= 0)
                        applyParamTerm(i);
            });
            connect(p.term, &TermPicker::termChosen, this, [this, w = p.term](Id t) {
                if (!m_updating)
                    if (const int i = paramRowOf(w); i >= 0)
                        applyParamTerm(i, t);
            });
            m_params->setCellWidget(row, VariableColumn, p.var);
            m_params->setCellWidget(row, TermColumn, p.term);
            m_paramRows << p;
        }
        const RuleParam &param = r.params[row];
        const ParamRow &p = m_paramRows[row];
        p.var->setText(param.varName);
        p.var->setReadOnly(!editable);
        p.term->setReadOnly(!editable);
        const Id current = param.typeTermId;
        if (param.isConstant()) {
            // A fixed constant parameter binds one term: a constant, not a type.
            p.term->setCandidates(doc, 0, [doc, current](Id c) {
                return c == current || (c != RootTermId && !doc->hasSubclasses(c));
            });
            p.term->setPlaceholderText(tr("a constant term"));
            p.term->setToolTip(tr("The fixed constant this parameter always is"));
        } else {
            p.term->setCandidates(doc, 0, [doc, current](Id c) {
                return c == current || c == RootTermId || doc->hasSubclasses(c);
            });
            p.term->setPlaceholderText(tr("a type"));
            p.term->setToolTip(tr("The type of %1: it binds to this term or any below it; "
                                  "statements use %1 with this type")
                                   .arg(param.varName));
        }
        p.term->setTerm(current);
        const int uses = usesOf(r, param);
        auto *item = m_params->item(row, UsesColumn);
        if (!item) {
            item = new QTableWidgetItem;
            item->setTextAlignment(Qt::AlignCenter);
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
            m_params->setItem(row, UsesColumn, item);
        }
        item->setText(uses ? QString::number(uses) : tr("unused"));
        item->setForeground(uses ? palette().text() : palette().placeholderText());
        item->setToolTip(tr("Used by %n statement(s)", nullptr, uses));
    }
    // Room for a few rows even when there are none, so the buttons fit beside the table.
    const int rowHeight = m_params->verticalHeader()->defaultSectionSize();
    m_params->setMinimumHeight(m_params->horizontalHeader()->sizeHint().height() + 3 * rowHeight +
                               2 * m_params->frameWidth());
    updateParamButtons();
}

int RuleForm::paramRowOf(const QObject *widget) const
{
    for (int i = 0; i < m_paramRows.size(); ++i)
        if (m_paramRows[i].var == widget || m_paramRows[i].term == widget)
            return i;
    return -1;
}

bool RuleForm::eventFilter(QObject *watched, QEvent *event)
{
    // The form scrolls: a wheel turned over a combo or spin box that the user has
    // not clicked into scrolls the form instead of changing the rule.
    if (event->type() == QEvent::Wheel && watched->isWidgetType() &&
        !static_cast<QWidget *>(watched)->hasFocus()) {
        event->ignore();
        return true;
    }
    // A click into a row's field selects the row, for the buttons beside the table.
    if (event->type() == QEvent::FocusIn)
        if (const int row = paramRowOf(watched); row >= 0 && m_params->currentRow() != row)
            m_params->setCurrentCell(row,
                                     m_paramRows[row].var == watched ? VariableColumn : TermColumn);
    return ElementForm::eventFilter(watched, event);
}

void RuleForm::updateParamButtons()
{
    const bool editable = document() && !document()->isReadOnly();
    const int row = m_params->currentRow();
    const int n = m_params->rowCount();
    m_addParam->setEnabled(editable);
    m_removeParam->setEnabled(editable && row >= 0 && row < n);
    m_paramUp->setEnabled(editable && row > 0 && row < n);
    m_paramDown->setEnabled(editable && row >= 0 && row + 1 < n);
}

QString RuleForm::freshVariable(const Rule &r) const
{
    QSet<QString> used;
    for (const RuleParam &p : r.params)
        used.insert(p.varName);
    for (const QList<Statement> &section : r.sections)
        for (const Statement &st : section)
            for (const Arg &a : st.args)
                if (a.isVar)
                    used.insert(a.varName);
    for (const char *name : {"?x", "?y", "?z", "?w", "?v", "?u", "?t", "?s", "?r", "?q", "?p"})
        if (!used.contains(QLatin1String(name)))
            return QLatin1String(name);
    for (int i = 2;; ++i)
        if (const QString name = QStringLiteral("?x%1").arg(i); !used.contains(name))
            return name;
}

void RuleForm::addParam()
{
    std::optional<Rule> r = currentRule();
    if (!r)
        return;
    const QString name = freshVariable(*r);
    // Typed Терм until the user picks its type: the new row's type field gets the focus.
    r->params << RuleParam{RootTermId, name};
    m_focusParam = int(r->params.size()) - 1;
    if (!apply(*r, tr("Add parameter %1 to rule %2").arg(name, r->name)))
        m_focusParam = -1;
}

void RuleForm::removeCurrentParam()
{
    std::optional<Rule> r = currentRule();
    const int row = m_params->currentRow();
    if (!r || row < 0 || row >= r->params.size())
        return;
    const RuleParam p = r->params[row];
    const QString label = p.isConstant() ? document()->termName(p.typeTermId) : p.varName;
    // Its statements would be left naming a variable no parameter declares.
    if (const int uses = usesOf(*r, p); uses > 0 && !p.isConstant()) {
        showMessage(tr("%1 is used by %n statement(s): change them before removing the parameter.",
                       nullptr, uses)
                        .arg(label));
        return;
    }
    r->params.removeAt(row);
    apply(*r, tr("Remove parameter %1 of rule %2").arg(label, r->name));
}

void RuleForm::moveCurrentParam(int delta)
{
    std::optional<Rule> r = currentRule();
    const int row = m_params->currentRow();
    const int to = row + delta;
    if (!r || row < 0 || row >= r->params.size() || to < 0 || to >= r->params.size())
        return;
    const RuleParam &p = r->params[row];
    const QString label = p.isConstant() ? document()->termName(p.typeTermId) : p.varName;
    r->params.move(row, to);
    if (apply(*r, tr("Move parameter %1 of rule %2").arg(label, r->name)))
        m_params->setCurrentCell(to, m_params->currentColumn());
}

void RuleForm::applyVariable(int row)
{
    std::optional<Rule> r = currentRule();
    if (!r || row >= r->params.size())
        return;
    QLineEdit *edit = m_paramRows[row].var;
    QString text = edit->text().trimmed();
    const QString old = r->params[row].varName;
    if (!text.isEmpty() && !text.startsWith(QLatin1Char('?')))
        text.prepend(QLatin1Char('?'));
    if (text == old) {
        edit->setText(old);
        return;
    }
    const QString term = document()->termName(r->params[row].typeTermId);
    if (text.isEmpty()) {
        if (const int uses = usesOf(*r, r->params[row]); uses > 0) {
            showMessage(tr("%1 is used by %n statement(s): change them before making the "
                           "parameter a fixed constant.",
                           nullptr, uses)
                            .arg(old));
            edit->setText(old);
            return;
        }
        r->params[row].varName.clear();
        apply(*r, tr("Make parameter %1 of rule %2 the fixed constant %3").arg(old, r->name, term));
        return;
    }
    static const QRegularExpression valid(QStringLiteral("^\\?[^\\s(),:\"#]+$"));
    if (!valid.match(text).hasMatch()) {
        showMessage(tr("“%1” is not a variable name: ? and a name without blanks, parentheses, "
                       "commas or colons.")
                        .arg(text));
        edit->setText(old);
        return;
    }
    r->params[row].varName = text;
    if (old.isEmpty()) {
        apply(*r, tr("Make parameter %1 of rule %2 the variable %3").arg(term, r->name, text));
        return;
    }
    // The statements follow: they name the variable, not the parameter's number.
    renameVariable(*r, old, text);
    apply(*r, tr("Rename variable %1 of rule %2 to %3").arg(old, r->name, text));
}

void RuleForm::applyParamTerm(int row, std::optional<Id> chosen)
{
    std::optional<Rule> r = currentRule();
    if (!r || row >= r->params.size())
        return;
    TermPicker *picker = m_paramRows[row].term;
    RuleParam &p = r->params[row];
    if (!chosen) {
        if (picker->text().trimmed() == document()->termName(p.typeTermId))
            return;
        chosen = picker->term();
        if (!chosen) {
            showMessage(picker->problem());
            picker->setTerm(p.typeTermId);
            return;
        }
    }
    if (*chosen == p.typeTermId)
        return;
    p.typeTermId = *chosen;
    const QString name = document()->termName(*chosen);
    if (p.isConstant()) {
        apply(*r, tr("Make the fixed constant of rule %1 %2").arg(r->name, name));
        return;
    }
    // Statements write the variable with its type (`Дверь ?z`): they follow the parameter.
    const QString var = p.varName;
    retypeVariable(*r, var, *chosen);
    apply(*r, tr("Make %1 of rule %2 a %3").arg(var, r->name, name));
}

} // namespace sema::ui
