#include "export/plandot.h"

#include "reason/graphplan.h"
#include "reason/planformat.h"
#include "reason/world.h"

#include <QCoreApplication>

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

namespace sema {

using namespace reason;

namespace {

class Tr
{
    Q_DECLARE_TR_FUNCTIONS(PlanGraph)
};

QByteArray attr(const char *name, const QByteArray &value)
{
    return QByteArray(name) + '=' + value;
}

const QByteArray header =
    "  graph [fontname=\"DejaVu Sans\", fontsize=10, nodesep=0.3, ranksep=0.45];\n"
    "  node [fontname=\"DejaVu Sans\", fontsize=10, shape=box, style=rounded];\n"
    "  edge [fontname=\"DejaVu Sans\", fontsize=9, color=\"#4a5a70\"];\n";

} // namespace

PlanGraph planDot(const World &world,
                  const Grounding &g,
                  const Plan &plan,
                  const std::vector<FactId> &goals,
                  const QList<Id> &context)
{
    const PlanPrinter names(world);
    PlanGraph out;
    QByteArray &dot = out.graph.dot;
    dot = "digraph plan {\n  rankdir=TB;\n" + header;
    auto node = [&](const QString &id, const QByteArray &attrs, PlanNode what) {
        // The id reaches the SVG's <g> element, where a view finds the node.
        dot += "  " + dotString(id) + " [id=" + dotString(id) + ", " + attrs + "];\n";
        out.graph.nodeIds << id;
        out.nodes.insert(id, std::move(what));
    };
    auto edge = [&](const QString &from, const QString &to, const QByteArray &attrs = {}) {
        dot += "  " + dotString(from) + " -> " + dotString(to) +
               (attrs.isEmpty() ? QByteArray() : " [" + attrs + "]") + ";\n";
    };
    const int n = static_cast<int>(plan.steps.size());
    for (int i = 0; i < n; ++i) {
        const PlanStep &s = plan.steps[static_cast<std::size_t>(i)];
        node(QStringLiteral("step-%1").arg(i + 1),
             attr("label", dotLabel(QStringLiteral("%1: %2\n").arg(i + 1).arg(names.action(s)) +
                                    Tr::tr("validity %1").arg(s.validity))) +
                 ", style=\"rounded,filled\", fillcolor=\"#fff4d6\"",
             {PlanNode::Kind::Step, s.rule, i + 1, NoFact, s.terms});
    }
    node(QStringLiteral("goal"),
         attr("label", dotLabel(Tr::tr("Goal"))) +
             ", shape=doubleoctagon, style=filled, fillcolor=\"#eaf6e8\"",
         {PlanNode::Kind::Goal, 0, 0, NoFact, {}});
    // Steps in order, whatever the links say.
    for (int i = 1; i <= n; ++i)
        edge(QStringLiteral("step-%1").arg(i),
             i < n ? QStringLiteral("step-%1").arg(i + 1) : QStringLiteral("goal"),
             "style=invis, weight=10");

    // A source of facts: the context group that holds the fact (the last one,
    // which overrides the others), or the context itself for a derived fact.
    auto source = [&](FactId f) {
        const std::optional<Id> group = world.supplier(context, f);
        const QString id =
            group ? QStringLiteral("group-%1").arg(*group) : QStringLiteral("context");
        if (!out.nodes.contains(id)) {
            const QString label = group ? names.names().group(*group) : Tr::tr("Context");
            node(id,
                 attr("label", dotLabel(label)) +
                     ", shape=folder, style=filled, fillcolor=\"#e8eef8\"",
                 {group ? PlanNode::Kind::Group : PlanNode::Kind::Context,
                  group.value_or(0),
                  0,
                  NoFact,
                  {}});
            dot += "  { rank=min; " + dotString(id) + "; }\n";
        }
        return id;
    };

    // Which step (or the context, -1) last made each fact true before step i;
    // the control marks of the list checked just before it. One node per
    // fact and supplier, with an edge to every step that reads it from there.
    std::unordered_map<FactId, int> producer;
    std::map<int, QString> threats; // event -> the first fact node it threatens
    auto link = [&](FactId f, int consumer, const std::vector<PlanFact> &listBefore) {
        if (g.isMap(world.facts(), f))
            return;
        const auto it = producer.find(f);
        const QString from =
            it == producer.end() ? source(f) : QStringLiteral("step-%1").arg(it->second + 1);
        const QString to =
            consumer < n ? QStringLiteral("step-%1").arg(consumer + 1) : QStringLiteral("goal");
        const auto listed = std::find_if(listBefore.begin(), listBefore.end(),
                                         [f](const PlanFact &p) { return p.fact == f; });
        const bool control = listed != listBefore.end() && listed->control;
        const QString factNode = QStringLiteral("fact-%1-%2").arg(from).arg(f);
        if (!out.nodes.contains(factNode)) {
            node(factNode,
                 attr("label", dotLabel(names.fact(f))) +
                     ", shape=box, style=\"filled\", fillcolor=\"#ffffff\", color=\"#8a96a8\", "
                     "fontsize=9",
                 {PlanNode::Kind::Fact, 0, 0, f, {}});
            edge(from, factNode, "arrowhead=none");
        }
        QByteArray attrs;
        if (control) {
            // The flag is the list's, per consumer: the edge carries it.
            attrs = attr("label", dotLabel(QStringLiteral("*"))) +
                    ", color=\"#c0392b\", fontcolor=\"#c0392b\", penwidth=2";
            dot += "  " + dotString(factNode) + " [color=\"#c0392b\", penwidth=2];\n";
            threats.emplace(listed->threat, factNode);
            edge(QStringLiteral("event-%1").arg(listed->threat), factNode,
                 "style=dashed, color=\"#c0392b\", constraint=false");
        }
        edge(factNode, to, attrs);
    };
    for (int i = 0; i <= n; ++i) {
        const std::vector<PlanFact> &before =
            i == 0 ? plan.precondition : plan.steps[static_cast<std::size_t>(i - 1)].facts;
        const std::vector<FactId> &needs =
            i < n ? plan.steps[static_cast<std::size_t>(i)].pre : goals;
        for (FactId f : needs)
            link(f, i, before);
        if (i < n)
            for (FactId f : plan.steps[static_cast<std::size_t>(i)].add)
                producer[f] = i;
    }
    for (const auto &[e, factNode] : threats) {
        const GroundRule &ev = g.events[static_cast<std::size_t>(e)];
        QString label = names.action(ev.rule, ev.binding);
        if (ev.probability >= 0)
            label += QLatin1Char('\n') + Tr::tr("probability %1%").arg(ev.probability);
        node(QStringLiteral("event-%1").arg(e),
             attr("label", dotLabel(label)) +
                 ", shape=diamond, style=filled, fillcolor=\"#fbeaea\", color=\"#c0392b\"",
             {PlanNode::Kind::Event, ev.rule, 0, NoFact, ev.binding});
        // Beside the fact it threatens, not above the whole plan.
        dot += "  { rank=same; " + dotString(QStringLiteral("event-%1").arg(e)) + "; " +
               dotString(factNode) + "; }\n";
    }
    dot += "}\n";
    return out;
}

DotGraph planningGraphDot(const World &world,
                          const Grounding &g,
                          const SearchGraph &sg,
                          const Plan *plan,
                          const PlanningGraphView &view)
{
    const int maxPerLevel = view.maxPerLevel;
    const PlanningGraph &pg = *sg.graph;
    const StripsTask &task = pg.task();
    const PlanPrinter names(world);
    const std::vector<std::vector<int>> none;
    const std::vector<std::vector<int>> &chosen = plan ? pg.plan() : none;
    const int top = plan ? static_cast<int>(chosen.size()) : pg.levelsBuilt();
    const auto T = static_cast<std::size_t>(top);
    auto chosenAt = [&](std::size_t level) {
        return level < chosen.size() ? std::set<int>(chosen[level].begin(), chosen[level].end())
                                     : std::set<int>();
    };

    // Backwards from the goals: the facts and actions that lead to them.
    std::vector<std::vector<int>> facts(T + 1), actions(T);
    std::set<int> wanted(task.goal.begin(), task.goal.end());
    for (int level = top; level >= 0; --level) {
        for (int f : wanted)
            if (pg.factLevel(f) <= level)
                facts[static_cast<std::size_t>(level)].push_back(f);
        if (level == 0)
            break;
        std::set<int> acts, next;
        for (int f : facts[static_cast<std::size_t>(level)]) {
            if (pg.factLevel(f) <= level - 1)
                next.insert(f); // its no-op
            for (int a = 0; a < static_cast<int>(task.actions.size()); ++a)
                if (pg.actionLevel(a) <= level - 1 &&
                    std::binary_search(task.actions[a].add.begin(), task.actions[a].add.end(), f))
                    acts.insert(a);
        }
        for (int a : acts)
            next.insert(task.actions[a].pre.begin(), task.actions[a].pre.end());
        actions[static_cast<std::size_t>(level - 1)].assign(acts.begin(), acts.end());
        wanted = std::move(next);
    }

    // What is drawn: the plan's part first, then the rest up to maxPerLevel.
    const std::set<int> goals(task.goal.begin(), task.goal.end());
    auto keep = [&](std::vector<int> items, const std::set<int> &first) {
        std::stable_partition(items.begin(), items.end(), [&](int x) { return first.contains(x); });
        const std::size_t all = items.size();
        if (static_cast<int>(items.size()) > maxPerLevel)
            items.resize(static_cast<std::size_t>(maxPerLevel));
        return std::pair{std::set<int>(items.begin(), items.end()), all - items.size()};
    };
    std::vector<std::set<int>> factShown(T + 1), actionShown(T), planFacts(T + 1);
    std::vector<std::size_t> factHidden(T + 1), actionHidden(T);
    for (std::size_t l = 0; l <= T; ++l) {
        planFacts[l] = goals;
        if (l < T)
            for (int a : chosenAt(l))
                planFacts[l].insert(task.actions[a].pre.begin(), task.actions[a].pre.end());
        std::tie(factShown[l], factHidden[l]) = keep(facts[l], planFacts[l]);
        if (l < T)
            std::tie(actionShown[l], actionHidden[l]) = keep(actions[l], chosenAt(l));
    }

    auto factLabel = [&](int x) -> QString {
        const FactId f = sg.fact(x);
        QString text = f == NoFact ? Tr::tr("the goal") : names.fact(f);
        if (sg.levels.size() > 1)
            text += QStringLiteral(" ≥ %1").arg(sg.factValidity(x));
        return text;
    };
    auto actionLabel = [&](int a) -> QString {
        const int ga = sg.groundAction[static_cast<std::size_t>(a)];
        if (ga < 0)
            return Tr::tr("goal reached");
        PlanStep s;
        s.rule = g.actions[static_cast<std::size_t>(ga)].rule;
        s.terms = g.actions[static_cast<std::size_t>(ga)].binding;
        return names.action(s);
    };
    auto factId = [](std::size_t l, int f) {
        return QStringLiteral("f-%1-%2").arg(l).arg(f);
    };
    auto actionId = [](std::size_t l, int a) {
        return QStringLiteral("a-%1-%2").arg(l).arg(a);
    };
    auto more = [](const QString &id, std::size_t hidden) -> QByteArray {
        return "    " + dotString(id) + " [shape=plaintext, label=" +
               dotLabel(Tr::tr("… %n more", nullptr, static_cast<int>(hidden))) + "];\n";
    };

    // Per level, how many facts and actions the graph holds in all, and the
    // level the goals first all appear at.
    const int factCount = static_cast<int>(task.facts);
    const int actionCount = static_cast<int>(task.actions.size());
    auto present = [&](std::size_t l, bool actionsToo) {
        int k = 0;
        const int n = actionsToo ? actionCount : factCount;
        for (int x = 0; x < n; ++x)
            k += (actionsToo ? pg.actionLevel(x) : pg.factLevel(x)) <= static_cast<int>(l);
        return k;
    };
    int goalsAppear = -1;
    for (std::size_t l = 0; l <= T && goalsAppear < 0; ++l)
        if (std::all_of(goals.begin(), goals.end(),
                        [&](int f) { return pg.factLevel(f) <= static_cast<int>(l); }))
            goalsAppear = static_cast<int>(l);

    DotGraph out;
    QByteArray &dot = out.dot;
    dot = "digraph planning_graph {\n  rankdir=LR;\n" + header;
    for (std::size_t l = 0; l <= T; ++l) {
        QString label = Tr::tr("Facts, level %1: %2 of %3 shown")
                            .arg(l)
                            .arg(factShown[l].size())
                            .arg(present(l, false));
        QByteArray style;
        if (static_cast<int>(l) == goalsAppear) {
            label += QLatin1Char('\n') + Tr::tr("the goals first appear");
            style = "    color=\"#2e7d32\"; penwidth=2;\n";
        }
        if (static_cast<int>(l) == pg.levelOff()) {
            label += QLatin1Char('\n') + Tr::tr("the graph levels off");
            style += "    style=dashed;\n";
        }
        dot += "  subgraph " + dotString(QStringLiteral("cluster-f-%1").arg(l)) +
               " {\n    label=" + dotLabel(label) + ";\n" + style;
        for (int f : factShown[l]) {
            QByteArray attrs = attr("label", dotLabel(factLabel(f)));
            if (l == T && goals.contains(f))
                attrs += ", style=\"rounded,bold,filled\", fillcolor=\"#eaf6e8\"";
            else if (planFacts[l].contains(f) && plan)
                attrs += ", penwidth=2";
            dot += "    " + dotString(factId(l, f)) + " [id=" + dotString(factId(l, f)) + ", " +
                   attrs + "];\n";
            out.nodeIds << factId(l, f);
        }
        if (factHidden[l])
            dot += more(QStringLiteral("f-%1-more").arg(l), factHidden[l]);
        dot += "  }\n";
        if (l == T)
            break;
        dot += "  subgraph " + dotString(QStringLiteral("cluster-a-%1").arg(l)) + " {\n    label=" +
               dotLabel(Tr::tr("Actions, level %1: %2 of %3 shown")
                            .arg(l)
                            .arg(actionShown[l].size())
                            .arg(present(l, true))) +
               ";\n";
        const std::set<int> inPlan = chosenAt(l);
        for (int a : actionShown[l]) {
            QByteArray attrs = attr("label", dotLabel(actionLabel(a)));
            if (inPlan.contains(a))
                attrs += ", style=\"rounded,bold,filled\", fillcolor=\"#fff4d6\"";
            dot += "    " + dotString(actionId(l, a)) + " [id=" + dotString(actionId(l, a)) + ", " +
                   attrs + "];\n";
            out.nodeIds << actionId(l, a);
        }
        if (actionHidden[l])
            dot += more(QStringLiteral("a-%1-more").arg(l), actionHidden[l]);
        dot += "  }\n";
    }
    // Edges between drawn nodes only: preconditions, effects, and no-ops.
    for (std::size_t l = 0; l < T; ++l) {
        for (int a : actionShown[l]) {
            for (int p : task.actions[a].pre)
                if (factShown[l].contains(p))
                    dot +=
                        "  " + dotString(factId(l, p)) + " -> " + dotString(actionId(l, a)) + ";\n";
            for (int q : task.actions[a].add)
                if (factShown[l + 1].contains(q))
                    dot += "  " + dotString(actionId(l, a)) + " -> " + dotString(factId(l + 1, q)) +
                           ";\n";
        }
        for (int f : factShown[l])
            if (factShown[l + 1].contains(f))
                dot += "  " + dotString(factId(l, f)) + " -> " + dotString(factId(l + 1, f)) +
                       " [style=dotted, arrowhead=none, color=\"#a0a8b4\"];\n";
    }
    if (view.mutexes) {
        // Pairs of drawn nodes that cannot hold (or be done) together at a level.
        int drawn = 0;
        auto mutexEdges = [&](const std::set<int> &shown, auto id, auto mutex) {
            for (auto p = shown.begin(); p != shown.end(); ++p)
                for (auto q = std::next(p); q != shown.end(); ++q)
                    if (drawn < view.maxMutexes && mutex(*p, *q)) {
                        ++drawn;
                        dot += "  " + dotString(id(*p)) + " -> " + dotString(id(*q)) +
                               " [dir=none, style=dashed, color=\"#c0392b\", constraint=false];\n";
                    }
        };
        for (std::size_t l = 0; l <= T; ++l) {
            const int level = static_cast<int>(l);
            mutexEdges(
                factShown[l], [&](int f) { return factId(l, f); },
                [&](int p, int q) { return pg.factsMutex(level, p, q); });
            if (l < T)
                mutexEdges(
                    actionShown[l], [&](int a) { return actionId(l, a); },
                    [&](int a, int b) { return pg.actionsMutex(level, a, b); });
        }
    }
    dot += "}\n";
    return out;
}

} // namespace sema
