# gazed_robot_sim: Simbody world, controllers, off-screen cameras, ground truth (thesis ch. 2).
# No sources yet: an interface target that carries the module's dependencies, so code
# and tests link against it from the start. It becomes a static library with its first .cc.
add_library(gazed_robot_sim INTERFACE)
target_link_libraries(gazed_robot_sim INTERFACE ${Simbody_LIBRARIES} Eigen3::Eigen)
target_include_directories(gazed_robot_sim INTERFACE ${Simbody_INCLUDE_DIR})
# Simbody 3.7 headers do not compile as C++20 (ambiguous reversed operator== on its index
# types): robot_sim's sources build as C++17 and keep Simbody out of their public headers.
