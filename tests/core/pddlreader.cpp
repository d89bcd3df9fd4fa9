#include "pddlreader.h"

#include <QRegularExpression>

#include <algorithm>
#include <deque>
#include <functional>

namespace sema::test::pddl {

namespace {

struct Sx
{
    QString word; // empty for a list
    QList<Sx> list;
    bool isList() const { return word.isEmpty(); }
};

// Lisp syntax as Fast Downward reads it: ";" to the end of the line is a
// comment; outside comments only ASCII.
std::optional<Sx> parseSx(const QString &text, const QString &file, QStringList &errors)
{
    QStringList tokens;
    const QStringList lines = text.split(QLatin1Char('\n'));
    for (int i = 0; i < lines.size(); ++i) {
        const QString code = lines[i].section(QLatin1Char(';'), 0, 0);
        for (QChar c : code)
            if (c.unicode() >= 0x80) {
                errors << QStringLiteral("%1:%2: non-ASCII outside a comment").arg(file).arg(i + 1);
                break;
            }
        QString spaced = code;
        spaced.replace(QLatin1Char('('), QStringLiteral(" ( "))
            .replace(QLatin1Char(')'), QStringLiteral(" ) "));
        tokens << spaced.split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts);
    }
    qsizetype pos = 0;
    std::function<std::optional<Sx>()> one = [&]() -> std::optional<Sx> {
        if (pos >= tokens.size())
            return std::nullopt;
        const QString t = tokens[pos++];
        if (t == QLatin1String(")"))
            return std::nullopt;
        if (t != QLatin1String("("))
            return Sx{t, {}};
        Sx list;
        while (pos < tokens.size() && tokens[pos] != QLatin1String(")")) {
            std::optional<Sx> item = one();
            if (!item)
                return std::nullopt;
            list.list << *item;
        }
        if (pos >= tokens.size())
            return std::nullopt; // missing ")"
        ++pos;
        return list;
    };
    std::optional<Sx> root = one();
    if (!root || !root->isList() || pos != tokens.size()) {
        errors << QStringLiteral("%1: parentheses do not balance into one list").arg(file);
        return std::nullopt;
    }
    return root;
}

const QRegularExpression &nameRe()
{
    static const QRegularExpression re(QStringLiteral("^[a-z][a-z0-9_-]*$"));
    return re;
}

bool isName(const QString &s)
{
    return nameRe().match(s).hasMatch();
}

bool isVariable(const QString &s)
{
    return s.startsWith(QLatin1Char('?')) && isName(s.mid(1));
}

QStringList words(const Sx &list, qsizetype from, QStringList &errors, const QString &where)
{
    QStringList out;
    for (qsizetype i = from; i < list.list.size(); ++i) {
        if (list.list[i].isList())
            errors << where + QStringLiteral(": a list where a name was expected");
        else
            out << list.list[i].word;
    }
    return out;
}

Atom atomOf(const Sx &sx, QStringList &errors)
{
    if (!sx.isList() || sx.list.isEmpty() || sx.list[0].isList()) {
        errors << QStringLiteral("not an atom");
        return {};
    }
    return {sx.list[0].word, words(sx, 1, errors, sx.list[0].word)};
}

// (and a b …), a single atom, or (not a) into pre/add and del.
void literals(const Sx &sx, QList<Atom> &pos, QList<Atom> *neg, QStringList &errors)
{
    if (sx.isList() && !sx.list.isEmpty() && sx.list[0].word == QLatin1String("and")) {
        for (qsizetype i = 1; i < sx.list.size(); ++i)
            literals(sx.list[i], pos, neg, errors);
    } else if (sx.isList() && sx.list.size() == 2 && sx.list[0].word == QLatin1String("not")) {
        if (neg)
            neg->append(atomOf(sx.list[1], errors));
        else
            errors << QStringLiteral("a negative precondition (not STRIPS)");
    } else {
        pos.append(atomOf(sx, errors));
    }
}

void checkDuplicates(const QStringList &names, const QString &what, QStringList &errors)
{
    QSet<QString> seen;
    for (const QString &n : names) {
        if (seen.contains(n))
            errors << QStringLiteral("%1 %2 declared twice").arg(what, n);
        seen.insert(n);
        if (!isName(n))
            errors << QStringLiteral("%1 %2 is not a valid PDDL name").arg(what, n);
    }
}

} // namespace

std::optional<Task> read(const QString &domain, const QString &problem, QStringList &errors)
{
    const std::optional<Sx> d = parseSx(domain, QStringLiteral("domain.pddl"), errors);
    const std::optional<Sx> p = parseSx(problem, QStringLiteral("problem.pddl"), errors);
    if (!d || !p)
        return std::nullopt;
    Task t;
    QStringList predicates, actions;
    for (const Sx &part : d->list) {
        if (!part.isList() || part.list.isEmpty())
            continue;
        const QString head = part.list[0].word;
        if (head == QLatin1String("domain") && part.list.size() == 2) {
            t.domain = part.list[1].word;
        } else if (head == QLatin1String(":constants")) {
            t.constants = words(part, 1, errors, head);
        } else if (head == QLatin1String(":predicates")) {
            for (qsizetype i = 1; i < part.list.size(); ++i) {
                const Atom a = atomOf(part.list[i], errors);
                predicates << a.predicate;
                t.arity.insert(a.predicate, static_cast<int>(a.args.size()));
                for (const QString &v : a.args)
                    if (!isVariable(v))
                        errors << QStringLiteral("predicate %1: %2 is not a variable")
                                      .arg(a.predicate, v);
            }
        } else if (head == QLatin1String(":action")) {
            Action a;
            a.name = part.list.value(1).word;
            actions << a.name;
            for (qsizetype i = 2; i + 1 < part.list.size(); i += 2) {
                const QString key = part.list[i].word;
                const Sx &value = part.list[i + 1];
                if (key == QLatin1String(":parameters"))
                    a.params = words(value, 0, errors, a.name);
                else if (key == QLatin1String(":precondition"))
                    literals(value, a.pre, nullptr, errors);
                else if (key == QLatin1String(":effect"))
                    literals(value, a.add, &a.del, errors);
                else
                    errors << QStringLiteral("action %1: unknown %2").arg(a.name, key);
            }
            t.actions.insert(a.name, a);
        }
    }
    for (const Sx &part : p->list) {
        if (!part.isList() || part.list.isEmpty())
            continue;
        const QString head = part.list[0].word;
        if (head == QLatin1String("problem") && part.list.size() == 2)
            t.problem = part.list[1].word;
        else if (head == QLatin1String(":domain") && part.list.size() == 2)
            t.problemDomain = part.list[1].word;
        else if (head == QLatin1String(":objects"))
            t.objects = words(part, 1, errors, head);
        else if (head == QLatin1String(":init"))
            for (qsizetype i = 1; i < part.list.size(); ++i)
                t.init << atomOf(part.list[i], errors);
        else if (head == QLatin1String(":goal") && part.list.size() == 2)
            literals(part.list[1], t.goal, nullptr, errors);
    }
    if (t.domain.isEmpty() || t.domain != t.problemDomain)
        errors << QStringLiteral("the problem's :domain '%1' is not the domain '%2'")
                      .arg(t.problemDomain, t.domain);
    checkDuplicates(predicates, QStringLiteral("predicate"), errors);
    checkDuplicates(actions, QStringLiteral("action"), errors);
    checkDuplicates(t.constants + t.objects, QStringLiteral("object"), errors);
    const QSet<QString> known(t.constants.cbegin(), t.constants.cend());
    const QSet<QString> all = known | QSet<QString>(t.objects.cbegin(), t.objects.cend());
    auto check = [&](const Atom &a, const QSet<QString> &terms, const QString &where) {
        if (!t.arity.contains(a.predicate))
            errors << QStringLiteral("%1: undeclared predicate %2").arg(where, a.predicate);
        else if (t.arity.value(a.predicate) != a.args.size())
            errors << QStringLiteral("%1: %2 with %3 arguments")
                          .arg(where, a.predicate)
                          .arg(a.args.size());
        for (const QString &x : a.args)
            if (!terms.contains(x))
                errors << QStringLiteral("%1: undeclared %2 in %3").arg(where, x, a.predicate);
    };
    for (const Action &a : std::as_const(t.actions)) {
        QSet<QString> terms = known;
        for (const QString &v : a.params) {
            if (!isVariable(v))
                errors << QStringLiteral("action %1: parameter %2").arg(a.name, v);
            terms.insert(v);
        }
        for (const auto *list : {&a.pre, &a.add, &a.del})
            for (const Atom &x : *list)
                check(x, terms, QStringLiteral("action ") + a.name);
    }
    for (const Atom &x : std::as_const(t.init))
        check(x, all, QStringLiteral(":init"));
    for (const Atom &x : std::as_const(t.goal))
        check(x, all, QStringLiteral(":goal"));
    return t;
}

QString ground(const Atom &a, const QHash<QString, QString> &binding)
{
    QStringList parts{a.predicate};
    for (const QString &x : a.args)
        parts << binding.value(x, x);
    return parts.join(QLatin1Char(' '));
}

State initialState(const Task &t)
{
    State s;
    for (const Atom &a : t.init)
        s.insert(ground(a, {}));
    return s;
}

bool holds(const Task &, const State &s, const QList<Atom> &atoms)
{
    return std::all_of(atoms.begin(), atoms.end(),
                       [&](const Atom &a) { return s.contains(ground(a, {})); });
}

bool apply(const Task &t, const QString &action, const QStringList &objects, State &s)
{
    const auto it = t.actions.constFind(action);
    if (it == t.actions.cend() || it->params.size() != objects.size())
        return false;
    QHash<QString, QString> b;
    for (qsizetype i = 0; i < objects.size(); ++i)
        b.insert(it->params[i], objects[i]);
    for (const Atom &p : it->pre)
        if (!s.contains(ground(p, b)))
            return false;
    for (const Atom &d : it->del)
        s.remove(ground(d, b));
    for (const Atom &a : it->add)
        s.insert(ground(a, b));
    return true;
}

QList<QStringList> applicable(const Task &, const Action &a, const State &s)
{
    QHash<QString, QList<QStringList>> byPredicate; // predicate -> argument lists
    for (const QString &fact : s) {
        QStringList parts = fact.split(QLatin1Char(' '));
        const QString p = parts.takeFirst();
        byPredicate[p].append(parts);
    }
    QList<QStringList> out;
    QHash<QString, QString> b;
    QList<bool> matched(a.pre.size(), false);
    std::function<void()> join = [&]() {
        int best = -1;
        for (int i = 0; i < a.pre.size(); ++i)
            if (!matched[i] && (best < 0 || byPredicate.value(a.pre[i].predicate).size() <
                                                byPredicate.value(a.pre[best].predicate).size()))
                best = i;
        if (best < 0) {
            QStringList objects;
            for (const QString &v : a.params)
                objects << b.value(v);
            out << objects;
            return;
        }
        matched[best] = true;
        const Atom &p = a.pre[best];
        for (const QStringList &args : byPredicate.value(p.predicate)) {
            QStringList bound;
            bool ok = args.size() == p.args.size();
            for (qsizetype k = 0; ok && k < args.size(); ++k) {
                const QString &x = p.args[k];
                if (!x.startsWith(QLatin1Char('?')))
                    ok = x == args[k];
                else if (b.contains(x))
                    ok = b.value(x) == args[k];
                else {
                    b.insert(x, args[k]);
                    bound << x;
                }
            }
            if (ok)
                join();
            for (const QString &x : bound)
                b.remove(x);
        }
        matched[best] = false;
    };
    join();
    return out;
}

State relaxedClosure(const Task &t)
{
    State s = initialState(t);
    for (bool grew = true; grew;) {
        grew = false;
        for (const Action &a : t.actions)
            for (const QStringList &objects : applicable(t, a, s)) {
                QHash<QString, QString> b;
                for (qsizetype i = 0; i < objects.size(); ++i)
                    b.insert(a.params[i], objects[i]);
                for (const Atom &x : a.add) {
                    const QString g = ground(x, b);
                    if (!s.contains(g)) {
                        s.insert(g);
                        grew = true;
                    }
                }
            }
    }
    return s;
}

int shortestPlan(const Task &t, int maxStates)
{
    auto key = [](const State &s) {
        QStringList l(s.cbegin(), s.cend());
        l.sort();
        return l.join(QLatin1Char('|'));
    };
    std::deque<std::pair<State, int>> queue{{initialState(t), 0}};
    QSet<QString> seen{key(queue.front().first)};
    while (!queue.empty() && seen.size() <= maxStates) {
        auto [s, depth] = queue.front();
        queue.pop_front();
        if (holds(t, s, t.goal))
            return depth;
        for (const Action &a : t.actions)
            for (const QStringList &objects : applicable(t, a, s)) {
                State next = s;
                apply(t, a.name, objects, next);
                if (const QString k = key(next); !seen.contains(k)) {
                    seen.insert(k);
                    queue.emplace_back(std::move(next), depth + 1);
                }
            }
    }
    return -1;
}

} // namespace sema::test::pddl
