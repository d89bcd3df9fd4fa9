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
    case Kind::Model:
        return QStringLiteral("model");
    case Kind::Term:
        return QStringLiteral("term");
    case Kind::Predicate:
        return QStringLiteral("predicate");
    case Kind::Prop:
        return QStringLiteral("prop");
    case Kind::Group:
        return QStringLiteral("group");
    case Kind::Rule:
        return QStringLiteral("rule");
    case Kind::Script:
        return QStringLiteral("script");
    case Kind::Task:
        return QStringLiteral("task");
    }
    return {};
}

QString Checker::fieldText(Kind kind, const Field &f, bool translated)
{
    // QT_TRANSLATE_NOOP marks the words for lupdate; they are translated only when asked.
    auto word = [translated](const char *text) {
        return translated ? QCoreApplication::translate("Checks", text) : QString::fromLatin1(text);
    };
    const QString n = QString::number(f.index);
    switch (f.part) {
    case Part::Whole:
        return {};
    case Part::Name:
        return QStringLiteral("Name");
    case Part::Desc:
        return QStringLiteral("Desc");
    case Part::Type:
        return QStringLiteral("TypeID");
    case Part::Count:
        return kind == Kind::Predicate ? QStringLiteral("TermCount")
               : kind == Kind::Rule    ? QStringLiteral("ParamCount")
                                       : QStringLiteral("StepCount");
    case Part::TermTypes:
        return QStringLiteral("TermTypes");
    case Part::Slot:
        return word(QT_TRANSLATE_NOOP("Checks", "slot %1")).arg(n);
    case Part::Member:
        return word(QT_TRANSLATE_NOOP("Checks", "prop %1")).arg(n);
    case Part::Param:
        return word(QT_TRANSLATE_NOOP("Checks", "parameter %1")).arg(n);
    case Part::Statement: {
        const char *section = f.index == 1   ? QT_TRANSLATE_NOOP("Checks", "precondition %1")
                              : f.index == 2 ? QT_TRANSLATE_NOOP("Checks", "effect+ %1")
                                             : QT_TRANSLATE_NOOP("Checks", "effect- %1");
        return word(section).arg(f.sub);
    }
    case Part::Threshold:
        return QStringLiteral("Threshold");
    case Part::Probability:
        return QStringLiteral("Probability");
    case Part::Step:
        return word(QT_TRANSLATE_NOOP("Checks", "step %1")).arg(n);
    case Part::Condition:
        return f.index == 0
                   ? word(QT_TRANSLATE_NOOP("Checks", "precondition, prop %1")).arg(f.sub)
                   : word(QT_TRANSLATE_NOOP("Checks", "step %1, prop %2")).arg(n).arg(f.sub);
    case Part::Context:
        return word(QT_TRANSLATE_NOOP("Checks", "context %1")).arg(n);
    case Part::Goal:
        return word(QT_TRANSLATE_NOOP("Checks", "goal %1")).arg(n);
    case Part::Key:
        return word(QT_TRANSLATE_NOOP("Checks", "key"));
    }
    return {};
}

QString Checker::elementName(const ElementRef &e) const
{
    const Mirror &m = m_mirror;
    switch (e.kind) {
    case Kind::Model:
        return {};
    case Kind::Term:
        return m.terms.value(e.id).name;
    case Kind::Predicate:
        return m.predicates.value(e.id).name;
    case Kind::Prop:
        return render(ref(Arg::Prop, e.id));
    case Kind::Group:
        return m.groups.value(e.id).name;
    case Kind::Rule:
        return m.rules.value(e.id).name;
    case Kind::Script:
        return m.scripts.value(e.id).name;
    case Kind::Task:
        return m.tasks.value(e.id).name;
    }
    return {};
}

QString Checker::location(const Diagnostic &d) const
{
    static const char *tables[] = {"",       "Terms", "Predicates", "Props",
                                   "Groups", "Rules", "Scripts",    "Tasks"};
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
    case Arg::Number:
        return QString::number(a.n);
    case Arg::Text:
        return a.text;
    case Arg::Term:
        return termText(a.n);
    case Arg::Terms:
    case Arg::Path:
        for (Id id : a.ids)
            parts << termText(id);
        if (a.n > a.ids.size())
            parts << tr("and %n more", nullptr, int(a.n - a.ids.size()));
        return joined(parts, a.type == Arg::Path ? QStringLiteral(" → ") : QStringLiteral(", "));
    case Arg::Predicate: {
        auto p = m.predicates.constFind(a.n);
        if (p == m.predicates.cend() || !p->present)
            return tr("ID %1 (missing)").arg(a.n); // the messages say "predicate" already
        return p->live ? p->name : tr("%1 (deleted)").arg(p->name);
    }
    case Arg::Prop: {
        const PropView *v = m.propView(a.n);
        if (!v || v->terms.isEmpty())
            return tr("prop %1 (missing)").arg(a.n);
        QStringList terms;
        for (Id t : v->terms)
            terms << (m.terms.value(t).present ? m.terms.value(t).name : QString::number(t));
        const QString predicate = m.predicates.value(v->predicateId).name;
        const QString text = (predicate.isEmpty() ? QStringLiteral("?") : predicate) +
                             QLatin1Char('(') + terms.join(QStringLiteral(", ")) + QLatin1Char(')');
        return v->live ? text : tr("%1 (deleted)").arg(text);
    }
    case Arg::Rule:
        return named(m.rules, a.n, tr("rule %1 (missing)"));
    case Arg::Script:
        return named(m.scripts, a.n, tr("script %1 (missing)"));
    case Arg::Scripts:
        for (Id id : a.ids)
            parts << named(m.scripts, id, tr("script %1 (missing)"));
        return joined(parts, QStringLiteral(" → "));
    case Arg::Robot:
        return tr("the robot itself");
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
    out.reserve(text.size() + 64);
    qsizetype from = 0;
    for (qsizetype i = 0; i + 1 < text.size(); ++i) {
        const QChar next = text[i + 1];
        if (text[i] != QLatin1Char('%') || next < QLatin1Char('1') || next > QLatin1Char('9'))
            continue;
        out += QStringView(text).mid(from, i - from);
        if (const int n = next.unicode() - '1'; n < d.args.size())
            out += render(d.args[n]);
        from = i + 2;
        ++i;
    }
    out += QStringView(text).mid(from);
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
