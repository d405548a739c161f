corvid_add_test(test_geometry
  SOURCES test_kinematics.cpp test_switches.cpp test_scene_model.cpp
  LIBS corvid_geometry)
