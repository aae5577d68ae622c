cmake_minimum_required(VERSION 3.25)
project(gazed VERSION 0.1.0 LANGUAGES CXX C)
# Every include is written from the repository root ("service/dds/topics.h"); generated
# headers are found from the build root.
include_directories(${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# scripts/fuzz.sh builds with clang and its sanitizers: warnings stay warnings there.
option(GAZED_LIBFUZZER "build tests/fuzz as libFuzzer executables (clang, -fsanitize=fuzzer)" OFF)
option(GAZED_WERROR "treat project warnings as errors" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GazedWarnings)
include(FastDdsGen)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs videoio video calib3d features2d objdetect)
find_package(Ceres REQUIRED)
find_package(Simbody REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

enable_testing()

add_subdirectory(common)
add_subdirectory(proto)
add_subdirectory(robot_sim)
add_subdirectory(tracking)
add_subdirectory(segmentation)
add_subdirectory(recognition)
add_subdirectory(headpose)
add_subdirectory(service)
add_subdirectory(clients)
add_subdirectory(tests)
