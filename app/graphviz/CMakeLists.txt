# Graphviz in-process (DESIGN §1): lays out the core's DOT and renders SVG with
# libgvc, for the GUI's graph views and the CLI's --svg files. Not in the core:
# the core writes DOT and depends on QtCore, QtSql and SQLite only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc libcgraph)
add_library(sema_graphviz STATIC graphviz.h graphviz.cpp)
target_include_directories(sema_graphviz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sema_graphviz PUBLIC sema_core PRIVATE PkgConfig::GVC)
