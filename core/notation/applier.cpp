#include "notation/applier.h"

#include "model/validation.h"

namespace sema::notation::detail {

namespace {

// A term named name would be new or renamed: what Model::insertTerm and renameTerm check.
Status checkTermName(const Model &m, const QString &name, Id self)
{
    if (Status s = m.checkName(modelTr("Term"), name); !s)
        return s;
    if (std::optional<Id> other = m.termId(name); other && *other != self)
        return Error{modelTr("a term named '%1' already exists (ID %2)").arg(name).arg(*other)};
    return {};
}

// The edge child → parent would close a cycle: Model::closureAddEdge's refusal, its path
// found the same way (breadth first down the subclasses).
Status checkEdge(const Model &m, Id child, const QString &childName, Id parent)
{
    if (child != parent && !m.fits(parent, child))
        return {};
    QHash<Id, Id> cameFrom{{child, child}};
    QList<Id> queue{child}, path;
    for (qsizetype i = 0; i < queue.size() && path.isEmpty(); ++i) {
        if (queue[i] == parent) {
            for (Id c = parent; c != child; c = cameFrom.value(c))
                path.prepend(c);
            path.prepend(child);
        }
        for (Id s : m.subclasses(queue[i]))
            if (!cameFrom.contains(s)) {
                cameFrom.insert(s, queue[i]);
                queue << s;
            }
    }
    QStringList names;
    for (Id t : std::as_const(path))
        names << (t == child ? childName : m.termName(t));
    names << childName;
    return Error{modelTr("'%1' это '%2' would make a classification cycle: %3")
                     .arg(childName, m.termName(parent), names.join(QStringLiteral(" → ")))};
}

} // namespace

Result<Id> Applier::run()
{
    try {
        lookUpModel();
        readClassification();
        switch (m_type) {
        case ElementType::Term:
            return applyTerm();
        case ElementType::Predicate:
            return applyPredicate();
        case ElementType::Group:
            return applyGroup();
        case ElementType::Rule:
            return applyRule();
        case ElementType::Script:
            return applyScript();
        case ElementType::Task:
            return applyTask();
        }
    } catch (const Failure &f) {
        return Error{f.message};
    }
    return Id(0);
}

// The prop a fact names; made when it does not exist yet (in a check: checked).
Id Applier::prop(Id predicate, const QList<Id> &terms, const Pos &p)
{
    if (std::optional<Id> id = m_model.findProp(predicate, terms))
        return *id;
    QList<Id> key{predicate};
    key << terms;
    if (const Id placeholder = m_placeholders.value(key))
        return placeholder;
    const bool edge = m_predicateDefs.value(predicate).typeId == int(PredicateType::Classification);
    const Id id = step(
        p, [&] { return m_write->createProp(predicate, terms); },
        [&]() -> Status {
            if (Status s = m_model.checkPropTerms(predicate, terms); !s)
                return s;
            return edge ? checkEdge(m_model, terms[0], m_model.termName(terms[0]), terms[1])
                        : Status();
        });
    if (m_write)
        return id;
    m_placeholders.insert(key, -1 - m_placeholders.size());
    return m_placeholders.value(key);
}

Id Applier::applyTerm()
{
    const TermAst &t = m_doc.terms.first();
    const QString name = t.name.text;
    const QString desc = t.desc.value_or(QString());
    std::optional<Term> old;
    if (m_id)
        old = live(m_model.term(m_id), "no term with ID %1");
    describe(QCoreApplication::translate("Model", "Change term %1"), modelTr("Create term %1"),
             old ? old->name : name);
    const Id self = m_id ? m_id : nextId("Terms");
    if (old)
        hide(m_terms, old->name);
    m_terms.insert(name, self);
    QList<Id> parents;
    QHash<Id, Pos> at;
    for (const Name &n : t.parents) {
        const Id p = termId(n);
        if (!at.contains(p)) {
            parents << p;
            at.insert(p, n.pos);
        }
    }
    const Id cls = parents.isEmpty() ? m_classification : classification(t.parents.first().pos);

    auto checkDesc = [&] {
        return validation::checkDesc(modelTr("term"), name, desc);
    };
    if (!old) {
        const Id id = step(
            t.name.pos, [&] { return m_write->createTerm(name, desc); },
            [&]() -> Status {
                if (Status s = checkTermName(m_model, name, 0); !s)
                    return s;
                return checkDesc();
            });
        expectId(id, self);
    } else {
        if (name != old->name)
            step(
                t.name.pos, [&] { return m_write->renameTerm(self, name); },
                [&] { return checkTermName(m_model, name, self); });
        if (desc != old->desc)
            step(
                t.name.pos, [&] { return m_write->describeTerm(self, desc); }, checkDesc);
    }

    // The edges the entry lists are those in no group; edges a group holds stay.
    QList<Id> listed;
    QSet<Id> all;
    if (old && cls) {
        const QList<Group> groups = m_model.groups();
        for (Id p : m_model.superclasses(self)) {
            const std::optional<Id> edge = m_model.findProp(cls, {self, p});
            if (!edge)
                continue;
            all.insert(p);
            if (std::none_of(groups.cbegin(), groups.cend(),
                             [&](const Group &g) { return m_model.validity(g.id, *edge); }))
                listed << p;
        }
    }
    for (Id p : std::as_const(listed))
        if (!at.contains(p))
            step(t.name.pos, [&] { return m_write->removeSuperclass(self, p); });
    for (Id p : std::as_const(parents))
        if (!all.contains(p))
            step(
                at.value(p), [&] { return m_write->addSuperclass(self, p); },
                [&] { return checkEdge(m_model, self, name, p); });
    return self;
}

Id Applier::applyPredicate()
{
    const PredicateAst &ast = m_doc.predicates.first();
    std::optional<Predicate> old;
    if (m_id)
        old = live(m_model.predicate(m_id), "no predicate with ID %1");
    describe(modelTr("Change predicate %1"), modelTr("Create predicate %1"),
             old ? old->name : ast.name.text);
    Predicate def = predicate(ast);
    def.id = m_id;
    if (old && *old == def)
        return m_id;
    checkNewPredicate(ast, def);
    if (std::optional<Id> other = m_model.predicateId(def.name); other && *other != m_id)
        fail(ast.name.pos,
             modelTr("a predicate named '%1' already exists (ID %2)").arg(def.name).arg(*other));
    if (old) {
        step(ast.name.pos, [&] { return m_write->updatePredicate(def); });
        return m_id;
    }
    return step(ast.name.pos, [&] { return m_write->createPredicate(def); });
}

Id Applier::applyGroup()
{
    const GroupAst &g = m_doc.groups.first();
    std::optional<Group> old;
    if (m_id)
        old = live(m_model.group(m_id), "no group with ID %1");
    QString name = g.name.text;
    // A group of a paper-schema file has no name and prints under its ID.
    if (old && old->name.isEmpty() && name == QString::number(m_id))
        name.clear();
    const QString desc = g.desc.value_or(QString());
    describe(modelTr("Change group %1"), modelTr("Create group %1"),
             old ? m_model.groupLabel(m_id) : name);
    auto checkHead = [&]() -> Status {
        if (Status s = m_model.checkName(modelTr("Group"), name); !s)
            return s;
        if (Status s = validation::checkDesc(modelTr("group"), name, desc); !s)
            return s;
        for (const Group &other : m_model.groups())
            if (other.id != m_id && other.name == name)
                return Error{
                    modelTr("a group named '%1' already exists (ID %2)").arg(name).arg(other.id)};
        return {};
    };
    Id id = m_id;
    if (!old)
        id = step(
            g.name.pos, [&] { return m_write->createGroup(name, desc); }, checkHead);
    else if (name != old->name || desc != old->desc)
        step(
            g.name.pos, [&] { return m_write->updateGroup(id, name, desc); }, checkHead);

    // Its members now (of live props: the others print nowhere), and what the text lists.
    QList<Membership> members;
    QHash<QList<Id>, Id> memberProps;
    if (old)
        for (const Membership &mb : m_model.memberships(id))
            if (std::optional<Prop> p = m_model.prop(mb.propId); p && !p->deleted) {
                members << mb;
                QList<Id> key{p->predicateId};
                key << p->terms;
                memberProps.insert(key, p->id);
            }
    QHash<Id, std::pair<int, Pos>> listed;
    QList<Id> order;
    for (const FactAst &f : g.facts) {
        const auto [predicate, terms] = fact(f);
        QList<Id> key{predicate};
        key << terms;
        const Id p =
            memberProps.contains(key) ? memberProps.value(key) : prop(predicate, terms, f.pos);
        const int v = f.validity.value_or(100);
        if (auto it = listed.find(p); it != listed.end()) {
            if (it->first != v)
                fail(f.pos,
                     Resolver::tr("this prop is already in group '%1' at %2 with validity %3")
                         .arg(g.name.text, here(it->second))
                         .arg(it->first));
            continue;
        }
        listed.insert(p, {v, f.pos});
        order << p;
    }
    QHash<Id, int> current;
    for (const Membership &mb : std::as_const(members)) {
        current.insert(mb.propId, mb.validity);
        if (!listed.contains(mb.propId))
            step(g.name.pos, [&] { return m_write->removeFromGroup(id, mb.propId); });
    }
    for (Id p : std::as_const(order)) {
        const auto listedAt = listed.value(p);
        const int v = listedAt.first; // a name, not a binding: clang 14 captures no bindings
        if (current.value(p, -1) != v)
            step(listedAt.second, [&] { return m_write->setValidity(id, p, v); });
    }
    return id;
}

Id Applier::applyRule()
{
    const RuleAst &ast = m_doc.rules.first();
    std::optional<Rule> old;
    if (m_id)
        old = live(m_model.rule(m_id), "no rule with ID %1");
    describe(modelTr("Change rule %1"), modelTr("Create rule %1"), old ? old->name : ast.name.text);
    Rule r = rule(ast);
    r.id = m_id;
    if (old && *old == r)
        return m_id;
    auto checkRule = [&] {
        return m_model.checkRule(r);
    };
    if (old) {
        step(
            ast.name.pos, [&] { return m_write->updateRule(r); }, checkRule);
        return m_id;
    }
    return step(
        ast.name.pos, [&] { return m_write->createRule(r); }, checkRule);
}

// A fact listed twice in one step: what checkScript refuses, placed at the second.
void Applier::noDuplicates(const QString &script, int step, const QList<FactAst> &facts) const
{
    QSet<QList<Id>> seen;
    for (const FactAst &f : facts) {
        const auto [predicate, terms] = fact(f);
        QList<Id> key{predicate};
        key << terms;
        if (seen.contains(key))
            fail(f.pos, modelTr("script '%1', step %2: %3 is listed twice")
                            .arg(script)
                            .arg(step)
                            .arg(m_model.propText(predicate, terms)));
        seen.insert(key);
    }
}

Id Applier::applyScript()
{
    const ScriptAst &ast = m_doc.scripts.first();
    std::optional<Script> old;
    if (m_id)
        old = live(m_model.script(m_id), "no script with ID %1");
    describe(modelTr("Change script %1"), modelTr("Create script %1"),
             old ? old->name : ast.name.text);
    const Id self = m_id ? m_id : nextId("Scripts");
    if (old)
        hide(m_scripts, old->name);
    m_scripts.insert(ast.name.text, self);
    Script sc = script(ast, [&](const FactAst &f) { return prop(f); });
    noDuplicates(sc.name, 0, ast.precondition);
    for (qsizetype i = 0; i < ast.steps.size(); ++i)
        noDuplicates(sc.name, int(i + 1), ast.steps[i].facts);
    if (old && *old == sc)
        return m_id;
    auto checkScript = [&] {
        Script known = sc;
        known.precondition = existing(known.precondition);
        for (ScriptStep &st : known.steps)
            st.facts = existing(st.facts);
        return m_model.checkScript(known);
    };
    if (old) {
        step(
            ast.name.pos, [&] { return m_write->updateScript(sc); }, checkScript);
        return m_id;
    }
    const Id id = step(
        ast.name.pos, [&] { return m_write->createScript(sc); }, checkScript);
    expectId(id, self);
    return id;
}

Id Applier::applyTask()
{
    const TaskAst &ast = m_doc.tasks.first();
    std::optional<Task> old;
    if (m_id)
        old = live(m_model.task(m_id), "no task with ID %1");
    describe(modelTr("Change task %1"), modelTr("Create task %1"), old ? old->name : ast.name.text);
    Task t = task(ast, [&](const FactAst &f) { return prop(f); });
    t.id = m_id;
    if (old && *old == t)
        return m_id;
    auto checkTask = [&] {
        Task known = t;
        known.goal.removeIf([](Id p) { return p < 0; });
        return m_model.checkTask(known);
    };
    if (old) {
        step(
            ast.name.pos, [&] { return m_write->updateTask(t); }, checkTask);
        return m_id;
    }
    return step(
        ast.name.pos, [&] { return m_write->createTask(t); }, checkTask);
}

} // namespace sema::notation::detail
