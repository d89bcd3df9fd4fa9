// Loading rules, scripts and tasks (the element families that refer to all the others).
#include "notation/loaderimpl.h"

namespace sema::notation::detail {

void Loader::loadRules(Writer &w)
{
    for (const Rule &r : m_model.rules())
        m_rules.insert(r.name, r.id);
    QHash<QString, Rule> defined; // this file's definitions
    for (const RuleAst &ast : m_doc.rules) {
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
        const QString key = L("rule:") + r.name;
        if (auto s = m_seen.find(key); s != m_seen.end()) {
            Rule first = defined.value(r.name);
            r.id = first.id;
            if (!ast.desc)
                r.desc = first.desc;
            if (!(first == r))
                fail(ast.name.pos,
                     tr("rule '%1' is defined differently at %2").arg(r.name, here(s->pos)));
            continue;
        }
        m_seen.insert(key, {ast.name.pos});
        if (auto e = m_rules.find(r.name); e != m_rules.end()) {
            std::optional<Rule> old = m_model.rule(*e);
            r.id = *e;
            if (!ast.desc)
                r.desc = old->desc;
            if (!(*old == r))
                fail(ast.name.pos, tr("rule '%1' is already defined differently (%2)")
                                       .arg(r.name, inModel(tr("rule"), *e)));
            defined.insert(r.name, r);
            continue;
        }
        r.id = nextId(L("Rules"));
        check(ast.name.pos, m_model.checkRule(r));
        check(ast.name.pos, rows::insertRule(w, r));
        m_rules.insert(r.name, r.id);
        defined.insert(r.name, r);
        ++report.rules;
    }
}

void Loader::loadScripts(Writer &w)
{
    for (const Script &s : m_model.scripts())
        m_scripts.insert(s.name, s.id);
    // Names first, so steps may name plans defined later in the file.
    QHash<QString, Id> fresh;
    for (const ScriptAst &ast : m_doc.scripts) {
        if (m_scripts.contains(ast.name.text))
            continue;
        check(ast.name.pos, m_model.checkName(tr("Script"), ast.name.text));
        const Id id = nextId(L("Scripts"));
        Script row;
        row.id = id;
        row.name = ast.name.text;
        row.desc = ast.desc.value_or(QString());
        row.steps.resize(ast.steps.size());
        check(ast.name.pos, rows::insertScriptRow(w, row));
        m_scripts.insert(ast.name.text, id);
        fresh.insert(ast.name.text, id);
    }
    QHash<QString, Script> defined;
    for (const ScriptAst &ast : m_doc.scripts) {
        Script sc;
        sc.name = ast.name.text;
        sc.desc = ast.desc.value_or(QString());
        sc.id = m_scripts.value(sc.name);
        for (const FactAst &f : ast.precondition)
            sc.precondition << ScriptFact{prop(w, f), f.control};
        for (qsizetype i = 0; i < ast.steps.size(); ++i) {
            const StepAst &st = ast.steps[i];
            if (st.no != i + 1)
                fail(st.pos,
                     tr("step %1 found where step %2 was expected (steps are numbered 1, 2, …)")
                         .arg(st.no)
                         .arg(i + 1));
            ScriptStep out;
            out.isScript = st.isScript;
            if (st.isScript) {
                auto it = m_scripts.find(st.action.text);
                if (it == m_scripts.end())
                    fail(st.action.pos, tr("unknown plan '%1' (expected a plan defined in the "
                                           "model or in this file)")
                                            .arg(st.action.text));
                out.ruleOrScriptId = *it;
            } else {
                auto it = m_rules.find(st.action.text);
                if (it == m_rules.end())
                    fail(st.action.pos, tr("unknown action '%1' (expected an Action rule defined "
                                           "in the model or in this file)")
                                            .arg(st.action.text));
                out.ruleOrScriptId = *it;
                for (const Name &n : st.terms)
                    out.terms << termId(n);
                const std::optional<Rule> rule = m_model.rule(*it);
                if (rule->typeId != int(RuleType::Action))
                    fail(st.action.pos,
                         tr("'%1' is not an Action rule (a plan step is an action or "
                            "a sub-plan)")
                             .arg(st.action.text));
                if (out.terms.size() != rule->params.size())
                    fail(st.action.pos, tr("%1 takes %n term(s) (its parameters), found %2",
                                           nullptr, int(rule->params.size()))
                                            .arg(st.action.text)
                                            .arg(out.terms.size()));
            }
            for (const FactAst &f : st.facts)
                out.facts << ScriptFact{prop(w, f), f.control};
            sc.steps << out;
        }
        const QString key = L("script:") + sc.name;
        if (auto s = m_seen.find(key); s != m_seen.end()) {
            Script first = defined.value(sc.name);
            if (!ast.desc)
                sc.desc = first.desc;
            if (!(first == sc))
                fail(ast.name.pos,
                     tr("plan '%1' is defined differently at %2").arg(sc.name, here(s->pos)));
            continue;
        }
        m_seen.insert(key, {ast.name.pos});
        defined.insert(sc.name, sc);
        if (!fresh.contains(sc.name)) {
            std::optional<Script> old = m_model.script(sc.id);
            if (!ast.desc)
                sc.desc = old->desc;
            if (!(*old == sc))
                fail(ast.name.pos, tr("plan '%1' is already defined differently (%2)")
                                       .arg(sc.name, inModel(tr("script"), sc.id)));
            continue;
        }
        check(ast.name.pos, m_model.checkScript(sc));
        check(ast.name.pos, rows::writeScriptBody(w, sc));
        ++report.scripts;
    }
}

void Loader::loadTasks(Writer &w)
{
    QHash<QString, Task> defined;
    for (const TaskAst &ast : m_doc.tasks) {
        Task t;
        t.name = ast.name.text;
        t.desc = ast.desc.value_or(QString());
        for (const Name &g : ast.context) {
            Id id = m_groups.value(g.text);
            if (!id) {
                std::optional<Id> existing = m_model.groupId(g.text);
                if (!existing)
                    fail(g.pos, tr("unknown group '%1' (expected a group defined in the model or "
                                   "in this file)")
                                    .arg(g.text));
                id = *existing;
            }
            t.context << id;
        }
        for (const FactAst &f : ast.goal)
            t.goal << prop(w, f);
        t.expect = ast.expectPlan ? ExpectedOutcome::Plan : ExpectedOutcome::NoPlan;
        t.maxSteps = ast.maxSteps;
        t.minValidity = ast.minValidity;
        t.minSuccess = ast.minSuccess;
        t.runs = ast.runs;
        const QString key = L("task:") + t.name;
        if (auto s = m_seen.find(key); s != m_seen.end()) {
            Task first = defined.value(t.name);
            t.id = first.id;
            if (!ast.desc)
                t.desc = first.desc;
            if (!(first == t))
                fail(ast.name.pos,
                     tr("task '%1' is defined differently at %2").arg(t.name, here(s->pos)));
            continue;
        }
        m_seen.insert(key, {ast.name.pos});
        if (std::optional<Id> e = m_model.taskId(t.name)) {
            std::optional<Task> old = m_model.task(*e);
            t.id = *e;
            if (!ast.desc)
                t.desc = old->desc;
            if (!(*old == t))
                fail(ast.name.pos, tr("task '%1' is already defined differently (%2)")
                                       .arg(t.name, inModel(tr("task"), *e)));
            defined.insert(t.name, t);
            continue;
        }
        t.id = nextId(L("Tasks"));
        check(ast.name.pos, m_model.checkTask(t));
        check(ast.name.pos, rows::insertTask(w, t));
        defined.insert(t.name, t);
        ++report.tasks;
    }
}

} // namespace sema::notation::detail
