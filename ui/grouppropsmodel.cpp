#include "grouppropsmodel.h"

#include "document.h"

#include <algorithm>

namespace sema::ui {

GroupPropsModel::GroupPropsModel(QObject *parent)
    : QAbstractTableModel(parent)
{}

GroupPropsModel::~GroupPropsModel() = default;

void GroupPropsModel::setGroup(const Document *document, Id groupId)
{
    beginResetModel();
    m_rows.clear();
    if (document) {
        const QList<Membership> members = document->model().memberships(groupId);
        m_rows.reserve(members.size());
        for (const Membership &m : members)
            m_rows.append({m.propId, document->factText(m.propId), m.validity});
        const QCollator collator = Document::nameCollator();
        std::stable_sort(m_rows.begin(), m_rows.end(), [&](const Row &a, const Row &b) {
            return collator.compare(a.fact, b.fact) < 0;
        });
    }
    endResetModel();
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
