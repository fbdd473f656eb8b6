demcore_add_test(testDemCoreIo SOURCES testConfig.cpp testCheckpoint.cpp)
