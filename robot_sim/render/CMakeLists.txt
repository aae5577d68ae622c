# gazed_render: off-screen OpenGL rendering (EGL surfaceless on Mesa, no display) of lit,
# textured meshes, with a matching image of object ids. No Simbody here, so the head-pose
# sequence generator renders with the same code as the simulated cameras.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

add_library(gazed_render STATIC
  camera_model.cc
  head_model.cc
  mesh.cc
  renderer.cc
  internal/egl_context.cc
  internal/frame_buffer.cc
  internal/gl.cc
  internal/gpu_mesh.cc
  internal/shader_program.cc)
gazed_warnings(gazed_render)
# Public headers are included as "render/renderer.h"; internal/ (the only code that sees
# EGL and GL headers) is private to the library.
target_include_directories(gazed_render
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gazed_render PRIVATE
  GAZED_FACES_CATALOGUE="${CMAKE_CURRENT_SOURCE_DIR}/../faces/faces.json")
# GLVND: libOpenGL (core GL entry points, no GLX) + libEGL; never libGL or OSMesa here.
target_link_libraries(gazed_render
  PUBLIC Eigen3::Eigen opencv_core
  PRIVATE OpenGL::EGL OpenGL::OpenGL opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
