# The headless front end (rinscal --batch): an option table, a dispatcher and a
# file per job. It links no widget library beyond the report's Qwt and no VTK
# (tests/layers), so batch jobs never load the 3-D stack.
add_library(rinscal_batch STATIC
  batch/batch.h
  batch/batch.cpp
  batch/options.h
  batch/jobs.h
  batch/output.h
  batch/output.cpp
  batch/log_input.h
  batch/log_input.cpp
  batch/calibration_job.cpp
  batch/verify_job.cpp
  batch/allan_job.cpp
  batch/device_job.cpp
  batch/export_csv_job.cpp
  batch/list_sessions_job.cpp
  batch/push_job.cpp
  batch/unit_history_job.cpp
  batch/path_job.cpp
  batch/design_job.cpp
)
target_include_directories(rinscal_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/batch)
target_link_libraries(rinscal_batch PUBLIC rinscal_device rinscal_report rinscal_db rinscal_core)
rinscal_warnings(rinscal_batch)
rinscal_qt_defaults(rinscal_batch)

# The workstation: --batch headless, or the window, which it loads from the
# module librinscal_gui.so (gui/gui_main.cpp) so that the batch mode never
# loads VTK. The module is built beside the executable and installed in
# lib/rinscal.
add_executable(rinscal main.cpp)
target_link_libraries(rinscal PRIVATE rinscal_batch Qt5::Widgets)
rinscal_warnings(rinscal)
rinscal_qt_defaults(rinscal)
install(TARGETS rinscal RUNTIME DESTINATION bin)

add_library(rinscal_gui MODULE gui/gui_main.cpp)
target_link_libraries(rinscal_gui PRIVATE rinscal_ui Qt5::Widgets)
set_target_properties(rinscal_gui PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
rinscal_warnings(rinscal_gui)
rinscal_qt_defaults(rinscal_gui)
# The window opens only when rinscal finds its module.
add_dependencies(rinscal rinscal_gui)
install(TARGETS rinscal_gui LIBRARY DESTINATION lib/rinscal)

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
