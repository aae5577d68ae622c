# gazed_service: the service's parts (config, camera, frame loop, DDS, gRPC) as a library,
# so tests and benchmarks use them directly; gazed: the executable.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/version.h @ONLY)

add_library(gazed_service STATIC
  command_line.cc
  config.cc
  dds_messages.cc
  dds_participant.cc
  dds_robot.cc
  frame_loop.cc
  frame_sources.cc
  gaze_service.cc
  gaze_handlers.cc
  gaze_stage.cc
  gazed_app.cc
  grpc_server.cc
  head_pose_handlers.cc
  head_pose_stage.cc
  log.cc
  net_address.cc
  pacer.cc
  publishers.cc
  rate_meter.cc
  robot_messages.cc
  shutdown_signals.cc
  sim_robot.cc
  snapshot_images.cc
  status_board.cc
  test_scene.cc
  topics.cc)
gazed_warnings(gazed_service)
target_include_directories(gazed_service PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(gazed_service PUBLIC
  gazed_proto
  gazed_robot_sim gazed_tracking gazed_segmentation gazed_recognition gazed_headpose
  opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio
  gRPC::grpc++ gRPC::grpc++_reflection
  fastrtps Threads::Threads)

add_executable(gazed main.cc)
gazed_warnings(gazed)
target_link_libraries(gazed PRIVATE gazed_service)

add_executable(robot-sim robot_sim_main.cc)
gazed_warnings(robot-sim)
target_link_libraries(robot-sim PRIVATE gazed_service)
