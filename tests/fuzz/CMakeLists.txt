# libFuzzer targets (SEMA_FUZZ, clang): each takes arbitrary bytes and must
# neither crash nor trip a sanitizer. scripts/fuzz builds and runs them with the
# seeds of tests/fuzz/seeds and the paper's examples (tests/data/paper).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SEMA_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++)")
endif()
foreach(target fuzz_notation fuzz_fact fuzz_open)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE sema_core sema_common)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${target} PRIVATE
        SEMA_SAMPLE_DB="${PROJECT_BINARY_DIR}/samples/apartment.db")
endforeach()
add_dependencies(fuzz_fact sample_db)

# Every seed replayed once under the sanitizers: an input that once crashed a
# target, copied into its seeds, stays a regression test.
set(fuzz_seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
add_test(NAME fuzz_notation_seeds COMMAND fuzz_notation -runs=0 ${fuzz_seeds}/notation
    ${PROJECT_SOURCE_DIR}/tests/data/paper)
add_test(NAME fuzz_fact_seeds COMMAND fuzz_fact -runs=0 ${fuzz_seeds}/fact)
if(EXISTS ${fuzz_seeds}/open)
    add_test(NAME fuzz_open_seeds COMMAND fuzz_open -runs=0 ${fuzz_seeds}/open)
endif()
