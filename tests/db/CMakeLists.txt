rinscal_gtest(test_db
  test_sqlite_info.cpp
)
target_link_libraries(test_db PRIVATE rinscal_db)
rinscal_qt_defaults(test_db)
