#pragma once

#include "simulationdata.h"

#include <QAbstractTableModel>
#include <QIcon>
#include <QList>
#include <QSortFilterProxyModel>

#include <memory>

class QPainter;
class QRectF;

namespace sema::ui::sim {

// The colour and shape of a kind of trace entry, shared by the trace list's
// icons, the timeline's markers and the chart: failure red, event and reflex
// orange, replan blue, reached green.
QColor kindColor(Kind kind);
void paintMarker(QPainter &painter, Kind kind, const QRectF &box);
QIcon kindIcon(Kind kind);
// The entries the timeline marks (the rest are checks, beliefs and steps).
bool isMarked(Kind kind);

// A moment of the trace: consecutive entries of one plan, run step and point
// of it (the assumptions drawn are one moment, a plan handed over another).
// Step reveals one; the state panel highlights what it changed.
int momentStart(const Run &run, int entry);
int momentEnd(const Run &run, int entry);

// The run's trace, one row per entry: where and what. Entries after the
// cursor are greyed: the run is computed whole, and shown up to the cursor.
class TraceModel final : public QAbstractTableModel
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(TraceModel)

public:
    enum Column { PlaceColumn, EntryColumn, ColumnCount };
    enum Role { KindRole = Qt::UserRole + 1, RevealedRole };

    explicit TraceModel(QObject *parent = nullptr);

    void setRun(std::shared_ptr<const Run> run); // resets; the cursor goes to -1
    void setCursor(int entry);
    int cursor() const { return m_cursor; }
    void refreshHeaders();

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant
    headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::shared_ptr<const Run> m_run;
    int m_cursor = -1;
};

// The world's true facts at the cursor and what the Monitor believes of them
// (a fact it believes and the world does not has a row too). What the cursor's
// moment changed is marked: added green, removed struck out in red.
class StateModel final : public QAbstractTableModel
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(StateModel)

public:
    enum Column { FactColumn, WorldColumn, MonitorColumn, ColumnCount };
    enum Change { Unchanged, Added, Removed };
    enum Role {
        WorldRole = Qt::UserRole + 1, // bool: true in the world
        BeliefRole,                   // int: the Monitor's validity, 0 when it believes it false
        ChangeRole,                   // Change, in the world at this moment
        BeliefChangedRole,            // bool: the Monitor changed its mind at this moment
        // bool: changed at this moment, or the Monitor unsure or wrong of it
        DifferenceRole,
    };

    explicit StateModel(QObject *parent = nullptr);

    // The state after entry `cursor` (-1: as the run starts); what changed
    // from the start of its moment is marked, and comes first.
    void show(std::shared_ptr<const Run> run, int cursor);
    void clear();
    void refreshHeaders();
    // The row of a fact's text, or -1.
    int rowOf(const QString &factText) const;

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant
    headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    struct Row
    {
        int fact = -1;
        bool world = false;
        int belief = 0, beliefBefore = 0;
        Change change = Unchanged;
        bool fluent = false; // the run changes it, or the Monitor doubts it
    };
    std::shared_ptr<const Run> m_run;
    QList<Row> m_rows;
};

// The state panel's filter: text, and "only what is uncertain or changed".
class StateFilter final : public QSortFilterProxyModel
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(StateFilter)

public:
    using QSortFilterProxyModel::QSortFilterProxyModel;
    void setText(const QString &text);
    void setDifferencesOnly(bool only);

protected:
    bool filterAcceptsRow(int row, const QModelIndex &parent) const override;

private:
    QString m_text;
    bool m_differences = false;
};

} // namespace sema::ui::sim
