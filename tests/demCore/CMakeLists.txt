# GoogleTest suites of demCore, one folder per component, built by demCore's
# CMake project (demCore/CMakeLists.txt) and run by ./Alltest through CTest.
# Suites that take long are labelled `long` (only with ./Alltest --full).
find_package(GTest REQUIRED)
set(DEMCORE_TEST_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
include(GoogleTest)

# demcore_add_test(NAME SOURCES... [LABELS ...])
function(demcore_add_test name)
    cmake_parse_arguments(arg "" "" "SOURCES;LABELS" ${ARGN})
    add_executable(${name} ${arg_SOURCES})
    target_link_libraries(${name} PRIVATE demcore::engine GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${DEMCORE_TEST_ROOT})
    target_compile_options(${name} PRIVATE -Wall -Wextra)
    add_dependencies(${name} demCore)
    target_compile_definitions(${name} PRIVATE
        DEMCORE_EXE="$<TARGET_FILE:demCore>"
        DEMCORE_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
    # OpenMP threads sleep instead of spinning at barriers: CTest runs
    # suites side by side on two cores, where spinning threads starve
    if(arg_LABELS)
        gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
            PROPERTIES LABELS "${arg_LABELS}" ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
    else()
        gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
            PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
    endif()
endfunction()

file(GLOB demcoreTestDirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${demcoreTestDirs})
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
