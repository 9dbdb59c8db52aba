add_executable(rinscal
  main.cpp
  batch.cpp
  batch.h
  device_job.cpp
  device_job.h
)
target_link_libraries(rinscal PRIVATE rinscal_ui rinscal_db rinscal_core Qt5::Widgets)
rinscal_warnings(rinscal)
rinscal_qt_defaults(rinscal)
install(TARGETS rinscal RUNTIME DESTINATION bin)

# The emulated RINS (docs/protocol.md): no GUI, Qt Core and Network only.
add_executable(rins-emulator
  emulator/emulator_main.cpp
  emulator/emulated_unit.cpp
  emulator/emulated_unit.h
)
target_link_libraries(rins-emulator PRIVATE rinscal_core Qt5::Network Qt5::Core)
rinscal_warnings(rins-emulator)
rinscal_qt_defaults(rins-emulator)
install(TARGETS rins-emulator RUNTIME DESTINATION bin)
