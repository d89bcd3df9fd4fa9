# One INTERFACE target carries the language standard, warnings and Qt defines
# for every Sema target (the qBittorrent CommonConfig pattern).
add_library(sema_common INTERFACE)
target_compile_features(sema_common INTERFACE cxx_std_20)
target_compile_options(sema_common INTERFACE -Wall -Wextra -Wpedantic)
if(SEMA_WERROR)
    target_compile_options(sema_common INTERFACE -Werror)
endif()
target_compile_definitions(sema_common INTERFACE
    QT_NO_CAST_FROM_ASCII
    QT_NO_CAST_TO_ASCII
    QT_NO_CONTEXTLESS_CONNECT
    QT_USE_QSTRINGBUILDER
    QT_NO_KEYWORDS
    QT_DISABLE_DEPRECATED_UP_TO=0x060400)
