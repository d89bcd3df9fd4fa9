#pragma once

#include "util/result.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace sema::ui {

// A DOT graph ready for renderSvg, with the `id` given to each node: Graphviz
// copies it onto the node's <g> element, which is how a view finds a node in
// the SVG (SvgGraphView::setSvg).
struct DotGraph
{
    QByteArray dot;
    QStringList nodeIds;
};

// `text` as a DOT double-quoted string, quotes included, for IDs and plain
// attributes: quotes and backslashes are escaped (so \N and friends stay
// literal), a line break becomes \n, other control characters a space.
// UTF-8 text (Cyrillic names) passes unchanged.
QByteArray dotString(const QString &text);

// The same for a `label` or `tooltip`: Graphviz also decodes HTML entities
// there ("&lt;" would show as "<"), so '&' is escaped as well. '<' and '>' need
// nothing in a quoted label: Graphviz writes them to SVG as &lt; and &gt;.
QByteArray dotLabel(const QString &text);

// text for the inside of an HTML-like label (label=<<B>...</B>>): the XML
// characters as entities, a line break as <BR/>. The way to get bold text that
// reaches the SVG as font-weight, which a bold fontname does not.
QByteArray dotHtml(const QString &text);

// Lays dot out with Graphviz's "dot" engine and renders it as SVG, in-process
// (libgvc). On a graph Graphviz cannot read or lay out, the error says why in
// Graphviz's words. GUI thread only: libcgraph's error hook, its parser and the
// shared GVC context are process-global and not thread-safe.
Result<QByteArray> renderSvg(const QByteArray &dot);

} // namespace sema::ui
