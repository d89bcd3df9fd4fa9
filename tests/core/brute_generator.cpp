#include "brute_generator.h"

#include <QHash>

namespace sema::brute {

QString Generator::model()
{
    terms();
    predicates();
    QString text = QStringLiteral("# random planning model\nПредикаты:\n");
    for (const GenPredicate &p : m_preds)
        text +=
            QStringLiteral("  Состояние %1(%2)\n")
                .arg(p.name, p.arity == 1 ? QStringLiteral("Терм") : QStringLiteral("Терм, Терм"));
    const bool edgesInGroup = chance(40);
    text += QStringLiteral("Термы:\n");
    for (const GenTerm &t : m_terms)
        text +=
            edgesInGroup
                ? QStringLiteral("  %1\n").arg(t.name)
                : QStringLiteral("  %1 это %2\n").arg(t.name, t.parents.join(QStringLiteral(", ")));
    QStringList context;
    if (edgesInGroup) {
        // Typing must not depend on the context: the edges' group is
        // usually left out of it.
        text += QStringLiteral("Группа: Классы\n");
        for (const GenTerm &t : m_terms)
            for (const QString &parent : t.parents)
                text += QStringLiteral("  %1 это %2\n").arg(t.name, parent);
        if (chance(25))
            context << QStringLiteral("Классы");
    }
    const QString ruleText = rules();
    text += groups(context) + ruleText;
    m_context = context;
    return text;
}

void Generator::terms()
{
    m_terms = {{QStringLiteral("Место"), {QStringLiteral("Терм")}},
               {QStringLiteral("Комната"), {QStringLiteral("Место")}},
               {QStringLiteral("Дверь"), {QStringLiteral("Терм")}},
               // The decoy: no parameter is typed Окно, but its terms
               // stand in the same facts as doors and rooms do.
               {QStringLiteral("Окно"), {QStringLiteral("Терм")}},
               {QStringLiteral("Предмет"), {QStringLiteral("Терм")}},
               {QStringLiteral("Кухня"), {QStringLiteral("Комната")}},
               {QStringLiteral("Дверь-кухни"), {QStringLiteral("Дверь")}},
               {QStringLiteral("Окно-кухни"), {QStringLiteral("Окно")}},
               {QStringLiteral("Стол"), {QStringLiteral("Предмет")}}};
    if (chance(50))
        m_terms << GenTerm{QStringLiteral("Спальня"), {QStringLiteral("Комната")}};
    if (chance(40))
        m_terms << GenTerm{QStringLiteral("Прихожая"), {QStringLiteral("Место")}};
    if (chance(40))
        m_terms << GenTerm{QStringLiteral("Дверь-спальни"), {QStringLiteral("Дверь")}};
    if (chance(30))
        m_terms << GenTerm{QStringLiteral("Стул"), {QStringLiteral("Предмет")}};
    // One constant under two parent types.
    const QList<GenTerm> twoParents = {
        {QStringLiteral("Дверь-балконная"), {QStringLiteral("Дверь"), QStringLiteral("Окно")}},
        {QStringLiteral("Ниша"), {QStringLiteral("Место"), QStringLiteral("Предмет")}},
        {QStringLiteral("Шкаф-купе"), {QStringLiteral("Предмет"), QStringLiteral("Дверь")}}};
    m_terms << pick(twoParents);
    m_paramTypes = {QStringLiteral("Место"), QStringLiteral("Комната"), QStringLiteral("Дверь"),
                    QStringLiteral("Предмет")};
    for (const GenTerm &t : m_terms)
        m_pool << t.name;
}

QStringList Generator::members(const QString &type) const
{
    QStringList out, stack{type};
    while (!stack.isEmpty()) {
        const QString t = stack.takeLast();
        for (const GenTerm &c : m_terms)
            if (c.parents.contains(t) && !out.contains(c.name)) {
                out << c.name;
                stack << c.name;
            }
    }
    return out;
}

void Generator::predicates()
{
    const QStringList names = {QStringLiteral("_НАХОДИТСЯ-В_"), QStringLiteral("_ОТКРЫТ_"),
                               QStringLiteral("_РЯДОМ-С_"), QStringLiteral("_ВИДНО_")};
    const int n = between(2, 4);
    for (int i = 0; i < n; ++i)
        m_preds << GenPredicate{names[i], between(1, 2), i > 0 && chance(30)};
    for (const GenPredicate &p : m_preds)
        (p.isStatic ? m_static : m_fluent) << p;
}

QString Generator::randomFact(const GenPredicate &p)
{
    QStringList args;
    for (int i = 0; i < p.arity; ++i)
        args << pick(m_pool);
    return QStringLiteral("%1(%2)").arg(p.name, args.join(QStringLiteral(", ")));
}

QString Generator::groups(QStringList &context)
{
    const QStringList names = {QStringLiteral("База"), QStringLiteral("Утро"),
                               QStringLiteral("Старт")};
    const QList<int> validities = {30, 50, 60, 70, 90, 100, 100};
    const int n = between(1, 3);
    QList<QStringList> facts(n);
    QString text;
    for (int g = 0; g < n; ++g) {
        text += QStringLiteral("Группа: %1\n").arg(names[g]);
        const int count = between(2, 6);
        for (int i = 0; i < count; ++i) {
            // Mostly what some action needs, so that plans exist.
            const GenRule &r = pick(m_rules);
            const QString f = !r.pre.isEmpty() && chance(65) ? instance(r, pick(r.pre))
                                                             : randomFact(pick(m_preds));
            if (facts[g].contains(f))
                continue;
            facts[g] << f;
            text += QStringLiteral("  %1 : %2\n").arg(f).arg(pick(validities));
        }
        // A later group overrides a fact of an earlier one, even to false.
        if (g > 0 && chance(70)) {
            const QString f = pick(facts[between(0, g - 1)]);
            if (!facts[g].contains(f)) {
                facts[g] << f;
                text += QStringLiteral("  %1 : %2\n")
                            .arg(f)
                            .arg(pick(QList<int>{0, 30, 50, 70, 90, 100}));
            }
        }
        if (g == 0 && !m_shared.isEmpty() && chance(50) && !facts[g].contains(m_shared)) {
            facts[g] << m_shared;
            text +=
                QStringLiteral("  %1 : %2\n").arg(m_shared).arg(pick(QList<int>{50, 70, 90, 100}));
        }
        m_groupFacts << facts[g];
    }
    QStringList order(names.begin(), names.begin() + n);
    if (n >= 2 && chance(25))
        order.swapItemsAt(0, 1);
    if (n == 3 && chance(20))
        order.removeAt(between(0, 2)); // a group outside the context does not count
    context << order;
    return text;
}

QString Generator::instance(const GenRule &r, const QPair<GenPredicate, QStringList> &st)
{
    QHash<QString, QString> value;
    for (int i = 0; i < r.vars.size(); ++i) {
        const QStringList m = members(r.types[i]);
        value[r.vars[i]] = m.isEmpty() ? pick(m_pool) : pick(m);
    }
    QStringList bound;
    for (const QString &a : st.second)
        bound << value.value(a, a);
    return QStringLiteral("%1(%2)").arg(st.first.name, bound.join(QStringLiteral(", ")));
}

QString Generator::statement(const GenPredicate &p, const GenRule &r, QStringList *args)
{
    QStringList a;
    for (int i = 0; i < p.arity; ++i)
        a << (!r.vars.isEmpty() && chance(85) ? pick(r.vars) : pick(m_pool));
    if (args)
        *args = a;
    return QStringLiteral("%1(%2)").arg(p.name, a.join(QStringLiteral(", ")));
}

QString Generator::params(GenRule &r, int n)
{
    const QStringList vars = {QStringLiteral("?а"), QStringLiteral("?б"), QStringLiteral("?в")};
    QStringList list;
    for (int i = 0; i < n; ++i) {
        r.vars << vars[i];
        r.types << pick(m_paramTypes);
        list << QStringLiteral("%1 %2").arg(r.types.last(), r.vars.last());
    }
    if (chance(15))
        list << pick(m_pool); // a fixed constant parameter, bound to itself

    return QStringLiteral("(Параметры: %1)\n").arg(list.join(QStringLiteral(", ")));
}

QString Generator::rules()
{
    const QList<int> thresholds = {-1, 40, 50, 60, 80};
    QString text;
    // A fact several rules add, or add and read: where actions of one
    // parallel step meet (one lowering the validity of what another
    // adds or reads).
    if (chance(50))
        m_shared = randomFact(pick(m_fluent));
    const int n = between(2, 5);
    for (int i = 0; i < n; ++i) {
        GenRule r;
        text += QStringLiteral("Действие: Действие-%1\n").arg(i + 1);
        text += params(r, pick(QList<int>{1, 1, 2, 2, 3}));
        QStringList pre, add, del, fluentPre;
        const int npre = pick(QList<int>{0, 1, 1, 1, 2, 2, 2, 3});
        for (int k = 0; k < npre; ++k) {
            QStringList args;
            const GenPredicate &p = pick(m_preds);
            pre << statement(p, r, &args);
            r.pre << qMakePair(p, args);
            if (!p.isStatic)
                fluentPre << pre.last();
        }
        if (!m_shared.isEmpty() && chance(25))
            pre << m_shared;
        for (int k = between(1, 2); k > 0; --k) {
            QStringList args;
            const GenPredicate &p = pick(m_fluent);
            add << statement(p, r, &args);
            r.add << qMakePair(p, args);
        }
        if (!m_shared.isEmpty() && chance(40))
            add << m_shared;
        if (!fluentPre.isEmpty() && chance(60))
            del << pick(fluentPre); // a move: the precondition goes away
        if (chance(25))
            del << statement(pick(m_fluent), r);
        text += QStringLiteral("(Предусловие: %1)\n(Эффект+: %2)\n")
                    .arg(pre.join(QLatin1Char(' ')), add.join(QLatin1Char(' ')));
        if (!del.isEmpty())
            text += QStringLiteral("(Эффект-: %1)\n").arg(del.join(QLatin1Char(' ')));
        if (const int t = pick(thresholds); t >= 0)
            text += QStringLiteral("(Порог: %1)\n").arg(t);
        m_rules << r;
    }
    if (chance(15)) {
        // A reflex: an Action rule with no effects is never a plan step.
        GenRule r;
        text += QStringLiteral("Действие: Рефлекс\n") + params(r, 1) +
                QStringLiteral("(Предусловие: %1)\n").arg(statement(pick(m_preds), r));
    }
    if (!m_static.isEmpty() && chance(50)) {
        // A static Logic rule: derived once, before planning.
        GenRule r;
        text += QStringLiteral("Логика: Вывод\n") + params(r, between(1, 2));
        QStringList pre;
        for (int k = between(1, 2); k > 0; --k)
            pre << statement(pick(m_static), r);
        text += QStringLiteral("(Предусловие: %1)\n(Эффект+: %2)\n")
                    .arg(pre.join(QLatin1Char(' ')), statement(pick(m_static), r));
        if (const int t = pick(QList<int>{-1, 40, 60}); t >= 0)
            text += QStringLiteral("(Порог: %1)\n").arg(t);
    }
    return text;
}

QStringList Generator::goals()
{
    QStringList out;
    for (int k = pick(QList<int>{1, 2, 2}); k > 0; --k) {
        QString g;
        if (chance(65)) {
            // What some action adds.
            const GenRule &r = pick(m_rules);
            g = instance(r, pick(r.add));
        } else if (chance(60)) {
            g = randomFact(pick(m_fluent));
        } else {
            g = pick(pick(m_groupFacts));
        }
        if (!out.contains(g))
            out << g;
    }
    return out;
}

} // namespace sema::brute
