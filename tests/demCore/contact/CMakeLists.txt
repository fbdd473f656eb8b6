demcore_add_test(testDemCoreContact SOURCES testNormal.cpp testTangential.cpp testWillett.cpp testEnergy.cpp testComposer.cpp)
