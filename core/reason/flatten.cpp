#include "reason/flatten.h"

#include "model/model.h"
#include "notation/apply.h"
#include "reason/derived.h"
#include "reason/grounding.h"
#include "reason/planformat.h"
#include "reason/world.h"

#include <QCoreApplication>

namespace sema::reason {

namespace {

class Tr
{
    Q_DECLARE_TR_FUNCTIONS(Validator)
};

class Flattener
{
public:
    Flattener(World &world, const QString &file)
        : m_world(world)
        , m_model(world.model())
        , m_file(file)
    {}

    Status fail(const notation::Pos &p, const QString &message) const
    {
        const QString where = QStringLiteral("%1:%2").arg(p.line).arg(p.column);
        return Error{(m_file.isEmpty() ? where : m_file + QLatin1Char(':') + where) +
                     QStringLiteral(": ") + message};
    }

    Result<std::vector<ListedFact>> facts(const QList<notation::FactAst> &list) const
    {
        std::vector<ListedFact> out;
        for (const notation::FactAst &f : list) {
            Result<std::pair<Id, QList<Id>>> r = notation::resolveFact(m_model, f);
            if (!r) {
                const std::optional<notation::TextPosition> p = notation::errorPosition(r.error());
                return Error{fail(f.pos, p ? p->message : r.error()).error()};
            }
            out.push_back({m_world.facts().intern(r->first, {r->second.cbegin(), r->second.cend()}),
                           f.pos, f.control});
        }
        return out;
    }

    Status steps(const QList<notation::StepAst> &steps, std::vector<FlatStep> &out)
    {
        for (const notation::StepAst &st : steps) {
            const QString label = Tr::tr("step %1").arg(st.no);
            if (st.isScript) {
                const std::optional<Id> id = m_model.scriptId(st.action.text);
                if (!id)
                    return fail(st.action.pos, Tr::tr("%1: no plan '%2' among the model's scripts")
                                                   .arg(label, st.action.text));
                if (Status s = script(*id, st.no, st.pos, label, 0, out); !s)
                    return s;
            } else {
                const std::optional<Id> id = m_model.ruleId(st.action.text);
                const Rule *rule = id ? m_world.rule(*id) : nullptr;
                if (!rule || rule->typeId != static_cast<int>(RuleType::Action))
                    return fail(
                        st.action.pos,
                        Tr::tr("%1: no Action rule '%2' in the model").arg(label, st.action.text));
                FlatStep f{rule->id, st.no, {}, st.pos, label, {}};
                for (const notation::Name &n : st.terms) {
                    const std::optional<Id> t = m_model.termId(n.text);
                    if (!t)
                        return fail(n.pos, Tr::tr("%1: unknown term '%2'").arg(label, n.text));
                    f.terms << *t;
                }
                out.push_back(std::move(f));
            }
            Result<std::vector<ListedFact>> listed = facts(st.facts);
            if (!listed)
                return Error{listed.error()};
            out.back().facts = std::move(listed).value();
        }
        return {};
    }

    // A stored plan's steps, its own fact lists included.
    Status script(Id id,
                  int no,
                  const notation::Pos &pos,
                  const QString &label,
                  int depth,
                  std::vector<FlatStep> &out)
    {
        const std::optional<Script> s = m_model.script(id);
        if (!s || depth > 16)
            return fail(pos,
                        Tr::tr("%1: the sub-plans nest too deep (a plan that contains itself?)")
                            .arg(label));
        // The plan itself (an empty label) numbers its steps; a sub-plan's
        // steps carry the number of the step that calls it.
        const bool top = label.isEmpty();
        FlatStep precondition{0,
                              no,
                              {},
                              pos,
                              top ? Tr::tr("precondition")
                                  : Tr::tr("%1 (plan %2, precondition)").arg(label, s->name),
                              {}};
        listed(s->precondition, pos, precondition.facts);
        out.push_back(std::move(precondition));
        for (qsizetype i = 0; i < s->steps.size(); ++i) {
            const ScriptStep &st = s->steps[i];
            const int n = top ? static_cast<int>(i) + 1 : no;
            const QString inner =
                top ? Tr::tr("step %1").arg(n)
                    : Tr::tr("%1 (plan %2, step %3)").arg(label, s->name).arg(i + 1);
            if (st.isScript) {
                if (Status r = script(st.ruleOrScriptId, n, pos, inner, depth + 1, out); !r)
                    return r;
            } else {
                out.push_back({st.ruleOrScriptId, n, st.terms, pos, inner, {}});
            }
            listed(st.facts, pos, out.back().facts);
        }
        return {};
    }

private:
    void listed(const QList<ScriptFact> &facts,
                const notation::Pos &pos,
                std::vector<ListedFact> &out) const
    {
        for (const ScriptFact &f : facts)
            if (const FactId fact = m_world.propFact(f.propId); fact != NoFact)
                out.push_back({fact, pos, f.control});
    }

    World &m_world;
    const Model &m_model;
    QString m_file;
};

} // namespace

Result<FlatPlan> flatten(World &world, const notation::ScriptAst &plan, const QString &fileName)
{
    Flattener flat(world, fileName);
    FlatPlan out;
    Result<std::vector<ListedFact>> precondition = flat.facts(plan.precondition);
    if (!precondition)
        return Error{precondition.error()};
    out.precondition = std::move(precondition).value();
    if (Status s = flat.steps(plan.steps, out.steps); !s)
        return Error{s.error()};
    return out;
}

Result<FlatPlan> flatten(World &world, Id script)
{
    Flattener flat(world, {});
    FlatPlan out;
    if (Status s = flat.script(script, 0, {}, {}, 0, out.steps); !s)
        return Error{s.error()};
    // The script's own precondition is the plan's, not a step.
    out.precondition = std::move(out.steps.front().facts);
    out.steps.erase(out.steps.begin());
    return out;
}

PlanValidation checkPlan(World &world, const Grounding &g, const FlatPlan &flat)
{
    const std::vector<FlatStep> &steps = flat.steps;
    const PlanPrinter names(world);
    PlanValidation out;
    auto problem = [&](int step, const notation::Pos &p, const QString &message) {
        out.problems.append({step, p.line, p.column, message});
    };
    const Derivations derived(world, g);
    Validities base = g.initial;
    Validities state = derived.close(base);
    std::unordered_map<FactId, QString> deletedBy; // fact -> the step that made it false
    auto checkListed = [&](int step, const QString &label, const std::vector<ListedFact> &list) {
        for (const ListedFact &l : list)
            if (!state.contains(l.fact))
                problem(step, l.pos,
                        Tr::tr("%1: the plan checks %2 here, but it is false at this point")
                            .arg(label, names.fact(l.fact)));
    };
    checkListed(0, Tr::tr("precondition"), flat.precondition);
    for (int i = 0; i < static_cast<int>(steps.size()) && out.problems.isEmpty(); ++i) {
        const FlatStep &st = steps[static_cast<std::size_t>(i)];
        if (st.rule == 0) {
            checkListed(st.no, st.label, st.facts);
            continue;
        }
        const Rule &rule = *world.rule(st.rule);
        if (st.terms.size() != rule.params.size()) {
            problem(st.no, st.pos,
                    Tr::tr("%1: %2 takes %3 term(s), the plan gives %4")
                        .arg(st.label, rule.name)
                        .arg(rule.params.size())
                        .arg(st.terms.size()));
            break;
        }
        for (qsizetype k = 0; k < rule.params.size(); ++k) {
            const RuleParam &param = rule.params[k];
            const Id t = st.terms[k];
            const bool fits =
                param.isConstant() ? t == param.typeTermId : world.isBelow(t, param.typeTermId);
            if (!fits)
                problem(st.no, st.pos,
                        param.isConstant()
                            ? Tr::tr("%1: parameter %2 of %3 is the constant %4, the plan gives %5")
                                  .arg(st.label)
                                  .arg(k + 1)
                                  .arg(rule.name, world.model().termName(param.typeTermId),
                                       world.model().termName(t))
                            : Tr::tr("%1: %2 does not fit parameter %3 of %4 (expected a term "
                                     "below %5)")
                                  .arg(st.label, world.model().termName(t), param.varName,
                                       rule.name, world.model().termName(param.typeTermId)));
        }
        if (!out.problems.isEmpty())
            break;
        const std::optional<GroundRule> bound = bindRule(world, rule, st.terms);
        if (!bound) {
            problem(
                st.no, st.pos,
                Tr::tr("%1: rule %2 cannot be read (see sema-cli check)").arg(st.label, rule.name));
            break;
        }
        int v = 100;
        for (FactId p : bound->pre) {
            const auto it = state.find(p);
            if (it == state.end()) {
                const auto del = deletedBy.find(p);
                problem(st.no, st.pos,
                        del != deletedBy.end()
                            ? Tr::tr("%1: precondition %2 of %3 does not hold: %4 made it "
                                     "false")
                                  .arg(st.label, names.fact(p), rule.name, del->second)
                            : Tr::tr("%1: precondition %2 of %3 does not hold: no group of the "
                                     "context holds it, and no earlier step adds it")
                                  .arg(st.label, names.fact(p), rule.name));
            } else if (it->second < bound->threshold) {
                problem(st.no, st.pos,
                        Tr::tr("%1: precondition %2 of %3 has validity %4, below the rule's "
                               "threshold %5")
                            .arg(st.label, names.fact(p), rule.name)
                            .arg(it->second)
                            .arg(bound->threshold));
            } else {
                v = std::min(v, it->second);
            }
        }
        if (!out.problems.isEmpty())
            break;
        for (FactId d : bound->del)
            if (base.erase(d))
                deletedBy[d] = st.label;
        for (FactId a : bound->add) {
            base[a] = v;
            deletedBy.erase(a);
        }
        state = derived.close(base);
        PlanStep ps;
        ps.rule = rule.id;
        ps.terms = st.terms;
        ps.level = static_cast<int>(out.plan.steps.size());
        ps.pre = bound->pre;
        ps.add = bound->add;
        ps.del = bound->del;
        out.plan.steps.push_back(std::move(ps));
        checkListed(st.no, st.label, st.facts);
    }
    out.valid = out.problems.isEmpty();
    if (out.valid) {
        std::vector<FactId> finalFacts;
        for (const ListedFact &l : steps.empty() ? flat.precondition : steps.back().facts)
            finalFacts.push_back(l.fact);
        out.plan.levels = static_cast<int>(out.plan.steps.size());
        annotate(world, g, finalFacts, out.plan);
        out.finalState = std::move(state);
    }
    return out;
}

} // namespace sema::reason
