#include "printer.h"

#include "model/model.h"
#include "model/sqlutil.h"
#include "notation/lexer.h"

#include <algorithm>

namespace sema::notation {

NameTable::NameTable(const Model &model, bool preload)
    : m_model(&model)
{
    if (preload)
        this->preload();
}

void NameTable::preload() const
{
    if (m_all)
        return;
    const Model &m = *m_model;
    for (const Term &t : m.terms())
        m_terms.insert(t.id, t.name);
    for (const Predicate &p : m.predicates())
        m_predicates.insert(p.id, p.name);
    for (const Rule &r : m.rules())
        m_rules.insert(r.id, r.name);
    for (const Script &s : m.scripts())
        m_scripts.insert(s.id, s.name);
    for (const Group &g : m.groups())
        m_groups.insert(g.id, g.name.isEmpty() ? QString::number(g.id) : g.name);
    if (!m_types)
        m_types = m.predicateTypes();
    if (!m_allProps) {
        QList<Prop> all = m.props();
        m_props.reserve(all.size());
        for (Prop &p : all)
            m_props.insert(p.id, std::move(p));
        m_allProps = true;
    }
    defaultClassification();
    m_all = true;
}

QString
NameTable::cached(QHash<Id, QString> &cache, Id id, const std::function<QString(Id)> &read) const
{
    if (auto it = cache.constFind(id); it != cache.constEnd())
        return *it;
    if (m_all)
        return QString::number(id);
    const QString name = read(id);
    cache.insert(id, name);
    return name;
}

QString NameTable::term(Id id) const
{
    return cached(m_terms, id, [this](Id id) {
        const std::optional<Term> t = m_model->term(id);
        return t && !t->deleted ? t->name : QString::number(id);
    });
}
QString NameTable::predicate(Id id) const
{
    return cached(m_predicates, id, [this](Id id) {
        const std::optional<Predicate> p = m_model->predicate(id);
        return p && !p->deleted ? p->name : QString::number(id);
    });
}
QString NameTable::rule(Id id) const
{
    return cached(m_rules, id, [this](Id id) {
        const std::optional<Rule> r = m_model->rule(id);
        return r && !r->deleted ? r->name : QString::number(id);
    });
}
QString NameTable::script(Id id) const
{
    return cached(m_scripts, id, [this](Id id) {
        const std::optional<Script> s = m_model->script(id);
        return s && !s->deleted ? s->name : QString::number(id);
    });
}
QString NameTable::group(Id id) const
{
    // groupLabel() reads live groups only: a dead one prints as its ID, as in preload().
    return cached(m_groups, id, [this](Id id) { return m_model->groupLabel(id); });
}
QString NameTable::predicateType(int typeId) const
{
    if (!m_types)
        m_types = m_model->predicateTypes();
    return m_types->value(typeId, QString::number(typeId));
}
const Prop *NameTable::prop(Id id) const
{
    if (m_allProps) {
        auto it = m_props.constFind(id);
        return it == m_props.constEnd() ? nullptr : &*it;
    }
    auto it = m_propCache.find(id);
    if (it == m_propCache.end()) {
        std::optional<Prop> p = m_model->prop(id);
        if (p && p->deleted)
            p.reset();
        it = m_propCache.emplace(id, std::move(p)).first;
    }
    return it->second ? &*it->second : nullptr;
}
const QHash<Id, Prop> &NameTable::props() const
{
    if (!m_allProps) {
        QList<Prop> all = m_model->props();
        m_props.reserve(all.size());
        for (Prop &p : all)
            m_props.insert(p.id, std::move(p));
        m_allProps = true;
    }
    return m_props;
}
Id NameTable::defaultClassification() const
{
    if (!m_classification) {
        const QList<Id> cls = m_model->classificationPredicates();
        m_classification = cls.contains(ClassificationPredicateId) ? ClassificationPredicateId
                           : cls.isEmpty()                         ? 0
                                                                   : cls.first();
    }
    return *m_classification;
}

QString NameTable::fact(Id predicateId, const QList<Id> &terms) const
{
    QStringList names;
    for (Id t : terms)
        names << Lexer::quoteIfNeeded(term(t));
    return Lexer::quoteIfNeeded(predicate(predicateId)) + QLatin1Char('(') +
           names.join(QStringLiteral(", ")) + QLatin1Char(')');
}

QString NameTable::fact(Id propId) const
{
    const Prop *p = prop(propId);
    return p ? fact(p->predicateId, p->terms) : QStringLiteral("?%1").arg(propId);
}

namespace {

// The order of every list of props: by predicate, then terms.
bool propLess(const Prop &a, const Prop &b)
{
    if (a.predicateId != b.predicateId)
        return a.predicateId < b.predicateId;
    if (a.terms != b.terms)
        return std::lexicographical_compare(a.terms.cbegin(), a.terms.cend(), b.terms.cbegin(),
                                            b.terms.cend());
    return a.id < b.id;
}

} // namespace

Printer::Printer(const Model &model, Language lang)
    : m_model(model)
    , m_lang(lang)
    , m_names(model)
{}

QString Printer::name(const QString &n) const
{
    return Lexer::quoteIfNeeded(n);
}

namespace {

QString sectionText(Language lang, Keyword k, const QStringList &items)
{
    const QString open = QLatin1Char('(') + spelling(k, lang) + QLatin1Char(':');
    if (items.isEmpty())
        return open + QStringLiteral(" )");
    if (items.size() == 1)
        return open + QLatin1Char(' ') + items.first() + QLatin1Char(')');
    return open + QStringLiteral("\n  ") + items.join(QStringLiteral("\n  ")) + QLatin1Char(')');
}

} // namespace

QString Printer::section(Keyword k, const QStringList &items) const
{
    return sectionText(m_lang, k, items);
}

QString Printer::statement(const Statement &st) const
{
    QStringList args;
    for (const Arg &a : st.args)
        args << (a.isVar ? name(m_names.term(a.termId)) + QLatin1Char(' ') + a.varName
                         : name(m_names.term(a.termId)));
    return name(m_names.predicate(st.predicateId)) + QLatin1Char('(') +
           args.join(QStringLiteral(", ")) + QLatin1Char(')');
}

QString Printer::rule(const Rule &r) const
{
    const Keyword header = ruleHeader(r.typeId);
    QStringList lines;
    lines << kw(header) + QStringLiteral(": ") + name(r.name);
    QStringList params;
    for (const RuleParam &p : r.params)
        params << (p.isConstant()
                       ? name(m_names.term(p.typeTermId))
                       : name(m_names.term(p.typeTermId)) + QLatin1Char(' ') + p.varName);
    lines << QLatin1Char('(') + kw(Keyword::Parameters) + QStringLiteral(": ") +
                 params.join(QStringLiteral(", ")) + QLatin1Char(')');
    const Keyword sections[] = {Keyword::Precondition, Keyword::EffectAdd, Keyword::EffectDel};
    for (int s = 0; s < SectionCount; ++s) {
        QStringList items;
        for (const Statement &st : r.sections[s])
            items << statement(st);
        lines << section(sections[s], items);
    }
    if (r.threshold)
        lines << section(Keyword::Threshold, {QString::number(*r.threshold)});
    if (r.probability)
        lines << section(Keyword::Probability, {QString::number(*r.probability)});
    if (!r.desc.isEmpty())
        lines << section(Keyword::Description, {Lexer::quoted(r.desc)});
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

QStringList Printer::facts(const QList<ScriptFact> &facts) const
{
    QStringList out;
    for (const ScriptFact &f : facts)
        out << m_names.fact(f.propId) + (f.control ? QStringLiteral("*") : QString());
    return out;
}

QString Printer::script(const Script &s) const
{
    QList<PlanTextStep> steps;
    for (const ScriptStep &st : s.steps) {
        QString action;
        if (st.isScript) {
            action =
                kw(Keyword::Plan) + QStringLiteral(": ") + name(m_names.script(st.ruleOrScriptId));
        } else {
            QStringList terms;
            for (Id t : st.terms)
                terms << name(m_names.term(t));
            action = name(m_names.rule(st.ruleOrScriptId)) + QLatin1Char('(') +
                     terms.join(QStringLiteral(", ")) + QLatin1Char(')');
        }
        steps.append({action, facts(st.facts)});
    }
    return planText(m_lang, s.name, s.desc, facts(s.precondition), steps);
}

QString planText(Language lang,
                 const QString &name,
                 const QString &desc,
                 const QStringList &precondition,
                 const QList<PlanTextStep> &steps)
{
    auto section = [&](Keyword k, const QStringList &items) {
        return sectionText(lang, k, items);
    };
    QStringList lines;
    lines << spelling(Keyword::Plan, lang) + QStringLiteral(": ") + Lexer::quoteIfNeeded(name);
    if (!desc.isEmpty())
        lines << section(Keyword::Description, {Lexer::quoted(desc)});
    lines << section(Keyword::Precondition, precondition);
    for (qsizetype i = 0; i < steps.size(); ++i) {
        QString line = QStringLiteral("(%1: ").arg(i + 1) + steps[i].action;
        if (!steps[i].facts.isEmpty())
            line += QStringLiteral("\n  ") + steps[i].facts.join(QStringLiteral("\n  "));
        lines << line + QLatin1Char(')');
    }
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

QString Printer::task(const Task &t) const
{
    QStringList lines;
    QString head = kw(Keyword::Task) + QStringLiteral(": ") + name(t.name);
    if (!t.desc.isEmpty())
        head += QLatin1Char(' ') + Lexer::quoted(t.desc);
    lines << head;
    QStringList groups;
    for (Id g : t.context)
        groups << name(m_names.group(g));
    lines << QLatin1Char('(') + kw(Keyword::Context) + QStringLiteral(": ") +
                 groups.join(QStringLiteral(", ")) + QLatin1Char(')');
    QStringList goal;
    for (Id p : t.goal)
        goal << m_names.fact(p);
    lines << section(Keyword::Goal, goal);
    lines << section(
        Keyword::Expect,
        {kw(t.expect == ExpectedOutcome::Plan ? Keyword::ExpectPlan : Keyword::ExpectNoPlan)});
    const std::pair<Keyword, std::optional<int>> numbers[] = {{Keyword::MaxSteps, t.maxSteps},
                                                              {Keyword::MinValidity, t.minValidity},
                                                              {Keyword::MinSuccess, t.minSuccess},
                                                              {Keyword::Runs, t.runs}};
    for (const auto &[k, v] : numbers)
        if (v)
            lines << section(k, {QString::number(*v)});
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

const Printer::Layout &Printer::layout() const
{
    if (m_layout)
        return *m_layout;
    Layout out;
    QSet<Id> liveGroups;
    for (const Group &g : m_model.groups())
        liveGroups.insert(g.id);
    QSet<Id> grouped;
    for (const Membership &mb : m_model.memberships()) {
        if (!liveGroups.contains(mb.groupId) || !m_names.prop(mb.propId))
            continue;
        out.byGroup[mb.groupId] << mb;
        grouped.insert(mb.propId);
    }
    // One order for every list of props: by predicate, then terms. Ranked once,
    // so sorting a group compares integers.
    QList<const Prop *> ordered;
    ordered.reserve(m_names.props().size());
    for (const Prop &p : m_names.props())
        ordered << &p;
    std::sort(ordered.begin(), ordered.end(),
              [](const Prop *a, const Prop *b) { return propLess(*a, *b); });
    QHash<Id, qsizetype> rank;
    rank.reserve(ordered.size());
    for (qsizetype i = 0; i < ordered.size(); ++i)
        rank.insert(ordered[i]->id, i);
    for (QList<Membership> &members : out.byGroup)
        std::sort(members.begin(), members.end(), [&](const Membership &a, const Membership &b) {
            return rank.value(a.propId) < rank.value(b.propId);
        });
    for (const Prop *p : std::as_const(ordered)) {
        if (grouped.contains(p->id))
            continue;
        if (isEdge(*p))
            out.parents[p->terms[0]] << p->terms[1];
        else
            out.ungrouped << p->id;
    }
    m_layout = std::move(out);
    return *m_layout;
}

bool Printer::isEdge(const Prop &p) const
{
    const Id cls = m_names.defaultClassification();
    return p.predicateId == cls && cls != 0 && p.terms.size() == 2;
}

QString Printer::factText(Id propId) const
{
    const Prop *p = m_names.prop(propId);
    if (p && isEdge(*p))
        return name(m_names.term(p->terms[0])) + QLatin1Char(' ') + kw(Keyword::Is) +
               QLatin1Char(' ') + name(m_names.term(p->terms[1]));
    return m_names.fact(propId);
}

bool Printer::inLiveGroup(Id propId) const
{
    const Database &db = m_model.database();
    if (!db.hasTable(QStringLiteral("PropGroups")))
        return false;
    if (!m_liveGroups) {
        QSet<Id> live;
        for (const Group &g : m_model.groups())
            live.insert(g.id);
        m_liveGroups = std::move(live);
    }
    QSqlQuery q = runQuery(db,
                           QStringLiteral("SELECT GroupID FROM PropGroups WHERE PropID = ? AND %1")
                               .arg(db.live(QStringLiteral("PropGroups"))),
                           {propId});
    while (q.next())
        if (m_liveGroups->contains(q.value(0).toLongLong()))
            return true;
    return false;
}

QList<Id> Printer::parents(Id termId) const
{
    if (m_layout)
        return m_layout->parents.value(termId);
    const Id cls = m_names.defaultClassification();
    if (cls == 0)
        return {};
    // Edges have the term in slot 1 (the unary + keeps SQLite on Props_Term).
    const Database &db = m_model.database();
    QSqlQuery q = runQuery(db,
                           QStringLiteral("SELECT ID FROM Props WHERE TermNo = 1 AND TermID = ? "
                                          "AND +PredicateID = ? AND %1 ORDER BY ID")
                               .arg(db.live(QStringLiteral("Props"))),
                           {termId, cls});
    QList<Id> candidates;
    while (q.next())
        candidates << q.value(0).toLongLong();
    QList<const Prop *> edges;
    for (Id c : std::as_const(candidates)) {
        const Prop *p = m_names.prop(c);
        if (p && isEdge(*p) && p->terms[0] == termId && !inLiveGroup(c))
            edges << p;
    }
    std::sort(edges.begin(), edges.end(),
              [](const Prop *a, const Prop *b) { return propLess(*a, *b); });
    QList<Id> out;
    for (const Prop *p : std::as_const(edges))
        out << p->terms[1];
    return out;
}

QList<Membership> Printer::members(Id groupId) const
{
    if (m_layout)
        return m_layout->byGroup.value(groupId);
    QList<Membership> out;
    const QList<Membership> all = m_model.memberships(groupId);
    // A big group names much of the model: one bulk read beats a read per prop.
    if (all.size() > 2000)
        m_names.preload();
    for (const Membership &mb : all)
        if (m_names.prop(mb.propId))
            out << mb;
    std::sort(out.begin(), out.end(), [this](const Membership &a, const Membership &b) {
        return propLess(*m_names.prop(a.propId), *m_names.prop(b.propId));
    });
    return out;
}

QString Printer::termEntry(const Term &t, const QList<Id> *parentIds) const
{
    QString line = QStringLiteral("  ") + name(t.name);
    if (parentIds && !parentIds->isEmpty()) {
        QStringList parents;
        for (Id p : *parentIds)
            parents << name(m_names.term(p));
        line += QLatin1Char(' ') + kw(Keyword::Is) + QLatin1Char(' ') +
                parents.join(QStringLiteral(", "));
    }
    if (!t.desc.isEmpty())
        line += QLatin1Char(' ') + Lexer::quoted(t.desc);
    return line;
}

QString Printer::predicateEntry(const Predicate &p) const
{
    QStringList slots;
    for (Id s : p.slots)
        slots << name(m_names.term(s));
    QString line = QStringLiteral("  ") +
                   name(m_lang == Language::English && !englishPredicateType(p.typeId).isEmpty()
                            ? englishPredicateType(p.typeId)
                            : m_names.predicateType(p.typeId)) +
                   QLatin1Char(' ') + name(p.name) + QLatin1Char('(') +
                   slots.join(QStringLiteral(", ")) + QLatin1Char(')');
    if (!p.desc.isEmpty())
        line += QLatin1Char(' ') + Lexer::quoted(p.desc);
    return line;
}

QString Printer::groupText(const Group &g, const QList<Membership> &members) const
{
    QString head = kw(Keyword::Group) + QStringLiteral(": ") +
                   name(g.name.isEmpty() ? QString::number(g.id) : g.name);
    if (!g.desc.isEmpty())
        head += QLatin1Char(' ') + Lexer::quoted(g.desc);
    QStringList lines{head};
    for (const Membership &mb : members)
        lines << QStringLiteral("  ") + factText(mb.propId) +
                     (mb.validity == 100 ? QString() : QStringLiteral(" : %1").arg(mb.validity));
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

QString Printer::term(Id id) const
{
    const std::optional<Term> t = m_model.term(id);
    if (!t || t->deleted)
        return {};
    const QList<Id> ps = parents(id);
    return kw(Keyword::Terms) + QStringLiteral(":\n") + termEntry(*t, &ps) + QLatin1Char('\n');
}

QString Printer::predicate(Id id) const
{
    const std::optional<Predicate> p = m_model.predicate(id);
    if (!p || p->deleted)
        return {};
    return kw(Keyword::Predicates) + QStringLiteral(":\n") + predicateEntry(*p) + QLatin1Char('\n');
}

QString Printer::group(Id id) const
{
    const std::optional<Group> g = m_model.group(id);
    return g ? groupText(*g, members(id)) : QString();
}

QString Printer::model() const
{
    // The whole model: every name at once, and one layout for every entry.
    m_names.preload();
    const Layout &lay = layout();
    QStringList out;
    out << (m_lang == Language::Russian
                ? QStringLiteral("# Семантическая модель Sema (нотация: docs/notation.md)\n")
                : QStringLiteral("# Sema semantic model (notation: docs/notation.md)\n"));

    const QList<Predicate> predicates = m_model.predicates();
    if (!predicates.isEmpty()) {
        QStringList lines{kw(Keyword::Predicates) + QLatin1Char(':')};
        for (const Predicate &p : predicates)
            lines << predicateEntry(p);
        out << lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
    }

    const QList<Term> terms = m_model.terms();
    if (!terms.isEmpty()) {
        QStringList lines{kw(Keyword::Terms) + QLatin1Char(':')};
        for (const Term &t : terms) {
            auto it = lay.parents.constFind(t.id);
            lines << termEntry(t, it == lay.parents.constEnd() ? nullptr : &*it);
        }
        out << lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
    }

    // Props by group; a prop in no group is printed once, outside the groups.
    static const QList<Membership> none;
    for (const Group &g : m_model.groups()) {
        auto it = lay.byGroup.constFind(g.id);
        out << groupText(g, it == lay.byGroup.constEnd() ? none : *it);
    }

    if (const QList<Id> &ungrouped = lay.ungrouped; !ungrouped.isEmpty()) {
        QStringList lines{kw(Keyword::Props) + QLatin1Char(':')};
        for (Id id : ungrouped)
            lines << QStringLiteral("  ") + m_names.fact(id);
        out << lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
    }

    for (const Rule &r : m_model.rules())
        out << rule(r);
    for (const Script &s : m_model.scripts())
        out << script(s);
    for (const Task &t : m_model.tasks())
        out << task(t);
    return out.join(QLatin1Char('\n'));
}

} // namespace sema::notation
