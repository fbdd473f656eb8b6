# The header-only rheology core as a CMake INTERFACE target, for demCore and
# the tests. (The OpenFOAM model includes it through its Make/options.)
if(NOT TARGET granular::rheologyCore)
    add_library(granularRheologyCore INTERFACE)
    target_include_directories(granularRheologyCore INTERFACE
        ${CMAKE_CURRENT_LIST_DIR})
    target_compile_features(granularRheologyCore INTERFACE cxx_std_14)
    add_library(granular::rheologyCore ALIAS granularRheologyCore)
endif()
