vsclab_test(test_controllers test_vsc2.cpp)
