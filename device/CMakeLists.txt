# The device link (docs/protocol.md): transports (TCP, serial), the framed link,
# the device session with its recording and online calibration. Qt Core,
# Network and SerialPort only: the headless device job and the GUI's device
# dock share it, and no widget code comes with it (tests/layers).
add_library(rinscal_device STATIC
  include/rinscal/device/device_link.h
  include/rinscal/device/device_session.h
  src/device_link.cpp
  src/device_session.cpp
)
target_include_directories(rinscal_device PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rinscal_device PUBLIC rinscal_db Qt5::Core Qt5::Network Qt5::SerialPort)
rinscal_warnings(rinscal_device)
rinscal_qt_defaults(rinscal_device)
