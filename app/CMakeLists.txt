# The headless front end (rinscal --batch): an option table and a dispatcher,
# the input of the jobs that read a log or a simulation (input/), and a file
# per job (jobs/). It links no widget library beyond the report's Qwt and no
# VTK (tests/layers), so batch jobs never load the 3-D stack.
add_library(rinscal_batch STATIC
  batch/batch.h
  batch/batch.cpp
  batch/options.h
  batch/jobs.h
  batch/output.h
  batch/output.cpp
  batch/input/job_input.h
  batch/input/job_input.cpp
  batch/input/sample_copy.h
  batch/input/sample_copy.cpp
  batch/jobs/calibration_job.cpp
  batch/jobs/verify_job.cpp
  batch/jobs/allan_job.cpp
  batch/jobs/device_job.cpp
  batch/jobs/export_csv_job.cpp
  batch/jobs/list_sessions_job.cpp
  batch/jobs/audit_job.cpp
  batch/jobs/push_job.cpp
  batch/jobs/unit_history_job.cpp
  batch/jobs/fleet_job.cpp
  batch/jobs/thermal_fit_job.cpp
  batch/jobs/path_job.cpp
  batch/jobs/design_job.cpp
  batch/jobs/campaign_job.cpp
  batch/jobs/thermal_job.cpp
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
# The unit and its fault schedule are a library without Qt, which the tests link.
add_library(rinscal_emulator STATIC
  emulator/emulated_unit.h
  emulator/emulated_unit.cpp
  emulator/fault_schedule.h
  emulator/fault_schedule.cpp
)
target_include_directories(rinscal_emulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/emulator)
target_link_libraries(rinscal_emulator PUBLIC rinscal_core)
rinscal_warnings(rinscal_emulator)

add_executable(rins-emulator
  emulator/emulator_main.cpp
  emulator/die.h
  emulator/emulator_options.h
  emulator/emulator_options.cpp
  emulator/emulator_loop.h
  emulator/emulator_loop.cpp
  emulator/transmission.h
  emulator/transmission.cpp
  emulator/transport/transport.h
  emulator/transport/tcp_transport.h
  emulator/transport/tcp_transport.cpp
  emulator/transport/pty_transport.h
  emulator/transport/pty_transport.cpp
)
target_link_libraries(rins-emulator PRIVATE rinscal_emulator Qt5::Network Qt5::Core)
rinscal_warnings(rins-emulator)
rinscal_qt_defaults(rins-emulator)
install(TARGETS rins-emulator RUNTIME DESTINATION bin)
