// The statement list's arguments: a row per slot of the selected statement
// (a variable that fits the slot, or a constant picked among its terms), the
// arguments that fit a slot when a statement is added or its predicate
// changes, and the edits of a row.
#include "document.h"
#include "icons.h"
#include "statementlist.h"
#include "termpicker.h"

#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>

#include <algorithm>
#include <optional>

namespace sema::ui {

namespace {

bool isVariableName(const QString &name)
{
    // A name of the notation (no blanks, parentheses, commas, colons) after the `?`.
    static const QRegularExpression re(QStringLiteral("^\\?[^\\s(),:\"#]+$"));
    return re.match(name).hasMatch();
}

} // namespace

QComboBox *StatementList::argCombo(int slot) const
{
    return slot >= 0 && slot < m_shownSlots ? m_slotRows[slot].var : nullptr;
}

TermPicker *StatementList::argPicker(int slot) const
{
    return slot >= 0 && slot < m_shownSlots ? m_slotRows[slot].picker : nullptr;
}

bool StatementList::fits(Id term, Id type) const
{
    return type == 0 || term == type || (m_document && m_document->ancestors(term).contains(type));
}

const StatementVariable *StatementList::variable(const QString &name) const
{
    for (const StatementVariable &v : m_variables)
        if (v.name == name)
            return &v;
    return nullptr;
}

QList<Id> StatementList::slotTypes(const Statement &st) const
{
    auto it = m_slots.constFind(st.predicateId);
    if (it != m_slots.cend())
        return *it;
    // A predicate that is gone: its slots take anything, so the arguments still show.
    return QList<Id>(st.args.size(), Id(0));
}

bool StatementList::argFits(const Arg &arg, Id slotType) const
{
    if (!arg.isVar)
        return fits(arg.termId, slotType);
    const StatementVariable *v = variable(arg.varName);
    return fits(v ? v->type : arg.termId, slotType);
}

Arg StatementList::defaultArg(Id slotType, const QList<Arg> &taken) const
{
    for (const StatementVariable &v : m_variables) {
        const bool used = std::any_of(taken.begin(), taken.end(),
                                      [&](const Arg &a) { return a.isVar && a.varName == v.name; });
        if (v.isParam && !used && fits(v.type, slotType))
            return {true, v.name, v.type};
    }
    return {false, {}, slotType != 0 ? slotType : RootTermId};
}

QList<Arg> StatementList::keptArgs(const QList<Arg> &old, const QList<Id> &slots) const
{
    // An argument that fits its own slot stays there; one that does not, moves to
    // the first free slot it fits (the user chose it; another predicate often
    // orders the same things differently); a slot nothing fits gets a default.
    QList<std::optional<Arg>> kept(slots.size());
    QList<bool> used(old.size(), false);
    for (qsizetype i = 0; i < slots.size() && i < old.size(); ++i)
        if (argFits(old[i], slots[i])) {
            kept[i] = old[i];
            used[i] = true;
        }
    for (qsizetype a = 0; a < old.size(); ++a)
        for (qsizetype i = 0; i < slots.size() && !used[a]; ++i)
            if (!kept[i] && argFits(old[a], slots[i])) {
                kept[i] = old[a];
                used[a] = true;
            }
    QList<Arg> args;
    for (qsizetype i = 0; i < slots.size(); ++i) {
        QList<Arg> taken = args;
        for (qsizetype j = i + 1; j < slots.size(); ++j)
            if (kept[j])
                taken << *kept[j];
        args << (kept[i] ? *kept[i] : defaultArg(slots[i], taken));
    }
    return args;
}

StatementList::SlotRow &StatementList::slotRow(int slot)
{
    while (m_slotRows.size() <= slot) {
        const int i = int(m_slotRows.size());
        SlotRow row{new QLabel(m_detail), new QComboBox(m_detail), new TermPicker(m_detail)};
        row.var->setObjectName(QStringLiteral("argVar%1").arg(i + 1));
        row.picker->setObjectName(QStringLiteral("argTerm%1").arg(i + 1));
        row.var->setEditable(true);
        row.var->setInsertPolicy(QComboBox::NoInsert);
        row.var->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        row.var->setMinimumContentsLength(9);
        row.var->lineEdit()->setPlaceholderText(tr("?x or constant"));
        row.var->setToolTip(tr("A variable of a type that fits the slot, or “constant” for a "
                               "fixed term; type a new ?name to add a parameter"));
        row.label->setMaximumWidth(160);
        row.var->setFocusPolicy(Qt::StrongFocus);
        row.var->installEventFilter(this);
        m_grid->addWidget(row.label, i + 1, 0);
        m_grid->addWidget(row.var, i + 1, 1);
        m_grid->addWidget(row.picker, i + 1, 2);
        // Rows are made when a statement first needs them, after the rest of the form:
        // Tab goes predicate, slot 1, its term, slot 2, … as the rows are laid out.
        // The combos are editable: their line edits are what takes the focus.
        QWidget::setTabOrder(i == 0 ? static_cast<QWidget *>(m_predicate->lineEdit())
                                    : m_slotRows[i - 1].picker,
                             row.var->lineEdit());
        QWidget::setTabOrder(row.var->lineEdit(), row.picker);
        connect(row.var, &QComboBox::activated, this, [this, i](int index) {
            if (!m_updating)
                varActivated(i, index);
        });
        connect(row.var->lineEdit(), &QLineEdit::editingFinished, this, [this, i] {
            if (!m_updating)
                varTyped(i);
        });
        connect(row.picker, &TermPicker::termChosen, this, [this, i](Id t) {
            if (!m_updating)
                pickerChosen(i, t);
        });
        connect(row.picker, &QLineEdit::editingFinished, this, [this, i] {
            if (!m_updating)
                pickerFinished(i);
        });
        m_slotRows << row;
    }
    return m_slotRows[slot];
}

void StatementList::showArgs(const Statement &st)
{
    const QList<Id> slots = slotTypes(st);
    const QString predicateName = m_predicate->currentText();
    m_shownSlots = int(std::min(slots.size(), st.args.size()));
    for (int i = 0; i < m_shownSlots; ++i) {
        SlotRow &row = slotRow(i);
        const Arg &arg = st.args[i];
        const Id slotType = slots[i];
        const QString typeName = slotType ? m_document->termName(slotType) : tr("any term");
        row.label->setText(tr("%1. %2").arg(i + 1).arg(typeName));
        row.label->setToolTip(
            tr("Slot %1 of %2: %3 or a term below it").arg(i + 1).arg(predicateName, typeName));

        row.var->clear();
        for (const StatementVariable &v : std::as_const(m_variables)) {
            const bool current = arg.isVar && arg.varName == v.name;
            if (!current && !fits(v.type, slotType))
                continue;
            row.var->addItem(v.name, v.name);
            const QString type = m_document->termName(v.type);
            row.var->setItemData(row.var->count() - 1,
                                 v.isParam ? tr("Parameter %1 %2").arg(type, v.name)
                                           : tr("%1 %2 is not a parameter").arg(type, v.name),
                                 Qt::ToolTipRole);
        }
        if (arg.isVar && row.var->findData(arg.varName) < 0)
            row.var->addItem(arg.varName, arg.varName);
        if (row.var->count() > 0)
            row.var->insertSeparator(row.var->count());
        row.var->addItem(Icons::constantTerm(), tr("constant"), QString());
        row.var->setCurrentIndex(arg.isVar ? row.var->findData(arg.varName) : row.var->count() - 1);
        row.var->setEnabled(!m_readOnly);

        const StatementVariable *v = arg.isVar ? variable(arg.varName) : nullptr;
        row.picker->setCandidates(m_document, slotType);
        row.picker->setTerm(v && v->isParam ? v->type : arg.termId);
        // A parameter's type is set in the parameters; a constant, or the type of
        // an undeclared variable, is picked here.
        const bool pick = !(v && v->isParam);
        row.picker->setEnabled(!m_readOnly && pick);
        row.picker->setClearButtonEnabled(pick && !m_readOnly);
        row.picker->setPlaceholderText(arg.isVar ? tr("type of %1").arg(arg.varName)
                                                 : tr("a term: %1 or below").arg(typeName));
        row.picker->setToolTip(
            v && v->isParam
                ? tr("%1 is a parameter: change its type in Parameters").arg(arg.varName)
                : tr("A term that fits the slot: %1 or a term below it").arg(typeName));
        for (QWidget *w : std::initializer_list<QWidget *>{row.label, row.var, row.picker})
            w->show();
    }
    hideSlotRows(m_shownSlots);
}

void StatementList::hideSlotRows(int from)
{
    for (int i = from; i < m_slotRows.size(); ++i) {
        const SlotRow &row = m_slotRows[i];
        for (QWidget *w : std::initializer_list<QWidget *>{row.label, row.var, row.picker})
            w->hide();
    }
}

void StatementList::changeArg(int slot, const Arg &arg)
{
    if (m_current < 0 || m_current >= m_statements.size() ||
        slot >= m_statements[m_current].args.size())
        return;
    QList<Statement> statements = m_statements;
    statements[m_current].args[slot] = arg;
    request(statements, Change::Edit, m_current);
}

void StatementList::varActivated(int slot, int index)
{
    if (m_current < 0 || m_current >= m_statements.size())
        return;
    SlotRow &row = m_slotRows[slot];
    const QString name = row.var->itemData(index).toString();
    const Arg old = m_statements[m_current].args.value(slot);
    if (name.isEmpty()) {
        if (!old.isVar)
            return;
        // The variable's type stands in as the constant until the user picks one.
        const StatementVariable *v = variable(old.varName);
        changeArg(slot, {false, {}, v ? v->type : old.termId});
        row.picker->setEnabled(true);
        row.picker->setFocus();
        row.picker->selectAll();
        return;
    }
    const StatementVariable *v = variable(name);
    changeArg(slot, {true, name, v ? v->type : old.termId});
}

void StatementList::varTyped(int slot)
{
    if (m_current < 0 || m_current >= m_statements.size())
        return;
    SlotRow &row = m_slotRows[slot];
    const QString text = row.var->currentText().trimmed();
    const Arg old = m_statements[m_current].args.value(slot);
    if ((old.isVar && text == old.varName) || (!old.isVar && text == tr("constant")))
        return;
    if (const int index = row.var->findText(text, Qt::MatchExactly | Qt::MatchCaseSensitive);
        index >= 0) {
        varActivated(slot, index);
        return;
    }
    const Id slotType = slotTypes(m_statements[m_current]).value(slot);
    if (isVariableName(text)) {
        // A new variable: typed by the slot (the owner declares it a parameter).
        changeArg(slot, {true, text, slotType ? slotType : RootTermId});
        return;
    }
    // A term's name typed here is meant as the constant.
    if (std::optional<Id> t = m_document->model().termId(text); t && fits(*t, slotType)) {
        changeArg(slot, {false, {}, *t});
        return;
    }
    Q_EMIT refused(text.startsWith(QLatin1Char('?'))
                       ? tr("“%1” is not a variable name: ? and a name without blanks, "
                            "parentheses, commas or colons.")
                             .arg(text)
                       : tr("Choose a variable such as ?x, or “constant” and a term."));
    showCurrent();
}

void StatementList::pickerChosen(int slot, Id term)
{
    if (m_current < 0 || m_current >= m_statements.size())
        return;
    Arg arg = m_statements[m_current].args.value(slot);
    if (arg.isVar && variable(arg.varName) && variable(arg.varName)->isParam)
        return;
    arg.termId = term;
    changeArg(slot, arg);
}

void StatementList::pickerFinished(int slot)
{
    if (m_current < 0 || m_current >= m_statements.size())
        return;
    TermPicker *picker = m_slotRows[slot].picker;
    const Arg arg = m_statements[m_current].args.value(slot);
    if (!picker->isEnabled() || picker->text().trimmed() == m_document->termName(arg.termId))
        return;
    if (std::optional<Id> t = picker->term()) {
        pickerChosen(slot, *t);
        return;
    }
    Q_EMIT refused(picker->problem());
    picker->setTerm(arg.termId);
}

} // namespace sema::ui
