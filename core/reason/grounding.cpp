#include "reason/grounding.h"

#include "reason/world.h"

#include <QByteArray>
#include <QCoreApplication>
#include <QHash>

#include <algorithm>
#include <deque>
#include <unordered_map>

namespace sema::reason {

namespace {

// A statement with its slots as variables (index >= 0) or constants.
struct Atom
{
    Id predicate = 0;
    std::vector<int> var;     // per slot: the variable, or -1
    std::vector<Id> constant; // per slot: the constant where var is -1
};

struct Schema
{
    const Rule *rule = nullptr;
    RuleType type = RuleType::Action;
    std::vector<Id> varType;   // per variable: its type-term
    std::vector<int> paramVar; // per parameter: its variable, or -1 for a fixed constant
    std::vector<Atom> pre, add, del;
    int threshold = DefaultThreshold;
};

class Tr
{
    Q_DECLARE_TR_FUNCTIONS(Planner)
};

std::optional<Schema> schemaOf(const Rule &r, QStringList &warnings)
{
    Schema s;
    s.rule = &r;
    s.type = static_cast<RuleType>(r.typeId);
    s.threshold = r.effectiveThreshold();
    QHash<QString, int> vars;
    for (const RuleParam &p : r.params) {
        if (p.isConstant()) {
            s.paramVar.push_back(-1);
            continue;
        }
        const int v = static_cast<int>(s.varType.size());
        vars.insert(p.varName, v);
        s.varType.push_back(p.typeTermId);
        s.paramVar.push_back(v);
    }
    for (Section sec : {Section::Precondition, Section::EffectAdd, Section::EffectDel}) {
        std::vector<Atom> &atoms = sec == Section::Precondition ? s.pre
                                   : sec == Section::EffectAdd  ? s.add
                                                                : s.del;
        for (const Statement &st : r.section(sec)) {
            Atom a;
            a.predicate = st.predicateId;
            for (const Arg &arg : st.args) {
                if (arg.isVar && !vars.contains(arg.varName)) {
                    warnings << Tr::tr("Rule «%1»: %2 is not one of its parameters; the planner "
                                       "leaves the rule out (see sema-cli check)")
                                    .arg(r.name, arg.varName);
                    return std::nullopt;
                }
                a.var.push_back(arg.isVar ? vars.value(arg.varName) : -1);
                a.constant.push_back(arg.isVar ? 0 : arg.termId);
            }
            atoms.push_back(std::move(a));
        }
    }
    return s;
}

struct SlotKey
{
    Id predicate;
    int slot;
    Id term;
    friend bool operator==(const SlotKey &, const SlotKey &) = default;
};

struct SlotKeyHash
{
    std::size_t operator()(const SlotKey &k) const
    {
        return std::hash<Id>()(k.predicate * 1000003 + k.term * 31 + k.slot);
    }
};

// The facts that can hold, by predicate and by (predicate, slot, term): what
// a join looks its candidates up in.
class FactIndex
{
public:
    explicit FactIndex(const FactTable &facts)
        : m_facts(facts)
    {}
    void add(FactId f)
    {
        const Id p = m_facts.predicate(f);
        m_byPredicate[p].push_back(f);
        const std::span<const Id> terms = m_facts.terms(f);
        for (int i = 0; i < static_cast<int>(terms.size()); ++i)
            m_bySlot[SlotKey{p, i, terms[i]}].push_back(f);
    }
    const std::vector<FactId> &ofPredicate(Id p) const
    {
        const auto it = m_byPredicate.find(p);
        return it == m_byPredicate.end() ? m_none : it->second;
    }
    const std::vector<FactId> &withTerm(Id p, int slot, Id term) const
    {
        const auto it = m_bySlot.find(SlotKey{p, slot, term});
        return it == m_bySlot.end() ? m_none : it->second;
    }

private:
    const FactTable &m_facts;
    std::unordered_map<Id, std::vector<FactId>> m_byPredicate;
    std::unordered_map<SlotKey, std::vector<FactId>, SlotKeyHash> m_bySlot;
    const std::vector<FactId> m_none;
};

// Enumerates the bindings of a schema's preconditions against a FactIndex.
class Joiner
{
public:
    using Accept = std::function<bool(const Schema &, FactId)>;
    using Emit = std::function<void(const Schema &, const std::vector<Id> &)>;

    // Ends every join under way and any later one: the grounding gave up.
    void stop() const { m_stopped = true; }
    bool stopped() const { return m_stopped; }

    Joiner(const World &world, const FactIndex &index, Accept accept)
        : m_world(world)
        , m_index(index)
        , m_accept(std::move(accept))
    {}

    // Binds atom `a` to fact f; the variables it bound are appended to bound.
    bool bind(const Schema &s,
              const Atom &a,
              FactId f,
              std::vector<Id> &binding,
              std::vector<int> &bound) const
    {
        const std::span<const Id> terms = m_world.facts().terms(f);
        if (terms.size() != a.var.size() || !m_accept(s, f))
            return false;
        const std::size_t mark = bound.size();
        for (std::size_t i = 0; i < terms.size(); ++i) {
            const int v = a.var[i];
            bool ok;
            if (v < 0)
                ok = terms[i] == a.constant[i];
            else if (binding[v] != 0)
                ok = binding[v] == terms[i];
            else if ((ok = m_world.isBelow(terms[i], s.varType[v]))) {
                binding[v] = terms[i];
                bound.push_back(v);
            }
            if (!ok) {
                unbind(binding, bound, mark);
                return false;
            }
        }
        return true;
    }

    static void unbind(std::vector<Id> &binding, std::vector<int> &bound, std::size_t mark)
    {
        while (bound.size() > mark) {
            binding[bound.back()] = 0;
            bound.pop_back();
        }
    }

    // Every completion of binding over the unmatched preconditions; variables
    // no precondition binds range over their type.
    void join(const Schema &s,
              std::vector<Id> &binding,
              std::vector<char> &matched,
              const Emit &emit) const
    {
        if (m_stopped)
            return;
        // The unmatched atom with the fewest candidates.
        int best = -1;
        const std::vector<FactId> *candidates = nullptr;
        for (int i = 0; i < static_cast<int>(s.pre.size()); ++i) {
            if (matched[i])
                continue;
            const Atom &a = s.pre[i];
            const std::vector<FactId> *list = &m_index.ofPredicate(a.predicate);
            for (std::size_t k = 0; k < a.var.size(); ++k) {
                const Id t = a.var[k] < 0 ? a.constant[k] : binding[a.var[k]];
                if (t == 0)
                    continue;
                const std::vector<FactId> &l =
                    m_index.withTerm(a.predicate, static_cast<int>(k), t);
                if (l.size() < list->size())
                    list = &l;
            }
            if (!candidates || list->size() < candidates->size()) {
                best = i;
                candidates = list;
            }
        }
        if (best < 0) {
            completeFree(s, binding, 0, emit);
            return;
        }
        matched[best] = 1;
        std::vector<int> bound;
        for (FactId f : *candidates) {
            if (!bind(s, s.pre[best], f, binding, bound))
                continue;
            join(s, binding, matched, emit);
            unbind(binding, bound, 0);
        }
        matched[best] = 0;
    }

private:
    void completeFree(const Schema &s,
                      std::vector<Id> &binding,
                      std::size_t from,
                      const Emit &emit) const
    {
        for (std::size_t v = from; v < binding.size(); ++v) {
            if (binding[v] != 0)
                continue;
            for (Id t : m_world.below(s.varType[v])) {
                if (m_stopped)
                    break;
                binding[v] = t;
                completeFree(s, binding, v + 1, emit);
            }
            binding[v] = 0;
            return;
        }
        emit(s, binding);
    }

    const World &m_world;
    const FactIndex &m_index;
    Accept m_accept;
    mutable bool m_stopped = false;
};

std::vector<FactId>
groundAtoms(FactTable &facts, const std::vector<Atom> &atoms, const std::vector<Id> &binding)
{
    std::vector<FactId> out;
    std::vector<Id> terms;
    for (const Atom &a : atoms) {
        terms.clear();
        for (std::size_t i = 0; i < a.var.size(); ++i)
            terms.push_back(a.var[i] < 0 ? a.constant[i] : binding[a.var[i]]);
        const FactId f = facts.intern(a.predicate, terms);
        if (std::find(out.begin(), out.end(), f) == out.end())
            out.push_back(f);
    }
    return out;
}

GroundRule groundRule(FactTable &facts, const Schema &s, const std::vector<Id> &binding)
{
    GroundRule g;
    g.rule = s.rule->id;
    g.type = s.type;
    g.threshold = s.threshold;
    g.probability = s.rule->probability.value_or(-1);
    for (std::size_t i = 0; i < s.paramVar.size(); ++i)
        g.binding << (s.paramVar[i] < 0 ? s.rule->params[static_cast<qsizetype>(i)].typeTermId
                                        : binding[s.paramVar[i]]);
    g.pre = groundAtoms(facts, s.pre, binding);
    g.add = groundAtoms(facts, s.add, binding);
    g.del = groundAtoms(facts, s.del, binding);
    return g;
}

QByteArray bindingKey(int schema, const std::vector<Id> &binding)
{
    QByteArray key(reinterpret_cast<const char *>(&schema), sizeof schema);
    key.append(reinterpret_cast<const char *>(binding.data()),
               static_cast<qsizetype>(binding.size() * sizeof(Id)));
    return key;
}

bool cancelled(const GroundingOptions &o)
{
    return o.cancel && o.cancel->load(std::memory_order_relaxed);
}

QSet<Id> fluentPredicates(const std::vector<Schema> &schemas)
{
    QSet<Id> fluent;
    for (const Schema &s : schemas)
        if (s.type == RuleType::Action)
            for (const auto *atoms : {&s.add, &s.del})
                for (const Atom &a : *atoms)
                    fluent.insert(a.predicate);
    // A Logic rule that reads a changing fact, or writes a predicate actions
    // change, is re-derived every step: its head changes too.
    for (bool grew = true; grew;) {
        grew = false;
        for (const Schema &s : schemas) {
            if (s.type != RuleType::Logic)
                continue;
            bool reads = false;
            for (const Atom &a : s.pre)
                reads = reads || fluent.contains(a.predicate);
            for (const Atom &a : s.add)
                reads = reads || fluent.contains(a.predicate);
            if (!reads)
                continue;
            for (const Atom &a : s.add)
                if (!fluent.contains(a.predicate)) {
                    fluent.insert(a.predicate);
                    grew = true;
                }
        }
    }
    return fluent;
}

bool isFluentLogic(const Schema &s, const QSet<Id> &fluent)
{
    for (const auto *atoms : {&s.pre, &s.add})
        for (const Atom &a : *atoms)
            if (fluent.contains(a.predicate))
                return true;
    return false;
}

// The bindings one grounding may examine in all, and its cancel flag, checked
// as each binding is made: a rule whose parameters its preconditions do not tie
// to facts ranges over every term of their types (twenty parameters over three
// terms each: 3^20 bindings), and one such join would fill the memory.
struct Budget
{
    explicit Budget(const GroundingOptions &o)
        : options(o)
    {}
    const GroundingOptions &options;
    qsizetype used = 0;
    QString exhaustedBy; // the rule being bound when the bindings ran out
    bool stopped = false;

    // False once the joins must stop.
    bool spend(const Schema &s)
    {
        if (++used % 4096 == 0 && cancelled(options))
            stopped = true;
        if (used > options.maxBindings && !stopped) {
            exhaustedBy = s.rule->name;
            stopped = true;
        }
        return !stopped;
    }
    void report(Grounding &out) const
    {
        if (exhaustedBy.isEmpty())
            return;
        out.overflowed = true;
        out.warnings << Tr::tr("grounding stopped: more than %1 bindings, the last from rule "
                               "%2 (a rule whose parameters its preconditions do not tie "
                               "to facts ranges over every term of their types)")
                            .arg(options.maxBindings)
                            .arg(exhaustedBy);
    }
};

// The static Logic rules to a fixpoint over the context's facts.
void closeStatic(World &world,
                 const std::vector<const Schema *> &rules,
                 Validities &state,
                 Budget &budget,
                 std::vector<GroundRule> *keep)
{
    QSet<QByteArray> kept;
    for (bool changed = !rules.empty(); changed && !budget.stopped && !cancelled(budget.options);) {
        changed = false;
        FactIndex index(world.facts());
        for (const auto &[f, v] : state)
            index.add(f);
        std::vector<std::pair<FactId, int>> derived;
        Joiner joiner(world, index, [&](const Schema &s, FactId f) {
            const auto it = state.find(f);
            return it != state.end() && it->second >= s.threshold;
        });
        for (int i = 0; i < static_cast<int>(rules.size()); ++i) {
            const Schema *s = rules[i];
            std::vector<Id> binding(s->varType.size(), 0);
            std::vector<char> matched(s->pre.size(), 0);
            joiner.join(*s, binding, matched, [&](const Schema &sc, const std::vector<Id> &b) {
                if (!budget.spend(sc)) {
                    joiner.stop();
                    return;
                }
                GroundRule g = groundRule(world.facts(), sc, b);
                int v = 100;
                for (FactId p : g.pre) {
                    // A rule the file states badly (a statement of the wrong arity)
                    // binds to a fact that was never matched: it does not apply.
                    const auto it = state.find(p);
                    if (it == state.end())
                        return;
                    v = std::min(v, it->second);
                }
                for (FactId h : g.add)
                    derived.emplace_back(h, v);
                if (keep) {
                    if (const QByteArray key = bindingKey(i, b); !kept.contains(key)) {
                        kept.insert(key);
                        keep->push_back(std::move(g));
                    }
                }
            });
        }
        for (const auto &[h, v] : derived) {
            int &cur = state[h];
            if (cur < v) {
                cur = v;
                changed = true;
            }
        }
    }
}

} // namespace

Grounding ground(World &world, const Validities &context, const GroundingOptions &options)
{
    Grounding out;
    std::vector<Schema> schemas;
    for (const Rule &r : world.rules())
        if (std::optional<Schema> s = schemaOf(r, out.warnings))
            schemas.push_back(std::move(*s));
    out.fluentPredicates = fluentPredicates(schemas);
    for (const Schema &s : schemas)
        if (s.type == RuleType::Event)
            for (const auto *atoms : {&s.add, &s.del})
                for (const Atom &a : *atoms)
                    out.eventPredicates.insert(a.predicate);

    std::vector<const Schema *> staticLogic;
    std::vector<int> operators; // Action rules with effects, and fluent Logic rules
    std::vector<int> events;
    for (int i = 0; i < static_cast<int>(schemas.size()); ++i) {
        const Schema &s = schemas[i];
        if (s.type == RuleType::Logic && !isFluentLogic(s, out.fluentPredicates))
            staticLogic.push_back(&s);
        else if (s.type == RuleType::Logic ||
                 (s.type == RuleType::Action && !(s.add.empty() && s.del.empty())))
            operators.push_back(i);
        else if (s.type == RuleType::Event)
            events.push_back(i);
    }

    out.initial = context;
    Budget budget(options);
    closeStatic(world, staticLogic, out.initial, budget,
                options.keepStatics ? &out.statics : nullptr);

    // Relaxed reachability, driven by each fact as it becomes reachable.
    FactTable &facts = world.facts();
    FactIndex index(facts);
    std::deque<FactId> queue;
    auto reach = [&](FactId f) {
        if (static_cast<std::size_t>(f) >= out.reachable.size())
            out.reachable.resize(static_cast<std::size_t>(facts.size()) + 1024, 0);
        if (out.reachable[f])
            return;
        out.reachable[f] = 1;
        ++out.reachableFacts;
        index.add(f);
        queue.push_back(f);
    };
    std::vector<FactId> initial;
    for (const auto &[f, v] : out.initial)
        initial.push_back(f);
    std::sort(initial.begin(), initial.end()); // a deterministic order of grounding
    for (FactId f : initial)
        reach(f);

    auto accept = [&](const Schema &s, FactId f) {
        if (out.fluentPredicates.contains(facts.predicate(f)))
            return true;
        const auto it = out.initial.find(f);
        return it != out.initial.end() && it->second >= s.threshold;
    };
    Joiner joiner(world, index, accept);
    QSet<QByteArray> seen;
    std::vector<GroundRule> found;
    auto emit = [&](const Schema &s, const std::vector<Id> &binding) {
        if (!budget.spend(s)) {
            joiner.stop();
            return;
        }
        const auto schemaIndex = static_cast<int>(&s - schemas.data());
        if (const QByteArray key = bindingKey(schemaIndex, binding); !seen.contains(key)) {
            seen.insert(key);
            found.push_back(groundRule(facts, s, binding));
        }
    };
    auto collect = [&]() {
        for (GroundRule &g : found) {
            for (FactId h : g.add)
                reach(h);
            (g.type == RuleType::Logic ? out.derivations : out.actions).push_back(std::move(g));
        }
        found.clear();
    };

    std::unordered_map<Id, std::vector<std::pair<int, int>>>
        triggers; // predicate -> (schema, atom)
    for (int i : operators) {
        const Schema &s = schemas[i];
        for (int a = 0; a < static_cast<int>(s.pre.size()); ++a)
            triggers[s.pre[a].predicate].emplace_back(i, a);
        if (s.pre.empty()) {
            std::vector<Id> binding(s.varType.size(), 0);
            std::vector<char> matched;
            joiner.join(s, binding, matched, emit);
        }
    }
    collect();
    while (!queue.empty() && !budget.stopped && !cancelled(options)) {
        const FactId f = queue.front();
        queue.pop_front();
        const auto it = triggers.find(facts.predicate(f));
        if (it == triggers.end())
            continue;
        for (const auto &[si, ai] : it->second) {
            const Schema &s = schemas[si];
            std::vector<Id> binding(s.varType.size(), 0);
            std::vector<int> bound;
            if (!joiner.bind(s, s.pre[ai], f, binding, bound))
                continue;
            std::vector<char> matched(s.pre.size(), 0);
            matched[ai] = 1;
            joiner.join(s, binding, matched, emit);
        }
        collect(); // after the joins: reach() grows the lists they iterate
    }

    // Events are not chosen by the planner: ground them over what can hold,
    // without letting their effects make anything reachable.
    for (int i : events) {
        const Schema &s = schemas[i];
        std::vector<Id> binding(s.varType.size(), 0);
        std::vector<char> matched(s.pre.size(), 0);
        joiner.join(s, binding, matched, emit);
    }
    for (GroundRule &g : found)
        out.events.push_back(std::move(g));
    out.reachable.resize(static_cast<std::size_t>(facts.size()), 0);
    budget.report(out);
    return out;
}

std::optional<GroundRule> bindRule(World &world, const Rule &rule, const QList<Id> &terms)
{
    QStringList ignored;
    const std::optional<Schema> s = schemaOf(rule, ignored);
    if (!s || terms.size() != rule.params.size())
        return std::nullopt;
    std::vector<Id> binding(s->varType.size(), 0);
    for (qsizetype i = 0; i < terms.size(); ++i)
        if (const int v = s->paramVar[static_cast<std::size_t>(i)]; v >= 0)
            binding[static_cast<std::size_t>(v)] = terms[i];
    return groundRule(world.facts(), *s, binding);
}

std::vector<GroundRule>
applicable(World &world, const std::vector<const Rule *> &rules, const Validities &state)
{
    QStringList ignored;
    std::vector<Schema> schemas;
    QSet<Id> read;
    for (const Rule *r : rules)
        if (std::optional<Schema> s = schemaOf(*r, ignored)) {
            for (const Atom &a : s->pre)
                read.insert(a.predicate);
            schemas.push_back(std::move(*s));
        }
    std::vector<FactId> candidates;
    for (const auto &[f, v] : state)
        if (read.contains(world.facts().predicate(f)))
            candidates.push_back(f);
    std::sort(candidates.begin(), candidates.end()); // the same bindings in the same order
    FactIndex index(world.facts());
    for (FactId f : candidates)
        index.add(f);
    Joiner joiner(world, index, [&](const Schema &s, FactId f) {
        const auto it = state.find(f);
        return it != state.end() && it->second >= s.threshold;
    });
    std::vector<GroundRule> out;
    for (int i = 0; i < static_cast<int>(schemas.size()); ++i) {
        QSet<QByteArray> seen;
        std::vector<Id> binding(schemas[i].varType.size(), 0);
        std::vector<char> matched(schemas[i].pre.size(), 0);
        joiner.join(schemas[i], binding, matched, [&](const Schema &s, const std::vector<Id> &b) {
            if (const QByteArray key = bindingKey(i, b); !seen.contains(key)) {
                seen.insert(key);
                out.push_back(groundRule(world.facts(), s, b));
            }
        });
    }
    return out;
}

} // namespace sema::reason
