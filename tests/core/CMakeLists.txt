# Unit tests of vsclab_core (and of the built-in catalog as a whole).
vsclab_test(test_core
  test_params.cpp
  test_registry.cpp
  test_filters.cpp
  test_actuators.cpp
  test_sensor.cpp
  test_saturation.cpp
  test_linearize.cpp
  test_csv_writer.cpp
  test_spectrum.cpp
)
vsclab_test(test_simulator
  test_simulator.cpp
)
vsclab_test(test_conformance
  test_conformance.cpp
)
