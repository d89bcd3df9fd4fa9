#pragma once

// Turning parsed elements into model values, shared by the loader (a whole
// file, loaderimpl.h) and applyDefinition (one element, apply.cpp), so both
// read a definition the same way and say the same things about it. Internal
// to core/notation.

#include "model/model.h"
#include "notation/ast.h"

#include <QCoreApplication>
#include <QHash>

#include <functional>

namespace sema::notation::detail {

// Thrown on the first error, caught where the work started.
struct Failure
{
    QString message;
};

class Resolver
{
    // The loader's context: these are its messages, and their translations.
    Q_DECLARE_TR_FUNCTIONS(Loader)

public:
    // file labels the messages: "file:line:column: …", or "line:column: …" when empty.
    Resolver(const Model &m, QString file)
        : m_model(m)
        , m_file(std::move(file))
    {}

    [[noreturn]] void fail(const Pos &p, const QString &message) const;
    void check(const Pos &p, const Status &s) const
    {
        if (!s)
            fail(p, s.error());
    }
    static QString here(const Pos &p) { return tr("line %1").arg(p.line); }
    // "in the model or in this file", or "in the model" for one element's text.
    QString definedWhere() const;

    // The names of the model's live rules and scripts into the tables below.
    void readRules();
    void readScripts();
    // The predicate 'это' stands for, as Model::addSuperclass chooses it.
    void readClassification();
    // Instead of reading the tables up front: a name not in them is looked up in
    // the model when first used (one element's text names few of its elements).
    void lookUpModel() { m_lookUp = true; }
    // With lookUpModel: a name that must not resolve, though the model has it
    // (the old name of an element the text renames).
    static void hide(QHash<QString, Id> &table, const QString &name) { table.insert(name, 0); }

    // The predicate 'это' stands for; an error at p when the model has none.
    Id classification(const Pos &p) const;
    Id termId(const Name &n) const;
    Id predicateId(const Name &n) const;
    // A group of the tables below, else of the model by name or numeric ID.
    Id groupId(const Name &n) const;
    // Name, description, type and slots; not checked.
    Predicate predicate(const PredicateAst &p) const;
    // What a new predicate must satisfy beyond its names resolving.
    void checkNewPredicate(const PredicateAst &p, const Predicate &def) const;
    // The predicate and terms a fact names, with its arity checked.
    std::pair<Id, QList<Id>> fact(const FactAst &f) const;
    // The rule, its ID 0; not checked by the model.
    Rule rule(const RuleAst &ast) const;
    // The prop a fact names (found, or made, by the caller), for scripts and tasks.
    using PropOf = std::function<Id(const FactAst &)>;
    // The script, its ID the one its name has in the tables; actions must be Action rules.
    Script script(const ScriptAst &ast, const PropOf &prop) const;
    // The task, its ID 0.
    Task task(const TaskAst &ast, const PropOf &prop) const;

protected:
    const Model &m_model;
    QString m_file;
    // Mutable: with lookUpModel they cache what the reads look up.
    mutable QHash<QString, Id> m_terms, m_predicates, m_rules, m_scripts;
    QHash<QString, Id> m_groups;
    mutable QHash<Id, Predicate> m_predicateDefs;
    Id m_classification = 0;

private:
    // name → ID from the table, else (lookUpModel) from the model; 0 when unknown.
    Id find(QHash<QString, Id> &table,
            const QString &name,
            const std::function<std::optional<Id>(const QString &)> &inModel) const;
    Id predicateNamed(const QString &name) const;

    bool m_lookUp = false;
    // PredicateTypes by ID, and the names (the database's, the English ones) to IDs; read once.
    mutable std::optional<std::pair<QHash<int, QString>, QHash<QString, int>>> m_types;
};

} // namespace sema::notation::detail
