#include "classgraph.h"

#include "model/model.h"
#include "svggraphview.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHash>
#include <QLabel>
#include <QMessageBox>
#include <QSet>
#include <QSpinBox>
#include <QStackedWidget>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>

namespace sema::ui {

namespace {

// The look: type-terms are boxes and constants ellipses, in light tints of the
// blue and green of their icons; the centre is amber and bold.
const char *const GraphDefaults =
    "  graph [rankdir=BT, bgcolor=\"white\", pad=0.15, nodesep=0.25, ranksep=0.45];\n"
    "  node [fontname=\"DejaVu Sans\", fontsize=11, fontcolor=\"#1f2933\", style=filled,\n"
    "        penwidth=1, height=0.32, margin=\"0.12,0.04\"];\n"
    "  edge [color=\"#7b8794\", arrowsize=0.7];\n";
const char *const TypeStyle = "shape=box, fillcolor=\"#e6eef8\", color=\"#3465a4\"";
const char *const ConstantStyle = "shape=ellipse, fillcolor=\"#eaf5de\", color=\"#4e9a06\"";
const char *const CenterStyle = "fillcolor=\"#fce8b2\", color=\"#c17d11\", penwidth=2";
const char *const MoreStyle = "shape=box, style=\"rounded,dashed\", color=\"#9aa5b1\", "
                              "fontcolor=\"#52606d\", fontsize=10";

enum class Direction { Up, Down }; // to superclasses, to subclasses

// Walks the classification from the centre one level at a time, both ways,
// reading each term's neighbours from the model once.
class ClassificationWalk final
{
public:
    ClassificationWalk(const Model &model, int maxNodes)
        : m_model(model)
        , m_maxNodes(std::max(1, maxNodes))
    {}

    DotGraph run(const QList<Id> &centers, int depth);

private:
    struct Cut
    {
        Id term;
        Direction direction;
        int count;
    };

    QList<Id> neighbours(Id term, Direction direction); // by value: the cache grows as it is read
    // By value: reading another name may grow m_terms and move what a reference points to.
    QString name(Id term);
    QString description(Id term);
    void addNode(Id term);
    void addEdge(Id child, Id parent);
    QList<Id> expand(const QList<Id> &frontier, Direction direction);
    void linkWithinGraph(const QList<Id> &frontier, Direction direction);
    bool isType(Id term);
    QByteArray toDot(const QSet<Id> &centers, QStringList &nodeIds);

    const Model &m_model;
    const int m_maxNodes;
    QList<Id> m_nodes; // in the order found, which Graphviz keeps within a rank
    QSet<Id> m_inGraph;
    QList<QPair<Id, Id>> m_edges; // subclass → superclass
    QSet<QPair<Id, Id>> m_edgeSet;
    QSet<Id> m_hasChildInGraph;
    QList<Cut> m_cuts;
    QHash<Id, QList<Id>> m_superclasses, m_subclasses;
    QHash<Id, Term> m_terms;
};

QList<Id> ClassificationWalk::neighbours(Id term, Direction direction)
{
    QHash<Id, QList<Id>> &cache = direction == Direction::Up ? m_superclasses : m_subclasses;
    auto it = cache.find(term);
    if (it == cache.end()) {
        QList<Id> ids =
            direction == Direction::Up ? m_model.superclasses(term) : m_model.subclasses(term);
        // By name, so the picture does not depend on the order terms were made
        // in, and the cap keeps the alphabetically first.
        std::sort(ids.begin(), ids.end(),
                  [this](Id a, Id b) { return QString::localeAwareCompare(name(a), name(b)) < 0; });
        it = cache.insert(term, ids);
    }
    return *it;
}

QString ClassificationWalk::name(Id term)
{
    auto it = m_terms.find(term);
    if (it == m_terms.end()) {
        Term row = m_model.term(term).value_or(Term{term, {}, {}, false});
        if (row.name.isEmpty())
            row.name = QLatin1Char('#') + QString::number(term);
        it = m_terms.insert(term, row);
    }
    return it->name;
}

QString ClassificationWalk::description(Id term)
{
    name(term); // reads the row
    return m_terms.value(term).desc;
}

void ClassificationWalk::addNode(Id term)
{
    m_nodes.append(term);
    m_inGraph.insert(term);
}

void ClassificationWalk::addEdge(Id child, Id parent)
{
    if (m_edgeSet.contains({child, parent}))
        return;
    m_edgeSet.insert({child, parent});
    m_edges.append({child, parent});
    m_hasChildInGraph.insert(parent);
}

QList<Id> ClassificationWalk::expand(const QList<Id> &frontier, Direction direction)
{
    QList<Id> next;
    for (Id term : frontier) {
        int cut = 0;
        for (Id other : neighbours(term, direction)) {
            if (!m_inGraph.contains(other)) {
                if (m_nodes.size() >= m_maxNodes) {
                    ++cut;
                    continue;
                }
                addNode(other);
                next.append(other);
            }
            if (direction == Direction::Up)
                addEdge(term, other);
            else
                addEdge(other, term);
        }
        if (cut > 0)
            m_cuts.append({term, direction, cut});
    }
    return next;
}

// The last level is not expanded, but its terms may still be linked to each
// other (A это B, A это C, B это C puts B and C on one level from A).
void ClassificationWalk::linkWithinGraph(const QList<Id> &frontier, Direction direction)
{
    for (Id term : frontier)
        for (Id other : neighbours(term, direction))
            if (m_inGraph.contains(other)) {
                if (direction == Direction::Up)
                    addEdge(term, other);
                else
                    addEdge(other, term);
            }
}

bool ClassificationWalk::isType(Id term)
{
    return m_hasChildInGraph.contains(term) || !neighbours(term, Direction::Down).isEmpty();
}

DotGraph ClassificationWalk::run(const QList<Id> &centers, int depth)
{
    QList<Id> up, down;
    for (Id c : centers)
        if (!m_inGraph.contains(c)) {
            addNode(c);
            up << c;
        }
    down = up;
    for (int level = 0; level < depth; ++level) {
        up = expand(up, Direction::Up);
        down = expand(down, Direction::Down);
    }
    linkWithinGraph(up, Direction::Up);
    linkWithinGraph(down, Direction::Down);

    DotGraph graph;
    graph.dot = toDot(QSet<Id>(centers.cbegin(), centers.cend()), graph.nodeIds);
    return graph;
}

QByteArray ClassificationWalk::toDot(const QSet<Id> &centers, QStringList &nodeIds)
{
    QByteArray dot = "digraph classification {\n";
    dot += GraphDefaults;
    for (Id term : m_nodes) {
        const QString id = termNodeId(term);
        nodeIds.append(id);
        const QByteArray quotedId = dotString(id);
        // The centre's name in bold: an HTML-like label, since a bold fontname
        // reaches the SVG only as a family name that renderers do not resolve.
        const bool center = centers.contains(term);
        const QByteArray label =
            center ? "<<B>" + dotHtml(name(term)) + "</B>>" : dotLabel(name(term));
        dot += "  " + quotedId + " [id=" + quotedId + ", label=" + label + ", ";
        dot += isType(term) ? TypeStyle : ConstantStyle;
        if (center)
            dot += QByteArray(", ") + CenterStyle;
        // Shown as a tooltip where the SVG is opened in a browser.
        if (const QString desc = description(term); !desc.isEmpty())
            dot += ", tooltip=" + dotLabel(desc);
        dot += "];\n";
    }
    for (const auto &[child, parent] : m_edges)
        dot += "  " + dotString(termNodeId(child)) + " -> " + dotString(termNodeId(parent)) + ";\n";
    for (const Cut &cut : m_cuts) {
        const QString id =
            QStringLiteral("more%1%2")
                .arg(cut.direction == Direction::Up ? QLatin1String("up") : QLatin1String("down"))
                .arg(cut.term);
        nodeIds.append(id);
        const QByteArray quotedId = dotString(id);
        dot += "  " + quotedId + " [id=" + quotedId + ", " + MoreStyle +
               ", label=" + dotLabel(ClassGraphWidget::tr("… %n more", nullptr, cut.count)) +
               "];\n";
        const QByteArray termId = dotString(termNodeId(cut.term));
        dot += "  " +
               (cut.direction == Direction::Up ? termId + " -> " + quotedId
                                               : quotedId + " -> " + termId) +
               " [style=dashed];\n";
    }
    dot += "}\n";
    return dot;
}

} // namespace

QString termNodeId(Id term)
{
    return QStringLiteral("term") + QString::number(term);
}

std::optional<Id> termOfNodeId(const QString &nodeId)
{
    if (!nodeId.startsWith(QLatin1String("term")))
        return std::nullopt;
    bool ok = false;
    const Id id = nodeId.mid(4).toLongLong(&ok);
    return ok ? std::optional<Id>(id) : std::nullopt;
}

DotGraph classificationGraph(const Model &model, const QList<Id> &centers, int depth, int maxNodes)
{
    return ClassificationWalk(model, maxNodes).run(centers, std::max(0, depth));
}

QByteArray classificationDot(const Model &model, Id center, int depth, int maxNodes)
{
    return classificationGraph(model, center, depth, maxNodes).dot;
}

// ---------------------------------------------------------------- the dock

ClassGraphWidget::ClassGraphWidget(QWidget *parent)
    : QWidget(parent)
    , m_depth(new QSpinBox)
    , m_pages(new QStackedWidget)
    , m_hint(new QLabel)
    , m_view(new SvgGraphView)
{
    auto *toolbar = new QToolBar(this);
    toolbar->setIconSize(QSize(16, 16));
    auto *depthLabel = new QLabel(tr("Depth:"));
    depthLabel->setBuddy(m_depth);
    depthLabel->setContentsMargins(4, 0, 4, 0);
    m_depth->setRange(1, MaxDepth);
    m_depth->setValue(DefaultDepth);
    m_depth->setToolTip(tr("How many levels of superclasses and subclasses to show"));
    toolbar->addWidget(depthLabel);
    toolbar->addWidget(m_depth);
    toolbar->addSeparator();
    toolbar->addAction(m_view->fitAction());
    toolbar->addAction(m_view->zoomInAction());
    toolbar->addAction(m_view->zoomOutAction());
    toolbar->addSeparator();
    m_exportSvg = toolbar->addAction(tr("Export SVG…"));
    m_exportSvg->setToolTip(tr("Save the graph as an SVG file"));
    m_exportPng = toolbar->addAction(tr("Export PNG…"));
    m_exportPng->setToolTip(tr("Save the graph as a PNG image"));

    m_hint->setAlignment(Qt::AlignCenter);
    m_hint->setWordWrap(true);
    m_hint->setMargin(12);
    m_hint->setForegroundRole(QPalette::PlaceholderText);
    m_pages->addWidget(m_hint);
    m_pages->addWidget(m_view);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(toolbar);
    layout->addWidget(m_pages, 1);

    connect(m_depth, &QSpinBox::valueChanged, this, &ClassGraphWidget::refresh);
    connect(m_exportSvg, &QAction::triggered, this, [this] { exportAs(false); });
    connect(m_exportPng, &QAction::triggered, this, [this] { exportAs(true); });
    connect(m_view, &SvgGraphView::nodeClicked, this, [this](const QString &nodeId) {
        if (const std::optional<Id> id = termOfNodeId(nodeId))
            Q_EMIT termActivated(*id);
    });
    render();
}

ClassGraphWidget::~ClassGraphWidget() = default;

void ClassGraphWidget::setModel(const Model *model)
{
    m_model = model;
    m_terms.clear();
    m_title.clear();
    refresh();
}

int ClassGraphWidget::depth() const
{
    return m_depth->value();
}

void ClassGraphWidget::setDepth(int depth)
{
    m_depth->setValue(depth); // refreshes through valueChanged
}

void ClassGraphWidget::showTerm(Id id)
{
    showTerms(id ? QList<Id>{id} : QList<Id>{}, {});
}

void ClassGraphWidget::showTerms(const QList<Id> &terms, const QString &title)
{
    m_terms = terms;
    m_title = title;
    refresh();
}

void ClassGraphWidget::refresh()
{
    if (!isVisible()) {
        m_stale = true;
        return;
    }
    render();
}

void ClassGraphWidget::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    if (m_stale)
        render();
}

void ClassGraphWidget::render()
{
    m_stale = false;
    // A deleted term keeps its place: undoing the delete shows it again.
    QList<Id> live;
    for (Id t : std::as_const(m_terms))
        if (const std::optional<Term> term = m_model ? m_model->term(t) : std::nullopt;
            term && !term->deleted)
            live << t;
    if (live.isEmpty()) {
        showHint(tr("Select a term, a predicate or a rule to see its place in the "
                    "classification"));
        return;
    }
    const DotGraph graph = classificationGraph(*m_model, live, depth());
    const Result<QByteArray> svg = renderSvg(graph.dot);
    const Status shown = svg ? m_view->setSvg(*svg, graph.nodeIds) : Status(Error{svg.error()});
    if (!shown) {
        showHint(tr("The graph could not be drawn.\n%1").arg(shown.error()));
        return;
    }
    m_pages->setCurrentWidget(m_view);
    m_exportSvg->setEnabled(true);
    m_exportPng->setEnabled(true);
}

void ClassGraphWidget::showHint(const QString &text)
{
    m_view->clear();
    m_hint->setText(text);
    m_pages->setCurrentWidget(m_hint);
    m_exportSvg->setEnabled(false);
    m_exportPng->setEnabled(false);
}

void ClassGraphWidget::exportAs(bool png)
{
    // The term's name as the file name.
    QString base = !m_title.isEmpty()              ? m_title
                   : m_model && !m_terms.isEmpty() ? m_model->termName(m_terms.first())
                                                   : QString();
    if (base.isEmpty())
        base = tr("classification");
    m_view->exportWithDialog(png, base);
}

} // namespace sema::ui
