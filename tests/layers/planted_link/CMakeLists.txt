# A device library that reaches Qt Widgets through a helper library:
# configuring this must fail (tests/layers: the link rule is shown to catch a
# planted violation, also one link removed).
cmake_minimum_required(VERSION 3.21)
project(planted_link NONE)
include(${RINSCAL_SOURCE_DIR}/cmake/RinscalLayers.cmake)
add_library(Qt5::Widgets INTERFACE IMPORTED)
add_library(rinscal_db INTERFACE)
add_library(helper INTERFACE)
add_library(rinscal_device INTERFACE)
target_link_libraries(helper INTERFACE Qt5::Widgets)
target_link_libraries(rinscal_device INTERFACE rinscal_db helper)
rinscal_check_layers()
