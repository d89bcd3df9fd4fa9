#include "elementtext.h"

#include "document.h"
#include "notation/keywords.h"
#include "notation/lexer.h"
#include "notation/printer.h"

#include <algorithm>
#include <optional>

namespace sema::ui {

using notation::Keyword;
using notation::Lexer;

namespace {

// A labelled section: "Label (n):" then the entries indented, or "Label: —".
QString section(const QString &label, qsizetype count, const QString &body)
{
    if (count == 0)
        return label + QStringLiteral(": —\n");
    return QStringLiteral("%1 (%2):\n").arg(label).arg(count) + body;
}

} // namespace

QString ElementText::more(qsizetype shown, qsizetype total) const
{
    if (total <= shown)
        return {};
    return QStringLiteral("  … ") + tr("and %n more", nullptr, int(total - shown)) +
           QLatin1Char('\n');
}

QString ElementText::termList(const QList<Id> &ids) const
{
    QString out;
    const qsizetype n = std::min<qsizetype>(ids.size(), MaxListed);
    for (qsizetype i = 0; i < n; ++i)
        out += QStringLiteral("  ") + Lexer::quoteIfNeeded(m_document.termName(ids[i])) +
               QLatin1Char('\n');
    return out + more(n, ids.size());
}

QString ElementText::memberships(Id propId) const
{
    QStringList groups;
    for (const Membership &m : m_document.membershipsOfProp(propId))
        groups << QStringLiteral("%1: %2").arg(m_document.names().group(m.groupId)).arg(m.validity);
    return groups.isEmpty() ? tr("in no group") : groups.join(QStringLiteral(", "));
}

QString ElementText::factLines(const QList<Id> &props) const
{
    const qsizetype n = std::min<qsizetype>(props.size(), MaxListed);
    QStringList facts;
    int width = 0;
    for (qsizetype i = 0; i < n; ++i) {
        facts << m_document.factText(props[i]);
        width = std::max(width, int(facts.last().size()));
    }
    width = std::min(width, 72);
    QString out;
    for (qsizetype i = 0; i < n; ++i)
        out += QStringLiteral("  ") + facts[i].leftJustified(width) + QStringLiteral("   # ") +
               memberships(props[i]) + QLatin1Char('\n');
    return out + more(n, props.size());
}

QString ElementText::text(const ElementRef &e) const
{
    const notation::Printer &printer = m_document.printer();
    switch (e.kind) {
    case ElementKind::Term:
        return term(e.id);
    case ElementKind::Predicate:
        return predicate(e.id);
    case ElementKind::Group:
        return group(e.id);
    case ElementKind::Rule:
        if (std::optional<Rule> r = m_document.model().rule(e.id))
            return printer.rule(*r);
        break;
    case ElementKind::Script:
        if (std::optional<Script> s = m_document.model().script(e.id))
            return printer.script(*s);
        break;
    case ElementKind::Task:
        if (std::optional<Task> t = m_document.model().task(e.id))
            return printer.task(*t);
        break;
    case ElementKind::None:
        return {};
    }
    return tr("(this element is no longer in the model)");
}

QString ElementText::term(Id id) const
{
    const std::optional<Term> t = m_document.model().term(id);
    if (!t)
        return tr("(this element is no longer in the model)");
    const notation::Language lang = m_document.notationLanguage();
    const QList<Id> &supers = m_document.superclasses(id);
    const QList<Id> &subs = m_document.subclasses(id);

    QString entry = QStringLiteral("  ") + Lexer::quoteIfNeeded(t->name);
    if (!supers.isEmpty()) {
        QStringList names;
        for (Id s : supers)
            names << Lexer::quoteIfNeeded(m_document.termName(s));
        entry += QLatin1Char(' ') + notation::spelling(Keyword::Is, lang) + QLatin1Char(' ') +
                 names.join(QStringLiteral(", "));
    }
    if (!t->desc.isEmpty())
        entry += QLatin1Char(' ') + Lexer::quoted(t->desc);

    QString out = notation::spelling(Keyword::Terms, lang) + QStringLiteral(":\n") + entry +
                  QStringLiteral("\n\n");
    out += section(tr("Superclasses"), supers.size(), termList(supers)) + QLatin1Char('\n');
    out += section(tr("Subclasses"), subs.size(), termList(subs)) + QLatin1Char('\n');

    QList<Id> sorted = m_document.ancestors(id);
    const QCollator collator = Document::nameCollator();
    std::sort(sorted.begin(), sorted.end(), [&](Id a, Id b) {
        return collator.compare(m_document.termName(a), m_document.termName(b)) < 0;
    });
    out += section(tr("All types it fits (TermTypes)"), sorted.size(), termList(sorted)) +
           QLatin1Char('\n');

    const QList<Id> props = m_document.propsOfTerm(id);
    out += section(tr("Props it takes part in"), props.size(), factLines(props));
    return out;
}

QString ElementText::predicate(Id id) const
{
    const std::optional<Predicate> p = m_document.model().predicate(id);
    if (!p)
        return tr("(this element is no longer in the model)");
    const notation::Language lang = m_document.notationLanguage();
    QStringList slots;
    for (Id s : p->slots)
        slots << Lexer::quoteIfNeeded(m_document.termName(s));
    QString entry = QStringLiteral("  ") +
                    Lexer::quoteIfNeeded(m_document.names().predicateType(p->typeId)) +
                    QLatin1Char(' ') + Lexer::quoteIfNeeded(p->name) + QLatin1Char('(') +
                    slots.join(QStringLiteral(", ")) + QLatin1Char(')');
    if (!p->desc.isEmpty())
        entry += QLatin1Char(' ') + Lexer::quoted(p->desc);
    QString out = notation::spelling(Keyword::Predicates, lang) + QStringLiteral(":\n") + entry +
                  QStringLiteral("\n\n");
    const QList<Id> props = m_document.propsOfPredicate(id);
    out += section(tr("Props"), props.size(), factLines(props));
    return out;
}

QString ElementText::group(Id id) const
{
    const std::optional<Group> g = m_document.model().group(id);
    if (!g)
        return tr("(this element is no longer in the model)");
    const notation::Language lang = m_document.notationLanguage();
    QString head = notation::spelling(Keyword::Group, lang) + QStringLiteral(": ") +
                   Lexer::quoteIfNeeded(g->name.isEmpty() ? QString::number(g->id) : g->name);
    if (!g->desc.isEmpty())
        head += QLatin1Char(' ') + Lexer::quoted(g->desc);
    return head + QLatin1Char('\n');
}

QString ElementText::title(const ElementRef &e) const
{
    const Model &m = m_document.model();
    switch (e.kind) {
    case ElementKind::Term:
        return m_document.termName(e.id);
    case ElementKind::Predicate:
        if (std::optional<Predicate> p = m.predicate(e.id))
            return p->name;
        break;
    case ElementKind::Group:
        return m_document.names().group(e.id);
    case ElementKind::Rule:
        if (std::optional<Rule> r = m.rule(e.id))
            return r->name;
        break;
    case ElementKind::Script:
        if (std::optional<Script> s = m.script(e.id))
            return s->name;
        break;
    case ElementKind::Task:
        if (std::optional<Task> t = m.task(e.id))
            return t->name;
        break;
    case ElementKind::None:
        break;
    }
    return QString::number(e.id);
}

QString ElementText::subtitle(const ElementRef &e) const
{
    const Model &m = m_document.model();
    const QString id = tr("ID %1").arg(e.id);
    const QString sep = QStringLiteral(" · ");
    switch (e.kind) {
    case ElementKind::Term: {
        const qsizetype subs = m_document.subclasses(e.id).size();
        if (subs == 0)
            return tr("Constant-term") + sep + id;
        return tr("Type-term") + sep + id + sep + tr("%n subclass(es)", nullptr, int(subs));
    }
    case ElementKind::Predicate:
        if (std::optional<Predicate> p = m.predicate(e.id))
            return tr("Predicate") + sep + m_document.names().predicateType(p->typeId) + sep + id +
                   sep + tr("%n slot(s)", nullptr, int(p->slots.size()));
        break;
    case ElementKind::Group:
        return tr("Group of props") + sep + id + sep +
               tr("%n prop(s)", nullptr, m_document.groupSizes().value(e.id));
    case ElementKind::Rule:
        if (std::optional<Rule> r = m.rule(e.id)) {
            QString kind = r->typeId == int(RuleType::Logic)   ? tr("Logic rule")
                           : r->typeId == int(RuleType::Event) ? tr("Event rule")
                                                               : tr("Action rule");
            if (r->typeId == int(RuleType::Action) && r->section(Section::EffectAdd).isEmpty() &&
                r->section(Section::EffectDel).isEmpty())
                kind = tr("Reflex (an action with no effects)");
            QString s = kind + sep + id + sep + tr("threshold %1").arg(r->effectiveThreshold());
            if (r->probability)
                s += sep + tr("probability %1").arg(*r->probability);
            return s;
        }
        break;
    case ElementKind::Script:
        if (std::optional<Script> s = m.script(e.id))
            return tr("Script (stored plan)") + sep + id + sep +
                   tr("%n step(s)", nullptr, int(s->steps.size()));
        break;
    case ElementKind::Task:
        if (std::optional<Task> t = m.task(e.id))
            return tr("Task") + sep + id + sep +
                   (t->expect == ExpectedOutcome::Plan ? tr("expects a plan")
                                                       : tr("expects no plan"));
        break;
    case ElementKind::None:
        break;
    }
    return id;
}

} // namespace sema::ui
