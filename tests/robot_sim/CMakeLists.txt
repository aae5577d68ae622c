# robot_sim tests and benchmarks. The renderer tests render with Mesa llvmpipe through EGL
# (no display needed); Mesa's shader cache goes to the build tree, not the home directory.
set(GAZED_MESA_SHADER_CACHE_DIR ${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache)

gazed_test(render_geometry_test SOURCES mesh_test.cc camera_model_test.cc head_model_test.cc
  LIBS gazed_render opencv_imgproc)
gazed_test(renderer_test SOURCES renderer_test.cc LIBS gazed_render opencv_imgproc)
target_compile_definitions(renderer_test PRIVATE
  GAZED_MESA_SHADER_CACHE_DIR="${GAZED_MESA_SHADER_CACHE_DIR}")

gazed_test(robot_sim_test
  SOURCES sim_world_test.cc robot_control_test.cc scene_test.cc sim_cameras_test.cc person_poke_test.cc
  LIBS gazed_robot_sim opencv_imgproc)
target_compile_definitions(robot_sim_test PRIVATE
  GAZED_MESA_SHADER_CACHE_DIR="${GAZED_MESA_SHADER_CACHE_DIR}")

# Benchmarks: run by hand (see the README); it reports figures and never runs in ctest.
add_executable(render_bench ${CMAKE_CURRENT_SOURCE_DIR}/../bench/render_bench.cc)
gazed_warnings(render_bench)
target_link_libraries(render_bench PRIVATE gazed_render)
target_compile_definitions(render_bench PRIVATE
  GAZED_MESA_SHADER_CACHE_DIR="${GAZED_MESA_SHADER_CACHE_DIR}")
add_executable(rolling_bench ${CMAKE_CURRENT_SOURCE_DIR}/../bench/rolling_bench.cc)
gazed_warnings(rolling_bench)
target_link_libraries(rolling_bench PRIVATE gazed_robot_sim)
target_compile_definitions(rolling_bench PRIVATE
  GAZED_MESA_SHADER_CACHE_DIR="${GAZED_MESA_SHADER_CACHE_DIR}")
set_target_properties(render_bench rolling_bench PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bench)
