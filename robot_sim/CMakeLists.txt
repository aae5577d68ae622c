# gazed_robot_sim: Simbody world, controllers, off-screen cameras, ground truth (thesis ch. 2).
# No sources yet: an interface target that carries the module's dependencies, so code
# and tests link against it from the start. It becomes a static library with its first .cc.
add_library(gazed_robot_sim INTERFACE)
target_link_libraries(gazed_robot_sim INTERFACE ${Simbody_LIBRARIES} Eigen3::Eigen)
