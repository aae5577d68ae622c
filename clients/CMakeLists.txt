# gazectl, the command-line client, as a library (for tests and benchmarks) and an executable.
add_library(gazectl_lib STATIC
  gazectl_args.cc
  grpc_verbs.cc
  latency_stats.cc
  watch_frames.cc)
gazed_warnings(gazectl_lib)
target_include_directories(gazectl_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazectl_lib PUBLIC gazed_service)

add_executable(gazectl gazectl_main.cc)
gazed_warnings(gazectl)
target_link_libraries(gazectl PRIVATE gazectl_lib)

add_executable(sim-snapshot sim_snapshot.cc)
gazed_warnings(sim-snapshot)
target_link_libraries(sim-snapshot PRIVATE gazed_robot_sim opencv_imgcodecs opencv_imgproc)
