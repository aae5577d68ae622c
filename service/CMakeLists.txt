# gazed's parts, one library per folder, each depending only on the folders before it
# (scripts/check_layering.py holds the order and CI checks it); gazed and robot-sim are
# built in app/.
add_subdirectory(base)
add_subdirectory(camera)
add_subdirectory(dds)
add_subdirectory(robot)
add_subdirectory(stages)
add_subdirectory(behaviour)
add_subdirectory(grpc)
add_subdirectory(app)
