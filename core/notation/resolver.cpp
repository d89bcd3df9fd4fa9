#include "notation/resolver.h"

#include "model/validation.h"
#include "notation/keywords.h"

namespace sema::notation::detail {

void Resolver::fail(const Pos &p, const QString &message) const
{
    const QString where = QStringLiteral("%1:%2").arg(p.line).arg(p.column);
    throw Failure{m_file.isEmpty() ? where + QStringLiteral(": ") + message
                                   : QStringLiteral("%1:%2: %3").arg(m_file, where, message)};
}

void Resolver::readClassification()
{
    const QList<Id> cls = m_model.classificationPredicates();
    m_classification = cls.contains(ClassificationPredicateId) ? ClassificationPredicateId
                       : cls.isEmpty()                         ? 0
                                                               : cls.first();
    if (m_classification && !m_predicateDefs.contains(m_classification))
        if (std::optional<Predicate> p = m_model.predicate(m_classification))
            m_predicateDefs.insert(p->id, *p);
}

Id Resolver::find(QHash<QString, Id> &table,
                  const QString &name,
                  const std::function<std::optional<Id>(const QString &)> &inModel) const
{
    auto it = table.find(name);
    if (it == table.end() && m_lookUp)
        it = table.insert(name, inModel(name).value_or(0));
    return it == table.end() ? 0 : *it;
}

Id Resolver::predicateNamed(const QString &name) const
{
    const Id id =
        find(m_predicates, name, [&](const QString &n) { return m_model.predicateId(n); });
    if (id && !m_predicateDefs.contains(id))
        if (std::optional<Predicate> p = m_model.predicate(id))
            m_predicateDefs.insert(id, *p);
    return id;
}

void Resolver::readRules()
{
    for (const Rule &r : m_model.rules())
        m_rules.insert(r.name, r.id);
}

void Resolver::readScripts()
{
    for (const Script &s : m_model.scripts())
        m_scripts.insert(s.name, s.id);
}

QString Resolver::definedWhere() const
{
    // One element's text (the editor's text pane) has no file and defines nothing else.
    return m_file.isEmpty() ? tr("in the model") : tr("in the model or in this file");
}

Id Resolver::classification(const Pos &p) const
{
    if (!m_classification)
        fail(p, tr("'это' needs a classification predicate such as ЭТО in the model"));
    return m_classification;
}

Id Resolver::termId(const Name &n) const
{
    const Id id = find(m_terms, n.text, [&](const QString &t) { return m_model.termId(t); });
    if (!id)
        fail(n.pos,
             tr("unknown term '%1' (expected a term defined %2)").arg(n.text, definedWhere()));
    return id;
}

Id Resolver::predicateId(const Name &n) const
{
    const Id id = predicateNamed(n.text);
    if (!id)
        fail(n.pos, tr("unknown predicate '%1' (expected a predicate defined %2)")
                        .arg(n.text, definedWhere()));
    return id;
}

Id Resolver::groupId(const Name &n) const
{
    if (const Id id = m_groups.value(n.text))
        return id;
    std::optional<Id> existing = m_model.groupId(n.text);
    if (!existing)
        fail(n.pos,
             tr("unknown group '%1' (expected a group defined %2)").arg(n.text, definedWhere()));
    return *existing;
}

Predicate Resolver::predicate(const PredicateAst &p) const
{
    Predicate def;
    def.name = p.name.text;
    def.desc = p.desc.value_or(QString());
    if (!m_types) {
        QHash<int, QString> dbTypes = m_model.predicateTypes();
        QHash<QString, int> types;
        for (auto it = dbTypes.cbegin(); it != dbTypes.cend(); ++it)
            types.insert(it.value(), it.key());
        for (int id = 1; id <= 5; ++id)
            types.insert(englishPredicateType(id), id);
        m_types.emplace(std::move(dbTypes), std::move(types));
    }
    const auto &[dbTypes, types] = *m_types;
    bool numeric = false;
    const int typeNo = p.type.text.toInt(&numeric);
    if (numeric && dbTypes.contains(typeNo))
        def.typeId = typeNo;
    else if (types.contains(p.type.text))
        def.typeId = types.value(p.type.text);
    else
        fail(p.type.pos, tr("unknown predicate type '%1' (expected Свойство, Классификация, "
                            "Состояние, Позиция or Принадлежность)")
                             .arg(p.type.text));
    for (const Name &s : p.slots)
        def.slots << termId(s);
    return def;
}

void Resolver::checkNewPredicate(const PredicateAst &p, const Predicate &def) const
{
    check(p.name.pos, m_model.checkName(tr("Predicate"), def.name));
    if (def.slots.isEmpty())
        fail(p.name.pos,
             tr("predicate '%1' has no slots (expected at least one type-term)").arg(def.name));
    if (def.typeId == int(PredicateType::Classification) && def.slots.size() != 2)
        fail(p.name.pos, tr("classification predicate '%1' has %2 slots (expected 2)")
                             .arg(def.name)
                             .arg(def.slots.size()));
    check(p.name.pos, validation::checkDesc(tr("predicate"), def.name, def.desc));
}

std::pair<Id, QList<Id>> Resolver::fact(const FactAst &f) const
{
    Id predicate = 0;
    if (f.isClassification)
        predicate = classification(f.pos);
    else
        predicate = predicateId(f.predicate);
    const Predicate &def = m_predicateDefs[predicate];
    if (f.terms.size() != def.slots.size())
        fail(f.pos, tr("%1 takes %2 terms, found %3")
                        .arg(def.name)
                        .arg(def.slots.size())
                        .arg(f.terms.size()));
    QList<Id> terms;
    for (const Name &n : f.terms)
        terms << termId(n);
    return {predicate, terms};
}

Rule Resolver::rule(const RuleAst &ast) const
{
    Rule r;
    r.name = ast.name.text;
    r.typeId = ast.type;
    r.threshold = ast.threshold;
    r.probability = ast.probability;
    r.desc = ast.desc.value_or(QString());
    QHash<QString, Id> varTypes;
    for (const ParamAst &p : ast.params) {
        r.params << RuleParam{termId(p.type), p.var};
        if (!p.var.isEmpty()) {
            if (varTypes.contains(p.var))
                fail(p.type.pos,
                     tr("parameter %1 is declared twice in rule '%2'").arg(p.var, r.name));
            varTypes.insert(p.var, r.params.last().typeTermId);
        }
    }
    for (int s = 0; s < SectionCount; ++s)
        for (const StatementAst &st : ast.sections[s]) {
            Statement out;
            out.predicateId = predicateId(st.predicate);
            const Predicate &def = m_predicateDefs[out.predicateId];
            if (st.args.size() != def.slots.size())
                fail(st.predicate.pos, tr("%1 takes %2 terms, found %3")
                                           .arg(def.name)
                                           .arg(def.slots.size())
                                           .arg(st.args.size()));
            for (const ArgAst &a : st.args) {
                Arg arg;
                if (!a.var.isEmpty()) {
                    arg.isVar = true;
                    arg.varName = a.var;
                    if (a.term)
                        arg.termId = termId(*a.term);
                    else if (varTypes.contains(a.var))
                        arg.termId = varTypes.value(a.var);
                    else
                        fail(a.pos, tr("variable %1 is not a parameter of rule '%2' and has no "
                                       "type here (expected Type %1)")
                                        .arg(a.var, r.name));
                } else {
                    arg.termId = termId(*a.term);
                }
                out.args << arg;
            }
            r.sections[s] << out;
        }
    return r;
}

Script Resolver::script(const ScriptAst &ast, const PropOf &prop) const
{
    Script sc;
    sc.name = ast.name.text;
    sc.desc = ast.desc.value_or(QString());
    sc.id = find(m_scripts, sc.name, [&](const QString &n) { return m_model.scriptId(n); });
    for (const FactAst &f : ast.precondition)
        sc.precondition << ScriptFact{prop(f), f.control};
    for (qsizetype i = 0; i < ast.steps.size(); ++i) {
        const StepAst &st = ast.steps[i];
        if (st.no != i + 1)
            fail(st.pos, tr("step %1 found where step %2 was expected (steps are numbered 1, 2, …)")
                             .arg(st.no)
                             .arg(i + 1));
        ScriptStep out;
        out.isScript = st.isScript;
        if (st.isScript) {
            out.ruleOrScriptId = find(m_scripts, st.action.text,
                                      [&](const QString &s) { return m_model.scriptId(s); });
            if (!out.ruleOrScriptId)
                fail(st.action.pos, tr("unknown plan '%1' (expected a plan defined %2)")
                                        .arg(st.action.text, definedWhere()));
        } else {
            out.ruleOrScriptId =
                find(m_rules, st.action.text, [&](const QString &r) { return m_model.ruleId(r); });
            if (!out.ruleOrScriptId)
                fail(st.action.pos, tr("unknown action '%1' (expected an Action rule defined %2)")
                                        .arg(st.action.text, definedWhere()));
            for (const Name &n : st.terms)
                out.terms << termId(n);
            const std::optional<Rule> rule = m_model.rule(out.ruleOrScriptId);
            if (rule->typeId != int(RuleType::Action))
                fail(st.action.pos, tr("'%1' is not an Action rule (a plan step is an action or "
                                       "a sub-plan)")
                                        .arg(st.action.text));
            if (out.terms.size() != rule->params.size())
                fail(st.action.pos, tr("%1 takes %n term(s) (its parameters), found %2", nullptr,
                                       int(rule->params.size()))
                                        .arg(st.action.text)
                                        .arg(out.terms.size()));
        }
        for (const FactAst &f : st.facts)
            out.facts << ScriptFact{prop(f), f.control};
        sc.steps << out;
    }
    return sc;
}

Task Resolver::task(const TaskAst &ast, const PropOf &prop) const
{
    Task t;
    t.name = ast.name.text;
    t.desc = ast.desc.value_or(QString());
    for (const Name &g : ast.context)
        t.context << groupId(g);
    for (const FactAst &f : ast.goal)
        t.goal << prop(f);
    t.expect = ast.expectPlan ? ExpectedOutcome::Plan : ExpectedOutcome::NoPlan;
    t.maxSteps = ast.maxSteps;
    t.minValidity = ast.minValidity;
    t.minSuccess = ast.minSuccess;
    t.runs = ast.runs;
    return t;
}

} // namespace sema::notation::detail
