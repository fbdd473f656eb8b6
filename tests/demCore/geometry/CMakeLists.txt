demcore_add_test(testDemCoreGeometry SOURCES testWedge.cpp testThreads.cpp testCollapse.cpp testSilo.cpp testChute.cpp)
