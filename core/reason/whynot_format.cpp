// "Why not?" as text and as JSON (reason/whynot.h).
#include "reason/whynot.h"
#include "reason/world.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QSet>

namespace sema::reason {

namespace {

class Tr
{
    Q_DECLARE_TR_FUNCTIONS(WhyNot)
};

QString verdictName(PreconditionVerdict::Kind k)
{
    switch (k) {
    case PreconditionVerdict::Kind::Holds:
        return QStringLiteral("holds");
    case PreconditionVerdict::Kind::Missing:
        return QStringLiteral("missing");
    case PreconditionVerdict::Kind::BelowThreshold:
        return QStringLiteral("below-threshold");
    }
    return {};
}

QString goalKindName(GoalVerdict::Kind k)
{
    switch (k) {
    case GoalVerdict::Kind::Holds:
        return QStringLiteral("holds");
    case GoalVerdict::Kind::Reachable:
        return QStringLiteral("reachable");
    case GoalVerdict::Kind::Unreachable:
        return QStringLiteral("unreachable");
    }
    return {};
}

QString ruleTypeName(int typeId)
{
    switch (static_cast<RuleType>(typeId)) {
    case RuleType::Logic:
        return QStringLiteral("logic");
    case RuleType::Action:
        return QStringLiteral("action");
    case RuleType::Event:
        return QStringLiteral("event");
    }
    return {};
}

QString indent(int depth)
{
    return QString(2 * depth, QLatin1Char(' '));
}

} // namespace

WhyPrinter::WhyPrinter(const World &world, notation::Language lang)
    : m_world(world)
    , m_printer(world, lang)
{}

QString WhyPrinter::verdict(const PreconditionVerdict &v, bool relaxed) const
{
    const QString fact = m_printer.fact(v.fact);
    switch (v.kind) {
    case PreconditionVerdict::Kind::Holds:
        return Tr::tr("holds: %1, validity %2 (threshold %3)")
            .arg(fact)
            .arg(v.validity)
            .arg(v.threshold);
    case PreconditionVerdict::Kind::Missing:
        return relaxed ? Tr::tr("missing: %1 never holds").arg(fact)
                       : Tr::tr("missing: %1 does not hold (no validity in this state)").arg(fact);
    case PreconditionVerdict::Kind::BelowThreshold:
        return relaxed ? Tr::tr("below the threshold: %1 reaches at most validity %2 < threshold "
                                "%3")
                             .arg(fact)
                             .arg(v.validity)
                             .arg(v.threshold)
                       : Tr::tr("below the threshold: %1 has validity %2 < threshold %3")
                             .arg(fact)
                             .arg(v.validity)
                             .arg(v.threshold);
    }
    return {};
}

QString WhyPrinter::mismatch(const Rule &rule, const TypeMismatch &m) const
{
    const notation::NameTable &names = m_printer.names();
    const RuleParam &p = rule.params[m.param];
    return m.constant ? Tr::tr("type mismatch: parameter %1 of %2 is the constant %3, not %4")
                            .arg(m.param + 1)
                            .arg(rule.name, names.term(m.type), names.term(m.term))
                      : Tr::tr("type mismatch: %1 does not fit parameter %2 of %3 (expected a "
                               "term below %4)")
                            .arg(names.term(m.term), p.varName, rule.name, names.term(m.type));
}

QString WhyPrinter::text(const Rule &rule, const RuleExplanation &e) const
{
    if (!e.error.isEmpty())
        return e.error + QLatin1Char('\n');
    QString out = Tr::tr("%1 (threshold %2): applies in %3 of %4 binding(s)")
                      .arg(rule.name)
                      .arg(e.threshold)
                      .arg(e.applying)
                      .arg(e.total) +
                  QLatin1Char('\n');
    if (e.truncated)
        out += Tr::tr("Only the first %1 bindings were judged one by one; the number that apply "
                      "is exact.")
                   .arg(e.considered) +
               QLatin1Char('\n');
    if (static_cast<qint64>(e.bindings.size()) < std::max(e.considered, e.applying))
        out += Tr::tr("The %1 most promising (fewest failing preconditions first):")
                   .arg(e.bindings.size()) +
               QLatin1Char('\n');
    for (const BindingExplanation &b : e.bindings) {
        const QString action = m_printer.action(rule.id, b.terms);
        out +=
            QLatin1Char('\n') +
            (b.applies
                 ? Tr::tr("%1: applies, its Effect+ facts get validity %2")
                       .arg(action)
                       .arg(b.validity)
                 : Tr::tr("%1: does not apply, %n failure(s)", nullptr, b.failing()).arg(action)) +
            QLatin1Char('\n');
        for (const TypeMismatch &m : b.mismatches)
            out += indent(1) + mismatch(rule, m) + QLatin1Char('\n');
        for (const PreconditionVerdict &v : b.preconditions)
            out += indent(1) + verdict(v) + QLatin1Char('\n');
        if (static_cast<RuleType>(rule.typeId) == RuleType::Logic)
            for (const auto &[f, v] : b.effects)
                out += indent(1) +
                       (v > 0 ? Tr::tr("derives %1: validity %2 in this state")
                                    .arg(m_printer.fact(f))
                                    .arg(v)
                              : Tr::tr("derives %1: false in this state").arg(m_printer.fact(f))) +
                       QLatin1Char('\n');
    }
    return out;
}

QJsonObject WhyPrinter::json(const PreconditionVerdict &v) const
{
    return {{QStringLiteral("fact"), m_printer.fact(v.fact)},
            {QStringLiteral("verdict"), verdictName(v.kind)},
            {QStringLiteral("validity"), v.validity},
            {QStringLiteral("threshold"), v.threshold}};
}

QJsonObject WhyPrinter::json(const Rule &rule, const TypeMismatch &m) const
{
    const notation::NameTable &names = m_printer.names();
    return {{QStringLiteral("param"), m.param + 1},
            {QStringLiteral("name"), rule.params[m.param].varName},
            {QStringLiteral("term"), names.term(m.term)},
            {QStringLiteral("type"), names.term(m.type)},
            {QStringLiteral("constant"), m.constant},
            {QStringLiteral("message"), mismatch(rule, m)}};
}

QJsonObject WhyPrinter::json(const Rule &rule, const RuleExplanation &e) const
{
    QJsonObject o{{QStringLiteral("rule"), rule.name},
                  {QStringLiteral("type"), ruleTypeName(rule.typeId)},
                  {QStringLiteral("threshold"), e.threshold},
                  {QStringLiteral("applies"), e.applies()},
                  {QStringLiteral("applying"), e.applying},
                  {QStringLiteral("total"), e.total},
                  {QStringLiteral("considered"), e.considered},
                  {QStringLiteral("truncated"), e.truncated}};
    if (!e.error.isEmpty())
        o.insert(QStringLiteral("error"), e.error);
    QJsonArray bindings;
    for (const BindingExplanation &b : e.bindings) {
        QJsonArray terms, pre, mismatches, effects;
        for (Id t : b.terms)
            terms.append(m_printer.names().term(t));
        for (const PreconditionVerdict &v : b.preconditions)
            pre.append(json(v));
        for (const TypeMismatch &m : b.mismatches)
            mismatches.append(json(rule, m));
        for (const auto &[f, v] : b.effects)
            effects.append(QJsonObject{{QStringLiteral("fact"), m_printer.fact(f)},
                                       {QStringLiteral("validity"), v}});
        QJsonObject bo{{QStringLiteral("action"), m_printer.action(rule.id, b.terms)},
                       {QStringLiteral("terms"), terms},
                       {QStringLiteral("applies"), b.applies},
                       {QStringLiteral("failing"), b.failing()},
                       {QStringLiteral("preconditions"), pre},
                       {QStringLiteral("mismatches"), mismatches},
                       {QStringLiteral("effects"), effects}};
        if (b.applies)
            bo.insert(QStringLiteral("validity"), b.validity);
        bindings.append(bo);
    }
    o.insert(QStringLiteral("bindings"), bindings);
    return o;
}

void WhyPrinter::whyText(
    const GoalExplanation &e, FactId f, int depth, QSet<FactId> &done, QString &out) const
{
    const FactWhy *w = e.whyOf(f);
    if (!w)
        return; // past the depth or the number of facts explained
    if (done.contains(f)) {
        out += indent(depth) + Tr::tr("(explained above)") + QLatin1Char('\n');
        return;
    }
    done.insert(f);
    if (w->noAdder) {
        out += indent(depth) + Tr::tr("no Action or Logic rule adds it") + QLatin1Char('\n');
        return;
    }
    if (w->adders > 0)
        out += indent(depth) +
               Tr::tr("%n binding(s) of the rules that add it, none with validity %1; the most "
                      "promising:",
                      nullptr, static_cast<int>(w->adders))
                   .arg(w->need) +
               QLatin1Char('\n');
    for (const Blocker &b : w->blockers) {
        const Rule *rule = m_world.rule(b.rule);
        if (b.terms.isEmpty()) {
            for (const TypeMismatch &m : b.mismatches)
                out += indent(depth) + mismatch(*rule, m) + QLatin1Char('\n');
            continue;
        }
        out += indent(depth) + m_printer.action(b.rule, b.terms) + QLatin1Char('\n');
        for (const TypeMismatch &m : b.mismatches)
            out += indent(depth + 1) + mismatch(*rule, m) + QLatin1Char('\n');
        if (b.failing.empty() && b.mismatches.empty())
            out += indent(depth + 1) +
                   Tr::tr("applies, but gives it validity %1 < %2").arg(b.validity).arg(w->need) +
                   QLatin1Char('\n');
        for (const PreconditionVerdict &v : b.failing) {
            const QString fact = m_printer.fact(v.fact);
            if (e.changing.contains(m_world.facts().predicate(v.fact))) {
                out += indent(depth + 1) + verdict(v, true) + QLatin1Char('\n');
                whyText(e, v.fact, depth + 2, done, out);
            } else if (v.kind == PreconditionVerdict::Kind::Missing) {
                out += indent(depth + 1) +
                       Tr::tr("missing: %1: no group of the context holds it, and no action "
                              "changes it")
                           .arg(fact) +
                       QLatin1Char('\n');
            } else {
                out += indent(depth + 1) +
                       Tr::tr("below the threshold: %1 has validity %2 < threshold %3, and no "
                              "action changes it")
                           .arg(fact)
                           .arg(v.validity)
                           .arg(v.threshold) +
                       QLatin1Char('\n');
            }
        }
    }
}

QString WhyPrinter::text(const GoalExplanation &e) const
{
    QString out = Tr::tr("Goal threshold %1; the relaxed planning graph levels off at level %2.")
                      .arg(e.threshold)
                      .arg(e.levelOff) +
                  QLatin1Char('\n');
    QSet<FactId> done;
    for (const GoalVerdict &g : e.goals) {
        const QString fact = m_printer.fact(g.fact);
        switch (g.kind) {
        case GoalVerdict::Kind::Holds:
            out += Tr::tr("%1: holds already, validity %2").arg(fact).arg(g.validity);
            break;
        case GoalVerdict::Kind::Reachable:
            out += Tr::tr("%1: reachable at level %2 of the relaxed planning graph, validity %3")
                       .arg(fact)
                       .arg(g.level)
                       .arg(g.best);
            break;
        case GoalVerdict::Kind::Unreachable:
            out += g.best > 0 ? Tr::tr("%1: unreachable: it reaches at most validity %2 < %3")
                                    .arg(fact)
                                    .arg(g.best)
                                    .arg(e.threshold)
                              : Tr::tr("%1: unreachable: it never holds").arg(fact);
            break;
        }
        out += QLatin1Char('\n');
        if (g.kind == GoalVerdict::Kind::Unreachable)
            whyText(e, g.fact, 1, done, out);
    }
    return out;
}

QJsonObject WhyPrinter::json(const GoalExplanation &e) const
{
    QJsonArray goals, why;
    for (const GoalVerdict &g : e.goals) {
        QJsonObject o{{QStringLiteral("fact"), m_printer.fact(g.fact)},
                      {QStringLiteral("verdict"), goalKindName(g.kind)},
                      {QStringLiteral("validity"), g.validity},
                      {QStringLiteral("best"), g.best},
                      {QStringLiteral("ground_reachable"), g.groundReachable}};
        if (g.level >= 0)
            o.insert(QStringLiteral("level"), g.level);
        goals.append(o);
    }
    for (const FactWhy &w : e.why) {
        QJsonArray blockers;
        for (const Blocker &b : w.blockers) {
            const Rule *rule = m_world.rule(b.rule);
            QJsonArray failing, mismatches, terms;
            for (Id t : b.terms)
                terms.append(m_printer.names().term(t));
            for (const PreconditionVerdict &v : b.failing)
                failing.append(json(v));
            for (const TypeMismatch &m : b.mismatches)
                mismatches.append(json(*rule, m));
            QJsonObject bo{{QStringLiteral("action"),
                            b.terms.isEmpty() ? rule->name : m_printer.action(b.rule, b.terms)},
                           {QStringLiteral("rule"), rule->name},
                           {QStringLiteral("terms"), terms},
                           {QStringLiteral("failing"), failing},
                           {QStringLiteral("mismatches"), mismatches}};
            if (b.failing.empty() && b.mismatches.empty())
                bo.insert(QStringLiteral("validity"), b.validity);
            blockers.append(bo);
        }
        why.append(QJsonObject{{QStringLiteral("fact"), m_printer.fact(w.fact)},
                               {QStringLiteral("need"), w.need},
                               {QStringLiteral("validity"), w.validity},
                               {QStringLiteral("best"), w.best},
                               {QStringLiteral("no_adder"), w.noAdder},
                               {QStringLiteral("adders"), w.adders},
                               {QStringLiteral("blockers"), blockers}});
    }
    return {{QStringLiteral("reachable"), e.reachable()},
            {QStringLiteral("goal_threshold"), e.threshold},
            {QStringLiteral("level_off"), e.levelOff},
            {QStringLiteral("goals"), goals},
            {QStringLiteral("why"), why}};
}

} // namespace sema::reason
