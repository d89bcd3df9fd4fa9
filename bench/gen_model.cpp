// sema-gen: writes a large synthetic model in the text notation (docs/notation.md),
// for the benchmarks. QtCore only; the output is a function of the options and --seed.
//
// Shape: the root Терм, a classification DAG of a few hundred type-terms several
// levels deep (about 5% with two parents), and constants below them (one parent,
// about 5% with two). Predicates have 1–3 slots typed by type-terms; props are drawn
// so every slot term fits its slot (equal or a descendant), spread over a few groups
// with validities, until the Props table has exactly --prop-rows rows (one per slot,
// classification edges included). Plus Logic, Action and Event rules over them.
#include "rng.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <unordered_set>
#include <vector>

namespace {

using sema::bench::Rng;

// Stems of names: a Russian vocabulary of the apartment, none of them a keyword.
const char *const typeStems[] = {
    "Объект",    "Помещение", "Позиция", "Состояние", "Значение", "Человек", "Прибор",
    "Мебель",    "Шкаф",      "Стол",    "Стул",      "Кресло",   "Дверь",   "Окно",
    "Комната",   "Кухня",     "Посуда",  "Чашка",     "Лампа",    "Полка",   "Ящик",
    "Книга",     "Одежда",    "Датчик",  "Зона",      "Проход",   "Цвет",    "Материал",
    "Дистанция", "Коридор",   "Ковёр",   "Диван",     "Кровать",  "Тумба",   "Холодильник",
};
constexpr int typeStemCount = int(sizeof(typeStems) / sizeof(typeStems[0]));

const char *const verbStems[] = {
    "НАХОДИТСЯ-В", "НАХОДИТСЯ-У", "НАХОДИТСЯ-НА", "НАХОДИТСЯ-ОКОЛО", "ИМЕЕТ", "РАВЕН",
    "ВИДИТ",       "СВЯЗАН-С",    "ЧАСТЬ",        "ОТКРЫТ",          "ЗАНЯТ", "ДОСТУПЕН",
    "ВЕДЁТ-В",     "СТОИТ-НА",    "ЛЕЖИТ-В",      "ПРИНАДЛЕЖИТ",
};
constexpr int verbStemCount = int(sizeof(verbStems) / sizeof(verbStems[0]));

const char *const groupNames[] = {
    "Стационарная-модель", "Утро", "Вечер", "Гипотезы", "Датчики", "Ночь", "Гости", "Уборка",
};
constexpr int groupNameCount = int(sizeof(groupNames) / sizeof(groupNames[0]));

struct TermInfo
{
    QByteArray name; // UTF-8
    int level = 0;   // 0 root, 1.. type-term levels, -1 constant
    int stem = 0;
    std::vector<int> parents;
    QByteArray desc;
};

struct PredInfo
{
    QByteArray name;
    const char *type = "Свойство";
    std::vector<int> slots; // type-term indices
};

struct Options
{
    qint64 terms = 100000;
    qint64 propRows = -1; // default 10 × terms
    int types = -1;       // default ≈ 1.3 √terms
    int depth = 6;
    int predicates = -1; // default terms / 500, within 20..300
    int groups = 5;
    int rules = 50;
    quint64 seed = 1;
    QString out;
};

class Generator
{
public:
    explicit Generator(const Options &o)
        : m_o(o)
        , m_rng(o.seed * 0x2545F4914F6CDD1DULL + 17)
    {}
    bool run(QFile &out, QString *error);

private:
    void makeTypes();
    void makeConstants();
    void computeFits();
    void makePredicates();
    bool makeProps(QString *error);
    void write(QFile &out);
    void writeRules(QByteArray &buf);
    bool isAncestor(int a, int t) const; // a is a proper ancestor of type-term t
    void flush(QFile &out, QByteArray &buf, bool force = false);

    const Options &m_o;
    Rng m_rng;
    std::vector<TermInfo> m_terms; // index 0 is the root Терм
    std::vector<int> m_types;      // indices of the type-terms (without the root)
    std::vector<std::vector<int>> m_levels;
    std::vector<std::vector<bool>>
        m_typeAnc;               // per type-term index in m_types: ancestors (by term index)
    std::vector<int> m_typeSlot; // term index -> position in m_types, or -1
    std::vector<std::vector<int>> m_fits; // per position in m_types: every term that fits
    std::vector<PredInfo> m_preds;
    struct PropRec
    {
        int pred;
        int terms[3];
    };
    std::vector<PropRec> m_props;
    // memberships[g] = (prop index, validity); ungrouped props have none.
    std::vector<std::vector<std::pair<int, int>>> m_members;
    std::vector<int> m_ungrouped;
    qint64 m_classRows = 0;
};

void Generator::makeTypes()
{
    TermInfo root;
    root.name = QByteArrayLiteral("Терм");
    root.level = 0;
    m_terms.push_back(root);

    const int depth = std::max(1, m_o.depth);
    int total = m_o.types > 0 ? m_o.types
                              : std::max(20, int(std::lround(1.3 * std::sqrt(double(m_o.terms)))));
    total = int(std::min<qint64>(total, std::max<qint64>(1, m_o.terms / 4)));
    // Level 1 holds a handful of broad classes; deeper levels grow (weights 1, 2, …).
    std::vector<int> sizes(depth + 1, 0);
    sizes[1] = std::min(total, std::min(8, std::max(1, total / 10)));
    int rest = total - sizes[1];
    const int weightSum = depth * (depth - 1) / 2; // 1 + … + (depth-1)
    for (int l = 2; l <= depth; ++l)
        sizes[l] = weightSum > 0 ? rest * (l - 1) / weightSum : 0;
    int assigned = 0;
    for (int l = 1; l <= depth; ++l)
        assigned += sizes[l];
    sizes[depth] += total - assigned;

    m_levels.assign(depth + 1, {});
    m_levels[0].push_back(0);
    m_typeSlot.push_back(-1);
    int serial = 0;
    for (int l = 1; l <= depth; ++l) {
        for (int k = 0; k < sizes[l]; ++k) {
            TermInfo t;
            t.level = l;
            const std::vector<int> &above = m_levels[l - 1];
            const int p1 = above[m_rng.below(qint64(above.size()))];
            t.parents.push_back(p1);
            // A few classes have a second parent on the same level as the first, so it is
            // never an ancestor or descendant of it and never makes a cycle.
            if (l >= 2 && above.size() >= 2 && m_rng.chance(0.05)) {
                int p2 = p1;
                while (p2 == p1)
                    p2 = above[m_rng.below(qint64(above.size()))];
                t.parents.push_back(p2);
            }
            if (l == 1) {
                t.stem = serial % typeStemCount;
                t.name = QByteArray(typeStems[t.stem]);
                if (serial >= typeStemCount)
                    t.name += '-' + QByteArray::number(serial);
            } else {
                t.stem = int(m_rng.below(typeStemCount));
                t.name = QByteArray(typeStems[t.stem]) + "-Т" + QByteArray::number(serial);
            }
            if (m_rng.chance(0.1))
                t.desc = QByteArray("Класс уровня ") + QByteArray::number(l) + ", синтетический";
            const int index = int(m_terms.size());
            m_terms.push_back(t);
            m_levels[l].push_back(index);
            m_typeSlot.push_back(int(m_types.size()));
            m_types.push_back(index);
            ++serial;
        }
    }
    // Ancestors of each type-term, by term index (types precede constants).
    const int n = int(m_terms.size());
    m_typeAnc.assign(m_types.size(), std::vector<bool>(n, false));
    for (size_t i = 0; i < m_types.size(); ++i) {
        const TermInfo &t = m_terms[m_types[i]];
        std::vector<bool> &anc = m_typeAnc[i];
        for (int p : t.parents) {
            anc[p] = true;
            if (p != 0) {
                const std::vector<bool> &up = m_typeAnc[m_typeSlot[p]];
                for (int a = 0; a < n; ++a)
                    if (up[a])
                        anc[a] = true;
            }
        }
    }
}

bool Generator::isAncestor(int a, int t) const
{
    if (t == 0)
        return false;
    if (a == 0)
        return true;
    const std::vector<bool> &anc = m_typeAnc[m_typeSlot[t]];
    return a < int(anc.size()) && anc[a];
}

void Generator::makeConstants()
{
    const qint64 constants = std::max<qint64>(0, m_o.terms - qint64(m_terms.size()));
    // Leaf classes (no subclasses among the types) get most instances, and every
    // type-term gets at least one child so it really is a type-term.
    std::vector<bool> hasChild(m_terms.size(), false);
    for (int t : m_types)
        for (int p : m_terms[t].parents)
            hasChild[p] = true;
    std::vector<int> leaves, childless;
    for (int t : m_types) {
        if (!hasChild[t])
            childless.push_back(t);
        if (m_terms[t].level == int(m_levels.size()) - 1 || !hasChild[t])
            leaves.push_back(t);
    }
    if (leaves.empty())
        leaves = m_types;
    m_terms.reserve(m_terms.size() + size_t(constants));
    for (qint64 k = 0; k < constants; ++k) {
        TermInfo c;
        c.level = -1;
        int p1;
        if (k < qint64(childless.size()))
            p1 = childless[size_t(k)];
        else if (m_rng.chance(0.85))
            p1 = leaves[m_rng.below(qint64(leaves.size()))];
        else
            p1 = m_types[m_rng.below(qint64(m_types.size()))];
        c.parents.push_back(p1);
        if (m_types.size() >= 3 && m_rng.chance(0.05)) {
            for (int attempt = 0; attempt < 20; ++attempt) {
                const int p2 = m_types[m_rng.below(qint64(m_types.size()))];
                if (p2 != p1 && !isAncestor(p2, p1) && !isAncestor(p1, p2)) {
                    c.parents.push_back(p2);
                    break;
                }
            }
        }
        c.stem = m_terms[p1].stem;
        c.name =
            QByteArray(typeStems[c.stem]) + '-' + QByteArray::number(k + 1).rightJustified(6, '0');
        if (m_rng.chance(0.01))
            c.desc = QByteArray("Экземпляр ") + QByteArray::number(k + 1) + " (синтетический)";
        m_terms.push_back(std::move(c));
    }
}

void Generator::computeFits()
{
    // fits(T) = T and every term below it: walk each term's ancestors once.
    const size_t types = m_types.size();
    std::vector<std::vector<int>> ancSlots(types); // ancestors of a type-term, as slots
    for (size_t i = 0; i < types; ++i)
        for (size_t j = 0; j < types; ++j)
            if (m_typeAnc[i][m_types[j]])
                ancSlots[i].push_back(int(j));
    m_fits.assign(types, {});
    for (size_t i = 0; i < types; ++i)
        m_fits[i].push_back(m_types[i]);
    std::vector<int> stamp(types, -1);
    const int n = int(m_terms.size());
    for (int t = 1; t < n; ++t) {
        const TermInfo &ti = m_terms[t];
        m_classRows += 2 * qint64(ti.parents.size());
        if (ti.level > 0) {
            for (int a : ancSlots[m_typeSlot[t]])
                m_fits[a].push_back(t);
            continue;
        }
        for (int p : ti.parents) {
            const int ps = m_typeSlot[p];
            if (stamp[ps] != t) {
                stamp[ps] = t;
                m_fits[ps].push_back(t);
            }
            for (int a : ancSlots[ps])
                if (stamp[a] != t) {
                    stamp[a] = t;
                    m_fits[a].push_back(t);
                }
        }
    }
}

void Generator::makePredicates()
{
    int count =
        m_o.predicates > 0 ? m_o.predicates : int(std::clamp<qint64>(m_o.terms / 500, 20, 300));
    // Slot types with room for many distinct props.
    std::vector<int> roomy;
    for (size_t i = 0; i < m_types.size(); ++i)
        if (m_fits[i].size() >= 30)
            roomy.push_back(int(i));
    if (roomy.empty())
        for (size_t i = 0; i < m_types.size(); ++i)
            roomy.push_back(int(i));
    const char *const kinds[] = {"Свойство", "Состояние", "Позиция", "Принадлежность"};
    for (int i = 0; i < count; ++i) {
        PredInfo p;
        // Arity 1, 2, 3 in about 15/60/25 per cent, and at least one of each.
        int arity = i < 3 ? i + 1 : 0;
        if (!arity) {
            const qint64 r = m_rng.below(100);
            arity = r < 15 ? 1 : r < 75 ? 2 : 3;
        }
        p.type = kinds[m_rng.below(4)];
        for (int s = 0; s < arity; ++s)
            p.slots.push_back(m_types[roomy[m_rng.below(qint64(roomy.size()))]]);
        p.name =
            '_' + QByteArray(verbStems[i % verbStemCount]) + '-' + QByteArray::number(i + 1) + '_';
        m_preds.push_back(std::move(p));
    }
}

bool Generator::makeProps(QString *error)
{
    qint64 remaining = m_o.propRows - m_classRows;
    if (remaining < 0) {
        *error = QStringLiteral("--prop-rows %1 is less than the %2 rows of the classification "
                                "edges alone")
                     .arg(m_o.propRows)
                     .arg(m_classRows);
        return false;
    }
    std::vector<std::unordered_set<quint64>> seen(m_preds.size());
    std::vector<qint64> capacity(m_preds.size());
    std::vector<std::vector<int>> byArity(4);
    for (size_t i = 0; i < m_preds.size(); ++i) {
        double cap = 1;
        for (int s : m_preds[i].slots)
            cap *= double(m_fits[m_typeSlot[s]].size());
        capacity[i] = qint64(std::min(cap * 0.5, 1e15)); // stay well below saturation
        byArity[m_preds[i].slots.size()].push_back(int(i));
    }
    const int groups = std::max(1, m_o.groups);
    m_members.assign(groups, {});
    m_props.reserve(size_t(remaining / 2 + 1));
    int failures = 0; // in a row
    while (remaining > 0) {
        int pi;
        if (remaining <= 3 && !byArity[size_t(remaining)].empty()) {
            const std::vector<int> &c = byArity[size_t(remaining)];
            pi = c[m_rng.below(qint64(c.size()))];
        } else {
            pi = int(m_rng.below(qint64(m_preds.size())));
        }
        const PredInfo &p = m_preds[pi];
        // One-slot predicates keep a few props in reserve for the last row or two.
        const qint64 reserve = p.slots.size() == 1 && remaining > 3 ? 8 : 0;
        if (qint64(seen[pi].size()) + reserve >= capacity[pi] ||
            qint64(p.slots.size()) > remaining) {
            if (++failures > 1000000) {
                *error = QStringLiteral("cannot draw enough distinct props; use more terms or "
                                        "predicates, or fewer --prop-rows");
                return false;
            }
            continue;
        }
        PropRec r{pi, {0, 0, 0}};
        quint64 key = 0;
        for (size_t s = 0; s < p.slots.size(); ++s) {
            const std::vector<int> &f = m_fits[m_typeSlot[p.slots[s]]];
            r.terms[s] = f[m_rng.below(qint64(f.size()))];
            key = (key << 21) | quint64(r.terms[s]);
        }
        if (!seen[pi].insert(key).second) {
            if (++failures > 1000000) {
                *error = QStringLiteral("cannot draw enough distinct props");
                return false;
            }
            continue;
        }
        failures = 0;
        const int index = int(m_props.size());
        m_props.push_back(r);
        remaining -= qint64(p.slots.size());
        // Most facts are stationary; the rest go to one of the other groups, some with an
        // assumption's validity; a tenth also appear in a second group with another
        // validity (a context that overrides); a few belong to no group.
        if (m_rng.chance(0.02)) {
            m_ungrouped.push_back(index);
            continue;
        }
        int g = 0;
        if (groups > 1 && m_rng.chance(0.4))
            g = 1 + int(m_rng.below(groups - 1));
        const int v = g == 0 || m_rng.chance(0.7) ? 100 : int(m_rng.below(100));
        m_members[g].push_back({index, v});
        if (groups > 1 && m_rng.chance(0.1)) {
            int g2 = 1 + int(m_rng.below(groups - 1));
            if (g2 == g)
                g2 = 1 + (g2 % (groups - 1));
            if (g2 != g)
                m_members[g2].push_back({index, int(m_rng.below(101))});
        }
    }
    return true;
}

void Generator::flush(QFile &out, QByteArray &buf, bool force)
{
    if (buf.size() >= (4 << 20) || (force && !buf.isEmpty())) {
        out.write(buf);
        buf.clear();
    }
}

void Generator::writeRules(QByteArray &buf)
{
    // Each rule joins a few statements over shared typed variables.
    for (int k = 0; k < m_o.rules; ++k) {
        const qint64 r = m_rng.below(100);
        const int type = r < 25 ? 1 : r < 85 ? 2 : 3; // Logic, Action, Event
        const char *header = type == 1 ? "Логика" : type == 2 ? "Действие" : "Событие";
        struct Var
        {
            int type;
            QByteArray name;
        };
        std::vector<Var> vars;
        auto argFor = [&](int slotType) -> QByteArray {
            // Reuse a variable of the same type (a join) or declare a new one.
            for (const Var &v : vars)
                if (v.type == slotType && m_rng.chance(0.6))
                    return v.name;
            if (m_rng.chance(0.05)) { // a constant argument that fits the slot
                const std::vector<int> &f = m_fits[m_typeSlot[slotType]];
                return m_terms[f[m_rng.below(qint64(f.size()))]].name;
            }
            Var v{slotType, "?x" + QByteArray::number(vars.size() + 1)};
            vars.push_back(v);
            return v.name;
        };
        auto statement = [&]() -> QByteArray {
            const PredInfo &p = m_preds[m_rng.below(qint64(m_preds.size()))];
            QByteArray s = p.name + '(';
            for (size_t i = 0; i < p.slots.size(); ++i) {
                if (i)
                    s += ", ";
                s += argFor(p.slots[i]);
            }
            return s + ')';
        };
        QList<QByteArray> sections[3];
        const int pre = 1 + int(m_rng.below(3));
        for (int i = 0; i < pre; ++i)
            sections[0] << statement();
        const int add = type == 1 ? 1 : int(m_rng.below(3));
        for (int i = 0; i < add; ++i)
            sections[1] << statement();
        const int del = type == 1 ? 0 : int(m_rng.below(2));
        for (int i = 0; i < del; ++i)
            sections[2] << statement();
        buf += header;
        buf += ": Правило-" + QByteArray::number(k + 1) + "_\n(Параметры: ";
        for (size_t i = 0; i < vars.size(); ++i) {
            if (i)
                buf += ", ";
            buf += m_terms[vars[i].type].name + ' ' + vars[i].name;
        }
        buf += ")\n";
        const char *names[] = {"Предусловие", "Эффект+", "Эффект-"};
        for (int s = 0; s < 3; ++s) {
            buf += QByteArray("(") + names[s] + ':';
            if (sections[s].isEmpty())
                buf += " )\n";
            else
                buf += "\n  " + sections[s].join("\n  ") + ")\n";
        }
        if (type != 1 && m_rng.chance(0.5))
            buf += "(Порог: " + QByteArray::number(40 + m_rng.below(51)) + ")\n";
        if (type == 3)
            buf += "(Вероятность: " + QByteArray::number(5 + m_rng.below(46)) + ")\n";
        if (m_rng.chance(0.3))
            buf += QByteArray("(Описание: \"Синтетическое правило ") + QByteArray::number(k + 1) +
                   "\")\n";
        buf += '\n';
    }
}

void Generator::write(QFile &out)
{
    QByteArray buf;
    buf.reserve(5 << 20);
    buf += "# Синтетическая модель sema-gen: " + QByteArray::number(qint64(m_terms.size())) +
           " термов, " + QByteArray::number(m_o.propRows) + " строк Props, seed " +
           QByteArray::number(m_o.seed) + "\n\n";

    buf += "Предикаты:\n  Классификация ЭТО(Терм, Терм)\n";
    for (const PredInfo &p : m_preds) {
        buf += "  " + QByteArray(p.type) + ' ' + p.name + '(';
        for (size_t i = 0; i < p.slots.size(); ++i) {
            if (i)
                buf += ", ";
            buf += m_terms[p.slots[i]].name;
        }
        buf += ")\n";
    }

    // Constants carry their classification in the term list (edges in no group);
    // the type hierarchy is a group of facts, as Стационарная-модель in the sample.
    buf += "\nТермы:\n  Терм\n";
    for (size_t t = 1; t < m_terms.size(); ++t) {
        const TermInfo &ti = m_terms[t];
        buf += "  " + ti.name;
        if (ti.level < 0) {
            buf += " это ";
            for (size_t i = 0; i < ti.parents.size(); ++i) {
                if (i)
                    buf += ", ";
                buf += m_terms[ti.parents[i]].name;
            }
        }
        if (!ti.desc.isEmpty())
            buf += " \"" + ti.desc + '"';
        buf += '\n';
        flush(out, buf);
    }

    auto fact = [&](int index) {
        const PropRec &r = m_props[size_t(index)];
        const PredInfo &p = m_preds[size_t(r.pred)];
        buf += "  " + p.name + '(';
        for (size_t i = 0; i < p.slots.size(); ++i) {
            if (i)
                buf += ", ";
            buf += m_terms[r.terms[i]].name;
        }
        buf += ')';
    };
    for (size_t g = 0; g < m_members.size(); ++g) {
        buf += "\nГруппа: ";
        buf += g < size_t(groupNameCount) ? QByteArray(groupNames[g])
                                          : "Группа-" + QByteArray::number(qint64(g + 1));
        if (g == 0)
            buf += " \"Постоянная часть среды\"";
        buf += '\n';
        if (g == 0)
            for (int t : m_types)
                for (int p : m_terms[t].parents)
                    buf += "  " + m_terms[t].name + " это " + m_terms[p].name + '\n';
        for (const auto &[index, validity] : m_members[g]) {
            fact(index);
            if (validity != 100)
                buf += " : " + QByteArray::number(validity);
            buf += '\n';
            flush(out, buf);
        }
    }
    if (!m_ungrouped.empty()) {
        buf += "\nВысказывания:\n";
        for (int index : m_ungrouped) {
            fact(index);
            buf += '\n';
            flush(out, buf);
        }
    }
    buf += '\n';
    writeRules(buf);
    flush(out, buf, true);
}

bool Generator::run(QFile &out, QString *error)
{
    if (m_o.terms < 2 || m_o.terms > 2000000) {
        *error = QStringLiteral("--terms must be between 2 and 2000000");
        return false;
    }
    makeTypes();
    makeConstants();
    computeFits();
    makePredicates();
    if (!makeProps(error))
        return false;
    write(out);
    qint64 memberships = 0;
    for (const auto &g : m_members)
        memberships += qint64(g.size());
    for (int t : m_types)
        memberships += qint64(m_terms[t].parents.size());
    QTextStream err(stderr);
    err << "sema-gen: " << m_terms.size() << " terms (" << m_types.size() << " type-terms, "
        << (m_levels.size() - 1) << " levels), " << m_preds.size() << " predicates, "
        << m_props.size() << " props + " << m_classRows / 2
        << " classification edges = " << m_o.propRows << " Props rows, " << m_members.size()
        << " groups, " << memberships << " memberships, " << m_o.rules << " rules\n";
    return true;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("sema-gen"));
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Writes a large synthetic Sema model in the text notation (docs/notation.md)."));
    p.addHelpOption();
    auto opt = [&](const char *name, const char *help, const char *def) {
        p.addOption({QString::fromLatin1(name), QString::fromUtf8(help), QStringLiteral("N"),
                     QString::fromLatin1(def)});
    };
    opt("terms", "Terms in the model, the root Терм included (default 100000).", "100000");
    opt("prop-rows",
        "Rows of the Props table, one per slot, classification included (default 10 × terms).",
        "-1");
    opt("types", "Type-terms (default about 1.3 × √terms).", "-1");
    opt("depth", "Levels of type-terms below the root (default 6).", "6");
    opt("predicates", "Predicates besides ЭТО (default terms/500 within 20..300).", "-1");
    opt("groups", "Groups of props (default 5).", "5");
    opt("rules", "Rules (default 50).", "50");
    opt("seed", "Seed of the pseudo-random numbers (default 1).", "1");
    p.addOption({{QStringLiteral("o"), QStringLiteral("out")},
                 QStringLiteral("Write to FILE instead of stdout."),
                 QStringLiteral("FILE")});
    p.process(app);

    Options o;
    bool ok = true;
    auto num = [&](const char *name) {
        bool good = false;
        const qint64 v = p.value(QString::fromLatin1(name)).toLongLong(&good);
        ok = ok && good;
        return v;
    };
    o.terms = num("terms");
    o.propRows = num("prop-rows");
    o.types = int(num("types"));
    o.depth = int(num("depth"));
    o.predicates = int(num("predicates"));
    o.groups = int(num("groups"));
    o.rules = int(num("rules"));
    o.seed = quint64(num("seed"));
    if (!ok || o.depth < 1 || o.depth > 20 || o.groups < 1 || o.rules < 0) {
        std::fprintf(stderr, "sema-gen: bad option value (see --help)\n");
        return 2;
    }
    if (o.propRows < 0)
        o.propRows = 10 * o.terms;

    QFile out;
    if (p.isSet(QStringLiteral("out"))) {
        out.setFileName(p.value(QStringLiteral("out")));
        if (!out.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
            std::fprintf(stderr, "sema-gen: %s\n", qPrintable(out.errorString()));
            return 2;
        }
    } else if (!out.open(stdout, QIODevice::WriteOnly)) {
        std::fprintf(stderr, "sema-gen: cannot write to stdout\n");
        return 2;
    }
    Generator g(o);
    QString error;
    if (!g.run(out, &error)) {
        std::fprintf(stderr, "sema-gen: %s\n", qPrintable(error));
        return 1;
    }
    out.flush();
    if (out.error() != QFileDevice::NoError) {
        std::fprintf(stderr, "sema-gen: %s\n", qPrintable(out.errorString()));
        return 2;
    }
    return 0;
}
