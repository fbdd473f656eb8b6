# GoogleTest suites of demCore's calibration, in folders like the library's
# stages: cg/ (coarse-graining), fit/, campaign/ (campaigns, schedulers,
# install), io/ (dictionary, files, commands); shared helpers here.
# Added by demCore/calibration/CMakeLists.txt.
include(GoogleTest)

function(calibration_add_test name)
    cmake_parse_arguments(arg "" "LABEL;FIXTURE" "SOURCES" ${ARGN})
    add_executable(${name} ${arg_SOURCES})
    target_compile_options(${name} PRIVATE -Wall -Wextra -Wold-style-cast)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_LIST_DIR})
    target_link_libraries(${name} PRIVATE demCoreCalibration
                          GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
        DEMCORE_CALIBRATE_EXE="$<TARGET_FILE:demCoreCalibrate>"
        GRANULAR_PROJECT_DIR="${CMAKE_CURRENT_LIST_DIR}/../../.."
        CALIBRATION_SCRIPTS="${CMAKE_CURRENT_LIST_DIR}/../../../demCore/calibration/scripts")
    add_dependencies(${name} demCoreCalibrate)
    # one label per suite (gtest_discover_tests passes one value per
    # property): "calibration", or the given one (smoke, long)
    set(label calibration)
    if(arg_LABEL)
        set(label ${arg_LABEL})
    endif()
    # FIXTURE: the discovered tests require that ctest fixture (its cleanup
    # test runs after them even when they fail or ctest kills them)
    set(fixture "")
    if(arg_FIXTURE)
        set(fixture FIXTURES_REQUIRED ${arg_FIXTURE})
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
        PROPERTIES LABELS "${label}" TIMEOUT 3600 ${fixture})
endfunction()

calibration_add_test(testCoarseGraining SOURCES cg/testCoarseGraining.cpp)
calibration_add_test(testRheologyFit SOURCES fit/testRheologyFit.cpp)
calibration_add_test(testTimeSeries SOURCES cg/testTimeSeries.cpp)
calibration_add_test(testUncertainty SOURCES fit/testUncertainty.cpp)
calibration_add_test(testReplicas SOURCES fit/testReplicas.cpp)
calibration_add_test(testSteadyState SOURCES cg/testSteadyState.cpp)
calibration_add_test(testPaperProtocol SOURCES fit/testPaperProtocol.cpp)
calibration_add_test(testDictionaryAndCommands SOURCES io/testDictionaryAndCommands.cpp)
calibration_add_test(testSlurmScript SOURCES campaign/testSlurmScript.cpp)
calibration_add_test(testShearStress SOURCES cg/testShearStress.cpp)
calibration_add_test(testNonlocalFit SOURCES fit/testNonlocalFit.cpp)

# The smoke campaign needs the engine's program (inside demCore's build)
if(TARGET demCore)
    calibration_add_test(testSmokeCampaign SOURCES campaign/testSmokeCampaign.cpp
                         LABEL smoke)
    target_compile_definitions(testSmokeCampaign PRIVATE
        DEMCORE_EXE="$<TARGET_FILE:demCore>")
    add_dependencies(testSmokeCampaign demCore)
    # the install into a prefix, moved, runs the smoke campaign
    calibration_add_test(testInstall SOURCES campaign/testInstall.cpp LABEL smoke)
    target_compile_definitions(testInstall PRIVATE
        CMAKE_COMMAND_EXE="${CMAKE_COMMAND}"
        DEMCORE_BUILD_DIR="${CMAKE_BINARY_DIR}")
    add_dependencies(testInstall demCore)
    # three quick campaigns of different seeds: the errors hold (--full)
    calibration_add_test(testReproducibility SOURCES campaign/testReproducibility.cpp
                         LABEL long)
    target_compile_definitions(testReproducibility PRIVATE
        DEMCORE_EXE="$<TARGET_FILE:demCore>")
    add_dependencies(testReproducibility demCore)
    # a real single-node Slurm on localhost (localSlurm.sh: installs and
    # starts it, as root): only with ./Alltest --full
    calibration_add_test(testSlurmCampaign SOURCES campaign/testSlurmCampaign.cpp
                         LABEL long FIXTURE localSlurmDaemons)
    # the daemons stop even when ctest kills the test at its timeout (the
    # test's own destructor then never runs): a fixture cleanup, which ctest
    # adds to any run that selects the test. The state folder is the test's,
    # fs::temp_directory_path() (TMPDIR or /tmp)
    add_test(NAME SlurmCampaign.stopDaemons
        COMMAND bash -c "${CMAKE_CURRENT_LIST_DIR}/campaign/localSlurm.sh stop \"\${TMPDIR:-/tmp}/demCoreTestSlurm\"")
    set_tests_properties(SlurmCampaign.stopDaemons PROPERTIES
        LABELS long FIXTURES_CLEANUP localSlurmDaemons TIMEOUT 60)
    target_compile_definitions(testSlurmCampaign PRIVATE
        DEMCORE_EXE="$<TARGET_FILE:demCore>")
    add_dependencies(testSlurmCampaign demCore)
endif()
