# The robot interface, the in-process simulated robot and the robot over DDS.
add_library(gazed_robot STATIC dds_robot.cc robot_messages.cc sim_robot_options.cc sim_robot.cc)
gazed_warnings(gazed_robot)
target_link_libraries(gazed_robot PUBLIC gazed_dds gazed_camera gazed_robot_sim)
