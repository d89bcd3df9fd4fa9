#pragma once

// DOT text for Graphviz: the core writes graphs as DOT (the plan, the
// planning graph); the GUI and the CLI lay them out with libgvc.

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace sema {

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

} // namespace sema
