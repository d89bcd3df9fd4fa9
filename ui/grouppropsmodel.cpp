#include "grouppropsmodel.h"

#include "document.h"

#include <algorithm>

namespace sema::ui {

GroupPropsModel::GroupPropsModel(QObject *parent)
    : QAbstractTableModel(parent)
{}

GroupPropsModel::~GroupPropsModel() = default;

void GroupPropsModel::setGroup(Document *document, Id groupId)
{
    beginResetModel();
    m_document = document;
    m_group = groupId;
    m_rows = readRows();
    endResetModel();
}

QList<GroupPropsModel::Row> GroupPropsModel::readRows() const
{
    QList<Row> rows;
    if (!m_document)
        return rows;
    const QList<Membership> members = m_document->model().memberships(m_group);
    rows.reserve(members.size());
    for (const Membership &m : members)
        rows.append({m.propId, m_document->factText(m.propId), m.validity});
    const QCollator collator = Document::nameCollator();
    std::stable_sort(rows.begin(), rows.end(), [&](const Row &a, const Row &b) {
        return collator.compare(a.fact, b.fact) < 0;
    });
    return rows;
}

void GroupPropsModel::reload()
{
    QList<Row> rows = readRows();
    const bool sameRows =
        rows.size() == m_rows.size() &&
        std::equal(rows.cbegin(), rows.cend(), m_rows.cbegin(), [](const Row &a, const Row &b) {
            return a.propId == b.propId && a.fact == b.fact;
        });
    if (!sameRows) {
        beginResetModel();
        m_rows = std::move(rows);
        endResetModel();
        return;
    }
    for (qsizetype i = 0; i < rows.size(); ++i)
        if (rows[i].validity != m_rows[i].validity) {
            m_rows[i].validity = rows[i].validity;
            Q_EMIT dataChanged(index(int(i), 0), index(int(i), ColumnCount - 1));
        }
}

Qt::ItemFlags GroupPropsModel::flags(const QModelIndex &index) const
{
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.isValid() && index.column() == ValidityColumn && m_document &&
        !m_document->isReadOnly())
        f |= Qt::ItemIsEditable;
    return f;
}

bool GroupPropsModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (role != Qt::EditRole || index.column() != ValidityColumn || !m_document ||
        index.row() >= m_rows.size())
        return false;
    bool ok = false;
    const int validity = value.toInt(&ok);
    Row &r = m_rows[index.row()];
    if (!ok || validity == r.validity)
        return false;
    // The document's change notice reloads the table later; the row shows the new value now.
    if (Status s =
            m_document->perform(m_document->model().setValidity(m_group, r.propId, validity));
        !s) {
        Q_EMIT editRefused(s.error());
        return false;
    }
    r.validity = validity;
    Q_EMIT dataChanged(this->index(index.row(), 0), this->index(index.row(), ColumnCount - 1));
    return true;
}

QColor GroupPropsModel::tint(int validity)
{
    // Translucent, so the tint reads on a light and on a dark palette.
    if (validity >= 100)
        return QColor(46, 160, 67, 38);
    if (validity <= 0)
        return QColor(215, 58, 73, 38);
    return QColor(230, 170, 30, 46);
}

int GroupPropsModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

int GroupPropsModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString GroupPropsModel::meaning(int validity)
{
    if (validity >= 100)
        return tr("fact");
    if (validity <= 0)
        return tr("false");
    return tr("assumption");
}

QVariant GroupPropsModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= m_rows.size() || index.column() >= ColumnCount)
        return {};
    const Row &r = m_rows[index.row()];
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case FactColumn:
            return r.fact;
        case ValidityColumn:
            return r.validity;
        case MeaningColumn:
            return meaning(r.validity);
        }
        return {};
    case Qt::EditRole:
        return index.column() == ValidityColumn ? QVariant(r.validity) : QVariant();
    case Qt::BackgroundRole:
        return tint(r.validity);
    case SortRole:
        return index.column() == ValidityColumn ? QVariant(r.validity)
                                                : data(index, Qt::DisplayRole);
    case Qt::TextAlignmentRole:
        if (index.column() == ValidityColumn)
            return int(Qt::AlignRight | Qt::AlignVCenter);
        return int(Qt::AlignLeft | Qt::AlignVCenter);
    case PropIdRole:
        return r.propId;
    default:
        return {};
    }
}

QVariant GroupPropsModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case FactColumn:
        return tr("Prop");
    case ValidityColumn:
        return tr("Validity");
    case MeaningColumn:
        return tr("Meaning");
    }
    return {};
}

} // namespace sema::ui
