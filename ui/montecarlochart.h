#pragma once

#include "simulationdata.h"

#include <QWidget>

#include <optional>

namespace sema::ui {

// A Monte Carlo at a glance: the success rate as one bar split into reached,
// not reached, no plan and replan limit; the mean steps and replans; and the
// facts most often found false, as horizontal bars with their counts, the
// runs they failed and their validity in the context written on them.
class MonteCarloChart final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(MonteCarloChart)

public:
    static constexpr int MaxFacts = 8; // the bars drawn; the text report has them all

    explicit MonteCarloChart(QWidget *parent = nullptr);

    void setStats(std::optional<sim::Stats> stats);
    const std::optional<sim::Stats> &stats() const { return m_stats; }
    // The headline, as drawn: "Success rate 86% (43 of 50 runs)".
    QString headline() const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    std::optional<sim::Stats> m_stats;
};

} // namespace sema::ui
