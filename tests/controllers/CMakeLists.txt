vsclab_test(test_controllers test_vsc2.cpp test_gain_schedule.cpp test_first_order_smc.cpp test_super_twisting.cpp test_hgo_vsc.cpp
            test_implicit_smc.cpp test_implicit_smc_pantograph.cpp)
vsclab_precompile_headers(test_controllers GTEST)
