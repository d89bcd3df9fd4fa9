#pragma once

#include "export/dot.h"
#include "util/result.h"

#include <QByteArray>

namespace sema {

// Lays dot out with Graphviz's "dot" engine and renders it as SVG, in-process
// (libgvc). On a graph Graphviz cannot read or lay out, the error says why in
// Graphviz's words. One thread only (the GUI's, or the CLI's): libcgraph's error
// hook, its parser and the shared GVC context are process-global and not
// thread-safe.
Result<QByteArray> renderSvg(const QByteArray &dot);

} // namespace sema
