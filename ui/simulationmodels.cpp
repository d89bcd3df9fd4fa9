#include "simulationmodels.h"

#include <QApplication>
#include <QFont>
#include <QHash>
#include <QPainter>
#include <QPainterPath>
#include <QPalette>
#include <QPixmap>

#include <algorithm>

namespace sema::ui::sim {

QColor kindColor(Kind kind)
{
    switch (kind) {
    case Kind::Failure:
        return {0xd3, 0x2f, 0x2f};
    case Kind::Fault:
        return {0x9a, 0x1b, 0x1b};
    case Kind::Event:
    case Kind::Reflex:
        return {0xe6, 0x6a, 0x00};
    case Kind::Reading:
        return {0x7b, 0x3f, 0xa8};
    case Kind::Replan:
    case Kind::Plan:
        return {0x15, 0x65, 0xc0};
    case Kind::NoPlan:
    case Kind::Limit:
        return {0x6d, 0x2c, 0x2c};
    case Kind::Reached:
        return {0x2e, 0x7d, 0x32};
    case Kind::Belief:
        return {0x00, 0x83, 0x8f};
    case Kind::Step:
        return {0x45, 0x5a, 0x64};
    case Kind::Check:
    case Kind::Assumption:
        return {0x90, 0x9a, 0xa0};
    }
    return Qt::gray;
}

bool isMarked(Kind kind)
{
    switch (kind) {
    case Kind::Fault:
    case Kind::Reading:
    case Kind::Reflex:
    case Kind::Event:
    case Kind::Failure:
    case Kind::Replan:
    case Kind::NoPlan:
    case Kind::Limit:
    case Kind::Reached:
        return true;
    default:
        return false;
    }
}

void paintMarker(QPainter &p, Kind kind, const QRectF &box)
{
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    const QColor c = kindColor(kind);
    const QRectF r = box.adjusted(1, 1, -1, -1);
    const QPointF m = r.center();
    p.setPen(QPen(c.darker(130), 1));
    p.setBrush(c);
    QPen white(Qt::white, std::max(1.5, r.width() / 7));
    white.setCapStyle(Qt::RoundCap);
    switch (kind) {
    case Kind::Failure: // a red disc with a cross: the agent stops
        p.drawEllipse(r);
        p.setPen(white);
        p.drawLine(QLineF(m.x() - r.width() / 4, m.y() - r.height() / 4, m.x() + r.width() / 4,
                          m.y() + r.height() / 4));
        p.drawLine(QLineF(m.x() - r.width() / 4, m.y() + r.height() / 4, m.x() + r.width() / 4,
                          m.y() - r.height() / 4));
        break;
    case Kind::Event: { // a triangle: something happened in the world
        QPainterPath path;
        path.moveTo(m.x(), r.top());
        path.lineTo(r.right(), r.bottom());
        path.lineTo(r.left(), r.bottom());
        path.closeSubpath();
        p.drawPath(path);
        break;
    }
    case Kind::Reflex: { // a diamond
        QPainterPath path;
        path.moveTo(m.x(), r.top());
        path.lineTo(r.right(), m.y());
        path.lineTo(m.x(), r.bottom());
        path.lineTo(r.left(), m.y());
        path.closeSubpath();
        p.drawPath(path);
        break;
    }
    case Kind::Fault:
    case Kind::NoPlan:
    case Kind::Limit:
        p.drawRect(r.adjusted(r.width() / 8, r.height() / 8, -r.width() / 8, -r.height() / 8));
        break;
    case Kind::Reading:
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(c, 2));
        p.drawEllipse(r.adjusted(2, 2, -2, -2));
        break;
    case Kind::Replan: { // a disc with an arrow turning back
        p.drawEllipse(r);
        p.setPen(white);
        p.setBrush(Qt::NoBrush);
        const QRectF arc =
            r.adjusted(r.width() / 4, r.height() / 4, -r.width() / 4, -r.height() / 4);
        p.drawArc(arc, 90 * 16, 270 * 16);
        break;
    }
    case Kind::Reached: // a disc with a tick
        p.drawEllipse(r);
        p.setPen(white);
        p.drawLine(
            QLineF(m.x() - r.width() / 4, m.y(), m.x() - r.width() / 16, m.y() + r.height() / 5));
        p.drawLine(QLineF(m.x() - r.width() / 16, m.y() + r.height() / 5, m.x() + r.width() / 4,
                          m.y() - r.height() / 5));
        break;
    case Kind::Plan:
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(c, 2));
        p.drawEllipse(r.adjusted(1, 1, -1, -1));
        break;
    default: // checks, beliefs, steps, assumptions: a small dot
        p.drawEllipse(QRectF(m.x() - r.width() / 5, m.y() - r.height() / 5, r.width() / 2.5,
                             r.height() / 2.5));
        break;
    }
    p.restore();
}

QIcon kindIcon(Kind kind)
{
    // Drawn once per kind: a trace view asks for every visible row's icon on each paint.
    static QHash<int, QIcon> cache;
    if (const auto it = cache.constFind(int(kind)); it != cache.constEnd())
        return *it;
    QIcon icon;
    for (int side : {16, 32}) {
        QPixmap pixmap(side, side);
        pixmap.fill(Qt::transparent);
        QPainter painter(&pixmap);
        paintMarker(painter, kind, QRectF(1, 1, side - 2, side - 2));
        painter.end();
        icon.addPixmap(pixmap);
    }
    cache.insert(int(kind), icon);
    return icon;
}

namespace {

bool sameMoment(const Entry &a, const Entry &b)
{
    if (a.kind == Kind::Assumption || b.kind == Kind::Assumption)
        return a.kind == b.kind;
    const auto handOver = [](Kind k) {
        return k == Kind::Plan || k == Kind::NoPlan;
    };
    if (handOver(a.kind) || handOver(b.kind))
        return false;
    return a.plan == b.plan && a.runStep == b.runStep && a.step == b.step && a.when == b.when;
}

} // namespace

int momentStart(const Run &run, int entry)
{
    while (entry > 0 && sameMoment(run.entries[entry - 1], run.entries[entry]))
        --entry;
    return entry;
}

int momentEnd(const Run &run, int entry)
{
    const int last = int(run.entries.size()) - 1;
    while (entry < last && sameMoment(run.entries[entry], run.entries[entry + 1]))
        ++entry;
    return entry;
}

// --- TraceModel ---

TraceModel::TraceModel(QObject *parent)
    : QAbstractTableModel(parent)
{}

void TraceModel::setRun(std::shared_ptr<const Run> run)
{
    beginResetModel();
    m_run = std::move(run);
    m_cursor = -1;
    endResetModel();
}

void TraceModel::setCursor(int entry)
{
    if (entry == m_cursor || !m_run)
        return;
    const int from = std::min(entry, m_cursor), to = std::max(entry, m_cursor);
    m_cursor = entry;
    if (rowCount() > 0)
        Q_EMIT dataChanged(index(std::max(from, 0), 0),
                           index(std::min(to, rowCount() - 1), ColumnCount - 1));
}

void TraceModel::refreshHeaders()
{
    Q_EMIT headerDataChanged(Qt::Horizontal, 0, ColumnCount - 1);
}

int TraceModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() || !m_run ? 0 : int(m_run->entries.size());
}

int TraceModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant TraceModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || !m_run || index.row() >= rowCount())
        return {};
    const Entry &e = m_run->entries[index.row()];
    const bool revealed = index.row() <= m_cursor;
    switch (role) {
    case Qt::DisplayRole:
        return index.column() == PlaceColumn ? e.place : e.text;
    case Qt::ToolTipRole:
        return QStringLiteral("%1: %2").arg(e.place, e.text);
    case Qt::DecorationRole:
        return index.column() == PlaceColumn ? QVariant(kindIcon(e.kind)) : QVariant();
    case Qt::ForegroundRole:
        if (!revealed) // not yet reached: greyed, the way a debugger shows what is ahead
            return QApplication::palette().color(QPalette::Disabled, QPalette::Text);
        if (index.column() == EntryColumn && (isMarked(e.kind) || e.kind == Kind::Plan))
            return kindColor(e.kind).darker(115);
        return {};
    case Qt::FontRole:
        if (index.row() == m_cursor || e.kind == Kind::Failure) {
            QFont f;
            f.setBold(true);
            return f;
        }
        return {};
    case KindRole:
        return int(e.kind);
    case RevealedRole:
        return revealed;
    default:
        return {};
    }
}

QVariant TraceModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    return section == PlaceColumn ? tr("Where") : tr("What happens");
}

// --- StateModel ---

StateModel::StateModel(QObject *parent)
    : QAbstractTableModel(parent)
{}

void StateModel::clear()
{
    beginResetModel();
    m_run.reset();
    m_rows.clear();
    endResetModel();
}

void StateModel::show(std::shared_ptr<const Run> run, int cursor)
{
    beginResetModel();
    m_run = std::move(run);
    m_rows.clear();
    if (m_run) {
        const int n = int(m_run->facts.size());
        std::vector<char> world(std::size_t(n), 0);
        std::vector<int> belief(std::size_t(n), 0);
        for (int f : m_run->world)
            world[std::size_t(f)] = 1;
        for (const BeliefDelta &b : m_run->beliefs)
            belief[std::size_t(b.fact)] = b.to;
        cursor = std::min(cursor, int(m_run->entries.size()) - 1);
        const int first = cursor >= 0 ? momentStart(*m_run, cursor) : 0;
        std::vector<char> worldBefore;
        std::vector<int> beliefBefore;
        for (int i = 0; i <= cursor; ++i) {
            if (i == first) { // what the moment changes is measured from here
                worldBefore = world;
                beliefBefore = belief;
            }
            const Entry &e = m_run->entries[i];
            for (int f : e.added)
                world[std::size_t(f)] = 1;
            for (int f : e.removed)
                world[std::size_t(f)] = 0;
            for (const BeliefDelta &b : e.beliefs)
                belief[std::size_t(b.fact)] = b.to;
        }
        if (worldBefore.empty()) {
            worldBefore = world;
            beliefBefore = belief;
        }
        // A fact the run changes, or the Monitor doubts, is what a user follows.
        std::vector<char> fluent(std::size_t(n), 0);
        for (const Entry &e : m_run->entries) {
            for (const QList<int> *list : {&e.added, &e.removed})
                for (int f : *list)
                    fluent[std::size_t(f)] = 1;
            for (const BeliefDelta &b : e.beliefs)
                fluent[std::size_t(b.fact)] = 1;
        }
        for (const BeliefDelta &b : m_run->beliefs)
            if (b.to < 100)
                fluent[std::size_t(b.fact)] = 1;
        for (int f = 0; f < n; ++f) {
            Row r;
            r.fluent = fluent[std::size_t(f)];
            r.fact = f;
            r.world = world[std::size_t(f)];
            r.belief = belief[std::size_t(f)];
            r.beliefBefore = beliefBefore[std::size_t(f)];
            const bool was = worldBefore[std::size_t(f)];
            r.change = r.world == was ? Unchanged : r.world ? Added : Removed;
            if (r.world || r.belief > 0 || r.change != Unchanged || r.belief != r.beliefBefore)
                m_rows.append(r);
        }
        // What changed now first, then what changes in the run, then the
        // rest (the map, the furniture): the order of the view unsorted.
        const auto rank = [](const Row &r) {
            return r.change != Unchanged || r.belief != r.beliefBefore ? 0 : r.fluent ? 1 : 2;
        };
        std::stable_sort(m_rows.begin(), m_rows.end(), [&](const Row &a, const Row &b) {
            if (rank(a) != rank(b))
                return rank(a) < rank(b);
            return QString::localeAwareCompare(m_run->factTexts[a.fact], m_run->factTexts[b.fact]) <
                   0;
        });
    }
    endResetModel();
}

void StateModel::refreshHeaders()
{
    Q_EMIT headerDataChanged(Qt::Horizontal, 0, ColumnCount - 1);
    if (!m_rows.isEmpty())
        Q_EMIT dataChanged(index(0, WorldColumn), index(rowCount() - 1, MonitorColumn));
}

int StateModel::rowOf(const QString &factText) const
{
    for (int i = 0; i < m_rows.size(); ++i)
        if (m_run->factTexts[m_rows[i].fact] == factText)
            return i;
    return -1;
}

int StateModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

int StateModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant StateModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= m_rows.size())
        return {};
    const Row &r = m_rows[index.row()];
    const bool beliefChanged = r.belief != r.beliefBefore;
    // A derived fact the Monitor does not believe by itself: it derives it
    // from what it believes when it plans.
    const bool derives = r.belief == 0 && m_run->derived[r.fact];
    // The Monitor is wrong when it is sure of what is not so, or of the
    // opposite; between 1 and 99 it is only unsure.
    const bool mistaken = (r.world && r.belief == 0 && !derives) || (!r.world && r.belief == 100);
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case FactColumn:
            return m_run->factTexts[r.fact];
        case WorldColumn:
            return r.world ? tr("true") : tr("false");
        case MonitorColumn:
            if (beliefChanged)
                return QStringLiteral("%1 → %2").arg(
                    r.beliefBefore > 0 ? QString::number(r.beliefBefore) : tr("false"),
                    r.belief > 0 ? QString::number(r.belief) : tr("false"));
            if (derives)
                return tr("derived");
            return r.belief > 0 ? QString::number(r.belief) : tr("false");
        }
        return {};
    case Qt::ToolTipRole: {
        QString tip = m_run->factTexts[r.fact];
        if (r.change == Added)
            tip += QLatin1Char('\n') + tr("Became true at this moment.");
        else if (r.change == Removed)
            tip += QLatin1Char('\n') + tr("Became false at this moment.");
        if (derives)
            tip += QLatin1Char('\n') + tr("A derived fact: the Monitor derives it from what it "
                                          "believes when it plans.");
        else if (mistaken)
            tip += QLatin1Char('\n') +
                   (r.world ? tr("The Monitor believes it false, but it holds in the world.")
                            : tr("The Monitor is sure of it, but it does not hold in the world."));
        else if (r.belief > 0 && r.belief < 100)
            tip += QLatin1Char('\n') +
                   tr("The Monitor is not sure of it (validity %1).").arg(r.belief);
        return tip;
    }
    case Qt::BackgroundRole:
        if (r.change == Added)
            return QColor(0xd6, 0xf5, 0xd6);
        if (r.change == Removed)
            return QColor(0xfb, 0xdf, 0xdf);
        if (index.column() == MonitorColumn && beliefChanged)
            return QColor(0xd9, 0xec, 0xf7);
        return {};
    case Qt::ForegroundRole:
        if (r.change == Added)
            return QColor(0x1b, 0x5e, 0x20);
        if (r.change == Removed)
            return QColor(0xb7, 0x1c, 0x1c);
        if (index.column() == MonitorColumn && mistaken)
            return QColor(0xc0, 0x50, 0x00);
        if (index.column() == WorldColumn && !r.world)
            return QApplication::palette().color(QPalette::Disabled, QPalette::Text);
        return {};
    case Qt::FontRole: {
        if (r.change == Unchanged && !(index.column() == MonitorColumn && beliefChanged))
            return {};
        QFont f;
        f.setStrikeOut(r.change == Removed && index.column() == FactColumn);
        f.setBold(r.change == Added || (index.column() == MonitorColumn && beliefChanged));
        return f;
    }
    case WorldRole:
        return r.world;
    case BeliefRole:
        return r.belief;
    case ChangeRole:
        return int(r.change);
    case BeliefChangedRole:
        return beliefChanged;
    case DifferenceRole:
        return mistaken || (r.belief > 0 && r.belief < 100) || r.change != Unchanged ||
               beliefChanged;
    default:
        return {};
    }
}

QVariant StateModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole)
        switch (section) {
        case WorldColumn:
            return tr("Whether the fact holds in the simulated world");
        case MonitorColumn:
            return tr("The validity the Monitor believes the fact at");
        default:
            return {};
        }
    if (role != Qt::DisplayRole)
        return {};
    switch (section) {
    case FactColumn:
        return tr("Fact");
    case WorldColumn:
        return tr("World");
    case MonitorColumn:
        return tr("Monitor");
    }
    return {};
}

// --- StateFilter ---

void StateFilter::setText(const QString &text)
{
    m_text = text;
    invalidateFilter();
}

void StateFilter::setDifferencesOnly(bool only)
{
    m_differences = only;
    invalidateFilter();
}

bool StateFilter::filterAcceptsRow(int row, const QModelIndex &parent) const
{
    const QModelIndex i = sourceModel()->index(row, StateModel::FactColumn, parent);
    if (m_differences && !i.data(StateModel::DifferenceRole).toBool())
        return false;
    return m_text.isEmpty() || i.data().toString().contains(m_text, Qt::CaseInsensitive);
}

} // namespace sema::ui::sim
