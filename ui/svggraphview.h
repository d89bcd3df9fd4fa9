#pragma once

#include "util/result.h"

#include <QByteArray>
#include <QGraphicsView>
#include <QList>
#include <QPair>
#include <QRectF>
#include <QStringList>

class QAction;
class QGraphicsSvgItem;
class QSvgRenderer;

namespace sema::ui {

// A pannable, zoomable view of one SVG picture of a graph, as Graphviz renders
// it: Ctrl+wheel and Ctrl+= / Ctrl+- / Ctrl+0 zoom (0 fits), dragging pans, and
// a click on a node reports the node's id. Shared by the classification graph
// and the plan debugger, which both know their node ids from the DOT they built.
class SvgGraphView final : public QGraphicsView
{
    Q_OBJECT

public:
    explicit SvgGraphView(QWidget *parent = nullptr);
    ~SvgGraphView() override;

    // Shows svg and fits it. nodeIds are the `id`s of the node elements
    // (<g id="...">) that clicks hit-test; ids the SVG lacks are skipped.
    Status setSvg(const QByteArray &svg, const QStringList &nodeIds);
    void clear();
    bool hasGraph() const { return !m_svg.isEmpty(); }
    const QByteArray &svg() const { return m_svg; }

    // A node's rectangle in scene coordinates (empty if unknown), and the node
    // at a viewport position (empty if none).
    QRectF nodeRect(const QString &nodeId) const;
    QString nodeAt(const QPoint &viewportPos) const;

    // The SVG bytes exactly as rendered, and a bitmap scale times the SVG's own
    // size; both replace the file atomically.
    Status exportSvg(const QString &path) const;
    Status exportPng(const QString &path, qreal scale = 2) const;

    // Asks where to export (baseName.svg or .png, in the folder used last) and
    // exports there; a failure is shown in a message box.
    void exportWithDialog(bool png, const QString &baseName);

    qreal zoom() const;
    QAction *zoomInAction() const { return m_zoomIn; }
    QAction *zoomOutAction() const { return m_zoomOut; }
    QAction *fitAction() const { return m_fit; }

public Q_SLOTS:
    void zoomIn();
    void zoomOut();
    // The whole graph in view, never enlarged past 100 %, and kept fitted while
    // the view is resized until the user zooms.
    void fitToView();
    void setZoom(qreal zoom);

Q_SIGNALS:
    void nodeClicked(const QString &nodeId);

protected:
    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    void applyZoom(qreal zoom, bool keepFitted);
    QAction *addZoomAction(const QString &text, const QList<QKeySequence> &keys);

    QSvgRenderer *m_renderer;
    QGraphicsSvgItem *m_item = nullptr;
    QByteArray m_svg;
    QList<QPair<QString, QRectF>> m_nodes; // scene rectangles, in the SVG's order
    QString m_exportDir;
    QPoint m_pressPos;
    bool m_fitted = true;
    QAction *m_zoomIn;
    QAction *m_zoomOut;
    QAction *m_fit;
};

} // namespace sema::ui
