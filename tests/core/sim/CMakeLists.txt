# Hover simulation of the kit (height loop), other plants, independent reference.
ardrone_add_qtest(test_sim SOURCES test_sim.cpp)
ardrone_add_qtest(test_sampled_loop SOURCES test_sampled_loop.cpp)
