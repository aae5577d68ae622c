# Configuration, command line and the composition root; gazed and robot-sim.
add_library(gazed_app STATIC command_line.cc config.cc event_relay.cc gazed_app.cc)
gazed_warnings(gazed_app)
target_link_libraries(gazed_app PUBLIC gazed_grpc)

add_executable(gazed main.cc)
gazed_warnings(gazed)
target_link_libraries(gazed PRIVATE gazed_app)

add_executable(robot-sim robot_sim_main.cc)
gazed_warnings(robot-sim)
target_link_libraries(robot-sim PRIVATE gazed_app)
# Where users and scripts find them: build/service/gazed, build/service/robot-sim.
set_target_properties(gazed robot-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/service)
