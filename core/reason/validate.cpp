#include "reason/validate.h"

#include "model/model.h"
#include "notation/apply.h"
#include "notation/parser.h"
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

struct Listed
{
    FactId fact = NoFact;
    notation::Pos pos;
};

// One step of the plan with its sub-plans expanded: the rule, its terms, and
// the facts listed after it. A sub-plan's precondition is a step with no rule.
struct FlatStep
{
    Id rule = 0; // 0: only the facts are checked
    int no = 0;  // the plan's own step number
    QList<Id> terms;
    notation::Pos pos;
    QString label; // "step 3", or "step 3 (План: X, step 1)"
    std::vector<Listed> facts;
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

    Result<std::vector<Listed>> facts(const QList<notation::FactAst> &list) const
    {
        std::vector<Listed> out;
        for (const notation::FactAst &f : list) {
            Result<std::pair<Id, QList<Id>>> r = notation::resolveFact(m_model, f);
            if (!r) {
                const std::optional<notation::TextPosition> p = notation::errorPosition(r.error());
                return Error{fail(f.pos, p ? p->message : r.error()).error()};
            }
            out.push_back(
                {m_world.facts().intern(r->first, {r->second.cbegin(), r->second.cend()}), f.pos});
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
            Result<std::vector<Listed>> listed = facts(st.facts);
            if (!listed)
                return Error{listed.error()};
            out.back().facts = std::move(listed).value();
        }
        return {};
    }

private:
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
        FlatStep precondition{
            0, no, {}, pos, Tr::tr("%1 (plan %2, precondition)").arg(label, s->name), {}};
        for (const ScriptFact &f : s->precondition)
            if (const FactId fact = m_world.propFact(f.propId); fact != NoFact)
                precondition.facts.push_back({fact, pos});
        out.push_back(std::move(precondition));
        for (qsizetype i = 0; i < s->steps.size(); ++i) {
            const ScriptStep &st = s->steps[i];
            const QString inner = Tr::tr("%1 (plan %2, step %3)").arg(label, s->name).arg(i + 1);
            if (st.isScript) {
                if (Status r = script(st.ruleOrScriptId, no, pos, inner, depth + 1, out); !r)
                    return r;
            } else {
                out.push_back({st.ruleOrScriptId, no, st.terms, pos, inner, {}});
            }
            for (const ScriptFact &f : st.facts)
                if (const FactId fact = m_world.propFact(f.propId); fact != NoFact)
                    out.back().facts.push_back({fact, pos});
        }
        return {};
    }

    World &m_world;
    const Model &m_model;
    QString m_file;
};

} // namespace

Result<PlanValidation>
validatePlan(World &world, const QList<Id> &context, const QString &text, const QString &fileName)
{
    const Result<notation::Document> doc = notation::parse(text, fileName);
    if (!doc)
        return Error{doc.error()};
    const qsizetype others = doc->terms.size() + doc->predicates.size() + doc->groups.size() +
                             doc->ungroupedProps.size() + doc->rules.size() + doc->tasks.size();
    if (doc->scripts.size() != 1 || others != 0)
        return Error{Tr::tr("%1: expected exactly one plan (План: …), found %2 plan(s) and %3 "
                            "other element(s)")
                         .arg(fileName.isEmpty() ? Tr::tr("the text") : fileName)
                         .arg(doc->scripts.size())
                         .arg(others)};
    const notation::ScriptAst &ast = doc->scripts.first();
    Flattener flat(world, fileName);
    Result<std::vector<Listed>> precondition = flat.facts(ast.precondition);
    if (!precondition)
        return Error{precondition.error()};
    std::vector<FlatStep> steps;
    if (Status s = flat.steps(ast.steps, steps); !s)
        return Error{s.error()};

    const Grounding g = ground(world, world.context(context));
    const PlanPrinter names(world);
    PlanValidation out;
    auto problem = [&](int step, const notation::Pos &p, const QString &message) {
        out.problems.append({step, p.line, p.column, message});
    };
    const Derivations derived(world, g);
    Validities base = g.initial;
    Validities state = derived.close(base);
    std::unordered_map<FactId, QString> deletedBy; // fact -> the step that made it false
    auto checkListed = [&](int step, const QString &label, const std::vector<Listed> &list) {
        for (const Listed &l : list)
            if (!state.contains(l.fact))
                problem(step, l.pos,
                        Tr::tr("%1: the plan checks %2 here, but it is false at this point")
                            .arg(label, names.fact(l.fact)));
    };
    checkListed(0, Tr::tr("precondition"), *precondition);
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
        ps.level = i;
        ps.pre = bound->pre;
        ps.add = bound->add;
        ps.del = bound->del;
        out.plan.steps.push_back(std::move(ps));
        checkListed(st.no, st.label, st.facts);
    }
    out.valid = out.problems.isEmpty();
    if (out.valid) {
        std::vector<FactId> finalFacts;
        for (const Listed &l : steps.empty() ? *precondition : steps.back().facts)
            finalFacts.push_back(l.fact);
        out.plan.levels = static_cast<int>(out.plan.steps.size());
        annotate(world, g, finalFacts, out.plan);
    }
    return out;
}

} // namespace sema::reason
