# demCore calibration: coarse-graining (cg), fitting (fit), campaigns
# (calibrate). A static library linked into the demCore executable, which
# calls demcore::addCalibrationCommands(app) under DEMCORE_WITH_CALIBRATION.
# Also configurable on its own (top-level project) for a build without the
# engine: cmake -S demCore/calibration -B build/calib-standalone
cmake_minimum_required(VERSION 3.16)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
    project(demCoreCalibration VERSION 0.1.0 LANGUAGES C CXX)
    set(DEMCORE_CALIBRATION_STANDALONE ON)
    if(NOT CMAKE_BUILD_TYPE)
        set(CMAKE_BUILD_TYPE Release)
    endif()
    enable_testing()
else()
    set(DEMCORE_CALIBRATION_STANDALONE OFF)
endif()
set(DEMCORE_CALIBRATION_VERSION 0.1.0)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(toml11 REQUIRED)
find_package(CLI11 REQUIRED)

if(NOT TARGET granular::rheologyCore)
    add_subdirectory(${CMAKE_CURRENT_LIST_DIR}/../../src/rheologyCore
                     ${CMAKE_CURRENT_BINARY_DIR}/rheologyCore)
endif()
# demCore's HDF5 layer (engine and calibration alike; defined once)
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/demcoreHdf5.cmake)

# The Python of the plot scripts: -DDEMCORE_PYTHON=..., else the first of
# python3 on PATH and /usr/bin/python3 that imports numpy, h5py and
# matplotlib (a pyenv python3 first on PATH often lacks them). The program
# also tries $DEMCORE_PYTHON and python3 on PATH at run time
# (installLayout.cpp), so a moved install still finds one.
if(NOT DEMCORE_PYTHON)
    find_program(_python3OnPath python3)
    set(_pythonFound "")
    foreach(_py ${_python3OnPath} /usr/bin/python3)
        if(NOT _pythonFound AND EXISTS ${_py})
            execute_process(COMMAND ${_py} -c "import numpy, h5py, matplotlib"
                            RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
            if(_rc EQUAL 0)
                set(_pythonFound ${_py})
            endif()
        endif()
    endforeach()
    if(NOT _pythonFound)
        message(WARNING "demCore: no python3 with numpy, h5py and matplotlib"
                " (the plots need them; apt-get install python3-numpy"
                " python3-h5py python3-matplotlib)")
        set(_pythonFound python3)
    endif()
    set(DEMCORE_PYTHON ${_pythonFound} CACHE STRING
        "Python interpreter of the plot scripts (numpy, h5py, matplotlib)")
endif()

# What the programs ship, found at run time relative to the executable
# (installLayout.hpp): PREFIX/share/demCore/{cases,scripts}. The build tree
# gets the same folder, copied at each build, so nothing is read from the
# sources at run time.
set(_shareDir ${CMAKE_BINARY_DIR}/share/demCore)
add_custom_target(demCoreShare ALL
    COMMAND ${CMAKE_COMMAND} -E copy_directory
            ${CMAKE_CURRENT_LIST_DIR}/../cases ${_shareDir}/cases
    COMMAND ${CMAKE_COMMAND} -E copy_directory
            ${CMAKE_CURRENT_LIST_DIR}/scripts ${_shareDir}/scripts
    COMMENT "demCore: share/demCore (campaign files, scripts)")
install(DIRECTORY ${CMAKE_CURRENT_LIST_DIR}/../cases/
        DESTINATION share/demCore/cases)
install(DIRECTORY ${CMAKE_CURRENT_LIST_DIR}/scripts/
        DESTINATION share/demCore/scripts USE_SOURCE_PERMISSIONS)

# The library, grouped by stage: cg/ (coarse-graining: window, grid,
# accumulate, derive; the kernel, steady state, time-series statistics),
# fit/ (Levenberg-Marquardt, the rheology fit and its protocols, the errors,
# the shear band), campaign/ (campaign files, runs, schedulers, the install
# layout), io/ (snapshot reading, cg/fit/dictionary/ParaView/table files;
# HDF5 through the engine's one layer, demcore::hdf5). The command-line
# front end (calibrationCommands.cpp) only parses and calls.
add_library(demCoreCalibration STATIC
    cg/cgKernel.cpp
    cg/cgWindow.cpp
    cg/cgGrid.cpp
    cg/cgAccumulate.cpp
    cg/cgDerive.cpp
    cg/coarseGraining.cpp
    cg/steadyState.cpp
    cg/timeSeries.cpp
    fit/levenbergMarquardt.cpp
    fit/rheologyFit.cpp
    fit/uncertainty.cpp
    fit/paperProtocol.cpp
    fit/shearBandFit.cpp
    fit/nonlocalFit.cpp
    campaign/campaign.cpp
    campaign/slurmScript.cpp
    campaign/installLayout.cpp
    io/snapshotFile.cpp
    io/cgOutput.cpp
    io/fitOutput.cpp
    io/coefficientDictionary.cpp
    io/paraviewOutput.cpp
    io/profileTable.cpp
    calibrationCommands.cpp
)
add_library(demcore::calibration ALIAS demCoreCalibration)
add_dependencies(demCoreCalibration demCoreShare)
target_compile_features(demCoreCalibration PUBLIC cxx_std_17)
set_target_properties(demCoreCalibration PROPERTIES CXX_EXTENSIONS OFF)
target_include_directories(demCoreCalibration PUBLIC
    ${CMAKE_CURRENT_LIST_DIR})
# the engine's header-only error helpers (demcore::shortened for messages)
target_include_directories(demCoreCalibration PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/../include)
target_include_directories(demCoreCalibration SYSTEM PUBLIC
    ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(demCoreCalibration
    PUBLIC DEMCORE_WITH_CALIBRATION
    PRIVATE DEMCORE_CALIBRATION_VERSION="${DEMCORE_CALIBRATION_VERSION}"
            DEMCORE_CONFIGURED_PYTHON="${DEMCORE_PYTHON}")
target_compile_options(demCoreCalibration PRIVATE
    -Wall -Wextra -Wold-style-cast)
target_link_libraries(demCoreCalibration PUBLIC
    granular::rheologyCore demcore::hdf5 Eigen3::Eigen ${HDF5_C_LIBRARIES}
    toml11::toml11 CLI11::CLI11)

# The calibration commands as a program of their own (used by the tests;
# the same commands are subcommands of demCore)
add_executable(demCoreCalibrate calibrateMain.cpp)
target_link_libraries(demCoreCalibrate PRIVATE demCoreCalibration)
target_compile_options(demCoreCalibrate PRIVATE -Wall -Wextra -Wold-style-cast)
if(DEMCORE_CALIBRATION_STANDALONE)
    install(TARGETS demCoreCalibrate RUNTIME DESTINATION bin)
endif()

# GoogleTest suites in tests/demCore/calibration: inside demCore they are
# added by tests/demCore/CMakeLists.txt (one folder per component); on our
# own we add them here
set(_calibTests ${CMAKE_CURRENT_LIST_DIR}/../../tests/demCore/calibration)
if(DEMCORE_CALIBRATION_STANDALONE AND EXISTS ${_calibTests}/CMakeLists.txt)
    find_package(GTest)
    if(GTest_FOUND)
        add_subdirectory(${_calibTests} ${CMAKE_CURRENT_BINARY_DIR}/tests)
    endif()
endif()
