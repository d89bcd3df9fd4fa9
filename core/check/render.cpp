// The texts of diagnostics, made when they are shown.
#include "checker.h"

#include "util/text.h"

namespace sema::check {

namespace {

QString joined(const QStringList &parts, const QString &separator)
{
    return parts.isEmpty() ? QStringLiteral("—") : parts.join(separator);
}

} // namespace

QString Checker::kindName(Kind kind)
{
    switch (kind) {
    case Kind::Model: return QStringLiteral("model");
    case Kind::Term: return QStringLiteral("term");
    case Kind::Predicate: return QStringLiteral("predicate");
    case Kind::Prop: return QStringLiteral("prop");
    case Kind::Group: return QStringLiteral("group");
    case Kind::Rule: return QStringLiteral("rule");
    case Kind::Script: return QStringLiteral("script");
    case Kind::Task: return QStringLiteral("task");
    }
    return {};
}

QString Checker::fieldText(Kind kind, const Field &f)
{
    const QString n = QString::number(f.index);
    switch (f.part) {
    case Part::Whole: return {};
    case Part::Name: return QStringLiteral("Name");
    case Part::Desc: return QStringLiteral("Desc");
    case Part::Type: return QStringLiteral("TypeID");
    case Part::Count:
        return kind == Kind::Predicate ? QStringLiteral("TermCount")
               : kind == Kind::Rule    ? QStringLiteral("ParamCount")
                                       : QStringLiteral("StepCount");
    case Part::TermTypes: return QStringLiteral("TermTypes");
    case Part::Slot: return QStringLiteral("slot ") + n;
    case Part::Member: return QStringLiteral("prop ") + n;
    case Part::Param: return QStringLiteral("parameter ") + n;
    case Part::Statement: {
        const char *section = f.index == 1 ? "precondition " : f.index == 2 ? "effect+ " : "effect- ";
        return QLatin1String(section) + QString::number(f.sub);
    }
    case Part::Threshold: return QStringLiteral("Threshold");
    case Part::Probability: return QStringLiteral("Probability");
    case Part::Step: return QStringLiteral("step ") + n;
    case Part::Condition:
        return (f.index == 0 ? QStringLiteral("precondition") : QStringLiteral("step ") + n) +
               QStringLiteral(", prop ") + QString::number(f.sub);
    case Part::Context: return QStringLiteral("context ") + n;
    case Part::Goal: return QStringLiteral("goal ") + n;
    case Part::Key: return QStringLiteral("key");
    }
    return {};
}

QString Checker::elementName(const ElementRef &e) const
{
    const Mirror &m = m_mirror;
    switch (e.kind) {
    case Kind::Model: return {};
    case Kind::Term: return m.terms.value(e.id).name;
    case Kind::Predicate: return m.predicates.value(e.id).name;
    case Kind::Prop: return render(ref(Arg::Prop, e.id));
    case Kind::Group: return m.groups.value(e.id).name;
    case Kind::Rule: return m.rules.value(e.id).name;
    case Kind::Script: return m.scripts.value(e.id).name;
    case Kind::Task: return m.tasks.value(e.id).name;
    }
    return {};
}

QString Checker::location(const Diagnostic &d) const
{
    static const char *tables[] = {"", "Terms", "Predicates", "Props", "Groups",
                                   "Rules", "Scripts", "Tasks"};
    if (d.element.kind == Kind::Model)
        return tr("the model");
    QString where = QLatin1String(tables[int(d.element.kind)]) + QLatin1Char(' ') +
                    QString::number(d.element.id);
    const QString name = elementName(d.element);
    if (!name.isEmpty())
        where += d.element.kind == Kind::Prop
                     ? QString(QLatin1Char(' ') + name)
                     : QString(QStringLiteral(" «") + name + QStringLiteral("»"));
    return where;
}

QString Checker::render(const Arg &a) const
{
    const Mirror &m = m_mirror;
    auto termText = [&](Id id) -> QString {
        auto t = m.terms.constFind(id);
        if (t == m.terms.cend() || !t->present)
            return tr("term %1 (missing)").arg(id);
        const QString name = QStringLiteral("«") + t->name + QStringLiteral("»");
        return t->live ? name : tr("%1 (deleted)").arg(name);
    };
    auto named = [&](const auto &hash, Id id, const QString &missing) -> QString {
        auto it = hash.constFind(id);
        if (it == hash.cend() || !it->present)
            return missing.arg(id);
        const QString name = QStringLiteral("«") + it->name + QStringLiteral("»");
        return it->live ? name : tr("%1 (deleted)").arg(name);
    };
    QStringList parts;
    switch (a.type) {
    case Arg::Number: return QString::number(a.n);
    case Arg::Text: return a.text;
    case Arg::Term: return termText(a.n);
    case Arg::Terms:
    case Arg::Path:
        for (Id id : a.ids)
            parts << termText(id);
        return joined(parts, a.type == Arg::Path ? QStringLiteral(" → ") : QStringLiteral(", "));
    case Arg::Predicate: {
        auto p = m.predicates.constFind(a.n);
        if (p == m.predicates.cend() || !p->present)
            return tr("predicate %1 (missing)").arg(a.n);
        return p->live ? p->name : tr("%1 (deleted)").arg(p->name);
    }
    case Arg::Prop: {
        const PropView *v = m.propView(a.n);
        if (!v || v->terms.isEmpty())
            return tr("prop %1 (missing)").arg(a.n);
        QStringList terms;
        for (Id t : v->terms)
            terms << (m.terms.value(t).present ? m.terms.value(t).name : QString::number(t));
        const QString text = m.predicates.value(v->predicateId).name + QLatin1Char('(') +
                             terms.join(QStringLiteral(", ")) + QLatin1Char(')');
        return v->live ? text : tr("%1 (deleted)").arg(text);
    }
    case Arg::Group: return named(m.groups, a.n, tr("group %1 (missing)"));
    case Arg::Rule: return named(m.rules, a.n, tr("rule %1 (missing)"));
    case Arg::Script: return named(m.scripts, a.n, tr("script %1 (missing)"));
    case Arg::Scripts:
        for (Id id : a.ids)
            parts << named(m.scripts, id, tr("script %1 (missing)"));
        return joined(parts, QStringLiteral(" → "));
    case Arg::Ids:
        for (Id id : a.ids)
            parts << QString::number(id);
        return joined(parts, QStringLiteral(", "));
    }
    return {};
}

// Substitutes %1…%9 in one pass, so an argument's own text is never rescanned.
QString Checker::fill(const char *source, const Diagnostic &d) const
{
    const QString text = QCoreApplication::translate("Checks", source);
    QString out;
    out.reserve(text.size() + 32);
    for (qsizetype i = 0; i < text.size(); ++i) {
        if (text[i] == QLatin1Char('%') && i + 1 < text.size() && text[i + 1] >= QLatin1Char('1') &&
            text[i + 1] <= QLatin1Char('9')) {
            const int n = text[i + 1].unicode() - '1';
            out += n < d.args.size() ? render(d.args[n]) : QString();
            ++i;
        } else {
            out += text[i];
        }
    }
    return out;
}

QString Checker::message(const Diagnostic &d) const
{
    return fill(info(d.check).message, d);
}

QString Checker::fix(const Diagnostic &d) const
{
    const char *text = info(d.check).fix;
    return text ? fill(text, d) : QString();
}

} // namespace sema::check
