add_library(rinscal_db STATIC
  src/sqlite_info.cpp
  src/calibration_history.cpp
  src/archive.cpp
  src/session_support.cpp
  src/dialect.cpp
  src/archive_push.cpp
  src/unit_history.cpp
)
target_include_directories(rinscal_db PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rinscal_db PUBLIC rinscal_core ${QT_NS}::Core ${QT_NS}::Sql)
rinscal_warnings(rinscal_db)
rinscal_qt_defaults(rinscal_db)
