#include "problemsmodel.h"

#include "store/changeset.h"

#include <QApplication>
#include <QStyle>

#include <algorithm>

namespace sema::ui {

using check::Diagnostic;
using check::Severity;

namespace {

QIcon severityIcon(Severity s)
{
    return QApplication::style()->standardIcon(s == Severity::Error ? QStyle::SP_MessageBoxCritical
                                                                    : QStyle::SP_MessageBoxWarning);
}

Severity severityOf(const Diagnostic &d)
{
    return check::info(d.check).severity;
}

} // namespace

ProblemsModel::ProblemsModel(QObject *parent)
    : QAbstractTableModel(parent)
{}

ProblemsModel::~ProblemsModel() = default;

void ProblemsModel::setChecker(check::Checker checker)
{
    beginResetModel();
    m_checker = std::move(checker);
    m_rows = m_checker->diagnostics();
    // Binary searches below rely on the order; diagnostics() promises it, sort anyway.
    std::sort(m_rows.begin(), m_rows.end());
    countAll();
    endResetModel();
}

void ProblemsModel::clear()
{
    beginResetModel();
    m_checker.reset();
    m_rows.clear();
    countAll();
    endResetModel();
}

void ProblemsModel::applyEdit(const ChangeSet &changes, bool forward)
{
    if (!m_checker)
        return;
    check::Checker::Delta delta = m_checker->update(changes, forward);
    removeDiagnostics(std::move(delta.removed));
    insertDiagnostics(std::move(delta.added));
    // A rename changes the texts of rows the delta does not name (every
    // message that mentions the term); texts are made in data(), so telling
    // the views to read them again is all it takes.
    refreshTexts();
}

void ProblemsModel::refreshTexts()
{
    if (!m_rows.isEmpty())
        Q_EMIT dataChanged(index(0, 0), index(int(m_rows.size()) - 1, ColumnCount - 1));
    Q_EMIT headerDataChanged(Qt::Horizontal, 0, ColumnCount - 1);
}

void ProblemsModel::removeDiagnostics(QList<Diagnostic> removed)
{
    QList<int> rows;
    rows.reserve(removed.size());
    for (const Diagnostic &d : removed)
        if (const int row = rowOf(d); row >= 0)
            rows.append(row);
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    // Runs of adjacent rows go in one signal, from the bottom so the rows
    // still to remove keep their numbers.
    qsizetype end = rows.size();
    while (end > 0) {
        qsizetype begin = end - 1;
        while (begin > 0 && rows[begin - 1] == rows[begin] - 1)
            --begin;
        const int first = rows[begin], last = rows[end - 1];
        beginRemoveRows({}, first, last);
        for (int r = first; r <= last; ++r)
            --m_counts[int(severityOf(m_rows[r]))];
        m_rows.remove(first, last - first + 1);
        endRemoveRows();
        end = begin;
    }
}

void ProblemsModel::insertDiagnostics(QList<Diagnostic> added)
{
    std::sort(added.begin(), added.end());
    qsizetype i = 0;
    while (i < added.size()) {
        const auto at = std::lower_bound(m_rows.cbegin(), m_rows.cend(), added[i]);
        const qsizetype pos = at - m_rows.cbegin();
        // Every following new diagnostic that sorts before the row at pos goes
        // in the same run.
        qsizetype j = i + 1;
        while (j < added.size() && (pos == m_rows.size() || added[j] < m_rows[pos]))
            ++j;
        beginInsertRows({}, int(pos), int(pos + (j - i) - 1));
        for (qsizetype k = i; k < j; ++k)
            ++m_counts[int(severityOf(added[k]))];
        m_rows.insert(pos, j - i, Diagnostic());
        std::copy(added.cbegin() + i, added.cbegin() + j, m_rows.begin() + pos);
        endInsertRows();
        i = j;
    }
}

void ProblemsModel::countAll()
{
    m_counts[0] = m_counts[1] = 0;
    for (const Diagnostic &d : std::as_const(m_rows))
        ++m_counts[int(severityOf(d))];
}

Diagnostic ProblemsModel::diagnostic(const QModelIndex &index) const
{
    if (!index.isValid() || index.model() != this || index.row() >= m_rows.size())
        return {};
    return m_rows[index.row()];
}

int ProblemsModel::rowOf(const Diagnostic &d) const
{
    const auto at = std::lower_bound(m_rows.cbegin(), m_rows.cend(), d);
    return at != m_rows.cend() && *at == d ? int(at - m_rows.cbegin()) : -1;
}

int ProblemsModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

int ProblemsModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString ProblemsModel::kindText(check::Kind kind)
{
    using check::Kind;
    switch (kind) {
    case Kind::Model:
        return tr("Model", "the whole model, as where a problem is");
    case Kind::Term:
        return tr("Term");
    case Kind::Predicate:
        return tr("Predicate");
    case Kind::Prop:
        return tr("Prop");
    case Kind::Group:
        return tr("Group");
    case Kind::Rule:
        return tr("Rule");
    case Kind::Script:
        return tr("Script");
    case Kind::Task:
        return tr("Task");
    }
    return {};
}

QString ProblemsModel::propText(const check::Checker &checker, Id prop)
{
    const check::PropView *v = checker.mirror().propView(prop);
    if (!v || v->terms.isEmpty())
        return tr("#%1 (missing)", "a prop or fact the model does not have: its ID").arg(prop);
    return checker.elementName({check::Kind::Prop, prop, 0});
}

QString ProblemsModel::placeText(const check::Checker &checker, const check::ElementRef &e)
{
    using check::Kind;
    if (e.kind == Kind::Model)
        return kindText(e.kind);
    if (e.kind == Kind::Prop) // its text is its name: "ЭТО(Шкаф, Мебель)"
        return tr("Prop %1", "a prop and its text: Prop ЭТО(Шкаф, Мебель)")
            .arg(propText(checker, e.id));
    const QString name = checker.elementName(e);
    if (name.isEmpty())
        return tr("%1 #%2", "an element without a name: its kind and ID, Group #12")
            .arg(kindText(e.kind))
            .arg(e.id);
    return tr("%1 «%2»", "an element: its kind and name, Term «Шкаф»").arg(kindText(e.kind), name);
}

QString ProblemsModel::partText(const check::Checker &checker, const Diagnostic &d)
{
    using check::Kind;
    using check::Part;
    const check::Field &f = d.field;
    const QString n = QString::number(f.index);
    switch (f.part) {
    case Part::Whole:
        return {};
    case Part::Name:
        return tr("name", "the part of an element a problem is in");
    case Part::Desc:
        return tr("description", "the part of an element a problem is in");
    case Part::Type:
        return tr("type", "the part of a predicate or rule a problem is in");
    case Part::Count:
        return d.element.kind == Kind::Predicate ? tr("number of slots")
               : d.element.kind == Kind::Rule    ? tr("number of parameters")
                                                 : tr("number of steps");
    case Part::TermTypes:
        return tr("superclasses", "the part of a term a problem is in");
    case Part::Slot:
        return tr("slot %1").arg(n);
    case Part::Member:
        return tr("prop %1", "a prop in a group: prop ЭТО(Шкаф, Мебель)")
            .arg(propText(checker, f.index));
    case Part::Param: {
        const auto rule = checker.mirror().rules.constFind(d.element.id);
        if (rule != checker.mirror().rules.cend())
            for (const check::VarRow &v : rule->vars)
                if (v.live && v.no == f.index && !v.name.isEmpty())
                    return tr("parameter %1 (%2)", "a rule's parameter: its number and variable")
                        .arg(n, v.name);
        return tr("parameter %1", "a rule's parameter: its number").arg(n);
    }
    case Part::Statement: {
        const QString no = QString::number(f.sub);
        // As the rule form's tabs name the sections.
        return f.index == 1
                   ? tr("precondition %1", "a rule's statement: its section and number").arg(no)
               : f.index == 2
                   ? tr("effect+ %1", "a rule's statement: its section and number").arg(no)
                   : tr("effect− %1", "a rule's statement: its section and number").arg(no);
    }
    case Part::Threshold:
        return tr("threshold", "the part of a rule a problem is in");
    case Part::Probability:
        return tr("probability", "the part of a rule a problem is in");
    case Part::Step:
        return tr("step %1", "a script's step: its number").arg(n);
    case Part::Condition:
        return f.index == 0 ? tr("precondition, fact %1", "a fact of a script's precondition")
                                  .arg(propText(checker, f.sub))
                            : tr("step %1, fact %2", "a fact checked after a script's step")
                                  .arg(n, propText(checker, f.sub));
    case Part::Context:
        return tr("context %1", "the Nth group of a task's context").arg(n);
    case Part::Goal:
        return tr("goal %1", "a task's Nth goal").arg(n);
    case Part::Key:
        return tr("duplicate key", "rows of a table with the same key");
    }
    return {};
}

QString ProblemsModel::elementText(const check::Checker &checker, const Diagnostic &d)
{
    const QString where = placeText(checker, d.element);
    const QString part = partText(checker, d);
    return part.isEmpty() ? where : tr("%1, %2").arg(where, part);
}

QString ProblemsModel::elementText(const Diagnostic &d) const
{
    return m_checker ? elementText(*m_checker, d) : QString();
}

QVariant ProblemsModel::data(const QModelIndex &index, int role) const
{
    if (!m_checker || !index.isValid() || index.row() >= m_rows.size() ||
        index.column() >= ColumnCount)
        return {};
    const Diagnostic &d = m_rows[index.row()];
    const check::CheckInfo &info = check::info(d.check);
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case ProblemColumn:
            return m_checker->message(d);
        case ElementColumn:
            return elementText(d);
        case FixColumn:
            return m_checker->fix(d);
        }
        return {};
    case Qt::DecorationRole:
        if (index.column() == ProblemColumn)
            return severityIcon(info.severity);
        return {};
    case Qt::ToolTipRole: {
        QString tip = m_checker->message(d);
        if (const QString fix = m_checker->fix(d); !fix.isEmpty())
            tip += QLatin1Char('\n') + tr("Fix: %1").arg(fix);
        tip += QLatin1Char('\n') + tr("Element: %1").arg(elementText(d));
        tip += QLatin1Char('\n') + tr("Check: %1").arg(QLatin1String(info.id));
        return tip;
    }
    case SeverityRole:
        return int(info.severity);
    case KindRole:
        return int(d.element.kind);
    case CheckIdRole:
        return QLatin1String(info.id);
    case SearchTextRole:
        return QStringList{m_checker->message(d), elementText(d), m_checker->fix(d),
                           QLatin1String(info.id)}
            .join(QLatin1Char('\n'));
    default:
        return {};
    }
}

QVariant ProblemsModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case ProblemColumn:
        return tr("Problem");
    case ElementColumn:
        return tr("Element");
    case FixColumn:
        return tr("Fix");
    }
    return {};
}

} // namespace sema::ui
