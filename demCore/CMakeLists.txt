# demCore: DEM engine of the split-bottom ring shear cell with capillary
# liquid bridges (library demCoreEngine = demcore::engine, program demCore).
cmake_minimum_required(VERSION 3.16)
project(demCore VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(DEMCORE_BUILD_TESTS "Build the GoogleTest suites of tests/demCore" ON)
option(DEMCORE_NATIVE "Optimise for the build machine (-march=native)" ON)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_path(TOML11_INCLUDE_DIR toml.hpp REQUIRED)        # Debian libtoml11-dev (header-only)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)      # Debian libcli11-dev (header-only)

# The rheology core (one implementation of the formulas, shared with OpenFOAM)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../src/rheologyCore
                 ${CMAKE_CURRENT_BINARY_DIR}/rheologyCore)

# ---- the engine library ----------------------------------------------------
file(GLOB_RECURSE DEMCORE_ENGINE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/core/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/particles/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/contact/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/neighbours/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/integrate/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/*.cpp)
# the HDF5 layer is its own library, shared with the calibration
list(FILTER DEMCORE_ENGINE_SOURCES EXCLUDE REGEX "/src/io/Hdf5(File)?\\.cpp$")
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/demcoreHdf5.cmake)
add_library(demCoreEngine STATIC ${DEMCORE_ENGINE_SOURCES})
add_library(demcore::engine ALIAS demCoreEngine)
target_include_directories(demCoreEngine
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PUBLIC ${TOML11_INCLUDE_DIR} ${CLI11_INCLUDE_DIR}
    PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(demCoreEngine
    PUBLIC ${HDF5_C_DEFINITIONS}
    PUBLIC DEMCORE_VERSION="${PROJECT_VERSION}")
target_link_libraries(demCoreEngine
    PUBLIC granular::rheologyCore demcore::hdf5 OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES})
# The pair kernel (include/demcore/sim/PairKernel.hpp) is written to be
# vectorised: no errno from sqrt and no trapping floating point let GCC turn
# its selects into masked SIMD code (neither changes a result: IEEE rounding
# stays, no fast-math).
target_compile_options(demCoreEngine PRIVATE -Wall -Wextra -fno-math-errno -fno-trapping-math)
if(DEMCORE_NATIVE)
    target_compile_options(demCoreEngine PUBLIC -march=native)
    # GCC 12 tunes an AVX-512 AMD EPYC as znver3: 128-bit vectors preferred and
    # gathers emulated. Full-width vectors and hardware gathers are faster for
    # the pair kernel (demCore/docs/performance.md, "Vector width"); only where accepted.
    include(CheckCXXCompilerFlag)
    check_cxx_compiler_flag(-mprefer-vector-width=512 DEMCORE_HAS_VECTOR_WIDTH)
    check_cxx_compiler_flag(-mtune-ctrl=use_gather_2parts,use_gather_4parts,use_gather DEMCORE_HAS_TUNE_GATHER)
    if(DEMCORE_HAS_VECTOR_WIDTH)
        target_compile_options(demCoreEngine PRIVATE -mprefer-vector-width=512)
    endif()
    if(DEMCORE_HAS_TUNE_GATHER)
        target_compile_options(demCoreEngine PRIVATE -mtune-ctrl=use_gather_2parts,use_gather_4parts,use_gather)
    endif()
endif()

# ---- the coarse-graining / fitting / campaign commands (other half) -------
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/calibration/CMakeLists.txt)
    add_subdirectory(calibration)
endif()

# ---- the program -----------------------------------------------------------
file(GLOB DEMCORE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(demCore ${DEMCORE_CLI_SOURCES})
target_link_libraries(demCore PRIVATE demcore::engine)
if(TARGET demCoreCalibration)
    target_link_libraries(demCore PRIVATE demCoreCalibration)
endif()
target_compile_options(demCore PRIVATE -Wall -Wextra)
target_include_directories(demCore PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# cmake --install BUILD --prefix PREFIX: PREFIX/bin/demCore and (calibration)
# PREFIX/share/demCore/{cases,scripts}; relocatable (nothing of the build or
# source tree is used at run time)
install(TARGETS demCore RUNTIME DESTINATION bin)

# ---- tests -----------------------------------------------------------------
if(DEMCORE_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../tests/demCore/CMakeLists.txt)
    enable_testing()
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../tests/demCore
                     ${CMAKE_CURRENT_BINARY_DIR}/tests)
endif()
