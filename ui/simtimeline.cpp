#include "simtimeline.h"

#include "simulationmodels.h"

#include <QEvent>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>

#include <algorithm>

namespace sema::ui {

using sim::Entry;
using sim::Kind;

namespace {

// Sizes from the font, so the drawing grows with the user's font.
struct Metrics
{
    qreal em, marker, bar, lane, axis, pad;
    explicit Metrics(const QFontMetrics &fm)
        : em(fm.height())
        , marker(std::max<qreal>(14, fm.height()))
        , bar(fm.height() + 4)
        , lane(marker + bar + 16)
        , axis(fm.height() + 10)
        , pad(6)
    {}
};

} // namespace

SimTimeline::SimTimeline(QWidget *parent)
    : QWidget(parent)
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setBackgroundRole(QPalette::Base);
    setAutoFillBackground(true);
}

void SimTimeline::setRun(std::shared_ptr<const sim::Run> run)
{
    m_run = std::move(run);
    m_cursor = -1;
    layoutRun();
    updateGeometry();
    update();
}

void SimTimeline::setCursor(int entry)
{
    if (entry == m_cursor)
        return;
    m_cursor = entry;
    update();
}

int SimTimeline::laneOf(int entry) const
{
    if (!m_run || entry < 0 || entry >= m_run->entries.size())
        return -1;
    return std::max(m_run->entries[entry].plan, 1) - 1;
}

int SimTimeline::columnOf(int entry) const
{
    return entry >= 0 && entry < m_columnOf.size() ? m_columnOf[entry] : -1;
}

QRectF SimTimeline::markerRect(int entry) const
{
    return entry >= 0 && entry < m_markers.size() ? m_markers[entry] : QRectF();
}

QPoint SimTimeline::entryPoint(int entry) const
{
    const QRectF marker = markerRect(entry);
    if (!marker.isNull())
        return marker.center().toPoint();
    const int c = columnOf(entry);
    if (c < 0)
        return {};
    const Column &col = m_columns[c];
    return QPointF(col.x + col.width / 2, laneTop(laneOf(entry)) + Metrics(fontMetrics()).lane / 2)
        .toPoint();
}

qreal SimTimeline::laneTop(int lane) const
{
    const Metrics m(fontMetrics());
    return m.axis + lane * m.lane;
}

int SimTimeline::naturalWidth() const
{
    const Metrics m(fontMetrics());
    qreal w = m_labelWidth;
    for (const Column &c : m_columns)
        w += std::max<qreal>(m.marker + 14, 10 + qsizetype(c.marked.size()) * (m.marker + 4));
    return int(w + m.pad);
}

QSize SimTimeline::sizeHint() const
{
    const Metrics m(fontMetrics());
    const int lanes = std::max(laneCount(), 1);
    return {std::max(naturalWidth(), 300), int(m.axis + lanes * m.lane + m.pad)};
}

// The markers' room: narrower, a scroll area around it scrolls.
QSize SimTimeline::minimumSizeHint() const
{
    return {naturalWidth(), sizeHint().height()};
}

void SimTimeline::layoutRun()
{
    m_columns.clear();
    m_columnOf.clear();
    m_markers.clear();
    m_bars.clear();
    if (!m_run)
        return;
    const Metrics m(fontMetrics());
    const QFontMetrics fm = fontMetrics();
    m_labelWidth = fm.horizontalAdvance(tr("Step")) + 2 * m.pad;
    for (int p = 1; p <= m_run->plans.size(); ++p)
        m_labelWidth =
            std::max<qreal>(m_labelWidth, fm.horizontalAdvance(tr("Plan %1").arg(p)) + 2 * m.pad);

    const int n = int(m_run->entries.size());
    m_columnOf.resize(n);
    m_markers.resize(n);
    for (int i = 0; i < n;) {
        Column c;
        c.first = i;
        c.last = sim::momentEnd(*m_run, i);
        c.plan = std::max(m_run->entries[i].plan, 1);
        c.runStep = m_run->entries[i].runStep;
        for (int j = c.first; j <= c.last; ++j) {
            m_columnOf[j] = int(m_columns.size());
            if (sim::isMarked(m_run->entries[j].kind))
                c.marked.append(j);
        }
        m_columns.append(c);
        i = c.last + 1;
    }
    // Widths: room for the markers; the columns share what the widget has
    // beyond that, up to a limit, so a short run is not a cramped corner.
    QList<qreal> widths;
    qreal natural = 0;
    for (const Column &c : m_columns) {
        widths.append(
            std::max<qreal>(m.marker + 14, 10 + qsizetype(c.marked.size()) * (m.marker + 4)));
        natural += widths.back();
    }
    const qreal room = width() - m_labelWidth - m.pad;
    const qreal scale = natural > 0 && room > natural ? std::min(room / natural, 2.0) : 1.0;
    qreal x = m_labelWidth;
    for (int i = 0; i < m_columns.size(); ++i) {
        m_columns[i].x = x;
        m_columns[i].width = widths[i] * scale;
        x += m_columns[i].width;
    }
    for (const Column &c : m_columns) {
        const qreal top = laneTop(c.plan - 1) + 4;
        const qreal span = qsizetype(c.marked.size()) * (m.marker + 4) - 4;
        qreal mx = c.x + (c.width - span) / 2;
        for (int e : c.marked) {
            m_markers[e] = QRectF(mx, top, m.marker, m.marker);
            mx += m.marker + 4;
        }
    }
    // A bar per step done or interrupted, over its columns (before and during).
    for (int e = 0; e < n; ++e) {
        const Entry &x = m_run->entries[e];
        const bool interrupted = x.kind == Kind::Failure && x.when == monitor::Moment::During;
        if (x.kind != Kind::Step && !interrupted)
            continue;
        int first = m_columnOf[e];
        while (first > 0) {
            const Entry &prev = m_run->entries[m_columns[first - 1].first];
            if (prev.plan != x.plan || prev.step != x.step || prev.runStep != x.runStep ||
                prev.kind == Kind::Plan)
                break;
            --first;
        }
        const Column &a = m_columns[first], &b = m_columns[m_columnOf[e]];
        const qreal top = laneTop(x.plan - 1) + 4 + m.marker + 4;
        m_bars.append({e, QRectF(a.x + 3, top, b.x + b.width - a.x - 6, m.bar), !interrupted,
                       QString::number(x.runStep)});
    }
}

void SimTimeline::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    layoutRun();
}

void SimTimeline::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::FontChange || event->type() == QEvent::LanguageChange) {
        layoutRun();
        updateGeometry();
        update();
    }
    QWidget::changeEvent(event);
}

void SimTimeline::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const Metrics m(fontMetrics());
    const QPalette pal = palette();
    const QColor text = pal.color(QPalette::Text);
    QColor faint = text;
    faint.setAlpha(60);
    if (!m_run || m_columns.isEmpty()) {
        p.setPen(pal.color(QPalette::PlaceholderText));
        p.drawText(rect(), Qt::AlignCenter, tr("Run a simulation to see it along time"));
        return;
    }
    const int lanes = laneCount();
    const qreal right = m_columns.back().x + m_columns.back().width;

    // Lane stripes and labels.
    for (int l = 0; l < std::max(lanes, 1); ++l) {
        const QRectF lane(0, laneTop(l), right, m.lane);
        if (l % 2)
            p.fillRect(lane, pal.color(QPalette::AlternateBase));
        p.setPen(text);
        p.drawText(QRectF(m.pad, lane.top(), m_labelWidth - 2 * m.pad, lane.height()),
                   Qt::AlignVCenter | Qt::AlignLeft, tr("Plan %1").arg(l + 1));
    }
    // The axis: the run's step over the columns of each.
    p.setPen(pal.color(QPalette::PlaceholderText));
    p.drawText(QRectF(m.pad, 0, m_labelWidth - 2 * m.pad, m.axis), Qt::AlignVCenter, tr("Step"));
    for (int i = 0; i < m_columns.size();) {
        int j = i;
        const Entry &e = m_run->entries[m_columns[i].first];
        const bool start = e.kind == Kind::Assumption;
        while (j + 1 < m_columns.size() && !start &&
               m_run->entries[m_columns[j + 1].first].runStep == e.runStep &&
               m_run->entries[m_columns[j + 1].first].kind != Kind::Assumption)
            ++j;
        const QRectF span(m_columns[i].x, 0, m_columns[j].x + m_columns[j].width - m_columns[i].x,
                          m.axis);
        p.setPen(faint);
        p.drawLine(QPointF(span.left(), span.bottom() - 3), QPointF(span.left(), height()));
        p.setPen(pal.color(QPalette::PlaceholderText));
        p.drawText(span, Qt::AlignCenter, start ? tr("start") : QString::number(e.runStep));
        i = j + 1;
    }
    // Lanes: a line from where the plan was handed over to its last moment;
    // a later plan branches off where the one before it failed.
    for (int l = 0; l < lanes; ++l) {
        int first = -1, last = -1;
        for (int c = 0; c < m_columns.size(); ++c)
            if (m_columns[c].plan == l + 1 &&
                m_run->entries[m_columns[c].first].kind != Kind::Assumption) {
                first = first < 0 ? c : first;
                last = c;
            }
        if (first < 0)
            continue;
        const qreal y = laneTop(l) + 4 + m.marker + 4 + m.bar / 2;
        const qreal x0 = m_columns[first].x + m_columns[first].width / 2;
        const qreal x1 = m_columns[last].x + m_columns[last].width / 2;
        p.setPen(QPen(sim::kindColor(Kind::Plan).lighter(130), 2));
        p.drawLine(QPointF(x0, y), QPointF(x1, y));
        const qreal r = m.marker / 2.6;
        sim::paintMarker(p, Kind::Plan, QRectF(x0 - r, y - r, 2 * r, 2 * r));
        if (l == 0)
            continue;
        // From the replan of the plan before (its last marker) to this start.
        int from = -1;
        for (int e = 0; e < m_run->entries.size(); ++e)
            if (m_run->entries[e].plan == l && m_run->entries[e].kind == Kind::Replan)
                from = e;
        if (from < 0)
            continue;
        const QPointF a = markerRect(from).center() + QPointF(0, m.marker / 2);
        const QPointF b(x0 - r, y);
        QPainterPath path(a);
        path.cubicTo(QPointF(a.x(), b.y()), QPointF(a.x(), b.y()), b);
        QPen branch(sim::kindColor(Kind::Replan), 2, Qt::DashLine);
        p.setPen(branch);
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
    }
    // Steps done (filled) and interrupted (dashed red).
    for (const Bar &b : m_bars) {
        const QColor c = b.done ? sim::kindColor(Kind::Step) : sim::kindColor(Kind::Failure);
        // Opaque: the lane's line must not cross the label.
        const QColor fill = b.done ? c.lighter(115) : QColor(0xfd, 0xe2, 0xe2);
        p.setPen(b.done ? QPen(c.darker(120), 1) : QPen(c, 1.5, Qt::DashLine));
        p.setBrush(fill);
        p.drawRoundedRect(b.rect, 4, 4);
        p.setPen(b.done ? Qt::white : c);
        p.drawText(b.rect, Qt::AlignCenter, b.label);
    }
    for (int e = 0; e < m_markers.size(); ++e)
        if (!m_markers[e].isNull())
            sim::paintMarker(p, m_run->entries[e].kind, m_markers[e]);

    // What is ahead of the cursor, faded; the cursor itself.
    const int c = columnOf(m_cursor);
    const qreal cx = c < 0
                         ? m_labelWidth
                         : (markerRect(m_cursor).isNull() ? m_columns[c].x + m_columns[c].width / 2
                                                          : markerRect(m_cursor).center().x());
    const qreal fadeFrom = c < 0 ? m_labelWidth : m_columns[c].x + m_columns[c].width;
    QColor veil = pal.color(QPalette::Base);
    veil.setAlpha(170);
    p.fillRect(QRectF(fadeFrom, m.axis, width() - fadeFrom, height() - m.axis), veil);
    if (c >= 0) {
        const QColor hi = pal.color(QPalette::Highlight);
        p.setPen(QPen(hi, 2));
        p.drawLine(QPointF(cx, m.axis - 2), QPointF(cx, height()));
        QPainterPath tip;
        tip.moveTo(cx - 5, m.axis - 8);
        tip.lineTo(cx + 5, m.axis - 8);
        tip.lineTo(cx, m.axis - 2);
        tip.closeSubpath();
        p.fillPath(tip, hi);
    }
}

int SimTimeline::hitMarker(const QPoint &pos) const
{
    for (int e = 0; e < m_markers.size(); ++e)
        if (!m_markers[e].isNull() && m_markers[e].adjusted(-3, -3, 3, 3).contains(pos))
            return e;
    return -1;
}

void SimTimeline::mousePressEvent(QMouseEvent *event)
{
    if (!m_run || event->button() != Qt::LeftButton)
        return QWidget::mousePressEvent(event);
    if (const int e = hitMarker(event->pos()); e >= 0) {
        Q_EMIT entryClicked(e);
        return;
    }
    const qreal x = event->position().x();
    const int lane = int((event->position().y() - laneTop(0)) / Metrics(fontMetrics()).lane);
    // The moment under the mouse on its lane, or else the column's moment.
    int hit = -1;
    for (const Column &c : m_columns)
        if (x >= c.x && x < c.x + c.width && (hit < 0 || c.plan - 1 == lane))
            hit = c.last;
    if (hit >= 0)
        Q_EMIT entryClicked(hit);
}

QString SimTimeline::toolTipAt(const QPoint &pos) const
{
    if (!m_run)
        return {};
    if (const int e = hitMarker(pos); e >= 0) {
        const Entry &x = m_run->entries[e];
        if (x.kind == Kind::Failure && x.fact >= 0)
            return QStringLiteral("<b>%1</b><br>%2: %3")
                .arg(m_run->factTexts[x.fact].toHtmlEscaped(), x.place.toHtmlEscaped(),
                     x.text.toHtmlEscaped());
        return QStringLiteral("%1: %2").arg(x.place, x.text);
    }
    for (const Bar &b : m_bars)
        if (b.rect.contains(pos)) {
            const Entry &x = m_run->entries[b.entry];
            return QStringLiteral("%1: %2").arg(x.place, x.text);
        }
    if (pos.x() < m_labelWidth && pos.y() >= laneTop(0)) {
        const int lane = int((pos.y() - laneTop(0)) / Metrics(fontMetrics()).lane);
        if (lane >= 0 && lane < m_run->plans.size()) {
            const sim::PlanInfo &plan = m_run->plans[lane];
            QString tip = tr("Plan %1: %2").arg(lane + 1).arg(plan.source);
            for (int i = 0; i < plan.actions.size(); ++i)
                tip += QStringLiteral("\n%1 %2").arg(i + 1).arg(plan.actions[i]);
            return tip;
        }
    }
    return {};
}

bool SimTimeline::event(QEvent *event)
{
    if (event->type() == QEvent::ToolTip) {
        const auto *help = static_cast<QHelpEvent *>(event);
        const QString tip = toolTipAt(help->pos());
        if (tip.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), tip, this);
        return true;
    }
    return QWidget::event(event);
}

} // namespace sema::ui
