# gazectl, the command-line client, as a library (for tests and benchmarks) and an executable.
add_library(gazectl_lib STATIC
  gazectl_args.cc
  gaze_verbs.cc
  grpc_call.cc
  grpc_verbs.cc
  latency_stats.cc
  natural_order.cc
  call_verb.cc events_verb.cc naming_verbs.cc object_verbs.cc
  out_dir.cc
  poke_verbs.cc
  sim_verb.cc
  snapshot_verb.cc
  watch_frames.cc)
gazed_warnings(gazectl_lib)
target_link_libraries(gazectl_lib PUBLIC gazed_dds gazed_base gazed_proto gazed_client_tools gazectl_reflection)

# Calls by method name: server reflection's client side and raw calls, for `gazectl call`.
add_library(gazectl_reflection STATIC reflection/raw_call.cc reflection/server_reflection.cc reflection/reflection_wire.proto)
gazed_warnings(gazectl_reflection)
protobuf_generate(TARGET gazectl_reflection LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(gazectl_reflection PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(gazectl_reflection PUBLIC protobuf::libprotobuf gRPC::grpc++)

add_executable(gazectl gazectl_main.cc)
gazed_warnings(gazectl)
target_link_libraries(gazectl PRIVATE gazectl_lib)

add_executable(sim-snapshot sim_snapshot.cc)
gazed_warnings(sim-snapshot)
target_link_libraries(sim-snapshot PRIVATE gazed_robot_sim gazed_client_tools opencv_imgcodecs opencv_imgproc)

# Small shared pieces of the tools: flags (gazectl's too) and a progress bar.
add_library(gazed_client_tools STATIC tools/flags.cc tools/progress_bar.cc)
gazed_warnings(gazed_client_tools)

# bu-generate: head-pose sequences in the BU dataset layout, rendered from the head model.
add_library(gazed_sequence_generator STATIC bu_generate/sequence_generator.cc)
gazed_warnings(gazed_sequence_generator)
target_link_libraries(gazed_sequence_generator PUBLIC gazed_render gazed_headpose opencv_videoio PRIVATE opencv_imgproc opencv_imgcodecs)

add_executable(bu-generate bu_generate/bu_generate_main.cc)
gazed_warnings(bu-generate)
target_link_libraries(bu-generate PRIVATE gazed_sequence_generator gazed_client_tools)

# flattrack-eval: flat-track and the landmark baseline side by side on a BU-layout dataset.
add_library(gazed_flattrack_eval STATIC
  flattrack_eval/evaluation_report.cc flattrack_eval/pose_agreement.cc flattrack_eval/pose_diagnostics.cc
  flattrack_eval/pose_plot.cc flattrack_eval/tracker_runs.cc flattrack_eval/video_hold.cc)
gazed_warnings(gazed_flattrack_eval)
target_link_libraries(gazed_flattrack_eval
  PUBLIC gazed_headpose gazed_landmark_baseline gazed_fused_head_pose gazed_client_tools
  PRIVATE opencv_videoio opencv_imgcodecs opencv_imgproc opencv_objdetect)

add_executable(flattrack-eval flattrack_eval/flattrack_eval_main.cc)
gazed_warnings(flattrack-eval)
target_link_libraries(flattrack-eval PRIVATE gazed_flattrack_eval)

# poke-eval: active segmentation by poking on the simulated robot, against GrabCut.
add_library(gazed_poke_eval STATIC
  poke_eval/poke_recording.cc poke_eval/poke_scenes.cc poke_eval/poke_scoring.cc poke_eval/shape_classes.cc)
gazed_warnings(gazed_poke_eval)
target_link_libraries(gazed_poke_eval
  PUBLIC gazed_segmentation gazed_robot_sim gazed_tracking
  PRIVATE opencv_imgcodecs opencv_imgproc)

add_executable(poke-eval poke_eval/poke_eval_main.cc)
gazed_warnings(poke-eval)
target_link_libraries(poke-eval PRIVATE gazed_poke_eval gazed_client_tools opencv_imgcodecs)

# Poked views (poke-eval --views) as the recognition evaluations read them.
add_library(gazed_poke_views STATIC poke_views/view_set.cc)
gazed_warnings(gazed_poke_views)
target_link_libraries(gazed_poke_views PUBLIC opencv_core PRIVATE opencv_imgcodecs opencv_imgproc)

# catalog-eval: the orientation catalog taught by poke-eval's views, scored on held-out ones.
add_executable(catalog-eval catalog_eval/catalog_eval_main.cc)
gazed_warnings(catalog-eval)
target_link_libraries(catalog-eval PRIVATE gazed_poke_views gazed_recognition gazed_client_tools opencv_imgcodecs)

# recognition-eval: pair hashing against colour histograms and ORB on poke-eval's views.
add_executable(recognition-eval recognition_eval/recognition_eval_main.cc recognition_eval/baselines.cc)
gazed_warnings(recognition-eval)
target_link_libraries(recognition-eval PRIVATE gazed_poke_views gazed_recognition gazed_client_tools
  opencv_imgcodecs opencv_imgproc opencv_features2d opencv_calib3d)

# The Python client (clients/python): stubs generated from proto/ by Debian's protoc and
# grpc_python_plugin, beside a copy of gazed_client.py, in build/clients/python. Debian's
# own python3 runs it (its python3-grpcio and python3-protobuf live there).
find_program(GAZED_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_program(GRPC_PYTHON_PLUGIN grpc_python_plugin REQUIRED)
set(python_out ${CMAKE_CURRENT_BINARY_DIR}/python)
set(python_protos gaze/v1/gaze.proto google/rpc/status.proto google/rpc/error_details.proto)
list(TRANSFORM python_protos PREPEND ${PROJECT_SOURCE_DIR}/proto/ OUTPUT_VARIABLE python_proto_paths)
add_custom_command(OUTPUT ${python_out}/gaze/v1/gaze_pb2.py ${python_out}/gaze/v1/gaze_pb2_grpc.py ${python_out}/gazed_client.py
  COMMAND ${CMAKE_COMMAND} -E make_directory ${python_out}
  COMMAND protobuf::protoc -I ${PROJECT_SOURCE_DIR}/proto --python_out=${python_out} --grpc_python_out=${python_out}
          --plugin=protoc-gen-grpc_python=${GRPC_PYTHON_PLUGIN} ${python_protos}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/python/gazed_client.py ${python_out}/
  DEPENDS ${python_proto_paths} python/gazed_client.py)
add_custom_target(python_client ALL DEPENDS ${python_out}/gaze/v1/gaze_pb2_grpc.py ${python_out}/gazed_client.py)

# gazeview: the browser viewer, a bridge from gazed's DDS topics and gRPC API to one page.
# civetweb serves both HTTP and WebSocket in one small C library with its own threads.
# Debian's civetweb-config.cmake names a server binary the -dev package does not ship, so
# the library is found directly.
find_path(CIVETWEB_INCLUDE_DIR civetweb.h REQUIRED)
find_library(CIVETWEB_LIBRARY civetweb REQUIRED)
add_library(gazeview_lib STATIC
  gazeview/dds_feeds.cc gazeview/grpc_bridge.cc gazeview/live_clients.cc gazeview/rpc_feeds.cc gazeview/web_server.cc)
gazed_warnings(gazeview_lib)
target_include_directories(gazeview_lib SYSTEM PRIVATE ${CIVETWEB_INCLUDE_DIR})
target_link_libraries(gazeview_lib PUBLIC gazectl_lib gazed_dds nlohmann_json::nlohmann_json
  PRIVATE ${CIVETWEB_LIBRARY} opencv_imgcodecs opencv_imgproc)

add_executable(gazeview gazeview/gazeview_main.cc)
gazed_warnings(gazeview)
target_compile_definitions(gazeview PRIVATE GAZEVIEW_PAGE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/gazeview/page")
target_link_libraries(gazeview PRIVATE gazeview_lib)
