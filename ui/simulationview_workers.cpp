// SimulationView's worker threads: a run and a Monte Carlo, each on a thread
// of its own with its own read-only connection, their results posted back.
#include "montecarlochart.h"
#include "simtimeline.h"
#include "simulationmodels.h"
#include "simulationview.h"

#include <QLabel>
#include <QProgressBar>
#include <QSpinBox>
#include <QTabWidget>
#include <QTreeView>

#include <algorithm>

namespace sema::ui {

void SimulationView::launchRun(const sim::Request &rq, quint64 seed, int keepCursor)
{
    if (m_runJob != 0)
        cancel(m_runJob);
    m_runRequest = rq;
    m_runJob = m_workers.start(
        QStringLiteral("sema-run"),
        [this, rq, seed, keepCursor](quint64 id, const std::atomic_bool &stop) {
            auto result = std::make_shared<Result<sim::Run>>(sim::simulate(rq, seed, &stop));
            QMetaObject::invokeMethod(
                this, [this, id, result, keepCursor] { onRunFinished(id, *result, keepCursor); },
                Qt::QueuedConnection);
        });
    updateActions();
    updateStatus();
}

void SimulationView::run()
{
    if (!hasRequest())
        return;
    launchRun(request(), quint64(m_seed->value()), FromStart);
}

void SimulationView::onRunFinished(quint64 id, Result<sim::Run> &result, int keepCursor)
{
    m_workers.reap(id);
    if (id != m_runJob) // cancelled or superseded meanwhile
        return;
    m_runJob = 0;
    if (!result) {
        showMessage(tr("The simulation could not run: %1").arg(result.error()), true);
        updateActions();
        updateStatus();
        Q_EMIT runFinished(false);
        return;
    }
    m_run = std::make_shared<const sim::Run>(std::move(result).value());
    if (m_run->warnings.isEmpty())
        m_message->hide();
    else
        showMessage(m_run->warnings.join(QLatin1Char('\n')), false);
    m_cursor = FromStart; // no cursor: setCursor below refreshes every view
    m_trace->setRun(m_run);
    m_traceView->resizeColumnToContents(sim::TraceModel::PlaceColumn);
    m_timeline->setRun(m_run);
    resizeTimeline();
    // A new run is shown from its start: the world drawn (its first moment).
    const int start = m_run->entries.isEmpty() ? -1 : sim::momentEnd(*m_run, 0);
    setCursor(keepCursor == FromStart ? start
                                      : std::min(keepCursor, int(m_run->entries.size()) - 1));
    m_tabs->setCurrentIndex(0);
    updateActions();
    Q_EMIT runFinished(true);
}

void SimulationView::startMonteCarlo()
{
    if (!hasRequest())
        return;
    if (m_monteCarloJob != 0)
        cancel(m_monteCarloJob);
    const sim::Request rq = request();
    const auto first = quint64(m_seed->value());
    const int runs = m_runs->value();
    m_monteCarloJob = m_workers.start(
        QStringLiteral("sema-montecarlo"),
        [this, rq, first, runs](quint64 id, const std::atomic_bool &stop) {
            int lastPercent = -1;
            auto result = std::make_shared<Result<sim::Stats>>(
                sim::monteCarlo(rq, first, runs, &stop, [&](int done, int total) {
                    const int percent = done * 100 / std::max(total, 1);
                    if (percent == lastPercent) // one event per percent, not per run
                        return;
                    lastPercent = percent;
                    QMetaObject::invokeMethod(
                        this, [this, id, done, total] { onMonteCarloProgress(id, done, total); },
                        Qt::QueuedConnection);
                }));
            QMetaObject::invokeMethod(
                this, [this, id, result] { onMonteCarloFinished(id, *result); },
                Qt::QueuedConnection);
        });
    m_progress->setValue(0);
    m_tabs->setCurrentIndex(1);
    updateActions();
}

void SimulationView::onMonteCarloProgress(quint64 id, int done, int runs)
{
    if (id == m_monteCarloJob)
        m_progress->setValue(done * 100 / std::max(runs, 1));
}

void SimulationView::onMonteCarloFinished(quint64 id, Result<sim::Stats> &result)
{
    m_workers.reap(id);
    if (id != m_monteCarloJob)
        return;
    m_monteCarloJob = 0;
    if (!result) {
        showMessage(tr("The Monte Carlo could not run: %1").arg(result.error()), true);
    } else {
        // A cancelled one shows what it did: its runs are as good as any.
        m_chart->setStats(std::move(result).value());
        if (!m_chart->stats()->warnings.isEmpty())
            showMessage(m_chart->stats()->warnings.join(QLatin1Char('\n')), false);
    }
    updateActions();
    Q_EMIT monteCarloFinished(result.ok());
}

void SimulationView::cancelMonteCarlo()
{
    // The worker stops before its next run and posts what it did.
    m_workers.cancel(m_monteCarloJob);
}

void SimulationView::cancel(quint64 id)
{
    m_workers.cancel(id);
    if (id == m_runJob)
        m_runJob = 0;
    if (id == m_monteCarloJob)
        m_monteCarloJob = 0;
}

void SimulationView::cancelAll(bool join)
{
    m_workers.cancelAll(join);
    m_runJob = 0;
    m_monteCarloJob = 0;
    updateActions();
}

} // namespace sema::ui
