# Unit tests per library, service-level integration tests, and benchmarks.
include(GoogleTest)

# gazed_test(name LIBS... SOURCES...): one gtest executable, each test a ctest entry.
function(gazed_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LOCK" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  gazed_warnings(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GAZED_BINARY="$<TARGET_FILE:gazed>" GAZECTL_BINARY="$<TARGET_FILE:gazectl>"
    GAZED_EXAMPLE_CONFIG="${PROJECT_SOURCE_DIR}/service/app/gazed.conf.example")
  # A test never writes the user's state directory (~/.local/state/gazed).
  set(properties PROPERTIES ENVIRONMENT "XDG_STATE_HOME=${CMAKE_CURRENT_BINARY_DIR}/test-state")
  if(ARG_LOCK)
    list(APPEND properties RESOURCE_LOCK ${ARG_LOCK})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 ${properties})
endfunction()

gazed_test(toolchain_test SOURCES toolchain_test.cc
  LIBS gazed_tracking gazed_headpose)
gazed_test(simbody_toolchain_test SOURCES simbody_toolchain_test.cc LIBS ${Simbody_LIBRARIES})
set_target_properties(simbody_toolchain_test PROPERTIES CXX_STANDARD 17)
target_include_directories(simbody_toolchain_test SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})

gazed_test(service_unit_test
  SOURCES service/config_test.cc service/command_line_test.cc service/rate_meter_test.cc
          service/frame_source_test.cc service/dds_messages_test.cc service/sim_robot_test.cc
          service/poke_store_test.cc service/poke_plan_test.cc service/catalog_learning_test.cc
          service/object_memory_test.cc service/lexicon_test.cc service/event_log_test.cc
  LIBS gazed_app opencv_videoio)
target_compile_definitions(service_unit_test PRIVATE
  GAZED_MESA_SHADER_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache")

gazed_test(clients_unit_test
  SOURCES clients/gazectl_args_test.cc clients/flags_test.cc clients/latency_stats_test.cc
          clients/natural_order_test.cc clients/live_clients_test.cc
  LIBS gazectl_lib gazeview_lib)

# gazectl against a stand-in gRPC server, for the replies and failures a live gazed gives.
gazed_test(gazectl_calls_test SOURCES clients/gazectl_calls_test.cc LIBS gazed_test_support)
add_dependencies(gazectl_calls_test gazectl)

gazed_test(landmark_baseline_test SOURCES headpose/landmark_baseline_test.cc
  LIBS gazed_landmark_baseline opencv_imgcodecs opencv_imgproc)

gazed_test(headpose_test SOURCES headpose/flat_track_parts_test.cc headpose/flat_track_test.cc
  LIBS gazed_headpose opencv_imgcodecs)
gazed_test(flat_track_sequence_test SOURCES headpose/flat_track_sequence_test.cc
  LIBS gazed_sequence_generator)
target_compile_definitions(flat_track_sequence_test PRIVATE
  GAZED_MESA_SHADER_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache")

gazed_test(headpose_dataset_test SOURCES headpose/bu_dataset_test.cc headpose/pose_evaluation_test.cc
  LIBS gazed_headpose)

# bu-generate, flattrack-eval and sim-snapshot, run as a user runs them.
gazed_test(headpose_tools_test SOURCES clients/headpose_tools_test.cc clients/pose_agreement_test.cc
  clients/pose_diagnostics_test.cc
  LIBS gazed_sequence_generator gazed_flattrack_eval gazed_test_support)
target_compile_definitions(headpose_tools_test PRIVATE
  BU_GENERATE_BINARY="$<TARGET_FILE:bu-generate>" FLATTRACK_EVAL_BINARY="$<TARGET_FILE:flattrack-eval>"
  SIM_SNAPSHOT_BINARY="$<TARGET_FILE:sim-snapshot>"
  GAZED_MESA_SHADER_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache")
add_dependencies(headpose_tools_test bu-generate flattrack-eval sim-snapshot)

add_library(gazed_test_support STATIC
  support/fake_robot.cc support/subprocess.cc integration/gazed_fixture.cc integration/socket_addresses.cc)
gazed_warnings(gazed_test_support)
target_link_libraries(gazed_test_support PUBLIC gazed_app GTest::gtest)
target_compile_definitions(gazed_test_support PRIVATE GAZED_BINARY="$<TARGET_FILE:gazed>")

# The stages, the behaviours and the stage contract in-process, on a FakeRobot, with real
# DDS participants (hence the lock).
gazed_test(service_stage_test SOURCES service/stage_contract_test.cc service/gaze_stage_test.cc
          service/status_mapping_test.cc service/gaze_state_mapping_test.cc
  LIBS gazed_test_support LOCK dds)

# Service-level tests start the real binaries; they hold the "dds" lock so two never
# share a DDS domain.
gazed_test(service_test SOURCES integration/service_test.cc
  LIBS gazed_test_support opencv_videoio LOCK dds)
gazed_test(command_line_errors_test SOURCES integration/command_line_errors_test.cc
  LIBS gazed_test_support LOCK dds)
gazed_test(sim_service_test SOURCES integration/sim_service_test.cc
  LIBS gazed_test_support LOCK dds)
gazed_test(remote_robot_test SOURCES integration/remote_robot_test.cc
  LIBS gazed_test_support LOCK dds)
gazed_test(head_pose_service_test SOURCES integration/head_pose_service_test.cc
  LIBS gazed_test_support gazed_sequence_generator LOCK dds)
target_compile_definitions(head_pose_service_test PRIVATE
  GAZED_MESA_SHADER_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache")
add_dependencies(head_pose_service_test gazed)
gazed_test(head_pose_truth_test SOURCES integration/head_pose_truth_test.cc
  LIBS gazed_test_support gazed_sequence_generator gazed_robot_sim LOCK dds)
target_compile_definitions(head_pose_truth_test PRIVATE
  GAZED_MESA_SHADER_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache")
add_dependencies(head_pose_truth_test gazed)
gazed_test(gaze_service_test SOURCES integration/gaze_service_test.cc LIBS gazed_test_support LOCK dds)
gazed_test(poke_service_test SOURCES integration/poke_service_test.cc
  LIBS gazed_test_support gazectl_lib gazed_tracking gazed_base gazed_behaviour opencv_imgcodecs LOCK dds)
target_compile_definitions(poke_service_test PRIVATE GAZED_SCENES="${PROJECT_SOURCE_DIR}/robot_sim/scenes")
add_dependencies(poke_service_test gazed gazectl)
gazed_test(event_stream_test SOURCES integration/event_stream_test.cc LIBS gazed_test_support gazectl_lib LOCK dds)
add_dependencies(event_stream_test gazed)
gazed_test(python_client_test SOURCES integration/python_client_test.cc LIBS gazed_test_support LOCK dds)
target_compile_definitions(python_client_test PRIVATE GAZED_PYTHON3="${GAZED_PYTHON3}"
  GAZED_PYTHON_PATH="${PROJECT_BINARY_DIR}/clients/python"
  GAZED_PYTHON_EXAMPLE="${PROJECT_SOURCE_DIR}/clients/python/example_session.py")
add_dependencies(python_client_test gazed python_client)
gazed_test(naming_session_test SOURCES integration/naming_session_test.cc
  LIBS gazed_test_support gazectl_lib gazed_tracking gazed_robot_sim LOCK dds)
target_compile_definitions(naming_session_test PRIVATE GAZED_SCENES="${PROJECT_SOURCE_DIR}/robot_sim/scenes")
add_dependencies(naming_session_test gazed)
gazed_test(snapshot_service_test SOURCES integration/snapshot_service_test.cc
  LIBS gazed_test_support opencv_imgcodecs LOCK dds)
add_dependencies(snapshot_service_test gazed gazectl)

# gazed left alone for minutes, as people leave it running: alone on the machine (serial),
# so its CPU hog slows no other test.
add_executable(gaze_soak_test integration/gaze_soak_test.cc)
gazed_warnings(gaze_soak_test)
target_link_libraries(gaze_soak_test PRIVATE gazed_test_support nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(gaze_soak_test gazed)
gtest_discover_tests(gaze_soak_test DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE TIMEOUT 1200)
add_dependencies(gaze_service_test gazed gazectl)
target_compile_definitions(remote_robot_test PRIVATE ROBOT_SIM_BINARY="$<TARGET_FILE:robot-sim>")
add_dependencies(remote_robot_test gazed robot-sim)
add_dependencies(service_test gazed)
add_dependencies(sim_service_test gazed)
add_dependencies(command_line_errors_test gazed gazectl)

# 100 gRPC clients and 10 DDS subscribers while poking: ServiceLoadTest, and by hand
# service_load_bench against a running gazed. Serial: the load would slow other tests.
add_library(gazed_service_load STATIC load/service_load.cc)
gazed_warnings(gazed_service_load)
target_link_libraries(gazed_service_load PUBLIC gazectl_lib gazed_app)
add_executable(service_load_test load/service_load_test.cc)
gazed_warnings(service_load_test)
target_link_libraries(service_load_test PRIVATE gazed_service_load gazed_test_support GTest::gtest_main)
add_dependencies(service_load_test gazed)
gtest_discover_tests(service_load_test DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)

# Benchmarks: run by hand (see README); they report figures and never run in ctest.
foreach(bench grpc_status_bench dds_frame_bench service_load_bench)
  add_executable(${bench} bench/${bench}.cc)
  gazed_warnings(${bench})
  target_link_libraries(${bench} PRIVATE gazectl_lib gazed_app)
  set_target_properties(${bench} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
endforeach()
target_link_libraries(service_load_bench PRIVATE gazed_service_load)
add_executable(landmark_baseline_bench bench/landmark_baseline_bench.cc)
gazed_warnings(landmark_baseline_bench)
target_link_libraries(landmark_baseline_bench PRIVATE
  gazed_landmark_baseline opencv_imgcodecs opencv_imgproc benchmark::benchmark)
set_target_properties(landmark_baseline_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
add_executable(recognition_bench bench/recognition_bench.cc)
gazed_warnings(recognition_bench)
target_link_libraries(recognition_bench PRIVATE gazed_recognition opencv_imgcodecs benchmark::benchmark)
set_target_properties(recognition_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
add_executable(headpose_bench bench/headpose_bench.cc)
gazed_warnings(headpose_bench)
target_link_libraries(headpose_bench PRIVATE gazed_sequence_generator gazed_landmark_baseline benchmark::benchmark)
target_compile_definitions(headpose_bench PRIVATE
  GAZED_MESA_SHADER_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache")
set_target_properties(headpose_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)

# Two hosts in network namespaces: needs root with CAP_NET_ADMIN, so it is opt-in
# (cmake -DGAZED_NETNS_TESTS=ON).
option(GAZED_NETNS_TESTS "Run the two-host test in network namespaces (needs root)" OFF)
if(GAZED_NETNS_TESTS)
  add_test(NAME TwoHostsTest COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/two_hosts_test.sh
    $<TARGET_FILE:gazed> $<TARGET_FILE:gazectl> $<TARGET_FILE:gazeview>)
  set_tests_properties(TwoHostsTest PROPERTIES RESOURCE_LOCK dds)
endif()

add_subdirectory(robot_sim)
add_subdirectory(tracking)
add_subdirectory(segmentation)
add_subdirectory(recognition)

# The include layering (scripts/check_layering.sh holds the rules): the repository keeps to
# it, and the check catches each kind of wrong arrow.
add_test(NAME LayeringTest.EveryIncludeKeepsToTheLayering
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_layering.sh ${PROJECT_SOURCE_DIR})
add_test(NAME LayeringTest.WrongArrowsFailByName
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering/wrong_arrows_fail.sh ${PROJECT_SOURCE_DIR})

gazed_test(view_set_test SOURCES clients/view_set_test.cc LIBS gazed_poke_views opencv_imgcodecs)

# The poke evaluation end to end on the simulated robot (a few seconds a poke).
gazed_test(poke_eval_test SOURCES clients/poke_eval_test.cc LIBS gazed_poke_eval)
target_compile_definitions(poke_eval_test PRIVATE
  GAZED_MESA_SHADER_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache")

# docs/api.md is what proto-doc makes of gaze.proto now.
add_test(NAME api_doc_current COMMAND ${CMAKE_COMMAND} -E compare_files ${PROJECT_SOURCE_DIR}/docs/api.md
  ${PROJECT_BINARY_DIR}/docs/api.md)

# Request fuzzing (tests/fuzz): with GAZED_LIBFUZZER (scripts/fuzz.sh, clang) a libFuzzer
# executable; otherwise the same target replays the kept corpus as a test.
if(GAZED_LIBFUZZER)
  add_executable(request_fuzzer fuzz/request_fuzz_target.cc)
  target_link_options(request_fuzzer PRIVATE -fsanitize=fuzzer)
  set(fuzz_target request_fuzzer)
else()
  add_executable(request_fuzz_replay fuzz/request_fuzz_target.cc fuzz/fuzz_replay_main.cc)
  add_test(NAME request_fuzz_corpus COMMAND request_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/request)
  set_tests_properties(request_fuzz_corpus PROPERTIES RESOURCE_LOCK dds)
  set(fuzz_target request_fuzz_replay)
endif()
gazed_warnings(${fuzz_target})
target_link_libraries(${fuzz_target} PRIVATE gazed_test_support gazectl_lib)

# gazeview's page in a real browser (Debian's chromium, headless) against a real gazed.
gazed_test(gazeview_browser_test SOURCES clients/gazeview_browser_test.cc LIBS gazed_test_support LOCK dds)
target_compile_definitions(gazeview_browser_test PRIVATE GAZEVIEW_BINARY="$<TARGET_FILE:gazeview>"
  GAZED_PYTHON3="${GAZED_PYTHON3}" GAZED_VIEWER_TEST="${CMAKE_CURRENT_SOURCE_DIR}/clients/browser/viewer_test.py"
  GAZED_OUTAGE_TEST="${CMAKE_CURRENT_SOURCE_DIR}/clients/browser/outage_test.py"
  GAZED_VIEWER_SHOTS="${CMAKE_CURRENT_BINARY_DIR}/viewer_screenshots")
add_dependencies(gazeview_browser_test gazed gazeview)

# What the viewer costs gazed's perception loop, in one run (tests/bench/viewer_cost_bench.cc).
add_executable(viewer_cost_bench bench/viewer_cost_bench.cc)
gazed_warnings(viewer_cost_bench)
target_link_libraries(viewer_cost_bench PRIVATE gazed_test_support gazed_dds gazed_proto gazed_client_tools GTest::gtest)
target_compile_definitions(viewer_cost_bench PRIVATE GAZEVIEW_BINARY="$<TARGET_FILE:gazeview>"
  GAZED_PYTHON3="${GAZED_PYTHON3}" GAZED_HOLD_PAGE="${CMAKE_CURRENT_SOURCE_DIR}/clients/browser/hold_page.py")
set_target_properties(viewer_cost_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
add_dependencies(viewer_cost_bench gazed gazeview)
