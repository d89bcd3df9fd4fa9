#include "termtreemodel.h"

#include "document.h"
#include "icons.h"

#include <QMimeData>

#include <optional>

namespace sema::ui {

namespace {

// The deepest path the filter follows: a cycle in a broken file cannot make it loop,
// and no real classification is this deep.
constexpr int MaxDepth = 64;

} // namespace

TermTreeModel::TermTreeModel(Document &document, QObject *parent)
    : QAbstractItemModel(parent)
    , m_document(document)
{
    m_root.fetched = true;
    const QList<Id> top = m_document.topLevelTerms();
    m_root.children.reserve(top.size());
    for (Id t : top) {
        auto n = std::make_unique<Node>();
        n->term = t;
        n->parent = &m_root;
        n->row = int(m_root.children.size());
        m_root.children.push_back(std::move(n));
    }
}

TermTreeModel::~TermTreeModel() = default;

TermTreeModel::Node *TermTreeModel::nodeOf(const QModelIndex &index) const
{
    if (!index.isValid())
        return const_cast<Node *>(&m_root);
    return static_cast<Node *>(index.internalPointer());
}

QModelIndex TermTreeModel::index(int row, int column, const QModelIndex &parent) const
{
    if (column != 0 || row < 0 || (parent.isValid() && parent.column() != 0))
        return {};
    const Node *p = nodeOf(parent);
    if (row >= int(p->children.size()))
        return {};
    return createIndex(row, column, p->children[size_t(row)].get());
}

QModelIndex TermTreeModel::parent(const QModelIndex &child) const
{
    if (!child.isValid())
        return {};
    const Node *p = nodeOf(child)->parent;
    if (!p || p == &m_root)
        return {};
    return createIndex(p->row, 0, const_cast<Node *>(p));
}

int TermTreeModel::rowCount(const QModelIndex &parent) const
{
    if (parent.isValid() && parent.column() != 0)
        return 0;
    return int(nodeOf(parent)->children.size());
}

int TermTreeModel::columnCount(const QModelIndex &parent) const
{
    Q_UNUSED(parent);
    return 1;
}

bool TermTreeModel::hasChildren(const QModelIndex &parent) const
{
    if (parent.isValid() && parent.column() != 0)
        return false;
    const Node *n = nodeOf(parent);
    if (n->fetched)
        return !n->children.empty();
    return m_document.hasSubclasses(n->term);
}

bool TermTreeModel::canFetchMore(const QModelIndex &parent) const
{
    if (parent.isValid() && parent.column() != 0)
        return false;
    const Node *n = nodeOf(parent);
    return !n->fetched && m_document.hasSubclasses(n->term);
}

void TermTreeModel::fetchMore(const QModelIndex &parent)
{
    if (parent.isValid() && parent.column() != 0)
        return;
    fetchNode(nodeOf(parent), parent);
}

bool TermTreeModel::onPath(const Node *node, Id term) const
{
    for (const Node *n = node; n && n != &m_root; n = n->parent)
        if (n->term == term)
            return true;
    return false;
}

void TermTreeModel::fetchNode(Node *node, const QModelIndex &index)
{
    if (node->fetched)
        return;
    node->fetched = true;
    QList<Id> children;
    for (Id c : m_document.subclasses(node->term))
        if (!onPath(node, c)) // a cycle (an error the checks report) is shown once, not forever
            children << c;
    if (children.isEmpty())
        return;
    beginInsertRows(index, 0, int(children.size()) - 1);
    node->children.reserve(size_t(children.size()));
    for (Id c : std::as_const(children)) {
        auto n = std::make_unique<Node>();
        n->term = c;
        n->parent = node;
        n->row = int(node->children.size());
        node->children.push_back(std::move(n));
    }
    endInsertRows();
}

void TermTreeModel::fetchWhere(const QSet<Id> &terms)
{
    fetchWhere(&m_root, {}, terms, 0);
}

void TermTreeModel::fetchWhere(Node *node,
                               const QModelIndex &index,
                               const QSet<Id> &terms,
                               int depth)
{
    if (depth > MaxDepth)
        return;
    if (node != &m_root) {
        if (!terms.contains(node->term))
            return;
        fetchNode(node, index);
    }
    for (size_t i = 0; i < node->children.size(); ++i) {
        Node *c = node->children[i].get();
        if (terms.contains(c->term))
            fetchWhere(c, createIndex(int(i), 0, c), terms, depth + 1);
    }
}

QModelIndexList TermTreeModel::indexesOf(Id term) const
{
    QModelIndexList out;
    collect(&m_root, term, out);
    return out;
}

void TermTreeModel::collect(const Node *node, Id term, QModelIndexList &out) const
{
    for (const auto &c : node->children) {
        if (c->term == term)
            out << createIndex(c->row, 0, c.get());
        collect(c.get(), term, out);
    }
}

QVariant TermTreeModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.column() != 0)
        return {};
    const Node *n = nodeOf(index);
    switch (role) {
    case Qt::DisplayRole: {
        const qsizetype count = m_document.subclasses(n->term).size();
        const QString name = m_document.termName(n->term);
        return count > 0 ? QStringLiteral("%1 (%2)").arg(name).arg(count) : name;
    }
    case ElementNameRole:
    case Qt::EditRole:
        return m_document.termName(n->term);
    case Qt::DecorationRole:
        return !m_document.hasSubclasses(n->term) ? Icons::constantTerm() : Icons::typeTerm();
    case Qt::ToolTipRole: {
        const std::optional<Term> t = m_document.model().term(n->term);
        const bool isType = m_document.hasSubclasses(n->term);
        QString tip = QStringLiteral("<b>%1</b> — %2")
                          .arg(m_document.termName(n->term).toHtmlEscaped(),
                               isType ? tr("type-term") : tr("constant-term"));
        if (t && !t->desc.isEmpty())
            tip += QStringLiteral("<br>") + t->desc.toHtmlEscaped();
        return tip;
    }
    case ElementKindRole:
        return int(ElementKind::Term);
    case ElementIdRole:
        return n->term;
    case IsTypeRole:
        return m_document.hasSubclasses(n->term);
    case ChildCountRole:
        return int(m_document.subclasses(n->term).size());
    default:
        return {};
    }
}

QVariant TermTreeModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (section == 0 && orientation == Qt::Horizontal && role == Qt::DisplayRole)
        return tr("Term");
    return {};
}

Qt::ItemFlags TermTreeModel::flags(const QModelIndex &index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (!m_document.isReadOnly())
        f |= Qt::ItemIsDragEnabled | Qt::ItemIsDropEnabled;
    return f;
}

QStringList TermTreeModel::mimeTypes() const
{
    return {QLatin1String(MimeType)};
}

QMimeData *TermTreeModel::mimeData(const QModelIndexList &indexes) const
{
    if (indexes.isEmpty() || !indexes.first().isValid())
        return nullptr;
    const Node *n = nodeOf(indexes.first());
    const Id parent = n->parent && n->parent != &m_root ? n->parent->term : 0;
    auto *mime = new QMimeData;
    mime->setData(QLatin1String(MimeType),
                  QByteArray::number(n->term) + ' ' + QByteArray::number(parent));
    mime->setText(m_document.termName(n->term));
    return mime;
}

Qt::DropActions TermTreeModel::supportedDropActions() const
{
    return Qt::CopyAction | Qt::MoveAction;
}

Qt::DropActions TermTreeModel::supportedDragActions() const
{
    return Qt::CopyAction | Qt::MoveAction;
}

namespace {

std::optional<std::pair<Id, Id>> droppedTerm(const QMimeData *data)
{
    if (!data || !data->hasFormat(QLatin1String(TermTreeModel::MimeType)))
        return std::nullopt;
    const QList<QByteArray> parts = data->data(QLatin1String(TermTreeModel::MimeType)).split(' ');
    if (parts.size() != 2)
        return std::nullopt;
    bool ok1 = false, ok2 = false;
    const Id term = parts[0].toLongLong(&ok1), parent = parts[1].toLongLong(&ok2);
    if (!ok1 || !ok2)
        return std::nullopt;
    return std::pair{term, parent};
}

} // namespace

bool TermTreeModel::canDropMimeData(
    const QMimeData *data, Qt::DropAction action, int, int, const QModelIndex &parent) const
{
    // Only onto a term (not between rows), and never onto itself.
    const std::optional<std::pair<Id, Id>> dropped = droppedTerm(data);
    return dropped && parent.isValid() && !m_document.isReadOnly() &&
           (action == Qt::CopyAction || action == Qt::MoveAction) &&
           nodeOf(parent)->term != dropped->first;
}

bool TermTreeModel::dropMimeData(
    const QMimeData *data, Qt::DropAction action, int row, int column, const QModelIndex &parent)
{
    if (!canDropMimeData(data, action, row, column, parent))
        return false;
    const auto [child, oldParent] = *droppedTerm(data);
    // The window makes the edit (and says why when the model refuses it); this model
    // is rebuilt from the document's change notice.
    Q_EMIT superclassDropped(child, oldParent, nodeOf(parent)->term, action == Qt::MoveAction);
    return true;
}

} // namespace sema::ui
