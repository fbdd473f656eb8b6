demcore_add_test(testDemCoreCli SOURCES testCli.cpp)
