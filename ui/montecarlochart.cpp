#include "montecarlochart.h"

#include "simulationmodels.h"

#include <QEvent>
#include <QPainter>

#include <algorithm>

namespace sema::ui {

using sim::Kind;

namespace {

QColor notReachedColor()
{
    return {0xef, 0x8f, 0x1f};
}

QColor limitColor()
{
    return {0x8d, 0x6e, 0x63};
}

} // namespace

MonteCarloChart::MonteCarloChart(QWidget *parent)
    : QWidget(parent)
{
    setBackgroundRole(QPalette::Base);
    setAutoFillBackground(true);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

void MonteCarloChart::setStats(std::optional<sim::Stats> stats)
{
    m_stats = std::move(stats);
    updateGeometry();
    update();
}

QString MonteCarloChart::headline() const
{
    if (!m_stats)
        return {};
    return tr("Success rate %1% (%2 of %3 runs)")
        .arg(100.0 * m_stats->successRate(), 0, 'f', 1)
        .arg(m_stats->reached)
        .arg(m_stats->runs);
}

QSize MonteCarloChart::sizeHint() const
{
    const int line = fontMetrics().height();
    const int facts = m_stats ? int(std::min<qsizetype>(m_stats->failures.size(), MaxFacts)) : 0;
    return {520, line * 10 + facts * (line + 10) + 16};
}

QSize MonteCarloChart::minimumSizeHint() const
{
    return {320, fontMetrics().height() * 6};
}

void MonteCarloChart::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange || event->type() == QEvent::FontChange) {
        updateGeometry();
        update();
    }
    QWidget::changeEvent(event);
}

void MonteCarloChart::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette pal = palette();
    const QFontMetrics fm = fontMetrics();
    const int line = fm.height();
    const qreal margin = 10;
    const qreal w = width() - 2 * margin;
    if (!m_stats) {
        p.setPen(pal.color(QPalette::PlaceholderText));
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("Monte Carlo: run the plan from many seeds to see how often it reaches "
                      "the goal, and which facts make it fail"));
        return;
    }
    const sim::Stats &s = *m_stats;
    qreal y = margin;

    // The headline, big.
    QFont big = font();
    big.setBold(true);
    big.setPointSizeF(font().pointSizeF() * 1.3);
    p.setFont(big);
    p.setPen(pal.color(QPalette::Text));
    const int bigLine = QFontMetrics(big).height();
    p.drawText(QRectF(margin, y, w, bigLine), Qt::AlignLeft | Qt::AlignVCenter, headline());
    y += bigLine + 2;
    p.setFont(font());
    p.setPen(pal.color(QPalette::PlaceholderText));
    p.drawText(QRectF(margin, y, w, line), Qt::AlignLeft | Qt::AlignVCenter,
               fm.elidedText(s.task, Qt::ElideRight, int(w)));
    y += line + 6;

    // One bar for all runs: reached, not reached, no plan, replan limit.
    struct Part
    {
        int count;
        QColor color;
        QString name;
    };
    const Part parts[] = {
        {s.reached, sim::kindColor(Kind::Reached), tr("reached")},
        {s.notReached(), notReachedColor(), tr("not reached")},
        {s.noPlan, sim::kindColor(Kind::NoPlan), tr("no plan")},
        {s.replanLimit, limitColor(), tr("replan limit")},
    };
    const qreal barH = line + 10;
    qreal x = margin;
    p.setPen(Qt::NoPen);
    p.setBrush(pal.color(QPalette::AlternateBase));
    p.drawRoundedRect(QRectF(margin, y, w, barH), 4, 4);
    for (const Part &part : parts) {
        if (part.count <= 0 || s.runs <= 0)
            continue;
        const qreal pw = w * part.count / s.runs;
        const QRectF r(x, y, pw, barH);
        p.setPen(Qt::NoPen);
        p.setBrush(part.color);
        p.drawRect(r);
        const QString n = QString::number(part.count);
        if (fm.horizontalAdvance(n) + 6 < pw) {
            p.setPen(Qt::white);
            p.drawText(r, Qt::AlignCenter, n);
        }
        x += pw;
    }
    y += barH + 4;
    // The legend says what each colour counts, the small ones too.
    x = margin;
    for (const Part &part : parts) {
        const QString label = QStringLiteral("%1 %2").arg(part.name).arg(part.count);
        p.setPen(Qt::NoPen);
        p.setBrush(part.color);
        p.drawRect(QRectF(x, y + (line - 10) / 2.0, 10, 10));
        p.setPen(pal.color(QPalette::Text));
        p.drawText(QRectF(x + 14, y, fm.horizontalAdvance(label) + 2, line), Qt::AlignVCenter,
                   label);
        x += 14 + fm.horizontalAdvance(label) + 18;
    }
    y += line + 8;

    QString means = tr("Mean steps %1, mean replans %2; seeds %3–%4; %5 ms")
                        .arg(s.meanSteps, 0, 'f', 2)
                        .arg(s.meanReplans, 0, 'f', 2)
                        .arg(s.firstSeed)
                        .arg(s.firstSeed + quint64(std::max(s.runs, 1)) - 1)
                        .arg(s.milliseconds);
    if (s.cancelled)
        means += QLatin1String("  ") +
                 tr("(cancelled after %1 of %2 runs)").arg(s.runs).arg(s.requested);
    p.setPen(pal.color(QPalette::Text));
    p.drawText(QRectF(margin, y, w, line), Qt::AlignLeft | Qt::AlignVCenter, means);
    y += line + 12;

    QFont bold = font();
    bold.setBold(true);
    p.setFont(bold);
    p.drawText(QRectF(margin, y, w, line), Qt::AlignLeft | Qt::AlignVCenter,
               s.failures.isEmpty() ? tr("No fact was ever found false.")
                                    : tr("Facts that most often caused a failure"));
    p.setFont(font());
    y += line + 6;
    if (s.failures.isEmpty())
        return;
    // Fact names on the left, as wide as the longest needs up to 45%; bars in the rest.
    int most = 1;
    qreal nameW = 0;
    const qsizetype shown = std::min<qsizetype>(s.failures.size(), MaxFacts);
    for (qsizetype i = 0; i < shown; ++i) {
        most = std::max(most, s.failures[i].failures);
        nameW = std::max<qreal>(nameW, fm.horizontalAdvance(s.failures[i].text));
    }
    nameW = std::min(nameW + 8, w * 0.45);
    const qreal barLeft = margin + nameW;
    const qreal barMax = w - nameW;
    for (qsizetype i = 0; i < shown; ++i) {
        const sim::FailureRow &f = s.failures[i];
        const qreal h = line + 6;
        p.setPen(pal.color(QPalette::Text));
        p.drawText(QRectF(margin, y, nameW - 8, h), Qt::AlignVCenter | Qt::AlignRight,
                   fm.elidedText(f.text, Qt::ElideMiddle, int(nameW - 8)));
        const QString numbers =
            tr("%1 failure(s) in %2 run(s), %3 not reached; validity %4")
                .arg(f.failures)
                .arg(f.runs)
                .arg(f.unreached)
                .arg(f.validity > 0 ? QString::number(f.validity) : tr("false"));
        const qreal bw = std::max<qreal>(4, barMax * f.failures / most);
        const QRectF bar(barLeft, y + 2, bw, h - 4);
        p.setPen(Qt::NoPen);
        // Full red when the fact cost some run the goal; pale when every run
        // that met it still arrived.
        const bool costly = f.unreached > 0;
        p.setBrush(costly ? sim::kindColor(Kind::Failure) : QColor(0xf6, 0xb8, 0xb8));
        p.drawRoundedRect(bar, 3, 3);
        // The numbers inside the bar when they fit, after it otherwise.
        const qreal tw = fm.horizontalAdvance(numbers) + 12;
        if (tw <= bw) {
            p.setPen(costly ? QColor(Qt::white) : QColor(0x5a, 0x10, 0x10));
            p.drawText(bar.adjusted(6, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft, numbers);
        } else {
            p.setPen(pal.color(QPalette::Text));
            p.drawText(QRectF(bar.right() + 6, y, w + margin - bar.right() - 6, h),
                       Qt::AlignVCenter | Qt::AlignLeft,
                       fm.elidedText(numbers, Qt::ElideRight, int(w + margin - bar.right() - 6)));
        }
        y += h + 4;
    }
    if (s.failures.size() > shown) {
        p.setPen(pal.color(QPalette::PlaceholderText));
        p.drawText(QRectF(margin, y, w, line), Qt::AlignLeft | Qt::AlignVCenter,
                   tr("… and %1 more (Copy Report has them all)").arg(s.failures.size() - shown));
    }
}

} // namespace sema::ui
