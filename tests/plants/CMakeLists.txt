vsclab_test(test_plants test_pantograph.cpp)
