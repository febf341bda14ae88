# The rooms' layering is the build's (cmake/Rooms.cmake): a file of a room can include only the
# rooms its library links. Two probes, built only by these tests, as files of the scene room:
# one including a lab header (a room above) must fail to compile for want of it, the other
# including the rooms below must compile.
foreach(probe upward downward)
  add_library(layering_${probe} STATIC EXCLUDE_FROM_ALL ${probe}_include.cpp)
  target_link_libraries(layering_${probe} PRIVATE gimbal_scene)
  add_test(NAME layering.${probe}_include
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target layering_${probe})
endforeach()
# gcc and clang say it in their own words.
set_tests_properties(layering.upward_include PROPERTIES LABELS cpu
  PASS_REGULAR_EXPRESSION "labs/lab.hpp: No such file|'labs/lab.hpp' file not found")
set_tests_properties(layering.downward_include PROPERTIES LABELS cpu)
