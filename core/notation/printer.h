#pragma once

#include "model/types.h"
#include "notation/keywords.h"

#include <QHash>
#include <QString>

#include <optional>

namespace sema {
class Model;
}

namespace sema::notation {

// Names of everything a printed element refers to, read once per print.
class NameTable final
{
public:
    explicit NameTable(const Model &model);

    QString term(Id id) const;
    QString predicate(Id id) const;
    QString rule(Id id) const;
    QString script(Id id) const;
    QString group(Id id) const;
    QString predicateType(int typeId) const;
    QString fact(Id propId) const;
    QString fact(Id predicateId, const QList<Id> &terms) const;
    const Prop *prop(Id id) const;
    const QHash<Id, Prop> &props() const { return m_props; }
    Id defaultClassification() const { return m_classification; }

private:
    QHash<Id, QString> m_terms, m_predicates, m_rules, m_scripts, m_groups;
    QHash<int, QString> m_types;
    QHash<Id, Prop> m_props;
    Id m_classification = 0;
};

class Printer final
{
public:
    Printer(const Model &model, Language lang = Language::Russian);

    // The whole model, in the order of docs/notation.md; dump → load → dump is identical.
    QString model() const;
    // One element's definition as model() prints it, with its section heading
    // ("Термы:\n  Шкаф это Мебель\n"; a group with all its facts). A term lists
    // only the superclasses no group holds: the others are printed by their
    // groups. Empty for an ID that names no live element.
    QString term(Id id) const;
    QString predicate(Id id) const;
    QString group(Id id) const;
    QString rule(const Rule &r) const;
    QString script(const Script &s) const;
    QString task(const Task &t) const;

private:
    // Where model() puts each prop: built once, on first use, from the model
    // as it was then (like the names).
    struct Layout
    {
        QHash<Id, QList<Membership>> byGroup; // live groups and props, in print order
        QHash<Id, QList<Id>> parents;         // classification edges in no group, per child
        QList<Id> ungrouped;                  // props in no group, edges excepted
    };
    const Layout &layout() const;
    bool isEdge(const Prop &p) const;
    QString factText(Id propId) const; // an edge is written "A это B"
    QString termEntry(const Term &t) const;
    QString predicateEntry(const Predicate &p) const;
    QString groupText(const Group &g) const;
    QString kw(Keyword k) const { return spelling(k, m_lang); }
    QString name(const QString &n) const;
    QString statement(const Statement &st) const;
    QString section(Keyword k, const QStringList &items) const;
    QString facts(const QList<ScriptFact> &facts) const;

    const Model &m_model;
    Language m_lang;
    NameTable m_names;
    mutable std::optional<Layout> m_layout;
};

} // namespace sema::notation
