# gazed_common: the few header-only pieces every library shares (units, options checks).
# Includes only the C++ standard library; every other folder may include it.
add_library(gazed_common INTERFACE)
target_include_directories(gazed_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
