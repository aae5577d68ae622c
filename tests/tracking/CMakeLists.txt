# tracking tests. The closed-loop tests drive the simulated robot and render its eyes
# (Mesa's shader cache goes to the build tree).
set(GAZED_MESA_SHADER_CACHE_DIR ${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache)

gazed_test(tracking_test
  SOURCES arm_geometry_test.cc head_geometry_test.cc gaze_geometry_test.cc attention_test.cc tracker_test.cc
          egomap_test.cc gaze_controller_test.cc
  LIBS gazed_tracking gazed_robot_sim opencv_imgcodecs)

add_library(gazed_tracking_closed_loop STATIC closed_loop.cc)
gazed_warnings(gazed_tracking_closed_loop)
target_link_libraries(gazed_tracking_closed_loop PUBLIC gazed_tracking gazed_robot_sim gazed_render)
target_compile_definitions(gazed_tracking_closed_loop PRIVATE
  GAZED_MESA_SHADER_CACHE_DIR="${GAZED_MESA_SHADER_CACHE_DIR}")

gazed_test(tracking_sim_test SOURCES stereo_point_test.cc gaze_sim_test.cc gaze_latency_test.cc social_gaze_test.cc LIBS gazed_tracking_closed_loop)
target_compile_definitions(tracking_sim_test PRIVATE GAZED_MESA_SHADER_CACHE_DIR="${GAZED_MESA_SHADER_CACHE_DIR}")

# The perception loop's per-frame cost: run by hand, never in ctest.
add_executable(perception_loop_bench ${CMAKE_CURRENT_SOURCE_DIR}/../bench/perception_loop_bench.cc)
gazed_warnings(perception_loop_bench)
target_link_libraries(perception_loop_bench PRIVATE gazed_tracking_closed_loop benchmark::benchmark)
set_target_properties(perception_loop_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bench)
