#pragma once

#include "model/types.h"

#include <QAbstractTableModel>
#include <QList>

namespace sema::ui {

class Document;

// The props of one group with their validity in it, as a table.
class GroupPropsModel final : public QAbstractTableModel
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(GroupPropsModel)

public:
    enum Column { FactColumn, ValidityColumn, MeaningColumn, ColumnCount };
    enum Role { SortRole = Qt::UserRole + 1, PropIdRole };

    explicit GroupPropsModel(QObject *parent = nullptr);
    ~GroupPropsModel() override;

    // Reads the group's memberships; an empty document or group clears the table.
    void setGroup(const Document *document, Id groupId);

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant
    headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    // What a validity means (DESIGN §3): 100 a fact, 0 false, between an assumption.
    static QString meaning(int validity);

private:
    struct Row
    {
        Id propId = 0;
        QString fact;
        int validity = 100;
    };
    QList<Row> m_rows;
};

} // namespace sema::ui
