add_subdirectory(render)

# gazed_robot_sim: the simulated robot (thesis ch. 2): Simbody world with the head, two
# series-elastic arms, the table, its objects and a person; eye cameras; scene files.
# Simbody 3.7 headers do not compile as C++20 (ambiguous reversed operator== on its index
# types): the files that include them build as C++17, and no public header includes them.
add_library(gazed_robot_sim STATIC
  arm_reach.cc
  joint_servo.cc
  person.cc
  person_hand.cc
  robot_model.cc
  scene.cc
  scripted_poke.cc
  sea_joint.cc
  sim_bodies.cc
  sim_cameras.cc
  sim_world.cc)
# The files that include Simbody; GCC takes the last -std flag, so this overrides C++20.
set_source_files_properties(arm_reach.cc sim_bodies.cc sim_world.cc PROPERTIES COMPILE_OPTIONS -std=c++17)
gazed_warnings(gazed_robot_sim)
# Simbody's own headers trip -Wextra and friends: include them as system headers.
target_include_directories(gazed_robot_sim SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_include_directories(gazed_robot_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(gazed_robot_sim
  PUBLIC gazed_common Eigen3::Eigen gazed_render opencv_core
  PRIVATE ${Simbody_LIBRARIES} nlohmann_json::nlohmann_json opencv_imgcodecs opencv_imgproc)
target_compile_definitions(gazed_robot_sim PUBLIC
  GAZED_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
