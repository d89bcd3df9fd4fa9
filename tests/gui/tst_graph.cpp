// The Graph dock over a real model, offscreen: the classification DOT (what it
// holds, depth, the node cap, escaping), Graphviz in-process (real SVG, errors
// for bad DOT), the view (clicks on nodes, zoom, SVG/PNG export) and a screenshot.
#include "classgraph.h"
#include "graphviz/graphviz.h"
#include "model/model.h"
#include "notation/loader.h"
#include "store/database.h"
#include "svggraphview.h"

#include <QApplication>
#include <QImage>
#include <QLabel>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <memory>

using namespace sema;
using namespace sema::ui;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

// The DOT label of a term other than the centre, as classificationDot writes it.
QByteArray labelAttr(const QString &name)
{
    return "label=" + dotLabel(name);
}

// The line of dot that declares the term's node, or empty.
QByteArray nodeLine(const QByteArray &dot, Id term)
{
    const QByteArray start = "  " + dotString(termNodeId(term)) + " [";
    for (const QByteArray &line : dot.split('\n'))
        if (line.startsWith(start))
            return line;
    return {};
}

// Every <text> of an SVG, decoded (Graphviz writes '-' as &#45;).
QStringList svgTexts(const QByteArray &svg)
{
    QStringList texts;
    QXmlStreamReader xml(svg);
    while (!xml.atEnd())
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("text"))
            texts << xml.readElementText(QXmlStreamReader::IncludeChildElements);
    return texts;
}

qsizetype countTermNodes(const QStringList &nodeIds)
{
    return std::count_if(nodeIds.begin(), nodeIds.end(),
                         [](const QString &id) { return termOfNodeId(id).has_value(); });
}

} // namespace

class TestGraph final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();

    void escapesDot();
    void dotHoldsAncestorsOnly();
    void depthLimitsBothWays();
    void severalCentres();
    void edgesGoToSuperclass();
    void typesAndConstantsDiffer();
    void capAddsMoreNode();
    void escapesTermNames();
    void rendersSvgWithIdsAndNames();
    void malformedDotIsAnError();
    void widgetShowsHintWithoutTerm();
    void clickOnNodeActivatesTerm();
    void zooms();
    void exportsSvgAndPng();
    void refreshShowsModelChange();
    void screenshot();

private:
    Id id(const char *name) const;
    void showWidget(ClassGraphWidget &w);

    QTemporaryDir m_dir;
    std::unique_ptr<Database> m_db;
    std::unique_ptr<Model> m_model;
};

void TestGraph::initTestCase()
{
    QVERIFY(m_dir.isValid());
    Result<std::unique_ptr<Database>> db =
        Database::create(m_dir.filePath(QStringLiteral("apartment.db")), QStringLiteral("test"));
    QVERIFY2(db.ok(), qPrintable(db.error()));
    m_db = std::move(db.value());
    m_model = std::make_unique<Model>(*m_db, QStringLiteral("test"));
    const QString data = QStringLiteral(SEMA_PAPER_DATA_DIR);
    for (const char *file :
         {"vocabulary.txt", "classification.txt", "facts.txt", "inheritance_type.txt",
          "action_door_to_position.txt", "event_door_closed.txt", "plan_room_a_to_b.txt"}) {
        Result<notation::LoadReport> r =
            notation::loadFile(*m_model, data + QLatin1Char('/') + QLatin1String(file));
        QVERIFY2(r.ok(), qPrintable(r.error()));
    }
}

Id TestGraph::id(const char *name) const
{
    const std::optional<Id> found = m_model->termId(L(name));
    if (!found)
        qFatal("no term %s in the sample model", name);
    return *found;
}

void TestGraph::showWidget(ClassGraphWidget &w)
{
    w.resize(900, 560);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
}

void TestGraph::escapesDot()
{
    QCOMPARE(dotString(L("a\"b\\c\nd")), QByteArray(R"("a\"b\\c\nd")"));
    QCOMPARE(dotString(L("x\r\ny\tz")), QByteArray(R"("x\ny z")"));
    // Labels decode HTML entities, so '&' is escaped there; '<' and '>' stay literal.
    QCOMPARE(dotLabel(L("<b>R&D</b>")), QByteArray(R"("<b>R&amp;D</b>")"));
    QCOMPARE(dotString(L("R&D")), QByteArray(R"("R&D")"));
    QCOMPARE(dotHtml(L("a \"<b>\" & c\\\nd")),
             QByteArray(R"(a &quot;&lt;b&gt;&quot; &amp; c\<BR/>d)"));
    QCOMPARE(dotLabel(L("Дверь-Х")), QByteArray("\"") + L("Дверь-Х").toUtf8() + '"');
}

void TestGraph::dotHoldsAncestorsOnly()
{
    const QByteArray dot = classificationDot(*m_model, id("Дверь-Х"), ClassGraphWidget::MaxDepth);
    for (const char *ancestor : {"Дверь-Х", "Дверь", "Объект", "Элемент-среды", "Терм"})
        QVERIFY2(!nodeLine(dot, id(ancestor)).isEmpty(), ancestor);
    for (const char *unrelated : {"Шкаф", "Мебель", "Комната", "Помещение", "Открыта"})
        QVERIFY2(nodeLine(dot, id(unrelated)).isEmpty(), unrelated);
    // Names are labels as they are, Cyrillic included; the centre's is bold.
    QVERIFY(nodeLine(dot, id("Объект")).contains(labelAttr(L("Объект"))));
    QVERIFY(nodeLine(dot, id("Дверь-Х"))
                .contains(QByteArray("label=<<B>" + L("Дверь-Х").toUtf8() + "</B>>")));
}

void TestGraph::severalCentres()
{
    // A rule's parameter types in one graph: each centre bold, their shared
    // ancestors once, and a term that is both a centre and an ancestor kept once.
    const QList<Id> centres{id("Дверь"), id("Помещение"), id("Дверь")};
    const QByteArray dot = classificationGraph(*m_model, centres, 1).dot;
    for (const char *centre : {"Дверь", "Помещение"})
        QVERIFY2(nodeLine(dot, id(centre)).contains(QByteArray("<<B>")), centre);
    QVERIFY(!nodeLine(dot, id("Дверь-Х")).isEmpty()); // below Дверь
    QVERIFY(!nodeLine(dot, id("Комната")).isEmpty()); // below Помещение
    QVERIFY(!nodeLine(dot, id("Объект")).contains(QByteArray("<<B>")));
    const QByteArray doorNode = '"' + termNodeId(id("Дверь")).toUtf8() + "\" [id=";
    QCOMPARE(dot.count(doorNode), 1);
    // And the widget shows them, rendered.
    ClassGraphWidget w;
    w.setModel(m_model.get());
    showWidget(w);
    w.showTerms(centres, L("Движение"));
    QCOMPARE(w.terms(), centres);
    QVERIFY(w.view()->hasGraph());
}

void TestGraph::depthLimitsBothWays()
{
    const Id wardrobe = id("Шкаф-Платяной"), furniture = id("Мебель");
    QByteArray dot = classificationDot(*m_model, wardrobe, 1);
    QVERIFY(!nodeLine(dot, id("Шкаф")).isEmpty());
    QVERIFY(nodeLine(dot, id("Мебель")).isEmpty());
    dot = classificationDot(*m_model, wardrobe, 2);
    QVERIFY(!nodeLine(dot, id("Мебель")).isEmpty());
    QVERIFY(nodeLine(dot, id("Препятствие")).isEmpty());

    dot = classificationDot(*m_model, furniture, 1);
    QVERIFY(!nodeLine(dot, id("Шкаф")).isEmpty());
    QVERIFY(!nodeLine(dot, id("Препятствие")).isEmpty());
    QVERIFY(nodeLine(dot, id("Шкаф-Платяной")).isEmpty());
    QVERIFY(nodeLine(dot, id("Объект")).isEmpty());
    dot = classificationDot(*m_model, furniture, 2);
    QVERIFY(!nodeLine(dot, id("Шкаф-Платяной")).isEmpty());
    QVERIFY(!nodeLine(dot, id("Объект")).isEmpty());
}

void TestGraph::edgesGoToSuperclass()
{
    const QByteArray dot = classificationDot(*m_model, id("Шкаф"), 1);
    const QByteArray edge =
        dotString(termNodeId(id("Шкаф-Платяной"))) + " -> " + dotString(termNodeId(id("Шкаф")));
    QVERIFY2(dot.contains(edge), dot.constData());
    QVERIFY(dot.contains("rankdir=BT"));
    // The centre is the only bold (HTML-like) label.
    QCOMPARE(dot.count("label=<<B>"), 1);
}

void TestGraph::typesAndConstantsDiffer()
{
    const QByteArray dot = classificationDot(*m_model, id("Шкаф"), 1);
    QVERIFY(nodeLine(dot, id("Шкаф")).contains("shape=box"));
    QVERIFY(nodeLine(dot, id("Мебель")).contains("shape=box"));
    QVERIFY(nodeLine(dot, id("Шкаф-Платяной")).contains("shape=ellipse"));
}

void TestGraph::capAddsMoreNode()
{
    const qsizetype children = m_model->subclasses(RootTermId).size();
    QVERIFY(children > 3);
    const DotGraph graph = classificationGraph(*m_model, RootTermId, 1, 3);
    QCOMPARE(countTermNodes(graph.nodeIds), 3);
    QVERIFY(graph.nodeIds.contains(QStringLiteral("moredown1")));
    QVERIFY2(graph.dot.contains(dotLabel(L("… %1 more").arg(children - 2))), graph.dot.constData());

    // Uncapped, every subclass is there and no "more" node.
    const DotGraph all = classificationGraph(*m_model, RootTermId, 1);
    QCOMPARE(countTermNodes(all.nodeIds), children + 1);
    QCOMPARE(all.nodeIds.size(), children + 1);

    const Result<QByteArray> svg = renderSvg(graph.dot);
    QVERIFY2(svg.ok(), qPrintable(svg.error()));
    QVERIFY(svg->contains("id=\"moredown1\""));
}

void TestGraph::escapesTermNames()
{
    QTemporaryDir dir;
    Result<std::unique_ptr<Database>> db =
        Database::create(dir.filePath(QStringLiteral("odd.db")), QStringLiteral("test"));
    QVERIFY2(db.ok(), qPrintable(db.error()));
    Model model(*db.value(), QStringLiteral("test"));
    const QString name = L(R"(Say "hi" \ <b>bold</b> & co)");
    Result<Edit> created = model.createTerm(name, L("first line\nsecond line"));
    QVERIFY2(created.ok(), qPrintable(created.error()));
    Result<Edit> linked = model.addSuperclass(created->id, RootTermId);
    QVERIFY2(linked.ok(), qPrintable(linked.error()));

    // As a neighbour of the centre: a quoted label; as the centre: HTML-like, bold.
    const QByteArray aroundRoot = classificationDot(model, RootTermId, 1);
    QVERIFY2(aroundRoot.contains(QByteArray(R"(label="Say \"hi\" \\ <b>bold</b> &amp; co")")),
             aroundRoot.constData());
    QVERIFY(aroundRoot.contains(QByteArray(R"(tooltip="first line\nsecond line")")));
    const QByteArray centred = classificationDot(model, created->id, 1);
    QVERIFY2(centred.contains(QByteArray(
                 R"(label=<<B>Say &quot;hi&quot; \ &lt;b&gt;bold&lt;/b&gt; &amp; co</B>>)")),
             centred.constData());

    for (const QByteArray &dot : {aroundRoot, centred}) {
        const Result<QByteArray> svg = renderSvg(dot);
        QVERIFY2(svg.ok(), qPrintable(svg.error()));
        QVERIFY(svgTexts(*svg).contains(name));
        QVERIFY(!svg->contains("<b>"));
        QVERIFY(QSvgRenderer(*svg).isValid());
    }
}

void TestGraph::rendersSvgWithIdsAndNames()
{
    const DotGraph graph = classificationGraph(*m_model, id("Дверь-Х"), 2);
    const Result<QByteArray> svg = renderSvg(graph.dot);
    QVERIFY2(svg.ok(), qPrintable(svg.error()));
    QVERIFY(svg->contains("<svg"));
    for (const QString &nodeId : graph.nodeIds)
        QVERIFY2(svg->contains(QByteArray("<g id=\"" + nodeId.toUtf8() + "\" class=\"node\"")),
                 qPrintable(nodeId));
    const QStringList texts = svgTexts(*svg);
    QVERIFY2(texts.contains(L("Дверь-Х")), qPrintable(texts.join(QLatin1Char(','))));
    QVERIFY(texts.contains(L("Объект")));
    QCOMPARE(svg->count("font-weight=\"bold\""), 1); // the centre
    QVERIFY(QSvgRenderer(*svg).isValid());
}

void TestGraph::malformedDotIsAnError()
{
    Result<QByteArray> svg = renderSvg("digraph { a -> ; }");
    QVERIFY(!svg.ok());
    QVERIFY2(svg.error().contains(QLatin1String("syntax error")), qPrintable(svg.error()));
    QVERIFY(!renderSvg("").ok());
    QVERIFY(!renderSvg("this is not dot").ok());
    // Graphviz's parser recovers: the next good graph renders.
    svg = renderSvg("digraph { a -> b }");
    QVERIFY2(svg.ok(), qPrintable(svg.error()));
}

void TestGraph::widgetShowsHintWithoutTerm()
{
    ClassGraphWidget w;
    showWidget(w);
    auto *pages = w.findChild<QStackedWidget *>();
    QVERIFY(pages);
    auto *hint = qobject_cast<QLabel *>(pages->currentWidget());
    QVERIFY(hint);
    QVERIFY(hint->text().contains(QLatin1String("Select a term")));
    w.setModel(m_model.get());
    w.showTerm(id("Шкаф"));
    QCOMPARE(pages->currentWidget(), w.view());
    w.showTerm(0);
    QCOMPARE(pages->currentWidget(), hint);
    QVERIFY(!w.view()->hasGraph());
}

void TestGraph::clickOnNodeActivatesTerm()
{
    ClassGraphWidget w;
    w.setModel(m_model.get());
    w.showTerm(id("Шкаф")); // hidden: rendered when shown
    QVERIFY(!w.view()->hasGraph());
    showWidget(w);
    SvgGraphView *view = w.view();
    QVERIFY(view->hasGraph());

    const Id furniture = id("Мебель");
    const QRectF rect = view->nodeRect(termNodeId(furniture));
    QVERIFY(!rect.isEmpty());
    const QPoint centre = view->mapFromScene(rect.center());
    QCOMPARE(view->nodeAt(centre), termNodeId(furniture));
    // The mapped rectangle is where the node is drawn: its left part, clear of
    // the text, has the type-term fill.
    const QImage shot = view->viewport()->grab().toImage();
    const QPoint inside =
        view->mapFromScene(QPointF(rect.left() + rect.width() * 0.08, rect.center().y()));
    QCOMPARE(shot.pixelColor(inside * shot.devicePixelRatio()).name(), QStringLiteral("#e6eef8"));

    QSignalSpy activated(&w, &ClassGraphWidget::termActivated);
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, centre);
    QCOMPARE(activated.count(), 1);
    QCOMPARE(activated.at(0).at(0).value<Id>(), furniture);

    // Outside every node nothing is activated.
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, QPoint(2, 2));
    QCOMPARE(activated.count(), 1);
}

void TestGraph::zooms()
{
    ClassGraphWidget w;
    w.setModel(m_model.get());
    w.showTerm(id("Мебель"));
    showWidget(w);
    SvgGraphView *view = w.view();
    const qreal fitted = view->zoom();
    QVERIFY(fitted > 0 && fitted <= 1);
    view->zoomIn();
    QVERIFY(view->zoom() > fitted);
    view->fitToView();
    QCOMPARE(view->zoom(), fitted);

    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    view->setFocus();
    QTest::keyClick(view, Qt::Key_Equal, Qt::ControlModifier);
    QVERIFY(view->zoom() > fitted);
    QTest::keyClick(view, Qt::Key_0, Qt::ControlModifier);
    QCOMPARE(view->zoom(), fitted);
    QTest::keyClick(view, Qt::Key_Minus, Qt::ControlModifier);
    QVERIFY(view->zoom() < fitted);
}

void TestGraph::exportsSvgAndPng()
{
    ClassGraphWidget w;
    w.setModel(m_model.get());
    w.showTerm(id("Шкаф"));
    showWidget(w);
    const QString svgPath = m_dir.filePath(QStringLiteral("graph.svg"));
    const QString pngPath = m_dir.filePath(QStringLiteral("graph.png"));
    Status s = w.view()->exportSvg(svgPath);
    QVERIFY2(s.ok(), qPrintable(s.error()));
    QSvgRenderer svg(svgPath);
    QVERIFY(svg.isValid());
    s = w.view()->exportPng(pngPath);
    QVERIFY2(s.ok(), qPrintable(s.error()));
    const QImage png(pngPath);
    QVERIFY(!png.isNull());
    QCOMPARE(png.size(), svg.defaultSize() * 2);

    QVERIFY(!w.view()->exportSvg(m_dir.filePath(QStringLiteral("no/such/dir/g.svg"))).ok());
    SvgGraphView empty;
    QVERIFY(!empty.exportPng(pngPath).ok());
}

void TestGraph::refreshShowsModelChange()
{
    ClassGraphWidget w;
    w.setModel(m_model.get());
    w.showTerm(id("Шкаф"));
    showWidget(w);
    Result<Edit> created = m_model->createTerm(L("Шкаф-Кухонный"));
    QVERIFY2(created.ok(), qPrintable(created.error()));
    Result<Edit> linked = m_model->addSuperclass(created->id, id("Шкаф"));
    QVERIFY2(linked.ok(), qPrintable(linked.error()));
    QVERIFY(!w.view()->svg().contains(termNodeId(created->id).toUtf8()));
    w.refresh();
    QVERIFY(w.view()->svg().contains(termNodeId(created->id).toUtf8()));
    // Leave the sample as it was for the screenshot.
    QVERIFY(m_model->undo(*linked).ok());
    QVERIFY(m_model->undo(*created).ok());
}

void TestGraph::screenshot()
{
    ClassGraphWidget w;
    w.setModel(m_model.get());
    w.showTerm(id("Мебель"));
    showWidget(w);
    QApplication::processEvents();
    const QString file = QStringLiteral(SEMA_SCREENSHOT_DIR "/classgraph.png");
    QVERIFY2(w.grab().save(file), qPrintable(file));
    qInfo("screenshot: %s", qPrintable(file));

    // A wide graph past the cap, fitted: the "more" nodes and a zoom below 100 %.
    SvgGraphView view;
    view.resize(900, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const DotGraph capped = classificationGraph(*m_model, RootTermId, 2, 24);
    const Result<QByteArray> svg = renderSvg(capped.dot);
    QVERIFY2(svg.ok(), qPrintable(svg.error()));
    QVERIFY(view.setSvg(*svg, capped.nodeIds).ok());
    QVERIFY(view.zoom() < 1);
    const QString cappedFile = QStringLiteral(SEMA_SCREENSHOT_DIR "/classgraph_capped.png");
    QVERIFY2(view.grab().save(cappedFile), qPrintable(cappedFile));
    qInfo("screenshot: %s", qPrintable(cappedFile));
}

QTEST_MAIN(TestGraph)
#include "tst_graph.moc"
