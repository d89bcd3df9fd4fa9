# The shared core: QtCore + QtSql + SQLite only, no GUI (DESIGN §1).
add_library(sema_core STATIC
    util/result.h
    util/text.h
    model/types.h
    model/model.h
    model/model_read.cpp
    model/model_read_plans.cpp
    model/model_terms.cpp
    model/model_edit.cpp
    model/model_edit_plans.cpp
    model/validation.h
    model/rows.h
    model/rows.cpp
    model/sqlutil.h
    store/schema.h
    store/schema.cpp
    store/database.h
    store/database.cpp
    store/changeset.h
    store/writer.h
    store/writer.cpp
    notation/ast.h
    notation/keywords.h
    notation/keywords.cpp
    notation/lexer.h
    notation/lexer.cpp
    notation/parser.h
    notation/parser.cpp
    notation/printer.h
    notation/printer.cpp
    notation/loader.h
    notation/loader.cpp
    notation/loaderimpl.h
    notation/loader_plans.cpp
    export/robotexport.h
    export/robotexport.cpp
)
target_include_directories(sema_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sema_core PUBLIC sema_common Qt6::Core Qt6::Sql PRIVATE SQLite::SQLite3)
