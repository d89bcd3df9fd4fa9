#pragma once

#include "simulationdata.h"

#include <QList>
#include <QRectF>
#include <QWidget>

#include <memory>

namespace sema::ui {

// A run along time: one column per moment of the trace (the draw, a plan
// handed over, before and during each step), one lane per plan. A plan made
// after a failure is a branch: a new lane that starts where the previous plan
// failed. Steps done are bars labelled with the run's step; events and
// reflexes, faults, failures, replans and the end are markers (a failure's
// tooltip names the fact). What lies after the cursor is faded; a click
// moves the cursor to the marker or the moment under the mouse.
class SimTimeline final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(SimTimeline)

public:
    explicit SimTimeline(QWidget *parent = nullptr);

    void setRun(std::shared_ptr<const sim::Run> run);
    void setCursor(int entry);
    int cursor() const { return m_cursor; }
    int laneCount() const { return m_run ? int(m_run->plans.size()) : 0; }
    // The lane (0-based) a plan's entries are drawn on and the column of an
    // entry: what a test checks of the drawing.
    int laneOf(int entry) const;
    QRectF markerRect(int entry) const; // null when the entry has no marker
    QPoint entryPoint(int entry) const; // where clicking selects the entry

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

Q_SIGNALS:
    void entryClicked(int entry);

protected:
    bool event(QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    struct Column
    {
        int first = 0, last = 0; // entries
        int plan = 0, runStep = 0;
        qreal x = 0, width = 0;
        QList<int> marked; // entries with a marker
    };
    struct Bar
    {
        int entry = 0; // the Step done, or the Failure that interrupted it
        QRectF rect;
        bool done = true;
        QString label;
    };

    void layoutRun();
    int columnOf(int entry) const;
    qreal laneTop(int lane) const;
    int hitMarker(const QPoint &pos) const;
    QString toolTipAt(const QPoint &pos) const;
    int naturalWidth() const;

    std::shared_ptr<const sim::Run> m_run;
    int m_cursor = -1;
    QList<Column> m_columns;
    QList<int> m_columnOf;   // entry -> column
    QList<QRectF> m_markers; // entry -> its marker (null: none)
    QList<Bar> m_bars;
    qreal m_labelWidth = 0;
};

} // namespace sema::ui
