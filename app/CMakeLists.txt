add_executable(rinscal
  main.cpp
  batch.cpp
  batch.h
)
target_link_libraries(rinscal PRIVATE rinscal_ui rinscal_db rinscal_core Qt5::Widgets)
rinscal_warnings(rinscal)
rinscal_qt_defaults(rinscal)
install(TARGETS rinscal RUNTIME DESTINATION bin)
