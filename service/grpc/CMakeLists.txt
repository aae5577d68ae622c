# The gRPC server and the gaze.v1.Gaze service's handlers.
add_library(gazed_grpc STATIC
  event_handlers.cc gaze_handlers.cc gaze_service.cc gaze_state_proto.cc grpc_server.cc head_pose_handlers.cc naming_handlers.cc object_handlers.cc poke_handlers.cc
  sim_handlers.cc snapshot_images.cc
  status_mapping.cc)
gazed_warnings(gazed_grpc)
target_link_libraries(gazed_grpc PUBLIC gazed_behaviour gRPC::grpc++ gRPC::grpc++_reflection
  PRIVATE opencv_imgcodecs opencv_imgproc)
