#include "svggraphview.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGraphicsScene>
#include <QGraphicsSvgItem>
#include <QImage>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QSaveFile>
#include <QSvgRenderer>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <functional>

namespace sema::ui {

namespace {

constexpr qreal MinZoom = 0.05;
constexpr qreal MaxZoom = 8;
constexpr qreal ZoomStep = 1.25;
constexpr int FitMargin = 8; // pixels left free around a fitted graph
// The raster paint engine handles at most 32767 pixels a side; stay well inside.
constexpr qreal MaxImageSide = 16384;

Status writeAtomically(const QString &path, const std::function<bool(QIODevice &)> &write)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || !write(file) || !file.commit())
        return Error{SvgGraphView::tr("Could not write %1: %2")
                         .arg(QDir::toNativeSeparators(path), file.errorString())};
    return {};
}

} // namespace

SvgGraphView::SvgGraphView(QWidget *parent)
    : QGraphicsView(parent)
    , m_renderer(new QSvgRenderer(this))
{
    setScene(new QGraphicsScene(this));
    setDragMode(ScrollHandDrag);
    setTransformationAnchor(AnchorViewCenter);
    setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing |
                   QPainter::SmoothPixmapTransform);
    setBackgroundBrush(palette().base());

    m_zoomIn = addZoomAction(tr("Zoom In"),
                             {QKeySequence(Qt::CTRL | Qt::Key_Equal), QKeySequence::ZoomIn});
    m_zoomIn->setIcon(QIcon::fromTheme(QStringLiteral("zoom-in")));
    m_zoomOut = addZoomAction(tr("Zoom Out"), {QKeySequence(Qt::CTRL | Qt::Key_Minus)});
    m_zoomOut->setIcon(QIcon::fromTheme(QStringLiteral("zoom-out")));
    m_fit = addZoomAction(tr("Fit"), {QKeySequence(Qt::CTRL | Qt::Key_0)});
    m_fit->setIcon(QIcon::fromTheme(QStringLiteral("zoom-fit-best")));
    connect(m_zoomIn, &QAction::triggered, this, &SvgGraphView::zoomIn);
    connect(m_zoomOut, &QAction::triggered, this, &SvgGraphView::zoomOut);
    connect(m_fit, &QAction::triggered, this, &SvgGraphView::fitToView);
    clear();
}

SvgGraphView::~SvgGraphView() = default;

QAction *SvgGraphView::addZoomAction(const QString &text, const QList<QKeySequence> &keys)
{
    auto *action = new QAction(text, this);
    action->setShortcuts(keys);
    // Active while the focus is in the view or in a toolbar that shows the action,
    // so two graph views in one window do not fight over the keys.
    action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    action->setToolTip(tr("%1 (%2)").arg(text, keys.first().toString(QKeySequence::NativeText)));
    addAction(action);
    return action;
}

Status SvgGraphView::setSvg(const QByteArray &svg, const QStringList &nodeIds)
{
    if (!m_renderer->load(svg)) {
        clear();
        return Error{tr("The graph's SVG could not be read")};
    }
    m_svg = svg;
    // A new item per picture: QGraphicsSvgItem reads the renderer's size only
    // when it is given the renderer.
    delete m_item;
    m_item = new QGraphicsSvgItem;
    m_item->setSharedRenderer(m_renderer);
    m_item->setCacheMode(QGraphicsItem::NoCache); // crisp text at every zoom
    scene()->addItem(m_item);
    scene()->setSceneRect(m_item->boundingRect());

    // Element bounds are in SVG user units, under their parents' transforms
    // (Graphviz translates the whole graph); the item maps the viewBox onto its size.
    const QRectF viewBox = m_renderer->viewBoxF();
    const QSizeF size = m_item->boundingRect().size();
    QTransform toScene = QTransform::fromTranslate(-viewBox.x(), -viewBox.y());
    if (!viewBox.isEmpty())
        toScene *=
            QTransform::fromScale(size.width() / viewBox.width(), size.height() / viewBox.height());
    m_nodes.clear();
    for (const QString &id : nodeIds) {
        if (!m_renderer->elementExists(id))
            continue;
        const QRectF bounds =
            m_renderer->transformForElement(id).mapRect(m_renderer->boundsOnElement(id));
        m_nodes.append({id, toScene.mapRect(bounds)});
    }
    for (QAction *action : {m_zoomIn, m_zoomOut, m_fit})
        action->setEnabled(true);
    fitToView();
    return {};
}

void SvgGraphView::clear()
{
    delete m_item;
    m_item = nullptr;
    m_svg.clear();
    m_nodes.clear();
    scene()->setSceneRect(QRectF());
    for (QAction *action : {m_zoomIn, m_zoomOut, m_fit})
        action->setEnabled(false);
    resetTransform();
    m_fitted = true;
}

QRectF SvgGraphView::nodeRect(const QString &nodeId) const
{
    for (const auto &[id, rect] : m_nodes)
        if (id == nodeId)
            return rect;
    return {};
}

QString SvgGraphView::nodeAt(const QPoint &viewportPos) const
{
    const QPointF scenePos = mapToScene(viewportPos);
    // The last drawn is on top.
    for (auto it = m_nodes.crbegin(); it != m_nodes.crend(); ++it)
        if (it->second.contains(scenePos))
            return it->first;
    return {};
}

Status SvgGraphView::exportSvg(const QString &path) const
{
    if (!hasGraph())
        return Error{tr("There is no graph to export")};
    return writeAtomically(path,
                           [&](QIODevice &file) { return file.write(m_svg) == m_svg.size(); });
}

Status SvgGraphView::exportPng(const QString &path, qreal scale) const
{
    if (!hasGraph())
        return Error{tr("There is no graph to export")};
    QSizeF size = QSizeF(m_renderer->defaultSize()) * scale;
    if (size.width() > MaxImageSide || size.height() > MaxImageSide)
        size.scale(MaxImageSide, MaxImageSide, Qt::KeepAspectRatio);
    QImage image(size.toSize(), QImage::Format_ARGB32_Premultiplied);
    if (image.isNull())
        return Error{tr("Not enough memory for a %1×%2 image")
                         .arg(size.toSize().width())
                         .arg(size.toSize().height())};
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing |
                               QPainter::SmoothPixmapTransform);
        m_renderer->render(&painter, QRectF(QPointF(0, 0), image.size()));
    }
    return writeAtomically(path, [&](QIODevice &file) { return image.save(&file, "PNG"); });
}

void SvgGraphView::exportWithDialog(bool png, const QString &baseName)
{
    const QString suffix = png ? QStringLiteral("png") : QStringLiteral("svg");
    // The name without what file systems refuse.
    QString base = baseName;
    for (QChar &c : base)
        if (c.unicode() < 0x20 || QStringLiteral("/\\:*?\"<>|").contains(c))
            c = QLatin1Char('_');
    const QString dir = m_exportDir.isEmpty() ? QDir::homePath() : m_exportDir;
    QString path = QFileDialog::getSaveFileName(
        this, png ? tr("Export Graph as PNG") : tr("Export Graph as SVG"),
        QDir(dir).filePath(base + QLatin1Char('.') + suffix),
        png ? tr("PNG images (*.png)") : tr("SVG images (*.svg)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QLatin1Char('.') + suffix;
    m_exportDir = QFileInfo(path).absolutePath();
    const Status written = png ? exportPng(path) : exportSvg(path);
    if (!written)
        QMessageBox::warning(this, tr("Export Graph"), written.error());
}

qreal SvgGraphView::zoom() const
{
    return transform().m11();
}

void SvgGraphView::zoomIn()
{
    applyZoom(zoom() * ZoomStep, false);
}

void SvgGraphView::zoomOut()
{
    applyZoom(zoom() / ZoomStep, false);
}

void SvgGraphView::setZoom(qreal zoom)
{
    applyZoom(zoom, false);
}

void SvgGraphView::fitToView()
{
    const QRectF rect = sceneRect();
    if (!m_item || rect.isEmpty())
        return;
    const QSizeF room = QSizeF(viewport()->size()) - QSizeF(2 * FitMargin, 2 * FitMargin);
    const qreal fit = std::min(room.width() / rect.width(), room.height() / rect.height());
    // Past 100 % a small graph only gets blurry-big; it is centred instead.
    applyZoom(std::min(fit, qreal(1)), true);
    centerOn(rect.center());
}

void SvgGraphView::applyZoom(qreal zoom, bool keepFitted)
{
    zoom = std::clamp(zoom, MinZoom, MaxZoom);
    setTransform(QTransform::fromScale(zoom, zoom));
    m_fitted = keepFitted;
}

void SvgGraphView::wheelEvent(QWheelEvent *event)
{
    if (!(event->modifiers() & Qt::ControlModifier) || !m_item) {
        QGraphicsView::wheelEvent(event);
        return;
    }
    // One notch (120) zooms by 2^(1/4); the point under the mouse stays put.
    const qreal factor = std::pow(2.0, event->angleDelta().y() / 480.0);
    setTransformationAnchor(AnchorUnderMouse);
    applyZoom(zoom() * factor, false);
    setTransformationAnchor(AnchorViewCenter);
    event->accept();
}

void SvgGraphView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton)
        m_pressPos = event->position().toPoint();
    QGraphicsView::mousePressEvent(event);
}

void SvgGraphView::mouseReleaseEvent(QMouseEvent *event)
{
    QGraphicsView::mouseReleaseEvent(event);
    const QPoint pos = event->position().toPoint();
    // A press and release in one place is a click; anything longer was a pan.
    if (event->button() == Qt::LeftButton &&
        (pos - m_pressPos).manhattanLength() < QApplication::startDragDistance()) {
        const QString id = nodeAt(pos);
        if (!id.isEmpty())
            Q_EMIT nodeClicked(id);
    }
}

void SvgGraphView::mouseMoveEvent(QMouseEvent *event)
{
    QGraphicsView::mouseMoveEvent(event);
    if (event->buttons() == Qt::NoButton && m_item)
        viewport()->setCursor(nodeAt(event->position().toPoint()).isEmpty()
                                  ? Qt::OpenHandCursor
                                  : Qt::PointingHandCursor);
}

void SvgGraphView::resizeEvent(QResizeEvent *event)
{
    QGraphicsView::resizeEvent(event);
    if (m_fitted)
        fitToView();
}

} // namespace sema::ui
