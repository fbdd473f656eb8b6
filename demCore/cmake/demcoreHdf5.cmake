# demCore's one HDF5 layer: include/demcore/io/Hdf5.hpp (handles, silenced
# diagnostics, storage checks, datasets and attributes of the engine's files)
# and include/demcore/io/Hdf5File.hpp (a whole file addressed by paths, for
# the calibration commands), built once as demcore::hdf5 and linked by the
# engine (demCoreEngine) and the calibration (demCoreCalibration), also when
# the calibration is configured on its own.
if(NOT TARGET demCoreHdf5)
    find_package(HDF5 REQUIRED COMPONENTS C)
    set(_demcoreRoot ${CMAKE_CURRENT_LIST_DIR}/..)
    add_library(demCoreHdf5 STATIC
        ${_demcoreRoot}/src/io/Hdf5.cpp
        ${_demcoreRoot}/src/io/Hdf5File.cpp)
    add_library(demcore::hdf5 ALIAS demCoreHdf5)
    target_compile_features(demCoreHdf5 PUBLIC cxx_std_17)
    set_target_properties(demCoreHdf5 PROPERTIES
        CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
    target_include_directories(demCoreHdf5 PUBLIC ${_demcoreRoot}/include)
    target_include_directories(demCoreHdf5 SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
    target_compile_definitions(demCoreHdf5 PUBLIC ${HDF5_C_DEFINITIONS})
    target_link_libraries(demCoreHdf5 PUBLIC ${HDF5_C_LIBRARIES})
    target_compile_options(demCoreHdf5 PRIVATE -Wall -Wextra)
endif()
