# Log, clocks, pacer, rates, addresses, signals, the status board, PNG files.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/version.h @ONLY)
add_library(gazed_base STATIC
  demand.cc event_log.cc log.cc net_address.cc pacer.cc png.cc rate_meter.cc shutdown_signals.cc status_board.cc)
gazed_warnings(gazed_base)
target_link_libraries(gazed_base PUBLIC gazed_common opencv_core Eigen3::Eigen Threads::Threads
  PRIVATE opencv_imgcodecs opencv_imgproc)
