// Loading rules, scripts and tasks (the element families that refer to all the others).
#include "notation/loaderimpl.h"

namespace sema::notation::detail {

void Loader::loadRules(Writer &w)
{
    readRules();
    QHash<QString, Rule> defined; // this file's definitions
    for (const RuleAst &ast : m_doc.rules) {
        Rule r = rule(ast);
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
    readScripts();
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
        Script sc = script(ast, [&](const FactAst &f) { return prop(w, f); });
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
        Task t = task(ast, [&](const FactAst &f) { return prop(w, f); });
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
