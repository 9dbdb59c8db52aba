# The layering rules (cmake/RinscalLayers.cmake, check_includes.cmake): the
# tree follows them, and each check fails on a planted violation.
add_test(NAME layers.includes_follow_the_layers
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)

# A copy of core/ and device/ with a Qt include planted in core and a widget in device.
add_test(NAME layers.planted_include_fails
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/planted_include.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/planted_include ${CMAKE_COMMAND})

# A device library reaching Qt Widgets through db: configuring fails, naming the link.
add_test(NAME layers.planted_link_fails
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/planted_link -B ${CMAKE_CURRENT_BINARY_DIR}/planted_link
          -DRINSCAL_SOURCE_DIR=${PROJECT_SOURCE_DIR})
set_tests_properties(layers.planted_link_fails PROPERTIES
  PASS_REGULAR_EXPRESSION "layering: rinscal_device links Qt5::Widgets")
