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

# SEMA_SANITIZE: AddressSanitizer and UndefinedBehaviorSanitizer on every target
# (scripts/sanitize); an UB report stops the test that hit it.
if(SEMA_SANITIZE)
    # nonnull-attribute is off: Qt 6.4's QList comparison (qarraydataops.h) passes
    # memcmp a null pointer for empty lists, in the headers compiled into our code.
    set(sema_sanitizers -fsanitize=address,undefined -fno-sanitize=nonnull-attribute
        -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    target_compile_options(sema_common INTERFACE ${sema_sanitizers})
    target_link_options(sema_common INTERFACE ${sema_sanitizers})
endif()
# SEMA_FUZZ: the core instrumented for libFuzzer (clang), and the targets of
# tests/fuzz (scripts/fuzz).
if(SEMA_FUZZ)
    target_compile_options(sema_common INTERFACE -fsanitize=fuzzer-no-link)
endif()
