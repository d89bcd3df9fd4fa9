#include "elementtext.h"

#include "document.h"
#include "notation/printer.h"

#include <optional>

namespace sema::ui {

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
